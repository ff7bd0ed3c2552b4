// Convex polyhedron: vertices, faces (outward, counter-clockwise seen from outside), edges, and
// the quantities packing needs — volume, centroid, mean width (average Feret diameter) and a
// bounding sphere. Built from a point set (its convex hull, computed by Qhull) or from vertices
// and faces (checked for convexity and closedness).
//
// Mean width is exact: b = (1/(4π)) Σ_edges ℓ_e (π − φ_e), φ_e the interior dihedral angle; the
// exterior angle π − φ_e is the angle between the two outward face normals (cube of side a:
// b = 3a/2).
//
// Coordinates are kept as given; centered() moves the centroid to the local origin, which is
// what placements of particles usually want (Duriagina 2023 places the centre of gravity).
#pragma once

#include "phipack/shapes/detail/point_set.hpp"
#include "phipack/shapes/pieces.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace phipack {

template <class S = double>
class ConvexPolyhedron {
 public:
  using scalar_type = S;
  using Face = std::vector<int>;

  struct Edge {
    int a, b;         ///< vertex indices, a < b
    int left, right;  ///< the two faces that share it
  };

  /// The convex hull of a point set (at least four points not all in one plane). Points inside
  /// the hull are dropped; coplanar hull facets are merged into polygons.
  static ConvexPolyhedron from_points(const std::vector<Vec3<S>>& points);

  /// From vertices and faces (vertex index lists, in either orientation). Every vertex must be
  /// used, every face planar and the solid closed and convex; faces are re-oriented outward.
  static ConvexPolyhedron from_vertices_faces(std::vector<Vec3<S>> vertices, std::vector<Face> faces);

  [[nodiscard]] const std::vector<Vec3<S>>& vertices() const { return vertices_; }
  [[nodiscard]] const std::vector<Face>& faces() const { return faces_; }
  [[nodiscard]] const std::vector<Edge>& edges() const { return edges_; }
  /// Outward unit normal of face f.
  [[nodiscard]] const Vec3<S>& face_normal(std::size_t f) const { return normals_[f]; }

  // The support scan is the hot loop of every phi-function: coordinates are kept a second time
  // as x…, y…, z… blocks padded to a multiple of four (by repeating a vertex), so that four
  // independent lanes break the dependency chain of the running maximum.
  // Small polyhedra (the particles of a powder) are scanned, branch-free; larger ones climb the
  // vertex graph from a cube-map start, which is exact and takes a few steps.
  static constexpr std::size_t scan_limit = 32;

  [[nodiscard]] Vec3<S> support(const Vec3<S>& n) const { return vertices_[support_index(n)]; }
  [[nodiscard]] std::size_t support_index(const Vec3<S>& n) const {
    return vertices_.size() <= scan_limit ? scan_index(n)
                                          : support_index_past_ties(n, support_index(n, start_index(n)));
  }
  [[nodiscard]] S support_value(const Vec3<S>& n) const {
    if (vertices_.size() > scan_limit) return n.dot(support(n));
    const std::size_t m = padded_;
    const S* x = soa_.data();
    const S* y = x + m;
    const S* z = y + m;
    std::array<S, 4> best;
    for (std::size_t k = 0; k < 4; ++k) best[k] = n[0] * x[k] + n[1] * y[k] + n[2] * z[k];
    for (std::size_t i = 4; i < m; i += 4) {
      for (std::size_t k = 0; k < 4; ++k)
        best[k] = std::max<S>(best[k], n[0] * x[i + k] + n[1] * y[i + k] + n[2] * z[i + k]);
    }
    return std::max<S>(std::max<S>(best[0], best[1]), std::max<S>(best[2], best[3]));
  }

