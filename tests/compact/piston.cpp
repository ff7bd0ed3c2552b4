#include <catch2/catch.hpp>
#include <phipack/compact/piston.hpp>
#include <phipack/phipack.hpp>
#include <phipack/scene/certificate.hpp>

#include <random>

using namespace phipack;

namespace {

using Hulls = Packing<ConvexPolyhedron<double>>;

// `count` random hulls of unit mean width (three kinds) on a loose lattice in a 4 × 4 × 12 box.
Hulls loose(int count, std::uint64_t seed) {
  const Vec3<double> box{4, 4, 12};
  std::vector<ConvexPolyhedron<double>> shapes;
  std::mt19937_64 rng(seed);
  shapes.reserve(3);
  for (int k = 0; k < 3; ++k) shapes.push_back(random_convex_polyhedron<double>(rng).scaled_to_mean_width(1.0));
  double r = 0;
  for (const auto& s : shapes) r = std::max(r, s.bounding_radius());
  std::vector<int> shape_of;
  std::vector<Placement<double>> at;
  const int across = int(box[0] / (2 * r + 0.01));
  for (int k = 0; k < count; ++k) {
    const int x = k % across, y = k / across % across, z = k / across / across;
    at.push_back({{r + 0.005 + x * (2 * r + 0.01), r + 0.005 + y * (2 * r + 0.01), r + 0.005 + z * (2 * r + 0.01)},
                  Mat3<double>::Identity()});
    shape_of.push_back(k % 3);
  }
  REQUIRE(at.back().translation[2] + r < box[2]);
  return {shapes, shape_of, at, Container{box}};
}

}  // namespace

TEST_CASE("piston: the options name their bad field", "[piston]") {
  const auto fails = [](auto change, const char* field) {
    PistonOptions o;
    change(o);
    REQUIRE_THROWS_WITH(o.validate(), Catch::Contains(field));
  };
  fails([](PistonOptions& o) { o.start_pressure = 0; }, "start_pressure");
  fails([](PistonOptions& o) { o.final_pressure = std::nan(""); }, "final_pressure");
  fails([](PistonOptions& o) { o.sweeps = -1; }, "sweeps");
  fails([](PistonOptions& o) { o.lid_moves = -1; }, "lid_moves");
  fails([](PistonOptions& o) { o.acceptance = 1; }, "acceptance");
  fails([](PistonOptions& o) { o.lid_acceptance = 0; }, "lid_acceptance");
  fails([](PistonOptions& o) { o.margin = -1; }, "margin");
  fails(
      [](PistonOptions& o) {
        o.gravity = true;
        o.final_temperature = 2 * o.temperature;
      },
      "final_temperature");
  fails([](PistonOptions& o) { o.threads = 0; }, "threads");
  PistonOptions o;
  o.sweeps = 5;
  CHECK(o.pressure(0) == Approx(100));
  CHECK(o.pressure(4) == Approx(1e6));
}

TEST_CASE("piston: the lid presses loose hard particles denser, certified and a function of the seed", "[piston]") {
  const Hulls start = loose(48, 5);
  PistonOptions o;
  o.start_pressure = 1;
  o.final_pressure = 1e4;
  o.sweeps = 300;
  Hulls one = start;
  const auto report = piston_compress(one, o);
  const auto c = certify(one);
  REQUIRE(c.min_distance >= 0);
  REQUIRE(c.worst_outside <= 0);
  REQUIRE(one.container());
  CHECK(one.container()->size[2] == report.lid_after);
  CHECK(report.lid_after < 0.75 * report.lid_before);
  CHECK(report.density_after > 1.3 * report.density_before);
  CHECK(report.density_after == Approx(density(one)).epsilon(1e-12));
  CHECK(report.lid_kept > 0);
  CHECK(report.greedy_kept > 0);
  REQUIRE(report.sweeps.size() == 300);
  for (std::size_t k = 1; k < report.sweeps.size(); ++k)
    CHECK(report.sweeps[k].pressure >= report.sweeps[k - 1].pressure);
  o.threads = 2;
  Hulls two = start;
  piston_compress(two, o);
  CHECK(two.container()->size[2] == one.container()->size[2]);
  for (std::size_t i = 0; i < one.size(); ++i) CHECK(two.placement(i).translation == one.placement(i).translation);
}

TEST_CASE("piston: with gravity and a capped lid the pile settles under it and the lid never rises", "[piston]") {
  Hulls p = loose(48, 7);
  const double top = p.container()->size[2];
  PistonOptions o;
  o.gravity = true;
  o.capped = true;
  o.start_pressure = 1;
  o.sweeps = 300;
  double highest = 0;
  const auto report = piston_compress(p, o, [&](const PistonSweep& s) { highest = std::max(highest, s.lid); });
  CHECK(highest <= top);
  CHECK(report.lid_after < 0.75 * top);
  const auto c = certify(p);
  REQUIRE(c.min_distance >= 0);
  REQUIRE(c.worst_outside <= 0);
}

TEST_CASE("piston: packings it cannot press are refused with a sentence", "[piston]") {
  PistonOptions o;
  o.sweeps = 2;
  Hulls open = loose(4, 1);
  open.set_container(Container{open.container()->size, false});
  REQUIRE_THROWS_WITH(piston_compress(open, o), Catch::Contains("lid"));
  Hulls out = loose(4, 1);
  auto p = out.placement(0);
  p.translation[0] = -1;
  out.set_placement(0, p);
  REQUIRE_THROWS_WITH(piston_compress(out, o), Catch::Contains("outside"));
  Hulls touching = loose(4, 1);
  touching.set_placement(1, touching.placement(0));
  REQUIRE_THROWS_WITH(piston_compress(touching, o), Catch::Contains("apart"));
  Hulls periodic = loose(4, 1);
  periodic.set_periodic_cell(PeriodicCell::box(Vec3<double>::Constant(20)));
  REQUIRE_THROWS(piston_compress(periodic, o));
}
