// The one trial-move loop of compact/: the move's draw, the cells of a colour, a cell's moves and
// a sweep over a container that says which moves it keeps.
#include <phipack/compact/detail/checkerboard_sweep.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

using namespace phipack;
using namespace phipack::detail;

TEST_CASE("checkerboard sweep: a move is a translation in the cube or a turn up to its size", "[compact][sweep]") {
  SplitMix64 rng(7);
  std::normal_distribution<double> gauss;
  int turns = 0;
  for (int k = 0; k < 4000; ++k) {
    const MoveDraw d = draw_move(rng, gauss, 0.3, 0.2, AxisDraw::x_first);
    if (d.kind == 0) {
      CHECK(d.step.cwiseAbs().maxCoeff() <= 0.3);
    } else {
      ++turns;
      CHECK(d.step.norm() < 0.2);
    }
  }
  CHECK(turns > 1800);
  CHECK(turns < 2200);
  // The two axis orders draw the same numbers into permuted components.
  SplitMix64 a(11), b(11);
  std::normal_distribution<double> ga, gb;
  for (int k = 0; k < 200; ++k) {
    const MoveDraw x = draw_move(a, ga, 0.3, 0.2, AxisDraw::x_first);
    const MoveDraw z = draw_move(b, gb, 0.3, 0.2, AxisDraw::z_first);
    REQUIRE(x.kind == z.kind);
    if (x.kind == 0) {
      CHECK(x.step == z.step);
    } else {
      // (to round-off: the norm sums the squares in the other order)
      CHECK((x.step - Vec3<double>(z.step[2], z.step[1], z.step[0])).norm() < 1e-15);
    }
  }
}

TEST_CASE("checkerboard sweep: the eight colours hold every occupied cell once, none beside another of its colour",
          "[compact][sweep]") {
  const std::array<long, 3> counts{4, 3, 2};
  std::vector<std::vector<int>> cells(24);
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (c % 5 != 0) cells[c].push_back(int(c));
  std::set<std::array<long, 3>> seen;
  std::vector<GridCell> out;
  for (int colour = 0; colour < 8; ++colour) {
    cells_of_colour(counts, cells, colour, out);
    for (const auto& c : out) {
      CHECK(cells[std::size_t((c[2] * counts[1] + c[1]) * counts[0] + c[0])].size() == 1);
      CHECK(seen.insert(c).second);
      for (const auto& d : out)
        if (c != d) CHECK(std::max({std::abs(c[0] - d[0]), std::abs(c[1] - d[1]), std::abs(c[2] - d[2])}) >= 2);
    }
  }
  CHECK(seen.size() == 19);  // 24 cells less the five empty ones (0, 5, 10, 15, 20)
}

namespace {

/// A container of particles on a line of 8 cells, two a cell, that keeps every translation and
/// no turn, and gives particle 3 three tries and keeps particle 5 still.
struct LineOfCells {
  using Random = SplitMix64;
  static constexpr AxisDraw axis_draw = AxisDraw::x_first;
  std::vector<std::vector<int>> cells;
  std::vector<Vec3<double>> at;
  std::vector<int> moved;  ///< per particle, the moves it kept
  LineOfCells() : at(16, Vec3<double>::Zero()), moved(16, 0) {
    for (int c = 0; c < 8; ++c) cells.push_back({2 * c, 2 * c + 1});
  }
  void colour_cells(int colour, std::vector<GridCell>& out) const { cells_of_colour({8, 1, 1}, cells, colour, out); }
  [[nodiscard]] std::size_t cell_index(const GridCell& c) const { return std::size_t(c[0]); }
  [[nodiscard]] const std::vector<int>& members(std::size_t c) const { return cells[c]; }
  [[nodiscard]] static bool movable(std::size_t i) { return i != 5; }
  [[nodiscard]] static int tries(std::size_t i) { return i == 3 ? 3 : 1; }
  [[nodiscard]] static std::size_t type(std::size_t i) { return i % 2; }
  [[nodiscard]] static double translation_size(std::size_t type) { return type == 0 ? 0.1 : 0.2; }
  [[nodiscard]] static double turn_size(std::size_t) { return 0.3; }
  long counted = 0;
  void count(const MoveCounters& c) {
    for (long t : c.tried) counted += t;
  }
  bool try_move(std::size_t i, const MoveDraw& d, Random&, SweepWork&) {
    if (d.kind != 0) return false;
    at[i] += d.step;
    ++moved[i];
    return true;
  }
};

}  // namespace

TEST_CASE("checkerboard sweep: every movable particle tried its tries, the moves kept counted, threads or not",
          "[compact][sweep]") {
  const auto sweep = [](int threads) {
    LineOfCells line;
    ThreadCrew crew(threads);
    std::vector<SweepWork> work;
    std::vector<GridCell> cells;
    const MoveTally moves = checkerboard_sweep(line, crew, 99, 2, work, cells);
    return std::make_pair(line, moves);
  };
  const auto [line, moves] = sweep(1);
  CHECK(moves.tried == 14 + 3);  // 15 movable, one of them tried three times
  CHECK(line.counted == moves.tried);
  CHECK(line.moved[5] == 0);
  long kept = 0;
  for (int m : line.moved) kept += m;
  CHECK(moves.kept == kept);
  CHECK(kept > 0);
  CHECK(kept < moves.tried);
  const auto [two, moves2] = sweep(2);
  CHECK(two.at == line.at);  // each cell from its own stream: the threads do not matter
  CHECK(moves2.kept == moves.kept);
}