  /// A good vertex to start climbing from for direction n: a lookup in a cube map of directions
  /// (6 × 8 × 8 cells, each holding the support vertex of its centre direction), so that the climb
  /// that follows takes zero or one step.
  [[nodiscard]] std::size_t start_index(const Vec3<S>& n) const {
    using std::abs;
    const S ax = abs(n[0]), ay = abs(n[1]), az = abs(n[2]);
    // Selects rather than branches, and one division: GJK asks this several times a pair, of
    // directions that turn unpredictably.
    const S major = std::max(std::max(ax, ay), az);
    if (!(major > S(0))) return 0;
    const int axis = az > std::max(ax, ay) ? 2 : (ay > ax ? 1 : 0);
    const int face = 2 * axis + (n[axis] < S(0) ? 1 : 0);
    const S to_cell = S(cube_cells) / (S(2) * major);
    const auto cell = [&](const S& t) {  // t / major in [−1, 1], to its cell
      const S x = (t + major) * to_cell;
      // Compared before it is converted: a NaN direction must never be converted to int.
      return x > S(0) ? (x < S(cube_cells) ? static_cast<int>(x) : cube_cells - 1) : 0;
    };
    return start_table_[static_cast<std::size_t>((face * cube_cells + cell(n[(axis + 1) % 3])) * cube_cells +
                                                 cell(n[(axis + 2) % 3]))];
  }
  [[nodiscard]] std::size_t scan_index(const Vec3<S>& n) const {
    const std::size_t m = padded_;
    const S* x = soa_.data();
    const S* y = x + m;
    const S* z = y + m;
    std::array<S, 4> best;
    std::array<std::size_t, 4> at{0, 1, 2, 3};
    for (std::size_t k = 0; k < 4; ++k) best[k] = n[0] * x[k] + n[1] * y[k] + n[2] * z[k];
    for (std::size_t i = 4; i < m; i += 4) {
      for (std::size_t k = 0; k < 4; ++k) {
        const S value = n[0] * x[i + k] + n[1] * y[i + k] + n[2] * z[i + k];
        const bool better = value > best[k];  // selects, not branches: the winner is unpredictable
        best[k] = better ? value : best[k];
        at[k] = better ? i + k : at[k];
      }
    }
    std::size_t k = 0;
    for (std::size_t j = 1; j < 4; ++j) {
      if (best[j] > best[k]) k = j;
    }
    return std::min(at[k], vertices_.size() - 1);
  }
  /// Index of a support vertex, found by climbing the vertex graph from `start`. For a linear
  /// function on a convex polytope a vertex no worse than its neighbours is a global maximum, so
  /// the climb is exact; from a nearby direction's answer it takes a few steps instead of a scan
  /// of every vertex (what GJK and EPA do, query after query).
  ///
  /// On an edge perpendicular to n (where round-off, or a polytope convex only to Qhull's
  /// tolerance, can hide a higher vertex beyond a neighbour of the same value) the climb may stop
  /// short; GJK and EPA, which start it from the last answer, only lose speed by that, since the
  /// certificate scans every vertex. support_index(n) looks past such ties.
  [[nodiscard]] std::size_t support_index(const Vec3<S>& n, std::size_t start) const {
    std::size_t at = start < vertices_.size() ? start : 0;
    S value = n.dot(vertices_[at]);
    for (bool moved = true; moved;) {
      moved = false;
      for (std::size_t k = neighbour_start_[at]; k < neighbour_start_[at + 1]; ++k) {
        const std::size_t j = neighbours_[k];
        const S v = n.dot(vertices_[j]);
        if (v > value) {
          value = v;
          at = j;
          moved = true;
          break;
        }
      }
    }
    return at;
  }
  /// The climb from `at` on, looking past the plateau of vertices that tie with a local maximum
  /// within round-off and climbing on from any higher vertex next to it (a regression found by
  /// fuzzing: a plain climb stopped 3e-5 of the size short, beside a neighbour of its value whose
  /// own climb led back). At a face normal the face's vertices tie and nothing next to them is
  /// higher: the look costs a few dot products; a plateau wider than 32 vertices is scanned.
  [[nodiscard]] std::size_t support_index_past_ties(const Vec3<S>& n, std::size_t at) const {
    using std::abs;
    // Twice the round-off of one n·v (at most 3ε Σ|n_i||v_i|).
    const S round_off = S(8) * S(epsilon<S>()) * bounding_radius_ * (abs(n[0]) + abs(n[1]) + abs(n[2]));
    std::array<std::size_t, 32> plateau;  // entries past `size` are never read: no fill per call
    while (true) {
      const S value = n.dot(vertices_[at]);
      std::size_t size = 0, next = at;
      plateau[size++] = at;
      for (std::size_t p = 0; p < size && next == at; ++p) {
        for (std::size_t k = neighbour_start_[plateau[p]]; k < neighbour_start_[plateau[p] + 1]; ++k) {
          const std::size_t j = neighbours_[k];
          const S v = n.dot(vertices_[j]);
          if (v > value) {
            next = support_index(n, j);
            break;
          }
          if (!(v >= value - round_off) || std::find(plateau.begin(), plateau.begin() + std::ptrdiff_t(size), j) !=
                                               plateau.begin() + std::ptrdiff_t(size))
            continue;
          if (size == plateau.size()) return scan_index(n);
          plateau[size++] = j;
        }
      }
      if (next == at) return at;
      at = next;
    }
  }
  [[nodiscard]] const Vec3<S>& vertex(std::size_t i) const { return vertices_[i]; }

