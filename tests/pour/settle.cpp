// Algorithm D's acceptance (phipack::pour::Settle): a placement is kept only when the signed
// distance's proven lower bound and the walls' proven slacks say it is apart and inside; a
// solver's end point that violates a constraint by any amount is repaired or refused.
#include <phipack/pour.hpp>

#include <catch2/catch.hpp>

namespace {

namespace pour = phipack::pour;
using phipack::Mat3;
using phipack::Vec3;

/// A placed particle of the pour in container units, as packing.json writes it.
struct Written {
  int shape;
  Vec3<double> position;
  Mat3<double> rotation;
};

/// The particle as the pile keeps it: normalised units, Euler angles.
pour::Particle in_pile(const pour::Pile& pile, const Written& w, double unit) {
  return pile.make_particle(w.shape, {w.position / unit, phipack::euler_zxz_from_matrix(w.rotation)});
}

double proven_distance(const pour::Pile& pile, const pour::Particle& a, const pour::Particle& b) {
  return phipack::signed_distance(pile.shape(a.shape), phipack::to_placement(a.pose), pile.shape(b.shape),
                                  phipack::to_placement(b.pose))
      .lower;
}

}  // namespace

TEST_CASE("settle: a placement 8.8e-10 into its neighbour is repaired or refused, never kept (fraction 3, seed 29)",
          "[pour]") {
  // Objects 4764 and 5414 of `phipack-pour --fraction 3 --seed 29` as version 0.11.1 wrote them:
  // they overlap by 1.25e-7 µm (8.8e-10 mean Feret diameters), and that packing was reported
  // certified. D had accepted the second within a tolerance of 1e-9. Their shapes are the pile's
  // 88 and 64 (type 9 of size class 7, type 7 of size class 1; the file numbers shapes anew).
  pour::Options o;
  o.classes = pour::duriagina2023_fraction(3);
  o.seed = 29;  // the run's shapes: the irregular prototypes are drawn from the seed
  const pour::Pouring run(o);
  const double unit = run.unit();
  Written a{88, {826.5091122006877, 1420.7383093553653, 1888.5459871045696}, {}};
  a.rotation << -0.23764288407065703, 0.8956221095739088, 0.3760144897380443,  //
      0.9602413114357321, 0.27499243641055393, -0.04812259063239264,           //
      -0.14650079679908115, 0.34962865551806394, -0.9253633447343078;
  Written b{64, {746.6650349734589, 1449.1564559681983, 1963.432455063729}, {}};
  b.rotation << -0.6022110673904565, 0.7878988275575391, 0.1286750474874685,  //
      0.7208780828357639, 0.4674140338614262, 0.5117215166830716,             //
      0.3430402600271296, 0.400923382309943, -0.8494609005231933;

  pour::Room room = run.room();
  room.lid = true;  // the second was placed under the lid of levelling
  pour::Pile pile(run.shapes(), room);
  pile.add(in_pile(pile, a, unit));
  pour::ActiveLayer layer;
  layer.h_max = room.H;
  layer.delta = 2 * room.H;  // no floor in the way
  pour::Particle p = in_pile(pile, b, unit);
  const double before = proven_distance(pile, pile[0], p);
  INFO("proven distance before " << before);
  REQUIRE(before < 0);  // the overlap of that run, reproduced
  REQUIRE(before > -1e-9);

  const pour::Settle settle{pile, layer, room, o};
  const Vec3<double> was = p.pose.translation;
  if (settle.repair(p, {0})) {
    const double after = proven_distance(pile, pile[0], p);
    INFO("repaired: proven distance " << after << ", moved " << (p.pose.translation - was).norm());
    CHECK(after >= 0.5 * o.margin);  // apart by half D's margin, proven
    CHECK((p.pose.translation - was).norm() < 10 * o.margin);
    // And inside Ω* = l × w × h, proven.
    const auto slack = phipack::proven_face_slacks(pile.shape(p.shape), phipack::to_placement(p.pose),
                                                   Vec3<double>(room.L, room.W, room.H));
    CHECK(*std::min_element(slack.begin(), slack.end()) >= 0);
  } else {
    SUCCEED("refused");
  }
  // secure() finds the neighbour itself, and agrees.
  pour::Particle q = in_pile(pile, b, unit);
  if (settle.secure(q)) CHECK(proven_distance(pile, pile[0], q) >= 0.5 * o.margin);
}

TEST_CASE("settle: a placement apart by its margin is kept as it is, one far into a neighbour is refused", "[pour]") {
  pour::Options o;
  o.classes = {{1.0, 1.0}};
  o.types = {
      {"cube", phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0).scaled_to_mean_width(1.0), 1.0}};
  o.container = {10, 10, 10};
  const pour::Pouring run(o);
  const pour::Room room = run.room();
  pour::Pile pile(run.shapes(), room);
  const double edge = 2.0 / 3;  // a cube of mean width 1
  pile.add(pile.make_particle(0, {{5, 5, 5}, {0.3, 0.7, 0.1}}));
  pour::ActiveLayer layer;
  layer.h_max = room.H;
  layer.delta = 2 * room.H;
  const pour::Settle settle{pile, layer, room, o};
  // Straight above the first cube, turned alike, its face o.margin above the other's.
  const auto at = phipack::to_placement(pile[0].pose);
  const Vec3<double> normal = at.rotation.col(2);
  pour::Particle p = pile.make_particle(0, {pile[0].pose.translation + (edge + o.margin) * normal, pile[0].pose.euler});
  const Vec3<double> was = p.pose.translation;
  REQUIRE(proven_distance(pile, pile[0], p) >= 0.5 * o.margin);
  CHECK(settle.repair(p, {0}));
  CHECK(p.pose.translation == was);  // nothing to repair: left exactly as it was
  // A tenth of an edge into the first cube: not a round-off matter.
  pour::Particle deep = pile.make_particle(0, {pile[0].pose.translation + 0.9 * edge * normal, pile[0].pose.euler});
  CHECK_FALSE(settle.repair(deep, {0}));
  // Through the wall at x = 0 by 1e-12: pushed back inside, proven.
  pour::Particle out = pile.make_particle(0, {{1, 5, 5}, {0, 0, 0}});
  const auto slack =
      phipack::proven_face_slacks(pile.shape(0), phipack::to_placement(out.pose), Vec3<double>(room.L, room.W, room.H));
  out.pose.translation[0] -= slack[0] + 1e-12;
  REQUIRE(phipack::proven_face_slacks(pile.shape(0), phipack::to_placement(out.pose),
                                      Vec3<double>(room.L, room.W, room.H))[0] < 0);
  REQUIRE(settle.repair(out, {0}));
  CHECK(phipack::proven_face_slacks(pile.shape(0), phipack::to_placement(out.pose),
                                    Vec3<double>(room.L, room.W, room.H))[0] >= 0.5 * o.margin);
}
