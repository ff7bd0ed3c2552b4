#include <catch2/catch.hpp>
#include <phipack/shapes/convex_polyhedron.hpp>
#include <phipack/shapes/generators.hpp>

#include <limits>

#include "support/reference.hpp"

using namespace phipack;

namespace {
const double pi = 3.141592653589793;
}

TEST_CASE("Platonic solids: counts, volume, mean width", "[shapes][polyhedron]") {
  const double a = 2.5;
  struct Expect {
    PlatonicSolid kind;
    std::size_t v, e, f;
    double volume, mean_width;
  };
  const double acos13 = std::acos(1.0 / 3.0);
  const Expect cases[] = {
      {PlatonicSolid::tetrahedron, 4, 6, 4, a * a * a / (6 * std::sqrt(2.0)), 6 * a * (pi - acos13) / (4 * pi)},
      {PlatonicSolid::cube, 8, 12, 6, a * a * a, 1.5 * a},
      {PlatonicSolid::octahedron, 6, 12, 8, std::sqrt(2.0) / 3 * a * a * a, 12 * a * acos13 / (4 * pi)},
      {PlatonicSolid::dodecahedron, 20, 30, 12, (15 + 7 * std::sqrt(5.0)) / 4 * a * a * a,
       30 * a * (pi - std::acos(-1 / std::sqrt(5.0))) / (4 * pi)},
      {PlatonicSolid::icosahedron, 12, 30, 20, 5 * (3 + std::sqrt(5.0)) / 12 * a * a * a,
       30 * a * (pi - std::acos(-std::sqrt(5.0) / 3)) / (4 * pi)},
  };
  for (const auto& c : cases) {
    const auto p = platonic_solid<double>(c.kind, a);
    CAPTURE(static_cast<int>(c.kind));
    REQUIRE(p.vertices().size() == c.v);
    REQUIRE(p.edges().size() == c.e);
    REQUIRE(p.faces().size() == c.f);
    REQUIRE(p.volume() == Approx(c.volume).epsilon(1e-13));
    REQUIRE(p.mean_width() == Approx(c.mean_width).epsilon(1e-13));
    REQUIRE(p.centroid().norm() < 1e-13);
    // The exact edge formula agrees with integrating the support function over directions.
    REQUIRE(ref::numeric_mean_width([&](const Vec3<double>& n) { return p.support_value(n); }) ==
            Approx(p.mean_width()).epsilon(1e-5));
  }
}

TEST_CASE("polyhedron from vertices and faces, either orientation", "[shapes][polyhedron]") {
  std::vector<Vec3<double>> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? 2 : 0, i & 2 ? 1 : 0, i & 4 ? 3 : 0);
  // Faces of the box, some clockwise and some counter-clockwise from outside.
  std::vector<std::vector<int>> f = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  const auto box = ConvexPolyhedron<double>::from_vertices_faces(v, f);
  REQUIRE(box.volume() == Approx(6.0));
  REQUIRE(box.mean_width() == Approx((2.0 + 1.0 + 3.0) / 2.0));  // box: (a + b + c)/2
  REQUIRE((box.centroid() - Vec3<double>(1, 0.5, 1.5)).norm() < 1e-14);
  for (std::size_t i = 0; i < box.faces().size(); ++i) {
    // outward: the centroid is behind every face
    const Vec3<double>& p0 = box.vertices()[static_cast<std::size_t>(box.faces()[i][0])];
    REQUIRE(box.face_normal(i).dot(box.centroid() - p0) < 0);
  }
  const auto c = box.centered();
  REQUIRE(c.centroid().norm() < 1e-15);
  REQUIRE(c.bounding_radius() == Approx(std::sqrt(1 + 0.25 + 2.25)));
  REQUIRE(c.scaled_to_mean_width(7.0).mean_width() == Approx(7.0).epsilon(1e-14));
}

TEST_CASE("hull of a point cloud drops interior points and merges coplanar facets", "[shapes][polyhedron]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  std::vector<Vec3<double>> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  for (int i = 0; i < 100; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  pts.emplace_back(1, 0.5, 0.25);  // on a face: not a vertex of the hull
  const auto cube = ConvexPolyhedron<double>::from_points(pts);
  REQUIRE(cube.vertices().size() == 8);
  REQUIRE(cube.faces().size() == 6);
  REQUIRE(cube.volume() == Approx(8.0));
}

