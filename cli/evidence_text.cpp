// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/evidence_text.hpp"

#include "core/format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <type_traits>
#include <variant>

namespace mathc::cli {

using namespace proofs;  // the words are about the engine's records throughout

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

std::string joined(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

/// The condition as the text report shows it: a factor of more than this many terms is named, not printed (the
/// JSON report and the baseline carry it whole).
constexpr std::size_t shown_terms = 16;

/// `why`, with %1 the estimate of a declined proof and %2 its limit.
std::string with_figures(std::string why, const step::declined& d) {
  char estimate[32], limit[32];
  std::snprintf(estimate, sizeof estimate, d.estimated_terms ? "%.3g" : "unknown", d.estimated_terms.value_or(0));
  std::snprintf(limit, sizeof limit, "%.15g", d.max_terms);
  why.replace(why.find("%1"), 2, estimate);
  why.replace(why.find("%2"), 2, limit);
  return why;
}

std::string describe_declined(const step::declined& d) {
  switch (d.why) {
    case step::declined::reason::case_split:
      return with_figures("not expanded: its residual is estimated at about %1 terms (more than --max-terms %2), "
                          "and a case split on a condition needs it whole", d);
    case step::declined::reason::far_too_large:
      return with_figures("not expanded: its residual is estimated at about %1 terms, over a thousand times "
                          "--max-terms %2", d);
    case step::declined::reason::too_large:
      return with_figures("not expanded past --max-terms %2 terms (its residual is estimated at about %1)", d);
    case step::declined::reason::not_factored:
      return with_figures("not factored: its residual was not shown to be 0, and is estimated at about %1 terms "
                          "(more than --max-terms %2)", d);
  }
  return "not expanded";
}

/// A step in words, by its kind.
struct step_words {
  std::string operator()(const step::declined& s) const { return describe_declined(s); }
  std::string operator()(const step::checked& s) const {
    return "checked exactly at " + plural(s.points, "random point") + (s.on_condition ? " on the condition" : "");
  }
  std::string operator()(const step::unchecked&) const {
    return "the symbolic proof could not be checked: no real point of the condition was found where the identity "
           "is defined, and a condition without one proves nothing";
  }
  std::string operator()(const step::undecided_constant& s) const {
    std::string const label = s.component ? "[" + std::to_string(*s.component) + "] = " : "";
    return "whether the constant " + label + s.constant + " is 0 cannot be decided (about " + s.approximately + ")";
  }
  std::string operator()(const step::unsettled_roots&) const {
    return "the residual has square roots whose signs did not settle whether it is 0";
  }
  std::string operator()(const step::not_shown_on_condition& s) const {
    if (s.points == 0)
      return "not proved on the condition, and no real point of it was found where the identity is defined";
    return "the residual was not shown to vanish where the condition holds; it is 0 at " +
           plural(s.points, "exact point") + " on it";
  }
  std::string operator()(const step::rejected_factor& s) const {
    const condition_factor& f = s.factor;
    std::string const shown = f.reading.empty() ? f.text : f.reading;
    return "not a condition, as no point of it was found where the identity is defined: " +
           (f.terms > shown_terms ? "a factor of " + std::to_string(f.terms) + " terms" : shown) + " = 0";
  }
  std::string operator()(const step::proof_stopped& s) const { return "the symbolic proof stopped: " + s.reason; }
  std::string operator()(const step::proof_failed& s) const { return describe(s.what, std::nullopt); }
  std::string operator()(const step::residual_without_counterexample&) const {
    return "the residual is not 0, but no exact counterexample was found";
  }
  std::string operator()(const step::undefined_in_doubles&) const {
    return "every trial, in doubles, is undefined where the exact values are defined: Math-c's doubles and the "
           "exact values disagree, and the verdict is about the exact values";
  }
  std::string operator()(const step::stopped& s) const { return s.why; }
};

/// Whether a step is said before the trials (what stopped or replaced the proof) rather than after them.
bool said_first(const proof_step& s) {
  return std::holds_alternative<step::declined>(s) || std::holds_alternative<step::proof_failed>(s) ||
         std::holds_alternative<step::residual_without_counterexample>(s);
}

}  // namespace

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

std::string describe(const exact_points& e) {
  std::string const note = "holds at " + std::to_string(e.points) + " exact random points of [-" +
                           std::to_string(e.range) + ", " + std::to_string(e.range) + "]";
  std::optional<std::size_t> const d = e.bound_degree();
  if (!d) return note + " (no degree bound: the identity is not rational, so no error probability)";
  return note + ", error probability <= (" + std::to_string(*d) + "/" + std::to_string(e.set_size()) + ")^" +
         std::to_string(e.points) + " = " + num::format_number(*e.error_probability());
}

std::string describe(const proof_step& s) { return std::visit(step_words{}, s); }

std::string describe(const failure& f, const std::optional<counterexample>& counter) {
  switch (f.what) {
    case failure::kind::evaluation: return f.detail.empty() ? "the identity could not be evaluated" : f.detail;
    case failure::kind::stopped: return f.detail.empty() ? "the work stopped without a result" : f.detail;
    case failure::kind::undefined_everywhere: return "undefined at every input tried";
    case failure::kind::undefined_at_exact_points:
      return "undefined at every exact point tried; where the trials in doubles found values, they are rounding";
    case failure::kind::condition_without_real_points:
      return "the condition has no real solution: " + f.detail + " is never 0";
    case failure::kind::unsound_proof:
      return "internal error: the symbolic proof says LHS - RHS = 0, but " +
             (counter ? "at " + format_inputs(counter->inputs) + " it is exactly [" + joined(counter->difference, ", ") + "]"
                      : std::string("an exact point says not")) +
             "; a step of the prover is unsound: please report it";
    case failure::kind::unsound_factor:
      return "internal error: " + f.detail + " divides the residual, but at a point where it is 0 the residual is [" +
             joined(f.values, ", ") + "]; please report it";
    case failure::kind::proof_contradicted:
      return "the symbolic proof and the exact counterexample disagree: a bug in a backend";
  }
  return "unknown reason";
}

std::string message_of(const result& r) {
  std::vector<std::string> notes;
  for (const auto& s : r.steps)
    if (std::holds_alternative<step::stopped>(s)) notes.push_back(describe(s));
  if (r.failure) notes.push_back(describe(*r.failure, r.counter));
  if (r.how == method::replay && r.got == verdict::numeric) notes.push_back("holds exactly at the replayed inputs " + r.trials.replayed);
  if (r.points) notes.push_back(describe(*r.points));
  for (const auto& s : r.steps)
    if (said_first(s)) notes.push_back(describe(s));
  const trial_record& t = r.trials;
  if (t.skipped) notes.push_back("skipped " + plural(t.skipped, "input") + " where it is undefined: " + t.skip_reason);
  if (r.find_step<step::undefined_in_doubles>()) notes.push_back(describe(step::undefined_in_doubles{}));
  if (t.condition_unsolvable)
    notes.push_back("the condition could not be solved for any input component, so the trials could not be drawn on it");
  if (t.unsatisfiable)
    notes.push_back(std::to_string(t.unsatisfiable) + " drawn inputs had no real solution of the condition and were not used");
  for (const auto& s : r.steps)
    if (!said_first(s) && !std::holds_alternative<step::stopped>(s) && !std::holds_alternative<step::undefined_in_doubles>(s))
      notes.push_back(describe(s));
  return joined(notes, "; ");
}

std::string evidence_detail(const result& r) {
  std::string out;
  std::string const notes = message_of(r);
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
    case verdict::conditional: out = "holds when " + shown_condition(r); break;
    case verdict::numeric: out = "no counterexample in " + plural(r.trials.run, "trial") + ", not proved"; break;
    case verdict::error:
      out = notes.empty() ? std::string("unknown reason") : notes;
      if (r.diagnostic && r.diagnostic->file) out = r.diagnostic->place() + ": " + out;
      return out;
  }
  if (!notes.empty()) out += (out.empty() ? "(" : " (") + notes + ")";
  return out;
}

std::string evidence_line(const result& r) {
  std::string const detail = evidence_detail(r);
  std::string const name = to_string(r.got);
  if (detail.empty()) return name;
  // `proved where P == Q` and `proved (note)` read as one phrase; the others are `verdict: evidence`.
  return name + (r.got == verdict::proved ? " " : ": ") + detail;
}

}  // namespace mathc::cli
