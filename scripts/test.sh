#!/usr/bin/env bash
# Builds everything (library checks, tests, examples, benchmarks), runs the tests with ctest, then
# installs phipack into a temporary prefix and builds an outside project against it (the library,
# phipack::pour called as one function, and phipack::platform).
# Usage: scripts/test.sh            (from the repository root; BUILD_DIR overrides ./build)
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
cmake -S tests/packaging -B "$build/packaging" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build/packaging" > /dev/null
"$build/packaging/consumer"
"$build/packaging/consumer-pour"
"$build/packaging/consumer-platform"
