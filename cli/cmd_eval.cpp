// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_eval.cpp: `mathc-verify eval`.
#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/option_checks.hpp"

#include "core/lang/diagnostic.hpp"
#include "core/lang/source.hpp"
#include "core/lang/mode.hpp"
#include "core/session.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include <iostream>
#include <memory>
#include <ostream>
#include <unistd.h>

namespace mathc::cli {

namespace {

/// The digits a line `format long`, `format short` or `digits N` sets, as the REPL's commands of those names do;
/// nullopt for any other line. A bad argument is a mathc::error.
std::optional<int> digits_command(std::string_view line) {
  std::istringstream in{std::string(line)};
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  if (words.empty() || (words[0] != "format" && words[0] != "digits")) return std::nullopt;
  if (words.size() > 1 && (words[1][0] == '=' || words[1][0] == '(')) return std::nullopt;  // a variable named so
  if (words[0] == "format") {
    if (words.size() == 1 || (words.size() == 2 && words[1] == "short")) return num::short_digits;
    if (words.size() == 2 && words[1] == "long") return num::long_digits;
    throw error("format takes 'long' or 'short'");
  }
  char* end = nullptr;
  long const n = words.size() == 2 ? std::strtol(words[1].c_str(), &end, 10) : 0;
  if (words.size() != 2 || *end != '\0' || n < 1 || n > 17) throw error("digits takes a whole number from 1 to 17");
  return static_cast<int>(n);
}

}  // namespace

int eval(const std::string& text, const std::string& source_name, std::ostream& out, std::ostream& err,
         quat_mode mode) {
  lang::source_file const file{source_name, text};
  num::session session;
  // The statements between `format`/`digits` lines run in turn, each from a copy of the text with the other
  // lines blanked, so that a message's line and column are those of the whole text.
  auto const run = [&](std::size_t begin, std::size_t end) {
    if (begin >= end) return;
    std::string part = text;
    for (std::size_t k = 0; k < part.size(); ++k)
      if ((k < begin || k >= end) && part[k] != '\n') part[k] = ' ';
    session.run(lang::source_file{source_name, part}, [&](const std::string& printed) { out << printed << std::flush; });
  };
  std::size_t line_begin = 0, chunk = 0, line_number = 1;
  try {
    if (mode == quat_mode::dual) session.run(lang::source_file{"<--mode>", "QuaternionMode(1)"}, [](const std::string&) {});
    for (; line_begin <= text.size(); ++line_number) {
      std::size_t const line_end = std::min(text.find('\n', line_begin), text.size());
      if (auto const digits = digits_command(std::string_view(text).substr(line_begin, line_end - line_begin))) {
        run(chunk, line_begin);
        session.set_digits(*digits);
        chunk = line_end + 1;
      }
      line_begin = line_end + 1;
    }
    run(chunk, text.size());
  } catch (const error& e) {
    if (e.span()) err << lang::render(file, e);
    else err << source_name << ":" << (line_begin <= text.size() ? std::to_string(line_number) + ":" : std::string())
             << " error: " << e.what() << "\n";
    return exit_bad_input;
  }
  return exit_ok;
}

action add_eval_command(CLI::App& app) {
  auto statements = std::make_shared<std::string>();
  auto mode = std::make_shared<std::string>("default");
  auto bounds = std::make_shared<limit_settings>();
  auto* cmd = app.add_subcommand("eval", "Run Math-c statements and print what Math-c prints");
  cmd->add_option("statements,--statements", *statements, "Statements; read from standard input when omitted or '-'");
  cmd->add_option("--mode", *mode, "QuaternionMode of complex quaternions at the start, as QuaternionMode(1) sets dual")
      ->check(CLI::IsMember({"default", "dual"}))
      ->capture_default_str();
  add_limit_options(*cmd, *bounds, "the statements (for each input, at the REPL)");
  cmd->footer("Example: mathc-verify eval 'q = cos(pi/6) <-> sin(pi/6)*[0 0 1]; q^[0 1 0 0]^q°'\n"
              "A line 'format long', 'format short' or 'digits N' sets the digits printed, as at the REPL.\n"
              "Without statements on a terminal: the REPL (mathc-verify repl).");
  return [statements, mode, bounds] {
    if (statements->empty() && ::isatty(0)) return repl(*bounds);
    limit_this_process(*bounds);
    quat_mode const m = *parse_mode(*mode);  // CLI11 checked it
    if (statements->empty() || *statements == "-")
      return eval(lang::read_source(std::cin, "<stdin>").text, "<stdin>", std::cout, std::cerr, m);
    return eval(*statements, "<eval>", std::cout, std::cerr, m);
  };
}

}  // namespace mathc::cli
