// The platform planner (phipack::platform, Scheithauer et al. 2023): lattices against known
// spacings, and layouts certified by brute force.
#include <phipack/platform.hpp>

#include <catch2/catch.hpp>

#include <cstdio>

using Approx = Catch::Detail::Approx;
namespace platform = phipack::platform;

namespace {
/// The closest pair (all pairs) and the worst containment violation of a placed layout, and
/// whether every part stands on the platform.
struct BruteForce {
  double closest = 1e300, outside = 0;
  bool standing = true;
};
BruteForce brute_force(const platform::Scene& scene, const std::vector<platform::Placed>& parts) {
  BruteForce b;
  const phipack::Vec3<double> box(scene.x, scene.y, scene.height);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto at = platform::placement_of(*parts[i].o, parts[i].position);
    for (const auto& member : parts[i].o->members)
      b.outside = std::max(
          b.outside,
          -std::visit([&](const auto& s) { return phipack::containment_phi(s, at.compose(member.local), box); },
                      member.shape));
    // On the platform: its lowest point wall_headroom above it (the head-room that containment
    // is proven with), to round-off.
    const double lowest = -platform::support(*parts[i].o, at, {0, 0, -1});
    b.standing = b.standing && std::abs(lowest - platform::wall_headroom) < 1e-12;
    for (std::size_t j = i + 1; j < parts.size(); ++j)
      b.closest =
          std::min(b.closest, platform::distance(*parts[i].o, parts[i].position, *parts[j].o, parts[j].position));
  }
  return b;
}

}  // namespace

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
      const auto b = brute_force(scene, parts);
      CHECK(b.standing);
      INFO(platform::to_string(model) << (along_x ? " rows along x" : " rows along y"));
      CHECK(b.closest >= scene.rho - 1e-9);
      CHECK(b.outside <= 1e-9);
      const auto cert = platform::certify(scene, parts);
      CHECK(cert.min_distance == Approx(b.closest).margin(1e-12));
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

namespace {
/// A layout placed and checked by brute force: ρ apart, inside, standing; its parts.
std::vector<platform::Placed> check_by_brute_force(const platform::Scene& scene, const platform::Board& board,
                                                   std::vector<platform::Oriented>& turned) {
  auto parts = platform::place(*board.owner, board.layout, turned);
  REQUIRE(!parts.empty());
  const auto b = brute_force(scene, parts);
  CHECK(b.closest >= scene.rho - 1e-9);
  CHECK(b.outside <= 1e-9);
  CHECK(b.standing);
  return parts;
}

platform::Scene mixed_scene() {
  auto scene = platform::scheithauer2023_scene();
  scene.x = 36;
  scene.y = 28;
  platform::Geometry hex;
  hex.name = "hex";
  hex.shape = platform::PartShape::prism;
  hex.sides = 6;
  hex.diameter = 4;
  hex.length = 6;
  hex.inclination_deg = 10;
  scene.geometries.push_back(hex);
  return scene;
}
}  // namespace

namespace {
/// A plus sign standing on the platform: two crossed bars of 12 × 4 × 4 mm (a union), or the
/// convex hull of the same corners.
platform::Geometry plus_sign(bool hull) {
  const auto bar = [](double a, double b) {
    std::vector<std::array<double, 3>> v;
    for (double x : {-a, a})
      for (double y : {-b, b})
        for (double z : {-2.0, 2.0}) v.push_back({x, y, z});
    return v;
  };
  platform::Geometry g;
  g.name = hull ? "hull" : "plus";
  g.shape = hull ? platform::PartShape::polyhedron : platform::PartShape::composed;
  if (hull) {
    g.points = bar(6, 2);
    for (const auto& p : bar(2, 6)) g.points.push_back(p);
    return g;
  }
  for (const auto& points : {bar(6, 2), bar(2, 6)}) {
    platform::Geometry m;
    m.shape = platform::PartShape::polyhedron;
    m.points = points;
    g.members.push_back(m);
  }
  return g;
}
}  // namespace

