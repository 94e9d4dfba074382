// SPDX-License-Identifier: GPL-2.0-or-later
// cli/suggest.hpp: "did you mean" for the command line (core/lang/suggest.hpp's edit distance): the message of a
// `--filter` that matches nothing.
#pragma once

#include "core/lang/suggest.hpp"

#include <string>
#include <vector>

namespace mathc::cli {

using lang::did_you_mean;
using lang::edit_distance;
using lang::nearest;

/// Why `--filter` chose nothing, for `command`: the globs, what a name is, and the names nearest to each glob
/// (matched against whole names and against the part after the suite's dot).
std::string no_match_message(const std::string& command, const std::vector<std::string>& globs,
                             const std::vector<std::string>& names);

}  // namespace mathc::cli
