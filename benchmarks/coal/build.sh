#!/usr/bin/env bash
# Builds coal (coal-library/coal, pinned below) from its sources and the harness
# signed_distance_coal.cpp against it, for the measurement in docs/benchmarks.md only: coal is
# never a dependency of phipack. Needs Eigen, Boost's headers and Google Benchmark
# (scripts/setup.sh installs them) and network access for the clone.
#   bash benchmarks/coal/build.sh [OUT] [COAL_SOURCE]   (OUT defaults to /tmp/phipack-coal)
#   OUT/phipack-vs-coal --benchmark_enable_random_interleaving=true --benchmark_repetitions=15 \
#       --benchmark_min_time=0.2 --benchmark_report_aggregates_only=true
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-/tmp/phipack-coal}
commit=cf759661577134b527455e5a09c050fd8684d1df
src=${2:-$out/coal}
mkdir -p "$out"
if [ ! -d "$src/src" ]; then
  git clone --quiet https://github.com/coal-library/coal "$src"
  git -C "$src" checkout --quiet "$commit"
fi
# The headers coal's CMake would generate, reduced to what a static build needs.
mkdir -p "$out/gen/coal"
printf '#pragma once\n#define COAL_DLLAPI\n#define COAL_LOCAL\n' >"$out/gen/coal/config.hh"
printf '#pragma once\n#define COAL_DEPRECATED\n#define COAL_DEPRECATED_MESSAGE(msg)\n' >"$out/gen/coal/deprecated.hh"
printf '#pragma once\n#define COAL_WARNING(msg)\n' >"$out/gen/coal/warning.hh"
flags=(-std=c++17 -O3 -DNDEBUG -I"$out/gen" -I"$src/include" -I"$src/src" -I/usr/include/eigen3)
# What ComputeDistance on two Convex<Triangle> links against: no octrees, mesh loaders,
# serialisation, broad phase or contact patches.
mkdir -p "$out/obj"
for f in "$src"/src/*.cpp "$src"/src/*/*.cpp; do
  case "$f" in *octree* | *mesh_loader* | *serialization* | *broadphase* | *contact_patch*) continue ;; esac
  o="$out/obj/$(basename "$(dirname "$f")")_$(basename "$f" .cpp).o"
  [ -f "$o" ] || echo "$f $o"
done | COAL_FLAGS="${flags[*]}" xargs -r -P "$(nproc)" -n 2 sh -c 'g++ $COAL_FLAGS -c "$0" -o "$1"'
ar rcs "$out/libcoal-part.a" "$out"/obj/*.o
g++ -std=c++20 -O3 -DNDEBUG "${flags[@]:1}" -I"$root/include" -I"$root/benchmarks" -I"$root/tests" \
  "$here/signed_distance_coal.cpp" "$out/libcoal-part.a" -lqhull_r -lbenchmark_main -lbenchmark -lpthread \
  -o "$out/phipack-vs-coal"
echo "$out/phipack-vs-coal"
