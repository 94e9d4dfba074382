// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/matrix.cpp: coefficients of a linear map by differentiation, with the test that it is linear.
#include "symbolic/matrix.hpp"

#include <algorithm>

namespace mathc::sym {

using GiNaC::ex;

namespace {

/// The width of `s` on a terminal: its UTF-8 code points (`°` is one).
std::size_t width(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

std::string pad_left(const std::string& s, std::size_t w) { return std::string(w - std::min(w, width(s)), ' ') + s; }

}  // namespace

linear_map matrix_of(const sym::symbolic_backend::value& v, const variable& wrt, const std::string& what) {
  std::vector<GiNaC::realsymbol> symbols;
  linear_map m;
  for (const auto& n : symbol_names(wrt)) {
    symbols.push_back(symbol(n));
    m.column_labels.push_back(n);
  }
  std::vector<ex> parts;
  for (int part = 0; part < (v.complex ? 2 : 1); ++part)
    for (std::size_t k = 0; k < v.elements.size(); ++k) {
      std::string label = "[" + std::to_string(k) + "]";
      if (v.rows > 1 && v.cols > 1) label = "[" + std::to_string(k % v.rows) + "," + std::to_string(k / v.rows) + "]";
      m.row_labels.push_back(v.complex ? (part ? "im" : "re") + label : label);
      parts.push_back(part ? v.elements[k].im : v.elements[k].re);
    }

  std::string const prefix = what + " is not linear in " + wrt.name + ": ";
  GiNaC::exmap at_zero;
  for (const auto& s : symbols) at_zero[s] = 0;
  for (std::size_t r = 0; r < parts.size(); ++r) {
    ex const p = parts[r].expand();
    // Substituted into the normal form's numerator and denominator, which are polynomials: a pole at V = 0 is a
    // zero denominator, found without GiNaC throwing "division by zero" (which leaks what it was building).
    ex const nd = GiNaC::normal(p).numer_denom();
    ex const den_at_zero = nd.op(1).subs(at_zero).expand();
    if (den_at_zero.is_zero())
      throw not_linear(prefix + m.row_labels[r] + " has no value where " + wrt.name + " = 0");
    ex const constant = GiNaC::normal(nd.op(0).subs(at_zero) / den_at_zero);
    if (!constant.is_zero())
      throw not_linear(prefix + m.row_labels[r] + " is " + print(constant, print_style::text, {}) + " where " +
                       wrt.name + " = 0, not 0");
    std::vector<ex> row;
    for (std::size_t j = 0; j < symbols.size(); ++j) {
      ex const d = p.diff(symbols[j]);
      for (std::size_t i = 0; i <= j; ++i) {
        ex const dd = GiNaC::normal(d.diff(symbols[i]));
        if (!dd.is_zero())
          throw not_linear(prefix + "the derivative of " + m.row_labels[r] + " by " + m.column_labels[i] +
                           " and " + m.column_labels[j] + " is " + print(dd, print_style::text, {}) + ", not 0");
      }
      row.push_back(GiNaC::normal(d));
    }
    m.entries.push_back(std::move(row));
  }
  return m;
}

std::string to_text(const linear_map& m, const std::vector<variable>& variables) {
  std::vector<std::vector<std::string>> cells;
  std::vector<std::size_t> widths(m.column_labels.size(), 0);
  std::size_t label_width = 0;
  for (std::size_t j = 0; j < m.column_labels.size(); ++j) widths[j] = width(m.column_labels[j]);
  for (std::size_t r = 0; r < m.entries.size(); ++r) {
    label_width = std::max(label_width, width(m.row_labels[r]));
    std::vector<std::string> row;
    for (std::size_t j = 0; j < m.entries[r].size(); ++j) {
      row.push_back(print(m.entries[r][j], print_style::text, variables));
      widths[j] = std::max(widths[j], width(row.back()));
    }
    cells.push_back(std::move(row));
  }
  // One width for every column, so that the matrix reads as a grid.
  std::size_t const column_width = widths.empty() ? 0 : *std::max_element(widths.begin(), widths.end());
  std::fill(widths.begin(), widths.end(), column_width);
  std::string out = std::string(label_width, ' ');
  for (std::size_t j = 0; j < m.column_labels.size(); ++j) out += "  " + pad_left(m.column_labels[j], widths[j]);
  out += "\n";
  for (std::size_t r = 0; r < cells.size(); ++r) {
    out += m.row_labels[r] + std::string(label_width - width(m.row_labels[r]), ' ');
    for (std::size_t j = 0; j < cells[r].size(); ++j) out += "  " + pad_left(cells[r][j], widths[j]);
    out += "\n";
  }
  return out;
}

std::string to_latex(const linear_map& m, const std::vector<variable>& variables) {
  std::string out = "\\begin{bmatrix}\n";
  for (std::size_t r = 0; r < m.entries.size(); ++r) {
    out += "  ";
    for (std::size_t j = 0; j < m.entries[r].size(); ++j)
      out += (j ? " & " : "") + print(m.entries[r][j], print_style::latex, variables);
    out += r + 1 < m.entries.size() ? " \\\\\n" : "\n";
  }
  return out + "\\end{bmatrix}\n";
}


}  // namespace mathc::sym
