// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_list.cpp: `mathc-verify list [SUITE.mcv ...]`: the suites' identities, `suite.name  expected  statement`.
#include "cli/cli.hpp"

#include "proofs/select.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <functional>
#include <iostream>
#include <memory>

namespace mathc::cli {
namespace {

struct list_settings {
  std::vector<std::string> files;
  std::vector<std::string> filters;
};

int list_command(const list_settings& s) {
  std::ostream& out = std::cout;
  std::ostream& err = std::cerr;
  try {
    std::vector<std::string> dirs{"proofs"};
#ifdef MATHC_PROOFS_DIR
    dirs.push_back(MATHC_PROOFS_DIR);
#endif
    proofs::loaded_suites const loaded = proofs::load_suites(proofs::suite_files(s.files, dirs));
    for (const auto& e : loaded.errors) err << e.rendered;

    std::vector<const proofs::identity*> const all = proofs::identities_of(loaded.suites);
    std::vector<std::string> names;
    for (const auto* id : all) names.push_back(id->suite + "." + id->name);
    std::vector<std::size_t> const chosen = proofs::select(names, s.filters);
    std::size_t width = 0;
    for (std::size_t k : chosen) width = std::max(width, names[k].size());
    for (std::size_t k : chosen) {
      std::string const expected = proofs::to_string(all[k]->expected);
      out << names[k] << std::string(width - names[k].size(), ' ') << "  " << expected
          << std::string(5 - expected.size(), ' ') << "  " << all[k]->statement() << "\n";
    }
    return loaded.errors.empty() ? exit_ok : exit_bad_input;
  } catch (const error& e) {
    err << "mathc-verify list: error: " << e.what() << "\n";
  }
  return exit_bad_input;
}

}  // namespace

std::function<int()> add_list_command(CLI::App& app) {
  auto s = std::make_shared<list_settings>();
  auto* cmd = app.add_subcommand("list", "List the suites' identities: suite.name, expected verdict, statement");
  cmd->add_option("suites", s->files, "Suite files (.mcv); every proofs/*.mcv when none is named")
      ->check(CLI::ExistingFile);
  cmd->add_option("--filter", s->filters, "Only the identities whose suite.name matches GLOB (repeatable)")
      ->type_name("GLOB")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->footer("Exit status: 0, or 2 when a suite file does not parse (its diagnostic is printed).");
  return [s] { return list_command(*s); };
}

}  // namespace mathc::cli
