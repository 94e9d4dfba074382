// SPDX-License-Identifier: GPL-2.0-or-later
// cli/cmd_run.cpp: `mathc-verify run [SUITE.mcv ...]`: decides every identity of the suites and reports; and the
// engine options, `--load` and suite loading that `run` and `diff` share (cli/run_options.hpp).
#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "cli/run_options.hpp"
#include "cli/suggest.hpp"

#include "cli/last_failed.hpp"
#include "core/lang/files.hpp"
#include "proofs/compare/baseline.hpp"
#include "cli/report.hpp"
#include "cli/report_html.hpp"
#include "proofs/run/runner.hpp"
#include "proofs/identity/select.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <thread>

namespace mathc::cli {
namespace {

struct run_settings : engine_settings {
  bool exit_first = false;
  std::optional<std::size_t> durations;  ///< `--durations N`; 0 lists every identity
  std::string keywords;                  ///< `-k EXPR`
  std::string variant;
  std::string shard;  ///< `--shard I/N`; empty: the test runner's environment, else all
  std::string format = "text";
  std::string baseline, write_baseline;
  bool last_failed = false;
  std::string replay;
  std::string impl;  ///< `--impl`: the suites under a user's implementation (cli/cmd_conform.cpp)
  bool strict = false;
  bool quiet = false, verbose = false;  ///< `-q`, `-v`
};

/// The `n` slowest of `results` (all of them for 0), slowest first, as pytest's --durations lists them.
void write_durations(std::ostream& out, const std::vector<proofs::result>& results, std::size_t n) {
  std::vector<const proofs::result*> slowest;
  for (const auto& r : results) slowest.push_back(&r);
  std::stable_sort(slowest.begin(), slowest.end(), [](const auto* a, const auto* b) { return a->seconds > b->seconds; });
  if (n > 0) slowest.resize(std::min(n, slowest.size()));
  out << "slowest " << slowest.size() << ":\n";
  for (const auto* r : slowest) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%8.3f s  ", r->seconds);
    out << seconds << proofs::qualified_name(*r) << "  " << proofs::to_string(r->got) << "\n";
  }
}

int run_command(const run_settings& s) {
  std::ostream& out = std::cout;
  std::ostream& err = std::cerr;
  proofs::run_options options = decision_options(s);
  if (!s.impl.empty()) return run_under_implementation(s.impl, s.files, s.trials, options.seed, out);
  if (!s.replay.empty()) options.replay = s.replay;
  options.exit_first = s.exit_first;
  options.strict = s.strict;
  // --shard, else the part a GoogleTest or Bazel runner asks for; Bazel is told that sharding is understood.
  proofs::shard part;
  if (!s.shard.empty()) {
    part = proofs::parse_shard(s.shard);
  } else if (auto asked = proofs::shard_from_environment([](const char* name) { return std::getenv(name); })) {
    part = *asked;
    if (const char* status = std::getenv("TEST_SHARD_STATUS_FILE"); status && *status) lang::replace_file(status, "");
  }
  auto const format = *cli::parse_report_format(s.format);  // CLI11 checked it

  std::shared_ptr<const lang::definitions> variant;
  if (!s.variant.empty()) variant = lang::load_definitions(s.variant, lang::definitions_kind::variant);
  proofs::loaded_suites const loaded = load_engine_suites(s, engine_definitions(s, variant));
  for (const auto& e : loaded.errors) err << proofs::render(e);

  std::vector<const proofs::identity*> const all = proofs::identities_of(loaded.suites);
  std::vector<std::string> names;
  for (const auto* id : all) names.push_back(proofs::qualified_name(*id));
  std::optional<proofs::keyword_expression> keywords;
  if (!s.keywords.empty()) keywords.emplace(s.keywords);
  const proofs::keyword_expression* by_keywords = keywords ? &*keywords : nullptr;
  // A selection of nothing (exit 5, as pytest's "no tests ran") is most often a typo, unless the suites it meant
  // did not parse (reported above): a filter that matches no name gets the nearest names.
  if (loaded.errors.empty() && proofs::select(names, s.filters, {}, by_keywords).empty()) {
    if (!s.filters.empty() && proofs::select(names, s.filters).empty()) err << no_match_message("run", s.filters, names);
    else if (by_keywords) err << "mathc-verify run: -k '" << s.keywords << "' selects no identity\n";
    else err << "mathc-verify run: the suites hold no identity\n";
    return exit_nothing_selected;
  }
  std::vector<const proofs::identity*> chosen;
  for (std::size_t k : proofs::select(names, s.filters, part, by_keywords)) chosen.push_back(all[k]);
  std::string const cache = last_failed_path(!s.baseline.empty() ? s.baseline : s.write_baseline);
  std::set<std::string> const failed_before = read_last_failed(cache);
  if (s.last_failed) {
    std::vector<const proofs::identity*> failed;
    for (const auto* id : chosen)
      if (failed_before.count(proofs::qualified_name(*id))) failed.push_back(id);
    if (failed.empty())
      err << "mathc-verify run: no identity failed last time (" << cache << "): deciding all " << chosen.size() << "\n";
    else
      chosen = std::move(failed);
  }
  if (options.replay && chosen.size() != 1) {
    err << "mathc-verify run: error: --replay checks one identity, and " << chosen.size()
        << " are selected: add --filter SUITE.NAME\n";
    return exit_bad_input;
  }

  // Read the baseline before the run, so a missing one fails at once rather than after it; likewise refuse to
  // replace anything but a regular file.
  if (!s.write_baseline.empty()) try {
      lang::check_replaceable(s.write_baseline);
    } catch (const error& e) {
      if (e.kind() != error_kind::file) throw;
      err << "mathc-verify run: error: cannot write baseline " << s.write_baseline << ": " << e.what() << "\n";
      return exit_bad_input;
    }
  std::optional<proofs::baseline> before;
  if (!s.baseline.empty()) before = proofs::read_baseline(s.baseline);

  cli::progress_meter meter(err, cli::progress_style_for_terminals());
  cli::report rep;
  rep.seed = options.seed;
  rep.shard_index = part.index;
  rep.shard_count = part.count;
  if (s.quiet) rep.detail = cli::report::verbosity::quiet;
  if (s.verbose) rep.detail = cli::report::verbosity::verbose;
  rep.started = std::chrono::system_clock::now();
  int stopped_by = 0;
  try {
    rep.results = proofs::run(
        chosen, options, [&](std::size_t done, std::size_t total, const proofs::result& r) { meter.update(done, total, r); });
  } catch (const proofs::interrupted& e) {
    stopped_by = e.signal();
    rep.results = e.decided();
  }
  meter.finish();
  rep.file_errors = loaded.errors;
  bool const cut_short = rep.results.size() < chosen.size();  // -x stopped at an unexpected verdict
  if (before && !stopped_by) {
    bool const whole = s.filters.empty() && !by_keywords && part.count == 1 && !cut_short;
    rep.baseline = proofs::baseline_comparison{s.baseline, proofs::compare(*before, rep.results, whole)};
  }
  // The replay line names the file when the suites were named, so it runs from anywhere.
  std::map<std::string, std::string> file_of;
  for (std::size_t k = 0; k < loaded.suites.size(); ++k) file_of[loaded.suites[k].name] = loaded.paths[k];
  bool const named = !s.files.empty();
  rep.replay_command = [&](const proofs::result& r) {
    std::string command = "mathc-verify run";
    if (named) command += " " + cli::shell_quote(file_of[r.suite]);
    command += " --filter " + cli::shell_quote(proofs::qualified_name(r));
    return command + " --replay " + cli::shell_quote(r.counter->replay);
  };
  std::map<std::string, const proofs::identity*> identity_of;
  for (const auto* id : chosen) identity_of[proofs::qualified_name(*id)] = id;
  rep.residuals = [&](const proofs::result& r, const std::vector<cli::input_point>& points) {
    return cli::residuals_at(*identity_of.at(proofs::qualified_name(r)), points);
  };
  cli::write_report(out, rep, format, format == cli::report_format::text && cli::stdout_wants_colour());
  if (s.durations && format == cli::report_format::text) write_durations(out, rep.results, *s.durations);
  out << std::flush;
  if (cut_short && !stopped_by)
    err << "mathc-verify run: stopped at the first unexpected verdict (-x): " << rep.results.size() << " of "
        << chosen.size() << " identities decided\n";
  if (!stopped_by && !options.replay) try {
      write_last_failed(cache, failed_before, rep.results);
    } catch (const error& e) {
      if (e.kind() != error_kind::file) throw;
      err << "mathc-verify run: warning: cannot write the failure cache " << cache << ": " << e.what() << "\n";
    }
  if (stopped_by) {
    // What was decided is reported; a partial run writes no baseline.
    err << "mathc-verify run: interrupted by SIG" << ::sigabbrev_np(stopped_by) << ": " << rep.results.size() << " of "
        << chosen.size() << " identities decided, the report above is partial\n";
    return signal_status(stopped_by);
  }

  if (!s.write_baseline.empty() && cut_short) {
    err << "mathc-verify run: not writing baseline " << s.write_baseline << ": the run stopped early (-x)\n";
  } else if (!s.write_baseline.empty()) {
    if (!loaded.errors.empty()) {
      err << "mathc-verify run: error: not writing baseline " << s.write_baseline << ": " << loaded.errors.size()
          << " suite file" << (loaded.errors.size() == 1 ? "" : "s") << " did not parse\n";
      return exit_bad_input;
    }
    proofs::write_baseline(s.write_baseline, rep.results, rep.seed, part.index, part.count);
  }

  if (!loaded.errors.empty()) return exit_bad_input;
  bool const all_ok = proofs::summarize(rep.results).ok == rep.results.size();
  bool const regressed = rep.baseline && rep.baseline->regressions() > 0;
  return all_ok && !regressed ? exit_ok : exit_unexpected_verdict;
}

}  // namespace

