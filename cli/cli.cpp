// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/cli.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <iterator>

namespace mathc::cli {

int main(int argc, char** argv) {
  CLI::App app{"mathc-verify: the Math-c quaternion algebra, executable and checkable"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mathc-verify 0.1.0");

  std::string statements;
  auto* eval_cmd = app.add_subcommand("eval", "Run Math-c statements and print what Math-c prints");
  eval_cmd->add_option("statements", statements, "Statements; read from standard input when omitted or '-'");
  eval_cmd->footer("Example: mathc-verify eval 'q = cos(pi/6) <-> sin(pi/6)*[0 0 1]; q^[0 1 0 0]^q°'");

  std::vector<std::string> files;
  auto* doctest_cmd =
      app.add_subcommand("doctest", "Run the `>>>` transcripts of Markdown files and compare their output");
  doctest_cmd->add_option("files", files, "Markdown files")->required()->check(CLI::ExistingFile);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int const status = app.exit(e);
    return status == 0 ? exit_ok : exit_bad_input;
  }

  if (*eval_cmd) {
    if (statements.empty() || statements == "-") {
      std::string text(std::istreambuf_iterator<char>(std::cin), {});
      return eval(text, "<stdin>", std::cout, std::cerr);
    }
    return eval(statements, "<eval>", std::cout, std::cerr);
  }
  if (*doctest_cmd) return doctest(files, std::cout, std::cerr);
  return exit_bad_input;
}

}  // namespace mathc::cli
