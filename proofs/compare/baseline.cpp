// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/compare/baseline.cpp: writing, reading and comparing baseline files.
#include "proofs/compare/baseline.hpp"

#include "core/lang/diagnostic.hpp"
#include "core/lang/files.hpp"
#include "core/lang/source.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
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

namespace {

/// Arithmetic modulo the prime 2^61 - 1.
constexpr std::uint64_t prime = (std::uint64_t{1} << 61) - 1;
std::uint64_t add_mod(std::uint64_t a, std::uint64_t b) { return (a + b) % prime; }
std::uint64_t mul_mod(std::uint64_t a, std::uint64_t b) {
  return static_cast<std::uint64_t>(static_cast<unsigned __int128>(a) * b % prime);
}
std::uint64_t pow_mod(std::uint64_t a, std::uint64_t n) {
  std::uint64_t r = 1;
  for (; n; n >>= 1, a = mul_mod(a, a))
    if (n & 1) r = mul_mod(r, a);
  return r;
}

/// The value modulo `prime` of a polynomial text as the engine prints a condition (`2*U3 - V0^2`, `(a+b)*c`,
/// `1/2*k`) with each name replaced by a value drawn from its hash and `salt`; nullopt for any other text. A
/// baseline may come from anyone, so the reader is bounded: linear time, brackets at most 200 deep, integer
/// exponents of any size by square-and-multiply; no number grows, so `2^(2^30)` costs what `2^30` does.
class modular_reader {
 public:
  modular_reader(std::string_view text, std::uint64_t salt) : text_(text), salt_(salt) {}

  std::optional<std::uint64_t> value() {
    std::optional<std::uint64_t> const v = sum(0);
    skip_space();
    if (!v || at_ != text_.size()) return std::nullopt;
    return v;
  }

 private:
  static constexpr int max_depth = 200;

  void skip_space() {
    while (at_ < text_.size() && text_[at_] == ' ') ++at_;
  }
  bool eat(char c) {
    skip_space();
    if (at_ < text_.size() && text_[at_] == c) return ++at_, true;
    return false;
  }

  std::optional<std::uint64_t> sum(int depth) {
    if (depth > max_depth) return std::nullopt;
    bool negative = eat('-');
    std::optional<std::uint64_t> total = std::uint64_t{0};
    for (;;) {
      std::optional<std::uint64_t> const t = product(depth);
      if (!t) return std::nullopt;
      total = add_mod(*total, negative ? (prime - *t) % prime : *t);
      if (eat('+')) negative = false;
      else if (eat('-')) negative = true;
      else return total;
    }
  }

  std::optional<std::uint64_t> product(int depth) {
    std::optional<std::uint64_t> v = power(depth);
    while (v) {
      if (eat('*')) {
        std::optional<std::uint64_t> const f = power(depth);
        if (!f) return std::nullopt;
        v = mul_mod(*v, *f);
      } else if (eat('/')) {
        std::optional<std::uint64_t> const d = power(depth);
        if (!d || *d == 0) return std::nullopt;
        v = mul_mod(*v, pow_mod(*d, prime - 2));
      } else {
        return v;
      }
    }
    return v;
  }

  std::optional<std::uint64_t> power(int depth) {
    std::optional<std::uint64_t> const base = atom(depth);
    if (!base || !eat('^')) return base;
    // The exponent: an integer, or a bracketed one, `^(-1)`: the value of a power is reduced modulo prime - 1.
    bool const bracketed = eat('(');
    bool const negative = eat('-');
    std::optional<std::uint64_t> const n = integer(prime - 1);
    if (!n || (bracketed && !eat(')'))) return std::nullopt;
    if (negative && *base == 0) return std::nullopt;
    std::uint64_t const p = pow_mod(*base, *n);
    return negative ? pow_mod(p, prime - 2) : p;
  }

  std::optional<std::uint64_t> atom(int depth) {
    skip_space();
    if (eat('(')) {
      std::optional<std::uint64_t> const v = sum(depth + 1);
      if (!v || !eat(')')) return std::nullopt;
      return v;
    }
    if (at_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[at_]))) return integer(prime);
    std::size_t const begin = at_;
    while (at_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '_')) ++at_;
    if (at_ == begin) return std::nullopt;
    if (at_ < text_.size() && text_[at_] == '(') return std::nullopt;  // a function: not a polynomial
    std::uint64_t const h = std::hash<std::string_view>{}(text_.substr(begin, at_ - begin));
    return (h ^ (salt_ * 0x9E3779B97F4A7C15ULL)) % prime;
  }

  /// Decimal digits, reduced modulo `modulus`.
  std::optional<std::uint64_t> integer(std::uint64_t modulus) {
    skip_space();
    std::size_t const begin = at_;
    std::uint64_t v = 0;
    for (; at_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[at_])); ++at_)
      v = static_cast<std::uint64_t>((static_cast<unsigned __int128>(v) * 10 + (text_[at_] - '0')) % modulus);
    if (at_ == begin) return std::nullopt;
    return v;
  }

  std::string_view text_;
  std::uint64_t salt_;
  std::size_t at_ = 0;
};

}  // namespace

