// SPDX-License-Identifier: GPL-2.0-or-later
// tests/support/random.hpp: seeded random inputs. The seed is Catch2's --rng-seed (0 by default), so a failing run
// is replayed with the seed its output prints.
#pragma once

#include "core/quat.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

namespace mathc::test {

/// A generator seeded by Catch2's --rng-seed and a per-test salt, so two tests do not draw the same values.
class random_source {
 public:
  explicit random_source(std::uint32_t salt) : seed_(Catch::rngSeed() * 7919u + salt), engine_(seed_) {}

  std::uint32_t seed() const { return seed_; }
  double real() { return normal_(engine_); }
  num::complex complex() { return {real(), real()}; }
  num::quat quat() { return num::quat(real(), real(), real(), real()); }
  num::cquat cquat() { return num::cquat(complex(), complex(), complex(), complex()); }

 private:
  std::uint32_t seed_;
  std::mt19937 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace mathc::test