void add_engine_options(CLI::App& cmd, engine_settings& s) {
  cmd.add_option("suites", s.files,
                 "Suite files (.mcv) or folders of them; every proofs/suites/*.mcv when none is named")
      ->check(CLI::ExistingPath);
  add_decision_options(cmd, s, "all the work on one identity: trials, exact checks, proof");
  cmd.add_option("--filter", s.filters, "Decide only the identities whose suite.name matches GLOB (repeatable)")
      ->type_name("GLOB")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  add_load_option(cmd, s.loads);
}

void add_decision_options(CLI::App& cmd, decision_settings& s, const std::string& scope, bool jobs) {
  cmd.add_option("--trials", s.trials, "Random numeric trials per identity")
      ->check(count_check(max_trials))
      ->capture_default_str();
  cmd.add_option("--seed", s.seed, "Seed of the random inputs, printed in every report; 'random' takes one from the clock")
      ->capture_default_str();
  cmd.add_option("--max-terms", s.max_terms,
                 "Expand a rational residual of up to about N terms; a larger one is decided at exact random points")
      ->type_name("N")
      ->check(positive_check())
      ->capture_default_str();
  if (jobs)
    cmd.add_option("--jobs,-j", s.jobs, "Identities decided at once (0: one per core); results do not depend on it")
        ->check(count_check(max_jobs))
        ->capture_default_str();
  add_limit_options(cmd, s.bounds, scope);
}

