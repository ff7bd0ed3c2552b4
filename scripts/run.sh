#!/usr/bin/env bash
# The reference experiments: builds the two example programs and runs them at the papers' sizes,
# printing our figures beside the papers':
#   Scheithauer et al., Ceramics 6 (2023)   phipack-platform: CG1–CG3 on the 102 × 64 mm platform (about a second);
#   Duriagina et al., Computation 11 (2023) phipack-pour: Table 1's three fractions in 2000³ µm with the defaults
#                                           (the pour, then two rounds of Monte Carlo compaction), the pour
#                                           alone (--compact none) and searching harder (about ten minutes).
# Outputs (summary.json, packing.json, PLY, SVG) go to out/platform, out/pour/fraction-N (the
# defaults), out/pour-alone and out/pour-thorough; at the end phipack-certify proves every packing
# file written again, on its own, and the script fails if one does not hold.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh   # installs the Debian packages on a fresh machine; a no-op after that
build=${BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j "$(nproc)" --target phipack-platform phipack-pour phipack-certify
echo "== Scheithauer 2023: lattice sections on the build platform (paper: 450 / 400 / 221 single type, 109 mix, 9 platforms for 988 each)"
"$build/examples/phipack-platform" --out out/platform
echo
echo "== Duriagina 2023: pouring polyhedral powder with the defaults (the pour, then hard-particle Monte Carlo annealed from T 0.3 to 1e-4 over 8000 sweeps, the refilled top once more; paper's Table 2 beside ours)"
# --fresh: these figures always come from a whole run of this build (a checkpoint left by an
# earlier build or other options would otherwise be refused); phipack-pour without it resumes.
"$build/examples/phipack-pour" --fraction 1 2 3 --out out/pour --fresh "$@"
echo
echo "== Duriagina 2023's algorithm alone (--compact none), fractions 1-3"
"$build/examples/phipack-pour" --fraction 1 2 3 --compact none --out out/pour-alone --fresh "$@"
echo
echo "== Duriagina 2023's algorithm searching harder (--compact none --thorough: g 100, four starts, four shakes, turn 1 rad, 8 rounds), fractions 1 and 2"
"$build/examples/phipack-pour" --fraction 1 2 --compact none --thorough --out out/pour-thorough --fresh "$@"
echo
echo "== Every packing file written, certified again by phipack-certify (pairs proven apart, ρ = 1 mm on the platforms)"
status=0
for f in out/platform/platform-*.json out/pour/*/packing.json out/pour-alone/*/packing.json out/pour-thorough/*/packing.json; do
  rho=0
  case "$f" in out/platform/*) rho=1 ;; esac
  if verdict=$("$build/examples/phipack-certify" --rho "$rho" "$f" | tail -1); then echo "$f: $verdict"; else echo "$f: $verdict"; status=1; fi
done
exit $status
