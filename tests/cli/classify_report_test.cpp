// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cli/classify_report_test.cpp: the classification table (cli/classify_report.hpp) of hand-built results as
// text, Markdown and JSON.
#include "cli/classify_report.hpp"

#include "tests/proofs/fixtures.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sstream>

namespace cli = mathc::cli;
namespace proofs = mathc::proofs;
using proofs::expectation;
using proofs::verdict;

TEST_CASE("classify: the table as text, Markdown and JSON", "[cli][classify][table]") {
  proofs::classification const c = proofs::tabulate(mathc::test::classify_results(), 7);
  CHECK(cli::cell_text(c, 0, 0) == "proved");
  CHECK(cli::cell_text(c, 0, 1) == "refuted [1]");
  CHECK(cli::cell_text(c, 1, 0) == "refuted [2] !");
  CHECK(cli::cell_text(c, 1, 2) == "conditional [3]");
  CHECK(cli::cell_text(c, 1, 1) == "-");
  CHECK(cli::cell_text(c, 2, 4) == "numeric [4]");
  CHECK(cli::footnote_text(c, 2) ==
        "classify.q.associative: A^(B^C) == (A^B)^C: UNEXPECTED (expected holds): refuted");
  CHECK(cli::footnote_text(c, 3) == "classify.q.right_identity: U*x0 == U: conditional, holds when U3 = 0");
  CHECK_FALSE(proofs::all_ok(c));

  SECTION("text: a line per property, a column per product") {
    std::ostringstream out;
    cli::write_classification(out, c, cli::classify_format::text);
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
    cli::write_classification(out, c, cli::classify_format::markdown);
    std::string const m = out.str();
    CHECK(m.rfind("| product | associative | commutative | right identity x0 | my property | bare |\n"
                  "|---|---|---|---|---|---|\n"
                  "| p | proved | refuted [1] | - | - | - |\n", 0) == 0);
    CHECK(m.find("- [3] `classify.q.right_identity`: `U*x0 == U`: conditional, `holds when U3 = 0`\n") !=
          std::string::npos);
    SECTION("and --transpose turns it") {
      std::ostringstream t;
      cli::write_classification(t, c, cli::classify_format::markdown, true);
      CHECK(t.str().rfind("| property | p | q | other |\n", 0) == 0);
    }
  }
  SECTION("JSON: rows with cells by property, columns, footnotes, summary") {
    std::ostringstream out;
    cli::write_classification(out, c, cli::classify_format::json);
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


TEST_CASE("classify: format names", "[cli][classify]") {
  CHECK(cli::parse_classify_format("md") == cli::classify_format::markdown);
  CHECK(cli::parse_classify_format("markdown") == cli::classify_format::markdown);
  CHECK(cli::parse_classify_format("json") == cli::classify_format::json);
  CHECK_FALSE(cli::parse_classify_format("html"));
}

TEST_CASE("classify: an identity name may have dots, cb.associative", "[proofs][classify][suite]") {
  auto const file = std::make_shared<mathc::lang::source_file>(
      mathc::lang::source_file{"<test>", "suite s\nvars U V : quat\nholds cb.x.y: U == U\nfails z: U == V\n"});
  proofs::suite const s = proofs::parse_suite(file);
  REQUIRE(s.identities.size() == 2);
  CHECK(s.identities[0].name == "cb.x.y");
  CHECK(s.identities[1].name == "z");
}
