// Pairs at contact for the signed distance's stability draw: each family places two shapes at a
// separation s (a fraction of the pair's size, ±1e-12 … 1e-3) where the true signed distance is
// known independently: by construction (faces, caps and sides that touch, spheres), or by the
// long-double brute force of reference.hpp for general polytopes. The stability executable
// (benchmarks/stability.cpp) draws millions; a test draws a few thousand.
#pragma once

#include "support/reference.hpp"

#include <phipack/phipack.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace stability {

using phipack::Mat3;
using phipack::Placement;
using phipack::Vec3;

/// What one family's draw found.
struct Tally {
  long pairs = 0;
  long wrong_sign = 0;                ///< value's sign differs from the truth's
  long wrong_sign_not_uncertain = 0;  ///< ... while the status did not say `uncertain`
  long bounds_violated = 0;           ///< truth outside [lower, upper] (beyond the truth's own round-off)
  long uncertain = 0;
  long converged = 0;
  double largest_error = 0;     ///< |value − truth| / size
  double widest_uncertain = 0;  ///< the largest |truth| / size whose status was `uncertain`
  double slowest_us = 0;        ///< the slowest single call, µs
};

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * phipack::unit_uniform(rng);
}
/// A separation: ± 10^U[−12, −3].
inline double separation(std::mt19937_64& rng) {
  const double s = std::pow(10.0, uniform(rng, -12, -3));
  return phipack::unit_uniform(rng) < 0.5 ? -s : s;
}
inline Mat3<double> random_rotation(std::mt19937_64& rng) {
  return phipack::euler_zxz(Vec3<double>(uniform(rng, 0, 6.283185307179586), std::acos(uniform(rng, -1, 1)),
                                         uniform(rng, 0, 6.283185307179586)));
}

/// Adds one call's result against the truth (`slack`: the truth's own round-off, absolute).
template <class Call>
void record(Tally& t, Call&& call, double truth, double size, double slack) {
  const auto start = std::chrono::steady_clock::now();
  const auto d = call();
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  ++t.pairs;
  t.slowest_us = std::max(t.slowest_us, us);
  const bool uncertain = d.status == phipack::DistanceStatus::uncertain;
  t.uncertain += uncertain;
  if (uncertain) t.widest_uncertain = std::max(t.widest_uncertain, std::abs(truth) / size);
  t.converged += d.status == phipack::DistanceStatus::converged;
  if (truth != 0 && (d.value > 0) != (truth > 0)) {
    ++t.wrong_sign;
    if (!uncertain) ++t.wrong_sign_not_uncertain;
  }
  if (!(d.lower <= truth + slack && truth - slack <= d.upper)) ++t.bounds_violated;
  t.largest_error = std::max(t.largest_error, std::abs(d.value - truth) / size);
}

/// The slack of a truth given by construction: the placements' round-off (a few ulps of the
/// coordinates involved).
inline double slack_of(double extent) { return 8 * std::numeric_limits<double>::epsilon() * extent; }

/// One family: draws `n` pairs into `t`. Names follow the contacts they build.
struct Family {
  std::string name;
  std::function<void(std::mt19937_64&, Tally&)> draw_one;
};

