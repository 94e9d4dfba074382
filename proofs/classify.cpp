// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/classify.cpp: the classification table, its layout from the identities' names, and its renderers.
#include "proofs/classify.hpp"

#include "proofs/baseline.hpp"
#include "proofs/verdict.hpp"
#include "proofs/select.hpp"

#include <nlohmann/json.hpp>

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

/// The width of `s` on a terminal: its UTF-8 code points (`°` is one).
std::size_t width(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

std::string pad(const std::string& s, std::size_t w) { return s + std::string(w - std::min(w, width(s)), ' '); }


nlohmann::json input_json(const input_value& v) {
  nlohmann::json values = nlohmann::json::array();
  for (const auto& c : v.components) {
    if (v.complex) values.push_back({c.real(), c.imag()});
    else values.push_back(c.real());
  }
  return values;
}

/// `|` escaped and `*`, `^`, `_` kept from becoming emphasis: a title in Markdown.
std::string markdown(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|' || c == '*' || c == '_' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

void write_json(std::ostream& out, const classification& c) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    nlohmann::ordered_json cells = nlohmann::ordered_json::object();
    for (std::size_t k = 0; k < c.columns.size(); ++k) {
      const auto& cell = c.cells[r][k];
      if (!cell) continue;
      const result& res = c.results[cell->result];
      nlohmann::ordered_json j;
      j["verdict"] = to_string(res.got);
      j["expected"] = to_string(res.expected);
      j["ok"] = res.ok();
      j["identity"] = qualified_name(res);
      j["statement"] = res.statement;
      j["evidence"] = res.evidence();
      j["footnote"] = cell->footnote ? nlohmann::ordered_json(*cell->footnote) : nlohmann::ordered_json();
      j["condition"] = res.condition ? nlohmann::ordered_json(*res.condition) : nlohmann::ordered_json();
      if (res.counter) {
        nlohmann::ordered_json ce = nlohmann::ordered_json::object();
        for (const auto& v : res.counter->inputs) ce[v.name] = input_json(v);
        j["counterexample"] = ce;
      } else {
        j["counterexample"] = nullptr;
      }
      cells[c.columns[k].key] = j;
    }
    rows.push_back({{"key", c.rows[r].key}, {"title", c.rows[r].title}, {"cells", cells}});
  }
  nlohmann::ordered_json columns = nlohmann::ordered_json::array();
  for (const auto& h : c.columns) columns.push_back({{"key", h.key}, {"title", h.title}});
  nlohmann::ordered_json notes = nlohmann::ordered_json::array();
  for (std::size_t n = 1; n <= c.footnotes.size(); ++n)
    notes.push_back({{"number", n}, {"identity", qualified_name(c.results[c.footnotes[n - 1]])}, {"text", footnote_text(c, n)}});
  summary const s = summarize(c.results);
  nlohmann::ordered_json j;
  j["rows"] = rows;
  j["columns"] = columns;
  j["footnotes"] = notes;
  j["seed"] = c.seed;
  j["summary"] = {{"total", s.total}, {"ok", s.ok}, {"unexpected", s.unexpected}, {"errors", s.errors}};
  out << j.dump() << "\n";
}

/// `N identities: N ok, N unexpected, N errors; seed S`, as `run` ends.
std::string summary_line(const classification& c) {
  summary const s = summarize(c.results);
  return std::to_string(s.total) + " identities: " + std::to_string(s.ok) + " ok, " + std::to_string(s.unexpected) +
         " unexpected, " + std::to_string(s.errors) + " errors; seed " + std::to_string(c.seed);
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
                        const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<const identity*> ids;
  for (const auto& id : s.identities) ids.push_back(&id);
  return tabulate(run(ids, options, progress), options.seed);
}

bool all_ok(const classification& c) {
  return std::all_of(c.results.begin(), c.results.end(), [](const result& r) { return r.ok(); });
}

