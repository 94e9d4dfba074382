// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/prove/variety.hpp: the real points where a set of conditions g1 = 0, g2 = 0, ... holds, the conditions being
// polynomials in the inputs' components (and in roots, proofs/prove/roots.hpp). Two questions are asked of it: does a
// polynomial vanish at all of them (a case split), and what are a few of them exactly (to check that answer).
// Method and limits: docs/verdicts.md, "Conditions".
#pragma once

#include "proofs/prove/roots.hpp"

#include <ginac/ginac.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace mathc::proofs {

/// Whether `n` is 0 at every real point where every polynomial of `conditions` is 0 (and the roots are defined).
/// False means not shown: within `budget` cases, no argument was found.
///
/// A reducible condition is a case split over its irreducible factors. A factor h linear in an input x,
/// h = c1*x + c0, is solved for x where c1 != 0 (x = -c0/c1 substituted everywhere) and split again where c1 = 0
/// (then c1 = 0 and c0 = 0 are the conditions). A factor of degree d >= 2 in every input, h = a*x^d + ..., reduces
/// n by pseudo-division where a != 0 and is split again where a = 0. A condition with no real zero (a definite one,
/// proofs/prove/definite.hpp) leaves nothing to prove, and so does one whose factor is a polynomial of `nonzero`: the
/// denominators of the sides and of the condition, where nothing is defined.
bool vanishes_on(const GiNaC::ex& n, const std::vector<GiNaC::ex>& conditions, const std::vector<GiNaC::ex>& nonzero,
                 const root_set& roots, int budget = 512);

/// The distinct non-constant factors of the polynomial `g`, each expanded, up to sign (g itself when GiNaC cannot
/// factor it).
std::vector<GiNaC::ex> irreducible_factors(const GiNaC::ex& g);

/// Forgets the factors irreducible_factors() keeps (per thread, for the polynomials factored again and again
/// while one identity is decided).
void forget_factors();

/// The components of the set: one irreducible factor of each condition, for each choice of them (at most `most`);
/// none when a condition is a non-zero constant.
std::vector<std::vector<GiNaC::ex>> components(const std::vector<GiNaC::ex>& conditions, std::size_t most = 16);

/// An exact real point of the set: every symbol of `symbols` the value `draw(symbol)` gives it (a random integer,
/// a trial's value) but one per condition, solved for exactly (a linear one rationally, a quadratic one with an
/// exact square root). `pick` chooses among the symbols a condition could be solved for, and the sign of the root,
/// so that different picks reach different parts of the set. Nullopt when there is no real solution there, or a
/// condition is of a higher degree in each symbol. With `budget`, the size in nodes of what each normal() of a
/// substituted condition takes is spent from it, and nullopt is the answer once it is spent: a caller trying
/// many points bounds its work, the same on every run.
std::optional<GiNaC::exmap> point_on(const std::vector<GiNaC::ex>& conditions, const std::vector<GiNaC::ex>& symbols,
                                     const std::function<GiNaC::ex(const GiNaC::ex&)>& draw, unsigned pick = 0,
                                     std::size_t* budget = nullptr);

/// An exact real point of the set by univariate roots, for sets point_on() misses (a point where a sum of squares
/// is 0, a condition of degree 4 in each input such as Motzkin's): the conditions, fewest unknowns first, each with
/// all its unknowns but one drawn (`draw`), the last solved from the real roots of the factors of what is left
/// of degree 1 or 2, or of the form a*x^d + c, one of them chosen by `pick`. Nullopt when the drawn values leave no real root.
std::optional<GiNaC::exmap> point_by_roots(const std::vector<GiNaC::ex>& conditions,
                                           const std::vector<GiNaC::ex>& symbols,
                                           const std::function<GiNaC::ex(const GiNaC::ex&)>& draw, unsigned pick = 0);

/// Whether every value of `p` is rational.
bool is_rational_point(const GiNaC::exmap& p);

}  // namespace mathc::proofs
