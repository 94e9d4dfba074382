// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/run/wire.cpp: results to JSON and back, with nlohmann-json.
#include "proofs/run/wire.hpp"

#include "core/lang/error.hpp"
#include "proofs/judge/evidence_json.hpp"

#include <nlohmann/json.hpp>


namespace mathc::proofs {
namespace {

using json = nlohmann::json;

json inputs_json(const std::vector<input_value>& inputs) {
  json out = json::array();
  for (const auto& v : inputs) {
    json components = json::array();
    for (auto z : v.components) components.push_back({number_json(z.real()), number_json(z.imag())});
    out.push_back({{"name", v.name}, {"complex", v.complex}, {"components", components}, {"exact", v.exact}});
  }
  return out;
}

std::vector<input_value> inputs_from(const json& j) {
  std::vector<input_value> out;
  for (const auto& v : j) {
    input_value in{v.at("name").get<std::string>(), v.at("complex").get<bool>(), {}, {}};
    for (const auto& z : v.at("components")) in.components.emplace_back(number_from_json(z.at(0)), number_from_json(z.at(1)));
    in.exact = v.at("exact").get<std::vector<std::string>>();
    out.push_back(std::move(in));
  }
  return out;
}

json result_json(const result& r) {
  json j{{"suite", r.suite},
         {"name", r.name},
         {"statement", r.statement},
         {"file", r.file},
         {"line", r.line},
         {"expected", static_cast<int>(r.expected)},
         {"got", static_cast<int>(r.got)},
         {"how", r.how},
         {"trials", r.trials},
         {"seconds", number_json(r.seconds)},
         {"residual", r.residual},
         {"condition_factors", r.condition_factors},
         {"steps", r.steps}};
  if (r.points) j["points"] = *r.points;
  if (r.condition) j["condition"] = *r.condition;
  if (r.failure) j["failure"] = *r.failure;
  // The place only: the receiver has the identity, and with it the file.
  if (r.diagnostic)
    j["diagnostic"] = {{"message", r.diagnostic->message}, {"offset", r.diagnostic->span.offset},
                       {"length", r.diagnostic->span.length}};
  if (r.counter)
    j["counter"] = {{"inputs", inputs_json(r.counter->inputs)},
                    {"first_found", inputs_json(r.counter->first_found)},
                    {"difference", r.counter->difference},
                    {"exact", r.counter->exact},
                    {"replay", r.counter->replay},
                    {"sides", {r.counter->sides.lhs, r.counter->sides.rhs, r.counter->sides.lhs_decimal,
                               r.counter->sides.rhs_decimal, r.counter->sides.difference_decimal}}};
  return j;
}

result result_from(const json& j) {
  result r;
  r.suite = j.at("suite").get<std::string>();
  r.name = j.at("name").get<std::string>();
  r.statement = j.at("statement").get<std::string>();
  r.file = j.at("file").get<std::string>();
  r.line = j.at("line").get<std::size_t>();
  int const expected = j.at("expected").get<int>(), got = j.at("got").get<int>();
  if (expected < 0 || expected > static_cast<int>(expectation::fails) || got < 0 ||
      got > static_cast<int>(verdict::error))
    throw error("unknown verdict");
  r.expected = static_cast<expectation>(expected);
  r.got = static_cast<verdict>(got);
  r.how = j.at("how").get<method>();
  r.trials = j.at("trials").get<trial_record>();
  r.seconds = number_from_json(j.at("seconds"));
  r.residual = j.at("residual").get<std::vector<std::string>>();
  r.condition_factors = j.at("condition_factors").get<std::vector<condition_factor>>();
  r.steps = j.at("steps").get<std::vector<proof_step>>();
  if (j.contains("points")) r.points = j.at("points").get<exact_points>();
  if (j.contains("condition")) r.condition = j.at("condition").get<std::string>();
  if (j.contains("failure")) r.failure = j.at("failure").get<proofs::failure>();
  if (j.contains("diagnostic")) {
    const json& d = j.at("diagnostic");
    r.diagnostic = lang::diagnostic{d.at("message").get<std::string>(), nullptr,
                                    {d.at("offset").get<std::size_t>(), d.at("length").get<std::size_t>()}, {}};
  }
  if (j.contains("counter")) {
    const json& c = j.at("counter");
    r.counter = counterexample{inputs_from(c.at("inputs")), inputs_from(c.at("first_found")),
                               c.at("difference").get<std::vector<std::string>>(), c.at("exact").get<bool>(),
                               c.at("replay").get<std::string>(), {}};
    const json& s = c.at("sides");
    using texts = std::vector<std::string>;
    r.counter->sides = {s.at(0).get<texts>(), s.at(1).get<texts>(), s.at(2).get<texts>(), s.at(3).get<texts>(),
                        s.at(4).get<texts>()};
  }
  return r;
}

/// One line of JSON. Invalid UTF-8 in a name or message is replaced rather than thrown on: the message must always
/// get through.
std::string line_of(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

/// `from` applied to the JSON of `text`; text that is not `what` is a mathc::error.
template <class F>
auto read(const std::string& text, const char* what, F from) {
  try {
    return from(json::parse(text));
  } catch (const std::exception& e) {  // json::exception, or an unknown name
    throw error(std::string("a worker sent back something that is not ") + what + ": " + e.what());
  }
}

}  // namespace

std::string serialize(const result& r) { return line_of(result_json(r)); }

result deserialize(const std::string& text) {
  return read(text, "a result", [](const json& j) { return result_from(j); });
}

std::string serialize(const request& q) {
  return line_of(json{{"identity", q.index}, {"stages", q.which == stages::all ? "all" : "without_proof"}});
}

request parse_request(const std::string& text) {
  return read(text, "a request", [](const json& j) {
    std::string const which = j.at("stages").get<std::string>();
    if (which != "all" && which != "without_proof") throw error("unknown stages: " + which);
    return request{j.at("identity").get<std::size_t>(), which == "all" ? stages::all : stages::without_proof};
  });
}

std::string serialize(const reply& r) { return line_of(json{{"final", r.final}, {"result", result_json(r.outcome)}}); }

reply parse_reply(const std::string& text) {
  return read(text, "a reply", [](const json& j) { return reply{j.at("final").get<bool>(), result_from(j.at("result"))}; });
}

}  // namespace mathc::proofs