TEST_CASE("platform: a thin section between two of overhanging parts keeps them apart", "[platform]") {
  // Mushrooms (a 3 mm stem, a 7 mm cap 2 mm thick on top) and 6 mm pins that fit under the caps:
  // a row of pins is close to a row of mushrooms, but two rows of caps need 8 mm between them.
  platform::Scene scene;
  scene.x = 30;
  scene.y = 30;
  platform::Geometry mushroom;
  mushroom.name = "mushroom";
  mushroom.shape = platform::PartShape::composed;
  platform::Geometry stem, cap;
  stem.diameter = 3;
  stem.length = 10;
  cap.diameter = 7;
  cap.length = 2;
  cap.position = {0, 0, 5};
  mushroom.members = {stem, cap};
  platform::Geometry pin;
  pin.name = "pin";
  pin.diameter = 2;
  pin.length = 6;
  scene.geometries = {mushroom, pin};
  platform::validate(scene);
  const platform::Combiner comb(scene, true);
  const int K = int(comb.kinds().size());
  for (int a = 0; a < K; ++a)
    for (int b = 0; b < K; ++b)
      for (int c = 0; c < K; ++c) CHECK(comb.gap(a, b) + comb.gap(b, c) >= comb.gap(a, c) - 1e-9);
  // Mushrooms, one row of pins, mushrooms, each at the least gap: certified by brute force.
  const auto kind_of = [&](int g) {
    for (int k = 0; k < K; ++k)
      if (comb.kinds()[std::size_t(k)].o.geometry == g) return k;
    return -1;
  };
  const int m = kind_of(0), p = kind_of(1);
  REQUIRE(m >= 0);
  REQUIRE(p >= 0);
  // The pins do go under the caps: the two transitions alone would leave the caps too close.
  const auto& mo = comb.kinds()[std::size_t(m)].o;
  const auto& po = comb.kinds()[std::size_t(p)].o;
  CHECK(platform::row_gap(mo, po, scene.rho) + platform::row_gap(po, mo, scene.rho) < comb.gap(m, m) - 0.5);
  platform::Layout l;
  l.rows_along_x = true;
  l.counts = {0, 0};
  const auto counts = comb.counts_for(comb.width());
  double y = comb.kinds()[std::size_t(m)].o.low[1];
  int last = -1;
  for (const int k : {m, p, m}) {
    if (last >= 0) y += comb.gap(last, k);
    l.sections.push_back({k, 1, y});
    l.counts[std::size_t(comb.kinds()[std::size_t(k)].o.geometry)] += counts[std::size_t(k)][1];
    last = k;
  }
  REQUIRE(y + comb.kinds()[std::size_t(m)].o.high[1] <= comb.depth());
  std::vector<platform::Oriented> turned;
  check_by_brute_force(scene, platform::Board{l, &comb}, turned);
}

