// Build files of a platform for slicers: 3MF (through lib3mf, Debian's lib3mf-dev) with one mesh
// object per distinct part shape and one build item per part at its placement, units millimetres,
// and binary STL of the whole platform (every part's mesh at its placement, one solid). 3MF keeps
// every part a separate object, so a slicer opens the file as a ready build plate; STL is for
// tools that read nothing else. Meshes are given in the part's own frame.
#pragma once

#include <phipack/core/placement.hpp>

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#if PHIPACK_WITH_3MF
#include <Model/COM/NMR_DLLInterfaces.h>
#endif

namespace phipack::platform {

/// A triangle mesh in a part's own frame; triangles counter-clockwise seen from outside.
struct PartMesh {
  std::string name;
  std::vector<Vec3<double>> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// One part on the plate: a mesh (index into the meshes) at a placement.
struct BuildItem {
  int mesh = 0;
  Placement<double> at;
};

namespace detail {
inline void check_items(const std::vector<PartMesh>& meshes, const std::vector<BuildItem>& items) {
  for (const auto& m : meshes)
    for (const auto& t : m.triangles)
      for (const int v : t)
        if (v < 0 || v >= int(m.vertices.size()))
          throw std::invalid_argument("build file: " + m.name + ": bad triangle");
  for (const auto& i : items)
    if (i.mesh < 0 || i.mesh >= int(meshes.size())) throw std::invalid_argument("build file: an item without a mesh");
}
}  // namespace detail

/// Binary STL of every part at its placement (one solid; facet normals from the vertices).
inline void write_stl(const std::string& path, const std::vector<PartMesh>& meshes,
                      const std::vector<BuildItem>& items) {
  detail::check_items(meshes, items);
  std::uint32_t facets = 0;
  for (const auto& i : items) facets += std::uint32_t(meshes[std::size_t(i.mesh)].triangles.size());
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  char header[80] = {};
  std::strncpy(header, "phipack build platform", sizeof header - 1);
  out.write(header, sizeof header);
  out.write(reinterpret_cast<const char*>(&facets), 4);
  const auto put = [&out](const Vec3<double>& v) {
    const float f[3] = {float(v[0]), float(v[1]), float(v[2])};
    out.write(reinterpret_cast<const char*>(f), sizeof f);
  };
  for (const auto& i : items) {
    const auto& m = meshes[std::size_t(i.mesh)];
    for (const auto& t : m.triangles) {
      const Vec3<double> a = i.at.to_world(m.vertices[std::size_t(t[0])]);
      const Vec3<double> b = i.at.to_world(m.vertices[std::size_t(t[1])]);
      const Vec3<double> c = i.at.to_world(m.vertices[std::size_t(t[2])]);
      const Vec3<double> n = (b - a).cross(c - a);
      put(n.norm() > 0 ? Vec3<double>(n.normalized()) : n);
      put(a);
      put(b);
      put(c);
      const std::uint16_t attributes = 0;
      out.write(reinterpret_cast<const char*>(&attributes), 2);
    }
  }
  if (!out) throw std::runtime_error("writing " + path + " failed");
}

#if PHIPACK_WITH_3MF
namespace detail {
/// lib3mf's C interface returns a status for every call; a failure becomes an exception.
inline void lib3mf_check(int r, const char* what) {
  if (r != LIB3MF_OK) throw std::runtime_error(std::string("lib3mf: ") + what + " failed");
}
/// Releases a lib3mf handle at the end of its scope.
struct Handle {
  NMR::PLib3MFBase* p = nullptr;
  Handle() = default;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (p != nullptr) NMR::lib3mf_release(p);
  }
};
}  // namespace detail

/// A 3MF build file (units mm): one mesh object per mesh, one build item per part, its transform
/// the part's placement.
inline void write_3mf(const std::string& path, const std::vector<PartMesh>& meshes,
                      const std::vector<BuildItem>& items) {
  detail::check_items(meshes, items);
  using detail::lib3mf_check;
  detail::Handle model;
  lib3mf_check(NMR::lib3mf_createmodel(&model.p), "creating a model");
  lib3mf_check(NMR::lib3mf_model_setunit(model.p, NMR::MODELUNIT_MILLIMETER), "setting the unit");
  std::vector<NMR::PLib3MFModelMeshObject*> objects;
  std::vector<detail::Handle> keep(meshes.size());
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const auto& m = meshes[k];
    lib3mf_check(NMR::lib3mf_model_addmeshobject(model.p, &keep[k].p), "adding a mesh");
    lib3mf_check(NMR::lib3mf_object_setnameutf8(keep[k].p, m.name.c_str()), "naming a mesh");
    std::vector<NMR::MODELMESHVERTEX> v(m.vertices.size());
    for (std::size_t i = 0; i < v.size(); ++i)
      for (int d = 0; d < 3; ++d) v[i].m_fPosition[d] = float(m.vertices[i][d]);
    std::vector<NMR::MODELMESHTRIANGLE> t(m.triangles.size());
    for (std::size_t i = 0; i < t.size(); ++i)
      for (int d = 0; d < 3; ++d) t[i].m_nIndices[d] = ::DWORD(m.triangles[i][std::size_t(d)]);
    lib3mf_check(
        NMR::lib3mf_meshobject_setgeometry(keep[k].p, v.data(), ::DWORD(v.size()), t.data(), ::DWORD(t.size())),
        "setting a mesh's geometry");
    objects.push_back(keep[k].p);
  }
  for (const auto& item : items) {
    // Fields[i][j] for j < 3 the rotation, fields[i][3] the translation: world = R·local + t.
    NMR::MODELTRANSFORM transform;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) transform.m_fFields[i][j] = float(item.at.rotation(i, j));
      transform.m_fFields[i][3] = float(item.at.translation[i]);
    }
    detail::Handle built;
    lib3mf_check(NMR::lib3mf_model_addbuilditem(model.p, objects[std::size_t(item.mesh)], &transform, &built.p),
                 "adding a build item");
  }
  detail::Handle writer;
  lib3mf_check(NMR::lib3mf_model_querywriter(model.p, "3mf", &writer.p), "making a 3MF writer");
  lib3mf_check(NMR::lib3mf_writer_writetofileutf8(writer.p, path.c_str()), ("writing " + path).c_str());
}

