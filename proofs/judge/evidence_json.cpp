// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/judge/evidence_json.hpp"

#include "core/lang/error.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <string_view>

namespace mathc::proofs {
namespace {

using json = nlohmann::json;

/// The position of the name `j` among `names`.
template <std::size_t N>
std::size_t index_named(const json& j, const std::array<const char*, N>& names) {
  std::string const name = j.get<std::string>();
  for (std::size_t k = 0; k < N; ++k)
    if (name == names[k]) return k;
  throw error("an unknown evidence name: " + name);
}

/// The enumerator of E named `j`, `names` in the enumeration's order.
template <class E, std::size_t N>
E named(const json& j, const std::array<const char*, N>& names) {
  return static_cast<E>(index_named(j, names));
}

constexpr std::array<const char*, 6> method_names{"none", "replay", "trials", "symbolic", "case_split", "exact_points"};
constexpr std::array<const char*, 8> failure_names{
    "evaluation",  "stopped",       "undefined_everywhere", "undefined_at_exact_points", "condition_without_real_points",
    "unsound_proof", "unsound_factor", "proof_contradicted"};
constexpr std::array<const char*, 4> reason_names{"case_split", "far_too_large", "too_large", "not_factored"};
constexpr std::array<const char*, std::variant_size_v<proof_step>> step_names{
    "declined", "checked", "unchecked", "undecided_constant", "unsettled_roots", "not_shown_on_condition",
    "rejected_factor", "proof_stopped", "proof_failed", "residual_without_counterexample", "undefined_in_doubles",
    "stopped"};

template <class T>
json optional_json(const std::optional<T>& v) { return v ? json(*v) : json(nullptr); }
template <class T>
std::optional<T> optional_from(const json& j) { return j.is_null() ? std::nullopt : std::optional<T>(j.get<T>()); }

/// Each step's fields, to JSON and back; a step without fields has none.
struct step_fields {
  json& j;
  void operator()(const step::declined& s) const {
    j["reason"] = name_of(s.why);
    j["estimated_terms"] = s.estimated_terms ? number_json(*s.estimated_terms) : json(nullptr);
    j["max_terms"] = number_json(s.max_terms);
  }
  void operator()(const step::checked& s) const { j["points"] = s.points, j["on_condition"] = s.on_condition; }
  void operator()(const step::undecided_constant& s) const {
    j["component"] = optional_json(s.component), j["constant"] = s.constant, j["approximately"] = s.approximately;
  }
  void operator()(const step::not_shown_on_condition& s) const { j["points"] = s.points; }
  void operator()(const step::rejected_factor& s) const { j["factor"] = s.factor; }
  void operator()(const step::proof_stopped& s) const { j["reason"] = s.reason; }
  void operator()(const step::proof_failed& s) const { j["failure"] = s.what; }
  void operator()(const step::stopped& s) const { j["why"] = s.why; }
  template <class S>
  void operator()(const S&) const {}
};

struct step_reader {
  const json& j;
  void operator()(step::declined& s) const {
    s.why = named<step::declined::reason>(j.at("reason"), reason_names);
    if (!j.at("estimated_terms").is_null()) s.estimated_terms = j.at("estimated_terms").get<double>();
    s.max_terms = number_from_json(j.at("max_terms"));
  }
  void operator()(step::checked& s) const {
    s.points = j.at("points").get<std::size_t>(), s.on_condition = j.at("on_condition").get<bool>();
  }
  void operator()(step::undecided_constant& s) const {
    s.component = optional_from<std::size_t>(j.at("component"));
    s.constant = j.at("constant").get<std::string>(), s.approximately = j.at("approximately").get<std::string>();
  }
  void operator()(step::not_shown_on_condition& s) const { s.points = j.at("points").get<std::size_t>(); }
  void operator()(step::rejected_factor& s) const { s.factor = j.at("factor").get<condition_factor>(); }
  void operator()(step::proof_stopped& s) const { s.reason = j.at("reason").get<std::string>(); }
  void operator()(step::proof_failed& s) const { s.what = j.at("failure").get<failure>(); }
  void operator()(step::stopped& s) const { s.why = j.at("why").get<std::string>(); }
  template <class S>
  void operator()(S&) const {}
};

/// The step of alternative `index`, default-constructed.
template <std::size_t K = 0>
proof_step step_named(std::size_t index) {
  if constexpr (K < std::variant_size_v<proof_step>) {
    return index == K ? proof_step(std::in_place_index<K>) : step_named<K + 1>(index);
  } else {
    throw error("an unknown step");
  }
}

}  // namespace

json number_json(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
double number_from_json(const json& j) { return j.is_null() ? NAN : j.get<double>(); }

const char* name_of(method m) { return method_names.at(static_cast<std::size_t>(m)); }
const char* name_of(failure::kind k) { return failure_names.at(static_cast<std::size_t>(k)); }
const char* name_of(step::declined::reason r) { return reason_names.at(static_cast<std::size_t>(r)); }
const char* name_of(const proof_step& s) { return step_names.at(s.index()); }

void to_json(json& j, const trial_record& t) {
  j = json{{"run", t.run},
           {"skipped", t.skipped},
           {"skip_reason", t.skip_reason.empty() ? json(nullptr) : json(t.skip_reason)},
           {"unsatisfiable", t.unsatisfiable},
           {"condition_unsolvable", t.condition_unsolvable},
           {"max_error", number_json(t.max_error)},
           {"false_alarms", t.false_alarms},
           {"replayed", t.replayed.empty() ? json(nullptr) : json(t.replayed)}};
}

void from_json(const json& j, trial_record& t) {
  t.run = j.at("run").get<std::size_t>();
  t.skipped = j.at("skipped").get<std::size_t>();
  t.skip_reason = j.at("skip_reason").is_null() ? std::string() : j.at("skip_reason").get<std::string>();
  t.unsatisfiable = j.at("unsatisfiable").get<std::size_t>();
  t.condition_unsolvable = j.at("condition_unsolvable").get<bool>();
  t.max_error = number_from_json(j.at("max_error"));
  t.false_alarms = j.at("false_alarms").get<std::size_t>();
  t.replayed = j.at("replayed").is_null() ? std::string() : j.at("replayed").get<std::string>();
}

void to_json(json& j, const exact_points& e) {
  std::optional<double> const p = e.error_probability();
  j = json{{"points", e.points},
           {"range", e.range},
           {"set_size", e.set_size()},
           {"fractions", e.fractions},
           {"degree", optional_json(e.degree)},
           {"bound_degree", optional_json(e.bound_degree())},
           {"error_probability", p ? number_json(*p) : json(nullptr)}};
}

void from_json(const json& j, exact_points& e) {
  e.points = j.at("points").get<std::size_t>();
  e.range = j.at("range").get<std::size_t>();
  e.fractions = j.at("fractions").get<bool>();
  e.degree = optional_from<std::size_t>(j.at("degree"));
}

void to_json(json& j, const condition_factor& f) {
  j = json{{"text", f.text}, {"terms", f.terms}, {"reading", f.reading.empty() ? json(nullptr) : json(f.reading)}};
}

void from_json(const json& j, condition_factor& f) {
  f.text = j.at("text").get<std::string>();
  f.terms = j.at("terms").get<std::size_t>();
  f.reading = j.at("reading").is_null() ? std::string() : j.at("reading").get<std::string>();
}

void to_json(json& j, const failure& f) {
  j = json{{"kind", name_of(f.what)}, {"detail", f.detail}, {"values", f.values}};
}

void from_json(const json& j, failure& f) {
  f.what = named<failure::kind>(j.at("kind"), failure_names);
  f.detail = j.at("detail").get<std::string>();
  f.values = j.at("values").get<std::vector<std::string>>();
}

void step::to_json(json& j, const proof_step& s) {
  j = json{{"step", name_of(s)}};
  std::visit(step_fields{j}, s);
}

void step::from_json(const json& j, proof_step& s) {
  s = step_named(index_named(j.at("step"), step_names));
  std::visit(step_reader{j}, s);
}

void to_json(json& j, method m) { j = name_of(m); }
void from_json(const json& j, method& m) { m = named<method>(j, method_names); }

}  // namespace mathc::proofs
