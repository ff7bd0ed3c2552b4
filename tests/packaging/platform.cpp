// Uses the installed phipack::platform: the densest CG1 lattice of Scheithauer 2023 (hexagonal, 4 mm).
#include <phipack/platform.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const auto scene = phipack::platform::scheithauer2023_scene();
  const auto lattice = phipack::platform::best_lattice(phipack::platform::orient(scene, 0, false), scene.rho, 0.05);
  std::printf("installed phipack::platform: CG1 lattice %.6f x %.6f mm\n", lattice.p, lattice.s);
  return std::abs(lattice.p - 4) < 1e-6 && std::abs(lattice.s - 2 * std::sqrt(3.0)) < 1e-6 ? 0 : 1;
}
