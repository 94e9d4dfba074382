// SPDX-License-Identifier: GPL-2.0-or-later
// cli/report.cpp: the text, JSON and JUnit reports, and the choice of format.
#include "cli/report.hpp"

#include "cli/columns.hpp"
#include "cli/evidence_text.hpp"
#include "cli/json_output.hpp"
#include "cli/report_html.hpp"
#include "proofs/judge/evidence_json.hpp"

#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <ostream>

namespace mathc::cli {

using namespace proofs;  // the report shows the engine's values throughout

std::optional<report_format> parse_report_format(std::string_view name) {
  if (name == "text") return report_format::text;
  if (name == "json") return report_format::json;
  if (name == "junit") return report_format::junit;
  if (name == "html") return report_format::html;
  return std::nullopt;
}

std::optional<colour_choice> parse_colour_choice(std::string_view name) {
  if (name == "auto") return colour_choice::automatic;
  if (name == "always") return colour_choice::always;
  if (name == "never") return colour_choice::never;
  return std::nullopt;
}

bool use_colour(colour_choice choice, bool is_terminal, bool no_color_set) {
  if (choice != colour_choice::automatic) return choice == colour_choice::always;
  return is_terminal && !no_color_set;
}

namespace {
colour_choice process_colour = colour_choice::automatic;
}  // namespace

void set_colour_choice(colour_choice choice) { process_colour = choice; }

bool stdout_wants_colour() {
  return use_colour(process_colour, ::isatty(STDOUT_FILENO) == 1, std::getenv("NO_COLOR") != nullptr);
}

std::string shell_quote(std::string_view word) {
  bool const plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("._-/=:,+@%").find(c) != std::string_view::npos;
  });
  if (plain) return std::string(word);
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string default_replay_command(const result& r) {
  if (!r.counter || r.counter->replay.empty()) return {};
  return "mathc-verify run --filter " + shell_quote(qualified_name(r)) + " --replay " + shell_quote(r.counter->replay);
}

std::string started_utc(const report& r, const char* format) {
  std::time_t const t = std::chrono::system_clock::to_time_t(r.started.value_or(std::chrono::system_clock::now()));
  std::tm utc{};
  ::gmtime_r(&t, &utc);
  char buffer[64];
  return std::strftime(buffer, sizeof buffer, format, &utc) ? buffer : "";
}

std::string xml_escape(std::string_view raw, bool attribute) {
  // lang::printable leaves no character XML 1.0 forbids but newline and tab: no control, no U+FFFE, no
  // malformed UTF-8.
  std::string const text = lang::printable(raw);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\t': out += attribute ? "&#9;" : "\t"; break;
      case '\n': out += attribute ? "&#10;" : "\n"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

// ---------------------------------------------------------------------------------------------------------------
// Text

namespace ansi {
constexpr const char* green = "\033[32m";
constexpr const char* yellow = "\033[33m";
constexpr const char* red = "\033[31m";
constexpr const char* bold_red = "\033[1;31m";
constexpr const char* reset = "\033[0m";
}  // namespace ansi

std::string paint(const std::string& text, const char* code, bool colour) {
  return colour ? code + text + ansi::reset : text;
}

/// The source line and caret of a rendered diagnostic, without its first line (the evidence says the place and
/// the message).
std::string source_excerpt(const lang::diagnostic& d) {
  std::string const all = lang::render(d);
  std::size_t const first = all.find('\n');
  return first == std::string::npos ? std::string() : all.substr(first + 1);
}

/// Each line of `text` after `prefix`.
std::string indented(const std::string& text, const std::string& prefix) {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t const end = text.find('\n', at);
    std::size_t const stop = end == std::string::npos ? text.size() : end;
    out += prefix + text.substr(at, stop - at) + "\n";
    at = stop + 1;
  }
  return out;
}

const char* verdict_colour(const result& r) {
  if (!r.ok()) return ansi::red;
  return r.got == verdict::numeric ? ansi::yellow : ansi::green;
}

std::string replay_of(const report& rep, const result& r) {
  if (!r.counter || r.counter->replay.empty()) return {};
  return rep.replay_command ? rep.replay_command(r) : default_replay_command(r);
}

void write_baseline_text(std::ostream& out, const baseline_comparison& b, bool colour) {
  std::size_t const regressions = b.regressions();
  out << "baseline " << b.file << ": " << b.changes.size() << " changed, " << regressions << " regressed\n";
  for (const auto& c : b.changes) {
    out << "  " << c.describe();
    if (c.regression) out << "  " << paint("REGRESSION", ansi::bold_red, colour);
    if (c.undecided) out << "  " << paint("UNDECIDED", ansi::yellow, colour);
    out << "\n";
  }
}

