// Strict reading of JSON objects: every key a file holds must be one its format knows, so that a
// misspelt or foreign key ("radius" for "diameter") is an error that names the key, the object it
// is in and the nearest known key — never a default taken in silence.
//
// For the readers of the reference algorithms' files (scene, options, packing). Needs
// nlohmann-json, which the phipack::pour and phipack::platform targets link; the library's own
// headers never include this one.
#pragma once

#include "phipack/core/types.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

namespace phipack {

/// The edit distance (insertions, deletions, substitutions) of two names.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The known name nearest `name` by edit distance (the first of equals); empty when none is known.
template <class Names>
std::string nearest_name(std::string_view name, const Names& known) {
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(name, k);
    if (d < best_distance) {
      best_distance = d;
      best = std::string(k);
    }
  }
  return best;
}
inline std::string nearest_name(std::string_view name, std::initializer_list<std::string_view> known) {
  return nearest_name<std::initializer_list<std::string_view>>(name, known);
}

/// Throws invalid_input unless `object` is a JSON object whose keys are all in `known`, naming
/// every other key with its nearest known key: "<where>: unknown key 'radius' (nearest known:
/// 'ratio'); known keys: ...".
template <class Names>
void require_known_keys(const nlohmann::json& object, const Names& known, const std::string& where) {
  if (!object.is_object()) throw invalid_input(where + " must be a JSON object");
  std::string unknown;
  int count = 0;
  for (const auto& item : object.items()) {
    const std::string& key = item.key();
    if (std::find(std::begin(known), std::end(known), std::string_view(key)) != std::end(known)) continue;
    unknown += (count++ == 0 ? "'" : ", '") + key + "' (nearest known: '" + nearest_name(key, known) + "')";
  }
  if (count == 0) return;
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + std::string(k);
  throw invalid_input(where + ": unknown key" + (count > 1 ? "s " : " ") + unknown + "; known keys: " + list);
}
inline void require_known_keys(const nlohmann::json& object, std::initializer_list<std::string_view> known,
                               const std::string& where) {
  require_known_keys<std::initializer_list<std::string_view>>(object, known, where);
}

}  // namespace phipack