  [[nodiscard]] S volume() const { return volume_; }
  [[nodiscard]] const Vec3<S>& centroid() const { return centroid_; }
  [[nodiscard]] S mean_width() const { return mean_width_; }
  [[nodiscard]] S bounding_radius() const { return bounding_radius_; }
  /// A sphere containing the polyhedron: centre of the vertices' bounding box, and its radius.
  [[nodiscard]] std::pair<Vec3<S>, S> bounding_sphere() const;

  /// Copy translated so that the centroid is the local origin.
  [[nodiscard]] ConvexPolyhedron centered() const { return transformed(S(1), Vec3<S>(-centroid_)); }
  /// Copy scaled about the local origin.
  [[nodiscard]] ConvexPolyhedron scaled(S factor) const {
    detail::require_positive(factor, "scale factor");
    return transformed(factor, Vec3<S>::Zero());
  }
  /// Copy scaled about the local origin to the given mean width (average Feret diameter).
  [[nodiscard]] ConvexPolyhedron scaled_to_mean_width(S width) const {
    detail::require_positive(width, "mean width");
    return scaled(width / mean_width_);
  }

  template <class F>
  void for_each_piece(F&& f) const {
    for (const auto& v : vertices_) {
      f(PointPiece<S>{v});
    }
  }
  [[nodiscard]] std::size_t piece_count() const { return vertices_.size(); }

 private:
  ConvexPolyhedron() = default;
  void finish();           // normals, edges, volume, centroid, mean width; validates
  void finish_in_range();  // finish() for coordinates whose extent is within 2^±60
  // The steps of finish_in_range:
  void orient_faces(const Vec3<S>& mid, S tol);  // outward normals; planar and convex faces
  void link_edges();                             // each edge with its two faces; a closed sphere-like surface
  void measure(const Vec3<S>& mid);              // volume, centroid and mean width
  void link_neighbours();                        // the vertex adjacency the support climb walks
  void build_tables();                           // the padded coordinates, the start table, the radius
  [[nodiscard]] ConvexPolyhedron transformed(S factor, const Vec3<S>& shift) const {
    ConvexPolyhedron out = *this;
    for (auto& v : out.vertices_) {
      v = factor * (v + shift);
    }
    out.finish();
    return out;
  }

  std::vector<Vec3<S>> vertices_;
  std::vector<S> soa_;  // x…, y…, z… blocks of padded_ entries each
  std::size_t padded_ = 0;
  static constexpr int cube_cells = 8;
  std::vector<std::uint32_t> start_table_;    // 6 · cube_cells² start vertices
  std::vector<std::size_t> neighbour_start_;  // vertex adjacency (CSR), from the edges
  std::vector<std::size_t> neighbours_;
  std::vector<Face> faces_;
  std::vector<Vec3<S>> normals_;
  std::vector<Edge> edges_;
  S volume_{};
  Vec3<S> centroid_ = Vec3<S>::Zero();
  S mean_width_{};
  S bounding_radius_{};
};

