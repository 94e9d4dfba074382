// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/exact/counterexample.hpp"

#include "proofs/gather/shrink.hpp"
#include "proofs/identity/sides.hpp"

#include <algorithm>

namespace mathc::proofs {
namespace {

/// The inputs of `p` that the identity uses, for reports.
std::vector<input_value> shown_inputs(const identity& id, const point& p) {
  std::vector<std::string> const used = used_inputs(id);
  std::vector<input_value> out;
  for (const auto& v : p)
    if (std::find(used.begin(), used.end(), v.name) != used.end()) out.push_back(v);
  return out;
}

}  // namespace

counterexample counterexample_at(const identity& id, const point& at, const point& found, const exact_result& e) {
  return counterexample{shown_inputs(id, at), shown_inputs(id, found), e.difference, true, replay_token(id, at),
                        e.sides};
}

counterexample counterexample_at(const identity& id, const exact_sample& s) {
  point const all = as_point(id, s.values);
  return counterexample_at(id, all, all, s.value);
}

}  // namespace mathc::proofs