TEST_CASE("platform: every kind's lattice holds by the certificate's proven lower bound", "[platform]") {
  // A right cylinder beside an oblique one (Scheithauer 2023's CG1 and CG2, 4.1 mm apart) as one
  // part: the signed distance's lower bound lies under its value there, and the spacings keep
  // their head-room over it.
  platform::Geometry pair;
  pair.name = "pair";
  pair.shape = platform::PartShape::composed;
  platform::Geometry upright, oblique;
  upright.position = {-2.05, 0, 0};
  oblique.inclination_deg = 15;
  oblique.position = {2.05, 0, (12.5 * std::cos(15 * std::numbers::pi / 180) - 12.5) / 2};
  pair.members = {upright, oblique};
  // Two thin rods 6 mm apart, one inclined, one turned: copies several places along a row and
  // several rows on interleave with them (the nearest neighbours alone do not decide the spacing).
  platform::Geometry rods;
  rods.name = "rods";
  rods.shape = platform::PartShape::composed;
  rods.inclination_deg = 10;
  platform::Geometry first, second;
  first.diameter = 1.03;
  first.length = 6.12;
  first.inclination_deg = 10;
  first.position = {1.64, 2.27, -0.73};
  second.diameter = 1.08;
  second.length = 7.38;
  second.position = {-2.44, -2.15, 1.74};
  second.rotation_deg = {90, 20, 0};
  rods.members = {first, second};
  for (const auto& geometry : {pair, rods}) {
    platform::Scene scene;
    scene.x = 40;
    scene.y = 30;
    scene.rho = 0.5;
    scene.geometries = {geometry};
    platform::validate(scene);
    for (const bool along_x : {true, false}) {
      const platform::Combiner comb(scene, along_x);
      const auto counts = comb.counts_for(comb.width());
      for (int k = 0; k < int(comb.kinds().size()); ++k) {
        const int rows = comb.max_rows(k);
        REQUIRE(rows > 1);
        platform::Layout l;
        l.rows_along_x = along_x;
        l.sections.push_back({k, rows, comb.kinds()[std::size_t(k)].o.low[1]});
        l.counts = {counts[std::size_t(k)][std::size_t(rows)]};
        std::vector<platform::Oriented> turned;
        const auto parts = platform::place(comb, l, turned);
        INFO(geometry.name << " kind " << k << (along_x ? ", rows along x" : ", rows along y"));
        CHECK(platform::certify(scene, parts).holds(scene.rho));
      }
    }
  }
}

TEST_CASE("platform: a union packs by its members, closer than its convex hull", "[platform]") {
  platform::Scene scene;
  scene.x = 50;
  scene.y = 40;
  scene.geometries = {plus_sign(false), plus_sign(true)};
  platform::validate(scene);
  const auto plus = platform::orient(scene, 0, false), hull = platform::orient(scene, 1, false);
  CHECK(plus.members.size() == 2);
  CHECK(plus.low[2] == Approx(2));
  // Rows of pluses nest: 13 mm apart in a row, the next row shifted by half that and 9 mm on
  // (its lower arm between this row's upper arms, ρ from both); the hull's octagons cannot.
  const auto a = platform::best_lattice(plus, scene.rho, 0.05), b = platform::best_lattice(hull, scene.rho, 0.05);
  CHECK(a.p == Approx(13).margin(1e-6));
  CHECK(a.cell() < 0.85 * b.cell());
  const platform::Combiners comb(scene);
  const auto one = platform::single_type(comb, scene, 0), other = platform::single_type(comb, scene, 1);
  CHECK(one.layout.counts[0] > other.layout.counts[1]);
  std::vector<platform::Oriented> turned;
  const auto parts = check_by_brute_force(scene, one, turned);
  CHECK(platform::certify(scene, parts).min_distance == Approx(brute_force(scene, parts).closest).margin(1e-9));
  // A union is no slot for a smaller part (its hull is not the part).
  CHECK_FALSE(platform::contains(plus, hull));
  auto bad = scene;
  bad.geometries[0].members.clear();
  CHECK_THROWS_WITH(platform::validate(bad), Catch::Contains("members"));
  bad = scene;
  bad.geometries[0].members[1] = plus_sign(false);
  CHECK_THROWS_WITH(platform::validate(bad), Catch::Contains("convex"));
  bad = scene;
  bad.geometries[0].members[0].inclination_deg = 10;
  CHECK_THROWS_WITH(platform::validate(bad), Catch::Contains("inclined"));
  bad = scene;
  bad.geometries[0].members[0].position[1] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(platform::validate(bad), Catch::Contains("finite"));
  bad = scene;
  bad.geometries[1].members.push_back(plus_sign(true));
  CHECK_THROWS_WITH(platform::validate(bad), Catch::Contains("only a union"));
  CHECK_THROWS_WITH(
      platform::scene_from_json(nlohmann::json::parse(R"({"components": [{"shape": "union", "members": 3}]})")),
      Catch::Contains("'members'"));
}

