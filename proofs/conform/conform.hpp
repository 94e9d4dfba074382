// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/conform.hpp: an implementation held against the reference, operator by operator: differential
// testing with each disagreement confirmed exactly and shrunk, the conventions it follows, what it does at null
// elements. The results are data; cli/conform_report.cpp words them.
#pragma once

#include "proofs/conform/compare.hpp"
#include "proofs/conform/conventions.hpp"
#include "proofs/conform/implementation.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mathc::proofs::conform {

struct conform_options {
  std::vector<op> only;  ///< the operators to test; empty for every one the implementation provides
  std::vector<quat_mode> modes = {quat_mode::standard, quat_mode::dual};
  std::size_t random = 500;  ///< random calls per operator and mode, after the edge cases
  std::uint64_t seed = 1;
  double ulps = 16;
};

/// A call the implementation gets wrong, as found and as shrunk, with its answer and the reference's there.
struct disagreement {
  call found, shrunk;
  answer got;            ///< the implementation's answer at `shrunk`
  comparison how;        ///< at `shrunk`
  std::size_t count = 0; ///< how many of the calls disagreed in this way (how.what)
};

/// A reading the implementation agrees with at every random call.
struct convention {
  std::string formula;
  std::vector<storage> storages;  ///< both when the operator cannot tell them apart (sumsq)
};

struct operator_result {
  op id = op::hamilton;
  std::optional<quat_mode> mode;  ///< for an operator whose meaning depends on it
  std::size_t calls = 0, agreed = 0, skipped = 0;
  /// One disagreement for each kind of mismatch found (a wrong value, a value at a null element, ...), the
  /// simplest first; empty when the operator agrees.
  std::vector<disagreement> failures;
  std::vector<convention> conventions;       ///< empty: it follows none of the candidate readings
  std::optional<null_behaviour> at_null;     ///< for an operator with null elements
  std::optional<answer> null_answer;
};

struct conform_report {
  std::string implementation;
  conform_options options;
  std::vector<operator_result> results;
  std::vector<op> missing;  ///< the operators the implementation does not provide (of those asked for)
  bool passed() const;
};

/// Every operator `impl` provides (or those of `options.only`), tested.
conform_report conform(implementation& impl, const conform_options& options);

/// One call, as `--at` replays it: the implementation's answer and its comparison with the reference.
struct replayed {
  answer got;
  comparison how;
};
replayed replay(implementation& impl, const call& c, double ulps);

}  // namespace mathc::proofs::conform