TEST_CASE("bad polyhedra get clear errors", "[shapes][polyhedron][errors]") {
  using P = ConvexPolyhedron<double>;
  std::vector<Vec3<double>> three = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  REQUIRE_THROWS_WITH(P::from_points(three), Catch::Contains("at least four"));
  std::vector<Vec3<double>> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1e-17}};
  REQUIRE_THROWS_WITH(P::from_points(flat), Catch::Contains("coplanar"));
  std::vector<Vec3<double>> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  REQUIRE_THROWS_WITH(P::from_points(line), Catch::Contains("collinear"));
  std::vector<Vec3<double>> nan = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::nan("")}};
  REQUIRE_THROWS_WITH(P::from_points(nan), Catch::Contains("not finite"));
  std::vector<Vec3<double>> same(5, Vec3<double>(1, 2, 3));
  REQUIRE_THROWS_AS(P::from_points(same), invalid_input);

  // A non-convex "roof": vertex 4 pushed inside the box's top face.
  std::vector<Vec3<double>> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  REQUIRE_THROWS_WITH(P::from_vertices_faces(v, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}}), Catch::Contains("four faces"));
  REQUIRE_THROWS_WITH(P::from_vertices_faces(v, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 7}}),
                      Catch::Contains("does not exist"));
  REQUIRE_THROWS_WITH(P::from_vertices_faces(v, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {0, 1, 2}}),
                      Catch::Contains("closed"));
  std::vector<Vec3<double>> dent = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {0.2, 0.2, 0.2}};
  REQUIRE_THROWS_AS(P::from_vertices_faces(dent, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 4}, {2, 3, 4}, {3, 1, 4}}),
                    invalid_input);
  REQUIRE_THROWS_AS(platonic_solid<double>(PlatonicSolid::cube, 0.0), invalid_input);
  REQUIRE_THROWS_AS(platonic_solid<double>(PlatonicSolid::cube, 1.0).scaled(-1.0), invalid_input);
}