// ---------------------------------------------------------------------------------------------------------------
// JSON

using json = nlohmann::ordered_json;

json optional_string(const std::optional<std::string>& s) { return s ? json(*s) : json(nullptr); }

/// `{"file": "s.mcv", "line": 3, "column": 7}`, or null for a diagnostic with no place in a source.
json location_json(const lang::diagnostic& d) {
  if (!d.file) return nullptr;
  lang::location const l = d.where();
  return json{{"file", d.file->name}, {"line", l.line}, {"column", l.column}};
}

json entry_json(const std::optional<baseline_entry>& e) {
  if (!e) return nullptr;
  return json{{"expected", to_string(e->expected)}, {"verdict", to_string(e->got)}, {"ok", e->ok},
              {"condition", optional_string(e->condition)}, {"limit", optional_string(e->limit)}};
}

const char* kind_name(baseline_change::kind k) {
  switch (k) {
    case baseline_change::kind::changed: return "changed";
    case baseline_change::kind::added: return "added";
    case baseline_change::kind::removed: return "removed";
  }
  return "?";
}

json result_json(const report& rep, const result& r) {
  json j;
  // The documented fields, in the documented order.
  j["suite"] = r.suite;
  j["name"] = r.name;
  j["expected"] = to_string(r.expected);
  j["verdict"] = to_string(r.got);
  j["ok"] = r.ok();
  j["trials"] = r.trials.run;
  j["max_error"] = number_or_null(r.trials.max_error);
  j["seconds"] = number_or_null(r.seconds);
  j["counterexample"] = r.counter ? inputs_json(r.counter->inputs) : json(nullptr);
  if (r.residual.empty()) {
    j["residual"] = nullptr;
  } else {
    j["residual"] = r.residual;
  }
  j["condition"] = optional_string(r.condition);
  std::string const message = message_of(r);
  j["message"] = message.empty() ? json(nullptr) : json(message);
  j["limit"] = optional_string(r.limit);
  // Additions.
  j["statement"] = r.statement;
  j["evidence"] = evidence_line(r);
  j["skipped"] = r.trials.skipped;
  j["location"] = r.diagnostic ? location_json(*r.diagnostic) : json(nullptr);
  j["diagnostic"] = r.diagnostic ? json(lang::render(*r.diagnostic)) : json(nullptr);
  j["condition_factors"] = json(nlohmann::json(r.condition_factors));
  // Every result has every key, null where it does not apply, so a reader need not test for one.
  const counterexample* c = r.counter ? &*r.counter : nullptr;
  j["first_found"] = c ? inputs_json(c->first_found) : json(nullptr);
  j["difference"] = c ? json(c->difference) : json(nullptr);
  j["lhs"] = c && !c->sides.lhs.empty() ? json(c->sides.lhs) : json(nullptr);
  j["rhs"] = c && !c->sides.rhs.empty() ? json(c->sides.rhs) : json(nullptr);
  j["exact"] = c ? json(c->exact) : json(nullptr);
  // Points solved onto a condition have values that are not doubles (1/3, sqrt(2)): their exact texts.
  json exact_inputs = json::object();
  if (c)
    for (const auto& v : c->inputs)
      if (!v.exact.empty()) exact_inputs[v.name] = v.exact;
  j["exact_inputs"] = exact_inputs.empty() ? json(nullptr) : exact_inputs;
  std::string const replay = replay_of(rep, r);
  j["replay"] = r.counter && !r.counter->replay.empty() ? json(r.counter->replay) : json(nullptr);
  j["replay_command"] = replay.empty() ? json(nullptr) : json(replay);
  // The evidence as data, every figure a number (proofs/judge/evidence_json.hpp).
  j["record"] = json{{"method", name_of(r.how)},
                     {"trials", json(nlohmann::json(r.trials))},
                     {"exact_points", r.points ? json(nlohmann::json(*r.points)) : json(nullptr)},
                     {"steps", json(nlohmann::json(r.steps))},
                     {"failure", r.failure ? json(nlohmann::json(*r.failure)) : json(nullptr)}};
  j["file"] = r.file.empty() ? json(nullptr) : json(r.file);
  j["line"] = r.line ? json(r.line) : json(nullptr);
  return j;
}

