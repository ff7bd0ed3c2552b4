#!/usr/bin/env bash
# The Snakemake workflow end to end: workflows/table2-quick.yaml run on 2 cores (every job done,
# the CSV and the figure written, every run certified), a rerun that finds nothing to do, and a
# configuration with a broken setting whose job fails with the pour's message while the others
# finish (--keep-going).
# Usage: workflow_cli.sh REPOSITORY BIN (the folder of phipack-pour and phipack-jam)
set -euo pipefail
repo="$1"
bin="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
run() { snakemake -s "$repo/workflows/Snakefile" -j 2 --configfile "$1" --config bin="$bin" out="$dir/$2" "${@:3}"; }
run "$repo/workflows/table2-quick.yaml" out > log 2>&1 || { cat log; echo "FAIL: the workflow"; exit 1; }
for f in table.csv table.svg table.png; do test -s "out/$f" || { echo "FAIL: no $f"; exit 1; }; done
python3 - out/table.csv <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
means = [r for r in rows if r["kind"] == "mean"]
runs = [r for r in rows if r["kind"] == "run"]
assert len(runs) == 2 * 3 * 2 + 2, f"{len(runs)} runs"
assert sorted((r["experiment"], r["case"]) for r in means) == sorted(
    [("pour", f"fraction-{f}") for f in (1, 2, 3) for _ in (0, 1)] + [("jam", "octahedron")]), means
assert all(r["count"] == "2" and r["certified"] == "True" for r in means), means
assert all(0.2 < float(r["density"]) < 0.8 for r in runs), runs
assert all(r["reference"] for r in means), "the papers' figures are missing"
print("workflow table checks passed:", len(runs), "runs,", len(means), "settings")
PY
run "$repo/workflows/table2-quick.yaml" out -n > rerun 2>&1
grep -q "Nothing to be done" rerun || { cat rerun; echo "FAIL: a rerun would run jobs again"; exit 1; }
# A broken setting (0 drops per particle is out of range): its jobs fail, retried once, the rest are done.
sed 's/    none: "--compact none"/    none: "--compact none"\n    broken: "--trials 0"/' "$repo/workflows/table2-quick.yaml" > broken.yaml
rc=0
run broken.yaml out-broken --keep-going > broken.log 2>&1 || rc=$?
test "$rc" -ne 0 || { cat broken.log; echo "FAIL: a broken job did not fail the workflow"; exit 1; }
grep -q "phipack-pour failed (fraction 1, seed 1, setting broken)" broken.log || { cat broken.log; echo "FAIL: no message"; exit 1; }
grep -q "trials" broken.log || { cat broken.log; echo "FAIL: the pour's own message is not shown"; exit 1; }
for f in 1 2 3; do for s in 1 2; do
  test -s "out-broken/pour/defaults/fraction-$f/seed-$s/summary.json" || { echo "FAIL: fraction $f seed $s lost"; exit 1; }
done; done
echo "workflow checks passed: the quick table, the rerun, the broken job"
