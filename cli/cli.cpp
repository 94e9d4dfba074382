// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/cli.hpp"

#include "cli/algebra.hpp"

#include <CLI/CLI.hpp>

#include <functional>
#include <iostream>
#include <iterator>

namespace mathc::cli {

// The commands of issue 4 each register their own subcommand and options, and return what to run when it is
// given (cli/cmd_run.cpp, cli/cmd_prove.cpp, cli/cmd_list.cpp).
std::function<int()> add_run_command(CLI::App& app);
std::function<int()> add_prove_command(CLI::App& app);
std::function<int()> add_list_command(CLI::App& app);
std::function<int()> add_diff_command(CLI::App& app);  // cli/cmd_diff.cpp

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

  auto const run_action = add_run_command(app);
  auto const prove_action = add_prove_command(app);
  auto const list_action = add_list_command(app);
  auto const diff_action = add_diff_command(app);
  auto const algebra_action = add_algebra_commands(app);  // expand, matrix, classify: cli/algebra.hpp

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
  if (app.got_subcommand("run")) return run_action();
  if (app.got_subcommand("prove")) return prove_action();
  if (app.got_subcommand("list")) return list_action();
  if (app.got_subcommand("diff")) return diff_action();
  if (auto const status = algebra_action()) return *status;
  return exit_bad_input;
}

}  // namespace mathc::cli