template <class S>
ConvexPolyhedron<S> ConvexPolyhedron<S>::from_points(const std::vector<Vec3<S>>& points) {
  detail::require_solid(points);
  // Qhull works in double; centre the points first so that far-from-origin input keeps its digits.
  Vec3<S> mid = Vec3<S>::Zero();
  for (const auto& p : points) mid += p;
  mid /= S(points.size());
  // ... and scale them by a power of two near unit size, where Qhull's precision checks work.
  const int exponent = detail::scale_exponent(detail::extent(points));
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) {
    using std::ldexp;
    for (int k = 0; k < 3; ++k) coords.push_back(static_cast<coordT>(ldexp(p[k] - mid[k], -exponent)));
  }
  char* message = nullptr;
  std::size_t message_size = 0;
  FILE* err = open_memstream(&message, &message_size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, err);
  char options[] = "qhull Qs";
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, err);
  ConvexPolyhedron out;
  if (code == 0) {
    std::map<int, int> index;  // Qhull point id -> our vertex index
    facetT* facet;
    FORALLfacets {
      Face face;
      vertexT* vertex;
      vertexT** vertexp;
      FOREACHvertex_(facet->vertices) {
        const int id = qh_pointid(qh, vertex->point);
        auto [it, inserted] = index.try_emplace(id, static_cast<int>(out.vertices_.size()));
        if (inserted) out.vertices_.push_back(points[static_cast<std::size_t>(id)]);
        face.push_back(it->second);
      }
      // Qhull leaves the vertices of a merged facet unordered: sort them by angle about the face.
      Vec3<S> normal(S(facet->normal[0]), S(facet->normal[1]), S(facet->normal[2]));
      Vec3<S> centre = Vec3<S>::Zero();
      for (int v : face) centre += out.vertices_[static_cast<std::size_t>(v)];
      centre /= S(face.size());
      const Vec3<S> u = (out.vertices_[static_cast<std::size_t>(face[0])] - centre).normalized();
      const Vec3<S> w = normal.cross(u);
      std::vector<std::pair<S, int>> by_angle;
      for (int v : face) {
        const Vec3<S> d = out.vertices_[static_cast<std::size_t>(v)] - centre;
        using std::atan2;
        by_angle.emplace_back(atan2(d.dot(w), d.dot(u)), v);
      }
      std::sort(by_angle.begin(), by_angle.end());
      face.clear();
      for (const auto& [angle, v] : by_angle) face.push_back(v);
      out.faces_.push_back(std::move(face));
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(err);
  std::string text = message ? message : "";
  std::free(message);
  if (code != 0) {
    throw invalid_input("phipack: convex hull failed (Qhull " + std::to_string(code) + "): " + text.substr(0, 400));
  }
  out.finish();
  // Qhull merges facets that are coplanar within its round-off; on a very thin set (a sliver
  // 1e-9 thick, say) a merge can leave an input point outside the hull by far more than that.
  // Every input point is checked against every face, so that a hull never misses one.
  const S tol = S(1024) * S(epsilon<S>()) * detail::extent(points);
  for (std::size_t f = 0; f < out.faces_.size(); ++f) {
    const Vec3<S>& n = out.normals_[f];
    const Vec3<S>& on = out.vertices_[static_cast<std::size_t>(out.faces_[f].front())];
    for (const auto& p : points) {
      if (n.dot(p - on) > tol)
        throw invalid_input(
            "phipack: the points are too thin for a convex hull in this precision (Qhull's hull "
            "leaves one outside)");
    }
  }
  return out;
}

template <class S>
ConvexPolyhedron<S> ConvexPolyhedron<S>::from_vertices_faces(std::vector<Vec3<S>> vertices, std::vector<Face> faces) {
  detail::require_solid(vertices);
  if (faces.size() < 4) {
    throw invalid_input("phipack: a convex polyhedron needs at least four faces");
  }
  std::vector<bool> used(vertices.size(), false);
  for (const auto& face : faces) {
    if (face.size() < 3) throw invalid_input("phipack: a polyhedron face needs at least three vertices");
    for (int v : face) {
      if (v < 0 || static_cast<std::size_t>(v) >= vertices.size()) {
        throw invalid_input("phipack: polyhedron face refers to a vertex that does not exist");
      }
      used[static_cast<std::size_t>(v)] = true;
    }
  }
  if (std::find(used.begin(), used.end(), false) != used.end()) {
    throw invalid_input("phipack: a polyhedron vertex belongs to no face");
  }
  ConvexPolyhedron out;
  out.vertices_ = std::move(vertices);
  out.faces_ = std::move(faces);
  out.finish();
  return out;
}

template <class S>
void ConvexPolyhedron<S>::finish() {
  // Far from unit size (below 2^-60 or above 2^60) the cross products and squared norms of the
  // checks would underflow or overflow: the work is done on the coordinates scaled by a power of
  // two, which is exact, and the results are scaled back.
  const int k = detail::scale_exponent(detail::extent(vertices_));
  if (k == 0) {
    finish_in_range();
    return;
  }
  using std::ldexp;
  const std::vector<Vec3<S>> given = vertices_;
  for (auto& v : vertices_)
    for (int c = 0; c < 3; ++c) v[c] = ldexp(v[c], -k);
  finish_in_range();
  vertices_ = given;
  for (std::size_t i = 0; i < soa_.size(); ++i) soa_[i] = ldexp(soa_[i], k);
  volume_ = ldexp(volume_, 3 * k);  // +∞ where l³ itself overflows: honest, not wrong
  for (int c = 0; c < 3; ++c) centroid_[c] = ldexp(centroid_[c], k);
  mean_width_ = ldexp(mean_width_, k);
  bounding_radius_ = ldexp(bounding_radius_, k);
}

template <class S>
void ConvexPolyhedron<S>::finish_in_range() {
  const S size = detail::extent(vertices_);
  // Qhull merges facets that are coplanar to its own round-off, so allow a little more than ours.
  const S tol = size * std::max<S>(S(1024) * S(epsilon<S>()), S(1e-11));
  Vec3<S> mid = Vec3<S>::Zero();
  for (const auto& v : vertices_) mid += v;
  mid /= S(vertices_.size());

  orient_faces(mid, tol);
  link_edges();
  measure(mid);
  link_neighbours();
  build_tables();
}

template <class S>
void ConvexPolyhedron<S>::orient_faces(const Vec3<S>& mid, S tol) {
  using std::abs;
  normals_.clear();
  for (auto& face : faces_) {
    // Newell's normal is robust for polygons that are slightly non-planar.
    Vec3<S> n = Vec3<S>::Zero();
    Vec3<S> centre = Vec3<S>::Zero();
    for (std::size_t i = 0; i < face.size(); ++i) {
      const Vec3<S> p = vertices_[static_cast<std::size_t>(face[i])] - mid;
      const Vec3<S> q = vertices_[static_cast<std::size_t>(face[(i + 1) % face.size()])] - mid;
      n += p.cross(q);
      centre += p;
    }
    centre /= S(face.size());
    if (!(n.norm() > S(0))) throw invalid_input("phipack: a polyhedron face has no area");
    n.normalize();
    if (n.dot(centre) < S(0)) {  // inward: the vertex mean lies inside a convex solid
      std::reverse(face.begin(), face.end());
      n = -n;
    }
    for (int v : face) {
      if (abs(n.dot(vertices_[static_cast<std::size_t>(v)] - mid - centre)) > tol) {
        throw invalid_input("phipack: a polyhedron face is not planar");
      }
    }
    for (const auto& v : vertices_) {
      if (n.dot(v - mid - centre) > tol) throw invalid_input("phipack: the polyhedron is not convex");
    }
    normals_.push_back(n);
  }
}

template <class S>
void ConvexPolyhedron<S>::link_edges() {
  // Edges: each directed edge of an outward face appears once, its reverse once in the neighbour.
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const auto& face = faces_[f];
    for (std::size_t i = 0; i < face.size(); ++i) {
      const std::pair<int, int> key{face[i], face[(i + 1) % face.size()]};
      if (!directed.emplace(key, static_cast<int>(f)).second) {
        throw invalid_input("phipack: the polyhedron's faces do not form a closed convex surface");
      }
    }
  }
  edges_.clear();
  for (const auto& [key, f] : directed) {
    auto other = directed.find({key.second, key.first});
    if (other == directed.end()) throw invalid_input("phipack: the polyhedron is not closed");
    if (key.first < key.second) edges_.push_back({key.first, key.second, f, other->second});
  }
  if (static_cast<long>(vertices_.size()) - static_cast<long>(edges_.size()) + static_cast<long>(faces_.size()) != 2) {
    throw invalid_input("phipack: the polyhedron's faces do not form a sphere-like surface");
  }
}

