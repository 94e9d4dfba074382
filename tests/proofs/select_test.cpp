// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/select_test.cpp: tests proofs/identity/select.hpp: `--shard I/N` partitions, `--filter` globs, `--seed`.
#include "proofs/identity/select.hpp"

#include "tests/support/error_matchers.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

using namespace mathc;

namespace {

std::vector<std::string> names(std::size_t n) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < n; ++k) out.push_back("s" + std::to_string(k % 3) + ".id" + std::to_string(k));
  return out;
}

}  // namespace

TEST_CASE("a --shard I/N argument is parsed and checked", "[proofs][select]") {
  auto const s = proofs::parse_shard("2/4");
  CHECK(s.index == 2);
  CHECK(s.count == 4);
  CHECK(proofs::parse_shard("1/1").count == 1);
  CHECK_THROWS_WITH(proofs::parse_shard("0/4"), "--shard 0/4: I must be between 1 and 4");
  CHECK_THROWS_WITH(proofs::parse_shard("5/4"), "--shard 5/4: I must be between 1 and 4");
  CHECK_THROWS_WITH(proofs::parse_shard("1/0"), "--shard 1/0: N must be at least 1");
  CHECK_THROWS_WITH(proofs::parse_shard("2"), "--shard 2: expected I/N, e.g. 2/4");
  CHECK_THROWS_MATCHES(proofs::parse_shard("a/b"), mathc::error, mathc::test::is_error(mathc::error_kind::other));
  CHECK_THROWS_MATCHES(proofs::parse_shard("-1/3"), mathc::error, mathc::test::is_error(mathc::error_kind::other));
  CHECK_THROWS_MATCHES(proofs::parse_shard("1/3/"), mathc::error, mathc::test::is_error(mathc::error_kind::other));
  CHECK_THROWS_MATCHES(proofs::parse_shard(""), mathc::error, mathc::test::is_error(mathc::error_kind::other));
}

TEST_CASE("the shards of a run hold every identity exactly once", "[proofs][select][shard]") {
  auto const n = GENERATE(0, 1, 2, 5, 17, 40);
  auto const count = GENERATE(1, 2, 3, 7, 50);
  auto const all = names(static_cast<std::size_t>(n));
  std::vector<int> seen(all.size(), 0);
  std::size_t largest = 0, smallest = all.size();
  for (std::size_t i = 1; i <= static_cast<std::size_t>(count); ++i) {
    auto const part = proofs::select(all, {}, {i, static_cast<std::size_t>(count)});
    for (std::size_t k : part) ++seen[k];
    largest = std::max(largest, part.size());
    smallest = std::min(smallest, part.size());
    CHECK(std::is_sorted(part.begin(), part.end()));
  }
  for (int s : seen) CHECK(s == 1);
  CHECK(largest - smallest <= 1);  // balanced
}

TEST_CASE("a shard is stable: adding identities at the end moves no other", "[proofs][select][shard]") {
  auto const before = names(10), after = names(14);
  for (std::size_t i = 1; i <= 3; ++i) {
    auto const a = proofs::select(before, {}, {i, 3});
    auto const b = proofs::select(after, {}, {i, 3});
    REQUIRE(b.size() >= a.size());
    CHECK(std::vector<std::size_t>(b.begin(), b.begin() + a.size()) == a);
  }
}

TEST_CASE("a --filter glob selects by suite.name, and shards split what it selects", "[proofs][select][filter]") {
  std::vector<std::string> const all = {"cb.transform", "cb.associative", "inverse.inv_right", "cbx.other",
                                        "cquat.qinv_dual"};
  CHECK(proofs::select(all, {"cb.*"}) == std::vector<std::size_t>{0, 1});
  CHECK(proofs::select(all, {"*.inv*"}) == std::vector<std::size_t>{2});
  CHECK(proofs::select(all, {"*qinv*"}) == std::vector<std::size_t>{4});
  CHECK(proofs::select(all, {"cb.transform", "cquat.*"}) == std::vector<std::size_t>{0, 4});
  CHECK(proofs::select(all, {"c?.*"}) == std::vector<std::size_t>{0, 1});
  CHECK(proofs::select(all, {"[ic]*.*_*"}) == std::vector<std::size_t>{2, 4});
  CHECK(proofs::select(all, {"nothing"}).empty());
  CHECK(proofs::select(all, {}).size() == all.size());
  // Shard k of the filtered list, not of the whole one: cb.* holds 0 and 1, one in each shard.
  CHECK(proofs::select(all, {"cb.*"}, {1, 2}) == std::vector<std::size_t>{0});
  CHECK(proofs::select(all, {"cb.*"}, {2, 2}) == std::vector<std::size_t>{1});
}

