// SPDX-License-Identifier: GPL-2.0-or-later
// cli/repl.hpp: Math-c at a prompt, as `mathc-verify repl` runs it. One numeric session across inputs; an error
// is reported with its caret and the session goes on. Besides statements, an input may be one of the session's
// commands: help [NAME], who, clear [NAME...], format long|short, digits [N], exit or quit.
#pragma once

#include "core/session.hpp"

#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mathc::cli {

/// What the session answers to one input.
struct reply {
  std::string out;          ///< what the statements or the command print
  std::string err;          ///< a rendered error, or empty
  bool incomplete = false;  ///< a bracket is still open at the end: read another line and pass both, joined by '\n'
  bool quit = false;        ///< `exit` or `quit`
};

class interpreter {
 public:
  /// Runs one input: a session command, or statements (those before an error run and print).
  reply respond(const std::string& input);

  /// The commands, built-ins, constants and variables that begin with `prefix`, sorted, each once.
  std::vector<std::string> completions(std::string_view prefix) const;

 private:
  reply command(const std::string& word, const std::vector<std::string>& args);
  reply statements(const std::string& input);

  num::session session_;
  int inputs_ = 0;  ///< inputs so far, commands included: errors point into `<input 3>:1:5`
};

/// `help` with no name: the commands, the built-ins with their summaries, the constants and the operators.
std::string help_text();

/// `help NAME` for a built-in, a constant or a command; empty if `name` is none of those.
std::string help_text(std::string_view name);

/// The loop: reads inputs from `in` until end of input or `exit`, writes replies to `out` and `err`. On a terminal
/// (`terminal`), through the line editor with a prompt, line editing, completion and the history kept in
/// `history_file` (none when empty); otherwise line by line, without a prompt. Returns the exit status: 2 when
/// input that is not a terminal had an error (a script fed to it failed), else 0. Each input may evaluate for
/// `seconds` (--timeout); one that runs out of time or memory is an error, and the session goes on. Each of
/// `loads` (--load) is run first, as `load FILE`; one that fails is exit status 2 before any input.
int run_repl(std::istream& in, std::ostream& out, std::ostream& err, bool terminal, const std::string& history_file,
             std::optional<double> seconds = std::nullopt, const std::vector<std::string>& loads = {});

/// Where the history is kept: $MATHC_HISTORY if set (empty: no history), else ~/.mathc_verify_history.
std::string default_history_file();

}  // namespace mathc::cli
