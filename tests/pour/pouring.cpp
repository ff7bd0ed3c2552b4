// The pour (phipack::pour, Duriagina et al. 2023) on small containers: certified,
// reproducible, resumable, and refusing bad input.
#include <phipack/pour.hpp>

#include <catch2/catch.hpp>

namespace {

namespace pour = phipack::pour;

pour::Options small_scene() {
  pour::Options o;
  o.classes = pour::duriagina2023_fraction(3);
  o.container = {500, 500, 400};
  o.trials = 5;
  o.seed = 7;
  o.compact = pour::Compaction::none;  // the pour alone; the compaction tests ask for theirs
  return o;
}

pour::Pouring poured(const pour::Options& o) {
  pour::Pouring p(o);
  p.run();
  return p;
}

double filling(const pour::Pouring& p) {
  double v = 0;
  for (int i : p.inside()) v += p.shapes()[std::size_t(p.particles()[std::size_t(i)].shape)].volume();
  return v * std::pow(p.unit(), 3) / p.options().container.prod();
}

}  // namespace

TEST_CASE("pouring: every pair and every wall is certified by brute force", "[pour]") {
  // The defaults (no screening: a neighbour outside the move's reach joins D's NLP only on
  // contact; far neighbours by their gap along the last normal), and a quarter of the turning
  // reach screened in at once with GJK for every row.
  auto o = small_scene();
  const auto [screen, far] =
      GENERATE(table<double, double>({{0.0, 0.05}, {0.25, std::numeric_limits<double>::infinity()}}));
  o.screen = screen;
  o.far_gap = far;
  INFO("screen " << screen << ", far gap " << far);
  pour::Pouring p(o);
  p.run();
  const auto& all = p.particles();
  REQUIRE(all.size() > 20);
  const double L = p.options().container[0] / p.unit(), W = p.options().container[1] / p.unit(),
               H = p.options().container[2] / p.unit();
  double worst = std::numeric_limits<double>::infinity(), worst_wall = worst;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& a = all[i];
    const auto& sa = p.shapes()[std::size_t(a.shape)];
    const auto pa = phipack::to_placement(a.pose);
    // Under the lid every particle is proven inside l × w × h, with no tolerance.
    const auto slack = phipack::proven_face_slacks(sa, pa, phipack::Vec3<double>(L, W, H));
    worst_wall = std::min(worst_wall, *std::min_element(slack.begin(), slack.end()));
    for (std::size_t j = i + 1; j < all.size(); ++j) {  // all pairs, not the grid's
      const auto& b = all[j];
      const auto d = phipack::signed_distance(sa, pa, p.shapes()[std::size_t(b.shape)], phipack::to_placement(b.pose));
      worst = std::min(worst, d.lower);
    }
  }
  // Every pair is proven apart: the least proven lower bound is at least half D's margin.
  CHECK(worst >= 0.5 * o.margin);
  CHECK(worst_wall >= 0);
  // Levelling (the default) ran, and after it every particle is wholly inside l × w × h.
  REQUIRE(p.levelling());
  CHECK(p.inside().size() == all.size());
}

TEST_CASE("pouring: algorithm D packs denser than the drop alone", "[pour]") {
  auto o = small_scene();
  pour::Pouring with_d(o);
  with_d.run();
  o.solver = pour::Solver::none;
  pour::Pouring drop_only(o);
  drop_only.run();
  INFO("with D " << filling(with_d) << ", drop only " << filling(drop_only));
  CHECK(filling(with_d) > filling(drop_only) + 0.05);
  CHECK(with_d.stats().d_improved > 0);
}

