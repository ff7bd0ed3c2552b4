// A packing problem filled from the phi-function templates (Duriagina 2023's model (3)–(4)):
//
//   objects   a shape from the scene's ShapeSet and its six pose variables (v, θ), or fixed;
//   pairs     the pairs to keep apart (from a neighbour list, not all N²), each with separating-
//             plane variables (θ1, θ2, μ) warm-started from the signed distance at the start;
//   container fixed, or variable l, w, h (Ω = [0, l] × [0, w] × [0, h]);
//   ρ         a minimum distance between objects and from objects to the walls;
//   objective minimise an object's coordinate (Duriagina 2023's lowest z), the volume l·w·h, or a
//             user's own function of the variables.
//
// build() returns a backend-neutral nlp::Problem whose constraints are the split forms (one smooth
// inequality per piece and plane side, one per piece and wall), with their exact sparse Jacobian.
// No backend is named here. The Problem keeps its own copy of the model, so the builder may go.
#pragma once

#include "phipack/nlp/problem.hpp"
#include "phipack/scene/close_pairs.hpp"
#include "phipack/scene/shape_set.hpp"

#include <memory>

namespace phipack::nlp {

template <ConvexShape... Shapes>
class PackingProblem {
 public:
  using Shape = ShapeSet<Shapes...>;

  /// Adds an object; a fixed one has no variables. Returns its index.
  int add_object(Shape shape, const Pose<double>& start, bool fixed = false) {
    phipack::detail::require_finite(start.translation, "object position");
    phipack::detail::require_finite(start.euler, "object orientation");
    model_->objects.push_back({std::move(shape), start, fixed});
    return static_cast<int>(model_->objects.size()) - 1;
  }

  /// Keeps objects a and b apart (at least ρ).
  void add_pair(int a, int b) {
    check_object(a);
    check_object(b);
    if (a == b) throw invalid_input("phipack: a pair needs two different objects");
    if (model_->objects[static_cast<std::size_t>(a)].fixed && model_->objects[static_cast<std::size_t>(b)].fixed)
      return;
    model_->pairs.push_back({a, b});
  }

  /// Adds every pair whose bounding spheres, at the start poses, come within `reach` of each other.
  void add_pairs_within(double reach) {
    std::vector<Vec3<double>> centres;
    std::vector<double> radii;
    for (const auto& o : model_->objects) {
      centres.push_back(o.start.translation);
      radii.push_back(bounding_radius(o.shape));
    }
    for (const auto& [i, j] : close_pairs(centres, radii, reach)) add_pair(i, j);
  }

  void set_container(const Vec3<double>& size) {
    phipack::detail::require_positive(size.minCoeff(), "container size");
    model_->container = size;
    model_->variable_container = false;
  }
  /// Container size as variables, starting at `start`, each between the bounds.
  void set_variable_container(const Vec3<double>& start, const Vec3<double>& lower, const Vec3<double>& upper) {
    phipack::detail::require_positive(lower.minCoeff(), "container lower bound");
    model_->container = start;
    model_->container_lower = lower;
    model_->container_upper = upper;
    model_->variable_container = true;
  }
  /// Which container walls are constraints (containment_phi_split's bit mask; all six by
  /// default). Walls the objects cannot reach may be left out to keep the NLP small.
  void set_walls(unsigned walls) {
    if (walls > all_walls) throw invalid_input("phipack: the wall mask has six bits");
    model_->walls = walls;
  }
  void set_min_distance(double rho) {
    if (!(rho >= 0)) throw invalid_input("phipack: the minimum distance must be zero or positive");
    model_->rho = rho;
  }

  void minimise_coordinate(int object, int axis) {
    check_object(object);
    if (model_->objects[static_cast<std::size_t>(object)].fixed || axis < 0 || axis > 2) {
      throw invalid_input("phipack: minimise_coordinate needs a free object and an axis 0, 1 or 2");
    }
    objective_ = Goal{Goal::coordinate, object, axis, {}};
  }
  void minimise_container_volume() { objective_ = Goal{Goal::volume, 0, 0, {}}; }
  void minimise(Objective custom) { objective_ = Goal{Goal::custom, 0, 0, std::move(custom)}; }

  // ---- layout of the variables (valid after build())
  [[nodiscard]] int object_variable(int object) const { return model_->object_offset(object); }  // −1 when fixed
  [[nodiscard]] int container_variable() const { return model_->variable_container ? model_->container_offset() : -1; }
  [[nodiscard]] int plane_variable(int pair) const { return model_->plane_offset(pair); }
  [[nodiscard]] int object_count() const { return static_cast<int>(model_->objects.size()); }
  [[nodiscard]] int pair_count() const { return static_cast<int>(model_->pairs.size()); }
  [[nodiscard]] std::pair<int, int> pair(int k) const {
    const auto& p = model_->pairs[static_cast<std::size_t>(k)];
    return {p.a, p.b};
  }
  [[nodiscard]] const Shape& shape(int object) const { return model_->objects[static_cast<std::size_t>(object)].shape; }

  /// The nlp::Problem: variables, bounds, start (planes warm-started), objective and constraints.
  [[nodiscard]] Problem build() const;

