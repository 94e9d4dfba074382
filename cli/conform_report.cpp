// SPDX-License-Identifier: GPL-2.0-or-later
// cli/conform_report.cpp: every sentence `conform` prints.
#include "cli/conform_report.hpp"

#include "cli/evidence_text.hpp"
#include "cli/report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace mathc::cli {
namespace {

namespace cf = proofs::conform;

std::string label(const cf::operator_result& r) {
  std::string s = cf::info(r.id).name;
  if (r.mode) s += std::string(" (") + to_string(*r.mode) + ")";
  return s;
}

std::string values(const cf::answer& a, int width) {
  if (!a.defined) return a.reason.empty() ? "undefined" : "undefined (" + a.reason + ")";
  if (width == 1) return cf::format_values(a.value.data(), 1);
  std::string s = "[" + cf::format_values(a.value.data(), 4) + "]";
  if (width == 8) s += " + 1i*[" + cf::format_values(a.value.data() + 4, 4) + "]";
  return s;
}

std::string null_words(const cf::operator_result& r) {
  if (!r.at_null) return "";
  switch (*r.at_null) {
    case cf::null_behaviour::undefined: return "undefined";
    case cf::null_behaviour::not_finite: return "inf/nan";
    case cf::null_behaviour::zero: return "0";
    case cf::null_behaviour::value: return values(*r.null_answer, cf::info(r.id).result_width);
  }
  return "";
}

/// Where the reference is undefined, in words: "at 0", "at det(A) = 0".
std::string null_place(const cf::operator_result& r) {
  if (r.id == cf::op::cqinv) return r.mode == quat_mode::dual ? "at Ar = 0" : "at det(A) = 0";
  return "at 0";
}

std::string storages(const cf::convention& c) {
  if (c.storages.size() == 2) return "any order";
  return std::string(cf::to_string(c.storages[0])) + " order";
}

std::string conventions(const cf::operator_result& r) {
  if (r.conventions.empty()) return "none of the readings";
  std::string s;
  for (const auto& c : r.conventions) s += (s.empty() ? "" : "; ") + c.formula + ", " + storages(c);
  return s;
}

const char* mismatch_words(cf::mismatch m) {
  switch (m) {
    case cf::mismatch::none: return "agrees";
    case cf::mismatch::value: return "a component beyond the tolerance";
    case cf::mismatch::not_finite: return "an infinity or NaN where the reference has a finite value";
    case cf::mismatch::undefined: return "undefined where the reference has a value";
    case cf::mismatch::value_at_null: return "a value where the reference is undefined";
    case cf::mismatch::skipped: return "the reference's value is outside the range of double";
    case cf::mismatch::undecided: return "undecided: no certified decision whether the error is within the tolerance";
  }
  return "";
}

const char* mismatch_name(cf::mismatch m) {
  switch (m) {
    case cf::mismatch::none: return "none";
    case cf::mismatch::value: return "value";
    case cf::mismatch::not_finite: return "not_finite";
    case cf::mismatch::undefined: return "undefined";
    case cf::mismatch::value_at_null: return "value_at_null";
    case cf::mismatch::skipped: return "skipped";
    case cf::mismatch::undecided: return "undecided";
  }
  return "";
}

/// How far a wrong value is: "component 0 is 4.5e+15 eps*scale from the exact value, where the tolerance is 16".
std::string distance_words(const cf::comparison& c, double ulps) {
  std::ostringstream s;
  s << "component " << c.component << " is " << std::setprecision(3) << c.error
    << " eps*scale from the exact value, where the tolerance is " << ulps;
  return s.str();
}

std::string error_words(const cf::comparison& c, double ulps) {
  if (c.what == cf::mismatch::value) return std::string(mismatch_words(c.what)) + ": " + distance_words(c, ulps);
  return mismatch_words(c.what);
}

std::string call_text(const cf::call& c) {
  return std::string(cf::info(c.id).name) + "(" + cf::format_arguments(c) + ")";
}

nlohmann::ordered_json answer_json(const cf::answer& a, int width) {
  if (!a.defined) return {{"undefined", a.reason}};
  nlohmann::ordered_json v = nlohmann::ordered_json::array();
  for (int k = 0; k < width; ++k) v.push_back(std::isfinite(a.value[k]) ? nlohmann::ordered_json(a.value[k])
                                                                         : nlohmann::ordered_json(nullptr));
  return {{"value", v}};
}

}  // namespace

std::string conform_replay_command(const conform_run& run, const cf::operator_result& r, const cf::disagreement& d) {
  const cf::call& c = d.shrunk;
  const cf::operator_info& o = cf::info(c.id);
  std::string at;
  for (int a = 0; a < o.arguments; ++a) {
    if (a) at += "; ";
    at += cf::format_values(c.x.data() + a * o.width, o.width);
  }
  std::string s = "mathc-verify conform " + run.selector + " --op " + o.name;
  if (r.mode) s += std::string(" --mode ") + to_string(*r.mode);
  if (run.report.options.ulps != 16) s += " --ulps " + cf::format_values(&run.report.options.ulps, 1);
  return s + " --at " + shell_quote(at);
}