TEST_CASE("pouring: levelling adds particles under the lid to what step 10 keeps", "[pour]") {
  auto o = small_scene();
  pour::Pouring level(o);
  level.run();
  o.finish = pour::Finish::cut;
  pour::Pouring cut(o);
  cut.run();
  // The pour before the lid is the same random stream, so levelling can only add.
  INFO("level " << filling(level) << ", cut " << filling(cut));
  CHECK(level.stats().cut == long(cut.particles().size() - cut.inside().size()));
  CHECK(level.stats().levelled > 0);
  CHECK(filling(level) > filling(cut));
  CHECK_FALSE(cut.levelling());
}

namespace {

/// Particles whose gap to the nearest side wall is below `gap` (normalised units).
int touching_side_walls(const pour::Pouring& p, double gap) {
  const double L = p.options().container[0] / p.unit(), W = p.options().container[1] / p.unit();
  int count = 0;
  for (const auto& a : p.particles()) {
    const auto at = phipack::to_placement(a.pose);
    const auto& s = p.shapes()[std::size_t(a.shape)];
    const double slack = std::min({-phipack::support_value(s, at, phipack::Vec3<double>(-1, 0, 0)),
                                   L - phipack::support_value(s, at, phipack::Vec3<double>(1, 0, 0)),
                                   -phipack::support_value(s, at, phipack::Vec3<double>(0, -1, 0)),
                                   W - phipack::support_value(s, at, phipack::Vec3<double>(0, 1, 0))});
    if (slack < gap) ++count;
  }
  return count;
}

}  // namespace

TEST_CASE("pouring: the wall pull settles particles against the side walls", "[pour]") {
  auto o = small_scene();
  o.container = {900, 900, 300};  // wide and low: many particles at the side walls
  // Two seeds pooled: one pour this small holds only about 50 particles at the side walls.
  long a = 0, b = 0, free_count = 0, pulled_count = 0;
  for (const std::uint64_t seed : {7, 8}) {
    o.seed = seed;
    o.wall_pull = 0;
    const auto free = poured(o);
    o.wall_pull = 0.3;
    const auto pulled = poured(o);
    a += touching_side_walls(free, 1e-6);
    b += touching_side_walls(pulled, 1e-6);
    free_count += long(free.particles().size());
    pulled_count += long(pulled.particles().size());
  }
  INFO("touching a side wall: " << a << " of " << free_count << " without the pull, " << b << " of " << pulled_count
                                << " with it");
  CHECK(double(b) / double(pulled_count) > 1.2 * double(a) / double(free_count));
}

TEST_CASE("pouring: the result does not depend on the number of threads", "[pour]") {
  auto o = small_scene();
  o.max_particles = 40;
  o.starts = 3;
  o.shake_threads = 1;
  const auto one = poured(o);
  o.shake_threads = 3;
  const auto three = poured(o);
  REQUIRE(one.particles().size() == three.particles().size());
  for (std::size_t i = 0; i < one.particles().size(); ++i) {
    CHECK(one.particles()[i].pose.translation == three.particles()[i].pose.translation);
    CHECK(one.particles()[i].pose.euler == three.particles()[i].pose.euler);
  }
}

TEST_CASE("pouring: a run is reproducible and resumes bit for bit", "[pour]") {
  pour::Pouring whole(small_scene());
  whole.run();

  // Resume once during the pour and once under the lid.
  for (const bool under_lid : {false, true}) {
    pour::Pouring first(small_scene());
    for (int k = 0; k < 25; ++k) first.step();
    while (under_lid && !first.levelling()) first.step();
    for (int k = 0; under_lid && k < 10; ++k) first.step();
    REQUIRE_FALSE(first.done());
    const std::string state = pour::save_checkpoint(first);
    pour::Pouring resumed(small_scene());  // a fresh process, as after a kill
    pour::load_checkpoint(resumed, state);
    resumed.run();

    INFO("resumed under the lid: " << under_lid);
    REQUIRE(resumed.particles().size() == whole.particles().size());
    for (std::size_t i = 0; i < whole.particles().size(); ++i) {
      CHECK(resumed.particles()[i].shape == whole.particles()[i].shape);
      CHECK(resumed.particles()[i].pose.translation == whole.particles()[i].pose.translation);
      CHECK(resumed.particles()[i].pose.euler == whole.particles()[i].pose.euler);
    }
    CHECK(resumed.stats().levelled == whole.stats().levelled);
    CHECK_THROWS(pour::load_checkpoint(resumed, "not a checkpoint"));
  }
}

