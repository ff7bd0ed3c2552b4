#!/usr/bin/env bash
# phipack-certify end to end: it holds on what phipack-pour, phipack-jam and phipack-platform
# write (walled and periodic containers, polyhedra, cylinders, oblique cylinders, unions); a pair
# moved into its neighbour exits 1 naming the pair; a truncated, a non-finite and an
# unknown-key file exit 2 with a sentence; --json says the same for machines.
set -euo pipefail
certify="$1"
pour="$2"
jam="$3"
platform="$4"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

"$pour" --fraction 3 --container 500 500 400 --trials 5 --seed 3 --compact none --quiet --out "$dir/pour" > /dev/null
"$certify" "$dir/pour/packing.json" | grep -q "^holds:"
"$jam" --solid octahedron --n 30 --seed 2 --quick-sweeps 300 --sweeps 60 --protocol slow --ramp-sweeps 0 --quiet --out "$dir/jam" > /dev/null
"$certify" "$dir/jam/packing.json" | grep -q "in a periodic cell"
"$platform" --out "$dir/platform" > /dev/null
for f in "$dir"/platform/platform-*.json; do "$certify" "$f" --rho 1 > /dev/null; done
"$certify" --json "$dir/jam/packing.json" | python3 -c "import json,sys; r=json.load(sys.stdin); assert r['holds'] and r['pairs'] > 0, r"

# The nearest neighbour of the first particle moved into it (their centres made one): exit 1,
# naming the pair.
python3 - "$dir/pour/packing.json" "$dir/deep.json" <<'PY'
import json, math, sys
p = json.load(open(sys.argv[1]))
objs = p["objects"]
a = objs[0]["position"]
b = min(range(1, len(objs)), key=lambda k: math.dist(a, objs[k]["position"]))
objs[b]["position"] = list(a)
json.dump(p, open(sys.argv[2], "w"))
print(b)
PY
set +e
out=$("$certify" "$dir/deep.json")
rc=$?
set -e
test "$rc" -eq 1
echo "$out" | grep -q "DOES NOT HOLD: objects 0 and"

# Bad files: exit 2 and a sentence.
head -c 300 "$dir/pour/packing.json" > "$dir/truncated.json"
python3 - "$dir/pour/packing.json" "$dir" <<'PY'
import json, sys
text = open(sys.argv[1]).read()
p = json.loads(text)
p["objects"][2]["position"][1] = 1e999          # inf once read
open(sys.argv[2] + "/infinite.json", "w").write(json.dumps(p).replace("Infinity", "1e999"))
p = json.loads(text)
p["objects"][1]["rotaton"] = p["objects"][1].pop("rotation")
json.dump(p, open(sys.argv[2] + "/unknown.json", "w"))
PY
for bad in truncated infinite unknown; do
  set +e
  msg=$("$certify" "$dir/$bad.json" 2>&1)
  rc=$?
  set -e
  test "$rc" -eq 2 || { echo "$bad: exit $rc"; exit 1; }
  echo "$msg" | grep -q "phipack-certify: " || { echo "$bad: $msg"; exit 1; }
done
msg=$("$certify" "$dir/unknown.json" 2>&1 || true)
echo "$msg" | grep -q "unknown key 'rotaton' (nearest known: 'rotation')"
msg=$("$certify" "$dir/infinite.json" 2>&1 || true)
echo "$msg" | grep -q "number overflow parsing '1e999'"
echo "certify_cli: all checks passed"