// ---------------------------------------------------------------------------------------------------------------
// JUnit

std::string seconds_attr(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", std::isfinite(s) && s > 0 ? s : 0.0);
  return buffer;
}

/// This machine's name, `localhost` when it has none (the schema wants one).
std::string host_name() {
  char buffer[256] = {};
  if (::gethostname(buffer, sizeof buffer - 1) != 0 || buffer[0] == '\0') return "localhost";
  return buffer;
}

/// The text of a testcase: the evidence, then the first-found inputs and the replay command.
std::string case_text(const report& rep, const result& r) {
  std::string text = evidence_line(r);
  if (r.diagnostic) text += "\n" + source_excerpt(*r.diagnostic);
  if (r.counter && r.got != verdict::refuted) text += "\ncounterexample: " + format_counterexample(*r.counter);
  if (r.counter && !format_sides(*r.counter).empty()) text += "\n" + format_sides(*r.counter);
  if (r.counter && !r.counter->first_found.empty()) {
    std::string const found = format_inputs(r.counter->first_found);
    if (found != format_inputs(r.counter->inputs)) text += "\nfirst found: " + found;
  }
  std::string const replay = replay_of(rep, r);
  if (!replay.empty()) text += "\nreplay: " + replay;
  return text;
}

/// The width the default text report keeps to.
constexpr std::size_t report_width = 100;

/// `line` cut to `width` bytes with "..." at its end, at a character, not inside one (a UTF-8 continuation byte is
/// 10xxxxxx). ANSI colour codes count as columns here, so a coloured line is cut a little early, never late.
std::string cut_to(std::string line, std::size_t width) {
  if (line.size() <= width) return line;
  std::size_t cut = width - 3;
  while (cut > 0 && (static_cast<unsigned char>(line[cut]) & 0xC0) == 0x80) --cut;
  return line.substr(0, cut) + "...";
}

/// The first line of a result's evidence, safe to print (a message may quote a hostile suite).
std::string evidence_first_line(const result& r) {
  std::string detail = lang::printable(evidence_detail(r));
  return detail.substr(0, detail.find('\n'));
}

/// Each identity whose verdict is not the expected one, named again after the report, a line each with its
/// reason cut to fit 100 columns, as pytest's "short test summary info": the one place to look in a long run.
/// Then, under "unproved:", each identity expected to hold that holds only numerically. Not after a report of one
/// identity, which is its own summary.
void write_summary_blocks(std::ostream& out, const std::vector<result>& results, bool colour) {
  if (results.size() < 2) return;
  bool any = false;
  for (const auto& r : results) {
    if (r.ok()) continue;
    if (!any) out << paint("unexpected:", ansi::bold_red, colour) << "\n";
    any = true;
    std::string line = "  " + qualified_name(r) + "  " + to_string(r.got) + " (expected " + to_string(r.expected) + ")";
    std::string const detail = evidence_first_line(r);
    if (!detail.empty()) line += ": " + detail;
    out << cut_to(line, report_width) << "\n";
  }
  any = false;
  for (const auto& r : results) {
    if (!r.ok() || r.got != verdict::numeric) continue;
    if (!any) out << paint("unproved:", ansi::yellow, colour) << "\n";
    any = true;
    out << cut_to("  " + qualified_name(r) + ": " + evidence_first_line(r), report_width) << "\n";
  }
}

/// `text` broken at spaces into lines of at most `width` bytes after `prefix` (a word longer than that stands
/// alone on its line).
std::string wrapped(const std::string& text, const std::string& prefix, std::size_t width) {
  std::string out, line;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t const end = std::min(text.find(' ', at), text.size());
    std::string const word = text.substr(at, end - at);
    if (!line.empty() && prefix.size() + line.size() + 1 + word.size() > width) {
      out += prefix + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    at = end + 1;
  }
  if (!line.empty()) out += prefix + line + "\n";
  return out;
}

