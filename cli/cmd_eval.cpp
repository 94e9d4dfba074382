// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_eval.cpp: `mathc-verify eval`.
#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/option_checks.hpp"

#include "core/lang/diagnostic.hpp"
#include "core/lang/source.hpp"
#include "core/session.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <ostream>
#include <unistd.h>

namespace mathc::cli {

int eval(const std::string& text, const std::string& source_name, std::ostream& out, std::ostream& err) {
  lang::source_file const file{source_name, text};
  num::session session;
  try {
    session.run(file, [&](const std::string& printed) { out << printed << std::flush; });
  } catch (const error& e) {
    if (e.span()) err << lang::render(file, e);
    else err << source_name << ": error: " << e.what() << "\n";
    return exit_bad_input;
  }
  return exit_ok;
}

action add_eval_command(CLI::App& app) {
  auto statements = std::make_shared<std::string>();
  auto bounds = std::make_shared<limit_settings>();
  auto* cmd = app.add_subcommand("eval", "Run Math-c statements and print what Math-c prints");
  cmd->add_option("statements,--statements", *statements, "Statements; read from standard input when omitted or '-'");
  add_limit_options(*cmd, *bounds, "the statements (for each input, at the REPL)");
  cmd->footer("Example: mathc-verify eval 'q = cos(pi/6) <-> sin(pi/6)*[0 0 1]; q^[0 1 0 0]^q°'\n"
              "Without statements on a terminal: the REPL (mathc-verify repl).");
  return [statements, bounds] {
    if (statements->empty() && ::isatty(0)) return repl(*bounds);
    limit_this_process(*bounds);
    if (statements->empty() || *statements == "-")
      return eval(lang::read_source(std::cin, "<stdin>").text, "<stdin>", std::cout, std::cerr);
    return eval(*statements, "<eval>", std::cout, std::cerr);
  };
}

}  // namespace mathc::cli