TEST_CASE("platform: the pricing's layouts (one and two levels) are certified by brute force", "[platform]") {
  const auto scene = mixed_scene();
  const platform::Combiners comb(scene);
  const int G = int(scene.geometries.size());
  for (bool two : {false, true}) {
    platform::PricingOptions o;
    o.two_level = two;
    for (const std::vector<double>& w :
         {std::vector<double>{1, 1.2, 1.5, 1.1}, std::vector<double>{0, 0, 0, 1}, std::vector<double>{1, 0, 1, 0}}) {
      const auto board = platform::best_linear(comb, w, scene.rho, o);
      std::vector<platform::Oriented> turned;
      const auto parts = platform::place(*board.owner, board.layout, turned);
      int total = 0;
      for (int g = 0; g < G; ++g) total += board.layout.counts[std::size_t(g)];
      REQUIRE(int(parts.size()) == total);
      REQUIRE(total > 0);
      std::vector<int> placed(std::size_t(G), 0);
      for (const auto& p : parts) ++placed[std::size_t(p.geometry)];
      CHECK(placed == board.layout.counts);
      for (int g = 0; g < G; ++g)
        if (w[std::size_t(g)] == 0) CHECK(board.layout.counts[std::size_t(g)] == 0);
      const auto b = brute_force(scene, parts);
      INFO((two ? "two levels" : "one level") << ", " << board.layout.sections.size() << " sections");
      CHECK(b.closest >= scene.rho - 1e-9);
      CHECK(b.outside <= 1e-9);
      CHECK(b.standing);
    }
  }
}

TEST_CASE("platform: the dynamic programme holds at least as many of one type as stage 2's search", "[platform]") {
  const auto scene = mixed_scene();
  const platform::Combiners comb(scene);
  // The section counts by prefix sums are section_count's, for every kind, row count and length.
  for (const auto& c : comb.directions)
    for (const double width : {c.width(), 17.3, 9.0}) {
      const auto counts = c.counts_for(width);
      for (std::size_t k = 0; k < c.kinds().size(); ++k)
        for (int r = 1; r <= c.max_rows(int(k)); ++r)
          CHECK(counts[k][std::size_t(r)] == platform::section_count(c.kinds()[k], width, r));
    }
  for (int g = 0; g < int(scene.geometries.size()); ++g) {
    std::vector<double> w(scene.geometries.size(), 0);
    w[std::size_t(g)] = 1;
    const int dp = platform::best_linear(comb, w, scene.rho).layout.counts[std::size_t(g)];
    const int exhaustive = platform::single_type(comb, scene, g).layout.counts[std::size_t(g)];
    INFO(scene.geometries[std::size_t(g)].name);
    CHECK(dp >= exhaustive);
    CHECK(dp > 0);
  }
}

