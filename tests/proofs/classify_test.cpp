// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/classify_test.cpp: the classification report (proofs/classify.hpp): the rows of proofs/classify.mcv
// for the Hamilton product against the known facts about quaternions, the CB product's row as the engine decides
// it, and the text, Markdown and JSON tables of hand-built results.
#include "proofs/classify.hpp"

#include "proofs/select.hpp"
#include "tests/proofs/fixtures.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>

namespace proofs = mathc::proofs;
using proofs::expectation;
using proofs::verdict;

namespace {

proofs::suite classify_suite() {
  std::ifstream in(MATHC_CLASSIFY_SUITE);
  REQUIRE(in);
  std::string text(std::istreambuf_iterator<char>(in), {});
  return proofs::parse_suite(std::make_shared<mathc::lang::source_file>(mathc::lang::source_file{MATHC_CLASSIFY_SUITE, text}));
}

/// The identities of one row of proofs/classify.mcv decided in this process, and tabulated.
proofs::classification decide_row(const std::string& row) {
  proofs::suite const s = classify_suite();
  proofs::run_options options;
  options.trials = 200;
  options.seed = proofs::default_seed;
  std::vector<proofs::result> results;
  for (const auto& id : s.identities)
    if (id.name.rfind(row + ".", 0) == 0) results.push_back(proofs::decide(id, options));
  REQUIRE_FALSE(results.empty());
  return proofs::tabulate(std::move(results), options.seed);
}

/// The verdict in the cell (row, property); fails the test when there is none.
verdict cell(const proofs::classification& c, const std::string& row, const std::string& column) {
  auto const r = std::find_if(c.rows.begin(), c.rows.end(), [&](const auto& h) { return h.key == row; });
  auto const k = std::find_if(c.columns.begin(), c.columns.end(), [&](const auto& h) { return h.key == column; });
  REQUIRE(r != c.rows.end());
  REQUIRE(k != c.columns.end());
  const auto& x = c.cells[r - c.rows.begin()][k - c.columns.begin()];
  REQUIRE(x);
  return c.results[x->result].got;
}

}  // namespace

TEST_CASE("classify: the Hamilton product is an associative, alternative composition algebra with identity x0",
          "[proofs][classify][hamilton]") {
  proofs::classification const c = decide_row("hamilton");
  REQUIRE(c.rows.size() == 1);
  CHECK(c.rows[0].title == "Hamilton product U^V");
  CHECK(cell(c, "hamilton", "associative") == verdict::proved);
  CHECK(cell(c, "hamilton", "commutative") == verdict::refuted);
  CHECK(cell(c, "hamilton", "left_alternative") == verdict::proved);
  CHECK(cell(c, "hamilton", "right_alternative") == verdict::proved);
  CHECK(cell(c, "hamilton", "flexible") == verdict::proved);
  CHECK(cell(c, "hamilton", "composition") == verdict::proved);
  CHECK(cell(c, "hamilton", "identity") == verdict::proved);
  CHECK(cell(c, "hamilton", "left_identity") == verdict::proved);
  CHECK(cell(c, "hamilton", "right_identity") == verdict::proved);
  CHECK(cell(c, "hamilton", "inverse") == verdict::proved);
  CHECK(cell(c, "hamilton", "conj_reverses") == verdict::proved);
  CHECK(proofs::all_ok(c));
  SECTION("the refuted cell has a footnote with its counterexample") {
    std::string const text = proofs::cell_text(c, 0, 1);
    CHECK(text == "refuted [1]");
    CHECK(proofs::footnote_text(c, 1).rfind("classify.hamilton.commutative: U^V == V^U: refuted, U=", 0) == 0);
  }
}

TEST_CASE("classify: the CB product is not power-associative, but composes norms and (U*V)° is V*U",
          "[proofs][classify][cb]") {
  proofs::classification const c = decide_row("cb");
  CHECK(cell(c, "cb", "associative") == verdict::refuted);
  CHECK(cell(c, "cb", "power_associative") == verdict::refuted);
  CHECK(cell(c, "cb", "flexible") == verdict::refuted);
  CHECK(cell(c, "cb", "left_alternative") == verdict::refuted);
  CHECK(cell(c, "cb", "composition") == verdict::proved);
  CHECK(cell(c, "cb", "anticommutative_vector") == verdict::proved);
  CHECK(cell(c, "cb", "conj_swaps") == verdict::proved);
  CHECK(cell(c, "cb", "left_identity") == verdict::refuted);
  CHECK(cell(c, "cb", "right_identity") == verdict::conditional);
  CHECK(cell(c, "cb", "prose_inverse") == verdict::proved);
  CHECK(proofs::all_ok(c));
}

