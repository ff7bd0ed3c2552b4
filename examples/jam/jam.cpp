// phipack-jam: jams N hard polyhedra in a periodic cell by NPT Monte Carlo under a rising pressure
// (phipack::npt_compress) and reports the density and whether the packing stayed random (Q6, the
// share of face-to-face contacts) — the figures of Jiao & Torquato, Phys. Rev. E 84, 041309 (2011)
// for the Platonic solids' maximally random jammed packings.
//
//   phipack-jam --solid octahedron --n 1000 --seed 1 --out out/jam
//
// Writes DIR/packing.json (the format of examples/common/packing_io.hpp, periodic container),
// DIR/summary.json, DIR/curve.csv (density against sweeps and pressure) and DIR/packing.ply.
#include "../common/packing_io.hpp"

#include <phipack/io/packing_file.hpp>

#include <phipack/compact/cell_lp.hpp>
#include <phipack/compact/npt.hpp>
#include <phipack/io/point_file.hpp>
#include <phipack/lp/clp_backend.hpp>
#include <phipack/scene/order.hpp>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <thread>

namespace {

using Poly = phipack::ConvexPolyhedron<double>;

/// The solid named, or the hull of a file of "x y z" lines; mean width 1.
Poly solid_named(const std::string& solid, const std::string& hull) {
  if (!hull.empty()) return Poly::from_points(phipack::read_point_file(hull)).centered().scaled_to_mean_width(1.0);
  static const std::map<std::string, phipack::PlatonicSolid> solids{
      {"tetrahedron", phipack::PlatonicSolid::tetrahedron},
      {"cube", phipack::PlatonicSolid::cube},
      {"octahedron", phipack::PlatonicSolid::octahedron},
      {"dodecahedron", phipack::PlatonicSolid::dodecahedron},
      {"icosahedron", phipack::PlatonicSolid::icosahedron}};
  const auto it = solids.find(solid);
  if (it == solids.end())
    throw std::invalid_argument("unknown solid '" + solid +
                                "' (tetrahedron, cube, octahedron, dodecahedron, icosahedron)");
  return phipack::platonic_solid<double>(it->second).centered().scaled_to_mean_width(1.0);
}

/// A walled packing (a pour's) in a periodic cell `dilate` > 1 times its box, the centres scaled
/// with it from the floor's corner. Scaling a pair's offset by s > 1 keeps it outside the pair's
/// Minkowski difference, a convex set around the origin, and no gap shrinks; across the cell's
/// faces each pair is at least s times as far apart along the axis as the walls kept it.
void into_periodic_cell(phipack::Packing<Poly>& packing, double dilate) {
  const phipack::Vec3<double> box = packing.container()->size;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    auto p = packing.placement(i);
    p.translation *= dilate;
    packing.set_placement(i, p);
  }
  packing.set_periodic_cell(phipack::PeriodicCell::box(dilate * box));
}

/// The dilute lattice of N copies of the solid or hull, or the packing of a file: periodic, or
/// walled and taken into a periodic cell `dilate` times its box.
phipack::Packing<Poly> starting_packing(const std::string& solid, const std::string& hull, const std::string& from,
                                        std::size_t n, std::uint64_t seed, double dilate) {
  if (from.empty())
    return phipack::dilute_packing<Poly>(
        {solid_named(solid, hull)}, n, [](std::size_t) { return 0; }, seed);
  auto packing =
      phipack::packing_as<Poly>(phipack::read_packing(from).packing, "phipack-jam --from (convex polyhedra)");
  if (packing.empty()) throw std::invalid_argument("the packing file " + from + " holds no objects");
  if (packing.container()) into_periodic_cell(packing, dilate);
  return packing;
}

/// The pressures measured along the run: imposed beside held.
nlohmann::json pressures_json(const std::vector<phipack::NptPressure>& pressures) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : pressures)
    out.push_back({{"sweep", p.sweep}, {"imposed", p.imposed}, {"measured", p.measured}, {"density", p.density}});
  return out;
}

