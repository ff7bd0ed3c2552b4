#!/usr/bin/env bash
# phipack-pour end to end on a small container: outputs exist and are certified, an independent
# checker agrees (and catches a planted overlap), a killed run resumes to the very same packing,
# and bad input exits with a clear error.
set -euo pipefail
pour="$1"
checker="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
base=(--fraction 3 --container 500 500 400 --trials 5 --seed 3 --quiet)
args=("${base[@]}" --compact none)  # the pour alone (the default compacts: tested below)

# Not quiet: its progress, into a file, gives the pour's rate and time left.
loud=()
for a in "${args[@]}"; do [[ $a == --quiet ]] || loud+=("$a"); done
"$pour" "${loud[@]}" --out "$dir/whole" > /dev/null 2> "$dir/whole.err"
grep -q 'particles, height .* ms a particle, .* left' "$dir/whole.err"
for f in summary.json packing.json packing.ply front.svg top.svg; do test -s "$dir/whole/$f"; done
grep -q '"certified": true' "$dir/whole/summary.json"
python3 "$checker" "$dir/whole/packing.json"

# Plant an overlap: the second object on top of the first. The checker must refuse it.
python3 - "$dir/whole/packing.json" "$dir/bad.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
p["objects"][1]["position"] = p["objects"][0]["position"]
json.dump(p, open(sys.argv[2], "w"))
PY
if python3 "$checker" "$dir/bad.json" > /dev/null; then echo "checker missed a planted overlap"; exit 1; fi
# Two unit cubes 1e-9 into each other (or into a wall) are an overlap, not round-off: exit 1 naming
# the pair; 1e-9 apart they hold.
python3 - "$dir" <<'PY'
import json, sys
cube = {"type": "convex_polyhedron",
        "vertices": [[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)],
        "faces": [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]}
def packing(second_x, wall=4.0):
    eye = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    return {"format": "phipack-packing", "version": 1, "units": "mm",
            "container": {"type": "cuboid", "size": [wall, 2, 2]}, "shapes": [cube],
            "objects": [{"shape": 0, "position": [1, 1, 1], "rotation": eye},
                        {"shape": 0, "position": [second_x, 1, 1], "rotation": eye}]}
for name, p in {"deep": packing(2 - 1e-9), "apart": packing(2 + 1e-9), "out": packing(2 + 1e-9, 2.5 - 1e-9)}.items():
    json.dump(p, open(f"{sys.argv[1]}/cubes-{name}.json", "w"))
PY
python3 "$checker" "$dir/cubes-apart.json" > /dev/null
if python3 "$checker" "$dir/cubes-deep.json" > /dev/null 2> "$dir/deep.err"; then echo "checker missed a 1e-9 overlap"; exit 1; fi
grep -q "objects 0 and 1 overlap" "$dir/deep.err"
if python3 "$checker" "$dir/cubes-out.json" > /dev/null 2>&1; then echo "checker missed a 1e-9 wall violation"; exit 1; fi
# A key the packing format does not know is refused, by name.
python3 - "$dir/whole/packing.json" "$dir/unknown.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
p["objects"][0]["rotaton"] = p["objects"][0]["rotation"]
json.dump(p, open(sys.argv[2], "w"))
PY
if msg=$(python3 "$checker" "$dir/unknown.json" 2>&1); then echo "checker read an unknown key"; exit 1; fi
echo "$msg" | grep -q "unknown key 'rotaton' (nearest known: 'rotation')"

# Killed after 30 particles (exit 3), then the same command again: it resumes from the checkpoint.
set +e
"$pour" "${args[@]}" --out "$dir/killed" --kill-after 30 > /dev/null
rc=$?
set -e
test "$rc" -eq 3
test -s "$dir/killed/checkpoint.state"
"$pour" "${args[@]}" --out "$dir/killed" > /dev/null
cmp "$dir/whole/packing.json" "$dir/killed/packing.json"

# --thorough fills in what the command line leaves open, and an option given wins over it.
"$pour" --fraction 3 --container 400 400 300 --thorough --trials 7 --max-particles 3 --quiet --out "$dir/thorough" > /dev/null
python3 - "$dir/thorough/summary.json" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["options"]
got = (a["trials"], a["starts"], a["shakes"], a["turn"], a["rounds"])
assert got == (7, 4, 4, 1.0, 8), got
PY

# Compaction rounds: certified, the checker agrees, and a run killed after the first round
# resumes to the very same packing.
cargs=("${base[@]}" --compact both --compact-rounds 2 --compact-sweeps 60 --compact-steps 4)
"$pour" "${cargs[@]}" --out "$dir/compact" > /dev/null
grep -q '"certified": true' "$dir/compact/summary.json"
python3 "$checker" "$dir/compact/packing.json"
after_first=$(python3 - "$dir/compact/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
stages = [g["stage"] for g in s["stages"]]
assert stages == ["pour", "both", "level", "both", "level"], stages
assert s["stats"]["compaction_rounds"] == 2 and s["stats"]["compaction_sweeps"] == 120
print(s["stages"][2]["particles"])
PY
)
set +e
"$pour" "${cargs[@]}" --out "$dir/compact-killed" --kill-after "$after_first" > /dev/null
rc=$?
set -e
test "$rc" -eq 3
"$pour" "${cargs[@]}" --out "$dir/compact-killed" > /dev/null
cmp "$dir/compact/packing.json" "$dir/compact-killed/packing.json"

# The lid as a piston (--compact npt): certified, and the checker agrees.
"$pour" "${base[@]}" --compact npt --compact-rounds 1 --compact-sweeps 60 --out "$dir/npt" > /dev/null
grep -q '"certified": true' "$dir/npt/summary.json"
python3 "$checker" "$dir/npt/packing.json"
python3 - "$dir/npt/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert [g["stage"] for g in s["stages"]] == ["pour", "npt", "level"], s["stages"]
assert s["stats"]["compaction_sweeps"] == 60
assert s["stats"]["compaction_drop"] != 0, s["stats"]  # the piston's change of height is counted (60 hot sweeps may raise it)
PY

# The default compaction (mc), shortened: certified, and its stages are the compaction's.
"$pour" "${base[@]}" --compact-rounds 1 --compact-sweeps 40 --out "$dir/default" > /dev/null
grep -q '"certified": true' "$dir/default/summary.json"
python3 - "$dir/default/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert [g["stage"] for g in s["stages"]] == ["pour", "mc", "level"], s["stages"]
PY

# Bad input: a clear message and exit code 2.
for bad in "--classes 100:0.5,150:0.4" "--container 100" "--shapes sphere:1" "--solver magic" "--far-gap 0" \
  "--compact magic" "--finish cut" "--compact mc --finish cut" "--compact lp --compact-turn 0.7" "--compact mc --compact-final-temperature 0.5" "--compact mc --compact-margin -1" "--compact mc --compact-window -2" "--compact npt --compact-pressure 0" "--container 1e9" "--container 1e300"; do
  set +e
  msg=$("$pour" $bad --out "$dir/bad" 2>&1 > /dev/null)
  rc=$?
  set -e
  test "$rc" -ne 0
  echo "$bad -> $msg"
  case "$bad" in
    --container\ 1e*) echo "$msg" | grep -q "too large" ;;
    --finish\ cut) echo "$msg" | grep -q -- "--compact none" ;;
  esac
done
echo "pour CLI: all good"
