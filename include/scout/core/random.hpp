#pragma once
/// The project's random numbers. std::mt19937_64 is specified bit-for-bit by the
/// standard; the distributions here are our own, because the standard library's
/// distributions differ between implementations. Same seed, same numbers, on
/// every platform.

#include <cstdint>
#include <random>
#include <vector>

namespace scout {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Raw 64 random bits.
  std::uint64_t bits() { return engine_(); }
  /// Uniform integer in [lo, hi] (inclusive); unbiased (rejection sampling).
  std::int64_t uniformInt(std::int64_t lo, std::int64_t hi);
  /// Uniform index in [0, n); n > 0.
  std::size_t index(std::size_t n) {
    return static_cast<std::size_t>(uniformInt(0, static_cast<std::int64_t>(n) - 1));
  }
  /// Uniform real in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform real in [lo, hi).
  double uniformReal(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

 private:
  std::mt19937_64 engine_;
};

/// A seed for a derived stream (per map, per episode, per job), so that streams
/// do not depend on the order in which work is done. SplitMix64 of (seed, salt).
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t salt);

}  // namespace scout
