// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/ast.hpp: the Math-c syntax tree, shared by the numeric and the symbolic evaluator. Each node keeps
// its span. The parser does not decide what an operator means: `*` is the CB product, scaling or a matrix
// product depending on its operands' shapes, and `V(0)` is an index or a call depending on what V names.
#pragma once

#include "core/lang/source.hpp"

#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace mathc::lang {

struct expr;
using expr_ptr = std::unique_ptr<expr>;

enum class unary_op { negate, plus };
/// In order of increasing precedence: `==`, `<->`, `+ -`, `* /`, (unary), `^`.
enum class binary_op { equal, concat, add, subtract, multiply, divide, power };

/// A literal: `0.866025`, `1e-3`, or an imaginary `4i` / `1j` (value 4 or 1, imaginary set).
struct number {
  double value = 0;  ///< the nearest double, which the numeric backend computes with
  bool imaginary = false;
  /// The literal as written, without its `i`: `1.00000000000000000001`. Its exact value is the rational this
  /// decimal is, which the double can miss; empty for a number the tool made, whose value is `value`.
  std::string digits;
};

/// A name: a variable, a constant such as `pi` or `x0`, or a function called without arguments.
struct name {
  std::string id;
};

struct unary {
  unary_op op;
  expr_ptr operand;
};

struct binary {
  binary_op op;
  expr_ptr lhs, rhs;
};

/// `U°` or `U'`: the quaternion conjugate.
struct conjugate {
  expr_ptr operand;
};

/// `f(a, b)` or `V(0)`, `q(1:3)`: a call or an index, decided at evaluation by what `callee` names.
struct call {
  std::string callee;
  source_span callee_span;
  std::vector<expr_ptr> args;
};

/// `first:last`, inclusive, allowed as an argument of a call or index.
struct range {
  expr_ptr first, last;
};

/// `[a b; c d]`: rows of elements; an element may itself be a matrix, concatenated as Octave does.
struct matrix {
  std::vector<std::vector<expr_ptr>> rows;
};

struct expr {
  std::variant<number, name, unary, binary, conjugate, call, range, matrix> node;
  source_span span;

  expr() = default;
  expr(expr&&) = default;
  expr& operator=(expr&&) = default;
  /// Destroys the subtree with neither recursion nor allocation: a 10^7-term chain `1+1+...` is 10^7 deep, and
  /// it may be destroyed while unwinding from std::bad_alloc. The nodes waiting to be destroyed form a stack
  /// linked through `doomed_next`.
  ~expr();

  expr_ptr doomed_next;  ///< used by ~expr only
};

/// `EXPR`: evaluated and printed as `ans = ...`.
struct expression_statement {
  expr_ptr value;
};

/// `NAME = EXPR` or `NAME(INDEX) = EXPR`; `indices` is empty for a plain assignment.
struct assignment {
  std::string target;
  source_span target_span;
  std::vector<expr_ptr> indices;
  expr_ptr value;
};

/// `[a b c] = EXPR`: the top-level items of EXPR's value, one per name.
struct multi_assignment {
  std::vector<std::string> targets;
  std::vector<source_span> target_spans;
  expr_ptr value;
};

struct function_definition;

/// `function W = f(U, V) ... end`: defines f for the rest of the session or file; prints nothing.
struct function_statement {
  std::shared_ptr<const function_definition> definition;
};

struct statement {
  std::variant<expression_statement, assignment, multi_assignment, function_statement> node;
  bool silent = false;  ///< ended by `;`: evaluated, not printed
  source_span span;
};

/// A user function: `function W = name(U, V)`, `function [B1, B2] = name(k1, k2)` or `function name(x)`, its
/// body, and `end` (or `endfunction`). Shared, never copied: the evaluator's function table, a suite's identities
/// and a session all hold the same one.
struct function_definition {
  std::string name;
  source_span name_span;
  std::vector<std::string> params;
  std::vector<source_span> param_spans;
  std::vector<std::string> outputs;  ///< empty for `function name(x)`
  std::vector<source_span> output_spans;
  std::vector<statement> body;
  source_span span;  ///< from `function` to its `end`
  /// The text the spans point into, so an error inside the body can name its place.
  std::shared_ptr<const source_file> file;
};

struct program {
  std::vector<statement> statements;
};

/// S-expressions for tests and `--dump`: `(* U (^ V S))`, `(neg x)`, `(° q)`, `(qinv U)`, `(V (: 1 3))`,
/// `[1 2; 3 4]`, `4i`; statements `(= V expr)`, `(= (V 0) expr)`, `(= [k1 k2 r] expr)`, and `;` after a
/// silent one; a definition `(function [W] f (U V) (body...))`.
std::string dump(const expr& e);
std::string dump(const statement& s);

}  // namespace mathc::lang
