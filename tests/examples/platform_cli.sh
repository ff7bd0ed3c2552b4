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
print("platform summary checks passed:", s["platforms"], "platforms")
PY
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
echo "platform CLI: all good"
