// The packing file (docs/packing_format.md) read into a phipack::Packing and written from one: a
// walled cuboid or a periodic cell, convex polyhedra, right and oblique cylinders, spheres and
// unions of them. A union is read as its members, objects sharing an owner (Packing's composed
// objects), so that a certificate checks it by its convex parts; objects written with an "owner"
// are read back so too. Reading is strict: an unknown key is named with the nearest known one,
// and a bad value with its place in the file ("objects[3].rotation: ...").
//
// Needs nlohmann-json, the component phipack::io (the geometry headers never include this one).
// Numbers are written so that they read back to the same double: a packing written and read is
// the same packing, bit for bit, and holds the same certificate.
#pragma once

#include "phipack/io/json_keys.hpp"
#include "phipack/scene/packing.hpp"
#include "phipack/shapes/convex_polyhedron.hpp"
#include "phipack/shapes/cylinder.hpp"
#include "phipack/shapes/oblique_cylinder.hpp"
#include "phipack/shapes/sphere.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

namespace phipack {

/// Every convex shape a packing file may hold.
using FileShape = ShapeSet<ConvexPolyhedron<double>, Cylinder<double>, ObliqueCylinder<double>, Sphere<double>>;

/// A packing file read back: the packing (a union's members are objects sharing an owner), its
/// length unit, and for each object of the packing the index of the file's object it came from.
struct PackingFile {
  Packing<FileShape> packing;
  std::string units;
  std::vector<int> file_object;
};

namespace detail {

/// A value of the file, or invalid_input naming where it is and what was expected.
struct FileReader {
  std::string name;  ///< the file, for messages

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw invalid_input(name + ": " + where + ": " + what);
  }
  const nlohmann::json& at(const nlohmann::json& j, const char* key, const std::string& where) const {
    if (!j.is_object() || !j.contains(key)) fail(where, std::string("missing '") + key + "'");
    return j[key];
  }
  double number(const nlohmann::json& j, const std::string& where) const {
    if (!j.is_number()) fail(where, "expected a number, found " + j.dump());
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(where, "not a finite number");
    return v;
  }
  double positive(const nlohmann::json& j, const std::string& where) const {
    const double v = number(j, where);
    if (!(v > 0)) fail(where, "must be positive, found " + j.dump());
    return v;
  }
  int index(const nlohmann::json& j, std::size_t size, const std::string& where) const {
    if (!j.is_number_integer()) fail(where, "expected an index, found " + j.dump());
    const long v = j.get<long>();
    if (v < 0 || std::size_t(v) >= size)
      fail(where, "index " + std::to_string(v) + " out of range (" + std::to_string(size) + " entries)");
    return int(v);
  }
  const nlohmann::json& array(const nlohmann::json& j, const std::string& where) const {
    if (!j.is_array()) fail(where, "expected an array, found " + j.dump().substr(0, 60));
    return j;
  }
  Vec3<double> vec(const nlohmann::json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 3) fail(where, "expected three numbers, found " + j.dump().substr(0, 60));
    return {number(j[0], where + "[0]"), number(j[1], where + "[1]"), number(j[2], where + "[2]")};
  }
  Mat3<double> matrix(const nlohmann::json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 3) fail(where, "expected three rows of three numbers");
    Mat3<double> m;
    for (int r = 0; r < 3; ++r) m.row(r) = vec(j[std::size_t(r)], where + "[" + std::to_string(r) + "]").transpose();
    return m;
  }
  Placement<double> placement(const nlohmann::json& j, const std::string& where) const {
    Placement<double> p{vec(at(j, "position", where), where + ".position"),
                        matrix(at(j, "rotation", where), where + ".rotation")};
    try {
      check_placement(p, "a placement");
    } catch (const invalid_input& e) {
      fail(where + ".rotation", e.what());
    }
    return p;
  }
};

