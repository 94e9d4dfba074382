// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/matrix.cpp: coefficients of a linear map by differentiation, with the test that it is linear.
#include "symbolic/matrix.hpp"

#include <algorithm>
#include <new>
#include <optional>

namespace mathc::sym {

using GiNaC::ex;

namespace {

/// The width of `s` on a terminal: its UTF-8 code points (`°` is one).
std::size_t width(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

std::string pad_left(const std::string& s, std::size_t w) { return std::string(w - std::min(w, width(s)), ' ') + s; }

bool has_any(const ex& e, const std::vector<GiNaC::realsymbol>& symbols) {
  return std::any_of(symbols.begin(), symbols.end(), [&](const GiNaC::realsymbol& s) { return e.has(s); });
}

/// The first part of `e` that keeps it from being a polynomial in `symbols` whose coefficients are free of them:
/// a function of them (abs is sqrt(x^2), sin, cos), a power of them by other than a natural number, a power by
/// them (0^(V1-1)). Nothing when there is none: `e` is built from the symbols by + and * and natural powers only.
/// With `rational`, powers by negative integers are allowed too: the part that keeps `e` from being rational.
std::optional<ex> non_polynomial_part(const ex& e, const std::vector<GiNaC::realsymbol>& symbols,
                                      bool rational = false) {
  if (!has_any(e, symbols) || GiNaC::is_a<GiNaC::symbol>(e)) return std::nullopt;
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    for (std::size_t k = 0; k < e.nops(); ++k)
      if (auto part = non_polynomial_part(e.op(k), symbols, rational)) return part;
    return std::nullopt;
  }
  if (GiNaC::is_a<GiNaC::power>(e) && !has_any(e.op(1), symbols) &&
      e.op(1).info(rational ? GiNaC::info_flags::integer : GiNaC::info_flags::nonnegint))
    return non_polynomial_part(e.op(0), symbols, rational);
  return e;
}

/// True when `e` is 0 at `point`, or has no value there (0^0, a division by zero): a pole. No number is used.
bool vanishes_or_undefined_at(const ex& e, const GiNaC::exmap& point) {
  try {
    return GiNaC::normal(e.subs(point)).is_zero();
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception&) {
    return true;
  }
}

std::string text(const ex& e) { return print(e, print_style::text, {}); }

/// The row of `part`'s derivatives by `symbols` when `part` is linear in them: in normal form N/D, D is free of
/// them and N is a polynomial in them of degree at most 1 whose coefficients are free of them, without a constant
/// term. All tests exact: normal() and expand(). !!! Throws a mathc::error, `head` ("WHAT is not linear in V: "),
/// then what is wrong with the component `label` ("[0]"), when it is not.
std::vector<ex> linear_row(const ex& part, const std::vector<GiNaC::realsymbol>& symbols,
                           const std::vector<std::string>& labels, const std::string& wrt, const std::string& head,
                           const std::string& label) {
  std::string const prefix = head + label;
  GiNaC::exmap at_zero;
  for (const auto& s : symbols) at_zero[s] = 0;
  // The normal form's numerator and denominator are polynomials in the symbols and in whatever is not rational
  // (sqrt(V0^2), cos(V0)), which GiNaC treats as further symbols; the numerator comes expanded.
  ex nd, numerator;
  try {
    nd = GiNaC::normal(part).numer_denom();
    numerator = nd.op(0).expand();
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception&) {
    // GiNaC divided by zero expanding 0^(V1-1) as 0^V1 * 0^-1: when the part is not even rational in V, that is
    // the reason to give; otherwise the division by zero is (matrix_of()).
    if (auto const bad = non_polynomial_part(part, symbols, true))
      throw error(prefix + " is not a polynomial in " + wrt + "'s components: it has " + text(*bad));
    throw;
  }
  ex const denominator = nd.op(1);
  if (has_any(denominator, symbols)) {
    // A pole at V = 0 is found by substituting into the denominator, without dividing.
    if (vanishes_or_undefined_at(denominator, at_zero)) throw error(prefix + " has no value where " + wrt + " = 0");
    throw error(prefix + " divides by " + text(denominator) + ", which depends on " + wrt);
  }
  if (auto const bad = non_polynomial_part(numerator, symbols))
    throw error(prefix + " is not a polynomial in " + wrt + "'s components: it has " + text(*bad));
  // Now N is a polynomial in the symbols: substitution and differentiation are exact and cannot divide.
  ex const constant = GiNaC::normal(numerator.subs(at_zero) / denominator);
  if (!constant.is_zero()) throw error(prefix + " is " + text(constant) + " where " + wrt + " = 0, not 0");
  std::vector<ex> row, derivatives;
  for (std::size_t j = 0; j < symbols.size(); ++j) {
    ex const d = numerator.diff(symbols[j]).expand();
    for (std::size_t i = 0; i <= j; ++i) {
      ex const dd = GiNaC::normal(d.diff(symbols[i]) / denominator);
      if (!dd.is_zero())
        throw error(head + "the derivative of " + label + " by " + labels[i] + " and " + labels[j] + " is " + text(dd) +
                    ", not 0");
    }
    derivatives.push_back(d);
    row.push_back(GiNaC::normal(d / denominator));
  }
  // The structural test itself: each derivative free of the symbols, and N - sum_j V_j dN/dV_j zero (no constant
  // term, no term of degree 2 or more). Implied by the above for a polynomial; checked, not assumed.
  ex rest = numerator;
  for (std::size_t j = 0; j < symbols.size(); ++j) {
    if (has_any(row[j], symbols))
      throw error(prefix + " has the derivative " + text(row[j]) + " by " + labels[j] + ", which depends on " + wrt);
    rest -= symbols[j] * derivatives[j];
  }
  if (!GiNaC::normal(rest).is_zero())
    throw error(prefix + " is not of the form M*" + wrt + ": " + text(GiNaC::normal(rest / denominator)) + " is left");
  return row;
}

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

  for (std::size_t r = 0; r < parts.size(); ++r) {
    try {
      m.entries.push_back(linear_row(parts[r], symbols, m.column_labels, wrt.name,
                                     what + " is not linear in " + wrt.name + ": ", m.row_labels[r]));
    } catch (const error&) {
      throw;
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {  // GiNaC's: its words name its functions, ours the component
      throw error(symbolic_failure(e) + " in component " + m.row_labels[r], error_kind::domain);
    }
  }
  return m;
}

std::string symbolic_failure(const std::exception& e) {
  if (dynamic_cast<const GiNaC::pole_error*>(&e)) return "division by zero";
  return foreign_message(e);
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
