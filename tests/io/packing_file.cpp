// The packing file (phipack/io/packing_file.hpp): every shape kind and both containers written
// and read back bit for bit with the same certificate; unions read as members sharing an owner;
// bad files refused with a sentence that says where.
#include <phipack/io/packing_file.hpp>
#include <phipack/scene/certificate.hpp>
#include <phipack/shapes/generators.hpp>

#include <catch2/catch.hpp>

#include <numbers>

using phipack::FileShape;
using phipack::Packing;
using phipack::Placement;
using phipack::Vec3;

namespace {

std::vector<FileShape> every_kind() {
  return {phipack::platonic_solid<double>(phipack::PlatonicSolid::octahedron, 1.0), phipack::Cylinder<double>(0.4, 1.5),
          phipack::ObliqueCylinder<double>::inclined(0.3, 1.2, std::numbers::pi / 12), phipack::Sphere<double>(0.45)};
}

std::vector<Placement<double>> turned_row() {
  std::vector<Placement<double>> at;
  for (int k = 0; k < 4; ++k)
    at.push_back(phipack::to_placement(
        phipack::Pose<double>{{1.1 + 1.7 * k, 1.3 + 0.1 * k, 1.2}, {0.3 + 0.7 * k, 0.9 - 0.2 * k, 0.1 * k}}));
  return at;
}

void same(const Packing<FileShape>& a, const Packing<FileShape>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a.placement(i).translation == b.placement(i).translation);  // bit for bit
    CHECK(a.placement(i).rotation == b.placement(i).rotation);
    CHECK(a.shape(i).index() == b.shape(i).index());
    const auto volume = [](const FileShape& s) { return std::visit([](const auto& x) { return x.volume(); }, s); };
    CHECK(volume(a.shape(i)) == volume(b.shape(i)));
  }
  const auto ca = phipack::certify(a), cb = phipack::certify(b);
  CHECK(ca.min_distance == cb.min_distance);
  CHECK(ca.worst_outside == cb.worst_outside);
  CHECK(ca.pairs == cb.pairs);
}

}  // namespace

TEST_CASE("packing file: every shape kind round trips bit for bit, walled and periodic", "[io]") {
  const Packing<FileShape> walled(every_kind(), {0, 1, 2, 3}, turned_row(), phipack::Container{{8, 3, 3}, false});
  const auto back = phipack::parse_packing(phipack::packing_json(walled, {"mm", {}}).dump(), "walled");
  CHECK(back.units == "mm");
  REQUIRE(back.packing.container());
  CHECK_FALSE(back.packing.container()->lid);
  same(walled, back.packing);
  CHECK(back.file_object == std::vector<int>{0, 1, 2, 3});

  // A sheared cell (HOOMD's xy, xz, yz all non-zero).
  phipack::Mat3<double> cell;
  cell << 7.3, 0, 0, 0.4 * 3.1, 3.1, 0, -0.2 * 3.3, 0.3 * 3.3, 3.3;
  const Packing<FileShape> periodic(every_kind(), {0, 1, 2, 3}, turned_row(), phipack::PeriodicCell(cell));
  const auto again = phipack::parse_packing(phipack::packing_json(periodic).dump(), "periodic");
  REQUIRE(again.packing.periodic_cell());
  CHECK(again.packing.periodic_cell()->vector(1) == periodic.periodic_cell()->vector(1));
  same(periodic, again.packing);
}

TEST_CASE("packing file: a union is read as members sharing an owner, and owners round trip", "[io]") {
  // Two plus signs of two crossed bars each (members overlap), 0.5 apart.
  const std::string text = R"({"format": "phipack-packing", "version": 1, "units": "mm",
    "container": {"type": "cuboid", "size": [10, 10, 10]},
    "shapes": [{"type": "union", "members": [
       {"shape": {"type": "cylinder", "radius": 0.5, "length": 3}, "position": [0, 0, 0],
        "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]},
       {"shape": {"type": "cylinder", "radius": 0.5, "length": 3}, "position": [0, 0, 0],
        "rotation": [[1, 0, 0], [0, 0, -1], [0, 1, 0]]}]}],
    "objects": [{"shape": 0, "position": [3, 5, 5], "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]},
                {"shape": 0, "position": [5, 5, 5], "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}]})";
  const auto file = phipack::parse_packing(text, "plus");
  REQUIRE(file.packing.size() == 4);
  CHECK(file.file_object == std::vector<int>{0, 0, 1, 1});
  CHECK(file.packing.same_owner(0, 1));
  CHECK_FALSE(file.packing.same_owner(1, 2));
  const auto c = phipack::certify(file.packing);
  CHECK(c.min_distance == Approx(1.0).margin(1e-9));  // the members of one plus are not checked
  CHECK(c.holds());
  // Written as members with an owner label, read back the same.
  const auto back = phipack::parse_packing(phipack::packing_json(file.packing).dump(), "members");
  CHECK(back.packing.same_owner(0, 1));
  CHECK(back.packing.same_owner(2, 3));
  CHECK_FALSE(back.packing.same_owner(0, 2));
  same(file.packing, back.packing);
}

TEST_CASE("packing file: bad files are refused with a sentence naming the place", "[io]") {
  const Packing<FileShape> good(every_kind(), {0, 1, 2, 3}, turned_row(), phipack::Container{{8, 3, 3}});
  const auto text = phipack::packing_json(good).dump();
  const auto refused = [](const nlohmann::json& j, const std::string& says) {
    INFO(says);
    CHECK_THROWS_WITH(phipack::parse_packing(j.dump(), "f.json"), Catch::Contains(says));
  };
  auto j = nlohmann::json::parse(text);
  j["objects"][1]["rotaton"] = j["objects"][1]["rotation"];
  refused(j, "f.json: objects[1]: unknown key 'rotaton' (nearest known: 'rotation')");
  j = nlohmann::json::parse(text);
  j["objects"][2]["shape"] = 7;
  refused(j, "objects[2].shape: index 7 out of range (4 entries)");
  j = nlohmann::json::parse(text);
  j["objects"][0]["rotation"][0][0] = 2;
  refused(j, "objects[0].rotation");
  j = nlohmann::json::parse(text);
  j["shapes"][1]["radius"] = -1;
  refused(j, "shapes[1].radius: must be positive");
  j = nlohmann::json::parse(text);
  j["shapes"][3]["type"] = "sphre";
  refused(j, "shapes[3].type: unknown shape type \"sphre\" (nearest known: 'sphere')");
  j = nlohmann::json::parse(text);
  j["objects"][3]["position"] = {1, 2};
  refused(j, "objects[3].position: expected three numbers");
  j = nlohmann::json::parse(text);
  j["container"]["type"] = "box";
  refused(j, "container.type: expected \"cuboid\" or \"periodic\"");
  CHECK_THROWS_WITH(phipack::parse_packing(text.substr(0, 200), "cut.json"),
                    Catch::Contains("cut.json: not valid JSON"));
  CHECK_THROWS_WITH(phipack::parse_packing(R"({"format": "other"})", "x"), Catch::Contains("not a phipack packing"));
}