TEST_CASE("convex polyhedron: the climb to a support vertex does not stop beside an edge perpendicular to n",
          "[shapes][polyhedron]") {
  // A regression found by fuzzing from_points: 34 vertices (so the support climbs the vertex
  // graph), and the climb from the cube-map start for n = (0.6, 0.8, 0) reached a vertex whose
  // neighbour has exactly its value, with a higher vertex beyond: 4.7e-16 short, 3e-5 of the size.
  const std::vector<Vec3<double>> points{{-1.257466317141168e-11, 1.0823901571017588e-13, 1.6800739443047451e-13},
                                         {-1.257466317141168e-11, 1.0823901571017588e-13, 1.6800739443077774e-13},
                                         {-1.2574663171536371e-11, 1.088237875146081e-13, -8.762739094670275e-14},
                                         {-1.2574663171989233e-11, -5.7058597825987797e-14, -8.7627370978180235e-14},
                                         {-1.2574663319265526e-11, -1.0886775132415907e-13, 8.0380018192168426e-14},
                                         {-1.2574664008865104e-11, 1.8709045834543618e-14, 1.6745974772567073e-13},
                                         {-1.2574701020702996e-11, -5.6854876756827635e-14, -1.3650600615330343e-13},
                                         {-1.2583860567758061e-11, 1.0900745759746619e-13, -5.4684562500238081e-14},
                                         {-1.2584352921637635e-11, -3.5480862438438787e-14, -5.4920610006201278e-14},
                                         {-1.2603346951534794e-11, 1.0900745976782884e-13, -1.1417714441161862e-13},
                                         {-1.3357214953246092e-11, -1.0663724966738833e-13, -4.5831817227730215e-14},
                                         {-1.3605804530635846e-11, 1.8381651854111742e-14, -1.6799541773909906e-13},
                                         {-1.421865259897942e-11, -1.0049094874687865e-13, 1.6800739450901227e-13},
                                         {-1.4218652696798442e-11, 1.0882360837340965e-13, -1.5093388914661569e-13},
                                         {-1.4218652696965391e-11, -3.548146069478584e-14, -5.468136176875685e-14},
                                         {-1.42186526969668e-11, -1.0730422874738004e-13, -8.2054561237637331e-17},
                                         {-1.4218652697111269e-11, 1.0900675226237925e-13, 9.5492087436916773e-14},
                                         {-1.4218652992674579e-11, 1.0900746766801662e-13, 9.553360556827029e-14},
                                         {-1.421872839813605e-11, 1.0900675226237925e-13, 9.5530821658354655e-14},
                                         {-1.4461846413764994e-11, -1.0900747047352891e-13, -8.7626109230240416e-14},
                                         {-1.4461855430676336e-11, -1.0885110521107817e-13, 1.6800728106892984e-13},
                                         {-1.4618288292268609e-11, -1.0892731914472168e-13, 1.6800739450901227e-13},
                                         {-1.4650093550174028e-11, 6.7969363942318037e-14, 1.0475755187032456e-13},
                                         {-1.4812995341972274e-11, -9.7929745967154672e-14, 1.669409213194507e-13},
                                         {-1.4816554455505753e-11, -8.8568568490728282e-14, 1.6800739450873651e-13},
                                         {-1.4822685077146485e-11, -7.0604372084734963e-14, -1.6788386154507213e-13},
                                         {-1.4929196636085436e-11, 1.090041742014661e-13, -5.4634255812932088e-14},
                                         {-1.4929196636103486e-11, -3.5768076270226847e-14, 1.6797835384791069e-13},
                                         {-1.4956023667610058e-11, 1.0900745976782884e-13, -1.1417714441161862e-13},
                                         {-1.4958338023807666e-11, 1.0900747047352893e-13, -1.3637782856918206e-13},
                                         {-1.5026735288359373e-11, 1.8381370568753111e-14, 2.8327662830311244e-14},
                                         {-1.5032591667875551e-11, -6.8129466532425516e-14, 2.8330225138313805e-14},
                                         {-1.5033541642894117e-11, -1.0900747047352893e-13, -8.2054561237637331e-17},
                                         {-1.5045700873761394e-11, -1.0900747047352893e-13, 1.673520572552332e-13},
                                         {-1.5054326972376199e-11, -8.8029757389952844e-14, -1.6800673167960771e-13},
                                         {-1.5055127739805527e-11, 1.8381650784884761e-14, 2.8330646979366558e-14},
                                         {-1.505520123216779e-11, 1.0900414382953254e-13, -1.6800739450901227e-13},
                                         {-1.5055238856351174e-11, 6.1739174004349976e-14, -1.4043498917708924e-13},
                                         {-1.5055239074083791e-11, 1.0900675292227717e-13, -8.7628612657273212e-14},
                                         {-1.5055239082717979e-11, -5.6390668269656948e-14, -1.6788386154507203e-13},
                                         {-1.5055239082747325e-11, 1.0835956817716029e-13, 2.8330658675296526e-14},
                                         {-1.5055239082752375e-11, -1.0900747047352893e-13, -1.6800739450901227e-13},
                                         {-1.5055239082752375e-11, -1.0900747047352893e-13, -8.7627386155680897e-14},
                                         {-1.5055239082752375e-11, -5.6852355784407013e-14, -1.1414105018065774e-13}};
  const Vec3<double> n(0.6, 0.8, 0);
  const auto support_is_exact = [&](const std::vector<Vec3<double>>& set) {
    const auto p = ConvexPolyhedron<double>::from_points(set);
    REQUIRE(p.vertices().size() > ConvexPolyhedron<double>::scan_limit);
    double best = -std::numeric_limits<double>::infinity();
    for (const auto& v : p.vertices()) best = std::max(best, n.dot(v));
    CHECK(n.dot(p.support(n)) == best);
    return p.support_value(n) == best;
  };
  CHECK(support_is_exact(points));
  // And a neighbour 2 ulps below the vertex the climb reached, with a higher vertex beyond.
  const std::vector<Vec3<double>> near_tie{{-1.257466317141168e-11, 1.0823901571017588e-13, 1.6800739443047451e-13},
                                           {-1.257466317141168e-11, 1.0823901571017743e-13, 1.6800739443077774e-13},
                                           {-1.2574663171536371e-11, 1.088237875146081e-13, -8.7627390946702573e-14},
                                           {-1.2574663171989233e-11, -5.7058597825987797e-14, -8.7627370978180235e-14},
                                           {-1.2574663319265526e-11, -1.0886775132415907e-13, 8.0380018192168426e-14},
                                           {-1.2574664008865104e-11, 1.8709045834543618e-14, 1.6745974772567073e-13},
                                           {-1.2574678905158141e-11, -3.5768076270305828e-14, 1.483989315286554e-13},
                                           {-1.2574701020702996e-11, -5.6854876756827635e-14, -1.3650600615330343e-13},
                                           {-1.2583860567758061e-11, 1.0900745759746619e-13, -5.4684562500238081e-14},
                                           {-1.2584352921637635e-11, -3.5480862438438787e-14, -5.4920610006201278e-14},
                                           {-1.2603346951534794e-11, 1.0900745976782884e-13, -1.1417714441161862e-13},
                                           {-1.2733727121293012e-11, -1.0868811264987601e-13, -1.6793040668864612e-13},
                                           {-1.3357214953246092e-11, -1.0663724966738833e-13, -4.5831817227730215e-14},
                                           {-1.3605804530635846e-11, 1.8381651854111742e-14, -1.6799541773909906e-13},
                                           {-1.421865259897942e-11, -1.0049094874687865e-13, 1.6800739450901227e-13},
                                           {-1.4218652653845113e-11, 6.1938772842994793e-14, -1.6538227896981015e-13},
                                           {-1.4218652696965391e-11, -3.548146069478584e-14, -5.468136176875685e-14},
                                           {-1.4218652696966885e-11, -6.8129466532425516e-14, 2.8330225138313805e-14},
                                           {-1.42186526969668e-11, -1.0730422874738004e-13, -8.2054561237637331e-17},
                                           {-1.4218652992674579e-11, 1.0900746766801662e-13, 9.553360556827029e-14},
                                           {-1.421872839813605e-11, 1.0900675226237925e-13, 9.5530821658354655e-14},
                                           {-1.4461846413764994e-11, -1.0900747047352891e-13, -8.7626109230240416e-14},
                                           {-1.4461855430676336e-11, -1.0885110521107817e-13, 1.6800728106892984e-13},
                                           {-1.4618288292268609e-11, -1.0892731914472168e-13, 1.6800739450901227e-13},
                                           {-1.4650093550174028e-11, 6.7969363942318037e-14, 1.0475755187032456e-13},
                                           {-1.4667649096605392e-11, 1.0900745976782884e-13, -1.1417714441161862e-13},
                                           {-1.4812995341972274e-11, -9.7929745967154672e-14, 1.669409213194507e-13},
                                           {-1.4816554455505753e-11, -8.8568568490728282e-14, 1.6800739450873651e-13},
                                           {-1.4929196636085436e-11, 1.090041742014661e-13, -5.4634255812932088e-14},
                                           {-1.4929196636103486e-11, -3.5768076270226847e-14, 1.6797835384791069e-13},
                                           {-1.5026735288359373e-11, 1.8381370568753111e-14, 2.8327662830311244e-14},
                                           {-1.5055127739805527e-11, 1.8381650784884761e-14, 2.8330646979366558e-14},
                                           {-1.505520123216779e-11, 1.0900414382953254e-13, -1.6800739450901227e-13},
                                           {-1.5055209955695326e-11, 1.0900746058736264e-13, -8.7627386155754015e-14},
                                           {-1.5055238856351174e-11, 6.1739174004349976e-14, -1.4043498917708924e-13},
                                           {-1.5055239074011597e-11, 1.0900675292227717e-13, -8.7628612657273212e-14},
                                           {-1.5055239081459108e-11, 1.0815584961045448e-13, -1.6800739450901227e-13},
                                           {-1.5055239082717979e-11, -5.6390668269656948e-14, -1.6788386154507203e-13},
                                           {-1.5055239082747325e-11, 1.0835956817716029e-13, 2.8330658675296526e-14},
                                           {-1.5055239082751836e-11, -5.6854876756781742e-14, -8.7940068698637535e-14},
                                           {-1.5055239082752362e-11, 1.0900747047352893e-13, -1.3637782856918206e-13},
                                           {-1.5055239082752375e-11, -1.0900747047352893e-13, -1.6800739450901227e-13},
                                           {-1.5055239082752375e-11, -1.0900747047352893e-13, -8.7627386155680897e-14},
                                           {-1.5055239082752375e-11, -5.6852355784407013e-14, -1.1414105018065774e-13}};
  CHECK(support_is_exact(near_tie));
}
