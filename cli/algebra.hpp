// SPDX-License-Identifier: GPL-2.0-or-later
// cli/algebra.hpp: the commands that show the algebra's formulas, `expand`, `matrix` and `classify`
// (cli/cmd_expand.cpp, cli/cmd_matrix.cpp, cli/cmd_classify.cpp), and the symbolic evaluation they share.
#pragma once

#include "proofs/identity/symbolic_value.hpp"
#include "proofs/run/worker.hpp"
#include "symbolic/print.hpp"

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace mathc::cli {

using proofs::symbolic_result;

/// proofs::evaluate_symbolically() for the command COMMAND: `text` is the source `<COMMAND>`, `mode` "default" or
/// "dual", and an error without a place is "mathc-verify COMMAND: error: ...".
inline std::optional<symbolic_result> evaluate_symbolically(const std::string& command, const std::string& text,
                                                            const std::string& vars, const std::string& mode,
                                                            std::ostream& err) {
  return proofs::evaluate_symbolically({"<" + command + ">", text}, vars,
                                       parse_mode(mode).value_or(quat_mode::standard),
                                       "mathc-verify " + command + ": error: ", err);
}

/// Runs `body(out, err)` in a worker under `bounds` (`expand` and `matrix` may expand without end): its standard
/// output is printed here, its errors go to standard error as it makes them. Returns its exit status, or 2 with
/// "mathc-verify COMMAND: error: timed out after 10 s" (or the memory limit) when it broke a limit.
int run_bounded(const std::string& command, const proofs::limits& bounds,
                const std::function<int(std::ostream& out, std::ostream& err)>& body);

}  // namespace mathc::cli
