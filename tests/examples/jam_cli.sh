#!/usr/bin/env bash
# phipack-jam end to end on a few particles: outputs exist and are certified, the independent
# checker agrees on the periodic packing (and catches an overlap planted across the cell's face),
# the same seed gives the same packing, LP steps from its file make it denser, and bad input
# exits 2 with a sentence.
set -euo pipefail
jam="$1"
checker="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
args=(--solid cube --n 40 --seed 2 --quick-sweeps 300 --sweeps 60 --protocol slow --ramp-sweeps 0 --quiet)

"$jam" "${args[@]}" --threads 1 --out "$dir/a" > /dev/null
for f in summary.json packing.json packing.ply curve.csv; do test -s "$dir/a/$f"; done
grep -q '"holds": true' "$dir/a/summary.json"
grep -q '"type":"periodic"' "$dir/a/packing.json"
python3 "$checker" "$dir/a/packing.json"
"$jam" "${args[@]}" --threads 2 --out "$dir/b" > /dev/null
cmp "$dir/a/packing.json" "$dir/b/packing.json"

# --protocol quick is NptOptions' defaults where the command line gives none.
"$jam" "${args[@]}" --protocol quick --out "$dir/q" > /dev/null
"$jam" "${args[@]}" --quick-density 1 --start-pressure 100 --ramp-pressure 1000 --out "$dir/q2" > /dev/null
cmp "$dir/q/packing.json" "$dir/q2/packing.json"
# Its pressures differ (the packings may not: 40 cubes keep the same moves at either pressure).
if cmp -s <(cut -d, -f2 "$dir/a/curve.csv") <(cut -d, -f2 "$dir/q/curve.csv"); then
  echo "--protocol quick changed nothing"
  exit 1
fi

# --protocol dilute, the default, is its knots scaled to --sweeps from quick compression to 0.40:
# for 60 sweeps 0:5,30:50,45:200,59:1e6. Its pressures are not the slow protocol's.
"$jam" --solid cube --n 40 --seed 2 --quick-sweeps 300 --sweeps 60 --quiet --out "$dir/d" > /dev/null
"$jam" "${args[@]}" --quick-density 0.40 --pressures 0:5,30:50,45:200,59:1e6 --out "$dir/d2" > /dev/null
cmp "$dir/d/packing.json" "$dir/d2/packing.json"
grep -q '"protocol": "dilute"' "$dir/d/summary.json"
if cmp -s <(cut -d, -f2 "$dir/a/curve.csv") <(cut -d, -f2 "$dir/d/curve.csv"); then
  echo "--protocol dilute ran the slow protocol's pressures"
  exit 1
fi

# --pressures: the same ramp as knots (the ramp skipped: 20, then 200 at once, to 1e6 at the
# last sweep) is the same run.
"$jam" "${args[@]}" --pressures 0:20,0:200,59:1e6 --out "$dir/k" > /dev/null
cmp "$dir/a/packing.json" "$dir/k/packing.json"

# The pressure measured along the run: the same packing, and the pressures in the summary.
"$jam" "${args[@]}" --measure-every 20 --out "$dir/m" > /dev/null
cmp "$dir/a/packing.json" "$dir/m/packing.json"
python3 - "$dir/m/summary.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))["pressures"]
assert len(p) == 3 and all(q["measured"] > 0 and q["imposed"] > 0 for q in p), p
PY

# Event chains: certified, the checker agrees, and they are counted in the summary.
"$jam" "${args[@]}" --chains 5 --chain-length 1 --out "$dir/c" > /dev/null
grep -q '"holds": true' "$dir/c/summary.json"
python3 "$checker" "$dir/c/packing.json"
python3 - "$dir/c/summary.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["chains"]
assert c["chains"] == 300 and c["lifts"] > 0 and c["shortened"] == 0, c
PY

# Going on from the packing file with LP steps: denser, certified, and the checker agrees.
"$jam" --from "$dir/a/packing.json" --quick-sweeps 0 --sweeps 0 --lp-steps 3 --quiet --out "$dir/lp" > /dev/null
grep -q '"holds": true' "$dir/lp/summary.json"
python3 "$checker" "$dir/lp/packing.json"
python3 - "$dir/a/summary.json" "$dir/lp/summary.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert b["lp"]["steps"] == 3, b["lp"]
assert b["density"] > a["density"], (a["density"], b["density"])
PY

# A walled packing (a pour's): unit cubes touching each other and the walls of a 2 x 2 x 2 box,
# taken into a periodic cell 1.5 times the box, jammed, certified, and the checker agrees.
python3 - "$dir/box.json" <<'PY'
import json, sys
cube = {"type": "convex_polyhedron",
        "vertices": [[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)],
        "faces": [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]}
eye = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
objects = [{"shape": 0, "position": [x + 0.5, y + 0.5, z + 0.5], "rotation": eye}
           for x in (0, 1) for y in (0, 1) for z in (0, 1)]
json.dump({"format": "phipack-packing", "version": 1, "units": "um",
           "container": {"type": "cuboid", "size": [2, 2, 2]}, "shapes": [cube], "objects": objects},
          open(sys.argv[1], "w"))
PY
"$jam" --from "$dir/box.json" --quick-sweeps 50 --sweeps 20 --protocol slow --ramp-sweeps 0 --quiet --out "$dir/w" > /dev/null
grep -q '"holds": true' "$dir/w/summary.json"
grep -q '"type":"periodic"' "$dir/w/packing.json"
python3 "$checker" "$dir/w/packing.json"

# Plant an overlap through the periodic boundary: object 1 half a cell face beyond object 0's
# image, which only the images can see.
python3 - "$dir/a/packing.json" "$dir/bad.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
a = p["container"]["cell"][0]
o = p["objects"]
o[1]["position"] = [o[0]["position"][k] + a[k] + 0.1 for k in range(3)]
o[1]["rotation"] = o[0]["rotation"]
json.dump(p, open(sys.argv[2], "w"))
PY
if python3 "$checker" "$dir/bad.json" > /dev/null; then echo "checker missed an overlap across the cell"; exit 1; fi

printf '0 0 0\n1 0 0\n0 1 0\n0 0 one\n' > "$dir/typo.txt"
for bad in "--solid sphere" "--n 0" "--protocol slow --final-pressure -1" "--solid cube --hull x.txt" "--from no-such.json" "--hull $dir/typo.txt" \
  "--from $dir/bad.json --sweeps 0" "--lp-strain 0.2" "--chains -1" "--chain-length 0" "--quick-relax 0" "--protocol fast" "--ramp-sweeps 100" "--start-pressure 10" \
  "--pressures 0:20,x" "--pressures 5:1,2:3" "--pressures 0:-1" \
  "--from $dir/box.json --dilate 1"; do
  set +e
  msg=$("$jam" $bad --out "$dir/bad" 2>&1)
  rc=$?
  set -e
  if [ "$rc" -ne 2 ]; then echo "phipack-jam $bad: exit $rc, not 2"; exit 1; fi
  test -n "$msg"
done
echo "phipack-jam: outputs, checker and bad input as expected"
