#!/usr/bin/env bash
# The main job: builds the example programs and runs them at a size that finishes in minutes.
# Until the pouring and platform examples exist: the tour of phi-function values and signed
# distances, then seed 000's model (3)-(4) for six polyhedra in a box of least volume.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh   # installs the Debian packages on a fresh machine; a no-op after that
build=${BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j "$(nproc)" --target phipack-tour phipack-pack-box
"$build/examples/phipack-tour"
echo
"$build/examples/phipack-pack-box" --count 6 --seed 1
