// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cli.hpp: the `mathc-verify` command. main.cpp only calls mathc::cli::main, so tests can link every command.
#pragma once

#include "core/lang/mode.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace mathc::cli {

/// Exit statuses, as docs/limits.md states them.
inline constexpr int exit_ok = 0;
inline constexpr int exit_unexpected_verdict = 1;  ///< a verdict, or a doctest output, is not the expected one
inline constexpr int exit_bad_input = 2;           ///< bad usage, a file that does not parse, an evaluation error
inline constexpr int exit_nothing_selected = 5;    ///< `run` selected no identity: pytest's "no tests ran"

int main(int argc, char** argv);

/// `mathc-verify eval`: runs Math-c statements (from `text`, or standard input when empty), printing as Math-c
/// prints, from `mode` (`--mode`); a line `format long|short` or `digits N` sets the digits as at the REPL.
/// Errors go to `err` rendered with their place.
int eval(const std::string& text, const std::string& source_name, std::ostream& out, std::ostream& err,
         quat_mode mode = quat_mode::standard);

struct limit_settings;  // cli/option_checks.hpp

/// `mathc-verify doctest FILE...`, each file's examples under `bounds`.
/// With `update`, each console transcript's output shown is rewritten with what its command prints now.
int doctest(const std::vector<std::string>& files, std::ostream& out, std::ostream& err, const limit_settings& bounds,
            bool update = false);

}  // namespace mathc::cli
