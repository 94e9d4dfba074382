// SPDX-License-Identifier: GPL-2.0-or-later
// cli/algebra.hpp: the commands that show the algebra's formulas, `expand`, `matrix` and `classify`
// (cli/cmd_expand.cpp, cli/cmd_matrix.cpp, cli/cmd_classify.cpp), and the symbolic evaluation they share.
#pragma once

#include "proofs/run/worker.hpp"
#include "symbolic/print.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace mathc::cli {

/// An expression evaluated over symbolic inputs.
struct symbolic_result {
  sym::symbolic_backend::value value;
  std::vector<sym::variable> variables;  ///< the declared inputs, in order
};

/// Parses `text` as one expression (source name `<COMMAND>`) and `vars` as a suite's declarations (`vars` and
/// `let` groups separated by `;`), and evaluates the expression with each input its symbols (docs/suites.md,
/// "Symbols") in `mode` ("default" or "dual"). Errors are written to `err`, rendered with their place in the
/// expression where they have one (`<expand>:1:5: error: ...` and a caret); nullopt then.
std::optional<symbolic_result> evaluate_symbolically(const std::string& command, const std::string& text,
                                                     const std::string& vars, const std::string& mode,
                                                     std::ostream& err);

/// Runs `body(out, err)` in a worker under `bounds` (`expand` and `matrix` may expand without end): its standard
/// output is printed here, its errors go to standard error as it makes them. Returns its exit status, or 2 with
/// "mathc-verify COMMAND: error: timed out after 10 s" (or the memory limit) when it broke a limit.
int run_bounded(const std::string& command, const proofs::limits& bounds,
                const std::function<int(std::ostream& out, std::ostream& err)>& body);

}  // namespace mathc::cli
