#!/usr/bin/env bash
# HOOMD-blue's GSD both ways (examples/tools/gsd_packing.py): a phipack-jam packing through GSD
# and back is the same packing, bit for bit, with the same certificate; a frame written by
# gsd.hoomd itself (a sheared box, octahedra, quaternions) is read with HOOMD's conventions,
# certified by phipack-certify, and refused with the pair named once one particle is moved into
# its neighbour, and continued by phipack-jam --from; shapes GSD cannot hold are refused with a
# sentence.
set -euo pipefail
certify="$1"
jam="$2"
tool="$3"
py=/usr/bin/python3  # Debian's python3-gsd imports under Debian's interpreter
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

"$jam" --solid octahedron --n 30 --seed 2 --quick-sweeps 300 --sweeps 60 --protocol slow --ramp-sweeps 0 --quiet --out "$dir/jam" > /dev/null
"$py" "$tool" to-gsd "$dir/jam/packing.json" "$dir/jam.gsd" > /dev/null
"$py" "$tool" to-packing "$dir/jam.gsd" "$dir/back.json" | grep -q "exact"
"$py" - "$dir/jam/packing.json" "$dir/back.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert a["container"] == b["container"], "cell"
for x, y in zip(a["objects"], b["objects"]):
    assert max(abs(p - q) for p, q in zip(x["position"], y["position"])) <= 1e-12, (x, y)
    assert x["rotation"] == y["rotation"]
PY
# The same certificate, to the last digit.
"$certify" --json "$dir/jam/packing.json" | grep -v '"file"' > "$dir/a.cert"
"$certify" --json "$dir/back.json" | grep -v '"file"' > "$dir/b.cert"
cmp "$dir/a.cert" "$dir/b.cert"

# A frame of HOOMD-blue's own: two octahedra (vertices at ±1 on the axes) in a sheared box, the
# second turned 45° about z (q = (cos 22.5°, 0, 0, sin 22.5°)), 2.5 apart along x: they hold.
"$py" - "$dir" <<'PY'
import json, math, sys
import gsd.hoomd
d = sys.argv[1]
octa = {"type": "ConvexPolyhedron", "rounding_radius": 0,
        "vertices": [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]}
for name, second in {"hoomd": [1.25, 0, 0], "moved": [0.2, 0, 0]}.items():
    s = gsd.hoomd.Snapshot()
    s.configuration.box = [8, 7, 6, 0.3, -0.2, 0.1]
    s.particles.N = 2
    s.particles.types = ["octahedron"]
    s.particles.typeid = [0, 0]
    s.particles.position = [[-1.25, 0, 0], second]
    h = math.pi / 8
    s.particles.orientation = [[1, 0, 0, 0], [math.cos(h), 0, 0, math.sin(h)]]
    s.particles.type_shapes = [octa]
    with gsd.hoomd.open(f"{d}/{name}.gsd", "wb") as f:
        f.append(s)
PY
"$py" "$tool" to-packing "$dir/hoomd.gsd" "$dir/hoomd.json" > /dev/null
"$py" - "$dir/hoomd.json" <<'PY'
import json, math, sys
p = json.load(open(sys.argv[1]))
# HOOMD's box: a = (Lx, 0, 0), b = (xy Ly, Ly, 0), c = (xz Lz, yz Lz, Lz).
cell = p["container"]["cell"]
expect = [[8, 0, 0], [0.3 * 7, 7, 0], [-0.2 * 6, 0.1 * 6, 6]]
assert all(abs(cell[i][k] - expect[i][k]) < 1e-6 for i in range(3) for k in range(3)), cell
# R(q) for 45° about z: x → (cos 45°, sin 45°, 0).
r = p["objects"][1]["rotation"]
c = math.cos(math.pi / 4)
assert abs(r[0][0] - c) < 1e-7 and abs(r[1][0] - c) < 1e-7 and abs(r[0][1] + c) < 1e-7 and abs(r[2][2] - 1) < 1e-7, r
assert len(p["shapes"][0]["faces"]) == 8
PY
"$certify" "$dir/hoomd.json" | grep -q "^holds:"
# ... and continued by phipack-jam.
"$jam" --from "$dir/hoomd.json" --quick-sweeps 50 --sweeps 20 --protocol slow --ramp-sweeps 0 --quiet --out "$dir/continued" > /dev/null
grep -q '"holds": true' "$dir/continued/summary.json"
"$py" "$tool" to-packing "$dir/moved.gsd" "$dir/moved.json" > /dev/null
set +e
out=$("$certify" "$dir/moved.json")
rc=$?
set -e
test "$rc" -eq 1
echo "$out" | grep -q "DOES NOT HOLD: objects 0 and 1"

# A frame changed after our chunks were written is read from its own numbers.
"$py" - "$dir/jam.gsd" "$dir/changed.gsd" <<'PY'
import sys
import gsd.hoomd
with gsd.hoomd.open(sys.argv[1], "rb") as t:
    s = t[0]
s.particles.position[0][0] += 0.5
with gsd.hoomd.open(sys.argv[2], "wb") as f:
    f.append(s)
PY
if "$py" "$tool" to-packing "$dir/changed.gsd" "$dir/changed.json" | grep -q "exact"; then
  echo "a changed frame was read from stale chunks"; exit 1
fi
# What GSD cannot hold is refused with a sentence.
"$py" - "$dir/jam/packing.json" "$dir/cylinder.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
p["shapes"][0] = {"type": "cylinder", "radius": 0.3, "length": 1}
json.dump(p, open(sys.argv[2], "w"))
PY
msg=$("$py" "$tool" to-gsd "$dir/cylinder.json" "$dir/no.gsd" 2>&1 || true)
echo "$msg" | grep -q "gsd_packing: shape 0 is a cylinder"
echo "gsd_cli: all checks passed"
