#include <catch2/catch.hpp>
#include <phipack/compact/compaction.hpp>
#include <phipack/lp/clp_backend.hpp>
#include <phipack/phipack.hpp>
#include <phipack/scene/certificate.hpp>
#include <phipack/scene/shape_set.hpp>

#include <random>

using namespace phipack;

namespace {

// Every pair proven apart (lower bound ≥ 0) and every particle proven inside: the compaction's promise.
template <class Shape>
void require_certified(const std::vector<Shape>& shapes, const std::vector<int>& shape_of,
                       const std::vector<Placement<double>>& at, const Vec3<double>& box) {
  const auto c = certify(Packing<Shape>(shapes, shape_of, at, Container{box, true}));
  INFO("closest pair " << c.closest.first << ", " << c.closest.second << " at " << c.min_distance << "; worst outside "
                       << c.worst_outside);
  REQUIRE(c.holds());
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
  CHECK(certify(Packing<Bell>(bells, bell_of, b, Container{box, true})).holds());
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
