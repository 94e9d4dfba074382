// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/compare/baseline.hpp: a run's verdicts recorded to a file (`--write-baseline FILE`) and a later run compared with
// them (`--baseline FILE`), so CI can tell a regression from a known failure.
//
// The file is JSON, one entry per identity keyed by `suite.name`:
//   {"format": "mathc-verify baseline", "version": 1, "seed": 20261213,
//    "identities": {"cb.transform": {"expected": "holds", "verdict": "proved", "ok": true, "condition": null,
//                                    "limit": null}}}
#pragma once

#include "core/lang/error.hpp"
#include "proofs/judge/verdict.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mathc::proofs {

/// What a baseline records about one identity.
struct baseline_entry {
  expectation expected = expectation::holds;
  verdict got = verdict::error;
  bool ok = false;  ///< the verdict met the expectation when the baseline was written
  std::optional<std::string> condition;
  std::optional<std::string> limit;  ///< result::limit: the verdict was cut short by a limit

  friend bool operator==(const baseline_entry& a, const baseline_entry& b) {
    return a.expected == b.expected && a.got == b.got && a.ok == b.ok && a.condition == b.condition &&
           a.limit == b.limit;
  }
};

/// `suite.name` -> its entry.
using baseline = std::map<std::string, baseline_entry>;

struct baseline_change {
  enum class kind {
    changed,  ///< in both, with a different verdict or condition
    added,    ///< only in this run
    removed,  ///< only in the baseline
  };
  kind what = kind::changed;
  std::string identity;                 ///< `suite.name`
  std::optional<baseline_entry> before;  ///< null when added
  std::optional<baseline_entry> after;   ///< null when removed
  /// It met its expectation in the baseline and no longer does, or it was proved and no longer is, and neither
  /// verdict was cut short by a limit (then the change is `undecided`: it may be the machine's load).
  bool regression = false;
  bool undecided = false;

  /// `cb.transform: proved -> numeric`, `cinv.formula: condition U3 -> U2`, `cb.new: new, proved`.
  std::string describe() const;
};

/// The changes of a run against a baseline file.
struct baseline_comparison {
  std::string file;
  std::vector<baseline_change> changes;
  std::size_t regressions() const;
};

/// The entry a result records.
baseline_entry entry_of(const result& r);

/// Whether two conditions, as the JSON report and the baseline print them, are one: read as polynomials, one is a
/// constant multiple of the other (`V3 - U3` and `2*U3 - 2*V3`). Text that does not read as a polynomial is the
/// same only when it is the same text.
bool same_condition(const std::optional<std::string>& a, const std::optional<std::string>& b);

/// Writes every result's verdict and condition to `path` by lang::replace_file, so a reader sees the old file or
/// the whole new one, and a link, FIFO or device at `path` is refused. Throws a mathc::error saying why not; the CLI
/// exits 2 on it. A shard's baseline (`run --shard I/N`, `count` > 1) says which it is, for `mathc-verify merge`.
void write_baseline(const std::string& path, const std::vector<result>& results, std::uint64_t seed = 0,
                    std::size_t index = 1, std::size_t count = 1);

/// Reads a baseline file. Throws a mathc::error, which the CLI exits 2 on, when it is missing, unreadable, not
/// JSON or not a baseline.
baseline read_baseline(const std::string& path);

/// The changes from `before` to `results`, in the order of `results`, then the removed identities by name.
/// Conditions are compared by same_condition().
/// `report_removed` false leaves out identities absent from `results`, for a run that selected only some
/// (`--filter`, `--shard`).
std::vector<baseline_change> compare(const baseline& before, const std::vector<result>& results,
                                     bool report_removed = true);

/// read_baseline(path), then compare().
std::vector<baseline_change> compare_baseline(const std::string& path, const std::vector<result>& results,
                                              bool report_removed = true);

}  // namespace mathc::proofs
