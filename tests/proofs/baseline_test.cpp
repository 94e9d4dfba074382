// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/baseline_test.cpp: tests proofs/compare/baseline.hpp: the round trip, the atomic write, change detection
// and which changes are regressions.
#include "proofs/compare/baseline.hpp"

#include "tests/proofs/fixtures.hpp"

#include "tests/support/error_matchers.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

using namespace mathc;
using proofs::baseline_change;
using proofs::expectation;
using proofs::verdict;

namespace {

/// A fresh directory under /tmp, removed with its files at the end of the scope.
class temp_dir {
 public:
  temp_dir() {
    char pattern[] = "/tmp/mathc-baseline-XXXXXX";
    char* made = ::mkdtemp(pattern);
    if (!made) throw std::runtime_error("mkdtemp failed");
    path_ = made;
  }
  ~temp_dir() {
    for (const auto& f : files()) std::remove((path_ + "/" + f).c_str());
    ::rmdir(path_.c_str());
  }
  const std::string& path() const { return path_; }
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    if (DIR* d = ::opendir(path_.c_str())) {
      while (dirent* e = ::readdir(d)) {
        std::string const name = e->d_name;
        if (name != "." && name != "..") out.push_back(name);
      }
      ::closedir(d);
    }
    return out;
  }

 private:
  std::string path_;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

proofs::result* find(std::vector<proofs::result>& results, const std::string& name) {
  for (auto& r : results)
    if (r.name == name) return &r;
  return nullptr;
}

const baseline_change* change_of(const std::vector<baseline_change>& changes, const std::string& identity) {
  for (const auto& c : changes)
    if (c.identity == identity) return &c;
  return nullptr;
}

}  // namespace

TEST_CASE("a baseline records every verdict and condition and reads back", "[proofs][baseline]") {
  temp_dir dir;
  std::string const path = dir.path() + "/baseline.json";
  auto const results = test::sample_results();
  proofs::write_baseline(path, results, 42);

  auto const read = proofs::read_baseline(path);
  REQUIRE(read.size() == results.size());
  for (const auto& r : results) {
    auto const it = read.find(r.suite + "." + r.name);
    REQUIRE(it != read.end());
    CHECK(it->second == proofs::entry_of(r));
  }
  CHECK(read.at("cinv.formula").condition == std::optional<std::string>("U3"));
  CHECK(read.at("cb.bogus").ok == false);

  SECTION("the file is JSON keyed by suite.name") {
    auto const doc = nlohmann::json::parse(read_text(path));
    CHECK(doc["format"] == "mathc-verify baseline");
    CHECK(doc["version"] == 1);
    CHECK(doc["seed"] == 42);
    CHECK(doc["identities"]["cb.transform"]["verdict"] == "proved");
    CHECK(doc["identities"]["cb.transform"]["condition"].is_null());
  }
  SECTION("comparing a run with its own baseline finds no change") {
    CHECK(proofs::compare_baseline(path, results).empty());
  }
}

TEST_CASE("a baseline is written atomically", "[proofs][baseline]") {
  temp_dir dir;
  std::string const path = dir.path() + "/baseline.json";

  SECTION("no temporary is left behind") {
    proofs::write_baseline(path, test::sample_results());
    CHECK(dir.files() == std::vector<std::string>{"baseline.json"});
  }
  SECTION("an existing baseline is replaced whole") {
    write_text(path, std::string(100000, 'x'));
    proofs::write_baseline(path, test::sample_results());
    CHECK(dir.files() == std::vector<std::string>{"baseline.json"});
    CHECK_NOTHROW(proofs::read_baseline(path));
    CHECK(read_text(path).find("xxxx") == std::string::npos);
  }
  SECTION("a directory that does not exist is an error and leaves nothing") {
    CHECK_THROWS_MATCHES(proofs::write_baseline(dir.path() + "/missing/baseline.json", test::sample_results()),
                         mathc::error, mathc::test::is_error(mathc::error_kind::other));
    CHECK(dir.files().empty());
  }
  SECTION("a target that cannot be replaced is an error and leaves the temporary removed") {
    std::string const blocked = dir.path() + "/blocked";
    REQUIRE(::mkdir(blocked.c_str(), 0700) == 0);
    write_text(blocked + "/keep", "x");  // rename() cannot replace a non-empty directory
    CHECK_THROWS_MATCHES(proofs::write_baseline(blocked, test::sample_results()), mathc::error,
                         mathc::test::is_error(mathc::error_kind::other));
    CHECK(dir.files() == std::vector<std::string>{"blocked"});
    std::remove((blocked + "/keep").c_str());
    ::rmdir(blocked.c_str());
  }
}

