// libFuzzer target: bytes → two shapes of the library's families (aspects to 1e6, sizes 1e-9 …
// 1e9, offsets to 1e8 of their size), B placed up to three pair sizes away, and a direction of
// travel for A towards it with a tilt, a gap (1e-9 … 0.1 of the pair) and a tolerance. The
// contract, checked with the certified bounds of the signed distance: no NaN; the travel lies in
// [0, limit], and is the limit when the status says none or beyond_limit; every travel but a
// start within (or undecided, at 0) keeps the gap; a contact is within gap + tolerance; a start within is within it
// at the start. Refused input must throw phipack::invalid_input.
#include "fuzz_contract.hpp"

#include <phipack/distance/ray_cast.hpp>

#include <limits>

using fuzz::Placement;
using fuzz::Vec3;

namespace {

template <class A, class B>
void check(const A& a, const Placement<double>& pa, const B& b, const Placement<double>& pb, const Vec3<double>& u,
           double gap, double tolerance, double limit) {
  const auto r = phipack::ray_cast(a, pa, b, pb, u, gap, tolerance, limit);
  Placement<double> at = pa;
  at.translation += r.travel * u;
  const auto d = std::isfinite(r.travel) ? phipack::signed_distance(a, at, b, pb) : phipack::SignedDistance<double>{};
  const auto text = [&] {
    char head[400];
    std::snprintf(head, sizeof head,
                  "travel %.17g status %d iterations %d gap %.17g tolerance %.17g limit %.17g; there the distance "
                  "is in [%.17g, %.17g]\n",
                  r.travel, int(r.status), r.iterations, gap, tolerance, limit, d.lower, d.upper);
    return std::string(head) + "A " + fuzz::describe(pa) + "\nB " + fuzz::describe(pb) + "\nu " + std::to_string(u[0]) +
           " " + std::to_string(u[1]) + " " + std::to_string(u[2]);
  };
  if (std::isnan(r.travel) || !(r.travel >= 0) || !(r.travel <= limit)) fuzz::fail("travel in [0, limit]", text());
  using phipack::RayCastStatus;
  if ((r.status == RayCastStatus::none || r.status == RayCastStatus::beyond_limit) && r.travel != limit)
    fuzz::fail("none and beyond_limit report the limit", text());
  if (!std::isfinite(r.travel)) return;  // no limit and no contact: nothing to measure

  const double reach = double(a.bounding_radius() + b.bounding_radius());
  const double slack = 1024 * std::numeric_limits<double>::epsilon() *
                       (reach + pa.translation.norm() + pb.translation.norm() + r.travel * u.norm());
  if (r.status == RayCastStatus::undecided && r.travel != 0) fuzz::fail("undecided at the start", text());
  if (r.status != RayCastStatus::start_within && r.status != RayCastStatus::undecided && !(d.upper >= gap - slack))
    fuzz::fail("the travel keeps the gap", text());
  if ((r.status == RayCastStatus::contact || r.status == RayCastStatus::start_within) &&
      !(d.lower <= gap + tolerance + slack))
    fuzz::fail("a contact is within gap + tolerance", text());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  try {
    const fuzz::ShapePair drawn = fuzz::shape_pair(in);  // not a structured binding: lambdas use it (Clang 14)
    const fuzz::Shape& a = drawn.a;
    const fuzz::Shape& b = drawn.b;
    const double pair = drawn.size;
    const Placement<double>& pa = drawn.pa;
    const Vec3<double> offset = pa.translation;
    const Placement<double> pb{offset + fuzz::rotation(in).col(2) * pair * in.ConsumeFloatingPointInRange(0.0, 3.0),
                               fuzz::rotation(in)};
    const Vec3<double> towards = pb.translation - pa.translation;
    const Vec3<double> u =
        towards + fuzz::rotation(in).col(1) * towards.norm() * in.ConsumeFloatingPointInRange(0.0, 2.0);
    const double gap = pair * fuzz::log_uniform(in, -9, -1);
    const double tolerance = gap * fuzz::log_uniform(in, -3, 0);
    const double limit =
        in.ConsumeBool() ? std::numeric_limits<double>::infinity() : pair * fuzz::log_uniform(in, -3, 1);
    std::visit([&](const auto& sa, const auto& sb) { check(sa, pa, sb, pb, u, gap, tolerance, limit); }, a, b);
  } catch (const phipack::invalid_input&) {
    // refused: the contract for input that has no meaningful answer
  }
  return 0;
}
