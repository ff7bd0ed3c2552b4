#!/usr/bin/env bash
# The signed distance of two versions of phipack side by side in one process: OLD (a git
# revision) and NEW (a source tree, this one by default), each benchmark interleaved with the
# other's, repetitions' medians and their ratio new/old.
#   bash benchmarks/side_by_side/side_by_side.sh OLD_REV [NEW_TREE] [REPETITIONS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
old_rev=$1
new_tree=$(cd "${2:-$root}" && pwd)
reps=${3:-15}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/old"
git -C "$root" archive "$old_rev" include | tar -x -C "$work/old"
flags=(-std=c++20 -O3 -DNDEBUG -I/usr/include/eigen3 -I"$new_tree/benchmarks" -I"$new_tree/tests")
g++ "${flags[@]}" -I"$work/old/include" -DSIDE='"old"' -Dphipack=phipack_old -Dbench=bench_old -Dref=ref_old \
  -c "$here/signed_distance_ab.cpp" -o "$work/old.o" &
g++ "${flags[@]}" -I"$new_tree/include" -DSIDE='"new"' -c "$here/signed_distance_ab.cpp" -o "$work/new.o"
wait
g++ "$work/old.o" "$work/new.o" -lqhull_r -lbenchmark_main -lbenchmark -lpthread -o "$work/side_by_side"
"$work/side_by_side" --benchmark_enable_random_interleaving=true --benchmark_repetitions="$reps" \
  --benchmark_min_time=0.1 --benchmark_format=json 2>/dev/null | python3 -c '
import collections, json, statistics, sys
times = collections.defaultdict(list)
for b in json.load(sys.stdin)["benchmarks"]:
    if b.get("run_type") == "iteration":
        times[b["run_name"]].append(b["real_time"])
names = {"0/0": "cubes, random pairs", "0/1": "cubes, overlapping only", "0/2": "cubes, separated only",
         "1/0": "20-vertex hulls, random pairs", "1/1": "20-vertex hulls, overlapping only",
         "1/2": "20-vertex hulls, separated only"}
print("%-36s %8s %8s %8s" % ("pairs", "old ns", "new ns", "old/new"))
for key, label in names.items():
    old = statistics.median(times[f"old/signed_distance/{key}"])
    new = statistics.median(times[f"new/signed_distance/{key}"])
    print(f"{label:36s} {old:8.1f} {new:8.1f} {old / new:8.3f}")
'
