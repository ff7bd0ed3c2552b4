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
#include <cstdio>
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
  long converged_too_wide = 0;  ///< `converged` with upper − lower above the tolerance it reports
  long not_a_number = 0;        ///< value, lower or upper NaN
  double largest_error = 0;     ///< |value − truth| / size
  double widest_uncertain = 0;  ///< the largest |truth| / size whose status was `uncertain`
  double slowest_us = 0;        ///< the slowest single call, µs
  std::string first_violation;  ///< truth, value, bounds and status of the first bound violated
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
  t.converged_too_wide += d.status == phipack::DistanceStatus::converged && !(d.upper - d.lower <= d.tolerance);
  t.not_a_number += std::isnan(double(d.value)) || std::isnan(double(d.lower)) || std::isnan(double(d.upper));
  if (truth != 0 && (double(d.value) > 0) != (truth > 0)) {
    ++t.wrong_sign;
    if (!uncertain) ++t.wrong_sign_not_uncertain;
  }
  if (!(double(d.lower) <= truth + slack && truth - slack <= double(d.upper))) {
    if (t.bounds_violated++ == 0) {
      char text[200];
      std::snprintf(text, sizeof text, "truth %.17g, value %.17g, lower %.17g, upper %.17g, status %d, pair %ld", truth,
                    double(d.value), double(d.lower), double(d.upper), int(d.status), t.pairs);
      t.first_violation = text;
    }
  }
  t.largest_error = std::max(t.largest_error, std::abs(double(d.value) - truth) / size);
}

/// The slack of a truth given by construction: the placements' round-off (a few ulps of the
/// coordinates involved).
inline double slack_of(double extent) { return 8 * std::numeric_limits<double>::epsilon() * extent; }

/// An offset of 10^U[0, 8] in a random direction: shapes far from the origin.
inline Vec3<double> far_offset(std::mt19937_64& rng) {
  return random_rotation(rng).col(0) * std::pow(10.0, uniform(rng, 0, 8));
}

/// Support value h(d) of a right cylinder (radius r, length l along the local z) placed with
/// rotation R, in long double: l/2 |d·axis| + r |d − (d·axis) axis|.
inline ref::L cylinder_support(double r, double l, const Mat3<double>& R, const ref::V& d) {
  const ref::V axis = R.cast<ref::L>().col(2);
  const ref::L along = d.dot(axis);
  return ref::L(l) / 2 * std::abs(along) + ref::L(r) * (d - along * axis).norm();
}

/// One family: draws `n` pairs into `t`. Names follow the contacts they build.
struct Family {
  std::string name;
  std::function<void(std::mt19937_64&, Tally&)> draw_one;
};

