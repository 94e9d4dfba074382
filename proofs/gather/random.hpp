// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/gather/random.hpp: the random bit generator of the trials, xoshiro256** (Blackman and Vigna), seeded by
// splitmix64: a few cycles a number where std::mt19937_64 spends tens, and the same stream for the same seed on
// every platform. It models std::uniform_random_bit_generator, so the standard distributions take it. And the
// trials' normal deviates, drawn from it by a method of its own, for the same reason.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace mathc::proofs {

class xoshiro256 {
 public:
  using result_type = std::uint64_t;

  explicit xoshiro256(std::uint64_t seed) {
    for (auto& s : state_) {
      seed += 0x9E3779B97F4A7C15ull;  // splitmix64
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      s = z ^ (z >> 31);
    }
  }

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

  result_type operator()() {
    std::uint64_t const result = rotl(state_[1] * 5, 7) * 9;
    std::uint64_t const t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  /// A double uniform in [0, 1), from the top 53 bits.
  double uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

/// Standard normal deviates by Marsaglia's polar method, as libstdc++'s std::normal_distribution draws them, but
/// from xoshiro256::uniform(): the same numbers on every platform (the standard leaves the method to the library),
/// and a third of the cost, since libstdc++ makes each uniform through generate_canonical. A pair costs one
/// logarithm; the second is kept for the next call.
class normal_deviates {
 public:
  double operator()(xoshiro256& rng) {
    if (saved_) {
      saved_ = false;
      return second_;
    }
    double x, y, r2;
    do {
      x = 2 * rng.uniform() - 1;
      y = 2 * rng.uniform() - 1;
      r2 = x * x + y * y;
    } while (r2 > 1 || r2 == 0);
    double const scale = std::sqrt(-2 * std::log(r2) / r2);
    second_ = x * scale;
    saved_ = true;
    return y * scale;
  }

 private:
  double second_ = 0;
  bool saved_ = false;
};

}  // namespace mathc::proofs