TEST_CASE("a --seed is a number or 'random'", "[proofs][select][seed]") {
  CHECK(proofs::parse_seed("20261213") == 20261213u);
  CHECK(proofs::parse_seed("0") == 0u);
  CHECK(proofs::parse_seed("18446744073709551615") == 18446744073709551615ull);
  CHECK(proofs::parse_seed("0xff") == 255u);
  CHECK_THROWS_MATCHES(proofs::parse_seed("18446744073709551616"), mathc::error,
                       mathc::test::is_error(mathc::error_kind::other));
  CHECK_THROWS_MATCHES(proofs::parse_seed("-1"), mathc::error, mathc::test::is_error(mathc::error_kind::other));
  CHECK_THROWS_MATCHES(proofs::parse_seed("12x"), mathc::error, mathc::test::is_error(mathc::error_kind::other));
  CHECK_THROWS_MATCHES(proofs::parse_seed(""), mathc::error, mathc::test::is_error(mathc::error_kind::other));
  CHECK(proofs::parse_seed("random") != proofs::parse_seed("random"));
  CHECK(proofs::default_seed == 20261213u);
}

TEST_CASE("keyword expressions (run -k): words are substrings of suite.name in any case, with and, or, not and parentheses", "[select]") {
  using mathc::proofs::keyword_expression;
  CHECK(keyword_expression("cb").matches("cb.transform"));
  CHECK(keyword_expression("CB").matches("classify.cb.flexible"));
  CHECK_FALSE(keyword_expression("cb and not transform").matches("cb.transform"));
  CHECK(keyword_expression("cb and not transform").matches("cb.square"));
  CHECK(keyword_expression("inverse or qinv").matches("cquat.qinv_left"));
  CHECK_FALSE(keyword_expression("inverse or qinv").matches("cb.square"));
  // not binds tighter than and, and tighter than or; parentheses group.
  CHECK(keyword_expression("not cb and square").matches("rotation.square"));
  CHECK_FALSE(keyword_expression("not (cb or rotation) and square").matches("rotation.square"));
  CHECK(keyword_expression("a or b and c").matches("x.a"));
  CHECK_FALSE(keyword_expression("(a or b) and c").matches("x.a"));
  // The words are not keywords inside a name: "cbandy" is one word.
  CHECK(keyword_expression("cbandy").matches("s.cbandy"));
  CHECK_THROWS_WITH(keyword_expression("cb and"), "-k 'cb and': at column 7: expected a word, got the end");
  CHECK_THROWS_WITH(keyword_expression("(cb"), "-k '(cb': at column 4: expected ')' to close the '('");
  CHECK_THROWS_WITH(keyword_expression("cb square"), "-k 'cb square': at column 4: expected 'and', 'or' or the end, got 'square'");
  CHECK_THROWS_WITH(keyword_expression(""), "-k '': at column 1: expected a word, got the end");
}

TEST_CASE("keyword expressions (run -k) select before the shard: the shards of a selection are disjoint and cover it", "[select]") {
  std::vector<std::string> const names = {"cb.a", "cb.b", "hamilton.a", "cb.c", "cb.d"};
  mathc::proofs::keyword_expression const k("cb");
  CHECK(mathc::proofs::select(names, {}, {}, &k) == std::vector<std::size_t>{0, 1, 3, 4});
  CHECK(mathc::proofs::select(names, {}, {1, 2}, &k) == std::vector<std::size_t>{0, 3});
  CHECK(mathc::proofs::select(names, {}, {2, 2}, &k) == std::vector<std::size_t>{1, 4});
  CHECK(mathc::proofs::select(names, {"*.a"}, {}, &k) == std::vector<std::size_t>{0});
}