/// The build items of a 3MF file as lib3mf reads them (for round trips): per item the object's
/// vertex count and the transform.
struct ReadItem {
  unsigned vertices = 0;
  Placement<double> at;
};
inline std::vector<ReadItem> read_3mf_items(const std::string& path) {
  using detail::lib3mf_check;
  detail::Handle model, reader, it;
  lib3mf_check(NMR::lib3mf_createmodel(&model.p), "creating a model");
  lib3mf_check(NMR::lib3mf_model_queryreader(model.p, "3mf", &reader.p), "making a 3MF reader");
  lib3mf_check(NMR::lib3mf_reader_readfromfileutf8(reader.p, path.c_str()), ("reading " + path).c_str());
  lib3mf_check(NMR::lib3mf_model_getbuilditems(model.p, &it.p), "listing the build items");
  std::vector<ReadItem> out;
  while (true) {
    ::BOOL more = false;
    lib3mf_check(NMR::lib3mf_builditemiterator_movenext(it.p, &more), "iterating");
    if (!more) break;
    detail::Handle item, object;
    lib3mf_check(NMR::lib3mf_builditemiterator_getcurrent(it.p, &item.p), "reading an item");
    ReadItem r;
    NMR::MODELTRANSFORM t;
    lib3mf_check(NMR::lib3mf_builditem_getobjecttransform(item.p, &t), "reading a transform");
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) r.at.rotation(i, j) = t.m_fFields[i][j];
      r.at.translation[i] = t.m_fFields[i][3];
    }
    lib3mf_check(NMR::lib3mf_builditem_getobjectresource(item.p, &object.p), "reading an item's object");
    ::DWORD n = 0;
    lib3mf_check(NMR::lib3mf_meshobject_getvertexcount(object.p, &n), "counting vertices");
    r.vertices = unsigned(n);
    out.push_back(r);
  }
  return out;
}
#endif

}  // namespace phipack::platform
