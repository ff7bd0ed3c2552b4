// Random numbers that are the same on every platform: seeded runs reproduce everywhere.
#pragma once

#include <random>

namespace phipack {

/// A uniform number in [0, 1) from the top 53 bits of one draw. Unlike
/// std::uniform_real_distribution, whose algorithm the standard leaves open, it gives the same
/// number on every platform and standard library.
inline double unit_uniform(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

}  // namespace phipack
