// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/suggest.hpp: "did you mean": the nearest of a list of words to a mistyped one, by edit distance, for
// unknown commands and options, `--filter` names, and a suite's directives, kinds, names and functions.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mathc::lang {

/// The Levenshtein distance: insertions, deletions and substitutions of one character.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidates nearest to `word`, at most `most` of them, none further than a third of its length (at least
/// 2) away, nor as far as its length; the closest first, ties in the candidates' order. A candidate of 3 or more characters that `word`
/// begins with, or that begins with `word`, is near whatever the distance (`quaternion` is near `quat`).
std::vector<std::string> nearest(std::string_view word, const std::vector<std::string>& candidates,
                                 std::size_t most = 1);

/// `; did you mean 'run'?`, or empty when nothing is near.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace mathc::lang
