// The packing certificate: a planted overlap and a planted wall violation are found, the closest
// pair is named, touching pairs are counted, unions are certified by their parts, and a packing
// refuses bad input when it is built.
#include <phipack/scene/certificate.hpp>
#include <phipack/shapes/cylinder.hpp>
#include <phipack/shapes/generators.hpp>
#include <phipack/shapes/shape_union.hpp>
#include <phipack/shapes/sphere.hpp>

#include <catch2/catch.hpp>

using phipack::Container;
using phipack::Packing;
using phipack::Placement;
using phipack::Vec3;

TEST_CASE("certify: a row of cubes, with gaps, contacts, an overlap and a wall", "[scene][certify]") {
  const std::vector<phipack::ConvexPolyhedron<double>> shapes{
      phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0)};
  std::vector<Placement<double>> at;
  for (int i = 0; i < 5; ++i) at.push_back(Placement<double>::translated({1 + 1.25 * i, 1, 1}));
  std::vector<int> shape_of(at.size(), 0);
  Packing packing(shapes, shape_of, at, Container{{7, 2, 2}});
  phipack::CertifyOptions<double> o;
  o.contact = 1e-9;
  o.reach = 0.3;  // every neighbour is 0.25 away: all four neighbour pairs are certified
  auto c = phipack::certify(packing, o);
  CHECK(c.pairs == 4);
  CHECK(c.min_distance == Approx(0.25).margin(1e-12));
  CHECK(c.worst_outside == 0);
  CHECK(c.contacts == 0);
  CHECK(c.holds(0.2499));
  CHECK_FALSE(c.holds(0.2501));

  at[2].translation[0] -= 0.25;  // touching its left neighbour
  at[3].translation[0] = 6.0;
  at[4].translation[0] = 6.8;  // 0.2 deep into 3, and past the wall at x = 7 by 0.3
  packing.set_placements(at);
  c = phipack::certify(packing, o);
  CHECK(c.min_distance == Approx(-0.2).margin(1e-9));
  CHECK(c.closest == std::pair<int, int>{3, 4});
  CHECK(c.worst_outside == Approx(0.3).margin(1e-12));
  CHECK(c.contacts >= 1);
  CHECK_FALSE(c.holds());

  // Without a lid the top is open: a cube through z = 2 is inside.
  at = {Placement<double>::translated({1, 1, 1.8})};
  const Packing open(shapes, {0}, at, Container{{7, 2, 2}, false});
  CHECK(phipack::certify(open).worst_outside == 0);
  const Packing lidded(shapes, {0}, at, Container{{7, 2, 2}, true});
  CHECK(phipack::certify(lidded).worst_outside == Approx(0.3).margin(1e-12));
}

TEST_CASE("certify: an overlap of 1e-12 fails, a gap of 1e-12 holds, a wall crossed by 1e-13 is found",
          "[scene][certify]") {
  // There is no tolerance: the bounds are proven, and tight to about 1e-14 for unit cubes.
  const std::vector<phipack::ConvexPolyhedron<double>> shapes{
      phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0)};
  for (const double gap : {-1e-12, 1e-12}) {
    const std::vector<Placement<double>> at{Placement<double>::translated({1, 1, 1}),
                                            Placement<double>::translated({2 + gap, 1, 1})};
    const auto c = phipack::certify(Packing(shapes, {0, 0}, at, Container{{7, 2, 2}}));
    INFO("gap " << gap << ", proven lower bound " << c.min_distance);
    CHECK(c.min_distance <= gap);  // a lower bound
    CHECK(c.holds() == (gap > 0));
    CHECK(c.worst_outside == 0);
  }
  for (const double out : {1e-13, -1e-12}) {  // the right face past the wall at x = 7, or inside it
    const auto c = phipack::certify(
        Packing(shapes, {0}, {Placement<double>::translated({6.5 + out, 1, 1})}, Container{{7, 2, 2}}));
    INFO("past the wall by " << out << ", proven violation " << c.worst_outside);
    if (out > 0) CHECK(c.worst_outside >= out);  // an upper bound on the violation
    CHECK(c.holds() == (out < 0));
  }
}

