// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/mutation_test.cpp: the engine on mutants of every true identity of proofs/suites/ (tests/proofs/mutants.hpp).
// A mutant the engine proves is re-decided here by exact evaluation at points the engine did not choose (on the
// condition, for `given`); a non-zero value there is a false proof, the one failure this product must not have.
#include "proofs/exact/condition.hpp"
#include "cli/report.hpp"
#include "proofs/run/runner.hpp"
#include "tests/proofs/mutants.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

using namespace mathc;
using namespace mathc::proofs;

namespace {

/// A point where the identity is defined (and on its condition) and LHS - RHS is not 0, from many draws.
std::optional<std::string> exact_counterexample(const identity& id) {
  for (const auto& s : samples_on(id, condition_equations(id), 0xfa15e, 4, 60))
    if (!s.value.zero) {
      std::ostringstream point;
      for (const auto& [symbol, value] : s.values) point << symbol << "=" << value << " ";
      return point.str();
    }
  return std::nullopt;
}

}  // namespace

TEST_CASE("no mutant of a true identity is falsely proved", "[proofs][mutation]") {
  std::deque<suite> suites;  // the identities point into them
  std::vector<const identity*> ids;
  std::vector<test::mutant> made;
  std::size_t unparsable = 0;
  for (const auto& entry : std::filesystem::directory_iterator(MATHC_SUITES_DIR)) {
    if (entry.path().extension() != ".mcv") continue;
    auto const file = test::read_suite_file(entry.path());
    suite const original = parse_suite(file);
    for (const auto& m : test::mutants_of(original, 3)) {
      auto const mutated = std::make_shared<lang::source_file>(lang::source_file{file->name, test::suite_with(original, {m})});
      try {
        suites.push_back(parse_suite(mutated));
      } catch (const mathc::error& e) {
        if (e.kind() != mathc::error_kind::syntax) throw;
        ++unparsable;
        continue;
      }
      for (const auto& id : suites.back().identities)
        if (id.name.find("__m") != std::string::npos) ids.push_back(&id), made.push_back(m);
    }
  }
  REQUIRE(ids.size() >= 150);

  run_options options;
  options.trials = 200;
  options.timeout = 5;
  options.jobs = 2;
  std::vector<result> const results = run(ids, options);

  std::map<std::string, std::size_t> count;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const result& r = results[k];
    ++count[to_string(r.got)];
    if (std::getenv("MATHC_MUTANTS_VERBOSE"))
      std::cout << to_string(r.got) << "  " << made[k].kind << "  " << made[k].statement << "\n";
    if (r.got != verdict::proved) continue;
    std::optional<std::string> const counter = exact_counterexample(*ids[k]);
    INFO(made[k].kind << " mutant of " << made[k].of << ": " << made[k].statement);
    INFO("proved, but not 0 exactly at " << counter.value_or(""));
    CHECK_FALSE(counter);
  }
  std::cout << "mutants: " << ids.size() << " (" << unparsable << " did not parse):";
  for (const auto& [verdict, n] : count) std::cout << " " << n << " " << verdict;
  std::cout << "\n";
  // Most mutants are false; a mutant proved must have been true (checked above), and those are few.
  CHECK(count["proved"] * 4 < ids.size());
}
