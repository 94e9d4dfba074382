// SPDX-License-Identifier: GPL-2.0-or-later
// tests/bench/trial_draw.hpp: the trials' distribution of a quaternion (proofs/gather/trial.cpp), written out again
// for the benchmarks' peers: a normal or small integer in each component, and now and then a zero component, a
// single non-zero one, all zero, or a power of ten as a scale.
#pragma once

#include "proofs/gather/random.hpp"

#include <random>

namespace mathc::bench {

template <class Rng>
void draw_quaternion(Rng& rng, proofs::normal_deviates& normal, double* x) {
  double const shape = rng.uniform();
  for (int k = 0; k < 4; ++k) x[k] = shape < 0.25 ? std::uniform_int_distribution<int>(-3, 3)(rng) : normal(rng);
  if (shape >= 0.45 && shape < 0.65) {
    x[std::uniform_int_distribution<int>(0, 3)(rng)] = 0;
  } else if (shape >= 0.65 && shape < 0.75) {
    int const keep = std::uniform_int_distribution<int>(0, 3)(rng);
    for (int k = 0; k < 4; ++k)
      if (k != keep) x[k] = 0;
  } else if (shape >= 0.75 && shape < 0.77) {
    for (int k = 0; k < 4; ++k) x[k] = 0;
  } else if (shape >= 0.77) {
    static constexpr double powers_of_ten[] = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6};
    double const scale = powers_of_ten[std::uniform_int_distribution<int>(0, 12)(rng)];
    for (int k = 0; k < 4; ++k) x[k] *= scale;
  }
}

}  // namespace mathc::bench
