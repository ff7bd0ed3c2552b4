// The platform planner (phipack::platform, Scheithauer et al. 2023): lattices against known
// spacings, and layouts certified by brute force.
#include <phipack/platform.hpp>

#include <catch2/catch.hpp>

using Approx = Catch::Detail::Approx;
namespace platform = phipack::platform;

TEST_CASE("platform: lattices have the spacings that Scheithauer 2023 and the oblique model imply", "[platform]") {
  auto scene = platform::scheithauer2023_scene();
  // CG1 (vertical, d = 3, ρ = 1): the hexagonal lattice, spacing 4 and rows 2√3 apart.
  const auto cg1 = platform::best_lattice(platform::orient(scene, 0, false), scene.rho, 0.05);
  CHECK(cg1.p == Approx(4).epsilon(1e-6));
  CHECK(cg1.s == Approx(2 * std::sqrt(3.0)).epsilon(1e-6));
  CHECK(cg1.q == Approx(2).margin(1e-9));
  // CG2 along its inclination: about 4.04 mm for the oblique cylinder, 4/cos 15° ≈ 4.14 mm tilted.
  const auto oblique = platform::best_lattice(platform::orient(scene, 1, false), scene.rho, 0.05);
  CHECK(oblique.p == Approx(4.035).margin(2e-3));
  scene.geometries[1].model = platform::CylinderModel::tilted;
  const auto tilted = platform::best_lattice(platform::orient(scene, 1, false), scene.rho, 0.05);
  CHECK(tilted.p == Approx(4 / std::cos(15 * std::numbers::pi / 180)).margin(2e-3));
}

TEST_CASE("platform: every layout is certified in 3D by brute force", "[platform]") {
  auto scene = platform::scheithauer2023_scene();
  scene.x = 40;
  scene.y = 30;
  for (const auto model : {platform::CylinderModel::oblique, platform::CylinderModel::tilted}) {
    for (auto& g : scene.geometries) g.model = model;
    for (bool along_x : {true, false}) {
      const platform::Combiner comb(scene, along_x);
      const auto layout = comb.best(std::vector<bool>(3, true), [](const std::vector<int>& c) {
        return double(std::min({c[0], c[1], c[2]})) + 1e-6 * (c[0] + c[1] + c[2]);
      });
      REQUIRE(layout);
      std::vector<platform::Oriented> turned;
      const auto parts = platform::place(comb, *layout, turned);
      REQUIRE(int(parts.size()) == layout->counts[0] + layout->counts[1] + layout->counts[2]);
      CHECK(std::min({layout->counts[0], layout->counts[1], layout->counts[2]}) > 0);
      double closest = 1e300, outside = 0;
      for (std::size_t i = 0; i < parts.size(); ++i) {
        auto at = phipack::to_placement(parts[i].o->rotation);
        at.translation = parts[i].position;
        outside = std::max(outside, -std::visit(
                                        [&](const auto& s) {
                                          return phipack::containment_phi(
                                              s, at, phipack::Vec3<double>(scene.x, scene.y, scene.height));
                                        },
                                        parts[i].o->shape));
        // Standing on the platform: the lowest point at z = 0.
        CHECK(std::visit([&](const auto& s) { return phipack::support_value(s, at, phipack::Vec3<double>(0, 0, -1)); },
                         parts[i].o->shape) == Approx(0).margin(1e-12));
        for (std::size_t j = i + 1; j < parts.size(); ++j)  // all pairs
          closest =
              std::min(closest, platform::distance(*parts[i].o, parts[i].position, *parts[j].o, parts[j].position));
      }
      INFO(platform::to_string(model) << (along_x ? " rows along x" : " rows along y"));
      CHECK(closest >= scene.rho - 1e-9);
      CHECK(outside <= 1e-9);
      const auto cert = platform::certify(scene, parts);
      CHECK(cert.min_distance == Approx(closest).margin(1e-12));
    }
  }
}

TEST_CASE("platform: the swap technique only hands slots to parts inside the larger", "[platform]") {
  const auto scene = platform::scheithauer2023_scene();
  const auto cg2 = platform::orient(scene, 1, false), cg3 = platform::orient(scene, 2, false);
  const auto cg1 = platform::orient(scene, 0, false);
  CHECK(platform::contains(cg3, cg2));
  CHECK_FALSE(platform::contains(cg2, cg3));
  CHECK_FALSE(platform::contains(cg3, cg1));  // CG1 is taller than CG3's 12.5·cos 15°
}

TEST_CASE("platform: bad scenes get a clear error", "[platform]") {
  auto s = platform::scheithauer2023_scene();
  s.rho = -1;
  CHECK_THROWS_WITH(platform::validate(s), Catch::Contains("rho"));
  s = platform::scheithauer2023_scene();
  s.geometries[0].demand = -3;
  CHECK_THROWS_WITH(platform::validate(s), Catch::Contains("demand"));
  s = platform::scheithauer2023_scene();
  CHECK_THROWS_WITH(platform::cylinder_model("bent"), Catch::Contains("oblique"));
  CHECK_THROWS_WITH(platform::scene_from_json(nlohmann::json::parse(R"({"components": [{"model": "bent"}]})")),
                    Catch::Contains("'bent'"));
  s = platform::scheithauer2023_scene();
  s.x = std::numeric_limits<double>::infinity();
  CHECK_THROWS(platform::validate(s));
}

#if PHIPACK_WITH_CLP
#include <phipack/lp/clp_backend.hpp>

TEST_CASE("platform: the cutting-stock LP bounds every plan from below and its plan meets the demand", "[platform]") {
  auto scene = platform::scheithauer2023_scene();
  scene.x = 50;  // a smaller platform: more platforms, a bound that is not trivially 1
  scene.y = 40;
  scene.geometries[0].demand = 300;
  scene.geometries[1].demand = 200;
  scene.geometries[2].demand = 100;
  const platform::Combiners comb(scene);
  std::vector<platform::Board> singles;
  for (int g = 0; g < 3; ++g) singles.push_back(platform::single_type(comb, scene, g));
  const auto greedy = platform::plan(comb, scene, singles);
  const auto cs = platform::cutting_stock(comb, scene, singles, phipack::lp::ClpSolver{});
  CHECK(cs.proven);
  CHECK(cs.columns.size() > singles.size());  // the duals priced in mixed layouts
  CHECK(cs.lower_bound <= greedy.platforms);
  CHECK(cs.lower_bound <= cs.plan.platforms);
  // The single-type layouts alone give Σ d_g / (single-type maximum); mixed ones do better here.
  double singles_only = 0;
  for (int g = 0; g < 3; ++g)
    singles_only +=
        double(scene.geometries[std::size_t(g)].demand) / singles[std::size_t(g)].layout.counts[std::size_t(g)];
  CHECK(cs.lp_platforms < singles_only - 1e-3);
  // The LP's copies cover the demand, and so does the rounded plan.
  for (int g = 0; g < 3; ++g) {
    double covered = 0;
    for (std::size_t p = 0; p < cs.x.size(); ++p) covered += cs.x[p] * cs.columns[p].layout.counts[std::size_t(g)];
    CHECK(covered >= scene.geometries[std::size_t(g)].demand - 1e-6);
    CHECK(cs.plan.produced[std::size_t(g)] >= scene.geometries[std::size_t(g)].demand);
  }
  int copies = 0;
  for (const auto& j : cs.plan.jobs) copies += j.copies;
  CHECK(copies == cs.plan.platforms);
}
#endif
