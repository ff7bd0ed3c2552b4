// The periodic cell's neighbour list: after a strain of the cell, moves within half its budget
// and whole-lattice wraps, every image within reach of an object is still listed, with the image
// shift of the fractional centres now; it no longer holds once an object is farther, and covers
// only the moves within half the budget.
#include <phipack/compact/detail/neighbour_list.hpp>

#include <catch2/catch.hpp>

#include <random>
#include <set>
#include <tuple>

using phipack::ImageShift;
using phipack::Mat3;
using phipack::Vec3;
using phipack::detail::NeighbourList;

namespace {

using Listed = std::set<std::tuple<std::size_t, int, int, int>>;

/// Object j's images by shifts of up to two lattice vectors whose centre is within `reach` of i's.
Listed images_within(const Mat3<double>& lattice, const std::vector<Vec3<double>>& f, std::size_t i, double reach) {
  Listed out;
  const Vec3<double> ci = lattice.transpose() * f[i];
  for (std::size_t j = 0; j < f.size(); ++j)
    for (int x = -2; x <= 2; ++x)
      for (int y = -2; y <= 2; ++y)
        for (int z = -2; z <= 2; ++z) {
          if (j == i) continue;
          const Vec3<double> cj = lattice.transpose() * (f[j] + Vec3<double>(x, y, z));
          if ((cj - ci).norm() <= reach) out.insert({j, x, y, z});
        }
  return out;
}

Listed listed(const NeighbourList& list, std::size_t i) {
  Listed out;
  list.for_each(i, [&](std::size_t j, const ImageShift& s) {
    out.insert({j, s[0], s[1], s[2]});
    return true;
  });
  return out;
}

/// A skewed cell (rows are the lattice vectors) and 120 random fractional centres.
Mat3<double> skewed_cell() {
  Mat3<double> lattice;
  lattice << 6.0, 0, 0, 1.5, 5.5, 0, -1.0, 1.0, 6.5;
  return lattice;
}
std::vector<Vec3<double>> random_centres(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3<double>> f(120);
  for (auto& x : f) x = Vec3<double>(u(rng), u(rng), u(rng));
  return f;
}

/// A build's `near` that offers every image by shifts of up to one lattice vector: a superset.
auto every_image(const std::vector<Vec3<double>>& f) {
  return [&f](std::size_t, const auto& add) {
    for (std::size_t j = 0; j < f.size(); ++j)
      for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
          for (int z = -1; z <= 1; ++z) add(j, ImageShift{x, y, z});
  };
}

}  // namespace

TEST_CASE("neighbour list: every image within reach stays listed through a strain, moves and wraps",
          "[compact][neighbour_list]") {
  const Mat3<double> lattice = skewed_cell();
  const double reach = 1.0, skin = 0.4;
  std::mt19937_64 rng(3);
  const std::vector<Vec3<double>> f = random_centres(rng);
  NeighbourList list;
  list.build(lattice, f, skin, reach, every_image(f), [&](std::size_t, std::size_t) { return reach; });
  for (std::size_t i = 0; i < f.size(); ++i) REQUIRE(listed(list, i) == images_within(lattice, f, i, reach + skin));
  CHECK(list.half_budget() == Approx(skin / 2).epsilon(1e-6));

  // A compression by 1.5 % and a shear: the budget shrinks by what the strain may take.
  Mat3<double> strain = Mat3<double>::Identity() * 0.985;
  strain(1, 0) = 0.01;
  const Mat3<double> strained = lattice * strain;
  std::vector<Vec3<double>> moved = f;
  REQUIRE(list.holds(strained, moved));
  const double half = list.half_budget();
  CHECK(half < skin / 2);
  CHECK(half > 0.5 * skin / 2);

  // Every object moved by nearly `kept` of half the budget in a random direction, some wrapped
  // back into the cell (their fractional centres change by a whole lattice vector).
  std::normal_distribution<double> g;
  const Mat3<double> to_fractional = strained.transpose().inverse();
  long wrapped = 0;
  for (auto& x : moved) {
    const Vec3<double> d = Vec3<double>(g(rng), g(rng), g(rng)).normalized() * (0.99 * NeighbourList::kept * half);
    x += to_fractional * d;
    for (int a = 0; a < 3; ++a)
      if (x[a] < 0 || x[a] >= 1) {
        x[a] -= std::floor(x[a]);
        ++wrapped;
      }
  }
  REQUIRE(wrapped > 0);
  REQUIRE(list.holds(strained, moved));
  long needed = 0;
  for (std::size_t i = 0; i < moved.size(); ++i) {
    const Listed now = listed(list, i);
    for (const auto& image : images_within(strained, moved, i, reach)) {
      CHECK(now.count(image) == 1);
      ++needed;
    }
  }
  CHECK(needed > 100);  // the cell is crowded enough for the check to mean something

  // A move covered, one beyond half the budget not; one object that far and the list no longer holds.
  // Measured from the built place of an object that was not wrapped.
  std::size_t k = 0;
  while ((moved[k] - f[k]).cwiseAbs().maxCoeff() > 0.5) ++k;
  const Vec3<double> step = to_fractional * Vec3<double>(half, 0, 0);
  CHECK(list.covers(k, f[k] + 0.99 * step, strained));
  CHECK_FALSE(list.covers(k, f[k] + 1.01 * step, strained));
  list.lose();
  CHECK_FALSE(list.covers(k, f[k], strained));
  moved[5] += to_fractional * Vec3<double>(0, 2.0 * half, 0);
  CHECK_FALSE(list.holds(strained, moved));
  CHECK(list.covers(0, moved[0], strained));  // holds() starts a sweep: the loss is forgotten
}

