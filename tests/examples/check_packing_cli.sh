#!/usr/bin/env bash
# The independent checker on every shape of the packing format: hand-made files whose truth is
# known by construction (exit 0 apart, 1 overlapping or outside, 2 unreadable), and the build
# platform's cylinder files (apart by its ρ, so 0).
# Usage: check_packing_cli.sh CHECKER PHIPACK-PLATFORM
set -euo pipefail
checker="$1"
platform="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
python3 - "$dir" <<'PY'
import json, math, sys
d = sys.argv[1]
I = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
c, s = math.cos(math.pi / 2), math.sin(math.pi / 2)
X90 = [[1, 0, 0], [0, c, -s], [0, s, c]]
box = {"type": "cuboid", "size": [10, 10, 10]}
cylinder = {"type": "cylinder", "radius": 0.5, "length": 3}
sphere = {"type": "sphere", "radius": 1}
oblique = {"type": "oblique_cylinder", "radius": 0.5, "height": 2, "shear": [1, 0]}
cube = {"type": "convex_polyhedron", "vertices": [[x, y, z] for x in (-.5, .5) for y in (-.5, .5) for z in (-.5, .5)],
        "faces": [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]}
dumbbell = {"type": "union", "members": [{"shape": sphere, "position": [0, 0, -1], "rotation": I},
                                          {"shape": sphere, "position": [0, 0, 1], "rotation": I}]}
def write(name, shapes, objects, container=box):
    json.dump({"format": "phipack-packing", "version": 1, "units": "mm", "container": container, "shapes": shapes,
               "objects": [{"shape": k, "position": p, "rotation": r} for k, p, r in objects]},
              open(f"{d}/{name}.json", "w"))
# 1: two crossed cylinders whose axes are 0.9 apart (radii 0.5 + 0.5): overlapping by 0.1.
write("1-cylinders-overlapping", [cylinder], [(0, [5, 5, 5], I), (0, [5.9, 5, 5], X90)])
# 0: the same 1e-4 farther than touching.
write("0-cylinders-apart", [cylinder], [(0, [5, 5, 5], I), (0, [6.0001, 5, 5], X90)])
# 0: two spheres touching, and an oblique cylinder (top disc centred at (7.5, 7, 6), radius 0.5)
# with a sphere 0.082 beyond its rim point (8, 7, 6).
write("0-spheres-and-oblique-cylinder", [sphere, oblique],
      [(0, [2, 2, 2], I), (0, [4, 2, 2], I), (1, [7, 7, 5], I), (0, [8.6, 7, 6.9], I)])
# 1: the sphere 0.051 into that rim.
write("1-oblique-cylinder-and-sphere", [sphere, oblique], [(1, [7, 7, 5], I), (0, [8.9, 7, 6.3], I)])
# 1: a sphere 1e-6 into a cube's face; 0: 1e-9 short of it.
write("1-sphere-into-cube", [sphere, cube], [(0, [5, 5, 5], I), (1, [6.5 - 1e-6, 5, 5], I)])
write("0-sphere-short-of-cube", [sphere, cube], [(0, [5, 5, 5], I), (1, [6.5 + 1e-9, 5, 5], I)])
# A union of two balls (at z = ±1 about its position): 0 beside a cube, 1 with the cube in its upper ball.
write("0-union-beside-cube", [dumbbell, cube], [(0, [5, 5, 5], I), (1, [6.5, 5, 5], I)])
write("1-union-and-cube", [dumbbell, cube], [(0, [5, 5, 5], I), (1, [6.3, 5, 6], I)])
# 1: a sphere through the wall x = 0; 0: an oblique cylinder inside an open box (no lid).
write("1-sphere-outside", [sphere], [(0, [0.9, 5, 5], I)])
write("0-open-box", [oblique], [(0, [5, 5, 9.5], I)], {"type": "cuboid", "size": [10, 10, 10], "lid": False})
# 1: two spheres overlapping across a periodic cell's face.
write("1-periodic-spheres", [sphere], [(0, [0.5, 2, 2], I), (0, [3.4, 2, 2], I)],
      {"type": "periodic", "cell": [[4, 0, 0], [0, 4, 0], [0, 0, 4]]})
write("0-periodic-spheres", [sphere], [(0, [0.5, 2, 2], I), (0, [2.5, 2, 2], I)],
      {"type": "periodic", "cell": [[4, 0, 0], [0, 4, 0], [0, 0, 4]]})
PY
# 2: an unknown key, named with the nearest known one.
sed 's/"radius": 0.5, "length"/"radius": 0.5, "lenght"/' "$dir/0-cylinders-apart.json" > "$dir/2-unknown-key.json"
failed=0
for f in "$dir"/[012]-*.json; do
  want=$(basename "$f" | cut -c1)
  rc=0
  python3 "$checker" "$f" > "$dir/out" 2>&1 || rc=$?
  if [ "$rc" != "$want" ]; then
    echo "FAIL $(basename "$f"): exit $rc, expected $want"; cat "$dir/out"; failed=1
  else
    echo "ok   $(basename "$f"): exit $rc: $(tail -1 "$dir/out")"
  fi
done
grep -q "nearest known: 'length'" <(python3 "$checker" "$dir/2-unknown-key.json" 2>&1 || true) || { echo "FAIL: key not named"; failed=1; }
# The build platform's files: cylinders, apart by ρ = 1 mm.
"$platform" --out "$dir/platform" > /dev/null
first=$(ls "$dir"/platform/platform-*.json | sort -V | head -1)
last=$(ls "$dir"/platform/platform-*.json | sort -V | tail -1)
for f in "$first" "$last"; do
  python3 "$checker" "$f" || { echo "FAIL: $f"; failed=1; }
done
exit $failed
