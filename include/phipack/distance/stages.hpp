// Why each stage of the signed distance stopped: GJK on the Minkowski difference, then EPA when
// the origin is enclosed. SignedDistance reports both, with their iteration counts, so a caller
// who sees a wide bracket can tell a round shape's linear convergence from an iteration limit.
#pragma once

#include <cstdint>

namespace phipack {

/// Why GJK stopped.
enum class GjkStop : std::uint8_t {
  converged,         ///< |v| − the best gap ≤ the tolerance (the duality gap closed)
  enclosed,          ///< the origin is within round-off of D or inside the simplex: EPA takes over
  repeated_support,  ///< the new support point is one the simplex has, in this precision
  no_progress,       ///< the new simplex is no closer to the origin: round-off has won
  iteration_limit,   ///< max_iterations reached
  answered,          ///< a yes/no question (proven_apart) was answered early
};

/// Why EPA stopped.
enum class EpaStop : std::uint8_t {
  not_run,          ///< GJK did not enclose the origin: the shapes are apart (or touch)
  flat,             ///< no tetrahedron could be seeded: D is flat around the origin in this precision
  converged,        ///< the depth is bracketed within the tolerance
  no_progress,      ///< the support along the nearest face's normal is within the noise of the face
  broken_horizon,   ///< the faces seeing the new point are not bounded by one simple loop (round-off)
  iteration_limit,  ///< max_expansions reached
  face_limit,       ///< the polytope reached its largest size
  no_face,          ///< no face with a finite distance is left
};

}  // namespace phipack
