// The scale distribution function (scene/pressure.hpp): exact contact scales of simple pairs,
// refused input, and hard spheres under NPT Monte Carlo at a fixed pressure, whose density must
// follow Carnahan & Starling's equation of state and whose measured pressure the imposed one.
#include <phipack/compact/npt.hpp>
#include <phipack/phipack.hpp>
#include <phipack/scene/pressure.hpp>

#include "support/hard_spheres.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace {

using phipack::Placement;
using phipack::Vec3;

/// Two objects a distance apart along x in a periodic cube far wider than they are.
template <class Shape>
phipack::Packing<Shape> pair_at(const Shape& shape, double distance) {
  std::vector<Placement<double>> at{Placement<double>::translated({0, 0, 0}),
                                    Placement<double>::translated({distance, 0, 0})};
  return phipack::Packing<Shape>({shape}, {0, 0}, at, phipack::PeriodicCell(20 * Eigen::Matrix3d::Identity()));
}

}  // namespace

TEST_CASE("pressure: the contact scale of spheres and of cubes face to face is exact", "[pressure]") {
  // Spheres of radius 1, 2.5 apart, touch when scaled by 1 − x = 2 / 2.5.
  const auto spheres = phipack::scale_histogram(pair_at(phipack::Sphere<double>(1.0), 2.5), 0.4, 40);
  CHECK(spheres.objects == 2);
  CHECK(spheres.counts[std::size_t(0.2 / spheres.bin())] == 2);  // x = 0.2 exactly: the bin from 0.2 up
  CHECK(spheres.unresolved == 0);
  // Unit cubes 1.25 apart along x touch at (1 − x)·1.25 = 1, x = 0.2.
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  const auto cubes = pair_at(cube, 1.25);
  const auto histogram = phipack::scale_histogram(cubes, 0.4, 40);
  CHECK(histogram.counts[std::size_t(0.2 / histogram.bin())] +
            histogram.counts[std::size_t(0.2 / histogram.bin()) - 1] ==
        2);
  CHECK(histogram.unresolved == 0);
  // Beyond max_scale: not counted.
  CHECK(phipack::scale_histogram(cubes, 0.1, 10).counts == std::vector<long>(10, 0));
}

TEST_CASE("pressure: walls, shared owners, a bad range and unlike histograms are refused", "[pressure]") {
  const phipack::Sphere<double> ball(1.0);
  const phipack::Packing<phipack::Sphere<double>> walled({ball}, {0}, {Placement<double>::translated({5, 5, 5})},
                                                         phipack::Container{{10, 10, 10}});
  CHECK_THROWS_WITH(phipack::scale_histogram(walled), Catch::Contains("periodic cell"));
  const auto p = pair_at(ball, 3.0);
  CHECK_THROWS_AS(phipack::scale_histogram(p, 0.0), phipack::invalid_input);
  CHECK_THROWS_AS(phipack::scale_histogram(p, 1.0), phipack::invalid_input);
  CHECK_THROWS_AS(phipack::scale_histogram(p, 0.1, 2), phipack::invalid_input);
  const phipack::Packing<phipack::Sphere<double>> owned(
      {ball}, {0, 0}, {Placement<double>::translated({0, 0, 0}), Placement<double>::translated({2.5, 0, 0})},
      phipack::PeriodicCell(20 * Eigen::Matrix3d::Identity()), {7, 7});
  CHECK_THROWS_WITH(phipack::scale_histogram(owned), Catch::Contains("ShapeUnion"));
  auto h = phipack::scale_histogram(p, 0.1, 10);
  CHECK_THROWS_AS(h.add(phipack::scale_histogram(p, 0.1, 20)), phipack::invalid_input);
}

TEST_CASE("pressure: hard spheres at a fixed pressure follow Carnahan-Starling, and the SDF measures it",
          "[pressure][npt]") {
  // 216 spheres on a lattice at 0.21, quick-compressed to 0.40, then NPT at βP·v = 3 in runs of
  // 20 sweeps; the first 30 runs equilibrate, the next 80 are measured. Carnahan & Starling give
  // φ = 0.4095 at this pressure (finite-size effects at N = 216 are well under the tolerances).
  // The volume relaxes in about 10³ sweeps at this N (each compression is limited by the closest
  // pair), so the start is near the answer; the measured pressure is checked both against the
  // imposed one and against the equation of state at the density reached.
  const double pressure = 3;
  phipack::ScaleHistogram sdf;  // takes the bins of the first snapshot added
  const auto packing = ref::sample_hard_spheres(pressure, 216, 0.40, 30, 80, [&](const auto& snapshot) {
    sdf.add(phipack::scale_histogram(snapshot, 0.05, 50));
  });
  REQUIRE(phipack::certify(packing).holds());
  const double mean_density = sdf.density_sum / double(sdf.packings);
  CHECK(mean_density == Approx(ref::carnahan_starling_density(pressure)).margin(0.01));
  CHECK(sdf.unresolved == 0);
  CHECK(sdf.reduced_pressure() == Approx(pressure).epsilon(0.1));
  CHECK(sdf.reduced_pressure() == Approx(ref::carnahan_starling_pressure(mean_density)).epsilon(0.05));
}
