// SPDX-License-Identifier: GPL-2.0-or-later
// cli/evidence_text.hpp: the evidence of a verdict (proofs/judge/evidence.hpp) in words, for the text and JUnit reports
// and the `message` of the JSON one: the engine's records become sentences here and nowhere else.
#pragma once

#include "proofs/judge/evidence.hpp"
#include "proofs/judge/verdict.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mathc::cli {

using proofs::counterexample;
using proofs::input_value;
using proofs::result;

/// `U=[0 0 0 1]`: an input as Math-c prints it (core/format.hpp). A real is `2`, a complex `1+2i`.
std::string format_input(const input_value& v);
/// `U=[0 0 0 1] V=[0 1 0 0]`.
std::string format_inputs(const std::vector<input_value>& inputs);

/// `U=[1 0 0 0] V=[0 1 0 0] gives lhs - rhs = [2 0 0 0]`: the shrunk inputs and LHS - RHS there (a scalar
/// without brackets; `≈ [...]` after a long rational); `(not checked exactly)` after it when the difference was
/// not computed in exact arithmetic.
std::string format_counterexample(const counterexample& c);

/// `lhs = [0 -1 0 0], rhs = [0 1 0 0]`: the two sides at a counterexample, each with `≈ [...]` after a long
/// rational, on two lines when long; empty when they are not known.
std::string format_sides(const counterexample& c);

/// `U(3) * (U(1)-U(2)) = 0`: a conditional's condition as the text reports show it, each factor as its reading
/// where it has one, a factor of more than 16 terms named (`F1`) rather than printed.
std::string shown_condition(const result& r);

/// "holds at 8 exact random points of [-1000, 1000], error probability <= (d/|S|)^k = p".
std::string describe(const proofs::exact_points& e);
/// A step in words: "checked exactly at 3 random points", "not expanded past --max-terms 100000 terms (...)".
std::string describe(const proofs::proof_step& s);
/// A failure in words; `counter` is the result's counterexample, which an unsound proof names.
std::string describe(const proofs::failure& f, const std::optional<counterexample>& counter);

/// Every note of `r` in words, joined by `; `, in the order a reader needs them: why the work stopped, why it
/// failed, what the exact points showed, the proof's steps, the trials; empty when there is none. The JSON
/// report's `message`.
std::string message_of(const result& r);

/// The evidence without the leading verdict: `U=[0 0 0 1] gives [0 2 0 0]`, `holds when U3 = 0`, with the notes
/// in brackets after it.
std::string evidence_detail(const result& r);

/// One line of evidence: `proved`, `refuted: U=[0 0 0 1] gives [...]`, `conditional: holds when U3 = 0`.
std::string evidence_line(const result& r);

}  // namespace mathc::cli
