#include <phipack/phipack.hpp>
#include <phipack/scene/order.hpp>

#include <catch2/catch.hpp>

#include <random>
#include <set>

using phipack::ImagePair;
using phipack::ImageShift;
using phipack::PeriodicCell;
using phipack::Vec3;

namespace {

PeriodicCell sheared_cell() {
  phipack::Mat3<double> rows;
  rows << 4.0, 0.0, 0.0,  //
      1.3, 3.5, 0.0,      //
      -0.7, 0.9, 3.0;
  return PeriodicCell(rows);
}

/// Every image pair by brute force over shifts in [−8, 8]³ (centres within 12 of each other, widths above 2.9), in
/// periodic_close_pairs's canonical form.
std::set<ImagePair> brute_pairs(const PeriodicCell& cell, const std::vector<Vec3<double>>& c,
                                const std::vector<double>& r, double reach) {
  std::set<ImagePair> out;
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = i; j < c.size(); ++j)
      for (int a = -8; a <= 8; ++a)
        for (int b = -8; b <= 8; ++b)
          for (int k = -8; k <= 8; ++k) {
            const ImageShift s{a, b, k};
            if (i == j && !(s > ImageShift{0, 0, 0})) continue;
            if ((cell.image(c[j], s) - c[i]).norm() - r[i] - r[j] <= reach) out.insert({int(i), int(j), s});
          }
  return out;
}

}  // namespace

TEST_CASE("periodic cell: coordinates, widths and wrapping", "[periodic]") {
  const PeriodicCell cell = sheared_cell();
  CHECK(cell.volume() == Approx(4.0 * 3.5 * 3.0));
  const Vec3<double> p(2.5, -7.25, 11.0);
  CHECK((cell.cartesian(cell.fractional(p)) - p).norm() < 1e-12);
  const auto [home, shift] = cell.wrapped(p);
  const Vec3<double> f = cell.fractional(home);
  CHECK((f.array() >= 0).all());
  CHECK((f.array() < 1).all());
  CHECK((cell.image(p, shift) - home).norm() < 1e-12);
  // The width along c is the height of c over the plane of a and b: c's z for this lattice.
  CHECK(cell.widths()[2] == Approx(3.0));
  // No lattice vector is shorter than the least width.
  for (int a = -2; a <= 2; ++a)
    for (int b = -2; b <= 2; ++b)
      for (int k = -2; k <= 2; ++k)
        if (a || b || k) CHECK(cell.image(Vec3<double>::Zero(), {a, b, k}).norm() >= cell.widths().minCoeff() - 1e-12);
  CHECK_THROWS_AS(PeriodicCell(phipack::Mat3<double>::Zero()), phipack::invalid_input);
  phipack::Mat3<double> flat;
  flat << 1, 0, 0, 0, 1, 0, 1, 1, 0;
  CHECK_THROWS_AS(PeriodicCell(flat), phipack::invalid_input);
}

TEST_CASE("periodic cell: for_each_image and periodic_close_pairs find every image within reach", "[periodic]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-6, 6), radius(0.1, 0.9);
  const PeriodicCell cell = sheared_cell();
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3<double> d(u(rng), u(rng), u(rng));
    const double reach = radius(rng) * 5;
    std::set<ImageShift> found, expected;
    cell.for_each_image(d, reach, [&](const ImageShift& s, const Vec3<double>& x) {
      CHECK((x - cell.image(d, s)).norm() < 1e-12);
      found.insert(s);
    });
    for (int a = -6; a <= 6; ++a)
      for (int b = -6; b <= 6; ++b)
        for (int k = -6; k <= 6; ++k)
          if (cell.image(d, {a, b, k}).norm() <= reach) expected.insert({a, b, k});
    CHECK(found == expected);
  }
  // Objects given anywhere (not wrapped), large enough to meet their own images.
  std::vector<Vec3<double>> centres;
  std::vector<double> radii;
  for (int k = 0; k < 30; ++k) {
    centres.emplace_back(u(rng), u(rng), u(rng));
    radii.push_back(radius(rng));
  }
  radii[3] = 1.8;  // more than half the least width: near its own images
  for (double reach : {0.0, 0.4}) {
    const auto pairs = phipack::periodic_close_pairs(cell, centres, radii, reach);
    const std::set<ImagePair> got(pairs.begin(), pairs.end());
    CHECK(got.size() == pairs.size());  // no pair twice
    CHECK(got == brute_pairs(cell, centres, radii, reach));
  }
}

TEST_CASE("periodic cell: a packing certified across the cell's faces", "[periodic]") {
  using Poly = phipack::ConvexPolyhedron<double>;
  const Poly cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube);  // edge 1
  const auto cell = PeriodicCell::box({5, 5, 5});
  std::vector<phipack::Placement<double>> at(2);
  at[0].translation = {0.3, 2.5, 2.5};
  at[1].translation = {4.6, 2.5, 2.5};  // its image at −0.4 overlaps the first cube by 0.3
  phipack::Packing<Poly> packing({cube}, {0, 0}, at, cell);
  CHECK(phipack::density(packing) == Approx(2.0 / 125));
  auto c = phipack::certify(packing);
  CHECK(c.min_distance == Approx(-0.3).margin(1e-9));
  CHECK(c.closest_shift == ImageShift{-1, 0, 0});
  CHECK_FALSE(c.holds());
  at[1].translation = {3.9, 2.5, 2.5};  // 0.4 apart across the face, 2.6 inside the cell
  packing.set_placements(at);
  c = phipack::certify(packing);
  CHECK(c.min_distance == Approx(0.4).margin(1e-9));
  CHECK(c.holds());
  // One object in a cell too small for it meets its own image.
  const phipack::Packing<Poly> alone({cube}, {0}, {at[0]}, PeriodicCell::box({0.9, 3, 3}));
  CHECK(phipack::certify(alone).min_distance == Approx(-0.1).margin(1e-9));
  // Walls and a periodic cell exclude each other.
  phipack::Packing<Poly> p2 = packing;
  p2.set_container(phipack::Container{{5, 5, 5}, true});
  CHECK_FALSE(p2.periodic_cell().has_value());
  p2.set_periodic_cell(cell);
  CHECK_FALSE(p2.container().has_value());
  CHECK_THROWS_AS(static_cast<void>(p2.require_container("a test")), phipack::invalid_input);
}

TEST_CASE("order measures: a simple cubic crystal of cubes, face to face", "[periodic]") {
  using Poly = phipack::ConvexPolyhedron<double>;
  const Poly cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube);
  std::vector<phipack::Placement<double>> at;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      for (int z = 0; z < 3; ++z) at.push_back(phipack::Placement<double>::translated({1.01 * x, 1.01 * y, 1.01 * z}));
  const phipack::Packing<Poly> crystal({cube}, std::vector<int>(27, 0), at, PeriodicCell::box({3.03, 3.03, 3.03}));
  const auto m = phipack::order_measures(crystal, 0.012, 0.001);  // faces 0.01 apart, edges 0.014
  CHECK(m.bonds == 81);                                           // three per cube, across the faces of the cell too
  CHECK(m.q6 == Approx(0.35355).epsilon(1e-3));                   // Steinhardt's Q6 of the simple cubic lattice
  CHECK(m.face_to_face == Approx(1.0));
  // In a cell far larger than the crystal only the bonds inside it count.
  const phipack::Packing<Poly> none({cube}, std::vector<int>(27, 0), at, PeriodicCell::box({30, 30, 30}));
  CHECK(phipack::order_measures(none, 0.012, 0.001).bonds == 54);
}