/// One convex shape of the file (a union's member or a shape of its own).
inline FileShape read_convex_shape(const FileReader& r, const nlohmann::json& s, const std::string& where) {
  const auto& type = r.at(s, "type", where);
  const std::string kind = type.is_string() ? type.get<std::string>() : "";
  try {
    if (kind == "convex_polyhedron") {
      require_known_keys(s, {"type", "vertices", "faces"}, r.name + ": " + where);
      std::vector<Vec3<double>> vertices;
      const auto& v = r.array(r.at(s, "vertices", where), where + ".vertices");
      for (std::size_t k = 0; k < v.size(); ++k)
        vertices.push_back(r.vec(v[k], where + ".vertices[" + std::to_string(k) + "]"));
      std::vector<std::vector<int>> faces;
      const auto& f = r.array(r.at(s, "faces", where), where + ".faces");
      for (std::size_t k = 0; k < f.size(); ++k) {
        const std::string fw = where + ".faces[" + std::to_string(k) + "]";
        std::vector<int> face;
        for (std::size_t m = 0; m < r.array(f[k], fw).size(); ++m)
          face.push_back(r.index(f[k][m], vertices.size(), fw + "[" + std::to_string(m) + "]"));
        faces.push_back(std::move(face));
      }
      return ConvexPolyhedron<double>::from_vertices_faces(std::move(vertices), std::move(faces));
    }
    if (kind == "cylinder") {
      require_known_keys(s, {"type", "radius", "length"}, r.name + ": " + where);
      return Cylinder<double>(r.positive(r.at(s, "radius", where), where + ".radius"),
                              r.positive(r.at(s, "length", where), where + ".length"));
    }
    if (kind == "oblique_cylinder") {
      require_known_keys(s, {"type", "radius", "height", "shear"}, r.name + ": " + where);
      const auto& shear = r.at(s, "shear", where);
      if (!shear.is_array() || shear.size() != 2) r.fail(where + ".shear", "expected two numbers");
      return ObliqueCylinder<double>(
          r.positive(r.at(s, "radius", where), where + ".radius"),
          r.positive(r.at(s, "height", where), where + ".height"),
          Vec2<double>(r.number(shear[0], where + ".shear[0]"), r.number(shear[1], where + ".shear[1]")));
    }
    if (kind == "sphere") {
      require_known_keys(s, {"type", "radius"}, r.name + ": " + where);
      return Sphere<double>(r.positive(r.at(s, "radius", where), where + ".radius"));
    }
  } catch (const invalid_input& e) {
    const std::string what = e.what();
    if (what.rfind(r.name + ": ", 0) == 0) throw;
    r.fail(where, what);
  }
  r.fail(where + ".type",
         "unknown shape type " + type.dump() + " (nearest known: '" +
             nearest_name(kind, {"convex_polyhedron", "cylinder", "oblique_cylinder", "sphere", "union"}) + "')");
}

/// A shape of the file: its members in the shape's frame (one, unless it is a union).
struct ReadShape {
  std::vector<int> member_shape;                ///< indices into the packing's shapes
  std::vector<Placement<double>> member_local;  ///< each member's placement in the shape's frame
};

}  // namespace detail

