// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_merge.cpp: `mathc-verify merge FILE...`: the reports of a run's shards (`run --shard I/N`, or a test
// runner's sharding environment) joined into what one run would have written: JSON reports, JUnit reports,
// baselines or failure caches, all the files of one kind. A shard decides the identities k of the selection with
// k mod N = I - 1, in order, so the parts interleave back into the run's order.
#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/report.hpp"
#include "core/lang/error.hpp"
#include "core/lang/files.hpp"
#include "proofs/compare/baseline.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <set>
#include <sstream>

namespace mathc::cli {
namespace {

using json = nlohmann::ordered_json;

struct merge_settings {
  std::vector<std::string> files;
  std::string output;  ///< `-o FILE`; empty: standard output
};

/// A shard's file: its name and text.
struct part {
  std::string file, text;
};

/// Items of N parts, the part of shard I (1-based) holding items k with k mod N = I - 1, in order: the items of one
/// run. `shard_of(p)` is part p's shard; a set of parts that is not shards 1 to N of one selection is an error.
template <class T, class Shard>
std::vector<T> interleaved(const std::vector<std::vector<T>>& items, Shard shard_of, std::size_t count,
                           const std::vector<part>& parts) {
  std::vector<const std::vector<T>*> by_shard(count, nullptr);
  for (std::size_t p = 0; p < items.size(); ++p) {
    std::size_t const i = shard_of(p);
    if (i < 1 || i > count) throw error(parts[p].file + ": shard " + std::to_string(i) + " of " + std::to_string(count));
    if (by_shard[i - 1]) throw error(parts[p].file + ": shard " + std::to_string(i) + "/" + std::to_string(count) + " is given twice");
    by_shard[i - 1] = &items[p];
  }
  for (std::size_t i = 0; i < count; ++i)
    if (!by_shard[i]) throw error("shard " + std::to_string(i + 1) + "/" + std::to_string(count) + " is missing");
  std::vector<T> out;
  std::size_t total = 0;
  for (const auto* s : by_shard) total += s->size();
  for (std::size_t k = 0; k < total; ++k) {
    const std::vector<T>& s = *by_shard[k % count];
    if (k / count >= s.size())
      throw error("the shards hold " + std::to_string(total) + " identities, which shard " +
                  std::to_string(k % count + 1) + " does not split as one selection would: was one run with -x, "
                  "or with other suites or filters?");
    out.push_back(s[k / count]);
  }
  return out;
}

json parse_json(const part& p) {
  try {
    return json::parse(p.text);
  } catch (const json::exception& e) {
    throw error(p.file + " is not JSON: " + e.what());
  }
}

/// The same value of `key` in every document, or an error naming the file that differs.
void require_same(const std::vector<json>& docs, const std::vector<part>& parts, const char* key) {
  for (std::size_t p = 1; p < docs.size(); ++p)
    if (docs[p].value(key, json()) != docs[0].value(key, json()))
      throw error(parts[p].file + ": " + key + " " + docs[p].value(key, json()).dump() + ", but " + parts[0].file +
                  " has " + docs[0].value(key, json()).dump() + ": the shards must come from runs alike");
}

std::string merge_json_reports(const std::vector<part>& parts) {
  std::vector<json> docs;
  for (const auto& p : parts) docs.push_back(parse_json(p));
  require_same(docs, parts, "version");
  require_same(docs, parts, "seed");
  std::size_t const count = docs[0].at("shard").at("count").get<std::size_t>();
  std::vector<std::vector<json>> results;
  for (const auto& d : docs) {
    if (d.at("shard").at("count").get<std::size_t>() != count)
      throw error("the shards were cut into different numbers of parts");
    results.push_back(d.at("results").get<std::vector<json>>());
  }
  std::vector<json> const all =
      interleaved(results, [&](std::size_t p) { return docs[p].at("shard").at("index").get<std::size_t>(); }, count, parts);
  json doc;
  doc["format"] = docs[0].at("format");
  doc["version"] = docs[0].at("version");
  doc["results"] = all;
  std::size_t ok = 0, errors = 0, unproved = 0;
  for (const auto& r : all) {
    ok += r.at("ok").get<bool>();
    errors += r.at("verdict") == "error";
    unproved += r.at("verdict") == "numeric";
  }
  doc["summary"] = json{{"total", all.size()}, {"ok", ok}, {"unexpected", all.size() - ok - errors}, {"errors", errors},
                        {"unproved", unproved}};
  doc["seed"] = docs[0].at("seed");
  doc["shard"] = json{{"index", 1}, {"count", 1}};
  // A suite file that did not parse is reported by every shard: once here.
  json files = json::array();
  std::set<std::string> seen;
  for (const auto& d : docs)
    for (const auto& f : d.at("file_errors"))
      if (seen.insert(f.dump()).second) files.push_back(f);
  doc["file_errors"] = files;
  doc["baseline"] = nullptr;
  for (const auto& d : docs) {
    if (d.at("baseline").is_null()) continue;
    if (doc["baseline"].is_null()) {
      doc["baseline"] = json{{"file", d["baseline"]["file"]}, {"changes", json::array()}, {"regressions", 0}};
    }
    for (const auto& c : d["baseline"]["changes"]) doc["baseline"]["changes"].push_back(c);
    doc["baseline"]["regressions"] = doc["baseline"]["regressions"].get<std::size_t>() +
                                     d["baseline"]["regressions"].get<std::size_t>();
  }
  std::ostringstream out;
  write_json_document(out, doc, "results");
  return out.str();
}

std::string merge_baselines(const std::vector<part>& parts) {
  std::vector<json> docs;
  for (const auto& p : parts) docs.push_back(parse_json(p));
  require_same(docs, parts, "version");
  require_same(docs, parts, "seed");
  // Each shard's identities, in its run's order, interleaved into the order of one run.
  auto shard = [&](std::size_t p, const char* key) {
    return docs[p].contains("shard") ? docs[p]["shard"].at(key).get<std::size_t>() : std::size_t{1};
  };
  std::vector<std::vector<std::pair<std::string, json>>> identities;
  for (const auto& d : docs) {
    identities.emplace_back();
    for (const auto& [name, entry] : d.at("identities").items()) identities.back().emplace_back(name, entry);
  }
  json doc{{"format", docs[0].at("format")}, {"version", docs[0].at("version")}, {"seed", docs[0].at("seed")}};
  doc["identities"] = json::object();
  for (const auto& [name, entry] : interleaved(identities, [&](std::size_t p) { return shard(p, "index"); },
                                               shard(0, "count"), parts))
    doc["identities"][name] = entry;
  return doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string merge_failure_caches(const std::vector<part>& parts) {
  std::set<std::string> names;
  for (const auto& p : parts) {
    std::istringstream in(p.text);
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) names.insert(line);
  }
  std::string out;
  for (const auto& n : names) out += n + "\n";
  return out;
}

// JUnit: the reports cli/report.cpp writes, read back as far as merging needs.

/// The value of attribute `name` in the start tag `tag`, as written (escaped).
std::string attribute(std::string_view tag, const std::string& name) {
  std::string const key = " " + name + "=\"";
  auto const at = tag.find(key);
  if (at == std::string_view::npos) return {};
  auto const from = at + key.size();
  return std::string(tag.substr(from, tag.find('"', from) - from));
}

/// Each `<element ...>...</element>` of `text`, whole, in order.
std::vector<std::string_view> elements(std::string_view text, const std::string& element) {
  std::vector<std::string_view> out;
  std::string const open = "<" + element + " ", close = "</" + element + ">";
  for (std::size_t at = text.find(open); at != std::string_view::npos; at = text.find(open, at)) {
    auto const end = text.find(close, at);
    if (end == std::string_view::npos) throw error("a <" + element + "> is not closed");
    out.push_back(text.substr(at, end + close.size() - at));
    at = end + close.size();
  }
  return out;
}

/// Each start tag `<element ...>` of `text` (or `<element .../>`).
std::vector<std::string_view> start_tags(std::string_view text, const std::string& element) {
  std::vector<std::string_view> out;
  std::string const open = "<" + element + " ";
  for (std::size_t at = text.find(open); at != std::string_view::npos; at = text.find(open, at + 1))
    out.push_back(text.substr(at, text.find('>', at) + 1 - at));
  return out;
}

/// A testcase, with its text in its suite's standard output where it passed.
struct junit_case {
  std::string suite, xml, passed;
  bool failed = false, errored = false;
  double seconds = 0;
};

std::string merge_junit(const std::vector<part>& parts) {
  std::vector<std::vector<junit_case>> cases(parts.size());
  std::vector<std::size_t> shard_index(parts.size(), 0);  // 0: the file says not (a shard with no testsuite)
  std::size_t count = 1;
  std::vector<std::string> others;  // file errors and baseline suites, whole, once each
  std::string seed, stamp, host;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    for (std::string_view suite : elements(parts[p].text, "testsuite")) {
      std::string_view const head = suite.substr(0, suite.find('>'));
      std::string const name = attribute(head, "name");
      if (stamp.empty()) stamp = attribute(head, "timestamp"), host = attribute(head, "hostname");
      for (std::string_view tag : start_tags(suite.substr(0, suite.find("</properties>")), "property")) {
        std::string const key = attribute(tag, "name"), value = attribute(tag, "value");
        if (key == "seed") {
          if (!seed.empty() && seed != value) throw error(parts[p].file + ": seed " + value + ", but another shard has " + seed);
          seed = value;
        } else if (key == "shard") {
          auto const slash = value.find('/');
          shard_index[p] = std::stoul(value.substr(0, slash));
          count = std::stoul(value.substr(slash + 1));
        }
      }
      auto const testcases = elements(suite, "testcase");
      bool const regular = !testcases.empty() && attribute(testcases[0].substr(0, testcases[0].find('>')), "name") != "parse" &&
                           name != "baseline";
      if (!regular) {
        // Every shard reports it, under its own id, time and shard: once here, numbered and timed below.
        std::string whole(suite);
        for (const char* key : {"id", "timestamp"}) {
          std::string const old = std::string(" ") + key + "=\"" + attribute(head, key) + "\"";
          whole.replace(whole.find(old), old.size(), std::string(" ") + key + "=\"@\"");
        }
        if (auto const at = whole.find("      <property name=\"shard\""); at != std::string::npos)
          whole.erase(at, whole.find('\n', at) + 1 - at);
        if (std::find(others.begin(), others.end(), whole) == others.end()) others.push_back(whole);
        continue;
      }
      // The standard output: a line at the margin starts each passed case's text.
      std::string_view out = suite.substr(suite.find("<system-out>") + 12);
      out = out.substr(0, out.find("</system-out>"));
      std::vector<std::string> passed;
      for (std::size_t at = 0; at < out.size();) {
        std::size_t end = out.find('\n', at);
        end = end == std::string_view::npos ? out.size() : end + 1;
        bool const starts = out.substr(at, 2) != "  ";
        if (starts || passed.empty()) passed.emplace_back();
        passed.back() += out.substr(at, end - at);
        at = end;
      }
      std::size_t next_passed = 0;
      for (std::string_view c : testcases) {
        junit_case jc{name, "    " + std::string(c) + "\n", {}, c.find("<failure ") != std::string_view::npos,
                      c.find("<error ") != std::string_view::npos, std::stod(attribute(c.substr(0, c.find('>')), "time"))};
        if (!jc.failed && !jc.errored && next_passed < passed.size()) jc.passed = passed[next_passed++];
        cases[p].push_back(std::move(jc));
      }
    }
  }
  // A shard that decided nothing (more shards than identities) has no testsuite to say which it is: it takes a
  // number no other file has; one run's report is shard 1 of 1.
  std::vector<bool> numbered(count + 1, false);
  for (std::size_t i : shard_index)
    if (i <= count) numbered[i] = true;
  for (auto& i : shard_index)
    for (std::size_t free = 1; i == 0 && free <= count; ++free)
      if (!numbered[free]) i = free, numbered[free] = true;
  std::vector<junit_case> const all = interleaved(cases, [&](std::size_t p) { return shard_index[p]; }, count, parts);