template <class S>
void ConvexPolyhedron<S>::measure(const Vec3<S>& mid) {
  using std::atan2;
  // Volume and centroid from a fan of tetrahedra about the vertex mean (small numbers, few losses).
  volume_ = S(0);
  Vec3<S> moment = Vec3<S>::Zero();
  for (const auto& face : faces_) {
    const Vec3<S> a = vertices_[static_cast<std::size_t>(face[0])] - mid;
    for (std::size_t i = 1; i + 1 < face.size(); ++i) {
      const Vec3<S> b = vertices_[static_cast<std::size_t>(face[i])] - mid;
      const Vec3<S> c = vertices_[static_cast<std::size_t>(face[i + 1])] - mid;
      const S v = a.dot(b.cross(c)) / S(6);
      volume_ += v;
      moment += v * (a + b + c) / S(4);
    }
  }
  if (!(volume_ > S(0))) throw invalid_input("phipack: the polyhedron has no volume");
  centroid_ = mid + moment / volume_;

  S sum = 0;
  for (const auto& e : edges_) {
    const Vec3<S>& n1 = normals_[static_cast<std::size_t>(e.left)];
    const Vec3<S>& n2 = normals_[static_cast<std::size_t>(e.right)];
    const S length = (vertices_[static_cast<std::size_t>(e.a)] - vertices_[static_cast<std::size_t>(e.b)]).norm();
    sum += length * atan2(n1.cross(n2).norm(), n1.dot(n2));
  }
  mean_width_ = sum / (S(4) * S(std::numbers::pi_v<detail::underlying_t<S>>));
}

