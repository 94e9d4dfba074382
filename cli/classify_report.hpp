// SPDX-License-Identifier: GPL-2.0-or-later
// cli/classify_report.hpp: the classification of `mathc-verify classify` (proofs/compare/classify.hpp) as a text or
// Markdown table with footnotes, or as JSON.
#pragma once

#include "proofs/compare/classify.hpp"

#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

namespace mathc::cli {

enum class classify_format { text, markdown, json };

/// "text", "md" (or "markdown") or "json"; nullopt for anything else.
std::optional<classify_format> parse_classify_format(std::string_view name);

/// `proved`, `refuted [1]`, `conditional [2]`; ` !` after a verdict that does not meet the expectation; `-` for
/// no identity.
std::string cell_text(const proofs::classification& c, std::size_t row, std::size_t column);

/// The footnote's text: `classify.cb.commutative: U*V == V*U: U=[0 1 0 0] V=[1 0 0 0] gives [0 2 0 0]`,
/// `UNEXPECTED (expected holds)` before the evidence when the verdict does not meet the expectation.
std::string footnote_text(const proofs::classification& c, std::size_t number);

/// The table. Text: aligned columns, with a row per property and a column per product (so that it fits a
/// terminal) unless `transpose`; Markdown: a row per product and a column per property unless `transpose`; then
/// the footnotes and a summary line with the seed. JSON: `{"rows": [{"key", "title", "cells": {PROPERTY:
/// {"verdict", "expected", "ok", "identity", "statement", "evidence", "footnote", "condition",
/// "counterexample"}}}], "columns": [{"key", "title"}], "footnotes": [{"number", "identity", "text"}],
/// "seed", "summary": {"total", "ok", "unexpected", "errors"}}`.
void write_classification(std::ostream& out, const proofs::classification& c, classify_format format,
                          bool transpose = false);

}  // namespace mathc::cli