  std::vector<std::string> suites;
  for (const auto& c : all)
    if (std::find(suites.begin(), suites.end(), c.suite) == suites.end()) suites.push_back(c.suite);
  auto seconds = [](double s) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3f", s);
    return std::string(buffer);
  };
  std::size_t tests = 0, failures = 0, errors = 0;
  double total = 0;
  for (const auto& c : all) ++tests, failures += c.failed, errors += c.errored, total += c.seconds;
  for (const auto& o : others) {
    std::string_view const head(o.data(), o.find('>'));
    tests += std::stoul(attribute(head, "tests"));
    failures += std::stoul(attribute(head, "failures"));
    errors += std::stoul(attribute(head, "errors"));
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"mathc-verify\" tests=\"" << tests
      << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" time=\"" << seconds(total) << "\">\n";
  std::size_t id = 0;
  for (const auto& suite : suites) {
    std::size_t n = 0, f = 0, e = 0;
    double time = 0;
    std::string body, passed;
    for (const auto& c : all) {
      if (c.suite != suite) continue;
      ++n, f += c.failed, e += c.errored, time += c.seconds;
      body += c.xml;
      passed += c.passed;
    }
    out << "  <testsuite name=\"" << suite << "\" package=\"" << suite << "\" id=\"" << id++ << "\" tests=\"" << n
        << "\" failures=\"" << f << "\" errors=\"" << e << "\" time=\"" << seconds(time) << "\" timestamp=\"" << stamp
        << "\" hostname=\"" << host << "\">\n    <properties>\n      <property name=\"seed\" value=\"" << seed
        << "\"/>\n    </properties>\n"
        << body << "    <system-out>" << passed << "</system-out>\n    <system-err></system-err>\n  </testsuite>\n";
  }
  for (const auto& o : others) {
    std::string numbered = o;
    numbered.replace(numbered.find(" id=\"@\""), 7, " id=\"" + std::to_string(id++) + "\"");
    numbered.replace(numbered.find(" timestamp=\"@\""), 14, " timestamp=\"" + stamp + "\"");
    out << "  " << numbered << "\n";
  }
  out << "</testsuites>\n";
  return out.str();
}

int merge_command(const merge_settings& s) {
  std::vector<part> parts;
  for (const auto& f : s.files) parts.push_back({f, lang::read_source(f).text});
  // The kind of the first file; every other must be of the same.
  auto kind_of = [](const part& p) -> std::string {
    if (p.text.rfind("<?xml", 0) == 0) return "junit";
    if (!p.text.empty() && p.text[0] == '{') {
      json const doc = parse_json(p);
      std::string const format = doc.is_object() ? doc.value("format", std::string()) : std::string();
      if (format == json_report_format) return "json";
      if (format == "mathc-verify baseline") return "baseline";
      throw error(p.file + ": a JSON document that is neither a mathc-verify report nor a baseline");
    }
    return "cache";
  };
  std::string const kind = kind_of(parts[0]);
  for (const auto& p : parts)
    if (kind_of(p) != kind) throw error(p.file + " is not a " + kind + " file as " + parts[0].file + " is: merge files of one kind");
  std::string merged;
  try {
    merged = kind == "json"       ? merge_json_reports(parts)
             : kind == "baseline" ? merge_baselines(parts)
             : kind == "junit"    ? merge_junit(parts)
                                  : merge_failure_caches(parts);
  } catch (const error&) {
    throw;
  } catch (const std::exception& e) {
    // A field missing or malformed: a file written by hand, or by a version of mathc-verify before shards.
    throw error("the " + kind + " files are not the shards' reports that mathc-verify run writes (" + e.what() + ")");
  }
  if (s.output.empty()) std::cout << merged << std::flush;
  else lang::replace_file(s.output, merged);
  return exit_ok;
}

}  // namespace

action add_merge_command(CLI::App& app) {
  auto s = std::make_shared<merge_settings>();
  auto* cmd = app.add_subcommand("merge", "Join the reports of a run's shards into the report of one run");
  cmd->add_option("files", s->files,
                  "The shards' files, all of one kind: JSON reports, JUnit reports, baselines or failure caches")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", s->output, "Write the merged file to FILE (atomically), not to standard output")
      ->type_name("FILE");
  cmd->footer(
      "Each shard's file comes from `run --shard I/N` (or a test runner's sharding environment) with the same\n"
      "suites, filters and seed; all N shards must be given. Exit status: 0, or 2 on a file that is not a shard of\n"
      "the others. A CI recipe: docs/scale.md.\n"
      "Examples: mathc-verify merge shard1.json shard2.json > all.json\n"
      "          mathc-verify merge -o all.xml shard*.xml");
  return [s] { return merge_command(*s); };
}

}  // namespace mathc::cli
