// Uses the installed core headers and target alone: two unit cubes 0.5 apart, measured and certified as a
// phipack::Packing in a box; then 27 cubes compressed in a periodic cell.
#include <phipack/compact/npt.hpp>
#include <phipack/phipack.hpp>

#include <cstdio>

int main() {
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  const auto d = phipack::signed_distance(cube, phipack::Placement<double>{}, cube,
                                          phipack::Placement<double>::translated({1.5, 0, 0}));
  const phipack::Packing<phipack::ConvexPolyhedron<double>> packing(
      {cube}, {0, 0},
      {phipack::Placement<double>::translated({0.55, 0.55, 0.55}),
       phipack::Placement<double>::translated({2.05, 0.55, 0.55})},
      phipack::Container{{3.1, 1.1, 1.1}});  // 0.05 inside every wall: a face on a wall is not proven inside
  phipack::CertifyOptions<double> o;
  o.reach = 1;
  const auto c = phipack::certify(packing, o);
  std::printf("installed phipack: signed distance %.12f, certified packing: %ld pair, min distance %.12f\n", d.value,
              c.pairs, c.min_distance);
  auto jam = phipack::dilute_packing<phipack::ConvexPolyhedron<double>>(
      {cube}, 27, [](std::size_t) { return 0; }, 1);
  phipack::NptOptions npt;
  npt.quick_sweeps = 200;
  npt.sweeps = 20;
  const double before = phipack::density(jam);
  phipack::npt_compress(jam, npt);
  const bool jammed = phipack::certify(jam).holds() && phipack::density(jam) > 2 * before;
  std::printf("installed phipack: 27 cubes in a periodic cell from density %.3f to %.3f, certified %s\n", before,
              phipack::density(jam), jammed ? "yes" : "no");
  return d.value > 0.4999999 && d.value < 0.5000001 && c.holds(0.4999999) && c.pairs == 1 && jammed ? 0 : 1;
}
