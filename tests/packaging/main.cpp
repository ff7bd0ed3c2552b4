// Uses the installed headers and target: two unit cubes 0.5 apart.
#include <phipack/phipack.hpp>

#include <cstdio>

int main() {
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  const auto d = phipack::signed_distance(cube, phipack::Placement<double>{}, cube,
                                          phipack::Placement<double>::translated({1.5, 0, 0}));
  std::printf("installed phipack: signed distance %.12f\n", d.value);
  return d.value > 0.4999999 && d.value < 0.5000001 ? 0 : 1;
}
