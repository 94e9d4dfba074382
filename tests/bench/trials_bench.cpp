// SPDX-License-Identifier: GPL-2.0-or-later
// tests/bench/trials_bench.cpp: random trials of `U*V == (x0*V)^(U*x0)` through the suite evaluator
// (proofs::run_trials: drawing, one walk per batch, checking), against a hand-written Eigen loop that draws from
// the same distribution and evaluates the same two sides written out, in the same run. The counters to read are
// `ratio`, the evaluator's time over the loop's, per trial, and `ratio_to_native`, over the same loop in plain
// arrays built at -O3 -march=native (trials_peer.cpp); `ratio_to_normals` is against the Eigen loop drawing plain
// normals, the cheapest draw.
#include "proofs/gather/random.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/gather/trial.hpp"
#include "tests/bench/trial_draw.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <chrono>
#include <memory>
#include <random>

/// The peer built at -O3 -march=native (trials_peer.cpp); the worst relative error, as eigen_loop.
double native_loop(std::uint64_t seed, std::size_t trials);

namespace {

using clock_type = std::chrono::steady_clock;

constexpr std::size_t trials = 100'000;

/// The CB product written out as algebra.md prints it, over columns of lanes.
Eigen::Array4Xd cb(const Eigen::Array4Xd& u, const Eigen::Array4Xd& v) {
  Eigen::Array4Xd r(4, u.cols());
  r.row(0) = u.row(0) * v.row(0) + u.row(1) * v.row(1) + u.row(2) * v.row(2) + u.row(3) * v.row(3);
  r.row(1) = u.row(1) * v.row(0) - u.row(0) * v.row(1) + u.row(3) * v.row(2) - u.row(2) * v.row(3);
  r.row(2) = u.row(2) * v.row(0) - u.row(0) * v.row(2) + u.row(1) * v.row(3) - u.row(3) * v.row(1);
  r.row(3) = u.row(0) * v.row(3) - u.row(3) * v.row(0) - u.row(2) * v.row(1) + u.row(1) * v.row(2);
  return r;
}

Eigen::Array4Xd hamilton(const Eigen::Array4Xd& u, const Eigen::Array4Xd& v) {
  Eigen::Array4Xd r(4, u.cols());
  r.row(0) = u.row(0) * v.row(0) - u.row(1) * v.row(1) - u.row(2) * v.row(2) - u.row(3) * v.row(3);
  r.row(1) = u.row(0) * v.row(1) + u.row(1) * v.row(0) + u.row(2) * v.row(3) - u.row(3) * v.row(2);
  r.row(2) = u.row(0) * v.row(2) - u.row(1) * v.row(3) + u.row(2) * v.row(0) + u.row(3) * v.row(1);
  r.row(3) = u.row(0) * v.row(3) + u.row(1) * v.row(2) - u.row(2) * v.row(1) + u.row(3) * v.row(0);
  return r;
}

/// x0*V = [v0 -v1 -v2 v3] and U*x0 = [u0 u1 u2 -u3], as the identity's right side uses them.
Eigen::Array4Xd x0_times(Eigen::Array4Xd v) {
  v.row(1) = -v.row(1);
  v.row(2) = -v.row(2);
  return v;
}
Eigen::Array4Xd times_x0(Eigen::Array4Xd u) {
  u.row(3) = -u.row(3);
  return u;
}

/// The peer: inputs drawn by the trials' generator, both sides over a batch of 250 lanes, the relative error
/// checked. `same_distribution`: the trials' mixture of normals, integers, zeros and scales; otherwise plain
/// normals, the cheapest draw.
double eigen_loop(std::uint64_t seed, bool same_distribution) {
  mathc::proofs::xoshiro256 rng(seed);
  mathc::proofs::normal_deviates normal;
  double worst = 0;
  Eigen::Array4Xd u(4, 250), v(4, 250);
  for (std::size_t done = 0; done < trials; done += 250) {
    if (same_distribution) {
      for (Eigen::Index c = 0; c < u.cols(); ++c) mathc::bench::draw_quaternion(rng, normal, u.col(c).data());
      for (Eigen::Index c = 0; c < v.cols(); ++c) mathc::bench::draw_quaternion(rng, normal, v.col(c).data());
    } else {
      for (Eigen::Index k = 0; k < u.size(); ++k) u.data()[k] = normal(rng);
      for (Eigen::Index k = 0; k < v.size(); ++k) v.data()[k] = normal(rng);
    }
    Eigen::Array4Xd const lhs = cb(u, v);
    Eigen::Array4Xd const rhs = hamilton(x0_times(v), times_x0(u));
    Eigen::ArrayXd const scale = lhs.matrix().colwise().norm().array().max(rhs.matrix().colwise().norm().array());
    worst = std::max(worst, ((lhs - rhs).matrix().colwise().norm().array() / scale).maxCoeff());
  }
  return worst;
}

void trials_against_eigen_loop(benchmark::State& state) {
  auto const file = std::make_shared<mathc::lang::source_file>(mathc::lang::source_file{
      "bench.mcv", "suite bench\nvars U V : quat\nholds cb: U*V == (x0*V)^(U*x0)\n"});
  mathc::proofs::suite const s = mathc::proofs::parse_suite(file);
  double loop_seconds = 0, normals_seconds = 0, suite_seconds = 0, native_seconds = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    auto const t0 = clock_type::now();
    benchmark::DoNotOptimize(eigen_loop(seed, true));
    auto const t1 = clock_type::now();
    benchmark::DoNotOptimize(eigen_loop(seed, false));
    auto const t2 = clock_type::now();
    benchmark::DoNotOptimize(mathc::proofs::run_trials(s.identities[0], trials, seed));
    auto const t3 = clock_type::now();
    benchmark::DoNotOptimize(native_loop(seed, trials));
    auto const t4 = clock_type::now();
    native_seconds += std::chrono::duration<double>(t4 - t3).count();
    loop_seconds += std::chrono::duration<double>(t1 - t0).count();
    normals_seconds += std::chrono::duration<double>(t2 - t1).count();
    suite_seconds += std::chrono::duration<double>(t3 - t2).count();
    ++seed;
  }
  double const n = static_cast<double>(state.iterations()) * trials;
  state.counters["loop_ns_per_trial"] = loop_seconds / n * 1e9;
  state.counters["normals_loop_ns_per_trial"] = normals_seconds / n * 1e9;
  state.counters["suite_ns_per_trial"] = suite_seconds / n * 1e9;
  state.counters["native_loop_ns_per_trial"] = native_seconds / n * 1e9;
  state.counters["ratio"] = suite_seconds / loop_seconds;
  state.counters["ratio_to_native"] = suite_seconds / native_seconds;
  state.counters["ratio_to_normals"] = suite_seconds / normals_seconds;
}

BENCHMARK(trials_against_eigen_loop)->Unit(benchmark::kMillisecond)->MinTime(2);

}  // namespace
