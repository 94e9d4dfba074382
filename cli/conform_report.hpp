// SPDX-License-Identifier: GPL-2.0-or-later
// cli/conform_report.hpp: the words of `mathc-verify conform`: its reports as text, JSON, JUnit and the Markdown
// table of conventions (docs/conform.md). The results themselves are proofs/conform/conform.hpp's data.
#pragma once

#include "proofs/conform/conform.hpp"
#include "proofs/conform/suites.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace mathc::cli {

/// One implementation's report, with the command-line words that select it again (`--plugin ./lib.so`), for
/// the replay lines.
struct conform_run {
  proofs::conform::conform_report report;
  std::string selector;
};

void write_conform_text(std::ostream& out, const std::vector<conform_run>& runs);
void write_conform_json(std::ostream& out, const std::vector<conform_run>& runs);
void write_conform_junit(std::ostream& out, const std::vector<conform_run>& runs);
/// A Markdown table: a row per operator, a column per implementation, each cell its conventions and null
/// behaviour, and whether it agrees with the reference.
void write_conform_table(std::ostream& out, const std::vector<conform_run>& runs);

/// The identities whose trials differ under the implementation `name` from the reference's, each with the first
/// input where it fails (or holds), and a count of those that behave alike.
void write_suites_text(std::ostream& out, const std::string& name,
                       const std::vector<proofs::conform::identity_under_implementation>& results, std::size_t trials);

/// One replayed call (`--at`), as text: both answers and the verdict.
void write_replay(std::ostream& out, const proofs::conform::call& c, const proofs::conform::replayed& r, double ulps);

/// The replay line of a disagreement: `mathc-verify conform --plugin ./lib.so --op hamilton --at '...'`.
std::string conform_replay_command(const conform_run& run, const proofs::conform::operator_result& r,
                                   const proofs::conform::disagreement& d);

}  // namespace mathc::cli
