// Scene files of the platform planner (JSON): the platform, ρ, the lattice step and the
// components, each with a demand (a whole number) and a ratio for the mixed platforms. Omitted
// fields take Scheithauer 2023's values:
//
//   {"platform": {"x": 102, "y": 64, "height": 100}, "rho": 1, "shift_step": 0.05,
//    "components": [{"name": "CG1", "length": 12.5, "diameter": 3, "inclination_deg": 0,
//                    "demand": 1000, "ratio": 1, "model": "oblique"}, ...]}
#pragma once

#include "phipack/platform/scheithauer2023.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

namespace phipack::platform {

/// The scene of a parsed scene file; std::invalid_argument says what is wrong.
inline Scene scene_from_json(const nlohmann::json& j) {
  Scene s;
  const auto get = [](const nlohmann::json& o, const char* key, double fallback) {
    if (!o.contains(key)) return fallback;
    if (!o[key].is_number()) throw std::invalid_argument(std::string("scene: '") + key + "' must be a number");
    return o[key].get<double>();
  };
  if (j.contains("platform")) {
    s.x = get(j["platform"], "x", s.x);
    s.y = get(j["platform"], "y", s.y);
    s.height = get(j["platform"], "height", s.height);
  }
  s.rho = get(j, "rho", s.rho);
  s.shift_step = get(j, "shift_step", s.shift_step);
  if (!j.contains("components") || !j["components"].is_array())
    throw std::invalid_argument("scene: 'components' must be a list");
  for (const auto& c : j["components"]) {
    Geometry g;
    std::string fallback = "G";  // (appended, not "G" + …: GCC 12 warns falsely on that form)
    fallback += std::to_string(s.geometries.size() + 1);
    g.name = c.value("name", fallback);
    g.length = get(c, "length", g.length);
    g.diameter = get(c, "diameter", g.diameter);
    g.inclination_deg = get(c, "inclination_deg", g.inclination_deg);
    if (c.contains("model")) g.model = cylinder_model(c["model"].get<std::string>());
    if (c.contains("demand")) {
      const auto& d = c["demand"];
      if (!d.is_number_integer() && !(d.is_number() && d.get<double>() == std::floor(d.get<double>())))
        throw std::invalid_argument("scene: " + g.name + ": the demand must be a whole number");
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
  return scene_from_json(nlohmann::json::parse(in));
}

}  // namespace phipack::platform
