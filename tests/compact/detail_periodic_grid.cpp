// The periodic cell grid of the NPT run: every image within reach of an object is among the
// neighbours it lists, in a sheared cell too; its counts are even (or 1); an object moved by
// rehome is found in its new cell.
#include <phipack/compact/periodic_grid.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <random>
#include <set>
#include <tuple>

using phipack::ImageShift;
using phipack::Mat3;
using phipack::Placement;
using phipack::Vec3;
using phipack::detail::PeriodicGrid;

TEST_CASE("periodic grid: every image within reach is a neighbour, in a sheared cell, shifted or not",
          "[compact][grid]") {
  Mat3<double> lattice;  // rows are the lattice vectors
  lattice << 10.0, 0, 0, 2.5, 9.0, 0, -1.5, 2.0, 11.0;
  const double side = 2.2;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 1.3);  // some centres outside [0, 1): wrapped by the grid
  std::vector<Vec3<double>> f(150);
  for (auto& x : f) x = Vec3<double>(u(rng), u(rng), u(rng));
  for (bool shifted : {false, true}) {
    PeriodicGrid grid;
    grid.lay(lattice, f, side, rng, shifted);
    for (long n : grid.counts()) CHECK((n == 1 || n % 2 == 0));
    long listed = 0, needed = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      std::set<std::tuple<std::size_t, int, int, int>> seen;
      grid.for_each_neighbour(i, [&](std::size_t j, const ImageShift& s) {
        seen.insert({j, s[0], s[1], s[2]});
        return true;
      });
      listed += long(seen.size());
      // Every image of j (by any shift of up to three cells) whose centre is within `side`.
      for (std::size_t j = 0; j < f.size(); ++j) {
        if (j == i) continue;
        for (int a = -3; a <= 3; ++a)
          for (int b = -3; b <= 3; ++b)
            for (int c = -3; c <= 3; ++c) {
              const Vec3<double> d = lattice.transpose() * (f[j] + Vec3<double>(a, b, c) - f[i]);
              if (d.norm() >= side) continue;
              ++needed;
              INFO("object " << i << ", image of " << j << " by " << a << " " << b << " " << c);
              CHECK(seen.count({j, a, b, c}) == 1);
            }
      }
    }
    CHECK(needed > 50);
    CHECK(listed >= needed);
  }
}

TEST_CASE("periodic grid: an object rehomed after a long move is in its new cell, and stays home", "[compact][grid]") {
  const Mat3<double> lattice = 12 * Mat3<double>::Identity();
  std::vector<Vec3<double>> f{{0.1, 0.1, 0.1}, {0.6, 0.6, 0.6}, {0.15, 0.12, 0.1}};
  std::vector<Placement<double>> at(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) at[i].translation = lattice.transpose() * f[i];
  const std::vector<double> radius(f.size(), 1.0);
  std::mt19937_64 rng(1);
  PeriodicGrid grid;
  grid.lay(lattice, f, 2.5, rng, false);
  grid.pack(at, lattice, radius, 1.0);
  CHECK(grid.counts()[0] == 4);  // 12 / 2.5 = 4.8: 4 cells (even)
  CHECK(grid.stays_home(0, Vec3<double>(0.2, 0.2, 0.2)));
  CHECK_FALSE(grid.stays_home(0, Vec3<double>(0.3, 0.2, 0.2)));
  // Object 0 travels to object 1's cell.
  f[0] = Vec3<double>(0.55, 0.6, 0.62);
  at[0].translation = lattice.transpose() * f[0];
  grid.rehome(0, f[0], at[0].translation, lattice, 1.0);
  const auto& home = grid.members(grid.cell_index(grid.home(1)));
  CHECK(std::count(home.begin(), home.end(), 0) == 1);
  const auto& old = grid.members(grid.cell_index({0, 0, 0}));
  CHECK(std::count(old.begin(), old.end(), 0) == 0);
  CHECK(std::count(old.begin(), old.end(), 2) == 1);
  // Its packed centre moved with it.
  bool found = false;
  const auto& packed = grid.packed(grid.cell_index(grid.home(0)));
  for (std::size_t k = 0; k < home.size(); ++k)
    if (home[k] == 0) found = (packed[k].head<3>() - at[0].translation).norm() < 1e-12;
  CHECK(found);
}

TEST_CASE("periodic grid: the cells within reach hold every image within it, and are fewer than 27",
          "[compact][grid]") {
  Mat3<double> lattice;  // rows are the lattice vectors: sheared
  lattice << 10.0, 0, 0, 2.5, 9.0, 0, -1.5, 2.0, 11.0;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3<double>> f(200);
  for (auto& x : f) x = Vec3<double>(u(rng), u(rng), u(rng));
  PeriodicGrid grid;
  grid.lay(lattice, f, 2.2, rng, true);
  const double reach = 1.6;  // a pair's reach, under the cells' width
  long cells = 0, needed = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    std::set<std::tuple<std::size_t, int, int, int>> seen;
    grid.for_each_cell_within(i, lattice, f[i], reach, [&](std::size_t c, const std::array<int, 3>& period) {
      ++cells;
      for (int j : grid.members(c)) {
        const ImageShift s = grid.shift_between(i, std::size_t(j), period);
        seen.insert({std::size_t(j), s[0], s[1], s[2]});
      }
      return true;
    });
    for (std::size_t j = 0; j < f.size(); ++j)
      for (int a = -2; a <= 2; ++a)
        for (int b = -2; b <= 2; ++b)
          for (int c = -2; c <= 2; ++c) {
            const Vec3<double> d = lattice.transpose() * (f[j] + Vec3<double>(a, b, c) - f[i]);
            if (j == i || d.norm() >= reach) continue;
            ++needed;
            INFO("object " << i << ", image of " << j << " by " << a << " " << b << " " << c);
            CHECK(seen.count({j, a, b, c}) == 1);
          }
  }
  CHECK(needed > 100);
  CHECK(double(cells) < 0.6 * 27 * double(f.size()));
  // A grid laid for another lattice visits all 27.
  long all = 0;
  grid.for_each_cell_within(0, 1.01 * lattice, f[0], reach, [&](std::size_t, const std::array<int, 3>&) {
    ++all;
    return true;
  });
  CHECK(all == 27);
}