/// The indented lines under a result: its whole evidence when its line had to be cut, the source excerpt,
/// counterexample, sides, first-found inputs, replay command. The replay command is never cut: it is there to be
/// copied whole.
void write_details(std::ostream& out, const report& rep, const result& r, std::size_t width, bool line_cut) {
  auto line = [&](const std::string& text) { out << cut_to("    " + text, width) << "\n"; };
  if (line_cut) out << wrapped(lang::printable(evidence_detail(r)), "    ", width);
  if (r.diagnostic) out << indented(source_excerpt(*r.diagnostic), "    ");
  // A conditional's evidence is its condition; its counterexample, where the condition fails, goes below.
  if (r.counter && r.got != verdict::refuted) line("counterexample: " + format_counterexample(*r.counter));
  if (r.counter && !format_sides(*r.counter).empty()) {
    std::string const sides = format_sides(*r.counter);
    for (std::size_t at = 0; at <= sides.size();) {
      std::size_t const end = std::min(sides.find('\n', at), sides.size());
      line(sides.substr(at, end - at));
      at = end + 1;
    }
  }
  if (r.counter && !r.counter->first_found.empty()) {
    std::string const found = format_inputs(r.counter->first_found);
    if (found != format_inputs(r.counter->inputs)) line("first found: " + found);
  }
  std::string const replay = replay_of(rep, r);
  if (!replay.empty()) out << "    replay: " << replay << "\n";
}

}  // namespace

void write_text(std::ostream& out, const report& rep, bool colour) {
  using verbosity = report::verbosity;
  // A report of one identity (prove, or a run that selects one) is that identity's own page: all of it, whole.
  bool const verbose = rep.detail == verbosity::verbose || rep.results.size() == 1;
  std::size_t const width = verbose ? std::string::npos : report_width;
  std::size_t name_width = 0, verdict_width = 0;
  for (const auto& r : rep.results) {
    if (rep.detail == verbosity::quiet && r.ok()) continue;
    name_width = std::max(name_width, qualified_name(r).size());
    verdict_width = std::max(verdict_width, std::string(to_string(r.got)).size());
  }
  for (const auto& r : rep.results) {
    if (rep.detail == verbosity::quiet && r.ok()) continue;
    // The line is cut before it is painted, so that no colour code is cut in two; the mark of an unexpected
    // verdict is kept whole at its end.
    std::string const head = pad(qualified_name(r), name_width) + "  ";
    std::string const name = to_string(r.got);
    std::string const mark = r.ok() ? "" : std::string("UNEXPECTED (expected ") + to_string(r.expected) + ")";
    std::string rest = std::string(verdict_width - name.size(), ' ');
    std::string const detail = lang::printable(evidence_detail(r));
    if (!detail.empty()) rest += "  " + detail;
    while (!rest.empty() && rest.back() == ' ') rest.pop_back();
    std::size_t const fixed = head.size() + name.size() + (mark.empty() ? 0 : mark.size() + 2);
    bool const cut = width != std::string::npos && fixed + rest.size() > width;
    if (cut) rest = cut_to(rest, width > fixed + 3 ? width - fixed : 3);
    std::string line = head + paint(name, verdict_colour(r), colour) + rest;
    if (!mark.empty()) line += "  " + paint(mark, ansi::bold_red, colour);
    out << line << "\n";
    if (verbose || !r.ok()) write_details(out, rep, r, width, cut);
  }
  if (rep.baseline) write_baseline_text(out, *rep.baseline, colour);
  write_summary_blocks(out, rep.results, colour);

  summary const s = summarize(rep.results);
  std::string line = std::to_string(s.total) + " identities: ";
  line += paint(std::to_string(s.ok) + " ok", ansi::green, colour && s.ok) + ", ";
  line += paint(std::to_string(s.unexpected) + " unexpected", ansi::red, colour && s.unexpected) + ", ";
  line += paint(std::to_string(s.errors) + " errors", ansi::red, colour && s.errors);
  if (s.unproved) line += " (" + paint(std::to_string(s.unproved) + " unproved", ansi::yellow, colour) + ")";
  if (!rep.file_errors.empty()) {
    line += "; " + paint(std::to_string(rep.file_errors.size()) + " suite file" +
                             (rep.file_errors.size() == 1 ? "" : "s") + " not run:",
                         ansi::red, colour);
    for (const auto& f : rep.file_errors) line += " " + f.file;
  }
  line += "; seed " + std::to_string(rep.seed);
  out << line << "\n";
}

