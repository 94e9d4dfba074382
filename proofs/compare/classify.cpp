// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/compare/classify.cpp: the classification table and its layout from the identities' names.
#include "proofs/compare/classify.hpp"

#include "proofs/judge/verdict.hpp"
#include "proofs/identity/select.hpp"

#include <algorithm>
#include <map>
#include <ostream>

namespace mathc::proofs {
namespace {

struct known {
  const char* key;
  const char* title;
};

// The properties in the order the report shows them; a property the file adds comes after these.
constexpr known known_columns[] = {
    {"associative", "associative"},
    {"commutative", "commutative"},
    {"anticommutative_vector", "anticommutative (vector part)"},
    {"flexible", "flexible"},
    {"left_alternative", "left alternative"},
    {"right_alternative", "right alternative"},
    {"power_associative", "power-associative"},
    {"moufang_left", "Moufang (left)"},
    {"moufang_right", "Moufang (right)"},
    {"moufang_middle_left", "Moufang (middle, left)"},
    {"moufang_middle_right", "Moufang (middle, right)"},
    {"composition", "norm multiplicative"},
    {"left_identity", "left identity x0"},
    {"right_identity", "right identity x0"},
    {"identity", "identity x0"},
    {"left_inverse", "left inverse"},
    {"right_inverse", "right inverse"},
    {"inverse", "inverse"},
    {"prose_inverse", "inverse U/sumsq(U)"},
    {"conj_reverses", "(UV)° = V°U°"},
    {"conj_swaps", "(UV)° = VU"},
};

constexpr known known_rows[] = {
    {"cb", "CB product U*V"},
    {"hamilton", "Hamilton product U^V"},
    {"cquat_default", "cquat A^B, default mode"},
    {"cquat_dual", "cquat A^B, dual mode"},
};

std::string underscores_as_spaces(std::string_view key) {
  std::string out(key);
  std::replace(out.begin(), out.end(), '_', ' ');
  return out;
}

}  // namespace

std::pair<std::string, std::string> split_name(const result& r) {
  auto const dot = r.name.find('.');
  if (dot == std::string::npos) return {r.suite, r.name};
  return {r.name.substr(0, dot), r.name.substr(dot + 1)};
}

std::string row_title(std::string_view key) {
  for (const auto& k : known_rows)
    if (key == k.key) return k.title;
  return underscores_as_spaces(key);
}

std::string column_title(std::string_view key) {
  for (const auto& k : known_columns)
    if (key == k.key) return k.title;
  return underscores_as_spaces(key);
}

classification tabulate(std::vector<result> results, std::uint64_t seed) {
  classification c;
  c.seed = seed;
  c.results = std::move(results);
  std::vector<std::string> row_keys, column_keys;
  for (const auto& r : c.results) {
    auto const [row, column] = split_name(r);
    if (std::find(row_keys.begin(), row_keys.end(), row) == row_keys.end()) row_keys.push_back(row);
    if (std::find(column_keys.begin(), column_keys.end(), column) == column_keys.end()) column_keys.push_back(column);
  }
  auto rank = [](const std::string& key) {
    std::size_t k = 0;
    for (; k < std::size(known_columns); ++k)
      if (key == known_columns[k].key) break;
    return k;
  };
  std::stable_sort(column_keys.begin(), column_keys.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  for (const auto& k : row_keys) c.rows.push_back({k, row_title(k)});
  for (const auto& k : column_keys) c.columns.push_back({k, column_title(k)});

  c.cells.assign(c.rows.size(), std::vector<std::optional<classification::cell>>(c.columns.size()));
  for (std::size_t i = 0; i < c.results.size(); ++i) {
    auto const [row, column] = split_name(c.results[i]);
    auto const r = std::find(row_keys.begin(), row_keys.end(), row) - row_keys.begin();
    auto const k = std::find(column_keys.begin(), column_keys.end(), column) - column_keys.begin();
    c.cells[r][k] = classification::cell{i, std::nullopt};
  }
  for (auto& row : c.cells)
    for (auto& cell : row) {
      if (!cell) continue;
      const result& res = c.results[cell->result];
      if (res.got != verdict::proved || !res.ok()) {
        c.footnotes.push_back(cell->result);
        cell->footnote = c.footnotes.size();
      }
    }
  return c;
}

classification classify(const suite& s, const run_options& options,
                        const progress_callback& progress) {
  std::vector<const identity*> ids;
  for (const auto& id : s.identities) ids.push_back(&id);
  return tabulate(run(ids, options, progress), options.seed);
}

bool all_ok(const classification& c) {
  return std::all_of(c.results.begin(), c.results.end(), [](const result& r) { return r.ok(); });
}

}  // namespace mathc::proofs
