// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_doctest.cpp: `mathc-verify doctest FILE...`.
#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/option_checks.hpp"

#include "cli/doctest.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/lang/source.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <ostream>
#include <sstream>

namespace mathc::cli {
namespace {

/// Each line of `text` after the first indented to line up under a label.
std::string indent(const std::string& text, const std::string& pad) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '\n') out += pad;
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == '\n')) out.pop_back();
  return out;
}

}  // namespace

int doctest(const std::vector<std::string>& files, std::ostream& out, std::ostream& err, const limit_settings& bounds) {
  std::size_t passed = 0, failed = 0;
  proofs::limit_address_space(*parse_bytes(bounds.max_memory));  // bytes_check passed it
  for (const auto& path : files) {
    lang::set_time_limit(bounds.timeout);  // for each page
    std::string text;
    try {
      text = lang::read_source(path).text;
    } catch (const error& e) {
      if (e.kind() != error_kind::file) throw;
      err << lang::render(e);
      return exit_bad_input;
    }
    doctest_report const report = run_doctest(text);
    for (const auto& f : report.failures) {
      out << path << ":" << f.line << ": mismatch in >>> " << f.statement << "\n"
          << "  expected: " << indent(f.expected.empty() ? "(nothing)\n" : f.expected, "            ") << "\n"
          << "  got:      " << indent(f.got.empty() ? "(nothing)\n" : f.got, "            ") << "\n";
    }
    out << path << ": " << report.examples << " examples, " << report.failures.size() << " failed\n";
    passed += report.examples - report.failures.size();
    failed += report.failures.size();
  }
  out << "doctest: " << passed << " passed, " << failed << " failed\n";
  return failed ? exit_unexpected_verdict : exit_ok;
}

action add_doctest_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto bounds = std::make_shared<limit_settings>();
  auto* cmd = app.add_subcommand("doctest", "Run the `>>>` transcripts of Markdown files and compare their output");
  cmd->add_option("files", *files, "Markdown files")->required()->check(CLI::ExistingFile);
  add_limit_options(*cmd, *bounds, "each file's examples");
  return [files, bounds] { return doctest(*files, std::cout, std::cerr, *bounds); };
}

}  // namespace mathc::cli
