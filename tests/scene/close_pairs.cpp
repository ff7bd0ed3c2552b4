// The broad phase against the double loop it replaces, on random scenes at several reaches.
#include <catch2/catch.hpp>
#include <phipack/scene/close_pairs.hpp>

#include <random>

using phipack::Vec3;

namespace {
std::vector<std::pair<int, int>> brute_force(const std::vector<Vec3<double>>& c, const std::vector<double>& r,
                                             double reach) {
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = i + 1; j < c.size(); ++j)
      if ((c[i] - c[j]).norm() - r[i] - r[j] <= reach) out.emplace_back(int(i), int(j));
  return out;
}
}  // namespace

TEST_CASE("close_pairs finds exactly the pairs of the double loop", "[scene]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const double spread : {1.0, 30.0, 1e6}) {
    for (const double reach : {-0.5, 0.0, 0.3, 2.0, std::numeric_limits<double>::infinity()}) {
      std::vector<Vec3<double>> centres;
      std::vector<double> radii;
      for (int i = 0; i < 400; ++i) {
        centres.emplace_back(spread * unit(rng), spread * unit(rng), spread * unit(rng) * 0.2);
        radii.push_back(0.1 + 0.9 * unit(rng) * unit(rng));  // unequal radii
      }
      INFO("spread " << spread << " reach " << reach);
      const auto expected = brute_force(centres, radii, reach);
      CHECK(phipack::close_pairs(centres, radii, reach) == expected);
    }
  }
}

TEST_CASE("close_pairs handles the degenerate scenes and rejects bad input", "[scene]") {
  CHECK(phipack::close_pairs({}, {}, 1.0).empty());
  CHECK(phipack::close_pairs({Vec3<double>::Zero()}, {1.0}, 1.0).empty());
  // Points of radius 0 at one place touch at reach 0.
  const std::vector<Vec3<double>> same(3, Vec3<double>::Zero());
  CHECK(phipack::close_pairs(same, {0.0, 0.0, 0.0}, 0.0).size() == 3);
  CHECK_THROWS_AS(phipack::close_pairs(same, {1.0}, 1.0), phipack::invalid_input);
  CHECK_THROWS_AS(phipack::close_pairs(same, {1.0, -1.0, 1.0}, 1.0), phipack::invalid_input);
  CHECK_THROWS_AS(phipack::close_pairs(same, {1.0, 1.0, 1.0}, std::nan("")), phipack::invalid_input);
  CHECK_THROWS_AS(phipack::close_pairs({Vec3<double>(0, std::nan(""), 0)}, {1.0}, 1.0), phipack::invalid_input);
}