TEST_CASE("a baseline that is missing or not a baseline is a clear error", "[proofs][baseline]") {
  temp_dir dir;
  std::string const path = dir.path() + "/b.json";
  auto const results = test::sample_results();

  SECTION("missing") {
    CHECK_THROWS_WITH(proofs::compare_baseline(path, results),
                      Catch::Matchers::StartsWith("cannot read baseline " + path));
  }
  SECTION("not JSON") {
    write_text(path, "{\"format\": ");
    CHECK_THROWS_WITH(proofs::compare_baseline(path, results), Catch::Matchers::Contains("is not JSON"));
  }
  SECTION("JSON but not a baseline") {
    write_text(path, "[1, 2, 3]");
    CHECK_THROWS_WITH(proofs::compare_baseline(path, results), Catch::Matchers::Contains("is not a baseline"));
  }
  SECTION("an unknown verdict") {
    write_text(path, R"({"format": "mathc-verify baseline", "version": 1,
                         "identities": {"cb.x": {"expected": "holds", "verdict": "maybe"}}})");
    CHECK_THROWS_WITH(proofs::read_baseline(path), Catch::Matchers::Contains("cb.x has no valid \"verdict\""));
  }
  SECTION("a later version") {
    write_text(path, R"({"format": "mathc-verify baseline", "version": 2, "identities": {}})");
    CHECK_THROWS_MATCHES(proofs::read_baseline(path), mathc::error, mathc::test::is_error(mathc::error_kind::other));
  }
}

TEST_CASE("changes against a baseline, and which are regressions", "[proofs][baseline]") {
  auto const before_results = test::sample_results();
  proofs::baseline before;
  for (const auto& r : before_results) before[r.suite + "." + r.name] = proofs::entry_of(r);

  auto after = before_results;

  SECTION("a proved identity that becomes numeric regressed, though it still meets `holds`") {
    find(after, "transform")->got = verdict::numeric;
    auto const changes = proofs::compare(before, after);
    REQUIRE(changes.size() == 1);
    CHECK(changes[0].what == baseline_change::kind::changed);
    CHECK(changes[0].identity == "cb.transform");
    CHECK(changes[0].regression);
    CHECK(changes[0].describe() == "cb.transform: proved -> numeric");
  }
  SECTION("one that met its expectation and no longer does regressed") {
    find(after, "associative")->got = verdict::proved;
    auto const changes = proofs::compare(before, after);
    REQUIRE(changes.size() == 1);
    CHECK(changes[0].regression);
    CHECK(changes[0].describe() == "cb.associative: refuted -> proved, no longer meets its expectation");
  }
  SECTION("an error that becomes proved changed without regressing") {
    find(after, "det")->got = verdict::proved;
    auto const changes = proofs::compare(before, after);
    REQUIRE(changes.size() == 1);
    CHECK_FALSE(changes[0].regression);
    CHECK(changes[0].describe() == "cquat.det: error -> proved, now meets its expectation");
  }
  SECTION("refuted becoming conditional changed without regressing") {
    find(after, "associative")->got = verdict::conditional;
    find(after, "associative")->condition = "U0";
    auto const changes = proofs::compare(before, after);
    REQUIRE(changes.size() == 1);
    CHECK_FALSE(changes[0].regression);
    CHECK(changes[0].describe() == "cb.associative: refuted -> conditional, condition (none) -> U0");
  }
  SECTION("a changed condition is listed, not a regression") {
    find(after, "formula")->condition = "U2";
    auto const changes = proofs::compare(before, after);
    REQUIRE(changes.size() == 1);
    CHECK_FALSE(changes[0].regression);
    CHECK(changes[0].describe() == "cinv.formula: condition U3 -> U2");
  }
  SECTION("new and removed identities are listed, not regressions") {
    after.erase(after.begin());  // cb.transform
    after.push_back(test::make_result("cb", "fresh", "U == U", expectation::holds, verdict::proved));
    auto const changes = proofs::compare(before, after);
    REQUIRE(changes.size() == 2);
    auto const* added = change_of(changes, "cb.fresh");
    auto const* removed = change_of(changes, "cb.transform");
    REQUIRE(added);
    REQUIRE(removed);
    CHECK(added->what == baseline_change::kind::added);
    CHECK(removed->what == baseline_change::kind::removed);
    CHECK_FALSE(added->regression);
    CHECK_FALSE(removed->regression);
    CHECK(added->describe() == "cb.fresh: new, proved");
    CHECK(removed->describe() == "cb.transform: removed, was proved");
    CHECK(changes.back().what == baseline_change::kind::removed);

    SECTION("a run of a selection does not call the rest removed") {
      auto const selected = proofs::compare(before, after, false);
      REQUIRE(selected.size() == 1);
      CHECK(selected[0].identity == "cb.fresh");
    }
  }
  SECTION("regressions are counted") {
    find(after, "transform")->got = verdict::error;
    find(after, "formula")->condition = "U1";
    proofs::baseline_comparison const c{"b.json", proofs::compare(before, after)};
    CHECK(c.changes.size() == 2);
    CHECK(c.regressions() == 1);
  }
}