template <class S>
void ConvexPolyhedron<S>::link_neighbours() {
  neighbour_start_.assign(vertices_.size() + 1, 0);
  for (const auto& e : edges_) {
    ++neighbour_start_[static_cast<std::size_t>(e.a) + 1];
    ++neighbour_start_[static_cast<std::size_t>(e.b) + 1];
  }
  for (std::size_t i = 0; i < vertices_.size(); ++i) neighbour_start_[i + 1] += neighbour_start_[i];
  neighbours_.assign(neighbour_start_.back(), 0);
  {
    std::vector<std::size_t> fill(neighbour_start_.begin(), neighbour_start_.end() - 1);
    for (const auto& e : edges_) {
      neighbours_[fill[static_cast<std::size_t>(e.a)]++] = static_cast<std::size_t>(e.b);
      neighbours_[fill[static_cast<std::size_t>(e.b)]++] = static_cast<std::size_t>(e.a);
    }
  }
}

template <class S>
void ConvexPolyhedron<S>::build_tables() {
  padded_ = (vertices_.size() + 3) / 4 * 4;
  soa_.assign(3 * padded_, S(0));
  for (std::size_t i = 0; i < padded_; ++i) {
    const Vec3<S>& v = vertices_[std::min(i, vertices_.size() - 1)];
    for (std::size_t c = 0; c < 3; ++c) soa_[c * padded_ + i] = v[static_cast<Eigen::Index>(c)];
  }

  start_table_.assign(static_cast<std::size_t>(6 * cube_cells * cube_cells), 0);
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    for (int a = 0; a < cube_cells; ++a) {
      for (int b = 0; b < cube_cells; ++b) {
        Vec3<S> n;
        n[axis] = face % 2 == 0 ? S(1) : S(-1);
        n[(axis + 1) % 3] = (S(2) * S(a) + S(1)) / S(cube_cells) - S(1);
        n[(axis + 2) % 3] = (S(2) * S(b) + S(1)) / S(cube_cells) - S(1);
        start_table_[static_cast<std::size_t>((face * cube_cells + a) * cube_cells + b)] =
            static_cast<std::uint32_t>(scan_index(n));
      }
    }
  }

  bounding_radius_ = S(0);
  for (const auto& v : vertices_) bounding_radius_ = std::max<S>(bounding_radius_, v.norm());
}

template <class S>
std::pair<Vec3<S>, S> ConvexPolyhedron<S>::bounding_sphere() const {
  Vec3<S> lo = vertices_.front(), hi = vertices_.front();
  for (const auto& v : vertices_) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec3<S> centre = (lo + hi) / S(2);
  S radius = 0;
  for (const auto& v : vertices_) radius = std::max<S>(radius, (v - centre).norm());
  return {centre, radius};
}

}  // namespace phipack