std::optional<classify_format> parse_classify_format(std::string_view name) {
  if (name == "text") return classify_format::text;
  if (name == "md" || name == "markdown") return classify_format::markdown;
  if (name == "json") return classify_format::json;
  return std::nullopt;
}

std::string cell_text(const classification& c, std::size_t row, std::size_t column) {
  const auto& cell = c.cells[row][column];
  if (!cell) return "-";
  const result& r = c.results[cell->result];
  std::string out = to_string(r.got);
  if (cell->footnote) out += " [" + std::to_string(*cell->footnote) + "]";
  if (!r.ok()) out += " !";
  return out;
}

std::string footnote_text(const classification& c, std::size_t number) {
  const result& r = c.results[c.footnotes[number - 1]];
  std::string out = qualified_name(r) + ": " + r.statement + ": ";
  if (!r.ok()) out += std::string("UNEXPECTED (expected ") + to_string(r.expected) + "): ";
  std::string const detail = evidence_detail(r);
  out += std::string(to_string(r.got)) + (detail.empty() ? "" : ", " + detail);
  return out;
}

void write_classification(std::ostream& out, const classification& c, classify_format format, bool transpose) {
  if (format == classify_format::json) return write_json(out, c);

  // grid[i][j]: the table as shown, its first row the headings and its first column the labels.
  bool const products_down = format == classify_format::markdown ? !transpose : transpose;
  std::vector<std::vector<std::string>> grid;
  auto title = [&](const classification::heading& h) {
    return format == classify_format::markdown ? markdown(h.title) : h.title;
  };
  if (products_down) {
    grid.push_back({format == classify_format::markdown ? "product" : ""});
    for (const auto& h : c.columns) grid[0].push_back(title(h));
    for (std::size_t r = 0; r < c.rows.size(); ++r) {
      grid.push_back({title(c.rows[r])});
      for (std::size_t k = 0; k < c.columns.size(); ++k) grid.back().push_back(cell_text(c, r, k));
    }
  } else {
    grid.push_back({"property"});
    for (const auto& h : c.rows) grid[0].push_back(title(h));
    for (std::size_t k = 0; k < c.columns.size(); ++k) {
      grid.push_back({title(c.columns[k])});
      for (std::size_t r = 0; r < c.rows.size(); ++r) grid.back().push_back(cell_text(c, r, k));
    }
  }

  if (format == classify_format::markdown) {
    for (std::size_t i = 0; i < grid.size(); ++i) {
      out << "|";
      for (const auto& s : grid[i]) out << " " << s << " |";
      out << "\n";
      if (i == 0) {
        out << "|";
        for (std::size_t j = 0; j < grid[0].size(); ++j) out << "---|";
        out << "\n";
      }
    }
    if (!c.footnotes.empty()) out << "\n";
    for (std::size_t n = 1; n <= c.footnotes.size(); ++n) {
      const result& r = c.results[c.footnotes[n - 1]];
      std::string const detail = evidence_detail(r);
      out << "- [" << n << "] `" << qualified_name(r) << "`: `" << r.statement << "`: "
          << (r.ok() ? "" : std::string("**unexpected** (expected ") + to_string(r.expected) + "): ")
          << to_string(r.got) << (detail.empty() ? "" : ", `" + detail + "`") << "\n";
    }
    out << "\n" << summary_line(c) << "\n";
    return;
  }

  std::vector<std::size_t> widths(grid[0].size(), 0);
  for (const auto& row : grid)
    for (std::size_t j = 0; j < row.size(); ++j) widths[j] = std::max(widths[j], width(row[j]));
  for (const auto& row : grid) {
    std::string line;
    for (std::size_t j = 0; j < row.size(); ++j) line += (j ? "  " : "") + pad(row[j], widths[j]);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << "\n";
  }
  if (!c.footnotes.empty()) out << "\n";
  for (std::size_t n = 1; n <= c.footnotes.size(); ++n) out << "[" << n << "] " << footnote_text(c, n) << "\n";
  out << "\n" << summary_line(c) << "\n";
}

}  // namespace mathc::proofs
