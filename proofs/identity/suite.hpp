// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/identity/suite.hpp: identity suites (`proofs/*.mcv`), parsed. Syntax: docs/suites.md.
//
//   suite cb                                  the suite's name, first
//   vars U V S : quat                         inputs; kinds real, complex, quat, cquat
//   vars r = [2 4 3 0]                        an input fixed to a constant
//   let q = unitV(W)                          a derived input
//   mode dual                                 QuaternionMode for what follows
//   load lib.m                                user functions, from a .m file in the suite's folder
//   holds NAME: LHS == RHS [given P == Q]     an identity and its expected verdict
#pragma once

#include "core/lang/ast.hpp"
#include "core/lang/definitions.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/lang/input.hpp"
#include "core/lang/source.hpp"
#include "core/lang/mode.hpp"
#include "proofs/judge/verdict.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mathc::proofs {

/// A name an identity can use: a random/symbolic input, a fixed constant, or a `let`.
struct binding {
  enum class source { input, fixed, derived };
  source from = source::input;
  std::string name;
  lang::input_kind kind = lang::input_kind::real;  ///< for inputs
  lang::expr_ptr value;                             ///< for fixed and derived
  lang::source_span span;
};

using bindings = std::vector<std::shared_ptr<const binding>>;

struct identity {
  std::string suite, name;
  expectation expected = expectation::holds;
  lang::expr_ptr lhs, rhs;
  lang::expr_ptr given_lhs, given_rhs;  ///< both null without `given`
  /// The equations of `given P == Q and R == S ...`: given_lhs is then P <-> R <-> ..., given_rhs Q <-> S <-> ...
  std::size_t given_parts = 0;
  quat_mode mode = quat_mode::standard;
  /// In declaration order, as visible at the identity's line: every input and constant, and the `let`s its sides
  /// and condition use (through other `let`s too). An unused `let` is never evaluated: it cannot make a trial
  /// undefined, and 10,000 of them cost nothing per identity.
  bindings scope;
  /// The user functions and rebindings its sides see: the suite's `load`s, then `run --load` and `--variant`.
  std::shared_ptr<const lang::definitions> functions;
  std::shared_ptr<const lang::source_file> file;
  lang::source_span span;  ///< the whole line
  std::size_t line = 0;    ///< its line in `file`, 1-based
  std::string statement() const;  ///< `LHS == RHS [given P == Q]` as written
};

struct suite {
  std::string name;
  std::shared_ptr<const lang::source_file> file;
  std::vector<identity> identities;
  bindings scope;  ///< the bindings in force at the end of the file
};

/// Folders, besides its own, from which a suite's `load` may read (`--allow-load`). A suite someone else wrote
/// may load only `.m` files inside its own folder: not `/proc/self/environ`, not `~/.netrc` (docs/security.md).
void allow_loads_from(std::vector<std::string> folders);

/// Parses a suite; a syntax error is a mathc::error of kind `syntax` with its span, not yet in `file`. A `load`ed
/// file that cannot be read is a syntax error at the `load` line; one that does not parse, a syntax error in it.
/// A line that does not parse is skipped and the next one read: the first error is thrown with the others after
/// it (mathc::error::also()); with `errors`, they are appended there instead, and the suite of the other lines
/// is returned.
suite parse_suite(std::shared_ptr<const lang::source_file> file, std::vector<error>* errors = nullptr);

/// Puts `extra` (functions from `--load`, a variant) in force for every identity of `s`, after the suite's own
/// `load`s; a clash is a syntax error in the file of the later definition.
void add_definitions(suite& s, const std::shared_ptr<const lang::definitions>& extra);

/// Calls `visit(name, span, called)` for each name in `e`, in reading order: a variable, constant or function
/// named bare (`called` false), or a callee (true). A loop, not recursion: a chain is as deep as it is long.
void for_each_name(const lang::expr& e,
                   const std::function<void(const std::string&, lang::source_span, bool)>& visit);

/// A syntax error at the first name in `id`'s sides, condition or `let` values that nothing defines, with the
/// functions it sees now: the suite runner calls it once `--load` and `--variant` are added, so that an
/// undefined name is reported with its place before anything runs, not as an `error` verdict.
void check_names(const identity& id);

/// check_names() of every identity of `s`, and of every `let` of the suite, used or not.
void check_names(const suite& s);

/// The bindings of `--vars 'U V : quat; k : real; let q = unitV(U)'`, read by the suite parser as `vars` and
/// `let` lines, so that they follow a suite's rules exactly; a syntax error is in the suite text built from them
/// (`<prove>`), which it carries as its file for lang::render.
bindings parse_declarations(const std::string& vars);

/// `message` with a hint when it is an undefined name and no `--vars` were given: the inputs of a command line
/// are declared there, not guessed.
std::string with_vars_hint(const std::string& message, const std::string& vars);

/// A one-identity suite for `mathc-verify prove 'LHS == RHS' --vars 'U V : quat; k : real'`; its syntax errors
/// are in the suite text built from the arguments (`<prove>`), which they carry as their file, an undefined name
/// with_vars_hint.
/// `extra` (`--load`, `--variant`; may be null) is in force for it.
suite single_identity(const std::string& statement, const std::string& vars, quat_mode mode,
                      const std::shared_ptr<const lang::definitions>& extra = nullptr);

/// `suite.name`: how reports, baselines and `--filter` name an identity.
std::string qualified_name(const identity& id);

}  // namespace mathc::proofs
