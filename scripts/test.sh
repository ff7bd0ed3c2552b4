#!/usr/bin/env bash
# Builds everything (library checks, tests, examples, benchmarks), runs the tests with ctest, then
# installs phipack into a temporary prefix and builds two outside projects against it (the core
# alone, with NLopt, nlohmann-json and pkg-config hidden; the components phipack::pour, called as
# one function, and phipack::platform). Then the tests again, built with
# Clang under AddressSanitizer and UndefinedBehaviorSanitizer (ctest -LE slow), and each libFuzzer
# target for FUZZ_SECONDS (default 60) from its seed corpus (scripts/fuzz.sh).
# Usage: scripts/test.sh            (from the repository root; BUILD_DIR overrides ./build,
#                                    SANITIZE_BUILD_DIR ./build-sanitize; FUZZ_SECONDS=0 skips the fuzzers)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh   # installs the Debian packages on a fresh machine; a no-op after that
build=${BUILD_DIR:-build}
jobs=$(nproc)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs"

prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > /dev/null
# The core alone, with the optional dependencies hidden: it must need none of them.
cmake -S tests/packaging -B "$build/packaging" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_DISABLE_FIND_PACKAGE_NLopt=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON > /dev/null
cmake --build "$build/packaging" > /dev/null
"$build/packaging/consumer"
cmake -S tests/packaging/components -B "$build/packaging-components" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build/packaging-components" > /dev/null
"$build/packaging-components/consumer-pour"
"$build/packaging-components/consumer-platform"

san=${SANITIZE_BUILD_DIR:-build-sanitize}
cmake -S . -B "$san" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPHIPACK_SANITIZE=ON \
  -DPHIPACK_BUILD_FUZZERS=ON -DPHIPACK_BUILD_EXAMPLES=OFF -DPHIPACK_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build "$san" -j "$jobs" --target phipack-tests
ctest --test-dir "$san" --output-on-failure -j "$jobs" -LE slow
fuzz_seconds=${FUZZ_SECONDS:-60}
if [ "$fuzz_seconds" -gt 0 ]; then BUILD_DIR="$san" bash scripts/fuzz.sh "$fuzz_seconds"; fi