  /// Poses, container size and planes read back from a solution vector.
  [[nodiscard]] Pose<double> pose(std::span<const double> x, int object) const { return model_->pose(x, object); }
  [[nodiscard]] Vec3<double> container(std::span<const double> x) const { return model_->size(x); }

 private:
  struct Object {
    Shape shape;
    Pose<double> start;
    bool fixed;
  };
  struct Pair {
    int a, b;
  };
  struct Model {
    std::vector<Object> objects;
    std::vector<Pair> pairs;
    Vec3<double> container = Vec3<double>::Ones();
    Vec3<double> container_lower = Vec3<double>::Zero(), container_upper = Vec3<double>::Zero();
    bool variable_container = false;
    double rho = 0;
    unsigned walls = all_walls;
    std::vector<int> offsets;  // per object, −1 when fixed (filled by build)
    int container_at = -1;
    int planes_at = 0;

    int object_offset(int i) const { return offsets[static_cast<std::size_t>(i)]; }
    int container_offset() const { return container_at; }
    int plane_offset(int k) const { return planes_at + 3 * k; }
    Pose<double> pose(std::span<const double> x, int i) const {
      const int o = object_offset(i);
      if (o < 0) return objects[static_cast<std::size_t>(i)].start;
      return {Vec3<double>(x[o], x[o + 1], x[o + 2]), Vec3<double>(x[o + 3], x[o + 4], x[o + 5])};
    }
    Vec3<double> size(std::span<const double> x) const {
      return variable_container ? Vec3<double>(x[container_at], x[container_at + 1], x[container_at + 2]) : container;
    }
  };
  struct Goal {
    enum Kind { none, coordinate, volume, custom } kind = none;
    int object = 0, axis = 0;
    Objective custom_fn;
  };

  /// The variables: six per free object, the container's three if it varies, three per pair's
  /// plane (warm-started at the signed distance's plane of the start poses).
  void add_variables(Problem& p) const;
  void set_goal(Problem& p, const std::shared_ptr<const Model>& m) const;
  /// One block per pair: the split quasi-phi, rows of A's pieces then B's.
  static void add_pair_blocks(Problem& p, const std::shared_ptr<const Model>& m);
  /// One block per free object: containment, one row per piece and wall.
  static void add_containment_blocks(Problem& p, const std::shared_ptr<const Model>& m);

  void check_object(int i) const {
    if (i < 0 || i >= object_count()) throw invalid_input("phipack: no such object");
  }

