// phipack: packing 3D objects with phi-functions. The umbrella header of the core (the target
// phipack::phipack): core/, shapes/, distance/, phi/, scene/ and compact/; each header can also be
// included on its own. The headers that need a library of their own are included separately and
// come with their component: nlp/nlopt_backend.hpp (phipack::nlopt), nlp/ipopt_backend.hpp
// (phipack::ipopt), lp/clp_backend.hpp and lp/cbc_backend.hpp (phipack::lp), io/ (phipack::io).
//
// References cited by short name in the headers:
//   Duriagina 2023   Z. Duriagina, A. Pankratov, T. Romanova, I. Litvinchev, J. Bennell, I. Lemishka,
//                    S. Maximov, "Optimized Packing Titanium Alloy Powder Particles", Computation
//                    11(2):22, 2023, doi:10.3390/computation11020022.
//   Scheithauer 2023 U. Scheithauer, T. Romanova, O. Pankratov, E. Schwarzer-Fischer,
//                    M. Schwentenwein, F. Ertl, A. Fischer, "Potentials of Numerical Methods for
//                    Increasing the Productivity of Additive Manufacturing Processes", Ceramics
//                    6:630–650, 2023, doi:10.3390/ceramics6010038.
#pragma once

#include "phipack/compact/cell_lp.hpp"
#include "phipack/compact/compaction.hpp"
#include "phipack/compact/event_chain.hpp"
#include "phipack/compact/monte_carlo.hpp"
#include "phipack/compact/npt.hpp"
#include "phipack/compact/piston.hpp"
#include "phipack/core/placement.hpp"
#include "phipack/core/random.hpp"
#include "phipack/core/rotation.hpp"
#include "phipack/core/types.hpp"
#include "phipack/distance/contact_along.hpp"
#include "phipack/distance/separation.hpp"
#include "phipack/distance/signed_distance.hpp"
#include "phipack/phi/containment.hpp"
#include "phipack/phi/phi.hpp"
#include "phipack/phi/quasi_phi.hpp"
#include "phipack/phi/separating_plane.hpp"
#include "phipack/phi/union.hpp"
#include "phipack/scene/cell_grid.hpp"
#include "phipack/scene/certificate.hpp"
#include "phipack/scene/close_pairs.hpp"
#include "phipack/scene/dilute.hpp"
#include "phipack/scene/objects.hpp"
#include "phipack/scene/order.hpp"
#include "phipack/scene/packing.hpp"
#include "phipack/scene/periodic_cell.hpp"
#include "phipack/scene/profile.hpp"
#include "phipack/scene/shape_set.hpp"
#include "phipack/shapes/convex_polyhedron.hpp"
#include "phipack/shapes/convex_shape.hpp"
#include "phipack/shapes/cuboid.hpp"
#include "phipack/shapes/cylinder.hpp"
#include "phipack/shapes/generators.hpp"
#include "phipack/shapes/mesh.hpp"
#include "phipack/shapes/oblique_cylinder.hpp"
#include "phipack/shapes/pieces.hpp"
#include "phipack/shapes/shape_union.hpp"
#include "phipack/shapes/sphere.hpp"
