// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cli/report_test.cpp: tests cli/report.hpp and cli/evidence_text.hpp on hand-built results: the text
// report with and without colour, the JSON report's documented fields and types, the JUnit report as XML, the HTML
// report's typeset statements.
#include "cli/evidence_text.hpp"
#include "cli/report.hpp"
#include "cli/report_html.hpp"

#include "tests/proofs/fixtures.hpp"
#include "tests/proofs/xml.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace mathc;
using proofs::expectation;
using proofs::verdict;

namespace {

cli::report sample_report() {
  cli::report r;
  r.results = test::sample_results();
  r.seed = 20261213;
  return r;
}

const proofs::result& find(const std::vector<proofs::result>& results, const std::string& name) {
  for (const auto& r : results)
    if (r.name == name) return r;
  throw std::logic_error("no result " + name);
}

std::string text_of(const cli::report& r, bool colour) {
  std::ostringstream out;
  cli::write_text(out, r, colour);
  return out.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

#ifdef MATHC_XMLLINT
/// The exit status of xmllint with `options` on the JUnit report of `r`, written to a temporary file.
int xmllint_status(const cli::report& r, const std::string& options) {
  char path[] = "/tmp/mathc-junit-XXXXXX";
  int const fd = ::mkstemp(path);
  if (fd < 0) return -1;
  ::close(fd);
  {
    std::ofstream file(path);
    cli::write_junit(file, r);
  }
  int const status = std::system((std::string(MATHC_XMLLINT) + " " + options + " " + path).c_str());
  std::remove(path);
  return status;
}
#endif

/// `proofs/suites/bad.mcv:3:9: error: expected ':'`, at the `U` of its third line.
lang::diagnostic bad_suite_diagnostic() {
  auto file = std::make_shared<const lang::source_file>(lang::source_file{"proofs/suites/bad.mcv", "suite bad\n\nholds a U == U\n"});
  return {"expected ':'", file, {19, 1}, {}};
}

TEST_CASE("verdicts meet expectations as docs/verdicts.md states", "[proofs][verdict]") {
  CHECK(proofs::meets(verdict::proved, expectation::holds));
  CHECK(proofs::meets(verdict::numeric, expectation::holds));
  CHECK_FALSE(proofs::meets(verdict::refuted, expectation::holds));
  CHECK_FALSE(proofs::meets(verdict::conditional, expectation::holds));
  CHECK_FALSE(proofs::meets(verdict::error, expectation::holds));
  CHECK(proofs::meets(verdict::refuted, expectation::fails));
  CHECK(proofs::meets(verdict::conditional, expectation::fails));
  CHECK_FALSE(proofs::meets(verdict::proved, expectation::fails));
  CHECK_FALSE(proofs::meets(verdict::numeric, expectation::fails));
  CHECK_FALSE(proofs::meets(verdict::error, expectation::fails));
  CHECK(std::string(proofs::to_string(verdict::conditional)) == "conditional");
  CHECK(std::string(proofs::to_string(expectation::fails)) == "fails");
}

TEST_CASE("evidence is one line per verdict", "[proofs][verdict][evidence]") {
  auto const results = test::sample_results();
  CHECK(cli::evidence_line(find(results, "transform")) == "proved");
  CHECK(cli::evidence_line(find(results, "equal_norms")) == "proved where sumsq(A1) == sumsq(A2)");
  CHECK(cli::evidence_line(find(results, "associative")) == "refuted: U=[1 0 0 0] V=[0 1 0 0] S=[0 1 0 0] gives lhs - rhs = [2 0 0 0]");
  CHECK(cli::evidence_line(find(results, "bogus")) == "refuted: A=[1+2i 0 -1i 3] z=1i k=2 gives lhs - rhs = [-2+i 0 0 0]");
  CHECK(cli::evidence_line(find(results, "formula")) == "conditional: holds when U3 = 0");
  CHECK(cli::evidence_line(find(results, "qinv")) ==
        "numeric: no counterexample in 1000 trials, not proved (timed out after 10 s)");
  CHECK(cli::evidence_line(find(results, "det")) == "error: undefined at every input tried; skipped 1000 inputs where it is undefined: division by zero");

  SECTION("a note of the runner's follows the evidence") {
    auto p = find(results, "transform");
    p.trials.skipped = 26;
    p.trials.skip_reason = "unitV: [0 0 0 0] has magnitude 0";
    CHECK(cli::evidence_line(p) == "proved (skipped 26 inputs where it is undefined: unitV: [0 0 0 0] has magnitude 0)");
  }
  SECTION("a counterexample not checked exactly says so") {
    auto r = find(results, "associative");
    r.counter->exact = false;
    CHECK(cli::evidence_line(r) == "refuted: U=[1 0 0 0] V=[0 1 0 0] S=[0 1 0 0] gives lhs - rhs = [2 0 0 0] (not checked exactly)");
  }
  SECTION("an error without a reason still reads as one") {
    auto r = find(results, "det");
    r.failure.reset();
    r.trials.skipped = 0;
    CHECK(cli::evidence_line(r) == "error: unknown reason");
  }
}

TEST_CASE("the summary counts ok, unexpected and errors apart", "[proofs][report]") {
  auto const s = proofs::summarize(test::sample_results());
  CHECK(s.total == 7);
  CHECK(s.ok == 5);
  CHECK(s.unexpected == 1);
  CHECK(s.errors == 1);
  CHECK(s.unproved == 1);
  CHECK(s.ok + s.unexpected + s.errors == s.total);
}

TEST_CASE("colour only on a terminal, never with NO_COLOR", "[proofs][report][colour]") {
  using cli::colour_choice;
  CHECK(cli::use_colour(colour_choice::automatic, true, false));
  CHECK_FALSE(cli::use_colour(colour_choice::automatic, true, true));
  CHECK_FALSE(cli::use_colour(colour_choice::automatic, false, false));
  CHECK(cli::use_colour(colour_choice::always, false, true));  // --color always: piped, NO_COLOR set, still colour
  CHECK_FALSE(cli::use_colour(colour_choice::never, true, false));
  CHECK(cli::parse_colour_choice("auto") == colour_choice::automatic);
  CHECK(cli::parse_colour_choice("colour") == std::nullopt);
  CHECK_FALSE(cli::use_colour(colour_choice::automatic, false, true));

  SECTION("NO_COLOR set to any value, even empty, turns it off") {
    char const* saved = std::getenv("NO_COLOR");
    std::string const keep = saved ? saved : "";
    ::setenv("NO_COLOR", "", 1);
    CHECK_FALSE(cli::stdout_wants_colour());
    ::setenv("NO_COLOR", "1", 1);
    CHECK_FALSE(cli::stdout_wants_colour());
    ::unsetenv("NO_COLOR");
    CHECK(cli::stdout_wants_colour() == (::isatty(STDOUT_FILENO) == 1));
    if (saved) ::setenv("NO_COLOR", keep.c_str(), 1);
  }
}

TEST_CASE("the text report has a line per identity and a summary with the seed", "[proofs][report][text]") {
  auto const rep = sample_report();
  std::string const plain = text_of(rep, false);
  auto const lines = lines_of(plain);

  SECTION("without colour there are no escape sequences") {
    CHECK(plain.find('\033') == std::string::npos);
  }
  SECTION("each identity is suite.name, verdict, evidence, in run order") {
    REQUIRE(lines.size() >= 8);
    CHECK(lines[0].rfind("cb.transform ", 0) == 0);
    CHECK(lines[0].find("proved") != std::string::npos);
    CHECK(lines[0].back() != ' ');
    CHECK(lines[1].rfind("cb.associative", 0) == 0);
    CHECK(lines[1].find("refuted      U=[1 0 0 0] V=[0 1 0 0] S=[0 1 0 0] gives lhs - rhs = [2 0 0 0]") != std::string::npos);
  }
  SECTION("columns line up") {
    auto const at = lines[0].find("proved");
    CHECK(lines[1].find("refuted") == at);
  }
  SECTION("with -v, a counterexample shows the inputs first found and the replay command") {
    auto verbose = rep;
    verbose.detail = cli::report::verbosity::verbose;
    auto const whole = lines_of(text_of(verbose, false));
    CHECK(whole[2] == "    first found: U=[0.25 -1.5 3 7] V=[1e-09 2 0 1] S=[0 1 0 0]");
    CHECK(whole[3] == "    replay: mathc-verify run --filter cb.associative --replay cb.associative:1:0:0:0:0:1:0:0:0:1:0:0");
  }
  SECTION("by default an expected verdict is one line, an unexpected one has its details, and no line is over 100") {
    CHECK(lines[2].rfind("cb.", 0) == 0);  // cb.associative met its expectation: no details under it
    bool bogus_details = false;
    for (std::size_t k = 0; k + 1 < lines.size(); ++k)
      if (lines[k].rfind("cb.bogus", 0) == 0) bogus_details = lines[k + 1].rfind("    ", 0) == 0;
    CHECK(bogus_details);
    for (const auto& line : lines)
      if (line.rfind("    replay: ", 0) != 0) CHECK(line.size() <= 100);
  }
  SECTION("-q shows only the unexpected identities and the closing blocks") {
    auto quiet = rep;
    quiet.detail = cli::report::verbosity::quiet;
    std::string const text = text_of(quiet, false);
    CHECK(text.find("cb.transform") == std::string::npos);
    CHECK(text.rfind("cb.bogus", 0) == 0);
    CHECK(text.find("unexpected:\n  cb.bogus") != std::string::npos);
    CHECK(lines_of(text).back() == lines.back());
  }
  SECTION("identities that hold only numerically are named under unproved:") {
    CHECK(plain.find("unproved:\n  cquat.qinv: no counterexample") != std::string::npos);
  }
  SECTION("a verdict that misses its expectation is marked with what was expected") {
    CHECK(plain.find("cb.bogus") != std::string::npos);
    for (const auto& line : lines) {
      if (line.rfind("cb.bogus", 0) == 0 || line.rfind("cquat.det", 0) == 0)
        CHECK(line.find("UNEXPECTED (expected holds)") != std::string::npos);
      if (line.rfind("cb.transform", 0) == 0 || line.rfind("cquat.qinv", 0) == 0)
        CHECK(line.find("UNEXPECTED") == std::string::npos);
    }
  }
  SECTION("numeric is marked as unproved") {
    bool seen = false;
    for (const auto& line : lines)
      if (line.rfind("cquat.qinv", 0) == 0) {
        seen = true;
        CHECK(line.find("numeric") != std::string::npos);
        CHECK(line.find("not proved (timed out after 10 s)") != std::string::npos);
      }
    CHECK(seen);
  }
  SECTION("the summary line counts and names the seed") {
    CHECK(lines.back() == "7 identities: 5 ok, 1 unexpected, 1 errors (1 unproved); seed 20261213");
  }
  SECTION("with colour: green ok, yellow unproved, red unexpected, and the same text underneath") {
    std::string const coloured = text_of(rep, true);
    CHECK(coloured.find("\033[32mproved\033[0m") != std::string::npos);
    CHECK(coloured.find("\033[33mnumeric\033[0m") != std::string::npos);
    CHECK(coloured.find("\033[31mrefuted\033[0m") != std::string::npos);
    CHECK(coloured.find("\033[1;31mUNEXPECTED (expected holds)\033[0m") != std::string::npos);
    std::string stripped;
    for (std::size_t k = 0; k < coloured.size(); ++k) {
      if (coloured[k] == '\033') {
        while (k < coloured.size() && coloured[k] != 'm') ++k;
        continue;
      }
      stripped += coloured[k];
    }
    CHECK(stripped == plain);
  }
  SECTION("a suite file that did not parse is named in the summary") {
    auto broken = rep;
    broken.file_errors.push_back({"proofs/suites/bad.mcv", bad_suite_diagnostic(), {}});
    auto const last = lines_of(text_of(broken, false)).back();
    CHECK(last == "7 identities: 5 ok, 1 unexpected, 1 errors (1 unproved); 1 suite file not run: proofs/suites/bad.mcv; "
                  "seed 20261213");
  }
  SECTION("the replay command can be supplied") {
    auto custom = rep;
    custom.replay_command = [](const proofs::result& r) { return "mathc-verify prove ... --replay " + r.counter->replay; };
    custom.detail = cli::report::verbosity::verbose;
    CHECK(lines_of(text_of(custom, false))[3] == "    replay: mathc-verify prove ... --replay cb.associative:1:0:0:0:0:1:0:0:0:1:0:0");
  }
}

TEST_CASE("the text report lists baseline changes", "[proofs][report][text][baseline]") {
  auto rep = sample_report();
  proofs::baseline_comparison b;
  b.file = "base.json";
  proofs::baseline_entry was{expectation::holds, verdict::proved, true, std::nullopt, std::nullopt};
  proofs::baseline_entry now{expectation::holds, verdict::numeric, true, std::nullopt, std::nullopt};
  b.changes.push_back({proofs::baseline_change::kind::changed, "cquat.qinv", was, now, true, false});
  rep.baseline = b;
  std::string const text = text_of(rep, false);
  CHECK(text.find("baseline base.json: 1 changed, 1 regressed\n  cquat.qinv: proved -> numeric  REGRESSION\n") !=
        std::string::npos);
}

TEST_CASE("the JSON report has every documented field with its type", "[proofs][report][json]") {
  using json = nlohmann::json;
  auto rep = sample_report();
  std::ostringstream out;
  cli::write_json(out, rep);
  json const doc = json::parse(out.str());

  REQUIRE(doc.is_object());
  REQUIRE(doc.contains("results"));
  REQUIRE(doc["results"].is_array());
  REQUIRE(doc["results"].size() == 7);
  CHECK(doc["format"] == "mathc-verify report");
  CHECK(doc["version"] == 1);

  SECTION("every result has the same keys, null where they do not apply") {
    auto const ordered = nlohmann::ordered_json::parse(out.str());
    std::vector<std::string> first;
    for (auto it = ordered["results"][0].begin(); it != ordered["results"][0].end(); ++it) first.push_back(it.key());
    CHECK(first.size() == 30);
    for (const auto& r : ordered["results"]) {
      std::vector<std::string> keys;
      for (auto it = r.begin(); it != r.end(); ++it) keys.push_back(it.key());
      CHECK(keys == first);
    }
    CHECK(doc["results"][0]["first_found"].is_null());
    CHECK(doc["results"][0]["exact"].is_null());
    CHECK(doc["baseline"].is_null());
  }

  SECTION("every result has the documented fields, in the documented order") {
    std::vector<std::string> const documented = {"suite",   "name",           "expected", "verdict",
                                                 "ok",      "trials",         "max_error", "seconds",
                                                 "counterexample", "residual", "condition", "message"};
    auto const ordered = nlohmann::ordered_json::parse(out.str());
    for (const auto& r : ordered["results"]) {
      std::vector<std::string> keys;
      for (auto it = r.begin(); it != r.end(); ++it) keys.push_back(it.key());
      REQUIRE(keys.size() >= documented.size());
      CHECK(std::vector<std::string>(keys.begin(), keys.begin() + documented.size()) == documented);
    }
    for (const auto& r : doc["results"]) {
      CHECK(r["suite"].is_string());
      CHECK(r["name"].is_string());
      CHECK(r["expected"].is_string());
      CHECK(r["verdict"].is_string());
      CHECK(r["ok"].is_boolean());
      CHECK(r["trials"].is_number_unsigned());
      CHECK(r["max_error"].is_number());
      CHECK(r["seconds"].is_number());
      CHECK((r["counterexample"].is_null() || r["counterexample"].is_object()));
      CHECK((r["residual"].is_null() || r["residual"].is_array()));
      CHECK((r["condition"].is_null() || r["condition"].is_string()));
      CHECK((r["message"].is_null() || r["message"].is_string()));
    }
  }
  SECTION("a proved identity reads as the docs/reports.md example") {
    auto const& r = doc["results"][0];
    CHECK(r["suite"] == "cb");
    CHECK(r["name"] == "transform");
    CHECK(r["expected"] == "holds");
    CHECK(r["verdict"] == "proved");
    CHECK(r["ok"] == true);
    CHECK(r["trials"] == 1000);
    CHECK(r["max_error"].get<double>() == Approx(4.4e-16));
    CHECK(r["seconds"].get<double>() == Approx(0.01));
    CHECK(r["counterexample"].is_null());
    CHECK(r["residual"].is_null());
    CHECK(r["condition"].is_null());
    CHECK(r["message"].is_null());
  }
  SECTION("a counterexample maps each input to its value by kind") {
    auto const& quats = doc["results"][1]["counterexample"];
    CHECK(quats == json::parse(R"({"U": [1, 0, 0, 0], "V": [0, 1, 0, 0], "S": [0, 1, 0, 0]})"));
    auto const& mixed = doc["results"][2]["counterexample"];
    CHECK(mixed["A"] == json::parse("[[1, 2], [0, 0], [0, -1], [3, 0]]"));
    CHECK(mixed["z"] == json::parse("[0, 1]"));
    CHECK(mixed["k"] == 2);
    CHECK(mixed["k"].is_number());
  }
  SECTION("residual, condition and message are filled where they apply") {
    CHECK(doc["results"][3]["residual"] == json::parse(R"j(["2*U3*U1/sumsq(U)", "-2*U3*U2/sumsq(U)"])j"));
    CHECK(doc["results"][3]["condition"] == "U3");
    CHECK(doc["results"][5]["message"] == "timed out after 10 s");
    CHECK(doc["results"][6]["verdict"] == "error");
    CHECK(doc["results"][6]["ok"] == false);
  }
  SECTION("the summary counts, and the seed is recorded") {
    CHECK(doc["summary"]["total"] == 7);
    CHECK(doc["summary"]["ok"] == 5);
    CHECK(doc["summary"]["unexpected"] == 1);
    CHECK(doc["summary"]["errors"] == 1);
    CHECK(doc["seed"] == 20261213);
  }
  SECTION("the replay token and command are added") {
    CHECK(doc["results"][1]["replay"] == "cb.associative:1:0:0:0:0:1:0:0:0:1:0:0");
    CHECK(doc["results"][0]["replay"].is_null());
  }
  SECTION("the evidence is data: a numeric verdict's points, range, degree and bound are numbers") {
    proofs::result& numeric = rep.results[5];
    numeric.how = proofs::method::exact_points;
    numeric.points = proofs::exact_points{8, 1000, false, 12};
    numeric.steps.push_back(proofs::step::declined{proofs::step::declined::reason::too_large, 8.39e6, 1e5});
    std::ostringstream again;
    cli::write_json(again, rep);
    json const record = json::parse(again.str())["results"][5]["record"];
    CHECK(record["method"] == "exact_points");
    json const& e = record["exact_points"];
    CHECK(e["points"] == 8);
    CHECK(e["range"] == 1000);
    CHECK(e["set_size"] == 2001);
    CHECK(e["degree"] == 12);
    CHECK(e["bound_degree"] == 12);
    REQUIRE(e["error_probability"].is_number());
    CHECK(e["error_probability"].get<double>() == Approx(std::pow(12.0 / 2001, 8)));
    CHECK(record["trials"]["run"] == 1000);
    REQUIRE(record["steps"].size() == 2);
    CHECK(record["steps"][0] == json::parse(R"({"step": "stopped", "why": "timed out after 10 s"})"));
    CHECK(record["steps"][1]["step"] == "declined");
    CHECK(record["steps"][1]["reason"] == "too_large");
    CHECK(record["steps"][1]["estimated_terms"].get<double>() == Approx(8.39e6));
    CHECK(record["steps"][1]["max_terms"] == 100000);
    CHECK(record["failure"].is_null());
    json const error = json::parse(again.str())["results"][6]["record"]["failure"];
    CHECK(error == json::parse(R"({"kind": "undefined_everywhere", "detail": "", "values": []})"));
  }
  SECTION("every step and failure has its words") {
    using namespace proofs;
    std::vector<proof_step> const steps{step::declined{}, step::checked{3, false}, step::unchecked{},
                                        step::undecided_constant{2, "sqrt(2)-1.414", "1e-10"}, step::unsettled_roots{},
                                        step::not_shown_on_condition{0}, step::not_shown_on_condition{4},
                                        step::rejected_factor{{"U3", 1, "U(3)"}}, step::proof_stopped{"prem"},
                                        step::proof_failed{}, step::residual_without_counterexample{},
                                        step::undefined_in_doubles{}, step::stopped{"timed out after 1 s"}};
    for (const auto& step : steps) CHECK_FALSE(cli::describe(step).empty());
    CHECK(cli::describe(step::checked{1, true}) == "checked exactly at 1 random point on the condition");
    CHECK(cli::describe(step::undecided_constant{2, "c", "0.1"}) == "whether the constant [2] = c is 0 cannot be decided (about 0.1)");
    for (int k = 0; k <= static_cast<int>(failure::kind::proof_contradicted); ++k)
      CHECK_FALSE(cli::describe(failure{static_cast<failure::kind>(k), "x", {}}, std::nullopt).empty());
  }
  SECTION("a non-finite error is null rather than invalid JSON") {
    rep.results[0].trials.max_error = std::numeric_limits<double>::infinity();
    std::ostringstream again;
    cli::write_json(again, rep);
    CHECK(json::parse(again.str())["results"][0]["max_error"].is_null());
  }
  SECTION("an empty run is still a report") {
    std::ostringstream empty;
    cli::write_json(empty, cli::report{});
    auto const e = json::parse(empty.str());
    CHECK(e["results"].empty());
    CHECK(e["summary"]["total"] == 0);
  }
}

TEST_CASE("the JUnit report is XML with a testcase per identity", "[proofs][report][junit]") {
  auto rep = sample_report();
  std::ostringstream out;
  cli::write_junit(out, rep);
  std::string const xml = out.str();
  auto const root = test::parse_xml(xml);

  CHECK(root->name == "testsuites");
  CHECK(root->attr("tests") == "7");
  CHECK(root->attr("failures") == "1");
  CHECK(root->attr("errors") == "1");
  auto const suites = root->all("testsuite");
  REQUIRE(suites.size() == 4);
  CHECK(suites[0]->attr("name") == "cb");
  CHECK(suites[0]->attr("tests") == "3");
  CHECK(suites[0]->attr("failures") == "1");
  CHECK(suites[0]->attr("errors") == "0");
  CHECK(suites[0]->attr("time") == "0.030");
  CHECK(suites[3]->attr("name") == "cquat");
  CHECK(suites[3]->attr("errors") == "1");

  SECTION("each testcase names its suite and identity") {
    auto const cases = suites[0]->all("testcase");
    REQUIRE(cases.size() == 3);
    CHECK(cases[0]->attr("classname") == "cb");
    CHECK(cases[0]->attr("name") == "transform");
    CHECK(cases[0]->attr("time") == "0.010");
    CHECK(cases[0]->first("failure") == nullptr);
    // The Ant schema allows a testcase nothing but its failure or error: an expected verdict's evidence is in
    // the suite's output.
    CHECK(cases[0]->first("system-out") == nullptr);
    CHECK(suites[0]->first("system-out")->text.rfind("cb.transform: proved\n", 0) == 0);
  }
  SECTION("an unexpected verdict is a failure whose text is the evidence") {
    auto const* bogus = suites[0]->all("testcase")[2];
    auto const* failure = bogus->first("failure");
    REQUIRE(failure != nullptr);
    CHECK(failure->attr("message") == "expected holds, got refuted");
    CHECK(failure->text == "refuted: A=[1+2i 0 -1i 3] z=1i k=2 gives lhs - rhs = [-2+i 0 0 0]");
  }
  SECTION("the error verdict is an error") {
    auto const* det = suites[3]->all("testcase")[1];
    auto const* error = det->first("error");
    REQUIRE(error != nullptr);
    CHECK(error->attr("message") == "undefined at every input tried; skipped 1000 inputs where it is undefined: division by zero");
    CHECK(det->first("failure") == nullptr);
  }
  SECTION("each testsuite has the Ant schema's id, package, timestamp and host; each testcase its place") {
    CHECK(suites[0]->attr("id") == "0");
    CHECK(suites[3]->attr("id") == "3");
    CHECK(suites[0]->attr("package") == "cb");
    CHECK(suites[0]->attr("timestamp").size() == 19);
    CHECK_FALSE(suites[0]->attr("hostname").empty());
    auto placed = rep;
    placed.results[0].file = "proofs/suites/cb.mcv";
    placed.results[0].line = 12;
    placed.started = std::chrono::system_clock::time_point(std::chrono::seconds(1798110425));
    std::ostringstream again;
    cli::write_junit(again, placed);
    auto const reread = test::parse_xml(again.str());
    auto const* first = reread->all("testsuite")[0]->first("testcase");
    CHECK(first->attr("file") == "proofs/suites/cb.mcv");
    CHECK(first->attr("line") == "12");
    CHECK(reread->all("testsuite")[0]->attr("timestamp") == "2026-12-24T11:07:05");
    CHECK(reread->all("testsuite")[0]->all("testcase")[1]->attr("file").empty());
  }
  SECTION("the seed is a property") {
    auto const* properties = suites[0]->first("properties");
    REQUIRE(properties != nullptr);
    CHECK(properties->first("property")->attr("value") == "20261213");
  }
  SECTION("names and messages are escaped") {
    auto nasty = rep;
    nasty.results[6].name = "a<b>&\"c'";
    nasty.results[6].trials.skipped = 0;
    nasty.results[6].failure = proofs::failure{proofs::failure::kind::evaluation, {}, {}};
    nasty.results[6].failure->detail = std::string("line 1\nline 2 <&> \"q\" \x01 end");
    std::ostringstream again;
    cli::write_junit(again, nasty);
    auto const reread = test::parse_xml(again.str());
    auto const* det = reread->all("testsuite")[3]->all("testcase")[1];
    CHECK(det->attr("name") == "a<b>&\"c'");
    CHECK(det->first("error")->attr("message") == "line 1\nline 2 <&> \"q\" \xEF\xBF\xBD end");
  }
  SECTION("a suite file that did not parse is an error testcase") {
    auto broken = rep;
    broken.file_errors.push_back({"proofs/suites/bad.mcv", bad_suite_diagnostic(), {}});
    std::ostringstream again;
    cli::write_junit(again, broken);
    auto const reread = test::parse_xml(again.str());
    CHECK(reread->attr("errors") == "2");
    auto const* last = reread->all("testsuite").back();
    CHECK(last->attr("name") == "proofs/suites/bad.mcv");
    CHECK(last->first("testcase")->first("error")->attr("message") == "expected ':'");
    CHECK(last->first("testcase")->first("error")->text.rfind("proofs/suites/bad.mcv:3:9: error: expected ':'\nholds a U == U\n", 0) == 0);
  }
  SECTION("a regression against a baseline is a failure") {
    auto compared = rep;
    proofs::baseline_comparison b{"base.json", {}};
    b.changes.push_back({proofs::baseline_change::kind::changed, "cquat.qinv",
                         proofs::baseline_entry{expectation::holds, verdict::proved, true, std::nullopt, std::nullopt},
                         proofs::baseline_entry{expectation::holds, verdict::numeric, true, std::nullopt, std::nullopt}, true, false});
    compared.baseline = b;
    std::ostringstream again;
    cli::write_junit(again, compared);
    auto const reread = test::parse_xml(again.str());
    CHECK(reread->attr("failures") == "2");
    auto const* last = reread->all("testsuite").back();
    CHECK(last->attr("name") == "baseline");
    CHECK(last->first("testcase")->first("failure")->text == "cquat.qinv: proved -> numeric");
  }
#ifdef MATHC_XMLLINT
  SECTION("xmllint reads it as well-formed XML") {
    auto nasty = rep;
    nasty.results[0].name = "x<&>\"'\x02";
    CHECK(xmllint_status(nasty, "--noout") == 0);
  }
  SECTION("xmllint finds it valid against the strict Ant schema, with file errors and a baseline") {
    auto full = rep;
    full.results[0].file = "cb.mcv";
    full.results[0].line = 3;
    full.file_errors.push_back({"proofs/suites/bad.mcv", bad_suite_diagnostic(), {}});
    proofs::baseline_comparison b{"base.json", {}};
    b.changes.push_back({proofs::baseline_change::kind::removed, "cb.gone",
                         proofs::baseline_entry{expectation::holds, verdict::proved, true, std::nullopt, std::nullopt},
                         std::nullopt, true, false});
    full.baseline = b;
    CHECK(xmllint_status(full, std::string("--noout --schema ") + MATHC_JUNIT_XSD) == 0);
  }
#endif
}

TEST_CASE("the tiny XML reader refuses what is not well-formed", "[proofs][report][junit]") {
  CHECK_THROWS(test::parse_xml("<a><b></a></b>"));
  CHECK_THROWS(test::parse_xml("<a x=1/>"));
  CHECK_THROWS(test::parse_xml("<a>&nbsp;</a>"));
  CHECK_THROWS(test::parse_xml("<a>1 < 2</a>"));
  CHECK_THROWS(test::parse_xml("<a x=\"1\" x=\"2\"/>"));
  CHECK_THROWS(test::parse_xml("<a/><b/>"));
  CHECK_THROWS(test::parse_xml(std::string("<a>\x01</a>")));
  CHECK_NOTHROW(test::parse_xml("<?xml version=\"1.0\"?>\n<a x='1'><b/>t &amp; &#10;</a>\n"));
}

TEST_CASE("shell quoting of replay commands", "[proofs][report]") {
  CHECK(cli::shell_quote("cb.associative") == "cb.associative");
  CHECK(cli::shell_quote("U*V == x0") == "'U*V == x0'");
  CHECK(cli::shell_quote("it's") == "'it'\\''s'");
  CHECK(cli::shell_quote("") == "''");
}

TEST_CASE("progress shows on one line once a run has taken its delay, or as a stream", "[proofs][report][progress]") {
  std::ostringstream out;
  proofs::result transform, associative;
  transform.suite = associative.suite = "cb";
  transform.name = "transform";
  transform.got = proofs::verdict::proved;
  associative.name = "associative";
  associative.got = proofs::verdict::proved;  // expected holds by default: unexpected for `fails`
  associative.expected = proofs::expectation::fails;
  SECTION("a line, past the delay: the one just decided, whichever it is") {
    cli::progress_meter meter(out, cli::progress_style::line, 0);
    meter.update(1, 2, associative);
    meter.update(2, 2, transform);
    meter.finish();
    CHECK(out.str() == "\r\033[K[1/2] cb.associative\r\033[K[2/2] cb.transform\r\033[K");
  }
  SECTION("a stream, a line per result in the order decided, from the start") {
    cli::progress_meter meter(out, cli::progress_style::stream, 3600);
    meter.update(1, 2, associative);
    meter.update(2, 2, transform);
    meter.finish();
    CHECK(out.str() == "[1/2] cb.associative  proved  UNEXPECTED\n[2/2] cb.transform  proved\n");
  }
  SECTION("a line not before the delay") {
    cli::progress_meter meter(out, cli::progress_style::line, 3600);
    meter.update(1, 1, transform);
    meter.finish();
    CHECK(out.str().empty());
  }
  SECTION("nothing with none") {
    cli::progress_meter meter(out, cli::progress_style::none, 0);
    meter.update(1, 1, transform);
    meter.finish();
    CHECK(out.str().empty());
  }
}

TEST_CASE("a statement is typeset as HTML with every character escaped", "[proofs][report][html]") {
  CHECK(cli::typeset_statement("U*V == V°") ==
        "<var>U</var><span class=\"op\">*</span><var>V</var> <span class=\"op eq\">=</span> <var>V</var><span class=\"op\">°</span>");
  CHECK(cli::typeset_statement("3i <-> θ") ==
        "<span class=\"num\">3i</span> <span class=\"op\">&lt;-&gt;</span> <var>θ</var>");
  std::string const hostile = cli::typeset_statement("a<b>&\"c\" given </td><script>");
  CHECK(hostile.find("<script") == std::string::npos);
  CHECK(hostile.find("</td") == std::string::npos);
  CHECK(hostile.find("<span class=\"kw\">given</span>") != std::string::npos);
}
