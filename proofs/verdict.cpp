// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/verdict.cpp: verdict names, which verdicts meet which expectation, and a result's line of evidence.
#include "proofs/verdict.hpp"

#include "core/format.hpp"

#include <algorithm>
#include <string_view>

namespace mathc::proofs {

const char* to_string(expectation e) {
  switch (e) {
    case expectation::holds: return "holds";
    case expectation::fails: return "fails";
  }
  return "?";
}

const char* to_string(verdict v) {
  switch (v) {
    case verdict::proved: return "proved";
    case verdict::refuted: return "refuted";
    case verdict::conditional: return "conditional";
    case verdict::numeric: return "numeric";
    case verdict::error: return "error";
  }
  return "?";
}

bool meets(verdict v, expectation e) {
  switch (e) {
    case expectation::holds: return v == verdict::proved || v == verdict::numeric;
    case expectation::fails: return v == verdict::refuted || v == verdict::conditional;
  }
  return false;
}

summary summarize(const std::vector<result>& results) {
  summary s;
  s.total = results.size();
  for (const auto& r : results) {
    if (r.ok()) ++s.ok;
    else if (r.got == verdict::error) ++s.errors;
    else ++s.unexpected;
    if (r.got == verdict::numeric) ++s.unproved;
  }
  return s;
}

std::string format_input(const input_value& v) {
  if (!v.exact.empty()) {
    if (v.exact.size() == 1) return v.exact[0];
    std::string out = "[";
    for (std::size_t k = 0; k < v.exact.size(); ++k) out += (k ? " " : "") + v.exact[k];
    return out + "]";
  }
  auto const& c = v.components;
  if (c.size() == 1) return v.complex ? num::format_number(c[0]) : num::format_number(c[0].real());
  if (c.size() == 4) {
    if (v.complex) return num::format_quat(num::cquat(c[0], c[1], c[2], c[3]));
    return num::format_quat(num::quat(c[0].real(), c[1].real(), c[2].real(), c[3].real()));
  }
  // Neither a scalar nor a quaternion: the engine does not make these, but print it rather than lose it.
  std::string out = "[";
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (k) out += ' ';
    out += v.complex ? num::format_number(c[k]) : num::format_number(c[k].real());
  }
  return out + "]";
}

std::string format_inputs(const std::vector<input_value>& inputs) {
  std::string out;
  for (const auto& v : inputs) {
    if (!out.empty()) out += ' ';
    out += v.name + "=" + format_input(v);
  }
  return out;
}

namespace {

/// `[a b c d]`, or `a` alone.
std::string bracketed(const std::vector<std::string>& elements) {
  if (elements.size() == 1) return elements[0];
  std::string out = "[";
  for (std::size_t k = 0; k < elements.size(); ++k) out += (k ? " " : "") + elements[k];
  return out + "]";
}

/// An exact element longer than this gets its decimals beside it.
constexpr std::size_t long_exact = 12;

/// The exact value, then ` ≈ ` and its decimals when one of its elements is long.
std::string exact_and_decimal(const std::vector<std::string>& exact, const std::vector<std::string>& decimal) {
  bool const long_one =
      decimal.size() == exact.size() &&
      std::any_of(exact.begin(), exact.end(), [](const std::string& e) { return e.size() > long_exact; });
  return bracketed(exact) + (long_one ? " ≈ " + bracketed(decimal) : "");
}

}  // namespace

std::string format_counterexample(const counterexample& c) {
  std::string out = format_inputs(c.inputs);
  if (!c.difference.empty())
    out += (out.empty() ? "gives lhs - rhs = " : " gives lhs - rhs = ") +
           exact_and_decimal(c.difference, c.sides.difference_decimal);
  if (!c.exact) out += out.empty() ? "(not checked exactly)" : " (not checked exactly)";
  return out;
}

std::string format_sides(const counterexample& c) {
  if (c.sides.lhs.empty()) return "";
  std::string const lhs = "lhs = " + exact_and_decimal(c.sides.lhs, c.sides.lhs_decimal);
  std::string const rhs = "rhs = " + exact_and_decimal(c.sides.rhs, c.sides.rhs_decimal);
  return lhs.size() + rhs.size() > 100 ? lhs + "\n" + rhs : lhs + ", " + rhs;
}

namespace {

/// The `given` clause of a statement `LHS == RHS given P == Q`, or empty.
std::string given_clause(const std::string& statement) {
  std::string_view constexpr keyword = " given ";
  auto const at = statement.rfind(keyword);
  return at == std::string::npos ? std::string() : statement.substr(at + keyword.size());
}

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

/// The condition as the text report shows it: a factor of more than this many terms is named, not printed (the
/// JSON report and the baseline carry it whole).
constexpr std::size_t shown_terms = 16;

}  // namespace

std::string qualified_name(const result& r) { return r.suite + "." + r.name; }

std::string shown_condition(const result& r) {
  if (r.condition_factors.empty()) return (r.condition ? *r.condition : std::string("?")) + " = 0";
  std::string out;
  std::vector<std::string> hidden;
  for (const auto& f : r.condition_factors) {
    std::string const& text = f.reading.empty() ? f.text : f.reading;
    bool const sum = f.reading.empty() ? f.terms > 1 : text.find_first_of("+-") != std::string::npos;
    std::string piece = r.condition_factors.size() > 1 && sum ? "(" + text + ")" : text;
    if (f.terms > shown_terms) {
      piece = "F" + std::to_string(hidden.size() + 1);
      hidden.push_back(piece + " a factor of " + std::to_string(f.terms) + " terms");
    }
    out += (out.empty() ? "" : " * ") + piece;
  }
  if (hidden.empty()) return out + " = 0";
  std::string where;
  for (const auto& h : hidden) where += (where.empty() ? "" : ", ") + h;
  return out + " = 0, with " + where + " (the JSON report has the whole condition)";
}

std::string evidence_detail(const result& r) {
  std::string out;
  std::vector<std::string> notes;
  if (r.message && r.got != verdict::error) notes.push_back(*r.message);
  switch (r.got) {
    case verdict::proved: {
      std::string const given = given_clause(r.statement);
      if (!given.empty()) out = "where " + given;
      break;
    }
    case verdict::refuted:
      if (r.counter) {
        out = format_counterexample(*r.counter);
      } else if (!r.residual.empty()) {
        out = "residual " + r.residual.front() + (r.residual.size() > 1 ? ", ..." : "");
      }
      break;
    case verdict::conditional: {
      out = "holds when " + shown_condition(r);
      break;
    }
    case verdict::numeric:
      out = "no counterexample in " + plural(r.trials, "trial") + ", not proved";
      break;
    case verdict::error:
      out = r.message ? *r.message : std::string("unknown reason");
      if (r.diagnostic && r.diagnostic->file) out = r.diagnostic->place() + ": " + out;
      break;
  }
  // The runner's message says how many trials were skipped and why (proofs/runner.cpp); `skipped` is not
  // repeated here.
  if (!notes.empty()) {
    out += out.empty() ? "(" : " (";
    for (std::size_t k = 0; k < notes.size(); ++k) out += (k ? "; " : "") + notes[k];
    out += ")";
  }
  return out;
}

std::string result::evidence() const {
  std::string const detail = evidence_detail(*this);
  std::string const name = to_string(got);
  if (detail.empty()) return name;
  // `proved where P == Q` and `proved (note)` read as one phrase; the others are `verdict: evidence`.
  return name + (got == verdict::proved ? " " : ": ") + detail;
}

}  // namespace mathc::proofs
