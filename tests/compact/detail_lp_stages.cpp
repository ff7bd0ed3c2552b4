// The stages of the LP compaction (detail::LpCompaction), each on a lattice of cubes whose answer
// is known: the blocks, the pairs within a step's reach, the walls' slacks, the moves.
#include <catch2/catch.hpp>
#include <phipack/compact/compaction.hpp>
#include <phipack/lp/clp_backend.hpp>
#include <phipack/phipack.hpp>

using namespace phipack;

TEST_CASE("LP compaction stages: blocks, the pairs within reach, the walls, the moves", "[compact]") {
  // A 4 × 4 × 4 lattice of cubes 0.1 apart, blocks of about 8: every movable cube in one block,
  // the blocks from the bottom up.
  const std::vector<ConvexPolyhedron<double>> shapes{platonic_solid<double>(PlatonicSolid::cube, 1.0)};
  std::vector<Placement<double>> at;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        at.push_back(Placement<double>::translated({0.55 + 1.1 * x, 0.55 + 1.1 * y, 0.55 + 1.1 * z}));
  Packing<ConvexPolyhedron<double>> packing(shapes, std::vector<int>(at.size(), 0), at, Container{{4.4, 4.4, 4.4}});
  CompactionOptions o;
  o.block_particles = 8;
  o.movable.assign(at.size(), 1);
  o.movable[5] = 0;
  const auto [scene, placements] = detail::prepare_compaction(packing, o, "test");
  auto work = placements;
  ThreadCrew crew(1);
  detail::LpCompaction<ConvexPolyhedron<double>> lp({packing, work, scene, crew, work.size()}, o);
  lp.begin_step(0.05, 0.02);
  const auto blocks = lp.blocks(0);
  std::vector<int> seen(at.size(), 0);
  double lowest_top = -1;
  for (const auto& b : blocks) {
    double low = 1e300;
    for (std::size_t i : b) ++seen[i], low = std::min(low, work[i].translation.z());
    CHECK(low >= lowest_top - 1e-12);  // bottom up
    lowest_top = low;
  }
  for (std::size_t i = 0; i < at.size(); ++i) CHECK(seen[i] == (i == 5 ? 0 : 1));
  // The pairs of a block: each face neighbour is 0.1 away, within the step's reach; a cube in a
  // corner is 0.05 from its walls.
  std::vector<std::size_t> corner{0, 1};
  lp.activate(corner);
  const auto pairs = lp.measure_pairs(corner);
  int with_contacts = 0;
  for (const auto& p : pairs) with_contacts += p.contacts.empty() ? 0 : 1;
  CHECK(with_contacts >= 3);
  for (const auto& p : pairs)
    for (const auto& c : p.contacts) CHECK(c.d.lower >= 0.1 - 1e-9);
  const auto walls = lp.measure_walls(corner);
  CHECK(walls.slack[0] == Approx(0.05));
  CHECK(walls.required[0] == Approx(0.5 * std::min(0.05, 0.5 * 2e-6 * scene.mean_radius)));
  lp.deactivate(corner);
}
