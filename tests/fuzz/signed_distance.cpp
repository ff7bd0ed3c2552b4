// libFuzzer target: bytes → two shapes of the library's families (aspects to 1e6, sizes 1e-9 …
// 1e9, offsets to 1e8 of their size) and two placements near contact. The contract, not only
// "no crash": nothing is NaN; lower ≤ upper; the status says what the bounds prove and
// `converged` holds its tolerance; proven_apart never contradicts a proven overlap; and where a
// long-double reference is cheap (sphere pairs, polyhedron pairs of at most 16 vertices) the
// bounds bracket it. Refused input must throw phipack::invalid_input.
#include "fuzz_contract.hpp"
#include "support/reference.hpp"

using fuzz::Placement;
using fuzz::Vec3;

namespace {

/// The reference signed distance where it is cheap, else NaN.
double reference(const fuzz::Shape& a, const Placement<double>& pa, const fuzz::Shape& b, const Placement<double>& pb) {
  using Poly = phipack::ConvexPolyhedron<double>;
  using Ball = phipack::Sphere<double>;
  if (const auto* sa = std::get_if<Ball>(&a)) {
    if (const auto* sb = std::get_if<Ball>(&b))
      return double((ref::to_l(pb.translation) - ref::to_l(pa.translation)).norm() - ref::L(sa->radius()) -
                    ref::L(sb->radius()));
  }
  const auto* qa = std::get_if<Poly>(&a);
  const auto* qb = std::get_if<Poly>(&b);
  if (qa && qb && qa->vertices().size() <= 16 && qb->vertices().size() <= 16) {
    // In A's frame: the difference of the translations is what the library itself works from.
    const Placement<double> ca{Vec3<double>::Zero(), pa.rotation},
        cb{Vec3<double>(pb.translation - pa.translation), pb.rotation};
    return double(ref::polyhedron_signed_distance(*qa, ca, *qb, cb));
  }
  return std::nan("");
}

}  // namespace

/// Checks the contract on one pair; returns its signed distance.
template <class A, class B>
phipack::SignedDistance<double> check(const fuzz::Shape& va, const A& a, const Placement<double>& pa,
                                      const fuzz::Shape& vb, const B& b, const Placement<double>& pb) {
  const auto d = phipack::signed_distance(a, pa, b, pb);
  const auto text = [&] {
    char head[300];
    std::snprintf(head, sizeof head, "value %.17g lower %.17g upper %.17g tolerance %.17g status %d\n", double(d.value),
                  double(d.lower), double(d.upper), double(d.tolerance), int(d.status));
    return std::string(head) + "A " + fuzz::describe(pa) + "\nB " + fuzz::describe(pb);
  };
  if (std::isnan(d.value) || std::isnan(d.lower) || std::isnan(d.upper)) fuzz::fail("a NaN", text());
  if (!(d.lower <= d.upper)) fuzz::fail("lower <= upper", text());
  using phipack::DistanceStatus;
  if (d.status == DistanceStatus::converged && !(d.upper - d.lower <= d.tolerance && (d.lower > 0 || d.upper < 0)))
    fuzz::fail("converged: sign proven, upper - lower within the tolerance", text());
  if (d.status == DistanceStatus::proven_apart && !(d.lower > 0)) fuzz::fail("proven_apart: lower > 0", text());
  if (d.status == DistanceStatus::proven_overlapping && !(d.upper < 0))
    fuzz::fail("proven_overlapping: upper < 0", text());
  if (d.status == DistanceStatus::uncertain && !(d.lower <= 0 && d.upper >= 0))
    fuzz::fail("uncertain: 0 within the bounds", text());
  Vec3<double> axis = Vec3<double>::Zero();
  const bool apart = phipack::proven_apart(a, pa, b, pb, 0.0, axis);
  if (apart && d.upper < 0) fuzz::fail("proven_apart against a proven overlap", text());
  const double truth = reference(va, pa, vb, pb);
  if (!std::isnan(truth)) {
    const double size = double(a.bounding_radius() + b.bounding_radius());
    const double slack = 64 * 2.220446049250313e-16 * (size + (pb.translation - pa.translation).norm());
    if (!(d.lower <= truth + slack && truth - slack <= d.upper))
      fuzz::fail(("bounds bracket the reference " + std::to_string(truth)).c_str(), text());
    if (apart && !(truth > -slack)) fuzz::fail("proven_apart of an overlapping pair", text());
  }
  return d;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  try {
    const fuzz::ShapePair drawn = fuzz::shape_pair(in);  // not a structured binding: lambdas use it (Clang 14)
    const fuzz::Shape& a = drawn.a;
    const fuzz::Shape& b = drawn.b;
    const double pair = drawn.size;
    const Placement<double>& pa = drawn.pa;
    const Vec3<double> offset = pa.translation;
    Placement<double> pb{offset + fuzz::rotation(in).col(2) * pair * in.ConsumeFloatingPointInRange(0.0, 1.2),
                         fuzz::rotation(in)};
    const bool to_contact = in.ConsumeBool();
    const double separation = (in.ConsumeBool() ? 1 : -1) * fuzz::log_uniform(in, -12, -1);
    std::visit(
        [&](const auto& sa, const auto& sb) {
          const auto first = check(a, sa, pa, b, sb, pb);
          if (!to_contact) return;
          // Moved along the normal found to a separation near contact, where GJK and EPA are
          // easiest to fool.
          pb.translation += (separation * pair - first.value) * first.normal;
          check(a, sa, pa, b, sb, pb);
        },
        a, b);
  } catch (const phipack::invalid_input&) {
    // refused: the contract for input that has no meaningful answer
  }
  return 0;
}
