#!/usr/bin/env bash
# phipack-platform end to end: Scheithauer 2023's scene reproduced and beaten, certified, outputs written,
# and bad scenes refused with a clear error.
set -euo pipefail
exe="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$exe" --out "$dir/out" > "$dir/log"
for f in summary.json plan.md platform-1.json platform-1-top.svg platform-1-side.svg; do test -s "$dir/out/$f"; done
python3 - "$dir/out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
g = {x["name"]: x for x in s["geometries"]}
assert s["certified"] and s["min_distance"] >= s["rho"] - 1e-9, "not certified"
assert g["CG1"]["single_type_max"] >= 450, g["CG1"]
assert g["CG3"]["single_type_max"] >= 221, g["CG3"]
assert min(x["mix_count"] for x in g.values()) >= 109, "equal mix below the paper's 109"
assert s["platforms"] <= 9 and all(x["produced"] >= 988 for x in g.values()), "plan worse than the paper's"
assert all(x["produced"] >= x["demand"] for x in g.values()), "demand not met"
assert 300 <= g["CG1"]["baseline_single_type"] <= 450 and 40 <= g["CG1"]["baseline_mix"] <= 90, "baseline off"
cs = s["cutting_stock"]
if cs is not None:
    assert cs["bound_proven"] and cs["lower_bound"] <= s["platforms"], cs
    assert s["platforms"] <= min(s["greedy_platforms"], cs["rounded_plan_platforms"]), "plan worse than its parts"
print("platform summary checks passed:", s["platforms"], "platforms")
PY
# Every 3MF build plate, read by a reader other than ours (zip + XML), holds the parts of the
# platform's packing file at their placements (3MF: p' = p·M, rows m00 m01 m02 / … / m30 m31 m32).
if ls "$dir/out"/platform-*.3mf > /dev/null 2>&1; then
python3 - "$dir/out" <<'PY'
import glob, json, sys, zipfile
import xml.etree.ElementTree as ET
ns = {"m": "http://schemas.microsoft.com/3dmanufacturing/core/2015/02"}
checked = 0
for path in sorted(glob.glob(sys.argv[1] + "/platform-*.3mf")):
    packing = json.load(open(path[:-4] + ".json"))
    with zipfile.ZipFile(path) as z:
        model = ET.fromstring(z.read("3D/3dmodel.model"))
    assert model.get("unit") == "millimeter", model.get("unit")
    meshes = {o.get("id"): o for o in model.findall("m:resources/m:object", ns)}
    items = model.findall("m:build/m:item", ns)
    objects = packing["objects"]
    assert len(items) == len(objects), (path, len(items), len(objects))
    for item, obj in zip(items, objects):
        mesh = meshes[item.get("objectid")].find("m:mesh", ns)
        assert len(mesh.findall("m:triangles/m:triangle", ns)) > 0
        m = [float(x) for x in item.get("transform").split()]
        t = m[9:12]
        assert max(abs(a - b) for a, b in zip(t, obj["position"])) < 1e-3, (path, t, obj["position"])
        R = obj["rotation"]
        assert max(abs(m[3 * j + i] - R[i][j]) for i in range(3) for j in range(3)) < 1e-5, path
    checked += 1
assert checked >= 4, checked
print("3MF checks passed:", checked, "build plates")
PY
fi
# The independent checker (support functions, separating slabs) agrees on the mixed platform and
# the plan's last platform.
tools=$(dirname "$0")/../../examples/tools
mixed=$(python3 -c "import json,sys; b=json.load(open(sys.argv[1]))['boards']; print(next(x['file'] for x in b if x['name']=='mix'))" "$dir/out/summary.json")
python3 "$tools/check_platform.py" "$mixed" --rho 1
python3 "$tools/check_platform.py" "$(ls "$dir/out"/platform-*.json | sort -V | tail -1)" --rho 1
# ... and fails on a platform with one part moved half a millimetre towards its neighbour.
python3 - "$mixed" "$dir/moved.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
a, b = p["objects"][0], p["objects"][1]
d = [b["position"][i] - a["position"][i] for i in range(3)]
n = sum(x * x for x in d) ** 0.5
a["position"] = [a["position"][i] + 0.5 * d[i] / n for i in range(3)]
json.dump(p, open(sys.argv[2], "w"))
PY
if python3 "$tools/check_platform.py" "$dir/moved.json" --rho 1 > /dev/null; then
  echo "the checker passed a platform with two parts closer than rho"
  exit 1
