// SPDX-License-Identifier: GPL-2.0-or-later
// cli/last_failed.hpp: the cache `run --last-failed` reads, as pytest's: the names of the identities whose
// verdict did not meet their expectation the last time they were decided.
#pragma once

#include "proofs/judge/verdict.hpp"

#include <set>
#include <string>
#include <vector>

namespace mathc::cli {

/// Beside the baseline, `FILE.lastfailed`, when `run` names one (`--baseline` or `--write-baseline`); else
/// `.mathc-verify-lastfailed` in the current folder.
std::string last_failed_path(const std::string& baseline);

/// The names the cache holds, one per line; none when there is no cache, or when what is there is not a regular
/// file within the input limit (lang::read_file: a FIFO or /dev/zero planted there reads as no cache).
std::set<std::string> read_last_failed(const std::string& path);

/// The cache after a run: the names in `results` that are not ok, and those of `before` that this run did not
/// decide. Written whole or not at all by lang::replace_file, which throws an error of kind `file` when it cannot
/// be written (a link planted at `path` is refused): the caller warns, as that loses only the cache.
void write_last_failed(const std::string& path, const std::set<std::string>& before,
                       const std::vector<proofs::result>& results);

}  // namespace mathc::cli
