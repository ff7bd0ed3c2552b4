// Point files (io/point_file.hpp): comments and blank lines skipped, every bad line named.
#include <phipack/io/point_file.hpp>

#include <catch2/catch.hpp>

#include <sstream>

TEST_CASE("point files: points, comments and blank lines", "[io]") {
  std::istringstream in("# a cube's corners\n0 0 0\n\n  1 0 0\r\n0 1 0\n1 1 1e0\n");
  const auto p = phipack::read_points(in, "cube.txt");
  REQUIRE(p.size() == 4);
  CHECK(p[1] == phipack::Vec3<double>(1, 0, 0));
  CHECK(p[3] == phipack::Vec3<double>(1, 1, 1));
}

TEST_CASE("point files: a bad line is an error naming the file and the line", "[io]") {
  const auto error = [](const std::string& text) {
    std::istringstream in(text);
    try {
      phipack::read_points(in, "p.txt");
    } catch (const phipack::invalid_input& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error("0 0 0\n1 0\n"), Catch::Contains("p.txt, line 2"));
  CHECK_THAT(error("0 0 0\n1 0 0 4\n"), Catch::Contains("line 2"));
  CHECK_THAT(error("0 0 0\n\n1 O 0\n"), Catch::Contains("line 3") && Catch::Contains("1 O 0"));
  CHECK_THAT(error("nan 0 0\n"), Catch::Contains("finite"));
  CHECK_THAT(error("1e999 0 0\n"), Catch::Contains("line 1"));
  CHECK_THROWS_WITH(phipack::read_point_file("/no/such/file.txt"), Catch::Contains("cannot read"));
}
