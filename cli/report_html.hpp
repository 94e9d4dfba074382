// SPDX-License-Identifier: GPL-2.0-or-later
// cli/report_html.hpp: a run's results as one self-contained HTML page (`run --format html`, docs/reports.md).
#pragma once

#include "cli/report.hpp"
#include "proofs/identity/suite.hpp"

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace mathc::cli {

/// The summary, a table of the verdicts with each statement typeset, and for each refuted or conditional identity
/// an inline SVG plot of |LHS - RHS| along the segment from the first-found input to the shrunk counterexample; for
/// a conditional identity also a slice over two input components showing where it holds. No script, no font and
/// no other file is referred to: the page opens offline. The page is well-formed XML as well as HTML, so that any
/// XML parser can check it. Plots need `report::residuals`.
void write_html(std::ostream& out, const report& r);

/// `id` evaluated numerically at each point, as report::residuals gives it: undefined where it cannot be evaluated.
std::vector<residual_sample> residuals_at(const proofs::identity& id, const std::vector<input_point>& points);

/// A Math-c statement as HTML: names in <var>, numbers and operators in spans, `==` as `=`, every character escaped.
std::string typeset_statement(std::string_view statement);

}  // namespace mathc::cli