/// summary.json: the run's figures, its order measures and its certificate.
nlohmann::json summary_json(const std::string& name, long n, std::uint64_t seed, double density,
                            const phipack::NptReport& report, const phipack::OrderMeasures& order,
                            const phipack::PackingCertificate<double>& certificate) {
  return {{"solid", name},
          {"n", n},
          {"seed", seed},
          {"density", density},
          {"density_before_squeeze", report.density_before_squeeze},
          {"extrapolated_density",
           std::isfinite(report.extrapolated_density) ? nlohmann::json(report.extrapolated_density) : nlohmann::json()},
          {"extrapolation_slope",
           std::isfinite(report.extrapolation_slope) ? nlohmann::json(report.extrapolation_slope) : nlohmann::json()},
          {"seconds", report.seconds},
          {"sweeps", report.quick.empty() && report.sweeps.empty()
                         ? 0L
                         : (report.sweeps.empty() ? report.quick.back().sweep : report.sweeps.back().sweep)},
          {"npt_sweeps", report.sweeps.size()},
          {"quick_compression",
           {{"steps", report.quick_steps},
            {"kept", report.quick_kept},
            {"sweeps", report.quick.empty() ? 0L : report.quick.back().sweep},
            {"density", report.density_after_quick}}},
          {"stopped", report.stopped == phipack::NptStop::time ? "time" : "sweeps"},
          {"final_pressure", report.final_pressure},
          {"moves", {{"tried", report.tried}, {"kept", report.kept}}},
          {"cell_moves", {{"tried", report.cell_tried}, {"kept", report.cell_kept}}},
          {"pair_tests", report.pair_tests},
          {"chains",
           {{"chains", report.chains.chains},
            {"events", report.chains.events},
            {"lifts", report.chains.lifts},
            {"shortened", report.chains.shortened},
            {"travel", report.chains.travel}}},
          {"pressures", pressures_json(report.pressures)},
          {"order", {{"bonds", order.bonds}, {"q6", order.q6}, {"face_to_face", order.face_to_face}}},
          {"certificate",
           {{"pairs", certificate.pairs}, {"min_distance", certificate.min_distance}, {"holds", certificate.holds()}}}};
}

/// npt_compress with a line of progress every two seconds and DIR/curve.csv.
phipack::NptReport run_npt(phipack::Packing<Poly>& packing, const phipack::NptOptions& o, const std::string& out,
                           bool quiet) {
  std::ofstream curve(std::filesystem::path(out) / "curve.csv");
  curve << "sweep,pressure,density,acceptance,cell_acceptance,seconds,translation_acceptance,turn_acceptance,"
           "translation_size,turn_size\n";
  auto last = std::chrono::steady_clock::now();
  auto report = phipack::npt_compress(packing, o, [&](const phipack::NptSweep& s) {
    if (!std::isfinite(s.pressure) || s.sweep % 10 == 0)
      curve << fmt::format("{},{:.6g},{:.6f},{:.4f},{:.4f},{:.2f},{:.4f},{:.4f},{:.4g},{:.4g}\n", s.sweep, s.pressure,
                           s.density, s.acceptance, s.cell_acceptance, s.seconds, s.translation_acceptance,
                           s.turn_acceptance, s.translation_size, s.turn_size);
    const auto now = std::chrono::steady_clock::now();
    if (!quiet && now - last > std::chrono::seconds(2)) {
      last = now;
      if (std::isfinite(s.pressure))
        fmt::print(stderr, "\rsweep {} (NPT)  pressure {:.3g}  density {:.4f}  acceptance {:.2f}  {:.0f} s   ", s.sweep,
                   s.pressure, s.density, s.acceptance, s.seconds);
      else
        fmt::print(stderr, "\rsweep {} (quick compression)  density {:.4f}  {:.0f} s   ", s.sweep, s.density,
                   s.seconds);
    }
  });
  if (!quiet) fmt::print(stderr, "\n");
  return report;
}

/// The LP finish (phipack::cell_lp_compress), with a line of progress a step.
phipack::CellLpReport lp_finish(phipack::Packing<Poly>& packing, const phipack::CellLpOptions& options, bool quiet) {
  // The dual simplex: the strain's columns are dense, which makes the interior point's normal
  // equations dense too (docs/compaction.md has the measurements).
  phipack::lp::ClpSolver solver;
  solver.method = phipack::lp::ClpSolver::Method::dual;
  return phipack::cell_lp_compress(packing, options, solver, [&](const phipack::CellLpStep& s) {
    if (!quiet)
      fmt::print(stderr,
                 "LP step {}  density {:.5f}  (+{:.2e}, trust {:.3g}, {} pairs, {} rows, LP {:.2f} s)  {:.0f} s\n",
                 s.step, s.density, s.gain, s.trust, s.pairs, s.rows, s.lp_seconds, s.seconds);
  });
}

/// packing.ply: every object at its placement (centres in the cell: objects at its faces stand out).
void write_ply_of(const phipack::Packing<Poly>& packing, const std::string& path) {
  std::vector<phipack_examples::Mesh> meshes;
  std::vector<std::array<int, 3>> colours;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    meshes.push_back(phipack_examples::world_mesh(packing.shape(i), packing.placement(i)));
    colours.push_back(phipack_examples::palette(i));
  }
  phipack_examples::write_ply(path, meshes, colours);
}

