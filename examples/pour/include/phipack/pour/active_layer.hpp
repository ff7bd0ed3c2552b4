// Step 7 of Duriagina 2023's pouring: the active layer [h_max − Δ, h_max]. Particles wholly below
// it are frozen: never visited again (the pile's cell grid is queried only inside the layer).
// Δ starts at Options::layer × the largest bounding radius (step 2) and grows ×1.1 whenever a
// particle lands on the layer's lower limit, which thaws the frozen particles just below it.
#pragma once

namespace phipack::pour {

struct ActiveLayer {
  double h_max = 0;  ///< the highest point of the pile (normalised units)
  double delta = 0;  ///< Δ, the layer's thickness

  [[nodiscard]] double lower_limit() const { return h_max - delta; }
  /// Duriagina 2023's z ≥ z_min: a centre stays R above the lower limit, so a new particle never
  /// reaches a frozen one.
  [[nodiscard]] double z_floor(double radius) const { return lower_limit() + radius; }

  /// A particle of bounding radius R came to rest with its centre at height z, its top at `top`.
  void update(double z, double radius, double top) {
    if (lower_limit() > 0 && z <= z_floor(radius) + 1e-9) delta *= 1.1;  // it reached the lower limit
    if (top > h_max) h_max = top;
  }
};

}  // namespace phipack::pour
