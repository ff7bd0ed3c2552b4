// phipack-pour's command line: one option per field of pour::Options (pour::describe gives each
// its name, help and range) and the --thorough preset, which fills in what the line leaves open.
#pragma once

#include <phipack/pour.hpp>

#include <CLI/CLI.hpp>
#include <map>
#include <string>

namespace phipack_pour {

namespace pour = phipack::pour;

/// The command line's flag of an option: its name with '-' for '_'.
inline std::string flag(std::string_view name) {
  std::string f = "--" + std::string(name);
  std::replace(f.begin(), f.end(), '_', '-');
  return f;
}

/// One command-line option per field of pour::describe, with its help and range.
inline void add_options(CLI::App& app, pour::Options& o) {
  pour::describe(o, [&](const pour::Field& f, auto& value) {
    using T = std::remove_cvref_t<decltype(value)>;
    const std::string help(f.help);
    if constexpr (std::is_same_v<T, bool>) {
      app.add_flag(flag(f.name), value, help);
    } else if constexpr (pour::NamedEnum<T>) {
      std::map<std::string, T> names;
      for (const auto& [v, name] : pour::EnumNames<T>::values) names.emplace(std::string(name), v);
      app.add_option(flag(f.name), value, help)->transform(CLI::CheckedTransformer(names));
    } else {
      const pour::Range range = f.range;
      app.add_option(flag(f.name), value, help + " " + range.text())
          ->check(CLI::Validator(
              [range](const std::string& text) {
                double v = 0;
                return CLI::detail::lexical_cast(text, v) && range.contains(v) ? std::string()
                                                                               : "must be in " + range.text();
              },
              range.text()));
    }
  });
}

/// pour::thorough_search's values for every field the command line did not give.
inline void apply_thorough(const CLI::App& app, pour::Options& o) {
  pour::Options t = o;
  pour::thorough_search(t);
  nlohmann::json preset = pour::options_json(t), given = pour::options_json(o);
  for (auto& [key, value] : preset.items())
    if (app.count(flag(key)) == 0) given[key] = value;
  pour::read_options(given, o);
}

}  // namespace phipack_pour
