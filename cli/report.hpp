// SPDX-License-Identifier: GPL-2.0-or-later
// cli/report.hpp: a run's results written for people (text, coloured on a terminal; HTML, cli/report_html.hpp),
// for scripts (JSON, as docs/reports.md describes it) and for CI systems (JUnit XML).
#pragma once

#include "core/lang/diagnostic.hpp"
#include "proofs/compare/baseline.hpp"
#include "proofs/identity/select.hpp"
#include "proofs/judge/verdict.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mathc::cli {

using proofs::baseline_comparison;
using proofs::file_error;
using proofs::result;

/// A result's identity at one point, numerically (the HTML report's plots).
struct residual_sample {
  bool defined = false;
  bool holds = false;      ///< within the numeric trials' tolerance
  double difference = 0;  ///< |LHS - RHS|
};

/// Each input's value, in declaration order, as a counterexample has them.
using input_point = std::vector<proofs::input_value>;

/// Everything a report shows.
struct report {
  std::vector<result> results;
  std::uint64_t seed = 0;  ///< printed in every format, so the run can be reproduced
  /// Which part of the selection `run --shard I/N` decided: JSON's `shard`, JUnit's `shard` property (when N > 1),
  /// so that `mathc-verify merge` puts the parts back in the order of one run.
  std::size_t shard_index = 1, shard_count = 1;
  std::vector<file_error> file_errors;
  std::optional<baseline_comparison> baseline;  ///< set with `--baseline`
  /// The command that replays a counterexample, given its result; default_replay_command when empty.
  std::function<std::string(const result&)> replay_command;
  /// How much the text report says (`-q`, default, `-v`); the machine formats always say everything.
  enum class verbosity { quiet, normal, verbose } detail = verbosity::normal;
  /// When the run began (JUnit's `timestamp`, the HTML report's date); the time of writing when unset.
  std::optional<std::chrono::system_clock::time_point> started;
  /// A result's identity evaluated numerically at each point; the HTML report plots no residual when unset.
  std::function<std::vector<residual_sample>(const result&, const std::vector<input_point>&)> residuals;
};

enum class report_format { text, json, junit, html };

/// "text", "json", "junit" or "html"; nullopt for anything else.
std::optional<report_format> parse_report_format(std::string_view name);

/// `--color`: `auto`, `always` or `never`.
enum class colour_choice { automatic, always, never };

/// "auto", "always" or "never"; nullopt for anything else.
std::optional<colour_choice> parse_colour_choice(std::string_view name);

/// Whether to colour: as `always` and `never` say; with `automatic`, only on a terminal, and never when the
/// NO_COLOR environment variable is set, whatever its value (https://no-color.org). Takes the facts as
/// parameters so tests can check each case.
bool use_colour(colour_choice choice, bool is_terminal, bool no_color_set);

/// The `--color` of this process; automatic until set.
void set_colour_choice(colour_choice choice);

/// use_colour() for standard output in this process: its --color, isatty(1), getenv("NO_COLOR").
bool stdout_wants_colour();

/// One line per identity, `suite.name  verdict  evidence`, the unexpected ones marked `UNEXPECTED (expected
/// holds)`, then the baseline changes, the unexpected and unproved identities named again, and the summary line
/// `N identities: N ok, N unexpected, N errors`, with the seed. The details of a result (source excerpt,
/// counterexample, sides, first-found inputs, replay command) follow its line on indented lines.
///  - `normal`: each line cut to 100 columns, details only for an unexpected result; a report of one result is
///    written as `verbose`;
///  - `verbose`: whole lines, and the details of every result;
///  - `quiet`: only the unexpected results, with their details, and the closing blocks.
/// ANSI colour (green ok, yellow unproved, red unexpected) when `colour`.
void write_text(std::ostream& out, const report& r, bool colour);

/// The JSON report's `format` and `version` (docs/report.schema.json): the version goes up when a field changes
/// its meaning or goes away, not when one is added.
inline constexpr const char* json_report_format = "mathc-verify report";
inline constexpr int json_report_version = 1;

/// The JSON report: `{"format", "version", "results": [...], "summary", "seed", "file_errors", "baseline"}`, each
/// result with every field docs/reports.md lists, in its order, null where it does not apply.
void write_json(std::ostream& out, const report& r);

/// JUnit XML: `<testsuites>`, a `<testsuite>` per suite and a `<testcase>` per identity; an unexpected verdict is
/// a `<failure>`, the `error` verdict an `<error>`, each with the evidence as its text. Valid against the strict
/// Ant schema (tests/cli/junit-ant.xsd) with the `file` and `line` of each testcase that GitLab and Jenkins read.
void write_junit(std::ostream& out, const report& r);

void write_report(std::ostream& out, const report& r, report_format format, bool colour);

/// How a run shows its progress on standard error while it decides.
enum class progress_style {
  none,
  line,    ///< one terminal line, `[12/40] cb.transform`, rewritten as results come in
  stream,  ///< a line per result in the order decided, `[12/40] cb.transform  proved`: for a log
};

/// Whether file descriptors `a` and `b` are open on the same file (as with `2>&1`).
bool same_file(int a, int b);

/// `line` when standard error is a terminal and standard output too; `stream` when standard output is not a
/// terminal (the report comes at the end, in a stable order; the stream shows the run as it goes), but none when
/// both go to the same file, where the report alone names each identity once; else none.
/// $MATHC_PROGRESS set to none, line or stream chooses instead.
progress_style progress_style_for_terminals();

/// A run's progress in `style`; the line is shown only once the run has taken more than `delay` seconds.
class progress_meter {
 public:
  progress_meter(std::ostream& out, progress_style style, double delay = 1.0);
  /// A runner's progress callback: `r` is the `done`-th of `total` decided.
  void update(std::size_t done, std::size_t total, const result& r);
  /// Clears the line, if one was shown.
  void finish();

 private:
  std::ostream& out_;
  progress_style style_;
  double delay_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
};

/// When the run began (now, when `started` is unset), in UTC, as strftime's `format` writes it.
std::string started_utc(const report& r, const char* format);

/// `mathc-verify run --filter 'cb.associative' --replay TOKEN`.
std::string default_replay_command(const result& r);

/// Quotes a word for a POSIX shell when it needs it: `'cb.x'`, `'it'\''s'`.
std::string shell_quote(std::string_view word);

/// `&`, `<`, `>`, `"` and `'` as XML entities; in attributes also tab, newline and carriage return as character
/// references. Control characters XML 1.0 does not allow become `?`.
std::string xml_escape(std::string_view text, bool attribute = false);

}  // namespace mathc::cli
