// SPDX-License-Identifier: GPL-2.0-or-later
// tests/cli/suggest_test.cpp: "did you mean" (cli/suggest.hpp): distances counted by hand, and what is too far.
#include "cli/suggest.hpp"

#include <catch2/catch.hpp>

using namespace mathc::cli;

TEST_CASE("edit distance counts insertions, deletions and substitutions", "[cli][suggest]") {
  CHECK(edit_distance("run", "run") == 0);
  CHECK(edit_distance("rnu", "run") == 2);  // two substitutions: no transpositions in Levenshtein's count
  CHECK(edit_distance("--trails", "--trials") == 2);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("prove", "prov") == 1);
}

TEST_CASE("the nearest word, none when all are far", "[cli][suggest]") {
  std::vector<std::string> const commands{"eval", "run", "prove", "list", "expand"};
  CHECK(nearest("rnu", commands) == std::vector<std::string>{"run"});
  CHECK(nearest("expnad", commands) == std::vector<std::string>{"expand"});
  CHECK(nearest("xyzzy", commands).empty());
  CHECK(did_you_mean("proove", commands) == "; did you mean 'prove'?");
  CHECK(did_you_mean("xyzzy", commands).empty());
}

TEST_CASE("a filter that matches nothing names what names look like, and the nearest", "[cli][suggest]") {
  std::vector<std::string> const names{"cb.transform", "cb.associative", "rotation.sandwich"};
  std::string const m = no_match_message("run", {"transfrom"}, names);
  CHECK(m == "mathc-verify run: error: --filter transfrom matches no identity; names are suite.name, as "
             "cb.transform; the nearest: cb.transform\n");
  CHECK(no_match_message("run", {"zzz*"}, names).find("nearest") == std::string::npos);
}
