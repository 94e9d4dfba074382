// SPDX-License-Identifier: GPL-2.0-or-later
// cli/json_output.hpp: the JSON that `expand`, `matrix` and `list --expand` write, built with nlohmann-json from
// the data symbolic/ returns; and the inputs of a counterexample, as every report writes them. One line each, ending in a newline where it is a whole output.
#pragma once

#include "proofs/judge/verdict.hpp"
#include "symbolic/matrix.hpp"
#include "symbolic/print.hpp"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace mathc::cli {

/// `{"components": ["...", ...]}` for a real value, `{"re": [...], "im": [...]}` for a complex one, each the whole
/// component in GiNaC syntax, then `"shape": [rows, cols]`, and `"denominator"` when there is a common one.
nlohmann::ordered_json expansion_json(const sym::expansion& e);

/// `{"matrix": [["U0", ...], ...], "rows": ["[0]", ...], "columns": ["V0", ...]}`.
nlohmann::ordered_json matrix_json(const sym::linear_map& m, const std::vector<sym::variable>& variables);

/// `doc`, an object, as one JSON document that reads, greps and diffs line by line: each element of its array
/// `rows` on a line of its own, every other key on its own line, in the object's order. Invalid UTF-8 in a message
/// is replaced rather than thrown on: the document is always written.
void write_json_document(std::ostream& out, const nlohmann::ordered_json& doc, const std::string& rows);

/// `x`, or null when it is not finite (JSON has no infinity or NaN).
nlohmann::ordered_json number_or_null(double x);

/// `{"U": [1, 0, 0, 0], "k": -1, "z": [0, 1]}`: a scalar as a number, a complex one as [re, im], a quaternion as
/// the list of its components; a component that is not finite as null.
nlohmann::ordered_json inputs_json(const std::vector<proofs::input_value>& inputs);

}  // namespace mathc::cli