bool same_condition(const std::optional<std::string>& a, const std::optional<std::string>& b) {
  if (!a || !b) return !a && !b;
  if (*a == *b) return true;
  // f = 0 and c*f = 0 (c a nonzero constant) are one condition: their values at random points have one ratio.
  // Eight points make a false match less likely than 8 * degree / 2^61 each.
  std::optional<std::uint64_t> ratio;
  for (std::uint64_t salt = 1; salt <= 8; ++salt) {
    std::optional<std::uint64_t> const p = modular_reader(*a, salt).value(), q = modular_reader(*b, salt).value();
    if (!p || !q) return false;  // not a condition this version prints: only the same text is the same
    if (*p == 0 && *q == 0) continue;
    if (*p == 0 || *q == 0) return false;
    std::uint64_t const r = mul_mod(*p, pow_mod(*q, prime - 2));
    if (ratio && *ratio != r) return false;
    ratio = r;
  }
  return ratio.has_value();
}

baseline_entry entry_of(const result& r) { return baseline_entry{r.expected, r.got, r.ok(), r.condition, r.limit}; }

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
    if (undecided)
      out += sep + "undecided, not a regression: " + (after->limit ? "this run " + *after->limit : "the baseline's run " + *before->limit);
  }
  return out;
}


void write_baseline(const std::string& path, const std::vector<result>& results, std::uint64_t seed,
                    std::size_t index, std::size_t count) {
  json identities = json::object();
  for (const auto& r : results) {
    identities[qualified_name(r)] = json{{"expected", to_string(r.expected)},
                                         {"verdict", to_string(r.got)},
                                         {"ok", r.ok()},
                                         {"condition", r.condition ? json(*r.condition) : json(nullptr)},
                                         {"limit", r.limit ? json(*r.limit) : json(nullptr)}};
  }
  json doc{{"format", format_tag}, {"version", format_version}, {"seed", seed}};
  if (count > 1) doc["shard"] = json{{"index", index}, {"count", count}};
  doc["identities"] = identities;
  std::string const text = doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";

  try {
    lang::replace_file(path, text);  // whole or not at all, never through a planted link
  } catch (const error& e) {
    if (e.kind() != error_kind::file) throw;
    throw error("cannot write baseline " + path + ": " + e.what());
  }
}

baseline read_baseline(const std::string& path) {
  std::string text;
  try {
    text = lang::read_source(path).text;
  } catch (const error& e) {
    if (e.kind() != error_kind::file) throw;
    throw error("cannot read baseline " + path + ": " + e.what());
  }
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number like 1e999999 that no double holds.
    throw error("baseline " + path + " is not JSON: " + e.what());
  }
  auto fail = [&](const std::string& why) { return error("baseline " + path + " is not a baseline: " + why); };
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
    if (field("limit").is_string()) entry.limit = field("limit").get<std::string>();
    else if (!field("limit").is_null()) throw fail(it.key() + " has a \"limit\" that is not a string");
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
      changes.push_back({baseline_change::kind::added, key, std::nullopt, now, false, false});
      continue;
    }
    const baseline_entry& was = old->second;
    bool const condition_same = same_condition(was.condition, now.condition);
    if (was.got == now.got && was.expected == now.expected && was.ok == now.ok && condition_same) continue;
    bool const worse = (was.ok && !now.ok) || (was.got == verdict::proved && now.got != verdict::proved);
    bool const undecided = worse && (was.limit || now.limit);
    changes.push_back({baseline_change::kind::changed, key, was, now, worse && !undecided, undecided});
  }
  if (report_removed) {
    for (const auto& [key, was] : before)
      if (!seen.count(key)) changes.push_back({baseline_change::kind::removed, key, was, std::nullopt, false, false});
  }
  return changes;
}

std::vector<baseline_change> compare_baseline(const std::string& path, const std::vector<result>& results,
                                              bool report_removed) {
  return compare(read_baseline(path), results, report_removed);
}

}  // namespace mathc::proofs
