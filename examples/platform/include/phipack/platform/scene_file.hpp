// Scene files of the platform planner (JSON): the platform, ρ, the lattice step and the
// components, each with a demand (a whole number) and a ratio for the mixed platforms. Omitted
// fields take Scheithauer 2023's values:
//
//   {"platform": {"x": 102, "y": 64, "height": 100}, "rho": 1, "shift_step": 0.05,
//    "components": [{"name": "CG1", "length": 12.5, "diameter": 3, "inclination_deg": 0,
//                    "demand": 1000, "ratio": 1, "model": "oblique"}, ...]}
//
// A component may also be a prism or a convex polyhedron (its hull; inclined ones are tilted):
//
//   {"name": "hex", "shape": "prism", "sides": 6, "diameter": 4, "length": 8, "inclination_deg": 0}
//   {"name": "P", "shape": "polyhedron", "points": [[x, y, z], ...]}      // or
//   {"name": "P", "shape": "polyhedron", "points_file": "p.xyz"}           // lines "x y z"; or
//   {"name": "P", "shape": "polyhedron", "stl": "part.stl"}                // binary or ASCII STL
//
// and allowed orientations, z-x-z Euler angles in degrees before standing on the platform (each
// also turned a quarter about z): "orientations": [[0, 0, 0], [0, 90, 0]] (upright, lying).
//
// A union of such members (a composed part), each placed in the part's frame by its centre and
// z-x-z Euler angles in degrees; the union is tilted and oriented as a whole:
//
//   {"name": "T", "shape": "union", "members": [
//       {"shape": "cylinder", "diameter": 3, "length": 10},
//       {"shape": "prism", "sides": 4, "diameter": 8, "length": 2, "position": [0, 0, 6]}]}
//
// Files are found relative to the scene file. A key that the format does not know is an error
// that names it, the object it is in and the nearest known key.
#pragma once

#include "phipack/platform/scheithauer2023.hpp"

#include <phipack/io/json_keys.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace phipack::platform {

/// The points of an "x y z" file (blank lines and lines starting with # skipped).
inline std::vector<std::array<double, 3>> read_points(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read point file " + path);
  std::vector<std::array<double, 3>> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::istringstream words(line);
    std::array<double, 3> p{};
    if (!(words >> p[0] >> p[1] >> p[2]))
      throw std::invalid_argument(path + ":" + std::to_string(n) + ": expected three numbers");
    out.push_back(p);
  }
  return out;
}

/// The vertices of an STL mesh, binary or ASCII (its convex hull is the part).
inline std::vector<std::array<double, 3>> read_stl_points(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read STL file " + path);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::array<double, 3>> out;
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() == 84 + std::size_t(n) * 50) {  // binary
      for (std::uint32_t f = 0; f < n; ++f)
        for (int v = 0; v < 3; ++v) {
          float x[3];
          std::memcpy(x, bytes.data() + 84 + std::size_t(f) * 50 + 12 + std::size_t(v) * 12, sizeof x);
          out.push_back({x[0], x[1], x[2]});
        }
      return out;
    }
  }
  std::istringstream words(bytes);
  for (std::string w; words >> w;) {
    if (w != "vertex") continue;
    std::array<double, 3> p{};
    if (!(words >> p[0] >> p[1] >> p[2])) throw std::invalid_argument(path + ": a vertex without three numbers");
    out.push_back(p);
  }
  if (out.empty()) throw std::invalid_argument(path + ": no vertices (neither binary nor ASCII STL?)");
  return out;
}

namespace detail {
inline Scene scene_from_json_unchecked(const nlohmann::json& j, const std::filesystem::path& base);
}

/// The scene of a parsed scene file; std::invalid_argument says what is wrong (a value of the
/// wrong JSON type too). Files named in it are found relative to `base`.
inline Scene scene_from_json(const nlohmann::json& j, const std::filesystem::path& base = {}) {
  try {
    return detail::scene_from_json_unchecked(j, base);
  } catch (const nlohmann::json::exception& e) {
    throw invalid_input(std::string("scene: ") + e.what());
  }
}

