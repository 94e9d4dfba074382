// SPDX-License-Identifier: GPL-2.0-or-later
// cli/suggest.hpp: "did you mean": the nearest of a list of words to a mistyped one, by edit distance, for
// unknown commands, options and `--filter` names.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mathc::cli {

/// The Levenshtein distance: insertions, deletions and substitutions of one character.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidates nearest to `word`, at most `most` of them, none further than a third of its length (at least
/// 2) away; the closest first, ties in the candidates' order.
std::vector<std::string> nearest(std::string_view word, const std::vector<std::string>& candidates,
                                 std::size_t most = 1);

/// `; did you mean 'run'?`, or empty when nothing is near.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

/// Why `--filter` chose nothing, for `command`: the globs, what a name is, and the names nearest to each glob
/// (matched against whole names and against the part after the suite's dot).
std::string no_match_message(const std::string& command, const std::vector<std::string>& globs,
                             const std::vector<std::string>& names);

}  // namespace mathc::cli