/// The protocol's schedule wherever the command line gave no value: quick compression's end, the
/// pressures and the run's length. `dilute` sets its pressures as knots scaled to the run's
/// length, so the three pressures of the other protocols are refused beside it.
void take_protocol(const CLI::App& app, const std::string& protocol, phipack::NptOptions& o) {
  const phipack::NptOptions preset = protocol == "quick"  ? phipack::NptOptions()
                                     : protocol == "slow" ? phipack::NptOptions::slow_ramp()
                                                          : phipack::NptOptions::dilute_ramp();
  if (!app.count("--quick-density")) o.quick_density = preset.quick_density;
  if (!app.count("--start-pressure")) o.start_pressure = preset.start_pressure;
  if (!app.count("--ramp-pressure")) o.ramp_pressure = preset.ramp_pressure;
  if (!app.count("--ramp-sweeps")) o.ramp_sweeps = preset.ramp_sweeps;
  if (!app.count("--sweeps")) o.sweeps = preset.sweeps;
  if (protocol != "dilute" || app.count("--pressures")) return;
  for (const char* name : {"--start-pressure", "--ramp-pressure", "--ramp-sweeps", "--final-pressure"})
    if (app.count(name))
      throw std::invalid_argument(std::string("--protocol dilute gives its pressures as knots: use --pressures, or ") +
                                  "--protocol slow with " + name);
  o.pressures = phipack::Schedule::dilute_ramp(o.sweeps);
}

