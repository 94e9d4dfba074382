// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/json_output.hpp"

namespace mathc::cli {

nlohmann::ordered_json expansion_json(const sym::expansion& e) {
  sym::expansion_texts const t = sym::texts_of(e);
  nlohmann::ordered_json out;
  if (e.complex) {
    out["re"] = t.re;
    out["im"] = t.im;
  } else {
    out["components"] = t.re;
  }
  out["shape"] = {e.rows, e.cols};
  if (!t.denominator.empty()) out["denominator"] = t.denominator;
  return out;
}

nlohmann::ordered_json matrix_json(const sym::linear_map& m, const std::vector<sym::variable>& variables) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : m.entries) {
    nlohmann::ordered_json entries = nlohmann::ordered_json::array();
    for (const auto& x : row) entries.push_back(sym::print(x, sym::print_style::text, variables));
    rows.push_back(std::move(entries));
  }
  return {{"matrix", std::move(rows)}, {"rows", m.row_labels}, {"columns", m.column_labels}};
}

}  // namespace mathc::cli
