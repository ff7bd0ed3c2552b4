// Strict JSON objects (io/json_keys.hpp): a key the format does not know is named with the
// nearest known key; the pour's options and the platform's scenes read through it.
#include <phipack/io/json_keys.hpp>
#include <phipack/platform/scene_file.hpp>
#include <phipack/pour/options.hpp>

#include <catch2/catch.hpp>

TEST_CASE("json keys: the nearest known name, and every unknown key named", "[io][json]") {
  CHECK(phipack::edit_distance("lenght", "length") == 2);
  CHECK(phipack::edit_distance("", "abc") == 3);
  CHECK(phipack::nearest_name("diamter", {"length", "diameter", "ratio"}) == "diameter");
  CHECK_NOTHROW(phipack::require_known_keys(nlohmann::json{{"x", 1}}, {"x", "y"}, "box"));
  CHECK_THROWS_WITH(phipack::require_known_keys(nlohmann::json{{"x", 1}, {"yy", 2}, {"zz", 3}}, {"x", "y", "z"}, "box"),
                    Catch::Contains("box: unknown keys 'yy' (nearest known: 'y'), 'zz' (nearest known: 'z')"));
  CHECK_THROWS_AS(phipack::require_known_keys(nlohmann::json::array(), {"x"}, "box"), phipack::invalid_input);
}

TEST_CASE("json keys: a scene with a key its format does not know is refused, not planned as defaults",
          "[io][json][platform]") {
  // A regression: this component was planned as the default 3 x 12.5 mm cylinder, 451 per platform.
  const auto j = nlohmann::json::parse(
      R"({"components": [{"name": "c", "shape": "cylinder", "radius": 2, "height": 5, "demand": 5}]})");
  CHECK_THROWS_WITH(phipack::platform::scene_from_json(j), Catch::Contains("'radius'") && Catch::Contains("c"));
  // Wrong JSON types are invalid input too (not a json exception of another type).
  CHECK_THROWS_AS(phipack::platform::scene_from_json(nlohmann::json::parse(R"({"components": [{"shape": 3}]})")),
                  phipack::invalid_input);
  CHECK_NOTHROW(phipack::platform::scene_from_json(
      nlohmann::json::parse(R"({"components": [{"name": "c", "diameter": 2, "length": 5, "demand": 5}]})")));
}

TEST_CASE("json keys: options read from JSON name a key that is no option", "[io][json][pour]") {
  phipack::pour::Options o;
  CHECK_NOTHROW(phipack::pour::read_options(nlohmann::json{{"seed", 7}}, o));
  CHECK(o.seed == 7);
  CHECK_THROWS_WITH(phipack::pour::read_options(nlohmann::json{{"sead", 8}}, o),
                    Catch::Contains("'sead' (nearest known: 'seed')"));
  CHECK(o.seed == 7);
}
