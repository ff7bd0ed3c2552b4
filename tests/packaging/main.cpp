// Uses the installed headers and target: two unit cubes 0.5 apart, measured and certified as a
// phipack::Packing in a box.
#include <phipack/phipack.hpp>

#include <cstdio>

int main() {
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  const auto d = phipack::signed_distance(cube, phipack::Placement<double>{}, cube,
                                          phipack::Placement<double>::translated({1.5, 0, 0}));
  const phipack::Packing<phipack::ConvexPolyhedron<double>> packing(
      {cube}, {0, 0},
      {phipack::Placement<double>::translated({0.5, 0.5, 0.5}), phipack::Placement<double>::translated({2, 0.5, 0.5})},
      phipack::Container{{3, 1, 1}});
  phipack::CertifyOptions<double> o;
  o.reach = 1;
  const auto c = phipack::certify(packing, o);
  std::printf("installed phipack: signed distance %.12f, certified packing: %ld pair, min distance %.12f\n", d.value,
              c.pairs, c.min_distance);
  return d.value > 0.4999999 && d.value < 0.5000001 && c.holds(0.5, 1e-9) && c.pairs == 1 ? 0 : 1;
}
