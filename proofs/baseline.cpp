// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/baseline.cpp: writing, reading and comparing baseline files.
#include "proofs/baseline.hpp"

#include "core/lang/diagnostic.hpp"
#include "core/lang/files.hpp"
#include "core/lang/source.hpp"

#include <ginac/ginac.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <set>
#include <string_view>

namespace mathc::proofs {
namespace {

using json = nlohmann::ordered_json;

constexpr const char* format_tag = "mathc-verify baseline";
constexpr int format_version = 1;

std::optional<verdict> parse_verdict(std::string_view s) {
  for (verdict v : {verdict::proved, verdict::refuted, verdict::conditional, verdict::numeric, verdict::error})
    if (s == to_string(v)) return v;
  return std::nullopt;
}

std::optional<expectation> parse_expectation(std::string_view s) {
  for (expectation e : {expectation::holds, expectation::fails})
    if (s == to_string(e)) return e;
  return std::nullopt;
}

std::string condition_text(const std::optional<std::string>& c) { return c ? *c : std::string("(none)"); }

}  // namespace

bool same_condition(const std::optional<std::string>& a, const std::optional<std::string>& b) {
  if (!a || !b) return !a && !b;
  if (*a == *b) return true;
  // One reader for both, so that a name is one symbol in the two.
  GiNaC::parser reader;
  try {
    GiNaC::ex const p = reader(*a), q = reader(*b);
    if (p.is_zero() || q.is_zero()) return false;
    // f = 0 and c*f = 0 are one condition.
    return GiNaC::is_a<GiNaC::numeric>(GiNaC::normal(p / q));
  } catch (const std::exception&) {
    return false;  // not a condition this version prints (an older baseline's): only the same text is the same
  }
}


baseline_entry entry_of(const result& r) { return baseline_entry{r.expected, r.got, r.ok(), r.condition}; }

std::size_t baseline_comparison::regressions() const {
  std::size_t n = 0;
  for (const auto& c : changes) n += c.regression;
  return n;
}

std::string baseline_change::describe() const {
  switch (what) {
    case kind::added: return identity + ": new, " + (after ? to_string(after->got) : "?");
    case kind::removed: return identity + ": removed, was " + (before ? to_string(before->got) : "?");
    case kind::changed: break;
  }
  std::string out = identity + ":";
  std::string sep = " ";
  if (before && after) {
    if (before->got != after->got) {
      out += sep + to_string(before->got) + " -> " + to_string(after->got);
      sep = ", ";
    }
    if (!same_condition(before->condition, after->condition)) {
      out += sep + "condition " + condition_text(before->condition) + " -> " + condition_text(after->condition);
      sep = ", ";
    }
    if (before->expected != after->expected) {
      out += sep + "expected " + to_string(before->expected) + " -> " + to_string(after->expected);
      sep = ", ";
    }
    if (before->ok != after->ok) out += sep + (after->ok ? "now meets its expectation" : "no longer meets its expectation");
  }
  return out;
}


void write_baseline(const std::string& path, const std::vector<result>& results, std::uint64_t seed) {
  json identities = json::object();
  for (const auto& r : results) {
    identities[qualified_name(r)] = json{{"expected", to_string(r.expected)},
                                         {"verdict", to_string(r.got)},
                                         {"ok", r.ok()},
                                         {"condition", r.condition ? json(*r.condition) : json(nullptr)}};
  }
  json const doc{{"format", format_tag}, {"version", format_version}, {"seed", seed}, {"identities", identities}};
  std::string const text = doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";

  try {
    lang::replace_file(path, text);  // whole or not at all, never through a planted link
  } catch (const lang::file_error& e) {
    throw baseline_error("cannot write baseline " + path + ": " + e.what());
  }
}

baseline read_baseline(const std::string& path) {
  std::string text;
  try {
    text = lang::read_source(path).text;
  } catch (const lang::read_error& e) {
    throw baseline_error("cannot read baseline " + path + ": " + e.what());
  }
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number like 1e999999 that no double holds.
    throw baseline_error("baseline " + path + " is not JSON: " + e.what());
  }
  auto fail = [&](const std::string& why) { return baseline_error("baseline " + path + " is not a baseline: " + why); };
  if (!doc.is_object() || doc.value("format", json()) != format_tag) throw fail("no \"format\": \"" + std::string(format_tag) + "\"");
  if (doc.value("version", json()) != format_version)
    throw fail("version " + doc.value("version", json()).dump() + ", expected " + std::to_string(format_version));
  auto const found = doc.find("identities");
  if (found == doc.end() || !found->is_object()) throw fail("no \"identities\" object");

  baseline out;
  for (auto it = found->begin(); it != found->end(); ++it) {
    const json& e = it.value();
    auto field = [&](const char* name) -> const json& {
      static const json null;
      auto f = e.is_object() ? e.find(name) : e.end();
      return f == e.end() ? null : *f;
    };
    auto text = [&](const char* name) { return field(name).is_string() ? field(name).get<std::string>() : std::string(); };
    baseline_entry entry;
    if (auto const v = parse_verdict(text("verdict"))) entry.got = *v;
    else throw fail(it.key() + " has no valid \"verdict\"");
    if (auto const e = parse_expectation(text("expected"))) entry.expected = *e;
    else throw fail(it.key() + " has no valid \"expected\"");
    entry.ok = meets(entry.got, entry.expected);
    if (field("ok").is_boolean()) entry.ok = field("ok").get<bool>();
    if (field("condition").is_string()) entry.condition = field("condition").get<std::string>();
    else if (!field("condition").is_null()) throw fail(it.key() + " has a \"condition\" that is not a string");
    out.emplace(it.key(), std::move(entry));
  }
  return out;
}

std::vector<baseline_change> compare(const baseline& before, const std::vector<result>& results,
                                     bool report_removed) {
  std::vector<baseline_change> changes;
  std::set<std::string> seen;
  for (const auto& r : results) {
    std::string const key = qualified_name(r);
    seen.insert(key);
    baseline_entry const now = entry_of(r);
    auto const old = before.find(key);
    if (old == before.end()) {
      changes.push_back({baseline_change::kind::added, key, std::nullopt, now, false});
      continue;
    }
    const baseline_entry& was = old->second;
    bool const condition_same = same_condition(was.condition, now.condition);
    if (was.got == now.got && was.expected == now.expected && was.ok == now.ok && condition_same) continue;
    bool const regression = (was.ok && !now.ok) || (was.got == verdict::proved && now.got != verdict::proved);
    changes.push_back({baseline_change::kind::changed, key, was, now, regression});
  }
  if (report_removed) {
    for (const auto& [key, was] : before)
      if (!seen.count(key)) changes.push_back({baseline_change::kind::removed, key, was, std::nullopt, false});
  }
  return changes;
}

std::vector<baseline_change> compare_baseline(const std::string& path, const std::vector<result>& results,
                                              bool report_removed) {
  return compare(read_baseline(path), results, report_removed);
}

}  // namespace mathc::proofs
