#!/usr/bin/env bash
# Many seeds of one pour, each certified twice: by the run's own certificate (phipack::certify,
# the proven lower bounds) and by the independent separating-axis checker
# (examples/tools/check_packing.py, exit 1 on any penetration above the coordinates' round-off).
# Prints one table row per seed (particles, filling factor, the least proven distance, the
# checker's largest penetration) and a closing line with how many of each held.
# Usage: scripts/pour_seeds.sh [FIRST LAST [phipack-pour options…]]
#   default: seeds 1 to 40 of --fraction 3 --container 1000, two runs at a time (nproc), into
#   out/pour-seeds/seed-K. Run by hand (about 15 minutes on two cores), not a test.
set -euo pipefail
cd "$(dirname "$0")/.."
first=${1:-1}
last=${2:-40}
shift $(($# >= 2 ? 2 : $#))
options=("$@")
if [ ${#options[@]} -eq 0 ]; then options=(--fraction 3 --container 1000); fi
build=${BUILD_DIR:-build}
out=${OUT_DIR:-out/pour-seeds}
cmake --build "$build" -j "$(nproc)" --target phipack-pour > /dev/null
mkdir -p "$out"
one() {  # seed → its row (the run, then the checker)
  local seed=$1 dir="$out/seed-$1"
  "$build/examples/phipack-pour" "${options[@]}" --seed "$seed" --out "$dir" --fresh --quiet > "$dir.log" 2>&1 || true
  local check rc=0
  check=$(python3 examples/tools/check_packing.py "$dir/packing.json" 2>&1) || rc=$?
  python3 - "$dir/summary.json" "$seed" "$rc" "$check" <<'PY'
import json, re, sys
s = json.load(open(sys.argv[1]))
seed, rc, check = sys.argv[2], int(sys.argv[3]), sys.argv[4]
m = re.search(r"largest penetration ([0-9.e+-]+)", check)
print(f"| {seed} | {s['particles']} | {100 * s['filling_factor']:.2f} % | {s['min_proven_distance']:.3e} | "
      f"{s['max_overlap']:.1e} | {'yes' if s['certified'] else 'NO'} | {m.group(1) if m else '?'} | "
      f"{'holds' if rc == 0 else 'FAILS'} |")
PY
}
export -f one
export build out
export OPTIONS="${options[*]}"
echo "phipack-pour ${options[*]}, seeds $first to $last"
echo
echo "| seed | particles | filling factor | least proven distance (µm) | max overlap (µm) | certified | checker: largest penetration (µm) | checker |"
echo "|---:|---:|---:|---:|---:|---|---:|---|"
seq "$first" "$last" | xargs -P "$(nproc)" -I{} bash -c 'options=($OPTIONS); one {}' | sort -t'|' -k2 -n | tee "$out/table.md"
held=$(grep -c "| yes |.*| holds |" "$out/table.md" || true)
echo
echo "$held of $((last - first + 1)) seeds certified and held by the checker"