TEST_CASE("classify: rows and columns come from the names ROW.PROPERTY", "[proofs][classify][table]") {
  using mathc::test::make_result;
  std::vector<proofs::result> rs;
  rs.push_back(make_result("classify", "p.commutative", "U*V == V*U", expectation::fails, verdict::refuted));
  rs.push_back(make_result("classify", "p.associative", "U*(V*S) == (U*V)*S", expectation::holds, verdict::proved));
  rs.push_back(make_result("classify", "q.associative", "A^(B^C) == (A^B)^C", expectation::holds, verdict::refuted));
  rs.push_back(make_result("classify", "q.my_property", "A == A", expectation::holds, verdict::proved));
  auto cond = make_result("classify", "q.right_identity", "U*x0 == U", expectation::fails, verdict::conditional);
  cond.condition = "U3";
  rs.push_back(cond);
  rs.push_back(make_result("other", "bare", "1 == 1", expectation::holds, verdict::numeric));

  proofs::classification const c = proofs::tabulate(rs, 7);
  REQUIRE(c.rows.size() == 3);
  CHECK(c.rows[0].key == "p");
  CHECK(c.rows[1].key == "q");
  CHECK(c.rows[2].key == "other");
  // Known properties first, in the report's order; the file's own after them.
  std::vector<std::string> keys;
  for (const auto& h : c.columns) keys.push_back(h.key);
  CHECK(keys == std::vector<std::string>{"associative", "commutative", "right_identity", "my_property", "bare"});
  CHECK(c.columns[2].title == "right identity x0");
  CHECK(c.columns[3].title == "my property");

  CHECK(proofs::cell_text(c, 0, 0) == "proved");
  CHECK(proofs::cell_text(c, 0, 1) == "refuted [1]");
  CHECK(proofs::cell_text(c, 1, 0) == "refuted [2] !");
  CHECK(proofs::cell_text(c, 1, 2) == "conditional [3]");
  CHECK(proofs::cell_text(c, 1, 1) == "-");
  CHECK(proofs::cell_text(c, 2, 4) == "numeric [4]");
  CHECK(proofs::footnote_text(c, 2) ==
        "classify.q.associative: A^(B^C) == (A^B)^C: UNEXPECTED (expected holds): refuted");
  CHECK(proofs::footnote_text(c, 3) == "classify.q.right_identity: U*x0 == U: conditional, holds when U3 = 0");
  CHECK_FALSE(proofs::all_ok(c));

  SECTION("text: a line per property, a column per product") {
    std::ostringstream out;
    proofs::write_classification(out, c, proofs::classify_format::text);
    std::string const t = out.str();
    INFO(t);
    CHECK(t.rfind("property           p            q                other\n"
                  "associative        proved       refuted [2] !    -\n", 0) == 0);
    CHECK(t.find("\nright identity x0  -            conditional [3]  -\n") != std::string::npos);
    CHECK(t.find("\n[3] classify.q.right_identity: U*x0 == U: conditional, holds when U3 = 0\n") != std::string::npos);
    CHECK(t.find("\n6 identities: 5 ok, 1 unexpected, 0 errors; seed 7\n") != std::string::npos);
  }
  SECTION("Markdown: a row per product, a column per property") {
    std::ostringstream out;
    proofs::write_classification(out, c, proofs::classify_format::markdown);
    std::string const m = out.str();
    CHECK(m.rfind("| product | associative | commutative | right identity x0 | my property | bare |\n"
                  "|---|---|---|---|---|---|\n"
                  "| p | proved | refuted [1] | - | - | - |\n", 0) == 0);
    CHECK(m.find("- [3] `classify.q.right_identity`: `U*x0 == U`: conditional, `holds when U3 = 0`\n") !=
          std::string::npos);
    SECTION("and --transpose turns it") {
      std::ostringstream t;
      proofs::write_classification(t, c, proofs::classify_format::markdown, true);
      CHECK(t.str().rfind("| property | p | q | other |\n", 0) == 0);
    }
  }
  SECTION("JSON: rows with cells by property, columns, footnotes, summary") {
    std::ostringstream out;
    proofs::write_classification(out, c, proofs::classify_format::json);
    nlohmann::json const j = nlohmann::json::parse(out.str());
    REQUIRE(j["rows"].size() == 3);
    CHECK(j["rows"][0]["key"] == "p");
    CHECK(j["rows"][0]["cells"]["commutative"]["verdict"] == "refuted");
    CHECK(j["rows"][0]["cells"]["commutative"]["footnote"] == 1);
    CHECK(j["rows"][0]["cells"]["associative"]["footnote"].is_null());
    CHECK_FALSE(j["rows"][0]["cells"].contains("right_identity"));
    CHECK(j["rows"][1]["cells"]["right_identity"]["condition"] == "U3");
    CHECK(j["rows"][1]["cells"]["associative"]["ok"] == false);
    CHECK(j["columns"][0]["key"] == "associative");
    CHECK(j["footnotes"].size() == 4);
    CHECK(j["footnotes"][2]["identity"] == "classify.q.right_identity");
    CHECK(j["seed"] == 7);
    CHECK(j["summary"]["unexpected"] == 1);
  }
}

TEST_CASE("classify: format names", "[proofs][classify]") {
  CHECK(proofs::parse_classify_format("md") == proofs::classify_format::markdown);
  CHECK(proofs::parse_classify_format("markdown") == proofs::classify_format::markdown);
  CHECK(proofs::parse_classify_format("json") == proofs::classify_format::json);
  CHECK_FALSE(proofs::parse_classify_format("html"));
}

TEST_CASE("classify: an identity name may have dots, cb.associative", "[proofs][classify][suite]") {
  auto const file = std::make_shared<mathc::lang::source_file>(
      mathc::lang::source_file{"<test>", "suite s\nvars U V : quat\nholds cb.x.y: U == U\nfails z: U == V\n"});
  proofs::suite const s = proofs::parse_suite(file);
  REQUIRE(s.identities.size() == 2);
  CHECK(s.identities[0].name == "cb.x.y");
  CHECK(s.identities[1].name == "z");
}