TEST_CASE("pouring: bad input gets a clear error", "[pour]") {
  auto o = small_scene();
  o.classes = {{100, 0.5}, {150, 0.4}};
  CHECK_THROWS_WITH(pour::Pouring(o), Catch::Contains("sum to"));
  o = small_scene();
  o.container = {150, 500, 500};
  CHECK_THROWS_WITH(pour::Pouring(o), Catch::Contains("smaller than a particle"));
  o = small_scene();
  o.container[2] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS(pour::Pouring(o));
  // Options are typed; their names are read from the command line and files by one table.
  CHECK_THROWS_WITH(pour::enum_value<pour::Solver>("magic", "solver"), Catch::Contains("unknown solver 'magic'"));
  CHECK(pour::enum_value<pour::Finish>("cut", "finish") == pour::Finish::cut);
  o = small_scene();
  o.screen = 1.5;
  CHECK_THROWS_WITH(pour::Pouring(o), Catch::Contains("screen"));
  o = small_scene();
  o.rounds = -1;
  CHECK_THROWS_WITH(pour::Pouring(o), Catch::Contains("rounds must be in [0, 100]"));
  o = small_scene();
  o.trials = 0;
  CHECK_THROWS(pour::Pouring(o));
  o = small_scene();
  o.starts = 0;
  CHECK_THROWS_WITH(pour::Pouring(o), Catch::Contains("starts"));
  o = small_scene();
  o.wall_pull = 1;
  CHECK_THROWS_WITH(pour::Pouring(o), Catch::Contains("wall_pull must be in [0, 1)"));
  o = small_scene();
  o.far_gap = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(pour::Pouring(o), Catch::Contains("far_gap"));
  CHECK_THROWS(pour::duriagina2023_fraction(4));
}

TEST_CASE("pouring: the options' one table maps to JSON and back", "[pour]") {
  pour::Options o = small_scene();
  o.solver = pour::Solver::none;
  o.drop = pour::DropRule::lowest;
  o.wall_pull = 0.125;
  o.max_particles = 17;
  const auto j = pour::options_json(o);
  CHECK(j.at("solver") == "none");
  CHECK(j.at("drop") == "lowest");
  CHECK(j.at("shake_threads") == o.shake_threads);
  CHECK_FALSE(pour::options_json(o, true).contains("shake_threads"));  // it does not change the packing
  pour::Options back;
  pour::read_options(j, back);
  CHECK(pour::options_json(back) == j);
  CHECK(back.wall_pull == 0.125);
  CHECK(back.max_particles == 17);
  // The fingerprint a checkpoint must match changes with anything that changes the packing, and
  // with nothing else.
  auto other = o;
  other.shake_threads = 1;
  CHECK(pour::fingerprint(other) == pour::fingerprint(o));
  other.seed = 8;
  CHECK(pour::fingerprint(other) != pour::fingerprint(o));
}

TEST_CASE("pouring: pour() is the whole algorithm in one call, certified", "[pour]") {
  auto o = small_scene();
  o.container = {400, 400, 300};
  const pour::PourResult r = pour::pour(o);
  REQUIRE(r.kept.size() > 10);
  CHECK(r.certified());
  CHECK(r.certificate.pairs > 0);
  CHECK(r.filling_factor > 0.3);
  CHECK(r.filling_factor < 0.75);
  CHECK(r.packing.size() == r.kept.size());
  CHECK(phipack::certify(r.packing).holds());  // the packing is the certified one
  CHECK(r.mean_contacts() > 1);
}

