// First contact along a line, the question of an event chain's stretch: contact_along (Newton on
// the certified signed distance) against ray_cast (one GJK ray cast on the inflated Minkowski
// difference). 256 pairs of one shape moved apart to gaps of 1e-3 … 1 of the size, each asked
// along a direction towards the other with a random tilt (about half meet), gap 1e-7 of the size.
//   ./build/benchmarks/phipack-bench --benchmark_filter=first_contact
#include <benchmark/benchmark.h>

#include <phipack/distance/contact_along.hpp>
#include <phipack/distance/ray_cast.hpp>

#include "scenes.hpp"

namespace {
using namespace bench;

struct Question {
  Placement<double> pa, pb;
  Vec3<double> u;
};

const std::vector<Question>& questions(const ConvexPolyhedron<double>& shape) {
  static std::map<const void*, std::vector<Question>> cache;
  auto [it, fresh] = cache.try_emplace(&shape);
  if (fresh) {
    std::mt19937_64 rng(11);
    std::normal_distribution<double> g;
    const double size = 2 * shape.bounding_radius();
    for (auto p : random_pairs(256, 0.7, 9)) {
      const auto d = signed_distance(shape, p.pa, shape, p.pb);
      p.pb.translation += (size * std::pow(10.0, -3 + 3 * phipack::unit_uniform(rng)) - d.value) * d.normal;
      const Vec3<double> towards = (p.pb.translation - p.pa.translation).normalized();
      const Vec3<double> u = (towards + 0.6 * Vec3<double>(g(rng), g(rng), g(rng))).normalized();
      it->second.push_back({p.pa, p.pb, u});
    }
  }
  return it->second;
}

const ConvexPolyhedron<double>& pick(int which) { return which == 0 ? shapes().cube : shapes().poly20; }

template <bool Cast>
void first_contact(benchmark::State& state) {
  const auto& shape = pick(int(state.range(0)));
  const auto& set = questions(shape);
  const double gap = 1e-7 * 2 * shape.bounding_radius();
  std::size_t k = 0;
  long met = 0, asked = 0;
  for (auto _ : state) {
    const auto& q = set[k];
    bool contact;
    if constexpr (Cast) {
      contact = phipack::ray_cast(shape, q.pa, shape, q.pb, q.u, gap, 0.5 * gap, 10.0).status ==
                phipack::RayCastStatus::contact;
    } else {
      phipack::ContactAlongOptions<double> o;
      o.target = gap;
      o.slack = 0.5 * gap;
      o.limit = 10;
      contact = phipack::contact_along(shape, q.pa, shape, q.pb, q.u, o).status == phipack::ContactStatus::contact;
    }
    benchmark::DoNotOptimize(contact);
    met += contact;
    ++asked;
    if (++k == set.size()) k = 0;
  }
  state.counters["met"] = double(met) / double(asked);
}

}  // namespace

BENCHMARK(first_contact<false>)->Name("first_contact/contact_along")->Arg(0)->Arg(1);
BENCHMARK(first_contact<true>)->Name("first_contact/ray_cast")->Arg(0)->Arg(1);
