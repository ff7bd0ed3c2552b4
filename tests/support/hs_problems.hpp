// Standard small test problems (Hock & Schittkowski, 1981) in phipack::nlp form, for every backend.
#pragma once

#include <phipack/nlp/problem.hpp>

namespace hs {
using namespace phipack::nlp;

/// Hock–Schittkowski 71: min x0 x3 (x0 + x1 + x2) + x2, x0 x1 x2 x3 ≥ 25, Σ x² = 40, 1 ≤ x ≤ 5.
inline Problem hs71() {
  Problem p;
  for (double s : {1.0, 5.0, 5.0, 1.0}) p.add_variable(s, 1.0, 5.0);
  p.set_objective([](std::span<const double> x, std::span<double> g) {
    if (!g.empty()) {
      g[0] = x[3] * (2 * x[0] + x[1] + x[2]);
      g[1] = x[0] * x[3];
      g[2] = x[0] * x[3] + 1;
      g[3] = x[0] * (x[0] + x[1] + x[2]);
    }
    return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
  });
  ConstraintBlock product{ConstraintKind::inequality,
                          1,
                          {{0, 0}, {0, 1}, {0, 2}, {0, 3}},
                          [](std::span<const double> x, std::span<double> v, std::span<double> j) {
                            v[0] = x[0] * x[1] * x[2] * x[3] - 25;
                            if (!j.empty()) {
                              j[0] = x[1] * x[2] * x[3];
                              j[1] = x[0] * x[2] * x[3];
                              j[2] = x[0] * x[1] * x[3];
                              j[3] = x[0] * x[1] * x[2];
                            }
                          }};
  ConstraintBlock sphere{ConstraintKind::equality,
                         1,
                         {{0, 0}, {0, 1}, {0, 2}, {0, 3}},
                         [](std::span<const double> x, std::span<double> v, std::span<double> j) {
                           v[0] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3] - 40;
                           if (!j.empty()) {
                             for (int i = 0; i < 4; ++i)
                               j[static_cast<std::size_t>(i)] = 2 * x[static_cast<std::size_t>(i)];
                           }
                         }};
  p.add_constraints(product);
  p.add_constraints(sphere);
  return p;
}

/// Hock–Schittkowski 76: a convex quadratic with three linear inequalities, x ≥ 0.
inline Problem hs76() {
  Problem p;
  for (int i = 0; i < 4; ++i) p.add_variable(0.5, 0.0);
  p.set_objective([](std::span<const double> x, std::span<double> g) {
    if (!g.empty()) {
      g[0] = 2 * x[0] - x[2] - 1;
      g[1] = x[1] - 3;
      g[2] = 2 * x[2] - x[0] + x[3] + 1;
      g[3] = x[3] + x[2] - 1;
    }
    return x[0] * x[0] + 0.5 * x[1] * x[1] + x[2] * x[2] + 0.5 * x[3] * x[3] - x[0] * x[2] + x[2] * x[3] - x[0] -
           3 * x[1] + x[2] - x[3];
  });
  std::vector<JacobianEntry> s;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) s.push_back({r, c});
  p.add_constraints(
      {ConstraintKind::inequality, 3, s, [](std::span<const double> x, std::span<double> v, std::span<double> j) {
         const double a[3][4] = {{-1, -2, -1, -1}, {-3, -1, -2, 1}, {0, 1, 4, 0}};
         const double b[3] = {5, 4, -1.5};
         for (int r = 0; r < 3; ++r) {
           v[static_cast<std::size_t>(r)] = b[r];
           for (int c = 0; c < 4; ++c) {
             v[static_cast<std::size_t>(r)] += a[r][c] * x[static_cast<std::size_t>(c)];
             if (!j.empty()) j[static_cast<std::size_t>(4 * r + c)] = a[r][c];
           }
         }
       }});
  return p;
}

/// Hock–Schittkowski 35: min 9 − 8x0 − 6x1 − 4x2 + 2x0² + 2x1² + x2² + 2x0x1 + 2x0x2, 3 − x0 − x1 − 2x2 ≥ 0.
inline Problem hs35() {
  Problem p;
  for (int i = 0; i < 3; ++i) p.add_variable(0.5, 0.0);
  p.set_objective([](std::span<const double> x, std::span<double> g) {
    if (!g.empty()) {
      g[0] = -8 + 4 * x[0] + 2 * x[1] + 2 * x[2];
      g[1] = -6 + 4 * x[1] + 2 * x[0];
      g[2] = -4 + 2 * x[2] + 2 * x[0];
    }
    return 9 - 8 * x[0] - 6 * x[1] - 4 * x[2] + 2 * x[0] * x[0] + 2 * x[1] * x[1] + x[2] * x[2] + 2 * x[0] * x[1] +
           2 * x[0] * x[2];
  });
  p.add_constraints({ConstraintKind::inequality,
                     1,
                     {{0, 0}, {0, 1}, {0, 2}},
                     [](std::span<const double> x, std::span<double> v, std::span<double> j) {
                       v[0] = 3 - x[0] - x[1] - 2 * x[2];
                       if (!j.empty()) j[0] = -1, j[1] = -1, j[2] = -2;
                     }});
  return p;
}

}  // namespace hs
