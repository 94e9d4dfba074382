// SPDX-License-Identifier: GPL-2.0-or-later
// tests/bench/trials_peer.cpp: the strongest peer of trials_bench.cpp, built at -O3 -march=native
// (tests/bench/CMakeLists.txt): the same draws and the same two sides of `U*V == (x0*V)^(U*x0)`, in plain loops
// over arrays of 250 lanes that the compiler vectorizes for this CPU. Its own translation unit without Eigen; and
// its copies of the trials' generator and draw are renamed (mathc becomes mathc_native), so that no inline function
// built for this CPU is shared with the program's, which the linker would otherwise pick one of.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>

#define mathc mathc_native
#include "proofs/gather/random.hpp"
#include "tests/bench/trial_draw.hpp"
#undef mathc

namespace {

constexpr int lanes = 250;

}  // namespace

double native_loop(std::uint64_t seed, std::size_t trials) {
  mathc_native::proofs::xoshiro256 rng(seed);
  mathc_native::proofs::normal_deviates normal;
  alignas(64) static double u[4][lanes], v[4][lanes], l[4][lanes], r[4][lanes];
  double worst = 0;
  for (std::size_t done = 0; done < trials; done += lanes) {
    for (int c = 0; c < lanes; ++c) {
      double x[4];
      mathc_native::bench::draw_quaternion(rng, normal, x);
      for (int k = 0; k < 4; ++k) u[k][c] = x[k];
    }
    for (int c = 0; c < lanes; ++c) {
      double x[4];
      mathc_native::bench::draw_quaternion(rng, normal, x);
      for (int k = 0; k < 4; ++k) v[k][c] = x[k];
    }
    for (int c = 0; c < lanes; ++c) {  // U*V
      l[0][c] = u[0][c] * v[0][c] + u[1][c] * v[1][c] + u[2][c] * v[2][c] + u[3][c] * v[3][c];
      l[1][c] = u[1][c] * v[0][c] - u[0][c] * v[1][c] + u[3][c] * v[2][c] - u[2][c] * v[3][c];
      l[2][c] = u[2][c] * v[0][c] - u[0][c] * v[2][c] + u[1][c] * v[3][c] - u[3][c] * v[1][c];
      l[3][c] = u[0][c] * v[3][c] - u[3][c] * v[0][c] - u[2][c] * v[1][c] + u[1][c] * v[2][c];
    }
    for (int c = 0; c < lanes; ++c) {  // (x0*V)^(U*x0), with x0*V = [v0 -v1 -v2 v3] and U*x0 = [u0 u1 u2 -u3]
      double const a0 = v[0][c], a1 = -v[1][c], a2 = -v[2][c], a3 = v[3][c];
      double const b0 = u[0][c], b1 = u[1][c], b2 = u[2][c], b3 = -u[3][c];
      r[0][c] = a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3;
      r[1][c] = a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2;
      r[2][c] = a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1;
      r[3][c] = a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0;
    }
    for (int c = 0; c < lanes; ++c) {
      double nl = 0, nr = 0, nd = 0;
      for (int k = 0; k < 4; ++k) {
        nl += l[k][c] * l[k][c];
        nr += r[k][c] * r[k][c];
        nd += (l[k][c] - r[k][c]) * (l[k][c] - r[k][c]);
      }
      double const scale = std::sqrt(std::max(nl, nr));
      worst = std::max(worst, scale > 0 ? std::sqrt(nd) / scale : 0.0);
    }
  }
  return worst;
}