fi
# Prisms and polyhedra (here a hull of points) plan and certify too.
cat > "$dir/prisms.json" <<'JSON'
{"platform": {"x": 60, "y": 40, "height": 30}, "rho": 1,
 "components": [{"name": "hex", "shape": "prism", "sides": 6, "diameter": 5, "length": 8, "demand": 300},
                {"name": "tilted", "shape": "prism", "sides": 4, "diameter": 4, "length": 6, "inclination_deg": 20, "demand": 200},
                {"name": "wedge", "shape": "polyhedron", "points": [[0,0,0],[5,0,0],[0,4,0],[5,4,0],[0,0,3],[5,0,3]], "demand": 150}]}
JSON
"$exe" --scene "$dir/prisms.json" --out "$dir/prisms" > "$dir/prisms.log"
python3 - "$dir/prisms/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["certified"], "prism platforms not certified"
assert all(g["produced"] >= g["demand"] for g in s["geometries"]), "demand not met"
print("prism scene:", s["platforms"], "platforms, certified")
PY
python3 "$tools/check_platform.py" "$dir/prisms/platform-1.json" --rho 1
# A union (a mushroom: stem, cap and a hexagonal lug turned on its side), tilted 10°, plans and
# certifies by its pieces; the checker agrees.
cat > "$dir/union.json" <<'JSON'
{"platform": {"x": 60, "y": 40, "height": 50}, "rho": 1,
 "components": [{"name": "mushroom", "shape": "union", "inclination_deg": 10, "demand": 100,
                 "members": [{"shape": "cylinder", "diameter": 3, "length": 8},
                             {"shape": "cylinder", "diameter": 7, "length": 2, "position": [0, 0, 5]},
                             {"shape": "prism", "sides": 6, "diameter": 4, "length": 3, "position": [1.5, 0, -2.5],
                              "rotation_deg": [0, 90, 0]}]},
                {"name": "pin", "diameter": 2, "length": 6, "demand": 100}]}
JSON
"$exe" --scene "$dir/union.json" --out "$dir/union" > "$dir/union.log"
python3 - "$dir/union/summary.json" "$dir/union/platform-1.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["certified"], "union platforms not certified"
assert all(g["produced"] >= g["demand"] for g in s["geometries"]), "demand not met"
p = json.load(open(sys.argv[2]))
assert any(sh["type"] == "union" and len(sh["members"]) == 3 for sh in p["shapes"]), "no union in the packing file"
print("union scene:", s["platforms"], "platforms, certified")
PY
python3 "$tools/check_platform.py" "$dir/union/platform-1.json" --rho 1
# Random scenes (unions of randomly placed members, prisms, hulls, inclinations, orientations):
# every run certified, and the checker agrees on the first two platforms of each.
python3 "$(dirname "$0")/platform_fuzz.py" "$exe" "$tools/check_platform.py" "$dir/fuzz" 0 5 2
bad() {
  echo "$1" > "$dir/bad.json"
  set +e
  msg=$("$exe" --scene "$dir/bad.json" --out "$dir/bad" 2>&1 > /dev/null)
  rc=$?
  set -e
  test "$rc" -eq 2
  echo "$msg" | grep -qi "$2"
  echo "refused: $msg"
}
bad '{"rho": -1, "components": [{"length": 10, "diameter": 3}]}' rho
bad '{"components": [{"length": 10, "diameter": 3, "demand": 10.5}]}' "whole number"
bad '{"platform": {"x": 20, "y": 20}, "components": [{"length": 10, "diameter": 30}]}' larger
bad '{"components": "none"}' components
bad '{"components": [{"shape": "prism", "sides": 2, "length": 5, "diameter": 3}]}' sides
bad '{"components": [{"shape": "union", "members": [{"shape": "union"}]}]}' convex
bad '{"components": [{"shape": "union"}]}' members
# Keys the format does not know are named, with the nearest known key, never planned as defaults.
bad '{"components": [{"name": "c", "shape": "cylinder", "radius": 2, "height": 5, "demand": 5}]}' "'radius' (nearest known"
bad '{"components": [{"name": "c", "diameter": 2, "lenght": 5}]}' "'lenght' (nearest known: 'length')"
bad '{"platfrom": {"x": 50}, "components": [{"diameter": 2, "length": 5}]}' "platfrom"
bad '{"platform": {"x": 50, "z": 9}, "components": [{"diameter": 2, "length": 5}]}' "platform: unknown key 'z'"
bad '{"components": [{"shape": "union", "members": [{"shape": "cylinder", "diameter": 2, "length": 3, "demand": 4}]}]}' "member 1: unknown key 'demand'"
bad '{"components": [{"diameter": "3", "length": 5}]}' "number"
bad '{"components": [{"shape": 7, "diameter": 3, "length": 5}]}' "scene"
bad '{"components": [' "scene file"
echo "platform CLI: all good"
