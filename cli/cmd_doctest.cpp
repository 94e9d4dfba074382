// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_doctest.cpp: `mathc-verify doctest FILE...`.
#include "cli/cli.hpp"
#include "cli/console_doctest.hpp"
#include "cli/command.hpp"
#include "cli/option_checks.hpp"

#include "cli/doctest.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/lang/files.hpp"
#include "core/lang/source.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>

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

/// The console transcripts of the page at `path` (cli/console_doctest.hpp): each run, its output compared with
/// the page's, or, with `update`, written into the page. Counts what passed and failed.
void check_console(const std::string& path, const std::string& text, bool update, double seconds, std::ostream& out,
                   std::size_t& passed, std::size_t& failed) {
  std::vector<console_example> const examples = console_examples(text);
  if (examples.empty()) return;
  std::error_code ec;
  std::string const program = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  std::string const folder = std::filesystem::absolute(std::filesystem::path(path)).parent_path().string();
  std::vector<std::string> outputs;
  std::size_t mismatched = 0;
  for (const auto& e : examples) {
    outputs.push_back(run_console_command(e.command, program, folder, seconds));
    if (outputs.back() == e.expected) continue;
    ++mismatched;
    if (update) continue;
    out << path << ":" << e.line + 1 << ": mismatch in $ " << e.command << "\n"
        << "  expected: " << indent(e.expected.empty() ? "(nothing)\n" : e.expected, "            ") << "\n"
        << "  got:      " << indent(outputs.back().empty() ? "(nothing)\n" : outputs.back(), "            ") << "\n";
  }
  if (update && mismatched) lang::replace_file(path, with_outputs(text, examples, outputs));
  out << path << ": " << examples.size() << " console commands, "
      << (update ? std::to_string(mismatched) + " updated" : std::to_string(mismatched) + " failed") << "\n";
  passed += examples.size() - (update ? 0 : mismatched);
  failed += update ? 0 : mismatched;
}

int doctest(const std::vector<std::string>& files, std::ostream& out, std::ostream& err, const limit_settings& bounds,
            bool update) {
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
    if (report.examples) out << path << ": " << report.examples << " examples, " << report.failures.size() << " failed\n";
    passed += report.examples - report.failures.size();
    failed += report.failures.size();
    check_console(path, text, update, bounds.timeout, out, passed, failed);
  }
  out << "doctest: " << passed << " passed, " << failed << " failed\n";
  return failed ? exit_unexpected_verdict : exit_ok;
}

action add_doctest_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto bounds = std::make_shared<limit_settings>();
  auto update = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("doctest",
                                 "Run the `>>>` transcripts and the `$ mathc-verify` console transcripts of Markdown "
                                 "files and compare their output");
  cmd->add_option("files", *files, "Markdown files")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--update", *update,
                "Write what each console command prints now into the page, in place of the output shown");
  add_limit_options(*cmd, *bounds, "each file's examples (each console command's)");
  cmd->footer("A console transcript is a ```console block, or a block indented by four spaces whose first line is\n"
              "'$ mathc-verify ...': each '$ ' line runs in bash in the page's folder, and must print the lines under\n"
              "it exactly (standard output and standard error together).");
  return [files, bounds, update] { return doctest(*files, std::cout, std::cerr, *bounds, *update); };
}

}  // namespace mathc::cli
