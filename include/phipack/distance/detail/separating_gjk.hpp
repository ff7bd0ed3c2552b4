// The yes/no form of GJK (Gilbert, Johnson and Keerthi 1988) that hard-particle Monte Carlo asks
// millions of times a second: is the origin farther than a bound from the Minkowski difference
// D = A − B, or within another? The simplex only has to keep the origin's side of its faces, so
// an iteration is a support point and a few cross products: no closest point by barycentric
// solve and no duality gap, which the distance GJK (gjk.hpp) needs for its bounds. It stops on
// the first direction whose gap exceeds the upper bound, once the simplex comes within the lower
// one, or once a tetrahedron of D's points holds the origin (the pair overlaps). Near either
// bound, or on a degenerate simplex, it says `unsure`, and the distance GJK decides.
//
// A direction that separates is a candidate only: the caller proves its gap by a scan of every
// vertex, with its round-off, as every other proof of the library does. The other answer needs
// no proof of its own: a point of D within the lower bound is one, and a Monte Carlo move that
// is refused is never one the certificate has to hold.
#pragma once

#include "phipack/distance/detail/minkowski.hpp"

#include <array>
#include <cmath>

namespace phipack::detail {

enum class SeparationSearch {
  separated,  ///< a unit direction whose gap (along the climbed support points) exceeds the upper bound
  enclosed,   ///< the origin is inside a tetrahedron of D's points, or within the lower bound of one
  unsure,     ///< a degenerate simplex, or out of iterations: near the boundary of the answer
};

/// The direction, from the simplex's feature nearest the origin, in which to look next; the
/// simplex `p` (newest point last, `size` points) is shrunk to that feature. Returns false when
/// the origin lies inside the tetrahedron. A zero direction means the origin is on the simplex.
template <class S>
bool next_direction(std::array<Vec3<S>, 4>& p, int& size, Vec3<S>& d) {
  const auto line = [&](const Vec3<S> b, const Vec3<S> a) {  // b older, a newest; copies, as p is rewritten
    const Vec3<S> ab = b - a, ao = -a;
    if (ab.dot(ao) > S(0)) {
      p[0] = b;
      p[1] = a;
      size = 2;
      d = ab.cross(ao).cross(ab);
    } else {
      p[0] = a;
      size = 1;
      d = ao;
    }
  };
  const auto triangle = [&](const Vec3<S> c, const Vec3<S> b, const Vec3<S> a) {
    const Vec3<S> ab = b - a, ac = c - a, ao = -a;
    const Vec3<S> abc = ab.cross(ac);
    if (abc.cross(ac).dot(ao) > S(0)) {
      if (ac.dot(ao) > S(0)) {
        p[0] = c;
        p[1] = a;
        size = 2;
        d = ac.cross(ao).cross(ac);
      } else {
        line(b, a);
      }
    } else if (ab.cross(abc).dot(ao) > S(0)) {
      line(b, a);
    } else if (abc.dot(ao) > S(0)) {
      p[0] = c;
      p[1] = b;
      p[2] = a;
      size = 3;
      d = abc;
    } else {  // below the face: keep the winding so that the normal faces the origin
      p[0] = b;
      p[1] = c;
      p[2] = a;
      size = 3;
      d = -abc;
    }
  };
  if (size == 1) {
    d = -p[0];
  } else if (size == 2) {
    line(p[0], p[1]);
  } else if (size == 3) {
    triangle(p[0], p[1], p[2]);
  } else {
    // The three faces through the newest point a: the origin lies on a's side of the fourth (the
    // old triangle), since a was sought along that triangle's normal.
    const Vec3<S> a = p[3], b = p[2], c = p[1], e = p[0], ao = -a;
    const Vec3<S> abc = (b - a).cross(c - a), ace = (c - a).cross(e - a), aeb = (e - a).cross(b - a);
    // Orient each face normal away from the fourth point.
    const auto outside = [&](const Vec3<S>& n, const Vec3<S>& other) {
      const S side = n.dot(other - a);
      return side < S(0) ? n.dot(ao) > S(0) : -n.dot(ao) > S(0);
    };
    if (outside(abc, e)) {
      triangle(c, b, a);
    } else if (outside(ace, b)) {
      triangle(e, c, a);
    } else if (outside(aeb, c)) {
      triangle(b, e, a);
    } else {
      return false;
    }
  }
  return true;
}

/// Whether D's gap along some direction exceeds `above` (separated), or D holds the origin or
/// comes within `below` of it (enclosed), searching from `start` (any vector but zero) for at
/// most `max_iterations` support points. `noise` is the round-off of one support point: an
/// origin within it of the simplex is `unsure`. On `separated`, `normal` is the unit direction.
template <class Support, class S>
SeparationSearch separating_direction(const Support& support, const Vec3<S>& start, S above, S below, S noise,
                                      int max_iterations, Vec3<S>& normal) {
  using std::abs;
  std::array<Vec3<S>, 4> p;
  int size = 0;
  Vec3<S> u = start.normalized();
  for (int it = 0; it < max_iterations; ++it) {
    const Vec3<S> w = support(u).w;
    if (-w.dot(u) > above) {
      normal = u;
      return SeparationSearch::separated;
    }
    // The simplex's regions are read on the assumption that the new point has passed the origin;
    // within `above` short of it (a gap between 0 and the bound) no conclusion of overlap is drawn.
    const bool passed = w.dot(u) >= S(0);
    p[std::size_t(size++)] = w;
    Vec3<S> d;
    if (!next_direction(p, size, d)) {
      // A flat tetrahedron holds no volume: its "inside" would be round-off.
      const S volume = (p[0] - p[3]).dot((p[1] - p[3]).cross(p[2] - p[3]));
      const S scale = (p[0] - p[3]).norm() * (p[1] - p[3]).norm() * (p[2] - p[3]).norm();
      return passed && abs(volume) > S(1e-9) * scale ? SeparationSearch::enclosed : SeparationSearch::unsure;
    }
    const S len = d.norm();
    if (!(len > S(0))) return SeparationSearch::unsure;
    u = d / len;
    // d is perpendicular to the kept feature, towards the origin: this is the origin's distance
    // from the feature, whose points are D's.
    const S distance = -u.dot(p[0]);
    if (passed && distance < below) return SeparationSearch::enclosed;
    if (!(distance > noise)) return SeparationSearch::unsure;
  }
  return SeparationSearch::unsure;
}

}  // namespace phipack::detail
