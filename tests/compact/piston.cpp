#include <catch2/catch.hpp>
#include <phipack/compact/piston.hpp>
#include <phipack/phipack.hpp>
#include <phipack/scene/certificate.hpp>

#include <random>
#include <sstream>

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

/// Every pair apart and every object inside its container, which the packing has.
void require_certified(const Hulls& p) {
  const auto c = certify(p);
  REQUIRE(c.min_distance >= 0);
  REQUIRE(c.worst_outside <= 0);
  REQUIRE(p.container());
}

/// βP·v̄ from 1 to 10⁴ over 300 sweeps: enough to press the loose lattice well.
PistonOptions pressing() {
  PistonOptions o;
  o.start_pressure = 1;
  o.final_pressure = 1e4;
  o.sweeps = 300;
  return o;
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
  PistonOptions o = pressing();
  Hulls one = start;
  const auto report = piston_compress(one, o);
  require_certified(one);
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

TEST_CASE(
    "piston: with side walls as pistons the box is pressed from three sides, certified and a function of the seed",
    "[piston]") {
  const Hulls start = loose(48, 5);
  PistonOptions o = pressing();
  Hulls lid_only = start;
  const auto by_lid = piston_compress(lid_only, o);
  o.side_walls = true;
  Hulls one = start;
  const auto report = piston_compress(one, o);
  require_certified(one);
  CHECK(one.container()->size == report.box_after);
  CHECK(report.box_before == start.container()->size);
  for (int a = 0; a < 3; ++a) CHECK(report.box_after[a] < report.box_before[a]);
  CHECK(report.lid_after == report.box_after[2]);
  CHECK(report.density_after == Approx(density(one)).epsilon(1e-12));
  CHECK(report.density_after > by_lid.density_after);
  REQUIRE(report.sweeps.size() == 300);
  for (int a = 0; a < 3; ++a)
    CHECK(report.box_after[a] <= report.sweeps.back().box[a]);  // and the squeeze a little more
  o.threads = 2;
  Hulls two = start;
  piston_compress(two, o);
  CHECK(two.container()->size == one.container()->size);
  for (std::size_t i = 0; i < one.size(); ++i) CHECK(two.placement(i).translation == one.placement(i).translation);
}

TEST_CASE("piston: capped side walls never open beyond the container", "[piston]") {
  Hulls p = loose(48, 9);
  const Vec3<double> container = p.container()->size;
  PistonOptions o;
  o.side_walls = true;
  o.capped = true;
  o.start_pressure = 0.05;  // a low pressure: uncapped walls would open
  o.final_pressure = 0.05;
  o.sweeps = 200;
  o.greedy = false;
  o.squeeze = false;
  Vec3<double> widest = Vec3<double>::Zero();
  piston_compress(p, o, [&](const PistonSweep& s) { widest = widest.cwiseMax(s.box); });
  for (int a = 0; a < 3; ++a) CHECK(widest[a] <= container[a]);
  CHECK(certify(p).holds());
  Hulls open = loose(48, 9);
  o.capped = false;
  Vec3<double> opened = Vec3<double>::Zero();
  piston_compress(open, o, [&](const PistonSweep& s) { opened = opened.cwiseMax(s.box); });
  CHECK((opened.array() > container.array()).any());  // the cap is what held them
  CHECK(certify(open).holds());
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

// The contact theorem of a hard wall, in the form that holds for any box: under a piston at βP the
// mean force on the lid is P times its area, and a hard wall's force is kT times the density of
// centres at contact with it, integrated over the wall. So the centres within h of contact with the
// floor and the lid, per h and per area of both, tend to βP as h → 0 (edges and corners included:
// they are part of the force). Spheres in a wide, low box (the height relaxes as slowly as the
// fluid diffuses across it); the density beside the walls fitted by a parabola over bins of 0.02
// diameters and taken at contact; four chains of runs of 20 sweeps, averaged: one chain's
// estimate scatters by about 3 % (the lid's slow fluctuations), their mean by about 1.5 %.
namespace {

/// One chain's density of centres at contact with the floor and the lid, and βP.
std::pair<double, double> contact_density(std::uint64_t seeds) {
  using Ball = Sphere<double>;
  const double radius = 0.5, side = 14, volume = 4.0 / 3.0 * 3.141592653589793 * radius * radius * radius;
  std::vector<Placement<double>> at;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 12; ++x)
        at.push_back(Placement<double>::translated({0.6 + 1.15 * x, 0.6 + 1.15 * y, 0.6 + 2.0 * z}));
  Packing<Ball> packing({Ball(radius)}, std::vector<int>(at.size(), 0), at, Container{{side, side, 3.9}, true});
  const double reduced = 0.6;  // βP·v: a fluid near φ = 0.2
  PistonOptions run;
  run.start_pressure = run.final_pressure = reduced;
  run.sweeps = 20;
  run.greedy = false;  // a compression by the strain bound is not a move of the ensemble
  run.squeeze = false;
  run.lid_moves = 20;  // the lid's step is tuned anew in each run: enough moves to grow it
  constexpr int bins = 6;
  const double w = 0.02;
  std::array<double, bins> counts{};
  long snapshots = 0;
  for (int k = 0; k < 1000; ++k) {
    run.seed = seeds + std::uint64_t(k);
    piston_compress(packing, run);
    if (k < 100) continue;  // the fluid settles from its lattice
    const double lid = packing.container()->size[2];
    for (std::size_t i = 0; i < packing.size(); ++i) {
      const double z = packing.placement(i).translation[2];
      for (const double h : {z - radius, lid - radius - z}) {  // from contact with the floor, with the lid
        const auto b = long(std::floor(h / w));
        if (b >= 0 && b < bins) counts[std::size_t(b)] += 1;
      }
    }
    ++snapshots;
  }
  REQUIRE(certify(packing).holds());
  // ρ(h) in each bin, a least-squares parabola through the bins' middles, its value at h = 0.
  Eigen::Matrix<double, bins, 3> design;
  Eigen::Matrix<double, bins, 1> rho;
  for (int b = 0; b < bins; ++b) {
    const double h = (b + 0.5) * w;
    design.row(b) << 1, h, h * h;
    rho[b] = counts[std::size_t(b)] / (double(snapshots) * 2 * side * side * w);
  }
  return {Eigen::Vector3d(design.colPivHouseholderQr().solve(rho))[0], reduced / volume};
}

}  // namespace

TEST_CASE("piston: hard spheres under a piston obey the contact theorem at the floor and the lid", "[piston][slow]") {
  double sum = 0, pressure = 0;
  std::ostringstream each;
  for (std::uint64_t chain = 0; chain < 4; ++chain) {
    const auto [contact, beta_p] = contact_density(1 + 100000 * chain);
    sum += contact, pressure = beta_p;
    each << ' ' << contact;
  }
  INFO("density at contact, chain by chain:" << each.str() << "; βP " << pressure);
  CHECK(sum / 4 == Approx(pressure).epsilon(0.02));
}