inline std::vector<Family> families() {
  std::vector<Family> out;
  // Cubes face to face, turned together: the truth is the separation along the common axis.
  out.push_back({"cubes, face on face", [](std::mt19937_64& rng, Tally& t) {
                   static const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
                   const Mat3<double> R = random_rotation(rng);
                   const double s = separation(rng);
                   const Vec3<double> at = R.col(0) * (1 + s);
                   const double truth = at.dot(R.col(0)) - 1;
                   record(
                       t,
                       [&] {
                         return phipack::signed_distance(cube, Placement<double>{Vec3<double>::Zero(), R}, cube,
                                                         Placement<double>{at, R});
                       },
                       truth, 1.73, slack_of(2));
                 }});
  // Random hulls (8–30 points) moved to a separation along the library's own normal; the truth
  // is the long-double brute force of the moved pair.
  const auto hulls = [](double aspect, const char* name) {
    return Family{name, [aspect](std::mt19937_64& rng, Tally& t) {
                    const auto make = [&] {
                      phipack::RandomPolyhedronOptions<double> o;
                      o.points = 8 + int(rng() % 23);
                      o.aspect = {1.0, aspect, aspect};
                      return phipack::random_convex_polyhedron<double>(rng, o);
                    };
                    const auto a = make(), b = make();
                    const Placement<double> pa{Vec3<double>::Zero(), random_rotation(rng)};
                    Placement<double> pb{
                        Vec3<double>(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)).normalized() *
                            (a.bounding_radius() + b.bounding_radius()),
                        random_rotation(rng)};
                    const double size = a.bounding_radius() + b.bounding_radius();
                    const auto d0 = phipack::signed_distance(a, pa, b, pb);
                    pb.translation += (separation(rng) * size - d0.value) * d0.normal;
                    const double truth = double(ref::polyhedron_signed_distance(a, pa, b, pb));
                    record(
                        t, [&] { return phipack::signed_distance(a, pa, b, pb); }, truth, size, slack_of(4 * size));
                  }};
  };
  out.push_back(hulls(0.7, "hulls of 8-30 points"));
  out.push_back(hulls(1e-4, "needles, aspect 1e4"));
  // Spheres: closed form.
  out.push_back({"spheres", [](std::mt19937_64& rng, Tally& t) {
                   const phipack::Sphere<double> a(uniform(rng, 0.1, 1)), b(uniform(rng, 0.1, 1));
                   const double size = a.radius() + b.radius();
                   const Vec3<double> u = random_rotation(rng).col(2);
                   const Placement<double> pb = Placement<double>::translated(u * (size * (1 + separation(rng))));
                   const double truth = double(ref::to_l(pb.translation).norm() - (long double)a.radius() - b.radius());
                   record(
                       t, [&] { return phipack::signed_distance(a, Placement<double>{}, b, pb); }, truth, size,
                       slack_of(2 * size));
                 }});
  // Parallel cylinders side by side (axial extents overlapping): the truth is the gap between
  // the axes less the radii, for small overlaps too (the lateral depth is the least).
  out.push_back({"parallel cylinders, side on side", [](std::mt19937_64& rng, Tally& t) {
                   const phipack::Cylinder<double> a(uniform(rng, 0.1, 0.5), uniform(rng, 0.5, 2)),
                       b(uniform(rng, 0.1, 0.5), uniform(rng, 0.5, 2));
                   const Mat3<double> R = random_rotation(rng);
                   const double size = a.bounding_radius() + b.bounding_radius();
                   const double lateral = a.radius() + b.radius() + separation(rng) * size;
                   const double along = uniform(rng, -0.2, 0.2) * std::min(a.length(), b.length());
                   const Vec3<double> at = R * Vec3<double>(lateral, 0, along);
                   const double truth =
                       double(std::hypot((long double)(R.transpose() * at)[0], (long double)(R.transpose() * at)[1]) -
                              (long double)a.radius() - b.radius());
                   record(
                       t,
                       [&] {
                         return phipack::signed_distance(a, Placement<double>{Vec3<double>::Zero(), R}, b,
                                                         Placement<double>{at, R});
                       },
                       truth, size, slack_of(4 * size));
                 }});
  // Coaxial cylinders end to end: the truth is the gap between the caps.
  out.push_back({"coaxial cylinders, cap on cap", [](std::mt19937_64& rng, Tally& t) {
                   const phipack::Cylinder<double> a(uniform(rng, 0.1, 0.5), uniform(rng, 0.5, 2)),
                       b(uniform(rng, 0.1, 0.5), uniform(rng, 0.5, 2));
                   const Mat3<double> R = random_rotation(rng);
                   const double size = a.bounding_radius() + b.bounding_radius();
                   const double gap = separation(rng) * size;
                   const Vec3<double> at = R.col(2) * ((a.length() + b.length()) / 2 + gap);
                   const double truth = double((long double)(R.transpose() * at)[2] - (long double)a.length() / 2 -
                                               (long double)b.length() / 2);
                   record(
                       t,
                       [&] {
                         return phipack::signed_distance(a, Placement<double>{Vec3<double>::Zero(), R}, b,
                                                         Placement<double>{at, R});
                       },
                       truth, size, slack_of(4 * size));
                 }});
  // A sphere against a cylinder's side: the truth is the centre's distance to the axis less both radii.
  out.push_back({"sphere on a cylinder's side", [](std::mt19937_64& rng, Tally& t) {
                   const phipack::Cylinder<double> a(uniform(rng, 0.1, 0.5), uniform(rng, 0.5, 2));
                   const phipack::Sphere<double> b(uniform(rng, 0.05, 0.5));
                   const Mat3<double> R = random_rotation(rng);
                   const double size = a.bounding_radius() + b.bounding_radius();
                   const double phi = uniform(rng, 0, 6.283185307179586);
                   const double r = a.radius() + b.radius() + separation(rng) * size;
                   const Vec3<double> at =
                       R * Vec3<double>(r * std::cos(phi), r * std::sin(phi), uniform(rng, -0.3, 0.3) * a.length());
                   const Vec3<double> local = R.transpose() * at;
                   const double truth = double(std::hypot((long double)local[0], (long double)local[1]) -
                                               (long double)a.radius() - b.radius());
                   record(
                       t,
                       [&] {
                         return phipack::signed_distance(a, Placement<double>{Vec3<double>::Zero(), R}, b,
                                                         Placement<double>::translated(at));
                       },
                       truth, size, slack_of(4 * size));
                 }});
  return out;
}

}  // namespace stability
