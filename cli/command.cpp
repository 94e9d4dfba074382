// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/command.hpp"

#include "cli/cli.hpp"
#include "core/lang/definitions.hpp"
#include "core/lang/source.hpp"
#include "proofs/run/runner.hpp"
#include "proofs/identity/suite.hpp"

#include <ostream>

namespace mathc::cli {

const std::vector<command>& commands() {
  static const std::vector<command> table{
      {"eval", add_eval_command},       {"doctest", add_doctest_command}, {"run", add_run_command},
      {"prove", add_prove_command},     {"list", add_list_command},       {"diff", add_diff_command},
      {"expand", add_expand_command},   {"matrix", add_matrix_command},   {"classify", add_classify_command},
      {"conform", add_conform_command}, {"repl", add_repl_command},     {"merge", add_merge_command},
  };
  return table;
}

int guarded(const std::string& name, std::ostream& err, const action& run) {
  try {
    return run();
  } catch (const proofs::interrupted&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    // An error with a place of its own (a file that cannot be read, a place in a file, a variant or the suite a
    // command built) is rendered there; any other is the command's.
    const auto* ours = dynamic_cast<const error*>(&e);
    lang::diagnostic const d = ours ? lang::diagnostic_of(*ours) : lang::diagnostic{};
    if (!d.place().empty()) err << lang::render(d);
    else err << "mathc-verify " << name << ": error: " << e.what() << "\n";
  }
  return exit_bad_input;
}

}  // namespace mathc::cli
