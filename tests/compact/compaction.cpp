#include <catch2/catch.hpp>
#include <phipack/compact/compaction.hpp>
#include <phipack/lp/clp_backend.hpp>
#include <phipack/phipack.hpp>
#include <phipack/scene/certificate.hpp>
#include <phipack/scene/shape_set.hpp>

#include <random>

using namespace phipack;

namespace {

// Every pair proven apart (lower bound ≥ 0) and every particle inside: the compaction's promise.
template <class Shape>
void require_certified(const std::vector<Shape>& shapes, const std::vector<int>& shape_of,
                       const std::vector<Placement<double>>& at, const Vec3<double>& box) {
  for (std::size_t i = 0; i < at.size(); ++i) {
    REQUIRE(detail::wall_slack(shapes[std::size_t(shape_of[i])], at[i], box, true) >= 0);
    for (std::size_t j = i + 1; j < at.size(); ++j)
      REQUIRE(detail::pair_lower(shapes[std::size_t(shape_of[i])], at[i], shapes[std::size_t(shape_of[j])], at[j]) >=
              0);
  }
}

// Compacts the packing of `at` in the box and writes the result back to `at`.
template <class Shape>
CompactionReport compacted(const std::vector<Shape>& shapes, const std::vector<int>& shape_of,
                           std::vector<Placement<double>>& at, const Vec3<double>& box, const CompactionOptions& o) {
  Packing<Shape> packing(shapes, shape_of, at, Container{box});
  const auto report = compact(packing, o, lp::ClpSolver{});
  at = packing.placements();
  return report;
}

Mat3<double> random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

}  // namespace

TEST_CASE("cubes stacked apart in a column fall to the floor and onto each other", "[compact]") {
  const std::vector<ConvexPolyhedron<double>> shapes{platonic_solid(PlatonicSolid::cube, 1.0)};
  const Vec3<double> box(1.5, 1.5, 10);
  std::vector<Placement<double>> at;
  for (int k = 0; k < 4; ++k) at.push_back(Placement<double>::translated({0.75, 0.75, 1.0 + 2.0 * k}));
  const std::vector<int> shape_of(at.size(), 0);
  CompactionOptions o;
  o.step = 0.25;
  o.max_steps = 200;
  const auto report = compacted(shapes, shape_of, at, box, o);
  require_certified(shapes, shape_of, at, box);
  CHECK(report.potential_before == Approx(4.0));
  CHECK(report.potential_after == Approx(2.0).margin(1e-3));
  // Face on face, the stack ends 4 high, up to the margins the rows keep.
  for (int k = 0; k < 4; ++k) CHECK(at[std::size_t(k)].translation[2] == Approx(0.5 + k).margin(1e-3));
  for (const auto& s : report.steps) CHECK(s.status == lp::LpStatus::optimal);
}

TEST_CASE("random polyhedra compact under gravity, certified, and fixed ones stay put", "[compact]") {
  std::mt19937_64 rng(7);
  std::vector<ConvexPolyhedron<double>> shapes;
  for (int k = 0; k < 3; ++k) shapes.push_back(random_convex_polyhedron<double>(rng).scaled_to_mean_width(1.0));
  const Vec3<double> box(4, 4, 12);
  std::vector<Placement<double>> at;
  std::vector<int> shape_of;
  // A dilute random packing: rejection of overlapping draws.
  for (int tries = 0; at.size() < 24 && tries < 5000; ++tries) {
    const int k = int(rng() % shapes.size());
    const double r = shapes[std::size_t(k)].bounding_radius();
    Placement<double> p{{r + (4 - 2 * r) * unit_uniform(rng), r + (4 - 2 * r) * unit_uniform(rng),
                         r + (12 - 2 * r) * unit_uniform(rng)},
                        random_rotation(rng)};
    bool free = true;
    for (std::size_t j = 0; j < at.size() && free; ++j)
      free = signed_distance(shapes[std::size_t(k)], p, shapes[std::size_t(shape_of[j])], at[j]).lower > 0.01;
    if (free) at.push_back(p), shape_of.push_back(k);
  }
  REQUIRE(at.size() == 24);
  CompactionOptions o;
  o.threads = 2;
  o.movable.assign(at.size(), 1);
  o.movable[0] = 0;
  const auto fixed = at[0];
  const auto report = compacted(shapes, shape_of, at, box, o);
  require_certified(shapes, shape_of, at, box);
  CHECK(report.potential_after < report.potential_before - 1.0);
  CHECK(at[0].translation == fixed.translation);
  CHECK(at[0].rotation == fixed.rotation);
  for (const auto& p : at) CHECK((p.rotation.transpose() * p.rotation - Mat3<double>::Identity()).norm() < 1e-12);
}

