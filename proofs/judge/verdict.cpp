// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/judge/verdict.cpp: verdict names, which verdicts meet which expectation, and a run's counts.
#include "proofs/judge/verdict.hpp"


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

std::string qualified_name(const result& r) { return r.suite + "." + r.name; }

}  // namespace mathc::proofs
