// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/suites.hpp: the identity suites under an implementation: each identity's random trials run with
// the implementation's operators in place of core/'s (core/external.hpp), and with core/'s, from one seed, so
// that where the two differ the difference is the implementation's. Numeric only: a symbolic proof is a proof
// about the reference's algebra, not about a user's code.
#pragma once

#include "proofs/conform/implementation.hpp"
#include "proofs/gather/trial.hpp"
#include "proofs/identity/suite.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mathc::proofs::conform {

/// What the trials of one identity found, with the implementation and with the reference.
struct identity_under_implementation {
  const identity* id = nullptr;
  trial_outcome with_implementation, with_reference;
  std::optional<std::string> error;  ///< what made its trials impossible (a shape mismatch), for either
  bool fails_with_implementation() const { return !with_implementation.failures.empty(); }
  bool fails_with_reference() const { return !with_reference.failures.empty(); }
  bool differs() const { return !error && fails_with_implementation() != fails_with_reference(); }
};

/// Every identity of `suites`, `trials` random trials each, from `seed`.
std::vector<identity_under_implementation> run_suites(implementation& impl, const std::vector<suite>& suites,
                                                      std::size_t trials, std::uint64_t seed);

}  // namespace mathc::proofs::conform
