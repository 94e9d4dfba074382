// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/conform.cpp: the differential tests, the conventions and the null behaviour of each operator.
#include "proofs/conform/conform.hpp"

#include "proofs/conform/inputs.hpp"
#include "proofs/conform/shrink.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace mathc::proofs::conform {
namespace {

double call_complexity(const call& c) {
  double sum = 0;
  int const n = info(c.id).arguments * info(c.id).width;
  for (int k = 0; k < n; ++k) sum += complexity(c.x[k]);
  return sum;
}

/// The readings the implementation's answers agree with at every call where the reference has a finite value.
std::vector<convention> conventions_of(op id, quat_mode mode, const std::vector<call>& calls,
                                       const std::vector<answer>& got, double ulps) {
  const operator_info& o = info(id);
  std::vector<convention> out;
  for (const reading& r : readings_of(id, mode)) {
    convention c{r.formula, {}};
    for (storage s : {storage::scalar_first, storage::scalar_last}) {
      bool agrees = true, compared = false;
      for (std::size_t t = 0; t < calls.size() && agrees; ++t) {
        answer const want = in_storage(r, s, calls[t]);
        if (!want.defined || !finite(want, o.result_width)) continue;
        compared = true;
        if (!got[t].defined) {
          agrees = false;
          break;
        }
        // The reading's own value in doubles: a convention is told apart by errors far beyond rounding.
        double const tol = tolerance(calls[t], ulps);
        for (int k = 0; k < o.result_width; ++k) agrees = agrees && std::abs(got[t].value[k] - want.value[k]) <= tol;
      }
      if (agrees && compared) c.storages.push_back(s);
    }
    if (!c.storages.empty()) out.push_back(std::move(c));
  }
  return out;
}

operator_result test_operator(implementation& impl, op id, std::optional<quat_mode> mode,
                              const conform_options& options) {
  quat_mode const m = mode.value_or(quat_mode::standard);
  operator_result out;
  out.id = id;
  out.mode = mode;
  std::vector<call> const calls = inputs_for(id, m, options.random, options.seed);
  std::vector<answer> const got = impl.evaluate(calls);
  out.calls = calls.size();
  // The failing calls by kind of mismatch: each kind is shrunk on its own, so that a plugin wrong at 0 and at
  // large magnitudes shows both.
  std::map<mismatch, std::vector<std::size_t>> failing;
  for (std::size_t t = 0; t < calls.size(); ++t) {
    comparison const c = compare(calls[t], got[t], options.ulps);
    if (c.what == mismatch::skipped) ++out.skipped;
    else if (fails(c.what)) failing[c.what].push_back(t);
    else ++out.agreed;
  }
  for (const auto& [kind, indices] : failing) {
    // The simplest failing call is shrunk: the edge cases and small integers come first.
    std::size_t const first = *std::min_element(indices.begin(), indices.end(), [&](std::size_t a, std::size_t b) {
      return call_complexity(calls[a]) < call_complexity(calls[b]);
    });
    auto still_fails = [&, kind = kind](const call& c) {
      return compare(c, impl.evaluate({c})[0], options.ulps).what == kind;
    };
    call const small = shrink(calls[first], still_fails);
    answer const at = impl.evaluate({small})[0];
    out.failures.push_back({calls[first], small, at, compare(small, at, options.ulps), indices.size()});
  }
  // The simplest of them first: the one a report shows when it shows one.
  std::stable_sort(out.failures.begin(), out.failures.end(), [](const disagreement& a, const disagreement& b) {
    return call_complexity(a.shrunk) < call_complexity(b.shrunk);
  });
  // The random calls alone: the edge cases include the ones where conventions cannot be told apart.
  std::size_t const edges = calls.size() - options.random;
  std::vector<call> const random(calls.begin() + static_cast<long>(edges), calls.end());
  std::vector<answer> const random_got(got.begin() + static_cast<long>(edges), got.end());
  out.conventions = conventions_of(id, m, random, random_got, options.ulps);
  std::vector<call> const nulls = null_calls(id, m);
  if (!nulls.empty()) {
    answer const a = impl.evaluate(nulls)[0];
    out.at_null = classify_null(a, info(id).result_width);
    out.null_answer = a;
  }
  return out;
}

}  // namespace

void implementation::evaluate_arrays(op id, quat_mode mode, std::size_t n, const double* a, const double* b,
                                     double* r, int* status) {
  const operator_info& o = info(id);
  std::vector<call> calls(n, call{id, {}, mode});
  for (std::size_t t = 0; t < n; ++t) {
    std::copy(a + t * o.width, a + (t + 1) * o.width, calls[t].x.begin());
    if (o.arguments == 2) std::copy(b + t * o.width, b + (t + 1) * o.width, calls[t].x.begin() + o.width);
  }
  std::vector<answer> const got = evaluate(calls);
  for (std::size_t t = 0; t < n; ++t) {
    status[t] = got[t].defined ? 0 : 1;
    std::copy(got[t].value.begin(), got[t].value.begin() + o.result_width, r + t * o.result_width);
  }
}

bool conform_report::passed() const {
  return std::none_of(results.begin(), results.end(), [](const operator_result& r) { return !r.failures.empty(); });
}

conform_report conform(implementation& impl, const conform_options& options) {
  conform_report out;
  out.implementation = impl.name();
  out.options = options;
  for (const operator_info& o : operators()) {
    if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), o.id) == options.only.end())
      continue;
    if (!impl.provides(o.id)) {
      out.missing.push_back(o.id);
      continue;
    }
    if (!o.moded) out.results.push_back(test_operator(impl, o.id, std::nullopt, options));
    else
      for (quat_mode m : options.modes) out.results.push_back(test_operator(impl, o.id, m, options));
  }
  return out;
}

replayed replay(implementation& impl, const call& c, double ulps) {
  answer const got = impl.evaluate({c})[0];
  return {got, compare(c, got, ulps)};
}

}  // namespace mathc::proofs::conform
