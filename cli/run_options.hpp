// SPDX-License-Identifier: GPL-2.0-or-later
// cli/run_options.hpp: what `run` and `diff` share: the options of the verdict engine (trials, seed, filter, jobs,
// timeout), `--load`, and reading the suites with the loaded functions and a variant in force.
#pragma once

#include "cli/option_checks.hpp"
#include "core/lang/definitions.hpp"
#include "proofs/run/runner.hpp"
#include "proofs/identity/select.hpp"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

namespace mathc::cli {

/// What every command that decides identities (run, diff, prove, classify) asks of the engine.
struct decision_settings {
  std::size_t trials = 1000;
  std::string seed = std::to_string(proofs::default_seed);
  int jobs = 0;  // one per core
  limit_settings bounds;
  double max_terms = proofs::run_options{}.max_terms;
};

/// Registers `--trials`, `--seed`, `--max-terms`, the limits and (with `jobs`) `--jobs`; `scope` says what the limits bound.
void add_decision_options(CLI::App& cmd, decision_settings& s, const std::string& scope, bool jobs = true);

/// The runner's options; a bad `--seed` is a mathc::error.
proofs::run_options decision_options(const decision_settings& s);

/// What `run` and `diff` add: the suites, `--filter` and `--load`.
struct engine_settings : decision_settings {
  std::vector<std::string> files;
  std::vector<std::string> filters;
  std::vector<std::string> loads;  ///< `--load FILE.m`, repeatable
};

/// Registers the options of `engine_settings` on `cmd` (the suites as positional arguments).
void add_engine_options(CLI::App& cmd, engine_settings& s);

/// `--load FILE` (repeatable) and `--variant FILE`, for every command that decides identities.
void add_load_option(CLI::App& cmd, std::vector<std::string>& loads);
void add_variant_option(CLI::App& cmd, std::string& variant);

/// The functions of `loads` merged, then `variant` (may be null); a syntax error in its file when one does not
/// parse or two clash.
std::shared_ptr<const lang::definitions> loaded_definitions(const std::vector<std::string>& loads,
                                                            const std::shared_ptr<const lang::definitions>& variant);

/// Where `run`, `diff`, `list` and `classify` look for suites when none is named: the directory $MATHC_PROOFS if it
/// is set (and nothing else), else proofs/suites/ under the current directory, then ../share/mathc-verify/proofs beside
/// this program (an installed one, or the build tree's link to the sources' proofs/suites/).
std::vector<std::string> proofs_dirs();

/// The `--load` files' functions merged, then `variant` (may be null); a syntax error in its file when one does not
/// parse or two clash.
std::shared_ptr<const lang::definitions> engine_definitions(const engine_settings& s,
                                                            const std::shared_ptr<const lang::definitions>& variant);

/// The suites of `s.files` (every proofs/suites/*.mcv when none is named), `extra` in force for each identity. A clash
/// between a suite's `load`s and `extra` is reported as that suite's file error.
proofs::loaded_suites load_engine_suites(const engine_settings& s,
                                         const std::shared_ptr<const lang::definitions>& extra);

}  // namespace mathc::cli
