#pragma once
// The one random-number source of a flight. Deterministic bit for bit on every
// platform: the engine is std::mt19937_64 (fully specified by the standard) and
// the distributions are written out here, not taken from <random> (whose
// distributions are implementation-defined).
#include <cstdint>
#include <random>

namespace rmpcatch {

/// splitmix64 finaliser: mixes a 64-bit value into a well-spread one.
std::uint64_t mix64(std::uint64_t x);

/// Seed of sub-stream `stream` of `seed` (e.g. flight seed → noise stream).
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream);

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) : engine_(mix64(seed)) {}
  /// Uniform in [0, 1).
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Standard normal (Box-Muller; both values used).
  double normal();
  std::uint64_t next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace rmpcatch
