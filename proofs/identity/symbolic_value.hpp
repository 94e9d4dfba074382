// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/identity/symbolic_value.hpp: one expression evaluated over symbolic inputs declared as a suite declares
// them, for `expand` and `matrix` and for the embedding API (proofs/api/mathc.hpp).
#pragma once

#include "core/lang/mode.hpp"
#include "core/lang/source.hpp"
#include "symbolic/print.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace mathc::proofs {

/// An expression evaluated over symbolic inputs.
struct symbolic_result {
  sym::symbolic_backend::value value;
  std::vector<sym::variable> variables;  ///< the declared inputs, in order
};

/// Parses `file` as one expression and `vars` as a suite's declarations (`vars` and `let` groups separated by
/// `;`), and evaluates the expression with each input its symbols (docs/suites.md, "Symbols") in `mode`. Errors
/// are written to `err`, rendered with their place in `file` where they have one (`<expand>:1:5: error: ...` and
/// a caret), else after `who` (`mathc-verify expand: error: `); nullopt then.
std::optional<symbolic_result> evaluate_symbolically(const lang::source_file& file, const std::string& vars,
                                                     quat_mode mode, const std::string& who, std::ostream& err);

}  // namespace mathc::proofs