TEST_CASE("pouring: after the first compaction round a window moves only the top", "[pour]") {
  auto o = small_scene();
  o.compact = pour::Compaction::mc;
  o.compact_rounds = 2;
  o.monte_carlo.sweeps = 100;
  o.monte_carlo.temperature = 0.05;
  o.monte_carlo.final_temperature = 0.002;
  o.compact_window = 1.5;
  pour::Pouring p(o);
  std::vector<pour::Particle> before;  // the pile as the second round found it
  p.on_compaction_step = [&](const pour::CompactionStepInfo& c) {
    if (c.round == 2 && before.empty()) before = p.particles();
  };
  p.run();
  REQUIRE(p.stats().compact_rounds == 2);
  REQUIRE(!before.empty());
  const double lowest = p.room().H - o.compact_window;
  int below = 0, moved_below = 0, above = 0, moved_above = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    const bool moved = p.particles()[i].pose.translation != before[i].pose.translation ||
                       p.particles()[i].pose.euler != before[i].pose.euler;
    if (before[i].pose.translation[2] > lowest) {
      ++above;
      moved_above += moved;
    } else {
      ++below;
      moved_below += moved;
    }
  }
  INFO("below " << below << " (moved " << moved_below << "), above " << above << " (moved " << moved_above << ")");
  CHECK(below > 10);
  CHECK(moved_below == 0);
  CHECK(above > 5);
  // The window is free to move, not bound to: particles caged by their neighbours keep their
  // place through every trial (about half of them here, depending on the compiler's rounding).
  CHECK(moved_above > above / 4);
  CHECK(pour::summarise(p, false).certified());
}

#if PHIPACK_WITH_CLP
TEST_CASE("pouring: compaction rounds lower the pile, refill it, stay certified and resume bit for bit", "[pour]") {
  auto o = small_scene();
  o.compact = pour::Compaction::lp;
  o.compact_rounds = 2;
  o.lp_compaction.max_steps = 6;
  pour::Pouring whole(o);
  whole.run();
  CHECK(whole.stats().compact_rounds == 2);
  CHECK(whole.stats().compact_drop > 0);
  // The stages: the pour to the first lid, then each round and the levelling after it.
  const auto& g = whole.stages();
  REQUIRE(g.size() == 5);
  CHECK(g[0].what == "pour");
  CHECK(g[1].what == "lp");
  CHECK(g[2].what == "level");
  CHECK(g[4].what == "level");
  for (std::size_t k = 1; k < g.size(); ++k) {
    CHECK(g[k].filling_factor >= g[k - 1].filling_factor);  // a round moves, levelling only adds
    CHECK(g[k].seconds >= g[k - 1].seconds);
  }
  CHECK(g[1].particles == g[0].particles);
  CHECK(g.back().filling_factor == Approx(filling(whole)).epsilon(1e-12));
  const auto r = pour::summarise(whole, false);
  CHECK(r.certified());

  // Killed between the first round and the end: the resumed run is the same packing.
  pour::Pouring first(o);
  while (first.stats().compact_rounds < 1) first.step();
  for (int k = 0; k < 3; ++k) first.step();
  REQUIRE_FALSE(first.done());
  pour::Pouring resumed(o);
  pour::load_checkpoint(resumed, pour::save_checkpoint(first));
  resumed.run();
  REQUIRE(resumed.particles().size() == whole.particles().size());
  for (std::size_t i = 0; i < whole.particles().size(); ++i) {
    CHECK(resumed.particles()[i].pose.translation == whole.particles()[i].pose.translation);
    CHECK(resumed.particles()[i].pose.euler == whole.particles()[i].pose.euler);
  }
  CHECK(resumed.stages().size() == whole.stages().size());

  o.finish = pour::Finish::cut;  // compaction refills what it opens: it needs the levelling
  CHECK_THROWS_AS(pour::Pouring(o), std::invalid_argument);
}
#endif
