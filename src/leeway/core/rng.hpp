#pragma once
// The only source of randomness in Leeway: a generator seeded from the scenario.

#include <cstdint>
#include <random>

namespace leeway::core {

using Rng = std::mt19937_64;

// A generator for one named stream of a run (gust phases, direction noise, ...), so that adding a
// consumer of random numbers to one stream does not change another.
inline Rng make_rng(std::uint64_t seed, std::uint64_t stream) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(stream), static_cast<std::uint32_t>(stream >> 32)};
  return Rng(seq);
}

// Uniform draw in [0, 1) with a bit-exact definition (std::uniform_real_distribution is
// implementation-defined, which would make output bytes depend on the standard library).
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Standard normal draw by Box-Muller on uniform01, bit-exact for the same reason.
double standard_normal(Rng& rng);

}  // namespace leeway::core
