// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/classify.hpp: the classification report of `mathc-verify classify`: the identities of a suite named
// `ROW.PROPERTY` (proofs/classify.mcv: `cb.associative`, `hamilton.composition`), decided by the runner and laid
// out as a table, a row per product, a column per property, each cell the verdict with its evidence in a footnote.
#pragma once

#include "proofs/runner.hpp"
#include "proofs/suite.hpp"
#include "proofs/verdict.hpp"

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mathc::proofs {

struct classification {
  struct heading {
    std::string key;    ///< `cb`, `associative`: the part of the identity's name
    std::string title;  ///< `CB product U*V`, `associative`: for people
  };
  struct cell {
    std::size_t result = 0;               ///< index into `results`
    std::optional<std::size_t> footnote;  ///< 1-based; refuted, conditional, numeric, error, or unexpected
  };
  std::vector<heading> rows, columns;  ///< rows and columns in the order the file first names them
  std::vector<std::vector<std::optional<cell>>> cells;  ///< cells[row][column]; empty where the file has none
  std::vector<result> results;
  std::vector<std::size_t> footnotes;  ///< footnotes[n - 1] is the result footnote n is about
  std::uint64_t seed = 0;
};

/// `{"cb", "associative"}` from `cb.associative`: the row is what comes before the first `.`. A name without
/// one is a property of the row named after the suite.
std::pair<std::string, std::string> split_name(const result& r);

/// The title of a row or a column key: `CB product U*V` for `cb`, `left alternative` for `left_alternative`;
/// a key it does not know, with `_` read as a space.
std::string row_title(std::string_view key);
std::string column_title(std::string_view key);

/// Lays out decided results. Footnotes are numbered row by row, column by column.
classification tabulate(std::vector<result> results, std::uint64_t seed);

/// Decides every identity of `s` with the runner (`options.jobs` at a time, `options.timeout` per proof) and
/// tabulates them.
classification classify(const suite& s, const run_options& options,
                        const std::function<void(std::size_t, std::size_t)>& progress = {});

/// Every cell's verdict meets the file's expectation.
bool all_ok(const classification& c);

enum class classify_format { text, markdown, json };

/// "text", "md" (or "markdown") or "json"; nullopt for anything else.
std::optional<classify_format> parse_classify_format(std::string_view name);

/// `proved`, `refuted [1]`, `conditional [2]`; ` !` after a verdict that does not meet the expectation; `-` for
/// no identity.
std::string cell_text(const classification& c, std::size_t row, std::size_t column);

/// The footnote's text: `classify.cb.commutative: U*V == V*U: U=[0 1 0 0] V=[1 0 0 0] gives [0 2 0 0]`,
/// `UNEXPECTED (expected holds)` before the evidence when the verdict does not meet the expectation.
std::string footnote_text(const classification& c, std::size_t number);

/// The table. Text: aligned columns, with a row per property and a column per product (so that it fits a
/// terminal) unless `transpose`; Markdown: a row per product and a column per property unless `transpose`; then
/// the footnotes and a summary line with the seed. JSON: `{"rows": [{"key", "title", "cells": {PROPERTY:
/// {"verdict", "expected", "ok", "identity", "statement", "evidence", "footnote", "condition",
/// "counterexample"}}}], "columns": [{"key", "title"}], "footnotes": [{"number", "identity", "text"}],
/// "seed", "summary": {"total", "ok", "unexpected", "errors"}}`.
void write_classification(std::ostream& out, const classification& c, classify_format format,
                          bool transpose = false);

}  // namespace mathc::proofs