/// The options of the NPT run itself, on top of the protocol's.
void add_npt_options(CLI::App& app, phipack::NptOptions& o, std::string& pressures) {
  app.add_option("--seconds", o.seconds, "wall-time limit; the run stops early at it (default none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--quick-sweeps", o.quick_sweeps, "sweeps of quick compression at most (default 40000)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--quick-relax", o.quick_relax, "soft sweeps a quick step may take (default 100)")
      ->check(CLI::PositiveNumber);
  app.add_option("--quick-density", o.quick_density,
                 "quick compression stops at this density (the protocol's: 0.40, 0.55 or 1, none)")
      ->check(CLI::PositiveNumber);
  app.add_option("--sweeps", o.sweeps,
                 "NPT sweeps after it, the ramp's included (the protocol's: 160000, 80000 or 40000)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--ramp-sweeps", o.ramp_sweeps,
                 "sweeps of the first ramp, to --ramp-pressure (slow: 40000; quick: 1000)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--start-pressure", o.start_pressure,
                 "reduced pressure βP·v̄ of the first NPT sweep (slow: 20; quick: 100)");
  app.add_option("--ramp-pressure", o.ramp_pressure,
                 "reduced pressure at the end of the ramp (slow: 200; quick: 1000)");
  app.add_option("--final-pressure", o.final_pressure, "reduced pressure of the last sweep (default 1e6)");
  app.add_option("--pressures", pressures,
                 "instead of the three pressures: knots SWEEP:PRESSURE,... geometric in between (the dilute protocol's "
                 "are 0:5,80000:50,120000:200,159999:1e6; the slow one's 0:20,40000:200,79999:1e6)");
  app.add_option("--measure-every", o.measure_every,
                 "measure the pressure the packing holds (scale distribution) every this many NPT sweeps, into "
                 "summary.json's pressures (default 0: never)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag(
      "--no-shear", [&](std::int64_t) { o.shear = false; }, "cell moves without shears");
  app.add_option("--acceptance", o.acceptance,
                 "the acceptance the particles' translations and turns are each tuned to (default 0.3)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--cell-moves", o.cell_moves, "cell moves after each NPT sweep (default 10)")
      ->check(CLI::Range(0, 1000));
  app.add_option("--chains", o.chains, "event chains after each NPT sweep's particle moves (default 0)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--chain-length", o.chain_length, "each event chain's travel, mean radii (default 2)")
      ->check(CLI::PositiveNumber);
  app.add_flag(
      "--no-greedy", [&](std::int64_t) { o.greedy = false; },
      "no greedy compression by the proven strain bound after each NPT sweep");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Jam hard polyhedra in a periodic cell under a rising pressure (NPT Monte Carlo)");
  std::string solid = "octahedron", hull, from, out = "jam-out";
  long n = 1000;
  bool quiet = false;
  phipack::NptOptions o;
  phipack::CellLpOptions lp;
  lp.max_steps = 0;
  std::string protocol = "dilute", pressures;
  app.add_option("--protocol", protocol,
                 "dilute (default): quick compression only to 0.40, then βP·v̄ 5 → 50 over the first half of 160000 "
                 "sweeps, 200 at three quarters, 1e6 at the end (the knots scaled to --sweeps); slow: quick "
                 "compression to 0.55, then 20 → 200 over 40000 sweeps and on to 1e6 over 40000 more; quick: "
                 "NptOptions' own defaults, jammed in quick compression, then 100 → 1000 over 1000 sweeps and on to "
                 "1e6 over 39000 (explicit options apply to any)")
      ->check(CLI::IsMember({"dilute", "slow", "quick"}))
      ->take_last();
  app.add_option("--solid", solid, "tetrahedron, cube, octahedron (default), dodecahedron or icosahedron");
  app.add_option("--hull", hull, "instead of --solid: the convex hull of a file of 'x y z' lines");
  app.add_option("--from", from,
                 "instead of --solid: go on from this packing file of polyhedra (periodic, or walled: see --dilate)");
  double dilate = 1.5;
  app.add_option("--dilate", dilate,
                 "a walled --from packing goes into a periodic cell this many times its box (default 1.5)")
      ->check(CLI::Range(1.0 + 1e-9, 1e6));
  app.add_option("--n", n, "particles (default 1000)")->check(CLI::Range(1L, 10000000L));
  app.add_option("--seed", o.seed, "random seed (default 1)");
  int threads = 0;
  app.add_option("--threads", threads, "threads, 0 for every core (the result does not depend on them; default 0)")
      ->check(CLI::Range(0, 256));
  add_npt_options(app, o, pressures);
  app.add_option("--lp-steps", lp.max_steps, "LP steps after the Monte Carlo (cell_lp_compress; default 0)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--lp-strain", lp.strain, "the LP's strain bound a step (default 0.003)");
  app.add_option("--lp-step", lp.step, "the LP's translation bound a step, mean radii (default 0.01)");
  app.add_option("--out", out, "output directory (default jam-out)");
  app.add_flag("--quiet", quiet, "no progress");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the message (or the help, code 0)
    return code == 0 ? 0 : 2;
  }

  std::optional<phipack::Packing<Poly>> start;
  o.threads = threads > 0 ? threads : int(std::max(1U, std::thread::hardware_concurrency()));
  try {
    take_protocol(app, protocol, o);
    if (!pressures.empty()) o.pressures = phipack::Schedule::parse(pressures);
    o.validate();
    lp.validate();
    if (int(!hull.empty()) + int(!from.empty()) + int(app.count("--solid") > 0) > 1)
      throw std::invalid_argument("give one of --solid, --hull and --from");
    start = starting_packing(solid, hull, from, std::size_t(n), o.seed, dilate);
  } catch (const std::exception& e) {
    fmt::print(stderr, "phipack-jam: {}\n", e.what());
    return 2;
  }
  auto& packing = *start;
  const Poly& shape = packing.shape(0);
  if (!from.empty()) n = long(packing.size()), solid = "from=" + from;
  std::filesystem::create_directories(out);
  phipack::NptReport report;
  phipack::CellLpReport lp_report;
  try {  // a packing file's objects may not be apart
    report = run_npt(packing, o, out, quiet);
    lp.threads = o.threads;
    lp.seconds = std::max(0.0, o.seconds - report.seconds);
    if (lp.max_steps > 0) lp_report = lp_finish(packing, lp, quiet);
  } catch (const phipack::invalid_input& e) {
    fmt::print(stderr, "phipack-jam: {}\n", e.what());
    return 2;
  }

  // Bonds: surfaces within 2 % of the bounding radius; a face counts within 2 % of it too.
  const double radius = shape.bounding_radius();
  const auto certificate = phipack::certify(packing, {0.0, 1e-9, 0.0});
  const auto order = phipack::order_measures(packing, 0.02 * radius, 0.02 * radius);
  const double density = phipack::density(packing);
  phipack::write_packing((std::filesystem::path(out) / "packing.json").string(), packing, {"mean width", {}});
  write_ply_of(packing, (std::filesystem::path(out) / "packing.ply").string());
  nlohmann::json summary =
      summary_json(hull.empty() ? solid : "hull=" + hull, n, o.seed, density, report, order, certificate);
  summary["lp"] = {{"steps", lp_report.steps.size()},
                   {"density_before", lp_report.density_before},
                   {"seconds", lp_report.seconds},
                   {"stopped", lp_report.steps.empty() ? "none" : phipack::to_string(lp_report.stopped)}};
  summary["seconds"] = report.seconds + lp_report.seconds;
  summary["threads"] = o.threads;
  summary["protocol"] = protocol;
  phipack_examples::write_atomically((std::filesystem::path(out) / "summary.json").string(), summary.dump(2));
  fmt::print(
      "{} {}: density {:.4f} ({:.4f} extrapolated) after {} sweeps in {:.0f} s; Q6 {:.3f}, face-to-face {:.3f}; "
      "certified {}\n",
      n, summary["solid"].get<std::string>(), density, report.extrapolated_density, summary["sweeps"].get<long>(),
      report.seconds + lp_report.seconds, order.q6, order.face_to_face, certificate.holds() ? "yes" : "NO");
  return certificate.holds() ? 0 : 1;
}
