// Random numbers that are the same on every platform: seeded runs reproduce everywhere.
#pragma once

#include <cstdint>
#include <random>

namespace phipack {

/// A uniform number in [0, 1) from the top 53 bits of one draw. Unlike
/// std::uniform_real_distribution, whose algorithm the standard leaves open, it gives the same
/// number on every platform and standard library.
inline double unit_uniform(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

/// SplitMix64 (Steele, Lea & Flood, OOPSLA 2014): one word of state, so a stream is seeded for
/// nothing — the stream of one cell of one Monte Carlo sweep, where seeding a Mersenne Twister
/// (312 words) costs more than the cell's moves. A UniformRandomBitGenerator.
class SplitMix64 {
 public:
  using result_type = std::uint64_t;
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type(0); }
  result_type operator()() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

inline double unit_uniform(SplitMix64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

}  // namespace phipack
