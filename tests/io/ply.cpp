// The PLY of a packing (phipack/io/ply.hpp): what ParaView and MeshLab read — the header's counts,
// every object's vertices placed, triangles indexing them, one colour per object.
#include <phipack/io/ply.hpp>
#include <phipack/shapes/generators.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

TEST_CASE("ply: a packing's objects as placed meshes, counted in the header", "[io]") {
  using Set = phipack::ShapeSet<phipack::ConvexPolyhedron<double>, phipack::Sphere<double>, phipack::Cylinder<double>>;
  const std::vector<Set> shapes{phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0),
                                phipack::Sphere<double>(0.5), phipack::Cylinder<double>(0.3, 1.0)};
  const std::vector<phipack::Placement<double>> at{
      phipack::to_placement(phipack::Pose<double>{{1, 1, 1}, {0.3, 0.7, 0.1}}),
      phipack::Placement<double>::translated({3, 1, 1}), phipack::Placement<double>::translated({5, 1, 1})};
  const phipack::Packing<Set> packing(shapes, {0, 1, 2}, at, phipack::Container{{7, 2, 2}});
  const std::string path = (std::filesystem::temp_directory_path() / "phipack-test.ply").string();
  phipack::write_ply(path, packing, 12);
  std::ifstream in(path);
  std::string line, word;
  std::size_t vertices = 0, faces = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream s(line);
    s >> word;
    if (word == "element") {
      s >> word;
      (word == "vertex" ? vertices : faces) = [&] {
        std::size_t n;
        s >> n;
        return n;
      }();
    }
  }
  const auto sphere = phipack::local_mesh(phipack::Sphere<double>(0.5), 12);
  const auto cylinder = phipack::local_mesh(phipack::Cylinder<double>(0.3, 1.0), 12);
  CHECK(vertices == 8 + sphere.vertices.size() + cylinder.vertices.size());
  CHECK(faces == 12 + sphere.triangles.size() + cylinder.triangles.size());
  // The cube's corners come first, placed, to 9 digits; every triangle indexes a vertex.
  const auto& cube = std::get<0>(shapes[0]);
  for (std::size_t k = 0; k < 8; ++k) {
    std::getline(in, line);
    std::istringstream s(line);
    phipack::Vec3<double> p;
    int r, g, b;
    s >> p[0] >> p[1] >> p[2] >> r >> g >> b;
    CHECK((p - at[0].to_world(cube.vertices()[k])).norm() < 1e-7);
    CHECK(r == 31);
  }
  for (std::size_t k = 8; k < vertices; ++k) std::getline(in, line);
  for (std::size_t f = 0; f < faces; ++f) {
    int n;
    std::size_t a, b, c;
    REQUIRE(in >> n >> a >> b >> c);
    CHECK(n == 3);
    CHECK(std::max({a, b, c}) < vertices);
  }
  std::filesystem::remove(path);
  // Every sphere vertex lies on the sphere.
  for (const auto& v : sphere.vertices) CHECK(v.norm() == Approx(0.5));
}
