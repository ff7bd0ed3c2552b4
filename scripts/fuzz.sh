#!/usr/bin/env bash
# Runs each libFuzzer target of tests/fuzz for SECONDS (default 60) from its seed corpus, in a
# build made with Clang, AddressSanitizer and UndefinedBehaviorSanitizer. A failed contract or a
# sanitizer report ends with a non-zero exit and the input saved as FUZZ_DIR/crash-*.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   (BUILD_DIR overrides ./build-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
# A fixed seed (FUZZ_SEED, default 1) makes each run explore the same inputs, so a red run is the
# change's and not chance's; FUZZ_SEED=0 draws one (libFuzzer's own), for exploring by hand.
seed=${FUZZ_SEED:-1}
shift || true
build=${BUILD_DIR:-build-sanitize}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(signed_distance ray_cast from_points scene_file checkpoint)
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPHIPACK_SANITIZE=ON \
  -DPHIPACK_BUILD_FUZZERS=ON -DPHIPACK_BUILD_EXAMPLES=OFF -DPHIPACK_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/phipack-fuzz-}"
for t in "${targets[@]}"; do
  work="$build/fuzz/$t"
  mkdir -p "$work/corpus"
  cp -n tests/fuzz/corpus/"$t"/* "$work/corpus/" 2> /dev/null || true
  echo "fuzz: $t for ${seconds} s"
  "$build/tests/fuzz/phipack-fuzz-$t" -max_total_time="$seconds" -seed="$seed" -timeout=20 -rss_limit_mb=4096 \
    -artifact_prefix="$work/" -print_final_stats=1 "$work/corpus" 2>&1 | grep -E "^#[0-9]+ +(DONE|INITED)|stat::number_of_executed_units|contract failed|ERROR|SUMMARY" || true
  found=$(find "$work" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | head -n 3)
  if [ -n "$found" ]; then
    echo "fuzz: $t found an input that breaks its contract: $found"
    exit 1
  fi
done
echo "fuzz: all targets ran ${seconds} s each without a finding"
