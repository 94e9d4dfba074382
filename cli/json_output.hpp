// SPDX-License-Identifier: GPL-2.0-or-later
// cli/json_output.hpp: the JSON that `expand`, `matrix` and `list --expand` write, built with nlohmann-json from
// the data symbolic/ returns. One line each, ending in a newline where it is a whole output.
#pragma once

#include "symbolic/matrix.hpp"
#include "symbolic/print.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace mathc::cli {

/// `{"components": ["...", ...]}` for a real value, `{"re": [...], "im": [...]}` for a complex one, each the whole
/// component in GiNaC syntax, then `"shape": [rows, cols]`, and `"denominator"` when there is a common one.
nlohmann::ordered_json expansion_json(const sym::expansion& e);

/// `{"matrix": [["U0", ...], ...], "rows": ["[0]", ...], "columns": ["V0", ...]}`.
nlohmann::ordered_json matrix_json(const sym::linear_map& m, const std::vector<sym::variable>& variables);

}  // namespace mathc::cli
