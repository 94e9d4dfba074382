// SPDX-License-Identifier: GPL-2.0-or-later
// tests/bench/conform_bench.cpp: operator evaluations a second through the batched plugin interface
// (implementation::evaluate_arrays, which calls mathc_hamilton_n), against a plain loop calling the plugin's own
// mathc_hamilton, the same machine code, in the same run; and through conform's calls and answers
// (implementation::evaluate), what a conform run pays per call.
#include "proofs/conform/implementation.hpp"

#include <benchmark/benchmark.h>

#include <dlfcn.h>

#include <chrono>
#include <random>
#include <vector>

namespace {

namespace cf = mathc::proofs::conform;
using clock_type = std::chrono::steady_clock;
constexpr std::size_t n = 4096;

void plugin_against_c_loop(benchmark::State& state) {
  auto impl = cf::load_plugin(MATHC_BENCH_PLUGIN);
  void* handle = ::dlopen(MATHC_BENCH_PLUGIN, RTLD_NOW | RTLD_LOCAL);
  auto const hamilton = reinterpret_cast<int (*)(const double*, const double*, double*)>(::dlsym(handle, "mathc_hamilton"));
  std::mt19937_64 rng(1);
  std::normal_distribution<double> normal;
  std::vector<double> a(4 * n), b(4 * n), r(4 * n);
  std::vector<int> status(n);
  for (double& x : a) x = normal(rng);
  for (double& x : b) x = normal(rng);
  std::vector<cf::call> calls(n);
  for (std::size_t t = 0; t < n; ++t) {
    std::copy(a.begin() + 4 * t, a.begin() + 4 * t + 4, calls[t].x.begin());
    std::copy(b.begin() + 4 * t, b.begin() + 4 * t + 4, calls[t].x.begin() + 4);
  }
  double loop = 0, batched = 0, through_calls = 0;
  for (auto _ : state) {
    auto const t0 = clock_type::now();
    for (std::size_t t = 0; t < n; ++t) status[t] = hamilton(a.data() + 4 * t, b.data() + 4 * t, r.data() + 4 * t);
    benchmark::DoNotOptimize(r.data());
    auto const t1 = clock_type::now();
    impl->evaluate_arrays(cf::op::hamilton, mathc::quat_mode::standard, n, a.data(), b.data(), r.data(), status.data());
    benchmark::DoNotOptimize(r.data());
    auto const t2 = clock_type::now();
    benchmark::DoNotOptimize(impl->evaluate(calls));
    auto const t3 = clock_type::now();
    loop += std::chrono::duration<double>(t1 - t0).count();
    batched += std::chrono::duration<double>(t2 - t1).count();
    through_calls += std::chrono::duration<double>(t3 - t2).count();
  }
  double const evaluations = static_cast<double>(state.iterations()) * n;
  state.counters["loop_per_s"] = evaluations / loop;
  state.counters["batched_per_s"] = evaluations / batched;
  state.counters["calls_per_s"] = evaluations / through_calls;
  state.counters["batched_over_loop"] = loop / batched;  // the rate's ratio: 1 is the loop's rate
  state.counters["calls_over_loop"] = loop / through_calls;
  ::dlclose(handle);
}

BENCHMARK(plugin_against_c_loop)->Unit(benchmark::kMicrosecond)->MinTime(1);

}  // namespace