TEST_CASE("platform: prisms and polyhedra from scene files, bad ones refused", "[platform]") {
  const auto scene = platform::scene_from_json(nlohmann::json::parse(R"({
    "platform": {"x": 40, "y": 30, "height": 20},
    "components": [
      {"name": "tri", "shape": "prism", "sides": 3, "diameter": 5, "length": 4},
      {"name": "wedge", "shape": "polyhedron", "points": [[0,0,0],[4,0,0],[0,3,0],[4,3,0],[0,0,2],[4,0,2]]}]})"));
  platform::validate(scene);
  REQUIRE(scene.geometries.size() == 2);
  CHECK(scene.geometries[0].shape == platform::PartShape::prism);
  CHECK(scene.geometries[1].points.size() == 6);
  const auto o = platform::orient(scene, 1, false);
  CHECK(o.low[0] + o.high[0] == Approx(4).margin(1e-9));  // the wedge's extents
  CHECK(o.low[2] + o.high[2] == Approx(2).margin(1e-9));
  const platform::Combiners comb(scene);
  std::vector<platform::Oriented> turned;
  check_by_brute_force(scene, platform::best_linear(comb, {1, 1}, scene.rho), turned);

  // A hexagonal prism allowed upright or lying: in a building space lower than it, only lying.
  const auto lying = platform::scene_from_json(nlohmann::json::parse(R"({
    "platform": {"x": 30, "y": 24, "height": 6},
    "components": [{"name": "hex", "shape": "prism", "sides": 6, "diameter": 4, "length": 9,
                    "orientations": [[0, 0, 0], [0, 90, 0]]}]})"));
  platform::validate(lying);
  const platform::Combiners lying_comb(lying);
  REQUIRE(lying_comb.directions[0].kinds().size() == 2);  // lying, along and across the rows
  for (const auto& k : lying_comb.directions[0].kinds()) CHECK(k.o.low[2] + k.o.high[2] <= 6);
  std::vector<platform::Oriented> flat_turned;
  check_by_brute_force(lying, platform::best_linear(lying_comb, {1}, lying.rho), flat_turned);

  const auto refuse = [](const char* text, const char* says) {
    CHECK_THROWS_WITH(platform::validate(platform::scene_from_json(nlohmann::json::parse(text))),
                      Catch::Contains(says));
  };
  refuse(R"({"components": [{"shape": "prism", "sides": 2}]})", "3 to 4096 sides");
  refuse(R"({"components": [{"shape": "polyhedron"}]})", "points");
  refuse(R"({"components": [{"shape": "polyhedron", "points": [[0,0,0],[1,0,0],[0,1,0]]}]})", "4 points");
  refuse(R"({"components": [{"shape": "blob"}]})", "'blob'");
  refuse(R"({"components": [{"length": 5, "diameter": 2, "orientations": [[0, 90, 0]]}]})",
         "prisms, polyhedra and unions");
  refuse(R"({"components": [{"shape": "prism", "orientations": [[0, 90]]}]})", "[a, b, c]");
  refuse(R"({"components": [{"shape": "polyhedron", "points_file": "/nonexistent.xyz"}]})", "cannot read");
}

#if PHIPACK_WITH_3MF
TEST_CASE("platform: a 3MF build file reads back with every part at its placement", "[platform]") {
  const auto scene = mixed_scene();
  const platform::Combiners comb(scene);
  const auto board = platform::best_linear(comb, {1, 1, 1, 1}, scene.rho);
  std::vector<platform::Oriented> turned;
  const auto parts = platform::place(*board.owner, board.layout, turned);
  std::vector<platform::PartMesh> meshes;
  std::vector<const platform::Oriented*> mesh_of;
  std::vector<platform::BuildItem> items;
  for (const auto& p : parts) {
    auto it = std::find(mesh_of.begin(), mesh_of.end(), p.o);
    if (it == mesh_of.end()) {
      // A box around the part stands in for its mesh: the file's structure is under test.
      platform::PartMesh m{"part", {}, {{0, 1, 2}, {0, 2, 3}}};
      for (int k = 0; k < 4 + int(meshes.size()); ++k) m.vertices.push_back({double(k % 2), double(k / 2), 0});
      meshes.push_back(m);
      mesh_of.push_back(p.o);
      it = mesh_of.end() - 1;
    }
    auto at = phipack::to_placement(p.o->rotation);
    at.translation = p.position;
    items.push_back({int(it - mesh_of.begin()), at});
  }
  const std::string path = "phipack-test-platform.3mf";
  platform::write_3mf(path, meshes, items);
  const auto read = platform::read_3mf_items(path);
  std::remove(path.c_str());
  REQUIRE(read.size() == items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    CHECK(read[i].vertices == meshes[std::size_t(items[i].mesh)].vertices.size());
    CHECK((read[i].at.translation - items[i].at.translation).norm() < 1e-4);  // single precision in the file
    CHECK((read[i].at.rotation - items[i].at.rotation).norm() < 1e-6);
  }
  CHECK_THROWS(platform::read_3mf_items("/nonexistent/platform.3mf"));
}
#endif

#if PHIPACK_WITH_CLP
#include <phipack/lp/clp_backend.hpp>
#if PHIPACK_WITH_CBC
#include <phipack/lp/cbc_backend.hpp>
#endif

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
  const auto greedy = platform::greedy_plan(comb, scene, singles);