/// Reads a packing from JSON text (`name` names it in messages). Throws invalid_input with a
/// sentence for anything the format does not allow: unknown keys, missing or non-finite values,
/// indices out of range, degenerate shapes, rotations that are not rotations.
inline PackingFile parse_packing(const std::string& text, const std::string& name = "packing") {
  const detail::FileReader r{name};
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw invalid_input(name + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object() || j.value("format", "") != "phipack-packing")
    throw invalid_input(name + ": not a phipack packing file (\"format\": \"phipack-packing\" is missing)");
  require_known_keys(j, {"format", "version", "units", "container", "shapes", "objects"}, name);
  if (j.contains("version") && !(j["version"].is_number_integer() && j["version"].get<int>() == 1))
    r.fail("version", "this reader knows version 1, found " + j["version"].dump());
  PackingFile out;
  out.units = j.contains("units") && j["units"].is_string() ? j["units"].get<std::string>() : "";

  std::vector<FileShape> shapes;
  std::vector<detail::ReadShape> read;
  const auto& file_shapes = r.array(r.at(j, "shapes", "packing"), "shapes");
  for (std::size_t k = 0; k < file_shapes.size(); ++k) {
    const std::string where = "shapes[" + std::to_string(k) + "]";
    const auto& s = file_shapes[k];
    detail::ReadShape shape;
    if (s.is_object() && s.value("type", "") == "union") {
      require_known_keys(s, {"type", "members"}, name + ": " + where);
      const auto& members = r.array(r.at(s, "members", where), where + ".members");
      if (members.empty()) r.fail(where + ".members", "a union needs at least one member");
      for (std::size_t m = 0; m < members.size(); ++m) {
        const std::string mw = where + ".members[" + std::to_string(m) + "]";
        require_known_keys(members[m], {"shape", "position", "rotation"}, name + ": " + mw);
        shape.member_shape.push_back(int(shapes.size()));
        shapes.push_back(detail::read_convex_shape(r, r.at(members[m], "shape", mw), mw + ".shape"));
        shape.member_local.push_back(r.placement(members[m], mw));
      }
    } else {
      shape.member_shape.push_back(int(shapes.size()));
      shapes.push_back(detail::read_convex_shape(r, s, where));
      shape.member_local.push_back(Placement<double>{});
    }
    read.push_back(std::move(shape));
  }

  std::vector<int> shape_of, owner;
  std::vector<Placement<double>> at;
  std::map<long, int> owner_of_label;
  const auto& objects = r.array(r.at(j, "objects", "packing"), "objects");
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const std::string where = "objects[" + std::to_string(k) + "]";
    const auto& o = objects[k];
    require_known_keys(o, {"shape", "position", "rotation", "owner", "size_class", "geometry"}, name + ": " + where);
    const auto& shape = read[std::size_t(r.index(r.at(o, "shape", where), read.size(), where + ".shape"))];
    const Placement<double> p = r.placement(o, where);
    int own = int(k) + int(objects.size());  // its own, unless it names one
    if (o.contains("owner")) {
      if (!o["owner"].is_number_integer()) r.fail(where + ".owner", "expected an integer label");
      own = owner_of_label.try_emplace(o["owner"].get<long>(), int(owner_of_label.size())).first->second;
    }
    for (std::size_t m = 0; m < shape.member_shape.size(); ++m) {
      shape_of.push_back(shape.member_shape[m]);
      // A member at the identity is the object itself: no composition, no rounding.
      const bool plain = shape.member_shape.size() == 1 && shape.member_local[m].translation.isZero() &&
                         shape.member_local[m].rotation == Mat3<double>::Identity();
      at.push_back(plain ? p : p.compose(shape.member_local[m]));
      owner.push_back(own);
      out.file_object.push_back(int(k));
    }
  }

  const auto& container = r.at(j, "container", "packing");
  const std::string type = container.is_object() ? container.value("type", "") : "";
  if (type == "cuboid") {
    require_known_keys(container, {"type", "size", "lid"}, name + ": container");
    const Vec3<double> size = r.vec(r.at(container, "size", "container"), "container.size");
    if (!(size.array() > 0).all()) r.fail("container.size", "needs three positive sides");
    bool lid = true;
    if (container.contains("lid")) {
      if (!container["lid"].is_boolean()) r.fail("container.lid", "expected true or false");
      lid = container["lid"].get<bool>();
    }
    out.packing = Packing<FileShape>(std::move(shapes), std::move(shape_of), std::move(at), Container{size, lid},
                                     std::move(owner));
  } else if (type == "periodic") {
    require_known_keys(container, {"type", "cell"}, name + ": container");
    const Mat3<double> cell = r.matrix(r.at(container, "cell", "container"), "container.cell");
    try {
      out.packing = Packing<FileShape>(std::move(shapes), std::move(shape_of), std::move(at), PeriodicCell(cell),
                                       std::move(owner));
    } catch (const invalid_input& e) {
      r.fail("container.cell", e.what());
    }
  } else {
    r.fail("container.type", "expected \"cuboid\" or \"periodic\", found " +
                                 (container.is_object() && container.contains("type") ? container["type"].dump()
                                                                                      : std::string("nothing")));
  }
  return out;
}

