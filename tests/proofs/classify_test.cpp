// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/classify_test.cpp: the classification report (proofs/compare/classify.hpp): the rows of proofs/suites/classify.mcv
// for the Hamilton product against the known facts about quaternions, the CB product's row as the engine decides
// it, and the text, Markdown and JSON tables of hand-built results.
#include "proofs/compare/classify.hpp"

#include "proofs/identity/select.hpp"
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

/// The identities of one row of proofs/suites/classify.mcv decided in this process, and tabulated.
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
    REQUIRE(c.cells[0][1]);
    CHECK(c.cells[0][1]->footnote == 1u);
    CHECK(c.results[c.footnotes.at(0)].name == "hamilton.commutative");
    CHECK(c.results[c.footnotes.at(0)].counter);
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
  proofs::classification const c = proofs::tabulate(mathc::test::classify_results(), 7);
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

  CHECK_FALSE(proofs::all_ok(c));
}
