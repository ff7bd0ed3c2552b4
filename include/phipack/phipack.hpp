// phipack: packing 3D objects with phi-functions. The umbrella header; each layer can also be
// included on its own (shapes/, phi/, distance/).
#pragma once

#include "phipack/core/placement.hpp"
#include "phipack/core/rotation.hpp"
#include "phipack/core/types.hpp"
#include "phipack/distance/signed_distance.hpp"
#include "phipack/phi/containment.hpp"
#include "phipack/phi/phi.hpp"
#include "phipack/phi/quasi_phi.hpp"
#include "phipack/phi/separating_plane.hpp"
#include "phipack/phi/union.hpp"
#include "phipack/scene/close_pairs.hpp"
#include "phipack/scene/shape_set.hpp"
#include "phipack/shapes/convex_polyhedron.hpp"
#include "phipack/shapes/convex_shape.hpp"
#include "phipack/shapes/cuboid.hpp"
#include "phipack/shapes/cylinder.hpp"
#include "phipack/shapes/generators.hpp"
#include "phipack/shapes/oblique_cylinder.hpp"
#include "phipack/shapes/pieces.hpp"
#include "phipack/shapes/shape_union.hpp"
#include "phipack/shapes/sphere.hpp"