TEST_CASE("conditions compare by their polynomial, not GiNaC's term order", "[proofs][baseline][condition]") {
  // Symptom: two runs printed the same factor as `U3 * V0` and `V0 * U3`, and the baseline called it changed.
  auto same = [](const char* a, const char* b) {
    return proofs::same_condition(std::string(a), std::string(b));
  };
  CHECK(same("U3 * V0", "V0 * U3"));
  CHECK(same("W0 * (V3*W3+W1*V1+V2*W2)", "(V2*W2+V1*W1+W3*V3) * W0"));
  CHECK(same("x^2 - 1", "-1+x^2"));
  CHECK(same("(x-1) * (x+1)", "x^2-1"));
  // A condition says where a polynomial is 0: its sign and scale do not change where.
  CHECK(same("U3 - V3", "V3 - U3"));
  CHECK(same("U3 - V3", "2*U3 - 2*V3"));
  CHECK_FALSE(same("U3 - V3", "U3 + V3"));
  CHECK_FALSE(same("U3", "U3^2"));
  CHECK_FALSE(same("a/b", "b/a"));
  CHECK_FALSE(same("a ^ 2", "2 ^ a"));
  CHECK_FALSE(same("U3", "0"));
  // Text that is not a polynomial is only the same as itself.
  CHECK(same("not ) a condition", "not ) a condition"));
  CHECK_FALSE(same("not ) a condition", "not ) a  condition"));
  CHECK(proofs::same_condition(std::nullopt, std::nullopt));
  CHECK_FALSE(proofs::same_condition(std::string("U3"), std::nullopt));
  CHECK(same("x^(-1) * (x^2 - x)", "x - 1"));
  CHECK(same("1/2*k - 1/2", "k - 1"));
  // A baseline from anyone: deep brackets and vast powers are read in linear time, with no recursion limit hit.
  CHECK(same("2^(1073741824) * k", "k * 2^1073741824"));
  CHECK_FALSE(same("2^1073741824 * k", "2^1073741823 * k + 1"));
  std::string const deep = std::string(20000, '(') + "k" + std::string(20000, ')');
  CHECK_FALSE(same(deep.c_str(), "k"));
  std::string const shallow = std::string(150, '(') + "k" + std::string(150, ')');
  CHECK(same(shallow.c_str(), "2*k"));

  proofs::baseline before;
  auto results = test::sample_results();
  for (const auto& r : results) before[r.suite + "." + r.name] = proofs::entry_of(r);
  before["cinv.formula"].condition = "U1*U3";
  for (auto& r : results)
    if (r.name == "formula") r.condition = "U3 * U1";
  CHECK(proofs::compare(before, results).empty());
}