void write_json(std::ostream& out, const report& rep) {
  json doc;
  doc["format"] = json_report_format;
  doc["version"] = json_report_version;
  json results = json::array();
  for (const auto& r : rep.results) results.push_back(result_json(rep, r));
  doc["results"] = std::move(results);
  summary const s = summarize(rep.results);
  doc["summary"] = json{{"total", s.total}, {"ok", s.ok}, {"unexpected", s.unexpected}, {"errors", s.errors},
                        {"unproved", s.unproved}};
  doc["seed"] = rep.seed;
  doc["shard"] = json{{"index", rep.shard_index}, {"count", rep.shard_count}};
  json files = json::array();
  for (const auto& f : rep.file_errors)
    files.push_back(json{{"file", f.file}, {"message", f.diagnostic.message}, {"location", location_json(f.diagnostic)},
                         {"diagnostic", lang::render(f.diagnostic)}});
  doc["file_errors"] = std::move(files);
  doc["baseline"] = nullptr;
  if (rep.baseline) {
    json changes = json::array();
    for (const auto& c : rep.baseline->changes)
      changes.push_back(json{{"identity", c.identity}, {"change", kind_name(c.what)}, {"before", entry_json(c.before)},
                             {"after", entry_json(c.after)}, {"regression", c.regression},
                             {"undecided", c.undecided}});
    doc["baseline"] =
        json{{"file", rep.baseline->file}, {"changes", std::move(changes)}, {"regressions", rep.baseline->regressions()}};
  }
  write_json_document(out, doc, "results");
}

void write_junit(std::ostream& out, const report& rep) {
  // Suites in the order they first appear, each with its results in run order.
  std::vector<std::string> suites;
  for (const auto& r : rep.results)
    if (std::find(suites.begin(), suites.end(), r.suite) == suites.end()) suites.push_back(r.suite);

  summary const all = summarize(rep.results);
  std::size_t const regressions = rep.baseline ? rep.baseline->regressions() : 0;
  std::size_t const baseline_cases = rep.baseline ? rep.baseline->changes.size() : 0;
  double total_seconds = 0;
  for (const auto& r : rep.results) total_seconds += std::isfinite(r.seconds) ? r.seconds : 0;

  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites name=\"mathc-verify\" tests=\"" << all.total + rep.file_errors.size() + baseline_cases
      << "\" failures=\"" << all.unexpected + regressions << "\" errors=\"" << all.errors + rep.file_errors.size()
      << "\" time=\"" << seconds_attr(total_seconds) << "\">\n";
  // The Ant schema requires on each testsuite an id, a package, the timestamp, the host, the properties, and the
  // suite's standard output and error after its testcases (a testcase holds only its failure or error).
  std::string const stamp = started_utc(rep, "%Y-%m-%dT%H:%M:%S");  // the Ant schema's form has no zone
  std::string const host = xml_escape(host_name(), true);
  std::size_t id = 0;
  auto open_suite = [&](const std::string& name, std::size_t tests, std::size_t failures, std::size_t errors,
                        double seconds) {
    out << "  <testsuite name=\"" << xml_escape(name, true) << "\" package=\"" << xml_escape(name, true) << "\" id=\""
        << id++ << "\" tests=\"" << tests << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" time=\""
        << seconds_attr(seconds) << "\" timestamp=\"" << stamp << "\" hostname=\"" << host << "\">\n"
        << "    <properties>\n      <property name=\"seed\" value=\"" << rep.seed << "\"/>\n";
    if (rep.shard_count > 1)
      out << "      <property name=\"shard\" value=\"" << rep.shard_index << "/" << rep.shard_count << "\"/>\n";
    out << "    </properties>\n";
  };
  auto close_suite = [&](const std::string& system_out) {
    out << "    <system-out>" << xml_escape(system_out) << "</system-out>\n    <system-err></system-err>\n"
        << "  </testsuite>\n";
  };
  auto open_case = [&](const std::string& classname, const std::string& name, double seconds, const std::string& file,
                       std::size_t line) {
    out << "    <testcase classname=\"" << xml_escape(classname, true) << "\" name=\"" << xml_escape(name, true)
        << "\" time=\"" << seconds_attr(seconds) << "\"";
    if (!file.empty()) out << " file=\"" << xml_escape(file, true) << "\"";
    if (!file.empty() && line > 0) out << " line=\"" << line << "\"";
    out << ">\n";
  };

  for (const auto& suite : suites) {
    summary s;
    double seconds = 0;
    std::vector<const result*> cases;
    for (const auto& r : rep.results) {
      if (r.suite != suite) continue;
      cases.push_back(&r);
      seconds += std::isfinite(r.seconds) ? r.seconds : 0;
    }
    for (const auto* r : cases) {
      ++s.total;
      if (r->ok()) ++s.ok;
      else if (r->got == verdict::error) ++s.errors;
      else ++s.unexpected;
    }
    open_suite(suite, s.total, s.unexpected, s.errors, seconds);
    std::string passed;  // the evidence of each expected verdict, the suite's standard output
    for (const auto* r : cases) {
      open_case(r->suite, r->name, r->seconds, r->file, r->line);
      std::string const text = case_text(rep, *r);
      if (r->got == verdict::error) {
        std::string message = message_of(*r);
        if (message.empty()) message = "error";
        out << "      <error message=\"" << xml_escape(message, true) << "\" type=\"error\">" << xml_escape(text)
            << "</error>\n";
      } else if (!r->ok()) {
        std::string const message = std::string("expected ") + to_string(r->expected) + ", got " + to_string(r->got);
        out << "      <failure message=\"" << xml_escape(message, true) << "\" type=\"" << to_string(r->got) << "\">"
            << xml_escape(text) << "</failure>\n";
      } else {
        std::string const lines = indented(text, "  ");  // a line after the first indented under the name
        passed += qualified_name(*r) + ": " + (lines.size() > 2 ? lines.substr(2) : "\n");
      }
      out << "    </testcase>\n";
    }
    close_suite(passed);
  }

  // A suite file that did not parse is an error, so CI shows it rather than a shorter green list.
  for (const auto& f : rep.file_errors) {
    open_suite(f.file, 1, 0, 1, 0);
    open_case(f.file, "parse", 0, f.file, f.diagnostic.file ? f.diagnostic.where().line : 0);
    out << "      <error message=\"" << xml_escape(f.diagnostic.message, true) << "\" type=\"parse\">"
        << xml_escape(lang::render(f.diagnostic)) << "</error>\n"
        << "    </testcase>\n";
    close_suite("");
  }

  if (rep.baseline) {
    open_suite("baseline", baseline_cases, regressions, 0, 0);
    std::string changes;
    for (const auto& c : rep.baseline->changes) {
      open_case("baseline", c.identity, 0, "", 0);
      if (c.regression)
        out << "      <failure message=\"regressed from " << xml_escape(rep.baseline->file, true)
            << "\" type=\"regression\">" << xml_escape(c.describe()) << "</failure>\n";
      out << "    </testcase>\n";
      changes += c.describe() + "\n";
    }
    close_suite(changes);
  }
  out << "</testsuites>\n";
}

