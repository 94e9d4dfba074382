// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/mutants.hpp: mutants of a suite's identities, as mutation testing makes them of code: one small edit
// of the statement each (a sign flipped, `^` <-> `*`, a `°` added or removed, an index changed, operands swapped,
// a side moved by 1e-12, a `given` dropped or weakened by a factor that does not suffice). Most are false; the
// engine must never prove one of those.
#pragma once

#include "proofs/identity/suite.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace mathc::test {

struct mutant {
  std::string of;         ///< `suite.name` of the identity it comes from
  std::string kind;       ///< `sign`, `product`, `conjugate+`, `conjugate-`, `index`, `swap`, `shift`, `ungiven`, `weaken`
  std::string statement;  ///< the mutated `LHS == RHS [given P == Q]`
};

/// The suite file at `path`, as parse_suite takes it.
std::shared_ptr<lang::source_file> read_suite_file(const std::filesystem::path& path);

/// Up to `per_identity` mutants of each `holds` identity of `s`, in a fixed order.
std::vector<mutant> mutants_of(const proofs::suite& s, std::size_t per_identity);

/// The suite's text with each mutant's line (`fails NAME__mK: STATEMENT`) right after the line of the identity it
/// comes from, so it sees the same variables, lets and mode.
std::string suite_with(const proofs::suite& s, const std::vector<mutant>& mutants);

}  // namespace mathc::test
