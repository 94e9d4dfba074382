// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/identity/options.hpp: how identities are decided: the trials, the seed, the limits, the parallelism.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace mathc::proofs {

/// The seed when none is given, the library's and the command's alike, so two runs of the same suites decide the
/// same inputs.
inline constexpr std::uint64_t default_seed = 20261213;

struct run_options {
  std::size_t trials = 1000;
  std::uint64_t seed = default_seed;  ///< every run prints it; each identity's inputs derive from it and its name
  double timeout = 10;     ///< seconds for everything done for one identity: trials, exact checks, proof
  std::uint64_t max_memory = std::uint64_t{2} << 30;  ///< bytes of address space for each identity's worker
  int jobs = 1;            ///< identities decided at once; results do not depend on it
  std::optional<std::string> replay;  ///< a counterexample token: check these inputs only, no search
  /// An expansion is stopped once a step of it has more terms than this, and exact random points decide instead
  /// (proofs/prove/prove.hpp): the chain A^B^...^N of 10 quaternions passes it, with 262144 terms a component.
  double max_terms = 100'000;
  /// Stop at the first identity whose verdict is not the expected one (`-x`): run() returns what was decided.
  bool exit_first = false;
  /// `--strict`: each result is marked so, and a `numeric` verdict of a `holds` identity is then unexpected.
  bool strict = false;
};

}  // namespace mathc::proofs
