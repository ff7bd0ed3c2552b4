// Strict reading of point files, the text format of a user's particle: one "x y z" point a line,
// blank lines and lines starting with '#' skipped. A line that is not three finite numbers is an
// error that names the file and the line — never a hull of the points before it taken in silence.
#pragma once

#include "phipack/core/types.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace phipack {

/// The points of a stream of "x y z" lines; `name` is the file's name in the errors.
inline std::vector<Vec3<double>> read_points(std::istream& in, const std::string& name) {
  std::vector<Vec3<double>> points;
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double x = 0, y = 0, z = 0;
    std::string rest;
    if (!(fields >> x >> y >> z) || (fields >> rest) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw invalid_input("phipack: " + name + ", line " + std::to_string(number) +
                          ": expected three finite numbers \"x y z\", found \"" + line.substr(first) + "\"");
    points.emplace_back(x, y, z);
  }
  return points;
}

/// The points of the file at `path` (read_points); invalid_input if it cannot be read.
inline std::vector<Vec3<double>> read_point_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw invalid_input("phipack: cannot read the point file " + path);
  return read_points(in, path);
}

}  // namespace phipack