inline Scene detail::scene_from_json_unchecked(const nlohmann::json& j, const std::filesystem::path& base) {
  Scene s;
  require_known_keys(j, {"platform", "rho", "shift_step", "components"}, "scene");
  const auto get = [](const nlohmann::json& o, const char* key, double fallback) {
    if (!o.contains(key)) return fallback;
    if (!o[key].is_number()) throw std::invalid_argument(std::string("scene: '") + key + "' must be a number");
    return o[key].get<double>();
  };
  if (j.contains("platform")) {
    require_known_keys(j["platform"], {"x", "y", "height"}, "scene: platform");
    s.x = get(j["platform"], "x", s.x);
    s.y = get(j["platform"], "y", s.y);
    s.height = get(j["platform"], "height", s.height);
  }
  s.rho = get(j, "rho", s.rho);
  s.shift_step = get(j, "shift_step", s.shift_step);
  if (!j.contains("components") || !j["components"].is_array())
    throw std::invalid_argument("scene: 'components' must be a list");
  const auto triple = [](const nlohmann::json& v, const std::string& what) {
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      throw std::invalid_argument("scene: " + what + " must be [a, b, c]");
    return std::array<double, 3>{v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  };
  // A component, or a union's member (its own shape fields, and its place in the union's frame).
  const auto read_geometry = [&](const nlohmann::json& c, Geometry& g) {
    g.length = get(c, "length", g.length);
    g.diameter = get(c, "diameter", g.diameter);
    g.inclination_deg = get(c, "inclination_deg", g.inclination_deg);
    if (c.contains("model")) g.model = cylinder_model(c["model"].get<std::string>());
    if (c.contains("shape")) g.shape = part_shape(c["shape"].get<std::string>());
    if (c.contains("sides")) {
      if (!c["sides"].is_number_integer())
        throw std::invalid_argument("scene: " + g.name + ": 'sides' must be a whole number");
      g.sides = c["sides"].get<int>();
    }
    if (c.contains("points")) {
      for (const auto& p : c["points"]) {
        if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
          throw std::invalid_argument("scene: " + g.name + ": a point must be [x, y, z]");
        g.points.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
      }
    }
    if (c.contains("position")) g.position = triple(c["position"], g.name + ": 'position'");
    if (c.contains("rotation_deg")) g.rotation_deg = triple(c["rotation_deg"], g.name + ": 'rotation_deg'");
    if (c.contains("orientations")) {
      for (const auto& e : c["orientations"]) {
        if (!e.is_array() || e.size() != 3 || !e[0].is_number() || !e[1].is_number() || !e[2].is_number())
          throw std::invalid_argument("scene: " + g.name + ": an orientation must be [a, b, c] (z-x-z, degrees)");
        g.orientations.push_back({e[0].get<double>(), e[1].get<double>(), e[2].get<double>()});
      }
    }
    if (c.contains("points_file")) g.points = read_points((base / c["points_file"].get<std::string>()).string());
    if (c.contains("stl")) g.points = read_stl_points((base / c["stl"].get<std::string>()).string());
    if (g.shape == PartShape::polyhedron && g.points.empty())
      throw std::invalid_argument("scene: " + g.name + ": a polyhedron needs 'points', 'points_file' or 'stl'");
  };
  for (const auto& c : j["components"]) {
    Geometry g;
    std::string fallback = "G";  // (appended, not "G" + …: GCC 12 warns falsely on that form)
    fallback += std::to_string(s.geometries.size() + 1);
    if (c.is_object() && c.contains("name") && !c["name"].is_string())
      throw std::invalid_argument("scene: component " + fallback + ": 'name' must be a string");
    g.name = c.is_object() ? c.value("name", fallback) : fallback;
    require_known_keys(c,
                       {"name", "shape", "length", "diameter", "inclination_deg", "model", "sides", "points",
                        "points_file", "stl", "position", "rotation_deg", "orientations", "members", "demand", "ratio"},
                       "scene: component " + g.name);
    read_geometry(c, g);
    if (c.contains("members")) {
      if (!c["members"].is_array()) throw std::invalid_argument("scene: " + g.name + ": 'members' must be a list");
      for (const auto& m : c["members"]) {
        Geometry member;
        member.name = g.name + " member " + std::to_string(g.members.size() + 1);
        require_known_keys(m,
                           {"shape", "length", "diameter", "inclination_deg", "model", "sides", "points", "points_file",
                            "stl", "position", "rotation_deg", "orientations"},
                           "scene: " + member.name);
        read_geometry(m, member);
        g.members.push_back(std::move(member));
      }
    }
    if (c.contains("demand")) {
      const auto& d = c["demand"];
      if (!d.is_number_integer() && !(d.is_number() && d.get<double>() == std::floor(d.get<double>())))
        throw std::invalid_argument("scene: " + g.name + ": the demand must be a whole number");
      if (!(std::abs(d.get<double>()) <= 1e15))
        throw std::invalid_argument("scene: " + g.name + ": the demand must be at most 1e15");
      g.demand = d.get<long>();
    }
    g.ratio = get(c, "ratio", g.ratio);
    s.geometries.push_back(g);
  }
  return s;
}

inline Scene read_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read scene file " + path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw invalid_input("scene file " + path + ": " + e.what());
  }
  return scene_from_json(j, std::filesystem::path(path).parent_path());
}

}  // namespace phipack::platform
