#!/usr/bin/env bash
# The density–time curves of the pour's compaction methods (docs/compaction.md): Duriagina 2023's
# fractions 1–3 in 2000³ µm, seed 1, the pour alone and with lp, mc and both rounds, one run after
# another; then the table of every stage and an SVG plot per fraction.
# Usage: scripts/compaction_curves.sh [OUT=out/compaction] [fractions = "1 2 3"]   (about 30 minutes)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/compaction}
fractions=${2:-"1 2 3"}
build=${BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j "$(nproc)" --target phipack-pour > /dev/null
pour="$build/examples/phipack-pour"
declare -A settings=(
  [none]="--compact none"
  [lp]="--compact lp --compact-rounds 4 --compact-steps 15"
  [mc]="--compact mc --compact-sweeps 14000"
  [both]="--compact both --compact-sweeps 12000 --compact-steps 8"
)
for f in $fractions; do
  for m in none lp mc both; do
    # shellcheck disable=SC2086
    "$pour" --fraction "$f" ${settings[$m]} --out "$out/f$f-$m" --fresh --quiet > /dev/null
  done
  python3 examples/tools/plot_stages.py "$out/fraction-$f.svg" \
    "pour only=$out/f$f-none/summary.json" "lp=$out/f$f-lp/summary.json" \
    "mc=$out/f$f-mc/summary.json" "both=$out/f$f-both/summary.json"
done
python3 - "$out" $fractions <<'PY'
import json, sys
out, fractions = sys.argv[1], sys.argv[2:]
print("| fraction | method | after each round's refill: % (seconds) | final | interior | particles | neighbours closer than 1 % of d | certified |")
print("|---|---|---|---:|---:|---:|---:|---|")
for f in fractions:
    for m in ["none", "lp", "mc", "both"]:
        s = json.load(open(f"{out}/f{f}-{m}/summary.json"))
        # The filling factor after each refill, at the seconds it took.
        stages = " → ".join(f"{100 * g['filling_factor']:.2f} ({g['seconds']:.0f} s)" for g in s["stages"] if g["stage"] == "level") or "-"
        interior = f"{100 * s['interior']['filling_factor']:.2f} %" if s["interior"] else "-"
        print(f"| {f} | {m} | {stages} | **{100 * s['filling_factor']:.2f} %** in {s['seconds']:.0f} s | {interior} | "
              f"{s['particles']} | {s['near_contacts_per_particle']:.2f} | {'yes' if s['certified'] else 'NO'} |")
PY
