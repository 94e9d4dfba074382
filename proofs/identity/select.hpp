// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/identity/select.hpp: what a run decides and with which seed: the suite files it reads, `--filter GLOB`,
// `--shard I/N`, `--seed S`.
#pragma once

#include "proofs/identity/keywords.hpp"

#include "core/lang/diagnostic.hpp"
#include "proofs/identity/options.hpp"  // default_seed
#include "core/lang/error.hpp"
#include "proofs/identity/suite.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mathc::proofs {

/// A suite file that could not be read or parsed. None of its identities ran, so none is reported as passed.
struct file_error {
  std::string file;  ///< the path as given
  lang::diagnostic diagnostic;          ///< the first error of the file
  std::vector<lang::diagnostic> more;   ///< the errors after it, where the reader went on (mathc::error::also())
};

/// Every error of `f` rendered (lang::render), the first and then the others, and a count when there are several.
std::string render(const file_error& f);

/// Shard `index` of `count`, 1-based as `--shard 2/4` writes it.
struct shard {
  std::size_t index = 1, count = 1;
};

/// `I/N` with 1 <= I <= N; anything else is a mathc::error saying what is wrong (the CLI exits 2 on it).
shard parse_shard(std::string_view text);

/// The shard a test runner asks for through the environment (`getenv` reads it), as GoogleTest's and Bazel's
/// runners set it: GTEST_TOTAL_SHARDS and GTEST_SHARD_INDEX, else TEST_TOTAL_SHARDS and TEST_SHARD_INDEX, the
/// index 0-based. Nullopt when neither pair is set; a pair that is not two such numbers is a mathc::error.
std::optional<shard> shard_from_environment(const std::function<const char*(const char*)>& getenv);

/// A decimal (or 0x hexadecimal) 64-bit seed, or `random` for one taken from the clock.
std::uint64_t parse_seed(std::string_view text);

/// A seed from the clock and the process, for `--seed random`.
std::uint64_t random_seed();

/// Whether `qualified` (`suite.name`) matches a shell glob (fnmatch: `*`, `?`, `[...]`); `*` crosses the `.`.
bool matches_glob(const std::string& glob, const std::string& qualified);

/// The positions in `qualified` (every identity's `suite.name`, in run order) that a run decides: those matching
/// any of `filters` (all when `filters` is empty), then, numbering the matches k = 0, 1, ..., those with
/// k mod count == index - 1. The shards of one list are disjoint and together hold every match, and adding an
/// identity at the end moves no other.
/// With `keywords`, only the names that satisfy it too (`-k`).
std::vector<std::size_t> select(const std::vector<std::string>& qualified, const std::vector<std::string>& filters,
                                shard part = {}, const keyword_expression* keywords = nullptr);

/// The suite files of a run: `named` when not empty, each directory among them replaced by the `*.mcv` directly
/// in it, sorted by name; else every `*.mcv` directly in the first of `dirs` that holds one. Throws a
/// mathc::error when none of `dirs` holds a suite, or a named directory holds none.
std::vector<std::string> suite_files(const std::vector<std::string>& named, const std::vector<std::string>& dirs);

/// Suites read from files, with `extra` (may be null: `--load` and `--variant`) in force for each identity. A
/// file that cannot be read, does not parse (nor a file it loads), names what nothing defines (check_names),
/// clashes with `extra`, or repeats another file's suite name is a file_error with its rendered diagnostic, and
/// contributes no identity.
struct loaded_suites {
  std::vector<suite> suites;
  std::vector<std::string> paths;  ///< paths[k] is the file of suites[k]
  std::vector<file_error> errors;
};
loaded_suites load_suites(const std::vector<std::string>& paths,
                          const std::shared_ptr<const lang::definitions>& extra = nullptr);

/// Every identity of `suites`, in file order, then line order.
std::vector<const identity*> identities_of(const std::vector<suite>& suites);

}  // namespace mathc::proofs