TEST_CASE("a scene of cylinders and spheres compacts through its shape set, and unions by parts", "[compact]") {
  using Set = ShapeSet<Sphere<double>, Cylinder<double>>;
  const std::vector<Set> shapes{Sphere<double>(0.5), Cylinder<double>(0.4, 1.2)};
  const Vec3<double> box(2, 2, 8);
  std::vector<Placement<double>> at{Placement<double>::translated({1, 1, 1}), Placement<double>::translated({1, 1, 3}),
                                    Placement<double>::translated({1.1, 0.9, 5})};
  const std::vector<int> shape_of{0, 1, 0};
  CompactionOptions o;
  o.step = 0.2;
  const auto report = compacted(shapes, shape_of, at, box, o);
  for (std::size_t i = 0; i < at.size(); ++i)
    for (std::size_t j = i + 1; j < at.size(); ++j)
      REQUIRE(signed_distance(shapes[std::size_t(shape_of[i])], at[i], shapes[std::size_t(shape_of[j])], at[j]).lower >=
              0);
  CHECK(report.potential_after < report.potential_before - 1.0);
  CHECK(at[0].translation[2] == Approx(0.5).margin(1e-3));  // the sphere on the floor

  // A dumbbell: two spheres on a cylinder's axis, compacted as one body.
  using Bell = Union<Cylinder<double>, Sphere<double>, Sphere<double>>;
  const std::vector<Bell> bells{
      Bell(Part<Cylinder<double>>{Cylinder<double>(0.2, 1.0), {}},
           Part<Sphere<double>>{Sphere<double>(0.35), Placement<double>::translated({0, 0, 0.6})},
           Part<Sphere<double>>{Sphere<double>(0.35), Placement<double>::translated({0, 0, -0.6})})};
  std::vector<Placement<double>> b{Placement<double>::translated({1, 1, 1.2}),
                                   Placement<double>::translated({1, 1, 4})};
  const std::vector<int> bell_of{0, 0};
  const auto r2 = compacted(bells, bell_of, b, box, o);
  CHECK(detail::pair_lower(bells[0], b[0], bells[0], b[1]) >= 0);
  CHECK(detail::wall_slack(bells[0], b[1], box, true) >= 0);
  CHECK(r2.potential_after == Approx(1.9).margin(1e-3));  // standing on end, one on the other
}

TEST_CASE("compaction rejects bad input with a clear error, naming the field", "[compact]") {
  const std::vector<ConvexPolyhedron<double>> shapes{platonic_solid(PlatonicSolid::cube, 1.0)};
  Packing<ConvexPolyhedron<double>> p(shapes, {0}, {Placement<double>::translated({1, 1, 1})}, Container{{2, 2, 2}});
  const CompactionOptions o;
  const auto refuses = [&](const CompactionOptions& bad, const std::string& field) {
    try {
      compact(p, bad, lp::ClpSolver{});
      FAIL("accepted bad " << field);
    } catch (const invalid_input& e) {
      CHECK_THAT(e.what(), Catch::Matchers::Contains(field));
    }
  };
  auto bad = o;
  bad.gravity = Vec3<double>::Zero();
  refuses(bad, "gravity");
  bad = o;
  bad.movable = {1, 1};
  refuses(bad, "movable");
  bad = o;
  bad.step = -1;
  refuses(bad, "step");
  bad = o;
  bad.floor = 0;
  refuses(bad, "floor");
  bad = o;
  bad.margin = std::numeric_limits<double>::infinity();
  refuses(bad, "margin");
  Packing<ConvexPolyhedron<double>> loose(shapes, {0}, p.placements());  // no container
  CHECK_THROWS_AS(compact(loose, o, lp::ClpSolver{}), invalid_input);
  bad = o;
  bad.max_steps = 1;
  CHECK(compact(p, bad, lp::ClpSolver{}).stopped == CompactionStop::max_steps);
}

TEST_CASE("LP compaction stages: blocks, the pairs within reach, the walls, the moves", "[compact]") {
  // A 4 × 4 × 4 lattice of cubes 0.1 apart, blocks of about 8: every movable cube in one block,
  // the blocks from the bottom up.
  const std::vector<ConvexPolyhedron<double>> shapes{platonic_solid<double>(PlatonicSolid::cube, 1.0)};
  std::vector<Placement<double>> at;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        at.push_back(Placement<double>::translated({0.55 + 1.1 * x, 0.55 + 1.1 * y, 0.55 + 1.1 * z}));
  Packing<ConvexPolyhedron<double>> packing(shapes, std::vector<int>(at.size(), 0), at, Container{{4.4, 4.4, 4.4}});
  CompactionOptions o;
  o.block_particles = 8;
  o.movable.assign(at.size(), 1);
  o.movable[5] = 0;
  const auto [scene, placements] = detail::prepare_compaction(packing, o, "test");
  auto work = placements;
  ThreadCrew crew(1);
  detail::LpCompaction<ConvexPolyhedron<double>> lp({packing, work, scene, crew, work.size()}, o);
  lp.begin_step(0.05, 0.02);
  const auto blocks = lp.blocks(0);
  std::vector<int> seen(at.size(), 0);
  double lowest_top = -1;
  for (const auto& b : blocks) {
    double low = 1e300;
    for (std::size_t i : b) ++seen[i], low = std::min(low, work[i].translation.z());
    CHECK(low >= lowest_top - 1e-12);  // bottom up
    lowest_top = low;
  }
  for (std::size_t i = 0; i < at.size(); ++i) CHECK(seen[i] == (i == 5 ? 0 : 1));
  // The pairs of a block: each face neighbour is 0.1 away, within the step's reach; a cube in a
  // corner is 0.05 from its walls.
  std::vector<std::size_t> corner{0, 1};
  lp.activate(corner);
  const auto pairs = lp.measure_pairs(corner);
  int with_contacts = 0;
  for (const auto& p : pairs) with_contacts += p.contacts.empty() ? 0 : 1;
  CHECK(with_contacts >= 3);
  for (const auto& p : pairs)
    for (const auto& c : p.contacts) CHECK(c.d.lower >= 0.1 - 1e-9);
  const auto walls = lp.measure_walls(corner);
  CHECK(walls.slack[0] == Approx(0.05));
  CHECK(walls.required[0] == Approx(0.5 * std::min(0.05, 0.5 * 2e-6 * scene.mean_radius)));
  lp.deactivate(corner);
}