void write_conform_text(std::ostream& out, const std::vector<conform_run>& runs) {
  std::size_t failing = 0, tested = 0;
  for (const conform_run& run : runs) {
    const cf::conform_report& rep = run.report;
    out << "conform " << rep.implementation << ": " << rep.results.size() << " operator test(s), seed "
        << rep.options.seed << ", tolerance " << rep.options.ulps << " eps*scale\n";
    for (const auto& r : rep.results) {
      ++tested;
      failing += !r.failures.empty();
      out << "  " << std::left << std::setw(20) << label(r) << std::setw(11)
          << (r.failures.empty() ? "agrees" : "DISAGREES") << r.calls << " calls";
      if (r.skipped) out << " (" << r.skipped << " skipped)";
      out << "; " << conventions(r);
      if (r.at_null) out << "; " << null_place(r) << ": " << null_words(r);
      out << "\n";
    }
    for (const auto& r : rep.results)
      for (const cf::disagreement& d : r.failures) {
        int const width = cf::info(r.id).result_width;
        out << "\n" << label(r) << ": " << d.count << " of " << r.calls << " calls: " << mismatch_words(d.how.what)
            << "; the simplest, shrunk:\n"
            << "  " << call_text(d.shrunk) << "\n"
            << "  implementation  " << values(d.got, width) << "\n"
            << "  reference       " << values(d.how.reference, width) << "\n";
        if (d.how.what == cf::mismatch::value) out << "  " << distance_words(d.how, rep.options.ulps) << "\n";
        out << "  replay: " << conform_replay_command(run, r, d) << "\n";
      }
    if (!rep.missing.empty()) {
      out << "not provided:";
      for (cf::op m : rep.missing) out << " " << cf::info(m).name;
      out << "\n";
    }
  }
  out << "conform: " << failing << " of " << tested << " operator test(s) disagree with the reference\n";
}

void write_conform_json(std::ostream& out, const std::vector<conform_run>& runs) {
  nlohmann::ordered_json impls = nlohmann::ordered_json::array();
  for (const conform_run& run : runs) {
    const cf::conform_report& rep = run.report;
    nlohmann::ordered_json ops = nlohmann::ordered_json::array();
    for (const auto& r : rep.results) {
      int const width = cf::info(r.id).result_width;
      nlohmann::ordered_json conv = nlohmann::ordered_json::array();
      for (const auto& c : r.conventions) {
        nlohmann::ordered_json st = nlohmann::ordered_json::array();
        for (cf::storage s : c.storages) st.push_back(s == cf::storage::scalar_first ? "wxyz" : "xyzw");
        conv.push_back({{"formula", c.formula}, {"storage", st}});
      }
      nlohmann::ordered_json failures = nlohmann::ordered_json::array();
      for (const cf::disagreement& d : r.failures)
        failures.push_back({{"count", d.count},
                            {"found", cf::request_of(d.found)},
                            {"shrunk", cf::request_of(d.shrunk)},
                            {"implementation", answer_json(d.got, width)},
                            {"reference", answer_json(d.how.reference, width)},
                            {"mismatch", mismatch_name(d.how.what)},
                            {"component", d.how.component >= 0 ? nlohmann::ordered_json(d.how.component) : nullptr},
                            {"error", d.how.what == cf::mismatch::value && std::isfinite(d.how.error)
                                          ? nlohmann::ordered_json(d.how.error) : nullptr},
                            {"replay", conform_replay_command(run, r, d)}});
      ops.push_back({{"op", cf::info(r.id).name},
                     {"mode", r.mode ? nlohmann::ordered_json(to_string(*r.mode)) : nullptr},
                     {"agrees", r.failures.empty()},
                     {"calls", r.calls},
                     {"agreed", r.agreed},
                     {"skipped", r.skipped},
                     {"conventions", conv},
                     {"at_null", r.at_null ? nlohmann::ordered_json(null_words(r)) : nullptr},
                     {"failures", failures}});
    }
    nlohmann::ordered_json missing = nlohmann::ordered_json::array();
    for (cf::op m : rep.missing) missing.push_back(cf::info(m).name);
    impls.push_back({{"implementation", rep.implementation},
                     {"passed", rep.passed()},
                     {"seed", rep.options.seed},
                     {"ulps", rep.options.ulps},
                     {"random_calls", rep.options.random},
                     {"operators", ops},
                     {"missing", missing}});
  }
  nlohmann::ordered_json doc = {{"format", "mathc-verify-conform"}, {"version", 1}, {"implementations", impls}};
  out << doc.dump(2) << "\n";
}