#if PHIPACK_WITH_CBC
  const auto cs = platform::cutting_stock(comb, scene, singles, phipack::lp::ClpSolver{}, {}, phipack::lp::CbcSolver{});
  CHECK(cs.integer_platforms >= cs.lower_bound);
  CHECK(cs.integer_platforms <= cs.rounded_platforms);
  // Every plan is made of the columns, so one proven optimal over them is the plan.
  CHECK((!cs.integer_proven || cs.integer_platforms == cs.plan.platforms));
#else
  const auto cs = platform::cutting_stock(comb, scene, singles, phipack::lp::ClpSolver{});
#endif
  CHECK(cs.plan.platforms <= std::min(cs.rounded_platforms, cs.residual_platforms));
  REQUIRE(cs.leftover_platforms > 0);
  CHECK(cs.plan.platforms <= cs.leftover_platforms);
  CHECK(cs.leftover_platforms >= cs.lower_bound);
  // The leftovers' stacks hold what is left and are certified like every layout.
  const auto stacks = platform::leftover_layouts(comb, scene, {150, 90, 40});
  std::vector<long> held(3, 0);
  for (const auto& b : stacks)
    for (int g = 0; g < 3; ++g) held[std::size_t(g)] += b.layout.counts[std::size_t(g)];
  CHECK(held[0] >= 150);
  CHECK(held[1] >= 90);
  CHECK(held[2] >= 40);
  for (const auto& b : stacks) {
    std::vector<platform::Oriented> turned;
    const auto parts = platform::place(*b.owner, b.layout, turned);
    CHECK(platform::certify(scene, parts).min_distance >= scene.rho - 1e-9);
    CHECK(b.layout.counts[0] + b.layout.counts[1] + b.layout.counts[2] == int(parts.size()));
  }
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

TEST_CASE("platform: plan() is the planner in one call, every platform certified", "[platform]") {
  auto scene = platform::scheithauer2023_scene();
  scene.x = 50;
  scene.y = 40;
  for (auto& g : scene.geometries) g.demand = 120;
  platform::PlanOptions options;
  options.cutting_stock = false;
  std::vector<platform::PlanStage> stages;
  const auto r =
      platform::plan(scene, options, [&](platform::PlanStage s, const platform::PlanResult&) { stages.push_back(s); });
  CHECK(stages == std::vector<platform::PlanStage>{platform::PlanStage::lattices, platform::PlanStage::plans,
                                                   platform::PlanStage::certified});
  CHECK(r.certified(scene.rho));
  REQUIRE(r.exhaustive);
  REQUIRE(r.mix);
  CHECK(r.plan.platforms <= r.one_type.platforms);
  for (std::size_t g = 0; g < 3; ++g) CHECK(r.plan.produced[g] >= scene.geometries[g].demand);
  // Boards: the three singles, the mix, then one per job of the plan, each as certify() finds it.
  REQUIRE(r.boards.size() == 4 + r.plan.jobs.size());
  CHECK(r.first_plan_board == 4);
  CHECK(r.boards[0].name == "single CG1");
  CHECK(r.boards[3].name == "mix");
  for (const auto& b : r.boards) {
    CHECK(b.certificate.min_distance == platform::certify(scene, b.parts).min_distance);
    CHECK(b.certificate.pairs == phipack::certify(b.packing, {scene.rho}).pairs);
    CHECK(b.packing.size() >= b.parts.size());  // a union is several members
    int parts = 0;
    for (int c : b.board.layout.counts) parts += c;
    CHECK(int(b.parts.size()) == parts);
  }
  CHECK(r.baseline.platforms > 0);
  CHECK(r.baseline.single[0] > 0);
  // Bad input: a part larger than the building space, a bad option.
  auto big = scene;
  big.geometries[1].diameter = 60;
  CHECK_THROWS_WITH(platform::plan(big, options), Catch::Contains("CG2") && Catch::Contains("larger"));
  options.max_sections = 0;
  CHECK_THROWS_WITH(platform::plan(scene, options), Catch::Contains("max_sections"));
}