inline std::vector<Family> families() {
  std::vector<Family> out;
  // Cubes face to face, turned together: the truth is the separation along the common face normal
  // (the cross product of the other two columns, in long double from the stored entries, so that
  // a rotation rounded to float keeps an exact truth), optionally far from the origin.
  const auto cubes = [](const char* name, auto scalar, bool far) {
    using T = decltype(scalar);
    return Family{name, [far](std::mt19937_64& rng, Tally& t) {
                    static const auto cube = phipack::platonic_solid<T>(phipack::PlatonicSolid::cube, T(1));
                    const Mat3<T> R = random_rotation(rng).cast<T>();
                    const double s = separation(rng);
                    const Vec3<double> offset = far ? far_offset(rng) : Vec3<double>::Zero();
                    const phipack::Placement<T> pa{offset.template cast<T>(), R};
                    const phipack::Placement<T> pb{
                        Vec3<double>(offset + R.col(0).template cast<double>() * (1 + s)).template cast<T>(), R};
                    const auto RL = R.template cast<ref::L>();
                    const ref::V n = RL.col(1).cross(RL.col(2)).normalized();
                    const ref::V between =
                        pb.translation.template cast<ref::L>() - pa.translation.template cast<ref::L>();
                    const double truth = double(n.dot(between - RL.col(0)));
                    const double slack = 8 * double(std::numeric_limits<T>::epsilon()) * 2;
                    record(
                        t, [&] { return phipack::signed_distance(cube, pa, cube, pb); }, truth, 1.73, slack);
                  }};
  };
  out.push_back(cubes("cubes, face on face", 0.0, false));
  out.push_back(cubes("cubes, face on face, offsets to 1e8", 0.0, true));
  out.push_back(cubes("cubes, face on face, float", 0.0f, false));
  // Random hulls (8–30 points) moved to a separation along the library's own normal; the truth
  // is the long-double brute force of the moved pair (for float, of the same hulls and placements
  // in double, which hold the float values exactly).
  const auto hulls = [](double aspect, const char* name, auto scalar, bool far) {
    using T = decltype(scalar);
    return Family{
        name, [aspect, far](std::mt19937_64& rng, Tally& t) {
          const auto make = [&] {
            phipack::RandomPolyhedronOptions<double> o;
            o.points = 8 + int(rng() % 23);
            o.aspect = {1.0, aspect, aspect};
            return phipack::random_convex_polyhedron<double>(rng, o);
          };
          const auto a = make(), b = make();
          const Vec3<double> offset = far ? far_offset(rng) : Vec3<double>::Zero();
          Placement<double> pa{offset, random_rotation(rng)};
          Placement<double> pb{
              offset + Vec3<double>(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)).normalized() *
                           (a.bounding_radius() + b.bounding_radius()),
              random_rotation(rng)};
          const double size = a.bounding_radius() + b.bounding_radius();
          const auto d0 = phipack::signed_distance(a, pa, b, pb);
          pb.translation += (separation(rng) * size - d0.value) * d0.normal;
          // The reference works in A's frame (the difference of the translations is
          // exact), since long double holds no more than 1e-11 of a vertex at 1e8.
          const Placement<double> ca{Vec3<double>::Zero(), pa.rotation},
              cb{Vec3<double>(pb.translation - pa.translation), pb.rotation};
          if constexpr (std::is_same_v<T, double>) {
            const double truth = double(ref::polyhedron_signed_distance(a, ca, b, cb));
            record(
                t, [&] { return phipack::signed_distance(a, pa, b, pb); }, truth, size, slack_of(4 * size));
          } else {
            const auto to_float = [](const phipack::ConvexPolyhedron<double>& p) {
              std::vector<Vec3<T>> v;
              for (const auto& x : p.vertices()) v.push_back(x.cast<T>());
              return phipack::ConvexPolyhedron<T>::from_points(v);
            };
            const auto back = [](const phipack::ConvexPolyhedron<T>& p) {
              std::vector<Vec3<double>> v;
              for (const auto& x : p.vertices()) v.push_back(x.template cast<double>());
              return phipack::ConvexPolyhedron<double>::from_points(v);
            };
            const auto fa = to_float(a), fb = to_float(b);
            const phipack::Placement<T> qa{pa.translation.cast<T>(), pa.rotation.cast<T>()},
                qb{pb.translation.cast<T>(), pb.rotation.cast<T>()};
            const auto exact = [](const phipack::Placement<T>& q) {
              return Placement<double>{q.translation.template cast<double>(), q.rotation.template cast<double>()};
            };
            const double truth = double(ref::polyhedron_signed_distance(back(fa), exact(qa), back(fb), exact(qb)));
            record(
                t, [&] { return phipack::signed_distance(fa, qa, fb, qb); }, truth, size, slack_of(4 * size));
          }
        }};
  };
  // Needles and plates of aspect 1e6 (boxes 1 × 1e-6 × 1e-6 and 1 × 1 × 1e-6, and hulls of 20
  // points on an ellipsoid 1 × 1e-6 × 1e-6) against each other and against unit cubes, turned at
  // random, moved to a separation along the library's own normal; the truth is the long-double
  // brute force of the moved pair, in A's frame.
  const auto thin = [](const char* name, bool hull_needles) {
    return Family{name, [hull_needles](std::mt19937_64& rng, Tally& t) {
                    const auto box = [](double x, double y, double z) {
                      std::vector<Vec3<double>> p;
                      for (int i = 0; i < 8; ++i)
                        p.emplace_back(i & 1 ? x / 2 : -x / 2, i & 2 ? y / 2 : -y / 2, i & 4 ? z / 2 : -z / 2);
                      return phipack::ConvexPolyhedron<double>::from_points(p);
                    };
                    static const auto needle_box = box(1, 1e-6, 1e-6), plate = box(1, 1, 1e-6), cube = box(1, 1, 1);
                    const auto needle = [&] {
                      if (!hull_needles) return needle_box;
                      phipack::RandomPolyhedronOptions<double> o;
                      o.points = 20;
                      o.aspect = {1.0, 1e-6, 1e-6};
                      return phipack::random_convex_polyhedron<double>(rng, o);
                    };
                    const auto a = needle();
                    const int partner = int(rng() % 3);
                    const auto b = partner == 0 ? needle() : partner == 1 ? plate : cube;
                    const double size = a.bounding_radius() + b.bounding_radius();
                    Placement<double> pa{Vec3<double>::Zero(), random_rotation(rng)};
                    Placement<double> pb{
                        Vec3<double>(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)).normalized() * size,
                        random_rotation(rng)};
                    const auto d0 = phipack::signed_distance(a, pa, b, pb);
                    pb.translation += (separation(rng) * size - d0.value) * d0.normal;
                    const double truth = double(ref::polyhedron_signed_distance(a, pa, b, pb));
                    // The long-double brute force itself loses about ε_L × aspect on triangles 1e6
                    // thin: two needle–needle pairs in 1e6 came out 2.2e-14 and 2.5e-14 off (the
                    // same pairs in __float128 lie inside the library's bounds).
                    const double reference_error = 1e6 * double(std::numeric_limits<ref::L>::epsilon()) * size;
                    record(
                        t, [&] { return phipack::signed_distance(a, pa, b, pb); }, truth, size,
                        slack_of(4 * size) + reference_error);
                  }};
  };
  out.push_back(thin("needle and plate boxes, aspect 1e6, with cubes", false));
  out.push_back(thin("needle hulls of 20 points, aspect 1e6, with plates and cubes", true));
  // Parallel cylinder needles and discs of aspect 10^U[4, 6], identical and turned together, side
  // by side or cap on cap, off axis by up to 0.4 of the other extent. Their difference is a
  // cylinder of radius 2r and length 2l about the offset, so the truth is closed-form: apart, the
  // distance to that cylinder; overlapping, minus the lesser of the lateral and axial depths.
  out.push_back({"parallel cylinder needles and discs, aspect 1e4-1e6", [](std::mt19937_64& rng, Tally& t) {
                   const double aspect = std::pow(10.0, uniform(rng, 4, 6));
                   const bool disc = rng() % 2 == 0;
                   const phipack::Cylinder<double> c = disc ? phipack::Cylinder<double>(1.0, 2.0 / aspect)
                                                            : phipack::Cylinder<double>(1.0 / aspect, 2.0);
                   const Mat3<double> R = random_rotation(rng);
                   const double size = 2 * c.bounding_radius();
                   const double R2 = 2 * c.radius(), L2 = c.length();  // the difference's radius and half length
                   const bool side = rng() % 2 == 0;
                   const double s = separation(rng) * size;
                   const double lateral = side ? R2 + s : uniform(rng, -0.4, 0.4) * R2;
                   const double axial = side ? uniform(rng, -0.4, 0.4) * L2 : L2 + s;
                   const Vec3<double> at = R * Vec3<double>(lateral, 0, axial);
                   const ref::V local = R.cast<ref::L>().transpose() * ref::to_l(at);
                   const ref::L out_r = std::hypot(local[0], local[1]) - ref::L(R2),
                                out_a = std::abs(local[2]) - ref::L(L2);
                   // (Overlapping or beside one face, the larger of the two is the answer.)
                   const ref::L truth = out_r > 0 && out_a > 0 ? std::hypot(out_r, out_a) : std::max(out_r, out_a);
                   record(
                       t,
                       [&] {
                         return phipack::signed_distance(c, Placement<double>{Vec3<double>::Zero(), R}, c,
                                                         Placement<double>{at, R});
                       },
                       double(truth), size, slack_of(4 * size));
                 }});
  out.push_back(hulls(0.7, "hulls of 8-30 points", 0.0, false));
  out.push_back(hulls(0.7, "hulls of 8-30 points, offsets to 1e8", 0.0, true));
  out.push_back(hulls(0.7, "hulls of 8-30 points, float", 0.0f, false));
  out.push_back(hulls(1e-4, "needles, aspect 1e4", 0.0, false));
  out.push_back(hulls(1e-6, "needles, aspect 1e6", 0.0, false));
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
  // A cylinder's rim on another's side: B upright, A's axis tilted by θ in B's xz-plane, placed so
  // that A's extreme point towards −x (a rim point) is at (r_B + s, 0, z) in B's frame. The
  // contact normal is x: when apart the distance is s; when overlapping the depth is |s| too,
  // since a ball of radius |s| fits inside B's side there. The truth is the gap along that normal
  // evaluated in long double from the stored placements.
  out.push_back(
      {"cylinder rim on a cylinder's side", [](std::mt19937_64& rng, Tally& t) {
         const phipack::Cylinder<double> a(uniform(rng, 0.1, 0.5), uniform(rng, 0.5, 2)),
             b(uniform(rng, 0.1, 0.5), uniform(rng, 0.5, 2));
         const double size = a.bounding_radius() + b.bounding_radius();
         const double theta = uniform(rng, 0.2, 1.37), spin = uniform(rng, 0, 6.283185307179586);
         const Vec3<double> u(std::sin(theta), 0, std::cos(theta));
         const Vec3<double> rim = -a.length() / 2 * u + a.radius() * Vec3<double>(-std::cos(theta), 0, std::sin(theta));
         const Vec3<double> contact(b.radius() + separation(rng) * size, 0, uniform(rng, -0.3, 0.3) * b.length());
         const Mat3<double> R = random_rotation(rng);
         const Mat3<double> tilt =
             (Eigen::AngleAxisd(theta, Vec3<double>::UnitY()) * Eigen::AngleAxisd(spin, Vec3<double>::UnitZ()))
                 .toRotationMatrix();
         const Placement<double> pa{R * (contact - rim), R * tilt}, pb{Vec3<double>::Zero(), R};
         const ref::V n = -(R.cast<ref::L>().col(0));  // from A towards B
         const double truth = double(-cylinder_support(a.radius(), a.length(), pa.rotation, n) -
                                     cylinder_support(b.radius(), b.length(), pb.rotation, ref::V(-n)) +
                                     n.dot(ref::to_l(pb.translation) - ref::to_l(pa.translation)));
         record(
             t, [&] { return phipack::signed_distance(a, pa, b, pb); }, truth, size, slack_of(4 * size));
       }});
  // Oblique cylinders stacked cap on cap (the bases are parallel discs), laterally offset by less
  // than the smaller radius, turned together: the truth is the gap between the planes of the caps.
  out.push_back({"oblique cylinders, cap on cap", [](std::mt19937_64& rng, Tally& t) {
                   const auto make = [&] {
                     return phipack::ObliqueCylinder<double>::inclined(uniform(rng, 0.1, 0.5), uniform(rng, 0.5, 2),
                                                                       uniform(rng, 0, 1.2));
                   };
                   const auto a = make(), b = make();
                   const double size = a.bounding_radius() + b.bounding_radius();
                   const double gap = separation(rng) * size;
                   const double r = std::min(a.radius(), b.radius());
                   const Vec3<double> lateral(uniform(rng, -0.5, 0.5) * r, uniform(rng, -0.5, 0.5) * r, 0);
                   const Vec3<double> centre = a.top_center() + lateral + Vec3<double>(0, 0, gap) + b.top_center();
                   const Mat3<double> R = random_rotation(rng);
                   const Placement<double> pa{Vec3<double>::Zero(), R}, pb{R * centre, R};
                   const ref::V between = R.cast<ref::L>().transpose() * ref::to_l(pb.translation);
                   const double truth = double(between[2] - ref::L(a.top_center()[2]) - ref::L(b.top_center()[2]));
                   record(
                       t, [&] { return phipack::signed_distance(a, pa, b, pb); }, truth, size, slack_of(4 * size));
                 }});
  // A sphere against a polyhedron's face, edge or vertex: the centre at r + s from a point of the
  // feature along a direction of its normal cone, so that the truth is s.
  out.push_back({"sphere on a polyhedron's face, edge, vertex", [](std::mt19937_64& rng, Tally& t) {
                   static const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
                   const phipack::Sphere<double> b(uniform(rng, 0.05, 0.5));
                   const double size = cube.bounding_radius() + b.radius();
                   const int feature = int(rng() % 3);
                   Vec3<double> at, normal;
                   if (feature == 0) {  // the face z = 0.5
                     at = Vec3<double>(uniform(rng, -0.4, 0.4), uniform(rng, -0.4, 0.4), 0.5);
                     normal = Vec3<double>::UnitZ();
                   } else if (feature == 1) {  // the edge y = z = 0.5
                     at = Vec3<double>(uniform(rng, -0.4, 0.4), 0.5, 0.5);
                     const double phi = uniform(rng, 0.1, 1.47);
                     normal = Vec3<double>(0, std::cos(phi), std::sin(phi));
                   } else {  // the vertex (0.5, 0.5, 0.5)
                     at = Vec3<double>::Constant(0.5);
                     normal =
                         Vec3<double>(uniform(rng, 0.1, 1), uniform(rng, 0.1, 1), uniform(rng, 0.1, 1)).normalized();
                   }
                   const double s = separation(rng) * size;
                   const Mat3<double> R = random_rotation(rng);
                   const Placement<double> pa{Vec3<double>::Zero(), R};
                   const Placement<double> pb = Placement<double>::translated(R * (at + (b.radius() + s) * normal));
                   // The centre's distance to the cube, in long double in the cube's frame.
                   const ref::V local = R.cast<ref::L>().transpose() * ref::to_l(pb.translation);
                   ref::V outside = ref::V::Zero();
                   for (int i = 0; i < 3; ++i) outside[i] = std::max<ref::L>(std::abs(local[i]) - 0.5L, 0);
                   const double truth = double(outside.norm() - ref::L(b.radius()));
                   record(
                       t, [&] { return phipack::signed_distance(cube, pa, b, pb); }, truth, size, slack_of(4 * size));
                 }});
  return out;
}

}  // namespace stability
