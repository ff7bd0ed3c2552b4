// phipack::pour: the pouring of polyhedral powder into a cuboid of Z. Duriagina et al.,
// "Optimized Packing Titanium Alloy Powder Particles", Computation 11(2):22, 2023 — the
// umbrella header of the phipack::pour target (link phipack::pour; needs NLopt and nlohmann-json).
#pragma once

#include "phipack/pour/active_layer.hpp"
#include "phipack/pour/checkpoint.hpp"
#include "phipack/pour/drop.hpp"
#include "phipack/pour/duriagina2023.hpp"
#include "phipack/pour/options.hpp"
#include "phipack/pour/pile.hpp"
#include "phipack/pour/pouring.hpp"
#include "phipack/pour/result.hpp"
#include "phipack/pour/settle.hpp"
#include "phipack/pour/shape_types.hpp"