  std::shared_ptr<Model> model_ = std::make_shared<Model>();
  Goal objective_;
};

template <ConvexShape... Shapes>
Problem PackingProblem<Shapes...>::build() const {
  Problem p;
  add_variables(p);
  // Freeze a copy of the model: the Problem's callbacks own it.
  const auto m = std::make_shared<const Model>(*model_);
  set_goal(p, m);
  add_pair_blocks(p, m);
  add_containment_blocks(p, m);
  return p;
}

template <ConvexShape... Shapes>
void PackingProblem<Shapes...>::add_variables(Problem& p) const {
  // The layout of the variables is recorded in the builder too, so that pose(x, i) and the index
  // queries answer for the problem last built.
  Model& layout = *model_;
  layout.offsets.clear();
  for (const auto& o : layout.objects) {
    if (o.fixed) {
      layout.offsets.push_back(-1);
      continue;
    }
    layout.offsets.push_back(p.variable_count());
    for (int k = 0; k < 3; ++k) p.add_variable(o.start.translation[k]);
    for (int k = 0; k < 3; ++k) p.add_variable(o.start.euler[k]);
  }
  if (layout.variable_container) {
    layout.container_at = p.variable_count();
    for (int k = 0; k < 3; ++k)
      p.add_variable(layout.container[k], layout.container_lower[k], layout.container_upper[k]);
  }
  layout.planes_at = p.variable_count();
  for (const auto& pr : layout.pairs) {
    // Warm start: the plane of the signed distance at the start poses.
    const auto pa = to_placement(layout.objects[static_cast<std::size_t>(pr.a)].start);
    const auto pb = to_placement(layout.objects[static_cast<std::size_t>(pr.b)].start);
    const auto plane = std::visit(
        [&](const auto& sa, const auto& sb) {
          return separating_plane(sa, pa, sb, pb, signed_distance(sa, pa, sb, pb));
        },
        layout.objects[static_cast<std::size_t>(pr.a)].shape, layout.objects[static_cast<std::size_t>(pr.b)].shape);
    p.add_variable(plane.theta1);
    p.add_variable(plane.theta2);
    p.add_variable(plane.mu);
  }
}

template <ConvexShape... Shapes>
void PackingProblem<Shapes...>::set_goal(Problem& p, const std::shared_ptr<const Model>& m) const {
  switch (objective_.kind) {
    case Goal::coordinate: {
      const int var = m->object_offset(objective_.object) + objective_.axis;
      p.set_objective([var](std::span<const double> x, std::span<double> g) {
        if (!g.empty()) {
          std::fill(g.begin(), g.end(), 0.0);
          g[static_cast<std::size_t>(var)] = 1;
        }
        return x[static_cast<std::size_t>(var)];
      });
      break;
    }
    case Goal::volume: {
      if (!m->variable_container) throw invalid_input("phipack: minimising the volume needs a variable container");
      const int c = m->container_at;
      p.set_objective([c](std::span<const double> x, std::span<double> g) {
        const double l = x[c], w = x[c + 1], h = x[c + 2];
        if (!g.empty()) {
          std::fill(g.begin(), g.end(), 0.0);
          g[c] = w * h;
          g[c + 1] = l * h;
          g[c + 2] = l * w;
        }
        return l * w * h;
      });
      break;
    }
    case Goal::custom:
      p.set_objective(objective_.custom_fn);
      break;
    case Goal::none:
      throw invalid_input("phipack: a packing problem needs an objective");
  }
}

template <ConvexShape... Shapes>
void PackingProblem<Shapes...>::add_pair_blocks(Problem& p, const std::shared_ptr<const Model>& m) {
  for (std::size_t k = 0; k < m->pairs.size(); ++k) {
    const auto pr = m->pairs[k];
    const auto& oa = m->objects[static_cast<std::size_t>(pr.a)];
    const auto& ob = m->objects[static_cast<std::size_t>(pr.b)];
    const int na = static_cast<int>(std::visit([](const auto& s) { return piece_count(s); }, oa.shape));
    const int nb = static_cast<int>(std::visit([](const auto& s) { return piece_count(s); }, ob.shape));
    const int va = m->object_offset(pr.a), vb = m->object_offset(pr.b), vp = m->plane_offset(static_cast<int>(k));
    ConstraintBlock block;
    block.rows = na + nb;
    for (int r = 0; r < na + nb; ++r) {
      const int v = r < na ? va : vb;
      if (v >= 0) {
        for (int c = 0; c < 6; ++c) block.structure.push_back({r, v + c});
      }
      for (int c = 0; c < 3; ++c) block.structure.push_back({r, vp + c});
    }
    block.evaluate = [m, pr, va, vb, vp](std::span<const double> x, std::span<double> values, std::span<double> jac) {
      const auto& a = m->objects[static_cast<std::size_t>(pr.a)];
      const auto& b = m->objects[static_cast<std::size_t>(pr.b)];
      const auto da = differentiable(m->pose(x, pr.a)), db = differentiable(m->pose(x, pr.b));
      const SeparatingPlane<double> plane{x[vp], x[vp + 1], x[vp + 2]};
      std::size_t row = 0, entry = 0;
      std::visit(
          [&](const auto& sa, const auto& sb) {
            quasi_phi_split(sa, da, sb, db, plane, m->rho, [&](const SplitTerm<double>& t) {
              values[row++] = t.value;
              if (jac.empty()) return;
              if ((t.body == 0 ? va : vb) >= 0) {
                for (int c = 0; c < 6; ++c) jac[entry++] = t.d_pose[c];
              }
              for (int c = 0; c < 3; ++c) jac[entry++] = t.d_plane[c];
            });
          },
          a.shape, b.shape);
    };
    p.add_constraints(std::move(block));
  }
}

template <ConvexShape... Shapes>
void PackingProblem<Shapes...>::add_containment_blocks(Problem& p, const std::shared_ptr<const Model>& m) {
  std::vector<int> wall_axes;
  for (int face = 0; face < 6; ++face) {
    if (m->walls & (1u << face)) wall_axes.push_back(face / 2);
  }
  const int walls = static_cast<int>(wall_axes.size());
  for (std::size_t i = 0; i < m->objects.size() && walls > 0; ++i) {
    const int v = m->offsets[i];
    if (v < 0) continue;
    const int pieces = static_cast<int>(std::visit([](const auto& s) { return piece_count(s); }, m->objects[i].shape));
    const int vc = m->variable_container ? m->container_at : -1;
    ConstraintBlock block;
    block.rows = walls * pieces;
    for (int r = 0; r < block.rows; ++r) {
      for (int c = 0; c < 6; ++c) block.structure.push_back({r, v + c});
      if (vc >= 0)
        block.structure.push_back({r, vc + wall_axes[static_cast<std::size_t>(r % walls)]});  // own axis only
    }
    block.evaluate = [m, i, vc](std::span<const double> x, std::span<double> values, std::span<double> jac) {
      const auto d = differentiable(m->pose(x, static_cast<int>(i)));
      const Vec3<double> size = m->size(x);
      std::size_t row = 0, entry = 0;
      std::visit(
          [&](const auto& s) {
            containment_phi_split(
                s, d, size, m->rho,
                [&](const ContainmentGradient<double>& t) {
                  values[row++] = t.value;
                  if (jac.empty()) return;
                  for (int c = 0; c < 6; ++c) jac[entry++] = t.d_pose[c];
                  if (vc >= 0) jac[entry++] = t.d_size[t.face / 2];
                },
                m->walls);
          },
          m->objects[i].shape);
    };
    p.add_constraints(std::move(block));
  }
}

}  // namespace phipack::nlp
