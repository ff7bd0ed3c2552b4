// phipack::platform: the regular-sectional (lattice) arrangement of cylinders on a 3D printer's
// build platform of U. Scheithauer et al., "Potentials of Numerical Methods for Increasing the
// Productivity of Additive Manufacturing Processes", Ceramics 6:630–650, 2023 — the umbrella
// header of the phipack::platform target (stage 1: lattice.hpp, stage 2: sections.hpp, stage 3:
// plan.hpp; the cutting-stock plan: pricing.hpp, cutting_stock.hpp; the bounding-box baseline;
// scene files need nlohmann-json; 3MF build files in build_file.hpp need lib3mf).
#pragma once

#include "phipack/platform/baseline.hpp"
#include "phipack/platform/build_file.hpp"
#include "phipack/platform/cutting_stock.hpp"
#include "phipack/platform/lattice.hpp"
#include "phipack/platform/place.hpp"
#include "phipack/platform/plan.hpp"
#include "phipack/platform/planner.hpp"
#include "phipack/platform/pricing.hpp"
#include "phipack/platform/scene_file.hpp"
#include "phipack/platform/scheithauer2023.hpp"
#include "phipack/platform/sections.hpp"