/// Reads a packing file (parse_packing on its text).
inline PackingFile read_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw invalid_input(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parse_packing(text.str(), path);
}

namespace detail {
inline nlohmann::json json_vec(const Vec3<double>& v) { return {v[0], v[1], v[2]}; }
inline nlohmann::json json_matrix(const Mat3<double>& m) {
  return {json_vec(m.row(0).transpose()), json_vec(m.row(1).transpose()), json_vec(m.row(2).transpose())};
}
}  // namespace detail

/// A convex shape as the file writes it ({"type": "convex_polyhedron", "vertices", "faces"}, …).
inline nlohmann::json shape_json(const ConvexPolyhedron<double>& p) {
  nlohmann::json v = nlohmann::json::array(), f = nlohmann::json::array();
  for (const auto& x : p.vertices()) v.push_back(detail::json_vec(x));
  for (const auto& face : p.faces()) f.push_back(face);
  return {{"type", "convex_polyhedron"}, {"vertices", v}, {"faces", f}};
}
inline nlohmann::json shape_json(const Cylinder<double>& c) {
  return {{"type", "cylinder"}, {"radius", c.radius()}, {"length", c.length()}};
}
inline nlohmann::json shape_json(const ObliqueCylinder<double>& c) {
  return {{"type", "oblique_cylinder"},
          {"radius", c.radius()},
          {"height", c.height()},
          {"shear", {c.shear()[0], c.shear()[1]}}};
}
inline nlohmann::json shape_json(const Sphere<double>& s) { return {{"type", "sphere"}, {"radius", s.radius()}}; }
template <class... Shapes>
nlohmann::json shape_json(const std::variant<Shapes...>& s) {
  return std::visit([](const auto& member) { return shape_json(member); }, s);
}

/// The packing with every shape of one type (convex polyhedra, say), owners kept; invalid_input
/// naming `who` and the first shape of another type.
template <class Shape>
Packing<Shape> packing_as(const Packing<FileShape>& packing, const std::string& who) {
  std::vector<Shape> shapes;
  for (std::size_t k = 0; k < packing.shapes().size(); ++k) {
    const auto* s = std::get_if<Shape>(&packing.shapes()[k]);
    if (!s) throw invalid_input(who + ": shape " + std::to_string(k) + " is of a type it does not take");
    shapes.push_back(*s);
  }
  if (const auto& cell = packing.periodic_cell())
    return {std::move(shapes), packing.shape_of(), packing.placements(), *cell, packing.owner()};
  return {std::move(shapes), packing.shape_of(), packing.placements(), packing.container(), packing.owner()};
}

/// Extra fields of a packing file's objects (informative: the reader keeps none of them).
struct PackingFileExtras {
  std::string units;            ///< the length unit ("um", "mm", or empty)
  std::vector<int> size_class;  ///< per object, or empty
};

/// One object as a file holds it: its shape's index in the file's shapes, its placement, and
/// informative fields ("geometry", "size_class", "owner") merged in as given.
struct FileObject {
  int shape = 0;
  Placement<double> placement;
  nlohmann::json fields = nlohmann::json::object();
};

/// The container as a file holds it.
inline nlohmann::json container_json(const Container& box) {
  nlohmann::json c{{"type", "cuboid"}, {"size", detail::json_vec(box.size)}};
  if (!box.lid) c["lid"] = false;
  return c;
}
inline nlohmann::json container_json(const PeriodicCell& cell) {
  nlohmann::json rows = nlohmann::json::array();
  for (int k = 0; k < 3; ++k) rows.push_back(detail::json_vec(cell.vector(k)));
  return {{"type", "periodic"}, {"cell", rows}};
}

