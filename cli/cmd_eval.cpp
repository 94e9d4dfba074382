// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_eval.cpp: `mathc-verify eval`.
#include "cli/cli.hpp"

#include "core/lang/diagnostic.hpp"
#include "core/session.hpp"

#include <ostream>

namespace mathc::cli {

int eval(const std::string& text, const std::string& source_name, std::ostream& out, std::ostream& err) {
  lang::source_file const file{source_name, text};
  lang::session session;
  try {
    session.run(file, [&](const std::string& printed) { out << printed << std::flush; });
  } catch (const lang::located_error& e) {
    err << lang::render(file, e);
    return exit_bad_input;
  } catch (const error& e) {
    err << source_name << ": error: " << e.what() << "\n";
    return exit_bad_input;
  }
  return exit_ok;
}

}  // namespace mathc::cli
