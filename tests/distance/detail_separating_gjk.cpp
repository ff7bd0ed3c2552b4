// The yes/no search on its own (distance/detail/separating_gjk.hpp): boxes given as plain support
// functions, where the answer is known, and random polyhedron pairs against the long-double
// reference distance, where it must never contradict the reference and must rarely be unsure.
#include "support/reference.hpp"

#include <phipack/distance/detail/separating_gjk.hpp>
#include <phipack/phipack.hpp>

#include <catch2/catch.hpp>

using phipack::Vec3;
using phipack::detail::SeparationSearch;

namespace {

/// D = the box [lo, hi] (as A − B for a box A and the origin B).
auto box(const Vec3<double>& lo, const Vec3<double>& hi) {
  return [lo, hi](const Vec3<double>& d) {
    Vec3<double> w;
    for (int i = 0; i < 3; ++i) w[i] = d[i] > 0 ? hi[i] : lo[i];
    return phipack::detail::SupportPair<double>{w, w, Vec3<double>::Zero()};
  };
}

SeparationSearch search(const auto& support, const Vec3<double>& start, double above, double below, int iterations,
                        Vec3<double>& normal) {
  return phipack::detail::separating_direction(support, start, above, below, 1e-14, iterations, normal);
}

}  // namespace

TEST_CASE("separating search: boxes apart, around the origin, within the lower bound", "[distance][gjk]") {
  Vec3<double> n = Vec3<double>::Zero();
  // 0.3 beyond the origin along x, searched from a poor start: apart by more than 0.2.
  const auto beside = box({0.3, -1, -1}, {2, 1, 1});
  REQUIRE(search(beside, {1, 1, 1}, 0.2, 0.0, 32, n) == SeparationSearch::separated);
  CHECK(n.norm() == Approx(1));
  CHECK(-beside(n).w.dot(n) > 0.2);
  // The same box asked for more than its gap: the simplex closes in on 0.3 and cannot prove 0.5;
  // it comes within 0.35 of the origin, which is a point of D within the lower bound.
  CHECK(search(beside, {1, 1, 1}, 0.5, 0.35, 32, n) == SeparationSearch::enclosed);
  // Asked between the two (gap 0.3 ∈ (below, above]): neither proven, out of iterations or unsure.
  CHECK(search(beside, {1, 1, 1}, 0.5, 0.1, 32, n) == SeparationSearch::unsure);
  // Around the origin: a tetrahedron of its corners holds it.
  CHECK(search(box({-1, -0.5, -2}, {0.2, 1, 0.1}), {0.3, -0.2, 1}, 0.0, 0.0, 32, n) == SeparationSearch::enclosed);
  // No iterations: no answer.
  CHECK(search(beside, {1, 0, 0}, 0.2, 0.0, 0, n) == SeparationSearch::unsure);
}

TEST_CASE("separating search: random polyhedron pairs never contradict the reference distance", "[distance][gjk]") {
  std::mt19937_64 rng(5);
  const ref::Zoo zoo;
  const std::array<const phipack::ConvexPolyhedron<double>*, 2> shapes{&zoo.cube, &zoo.poly20};
  int answers[3] = {0, 0, 0};
  for (int i = 0; i < 2000; ++i) {
    const auto& a = *shapes[static_cast<std::size_t>(i) % 2];
    const auto& b = *shapes[static_cast<std::size_t>(i / 2) % 2];
    const auto pa = phipack::to_placement(ref::random_pose(rng, 0.8)),
               pb = phipack::to_placement(ref::random_pose(rng, 0.8));
    const double truth = static_cast<double>(ref::polyhedron_signed_distance(a, pa, b, pb));
    const Vec3<double> tb = pb.translation - pa.translation;
    const phipack::detail::MinkowskiDifference<phipack::ConvexPolyhedron<double>, phipack::ConvexPolyhedron<double>,
                                               double>
        support{{a}, pa.rotation, {b}, pb.rotation, tb};
    const double margin = i % 4 < 2 ? 0.0 : 0.05;
    Vec3<double> n = Vec3<double>::Zero();
    const auto answer = search(support, tb, margin + 1e-12, margin, 32, n);
    ++answers[static_cast<int>(answer)];
    CAPTURE(i, margin, truth);
    if (answer == SeparationSearch::separated) {
      CHECK(truth > margin);
      // The climbed support points it judged by are the scanned ones: the proof agrees.
      CHECK(phipack::detail::scanned_gap(a, pa.rotation, b, pb.rotation, tb, n) > margin);
    }
    if (answer == SeparationSearch::enclosed) CHECK(truth <= margin + 1e-12);
  }
  CHECK(answers[0] > 500);
  CHECK(answers[1] > 500);
  CHECK(answers[2] <= 20);  // near the bounds only: 1 % at most
}