void write_conform_junit(std::ostream& out, const std::vector<conform_run>& runs) {
  std::size_t tests = 0, failures = 0;
  for (const auto& run : runs)
    for (const auto& r : run.report.results) ++tests, failures += !r.failures.empty();
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"mathc-verify conform\" tests=\"" << tests << "\" failures=\"" << failures << "\">\n";
  for (const auto& run : runs) {
    const cf::conform_report& rep = run.report;
    std::size_t f = 0;
    for (const auto& r : rep.results) f += !r.failures.empty();
    out << "  <testsuite name=\"" << xml_escape(rep.implementation, true) << "\" tests=\"" << rep.results.size()
        << "\" failures=\"" << f << "\" errors=\"0\">\n";
    for (const auto& r : rep.results) {
      out << "    <testcase classname=\"conform\" name=\"" << xml_escape(label(r), true) << "\"";
      if (r.failures.empty()) {
        out << "/>\n";
        continue;
      }
      int const width = cf::info(r.id).result_width;
      out << ">\n";
      for (const cf::disagreement& d : r.failures) {
        std::string const text = call_text(d.shrunk) + "\nimplementation  " + values(d.got, width) +
                                 "\nreference       " + values(d.how.reference, width) + "\nreplay: " +
                                 conform_replay_command(run, r, d);
        out << "      <failure message=\"" << xml_escape(error_words(d.how, rep.options.ulps), true) << "\">"
            << xml_escape(text) << "</failure>\n";
      }
      out << "    </testcase>\n";
    }
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
}

void write_conform_table(std::ostream& out, const std::vector<conform_run>& runs) {
  out << "| operator |";
  for (const auto& run : runs) out << " " << run.report.implementation << " |";
  out << "\n|---|";
  for (std::size_t k = 0; k < runs.size(); ++k) out << "---|";
  out << "\n";
  // A row for each operator (and mode) that any of them provides, in the table's order.
  std::vector<std::string> rows;
  for (const auto& run : runs)
    for (const auto& r : run.report.results)
      if (std::find(rows.begin(), rows.end(), label(r)) == rows.end()) rows.push_back(label(r));
  std::vector<std::string> ordered;
  for (const auto& o : cf::operators())
    for (const auto& row : rows)
      if (row.rfind(o.name, 0) == 0 && (row.size() == std::string(o.name).size() || row[std::string(o.name).size()] == ' '))
        ordered.push_back(row);
  for (const auto& row : ordered) {
    out << "| " << row << " |";
    for (const auto& run : runs) {
      auto const it = std::find_if(run.report.results.begin(), run.report.results.end(),
                                   [&](const cf::operator_result& r) { return label(r) == row; });
      if (it == run.report.results.end()) {
        out << " — |";
        continue;
      }
      out << " " << conventions(*it);
      if (it->at_null) out << "; " << null_place(*it) << ": " << null_words(*it);
      if (it->failures.empty()) out << "; agrees";
      for (std::size_t k = 0; k < it->failures.size(); ++k) {
        const cf::disagreement& d = it->failures[k];
        out << (k ? ", " : "; **disagrees**: ") << call_text(d.shrunk) << " is "
            << values(d.got, cf::info(it->id).result_width);
      }
      out << " |";
    }
    out << "\n";
  }
}

void write_suites_text(std::ostream& out, const std::string& name,
                       const std::vector<cf::identity_under_implementation>& results, std::size_t trials) {
  std::size_t alike = 0, differ = 0, errors = 0;
  for (const auto& r : results) {
    std::string const who = proofs::qualified_name(*r.id);
    if (r.error) {
      ++errors;
      out << "  " << who << "  error  " << *r.error << "\n";
      continue;
    }
    if (!r.differs()) {
      ++alike;
      continue;
    }
    ++differ;
    if (r.fails_with_implementation())
      out << "  " << who << "  FAILS with " << name << " at " << format_inputs(r.with_implementation.failures[0])
          << "; holds in " << r.with_reference.record.run << " trials with the reference\n";
    else
      out << "  " << who << "  holds with " << name << " in " << r.with_implementation.record.run
          << " trials; fails with the reference at " << format_inputs(r.with_reference.failures[0]) << "\n";
  }
  out << "conform --suites: " << results.size() << " identities, " << trials << " trials each, under " << name << ": "
      << alike << " as with the reference, " << differ << " differ" << (errors ? ", " + std::to_string(errors) + " errors" : "")
      << "\n";
}

void write_replay(std::ostream& out, const cf::call& c, const cf::replayed& r, double ulps) {
  int const width = cf::info(c.id).result_width;
  out << call_text(c) << "\n"
      << "  implementation  " << values(r.got, width) << "\n"
      << "  reference       " << values(r.how.reference, width) << "\n"
      << "  " << (cf::fails(r.how.what) ? "DISAGREES: " : "") << error_words(r.how, ulps) << "\n";
}

}  // namespace mathc::cli