bool same_file(int a, int b) {
  struct ::stat sa{}, sb{};
  if (::fstat(a, &sa) != 0 || ::fstat(b, &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

progress_style progress_style_for_terminals() {
  if (const char* chosen = std::getenv("MATHC_PROGRESS")) {
    std::string_view const c = chosen;
    if (c == "none") return progress_style::none;
    if (c == "line") return progress_style::line;
    if (c == "stream") return progress_style::stream;
  }
  // With 2>&1 the report already names every identity: a stream of them before it would say each twice.
  if (same_file(STDOUT_FILENO, STDERR_FILENO) && ::isatty(STDERR_FILENO) != 1) return progress_style::none;
  if (::isatty(STDOUT_FILENO) != 1) return progress_style::stream;
  return ::isatty(STDERR_FILENO) == 1 ? progress_style::line : progress_style::none;
}

progress_meter::progress_meter(std::ostream& out, progress_style style, double delay)
    : out_(out), style_(style), delay_(delay), start_(std::chrono::steady_clock::now()) {}

void progress_meter::update(std::size_t done, std::size_t total, const result& r) {
  std::string const counted = "[" + std::to_string(done) + "/" + std::to_string(total) + "] " + qualified_name(r);
  if (style_ == progress_style::stream) {
    out_ << counted << "  " << to_string(r.got) << (r.ok() ? "" : "  UNEXPECTED") << "\n" << std::flush;
    return;
  }
  if (style_ != progress_style::line) return;
  std::chrono::duration<double> const elapsed = std::chrono::steady_clock::now() - start_;
  if (elapsed.count() < delay_) return;
  // \r and "erase to the end of the line" keep it to one line however long the previous name was.
  out_ << "\r\033[K" << counted << std::flush;
  shown_ = true;
}

void progress_meter::finish() {
  if (shown_) out_ << "\r\033[K" << std::flush;
  shown_ = false;
}

void write_report(std::ostream& out, const report& r, report_format format, bool colour) {
  switch (format) {
    case report_format::text: write_text(out, r, colour); break;
    case report_format::json: write_json(out, r); break;
    case report_format::junit: write_junit(out, r); break;
    case report_format::html: write_html(out, r); break;
  }
}

}  // namespace mathc::cli