TEST_CASE("certify: shape sets, and a packing refuses bad input when it is built", "[scene][certify]") {
  using Set = phipack::ShapeSet<phipack::Sphere<double>, phipack::Cylinder<double>>;
  const std::vector<Set> shapes{phipack::Sphere<double>(1.0), phipack::Cylinder<double>(0.5, 2)};
  const std::vector<Placement<double>> at{Placement<double>::translated({0, 0, 0}),
                                          Placement<double>::translated({1.75, 0, 0})};
  const auto c = phipack::certify(Packing(shapes, {0, 1}, at));
  CHECK(c.pairs == 1);
  CHECK(c.min_distance == Approx(0.25).margin(1e-9));
  CHECK_THROWS_AS(Packing(shapes, {0, 2}, at), phipack::invalid_input);
  CHECK_THROWS_AS(Packing(shapes, {0}, at), phipack::invalid_input);
  CHECK_THROWS_AS(Packing(shapes, {0, 1}, at, Container{{1, 0, 1}}), phipack::invalid_input);
  CHECK_THROWS_AS(Packing(shapes, {0, 1}, at, std::nullopt, {0}), phipack::invalid_input);
  auto turned = at;
  turned[1].rotation(0, 0) = 2;  // not a rotation
  CHECK_THROWS_AS(Packing(shapes, {0, 1}, turned), phipack::invalid_input);
  Packing p(shapes, {0, 1}, at);
  auto far = at[1];
  far.translation[0] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(p.set_placement(1, far), phipack::invalid_input);
  CHECK(p.placement(1).translation[0] == 1.75);  // a refused move leaves the packing as it was
  CHECK_THROWS_AS(p.set_container(Container{{1, 1, -1}}), phipack::invalid_input);
  CHECK(!p.container());
  CHECK_THROWS_AS(p.require_container("compact"), phipack::invalid_input);
}

namespace {
/// An a × b × 1 bar, centred.
phipack::ConvexPolyhedron<double> bar(double a, double b) {
  std::vector<Vec3<double>> v;
  for (const double x : {-a / 2, a / 2})
    for (const double y : {-b / 2, b / 2})
      for (const double z : {-0.5, 0.5}) v.push_back({x, y, z});
  return phipack::ConvexPolyhedron<double>::from_points(v);
}
}  // namespace

TEST_CASE("certify: the members of one composed object are not checked against each other", "[scene][certify]") {
  // Two plus signs, each two crossed bars; the bars of one plus overlap, the pluses are 0.5 apart.
  const std::vector<phipack::ConvexPolyhedron<double>> shapes{bar(3, 1), bar(1, 3)};
  const std::vector<Placement<double>> at{
      Placement<double>::translated({0, 0, 0}), Placement<double>::translated({0, 0, 0}),
      Placement<double>::translated({3.5, 0, 0}), Placement<double>::translated({3.5, 0, 0})};
  const std::vector<int> shape_of{0, 1, 0, 1};
  phipack::CertifyOptions<double> o;
  o.reach = 1;
  CHECK(phipack::certify(Packing(shapes, shape_of, at), o).min_distance < 0);  // as four objects: overlaps
  const auto c = phipack::certify(Packing(shapes, shape_of, at, std::nullopt, {0, 0, 1, 1}), o);
  CHECK(c.min_distance == Approx(0.5).margin(1e-9));
  CHECK(c.closest == std::pair<int, int>{0, 2});  // the two horizontal bars
}

TEST_CASE("certify: a union is certified by its parts", "[scene][certify]") {
  using Plus = phipack::Union<phipack::ConvexPolyhedron<double>, phipack::ConvexPolyhedron<double>>;
  using phipack::Part;
  const std::vector<Plus> shapes{Plus(Part<phipack::ConvexPolyhedron<double>>{bar(3, 1), {}},
                                      Part<phipack::ConvexPolyhedron<double>>{bar(1, 3), {}})};
  // Side by side 0.5 apart; then the second moved along y so that its bar along y reaches 0.25
  // into the first's.
  std::vector<Placement<double>> at{Placement<double>::translated({0, 0, 0}),
                                    Placement<double>::translated({3.5, 0, 0})};
  phipack::CertifyOptions<double> o;
  o.reach = 1;
  auto c = phipack::certify(Packing(shapes, {0, 0}, at, Container{{10, 10, 10}}), o);
  CHECK(c.pairs == 1);
  CHECK(c.min_distance == Approx(0.5).margin(1e-9));
  CHECK(c.worst_outside == Approx(1.5).margin(1e-9));  // the first plus reaches 1.5 below each wall at 0
  at[1].translation = {0, 2.75, 0};
  c = phipack::certify(Packing(shapes, {0, 0}, at), o);
  CHECK(c.min_distance == Approx(-0.25).margin(1e-9));
}
