// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_repl.cpp: `mathc-verify repl`.
#include "cli/command.hpp"
#include "cli/option_checks.hpp"
#include "cli/repl.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <unistd.h>

namespace mathc::cli {

int repl(const limit_settings& bounds, const std::vector<std::string>& loads) {
  proofs::limit_address_space(*parse_bytes(bounds.max_memory));  // bytes_check passed it
  return run_repl(std::cin, std::cout, std::cerr, ::isatty(0) && ::isatty(1), default_history_file(), bounds.timeout,
                  loads);
}

action add_repl_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("repl", "Math-c at a prompt: line editing, completion, history, help");
  auto bounds = std::make_shared<limit_settings>();
  auto loads = std::make_shared<std::vector<std::string>>();
  add_limit_options(*cmd, *bounds, "each input");
  cmd->add_option("--load", *loads, "Run the statements of FILE (its functions, say) before the first input (repeatable)")
      ->type_name("FILE");
  cmd->footer("On a terminal: a prompt, line editing, Tab to complete a name, and a history kept in\n"
              "~/.mathc_verify_history ($MATHC_HISTORY names another file; empty keeps none). Not on a terminal:\n"
              "line by line without a prompt, exit status 2 if any input had an error. Type 'help' at the prompt.\n"
              "eval with no statements on a terminal starts it too.");
  return [bounds, loads] { return repl(*bounds, *loads); };
}

}  // namespace mathc::cli