void add_load_option(CLI::App& cmd, std::vector<std::string>& loads) {
  cmd.add_option("--load", loads, "Bring in the function definitions of FILE (repeatable)")
      ->type_name("FILE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(CLI::ExistingFile);
}

void add_variant_option(CLI::App& cmd, std::string& variant) {
  cmd.add_option("--variant", variant, "Decide with the rebindings of a variant file in force")
      ->type_name("FILE")
      ->check(CLI::ExistingFile);
}

proofs::run_options decision_options(const decision_settings& s) {
  proofs::run_options options;
  options.trials = s.trials;
  options.seed = proofs::parse_seed(s.seed);
  options.timeout = s.bounds.timeout;
  options.max_memory = s.bounds.limits().max_memory;
  options.max_terms = s.max_terms;
  options.jobs = s.jobs > 0 ? s.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return options;
}

std::vector<std::string> proofs_dirs() {
  if (char const* chosen = std::getenv("MATHC_PROOFS"); chosen && *chosen) return {chosen};
  std::vector<std::string> dirs{"proofs/suites"};
  std::error_code ec;
  std::filesystem::path const self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((self.parent_path().parent_path() / "share" / "mathc-verify" / "proofs").string());
  return dirs;
}

std::shared_ptr<const lang::definitions> engine_definitions(const engine_settings& s,
                                                            const std::shared_ptr<const lang::definitions>& variant) {
  return loaded_definitions(s.loads, variant);
}

std::shared_ptr<const lang::definitions> loaded_definitions(const std::vector<std::string>& loads,
                                                            const std::shared_ptr<const lang::definitions>& variant) {
  std::shared_ptr<const lang::definitions> out;
  for (const auto& path : loads)
    out = lang::merge(out, lang::load_definitions(path, lang::definitions_kind::functions));
  return lang::merge(out, variant);
}

proofs::loaded_suites load_engine_suites(const engine_settings& s,
                                         const std::shared_ptr<const lang::definitions>& extra) {
  return proofs::load_suites(proofs::suite_files(s.files, proofs_dirs()), extra);
}

action add_run_command(CLI::App& app) {
  auto s = std::make_shared<run_settings>();
  auto* cmd = app.add_subcommand("run", "Decide every identity of the suites and report the verdicts");
  add_engine_options(*cmd, *s);
  add_variant_option(*cmd, s->variant);
  cmd->add_option("-k", s->keywords,
                  "Decide only the identities whose suite.name holds these words (substrings, any case), joined by "
                  "and, or, not and parentheses: -k 'cb and not assoc'")
      ->type_name("EXPR");
  auto* quiet = cmd->add_flag("-q,--quiet", s->quiet,
                              "Text report: only the unexpected identities, with their details, and the summary");
  cmd->add_flag("-v,--verbose", s->verbose,
                "Text report: every line whole, and every identity's details (counterexample, sides, first-found "
                "inputs, replay command)")
      ->excludes(quiet);
  cmd->add_flag("--strict", s->strict,
                "An identity expected to hold must be proved: a numeric verdict (no counterexample, no proof) is "
                "unexpected");
  cmd->add_option("--impl", s->impl,
                  "Run the suites' trials with a user's implementation of the operators in place of the reference's: "
                  "a plugin (LIB.so), a shipped adapter (eigen, boost, sympy) or a program's command line, as "
                  "`conform --suites` does (docs/conform.md)")
      ->type_name("IMPL");
  cmd->add_option("--shard", s->shard,
                  "Decide the I-th of N stable parts of the selected identities (1-based); without it, the part that\n"
                  "GTEST_TOTAL_SHARDS/GTEST_SHARD_INDEX or TEST_TOTAL_SHARDS/TEST_SHARD_INDEX ask for, else all.\n"
                  "`mathc-verify merge` joins the parts' reports (docs/scale.md)")
      ->type_name("I/N");
  cmd->add_option("--format", s->format, "Report format")
      ->check(CLI::IsMember({"text", "json", "junit", "html"}))
      ->capture_default_str();
  cmd->add_option("--baseline", s->baseline, "Compare with a baseline file; a regression exits 1")->type_name("FILE");
  cmd->add_option("--write-baseline", s->write_baseline, "Record every verdict and condition in FILE (atomically)")
      ->type_name("FILE");
  cmd->add_flag("-x,--exitfirst", s->exit_first, "Stop at the first identity whose verdict is not the expected one");
  cmd->add_flag("--lf,--last-failed", s->last_failed,
                "Decide only the identities that failed last time (all when none did); the names are kept in\n"
                "FILE.lastfailed beside --baseline/--write-baseline FILE, else in .mathc-verify-lastfailed");
  cmd->add_option("--durations", s->durations,
                  "After the report, list the N slowest identities and their seconds (0: every one)")
      ->type_name("N")
      ->check(count_check(max_trials));
  cmd->add_option("--replay", s->replay, "Check a counterexample's inputs only, from a report's replay line")
      ->type_name("TOKEN");
  cmd->footer(
      "Verdicts: proved, refuted, conditional, numeric (no counterexample, not proved), error.\n"
      "Exit status: 0 when every verdict meets its expectation (and nothing regressed against --baseline),\n"
      "1 when some does not, 2 on bad usage or a suite file that does not parse; 130 or 143 when SIGINT or\n"
      "SIGTERM stopped it (the identities decided by then are reported, no baseline is written). Each identity\n"
      "is decided in a process of its own within --timeout and --max-memory. Colour only on a terminal,\n"
      "never with NO_COLOR set, unless --color always or never says. Limits and interruptions: docs/limits.md.\n"
      "Examples: mathc-verify run\n"
      "          mathc-verify run proofs/suites/cb.mcv --filter 'cb.*' --format json\n"
      "          mathc-verify run --shard 2/4 --format junit > shard2.xml");
  return [s] { return run_command(*s); };
}

}  // namespace mathc::cli
