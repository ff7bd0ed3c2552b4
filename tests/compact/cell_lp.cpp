#include <phipack/compact/cell_lp.hpp>
#include <phipack/compact/npt.hpp>
#include <phipack/lp/clp_backend.hpp>
#include <phipack/phipack.hpp>

#include <catch2/catch.hpp>

namespace {

using Poly = phipack::ConvexPolyhedron<double>;

phipack::lp::ClpSolver dual() {
  phipack::lp::ClpSolver s;
  s.method = phipack::lp::ClpSolver::Method::dual;
  return s;
}

Poly solid(phipack::PlatonicSolid s) { return phipack::platonic_solid<double>(s).centered().scaled_to_mean_width(1.0); }

/// 8 unit cubes, axis-aligned on a simple cubic lattice `spacing` apart, in a 2 × 2 × 2 cell.
phipack::Packing<Poly> cube_crystal(double spacing) {
  const Poly cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube).centered();
  std::vector<phipack::Placement<double>> at;
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z)
        at.push_back({spacing * phipack::Vec3<double>(x, y, z), phipack::Mat3<double>::Identity()});
  return phipack::Packing<Poly>({cube}, std::vector<int>(8, 0), at,
                                phipack::PeriodicCell::box(phipack::Vec3<double>::Constant(2 * spacing)));
}

}  // namespace

TEST_CASE("cell_lp: the options name their bad field", "[cell_lp]") {
  const auto bad = [](auto change) {
    phipack::CellLpOptions o;
    change(o);
    return o;
  };
  CHECK_THROWS_WITH(bad([](auto& o) { o.max_steps = -1; }).validate(), Catch::Contains("max_steps"));
  CHECK_THROWS_WITH(bad([](auto& o) { o.step = 0; }).validate(), Catch::Contains("step"));
  CHECK_THROWS_WITH(bad([](auto& o) { o.turn = -1; }).validate(), Catch::Contains("turn"));
  CHECK_THROWS_WITH(bad([](auto& o) { o.strain = 0.1; }).validate(), Catch::Contains("strain"));
  CHECK_THROWS_WITH(bad([](auto& o) { o.floor = 1; }).validate(), Catch::Contains("floor"));
  CHECK_THROWS_WITH(bad([](auto& o) { o.threads = 0; }).validate(), Catch::Contains("threads"));
  phipack::CellLpOptions o;
  CHECK_NOTHROW(o.validate());
}

TEST_CASE("cell_lp: a loose crystal of cubes is compressed until its faces touch", "[cell_lp]") {
  auto p = cube_crystal(1.3);
  CHECK(phipack::density(p) == Approx(1 / std::pow(1.3, 3)));
  phipack::CellLpOptions o;
  o.strain = 0.05;
  o.max_steps = 60;
  const auto report = phipack::cell_lp_compress(p, o, dual());
  REQUIRE(p.periodic_cell());
  CHECK(report.density_after == Approx(phipack::density(p)));
  // Space-filling: the LP closes every gap, to the margin (1e-7 mean radii) and the floor's rest.
  CHECK(report.density_after > 0.999);
  const auto c = phipack::certify(p);
  CHECK(c.holds());
  CHECK(c.pairs > 0);
}

TEST_CASE("cell_lp: one cube closes on its own images", "[cell_lp]") {
  const Poly cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube).centered();
  phipack::Packing<Poly> p({cube}, {0}, {phipack::Placement<double>{}},
                           phipack::PeriodicCell::box(phipack::Vec3<double>::Constant(1.3)));
  phipack::CellLpOptions o;
  o.strain = 0.05;
  o.max_steps = 60;
  const auto report = phipack::cell_lp_compress(p, o, dual());
  CHECK(report.density_after > 0.999);
  const auto c = phipack::certify(p);
  CHECK(c.holds());
  CHECK(c.pairs > 0);  // the cube and its images
  CHECK(c.closest == std::pair<int, int>{0, 0});
}

TEST_CASE("cell_lp: octahedra after Monte Carlo grow denser and stay certified", "[cell_lp]") {
  auto p = phipack::dilute_packing<Poly>(
      {solid(phipack::PlatonicSolid::octahedron)}, 27, [](std::size_t) { return 0; }, 2);
  phipack::NptOptions mc;
  mc.quick_sweeps = 200;
  mc.sweeps = 0;
  phipack::npt_compress(p, mc);
  const double before = phipack::density(p);
  phipack::CellLpOptions o;
  o.max_steps = 30;
  const auto report = phipack::cell_lp_compress(p, o, dual());
  CHECK(report.density_before == Approx(before));
  CHECK(report.density_after > before + 0.005);
  for (const auto& s : report.steps) CHECK(s.gain >= 0);
  CHECK(phipack::certify(p).holds());
  // The same packing again gives the same steps.
  auto q = phipack::dilute_packing<Poly>(
      {solid(phipack::PlatonicSolid::octahedron)}, 27, [](std::size_t) { return 0; }, 2);
  phipack::npt_compress(q, mc);
  o.threads = 2;
  phipack::cell_lp_compress(q, o, dual());
  CHECK(phipack::density(q) == phipack::density(p));
}

TEST_CASE("cell_lp: bad packings are refused with a sentence", "[cell_lp]") {
  auto touching = cube_crystal(1.0);
  CHECK_THROWS_WITH(phipack::cell_lp_compress(touching, phipack::CellLpOptions{}, dual()), Catch::Contains("apart"));
  auto walled = cube_crystal(1.3);
  walled.set_container(phipack::Container{{3, 3, 3}});
  CHECK_THROWS_WITH(phipack::cell_lp_compress(walled, phipack::CellLpOptions{}, dual()), Catch::Contains("periodic"));
}