/// A union of convex members (their shape_json), each at its placement in the union's frame.
inline nlohmann::json union_json(const std::vector<nlohmann::json>& member_shapes,
                                 const std::vector<Placement<double>>& member_placements) {
  if (member_shapes.size() != member_placements.size() || member_shapes.empty())
    throw invalid_input("phipack: union_json needs one placement per member, and a member");
  nlohmann::json members = nlohmann::json::array();
  for (std::size_t m = 0; m < member_shapes.size(); ++m)
    members.push_back({{"shape", member_shapes[m]},
                       {"position", detail::json_vec(member_placements[m].translation)},
                       {"rotation", detail::json_matrix(member_placements[m].rotation)}});
  return {{"type", "union"}, {"members", members}};
}

/// A whole file from its parts: a container (container_json), shapes (shape_json, union_json)
/// and objects. For files whose objects are composed otherwise than a Packing's are (a build
/// platform's parts, each a union in its own frame); packing_json is this for a Packing.
inline nlohmann::json file_json(const nlohmann::json& container, const nlohmann::json& shapes,
                                const std::vector<FileObject>& objects, const std::string& units) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& o : objects) {
    if (o.shape < 0 || std::size_t(o.shape) >= shapes.size())
      throw invalid_input("phipack: file_json: an object's shape index is out of range");
    nlohmann::json j{{"shape", o.shape},
                     {"position", detail::json_vec(o.placement.translation)},
                     {"rotation", detail::json_matrix(o.placement.rotation)}};
    for (const auto& item : o.fields.items()) j[item.key()] = item.value();
    list.push_back(std::move(j));
  }
  return {{"format", "phipack-packing"}, {"version", 1},     {"units", units},
          {"container", container},      {"shapes", shapes}, {"objects", list}};
}

/// The packing as the file's JSON: one object per object of the packing, each with its own
/// shape's index; objects that share an owner with another are written with an "owner" label.
template <class Shape>
nlohmann::json packing_json(const Packing<Shape>& packing, const PackingFileExtras& extras = {}) {
  nlohmann::json shapes = nlohmann::json::array();
  for (const auto& s : packing.shapes()) shapes.push_back(shape_json(s));
  std::map<int, int> members;  // owner → objects with it
  for (int o : packing.owner()) ++members[o];
  std::vector<FileObject> objects;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    FileObject o{packing.shape_index(i), packing.placement(i)};
    if (!packing.owner().empty() && members[packing.owner()[i]] > 1) o.fields["owner"] = packing.owner()[i];
    if (i < extras.size_class.size()) o.fields["size_class"] = extras.size_class[i];
    objects.push_back(std::move(o));
  }
  nlohmann::json container;
  if (const auto& cell = packing.periodic_cell())
    container = container_json(*cell);
  else if (const auto& box = packing.container())
    container = container_json(*box);
  else
    throw invalid_input("phipack: write_packing needs a packing with a container or a periodic cell");
  return file_json(container, shapes, objects, extras.units);
}

/// Writes text atomically: to PATH.tmp, then renamed, so a killed run never leaves half a file.
inline void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw invalid_input(path + ": cannot be written");
    out << text;
    if (!out.flush()) throw invalid_input(path + ": cannot be written");
  }
  std::filesystem::rename(tmp, path);
}

/// Writes a file's JSON atomically; numbers are written to round trip exactly.
inline void write_file_json(const std::string& path, const nlohmann::json& file) {
  write_atomically(path, file.dump() + "\n");
}

/// Writes the packing file (packing_json), atomically.
template <class Shape>
void write_packing(const std::string& path, const Packing<Shape>& packing, const PackingFileExtras& extras = {}) {
  write_file_json(path, packing_json(packing, extras));
}

}  // namespace phipack