TEST_CASE("neighbour list: a strain that takes the whole skin leaves no budget", "[compact][neighbour_list]") {
  const Mat3<double> lattice = Mat3<double>::Identity() * 5.0;
  std::vector<Vec3<double>> f{Vec3<double>(0.1, 0.1, 0.1), Vec3<double>(0.5, 0.5, 0.5)};
  NeighbourList list;
  list.build(
      lattice, f, 0.2, 2.0, [](std::size_t, const auto&) {}, [](std::size_t, std::size_t) { return 2.0; });
  CHECK(list.holds(lattice * 0.97, f));       // 3 % of a reach of 2 is 0.06 of the skin of 0.2
  CHECK_FALSE(list.holds(lattice * 0.9, f));  // 10 % is more than the skin
  CHECK(list.holds(lattice * 1.2, f));        // an expansion takes nothing
}

TEST_CASE("neighbour list: every image it leaves out is farther than unlisted_beyond, however far the objects moved",
          "[compact][neighbour_list]") {
  const Mat3<double> lattice = skewed_cell();
  const double reach = 1.0, skin = 0.4;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<Vec3<double>> f = random_centres(rng);
  NeighbourList list;
  list.build(lattice, f, skin, reach, every_image(f), [&](std::size_t, std::size_t) { return reach; });

  // A 2 % compression with a shear, and moves of up to 0.25 (more than the list holds through:
  // kept of half the budget is about 0.16), some across the cell's faces.
  Mat3<double> strain = Mat3<double>::Identity() * 0.98;
  strain(2, 1) = -0.015;
  const Mat3<double> strained = lattice * strain;
  const Mat3<double> to_fractional = strained.transpose().inverse();
  std::normal_distribution<double> g;
  std::vector<Vec3<double>> moved = f;
  for (auto& x : moved) {
    x += to_fractional * (Vec3<double>(g(rng), g(rng), g(rng)).normalized() * (0.25 * u(rng)));
    for (int a = 0; a < 3; ++a) x[a] -= std::floor(x[a]);
  }
  REQUIRE(list.measure(strained, moved));
  CHECK_FALSE(list.holds(strained, moved));
  REQUIRE(list.measure(strained, moved));  // holds() measured too; once more for clarity
  const double beyond = list.unlisted_beyond(reach);
  CHECK(beyond > 0.5 * reach);
  CHECK(beyond < reach);  // no longer enough for the moves, as holds() said
  long unlisted = 0, closer_than_built = 0;
  for (std::size_t i = 0; i < moved.size(); ++i) {
    const Listed now = listed(list, i);
    const Vec3<double> ci = strained.transpose() * moved[i];
    for (std::size_t j = 0; j < moved.size(); ++j)
      for (int x = -2; x <= 2; ++x)
        for (int y = -2; y <= 2; ++y)
          for (int z = -2; z <= 2; ++z) {
            if (j == i || now.count({j, x, y, z}) == 1) continue;
            const double r = (strained.transpose() * (moved[j] + Vec3<double>(x, y, z)) - ci).norm();
            if (r > reach + 2 * skin) continue;
            ++unlisted;
            CHECK(r > beyond);
            closer_than_built += r < reach + skin ? 1 : 0;
          }
  }
  CHECK(unlisted > 100);
  CHECK(closer_than_built > 0);  // the strain and the moves brought some within the built distance
}

TEST_CASE("neighbour list: unlisted_beyond is tight for two objects that move straight at each other",
          "[compact][neighbour_list]") {
  // Just beyond reach + skin at the build, so left out; then a 2 % compression and each moved by
  // 0.05 towards the other: 0.98·(1.4 + 1e-6) − 0.1 apart, a hair beyond the bound.
  const Mat3<double> lattice = Mat3<double>::Identity() * 10.0;
  const double reach = 1.0, skin = 0.4;
  std::vector<Vec3<double>> f{Vec3<double>(0.3, 0.5, 0.5), Vec3<double>(0.3 + (reach + skin + 1e-6) / 10, 0.5, 0.5)};
  NeighbourList list;
  list.build(
      lattice, f, skin, reach,
      [](std::size_t i, const auto& add) {
        add(1 - i, ImageShift{0, 0, 0});
      },
      [&](std::size_t, std::size_t) { return reach; });
  REQUIRE(listed(list, 0).empty());
  const Mat3<double> strained = lattice * 0.98;
  std::vector<Vec3<double>> moved = f;
  moved[0][0] += 0.05 / 9.8;
  moved[1][0] -= 0.05 / 9.8;
  REQUIRE(list.measure(strained, moved));
  const double r = 9.8 * (moved[1][0] - moved[0][0]);
  CHECK(r > list.unlisted_beyond(reach));
  CHECK(r < list.unlisted_beyond(reach) + 1e-5);
}
