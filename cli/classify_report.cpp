// SPDX-License-Identifier: GPL-2.0-or-later
// cli/classify_report.cpp: the classification table as text, Markdown and JSON.
#include "cli/classify_report.hpp"

#include "cli/columns.hpp"
#include "cli/evidence_text.hpp"
#include "cli/json_output.hpp"
#include "proofs/identity/select.hpp"
#include "proofs/judge/verdict.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <ostream>

namespace mathc::cli {
namespace {

using proofs::classification;
using proofs::result;
using proofs::summarize;
using proofs::summary;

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
      j["evidence"] = evidence_line(res);
      j["footnote"] = cell->footnote ? nlohmann::ordered_json(*cell->footnote) : nlohmann::ordered_json();
      j["condition"] = res.condition ? nlohmann::ordered_json(*res.condition) : nlohmann::ordered_json();
      if (res.counter) {
        j["counterexample"] = inputs_json(res.counter->inputs);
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
    for (std::size_t j = 0; j < row.size(); ++j) widths[j] = std::max(widths[j], display_width(row[j]));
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

}  // namespace mathc::cli
