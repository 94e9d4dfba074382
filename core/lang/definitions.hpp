// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/definitions.hpp: what a program can add to the language: user functions (`function W = f(U, V) ...
// end`) and, in a variant file, rebindings of built-in functions and quaternion operators
// (`rebind cinv(U) = U / sumsq(U)`, `rebind U * V = ...`). The evaluator finds both through its scope
// (core/lang/evaluate.hpp). Syntax and meaning: docs/variants.md.
#pragma once

#include "core/lang/error.hpp"
#include "core/lang/ast.hpp"
#include "core/lang/builtins.hpp"
#include "core/lang/input.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/lang/source.hpp"
#include "core/lang/mode.hpp"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace mathc::lang {

/// The operators between quaternions a variant can rebind: `*` where it is the CB product, `^` where it is the
/// Hamilton product, and the postfix conjugate `°` (also spelled `'`).
enum class quat_operator { cb, hamilton, conj };

/// What a rebinding replaces.
using rebind_target = std::variant<builtin, quat_operator>;

/// `rebind [default|dual] cinv(U [: KIND]) = EXPR`, `rebind U * V = EXPR`, `rebind U° = EXPR`: while the variant
/// is in force, every use of the target that matches the qualifiers evaluates EXPR instead, with the operands
/// bound to the parameters, in the mode of the use. Inside EXPR, and in whatever it calls, the target means the
/// standard operation again.
struct rebinding {
  rebind_target target;
  std::string spelling;           ///< `cinv`, `*`, `^`, `°`: how messages name the target
  std::optional<quat_mode> mode;  ///< `rebind dual qinv(A) = ...` applies in dual mode only
  std::vector<std::string> params;
  std::vector<std::optional<input_kind>> kinds;  ///< `A : cquat` applies to a complex 4-vector only
  expr_ptr body;
  source_span span;  ///< the `rebind` line, in `file`
  std::shared_ptr<const source_file> file;
};

/// User functions by name and rebindings in file order, as one scope of the evaluator sees them. Held by
/// shared_ptr<const definitions> and never changed once shared: adding a function makes a new table.
struct definitions {
  std::string variant;  ///< the variant's name (`variant cinv_prose`); empty when there is none
  std::map<std::string, std::shared_ptr<const function_definition>> functions;
  std::vector<std::shared_ptr<const rebinding>> rebindings;

  bool empty() const { return functions.empty() && rebindings.empty(); }
  const function_definition* find_function(const std::string& name) const;
};

/// Whether some use could match both: the same target, modes that are not two different ones, and no parameter
/// whose two kinds differ. A file may not hold two such rebindings.
bool overlap(const rebinding& a, const rebinding& b);

/// A bit per rebindable target, for the evaluator's set of targets that mean the standard operation.
unsigned rebind_bit(const rebind_target& t);

/// Whether a value of `rows` x `cols`, complex or not, is of `kind` (real, complex: 1x1; quat, cquat: 1x4 or 4x1).
bool has_kind(std::size_t rows, std::size_t cols, bool complex, input_kind kind);

/// `d` with `f` added, replacing a function of the same name (a session may redefine a function).
std::shared_ptr<const definitions> with_function(const std::shared_ptr<const definitions>& d,
                                                 std::shared_ptr<const function_definition> f);

/// What a definitions file may hold: only function definitions (and comments), or a variant: a
/// `variant NAME` line first, then `rebind` lines and function definitions.
enum class definitions_kind { functions, variant };

/// Parses a definitions file; a syntax error is a mathc::error of kind `syntax` with its span, not yet in `file`.
definitions parse_definitions(std::shared_ptr<const source_file> file, definitions_kind kind);

/// Reads and parses the file at `path`; an error of kind `file` when it cannot be read, else of kind `syntax` in
/// the file read.
std::shared_ptr<const definitions> load_definitions(const std::string& path, definitions_kind kind);

/// Everything of `a` and of `b` (either may be null). A function defined in both (not the same definition read
/// twice from one file), two rebindings that can apply to the same use, or two variants, are errors of kind
/// `syntax`, as they are within one file, at the later one: "redefining 'f' (first defined at lib.m:3:1)".
std::shared_ptr<const definitions> merge(const std::shared_ptr<const definitions>& a,
                                         const std::shared_ptr<const definitions>& b);

/// `line:col` of `span` in `file`, as messages that point into another place name it.
std::string position(const source_file& file, source_span span);

}  // namespace mathc::lang
