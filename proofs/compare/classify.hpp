// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/compare/classify.hpp: the classification report of `mathc-verify classify`: the identities of a suite named
// `ROW.PROPERTY` (proofs/classify.mcv: `cb.associative`, `hamilton.composition`), decided by the runner and laid
// out as a table, a row per product, a column per property, each cell the verdict with its evidence in a footnote
// (written by cli/classify_report.hpp).
#pragma once

#include "proofs/run/runner.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/judge/verdict.hpp"

#include <cstdint>
#include <functional>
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
                        const progress_callback& progress = {});

/// Every cell's verdict meets the file's expectation.
bool all_ok(const classification& c);

}  // namespace mathc::proofs
