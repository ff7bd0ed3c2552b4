#!/usr/bin/env bash
# The main job: builds the example programs and runs them at a size that finishes in minutes.
# Until the pouring and platform examples exist this is the tour of phi-function values and
# signed distances for a few placed shapes.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh   # installs the Debian packages on a fresh machine; a no-op after that
build=${BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j "$(nproc)" --target phipack-tour
"$build/examples/phipack-tour"
