// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/evaluate.hpp: the Math-c evaluator, written once over a Backend that supplies the elements and the
// algebra (core/numeric_backend.hpp, symbolic/symbolic_backend.hpp). Here live the rules that depend only
// on shapes and kinds: `*` is the CB product between two 4-vectors of the same orientation, a scaling with a
// scalar and a matrix product otherwise; `^` is the Hamilton product between 4-vectors and a power between
// scalars; indices are 0-based and slices inclusive.
//
// What a backend provides is the concept lang::backend (core/lang/backend.hpp).
#pragma once

#include "core/lang/deadline.hpp"
#include "core/lang/error.hpp"
#include "core/lang/ast.hpp"
#include "core/lang/backend.hpp"
#include "core/lang/builtin_member.hpp"
#include "core/lang/builtins.hpp"
#include "core/lang/definitions.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/lang/value.hpp"
#include "core/lang/mode.hpp"

#include <algorithm>
#include <new>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <initializer_list>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace mathc::lang {

/// The variables and the QuaternionMode of one environment scope, and the user functions and rebindings it sees.
/// A call of a user function runs in a scope of its own: its parameters, the default mode, the same functions.
template <class Value>
struct scope {
  std::map<std::string, Value> variables;
  quat_mode mode = quat_mode::standard;
  std::shared_ptr<const definitions> functions;  ///< null: none
  unsigned standard = 0;  ///< rebind_bit()s of the targets that mean the standard operation here (inside their rebinding)
  int calls = 0;          ///< user calls (functions and rebindings) between the outermost scope and this one
};

/// What a statement asks to print: `name = value`, in order (a destructuring prints one per name).
template <class Value>
using printout = std::vector<std::pair<std::string, Value>>;

/// Deeper expression trees than this are an error rather than a risk to the stack.
/// Counted over every call, since one evaluator runs them all: nested calls cannot exhaust the stack either.
inline constexpr int max_evaluation_depth = 2000;

/// No value has more elements than this; a larger index is out of range whatever it indexes.
inline constexpr double max_index = 1e15;

/// Calls of user functions and rebindings nested deeper than this are an error.
inline constexpr int max_call_depth = 200;

template <backend Backend>
class evaluator {
 public:
  using element = typename Backend::element;
  using value = basic_value<element>;
  using quat4 = std::array<element, 4>;

  evaluator(Backend& backend, scope<value>& env) : backend_(backend), env_(&env) {}

  /// Runs one statement and returns what it prints (nothing when silent).
  printout<value> execute(const statement& s) {
    printout<value> out = std::visit([&](const auto& node) { return run(node); }, s.node);
    if (s.silent) out.clear();
    return out;
  }

  value evaluate(const expr& e) {
    try {
      check_time_limit();
    } catch (error& timed_out) {
      depth_ = 0;
      timed_out.at(e.span);
      throw;
    }
    if (++depth_ > max_evaluation_depth) {
      depth_ = 0;
      throw error("expression nested too deeply (more than " + std::to_string(max_evaluation_depth) + " levels)",
                  e.span);
    }
    try {
      value v = std::holds_alternative<binary>(e.node) ? evaluate_chain(e) : located(e.span, [&] {
        return std::visit([&](const auto& node) { return eval(node, e.span); }, e.node);
      });
      --depth_;
      return v;
    } catch (const error& placed) {
      if (placed.span()) depth_ = 0;
      throw;
    }
  }

 private:
  // ---- statements

  printout<value> run(const expression_statement& s) {
    if (const auto* c = std::get_if<call>(&s.value->node); c && is_mode_call(*c)) {
      set_mode(*c);
      return {};
    }
    if (auto [f, args] = user_call(*s.value); f && f->outputs.empty()) {
      call_function(*f, *args, callee_span(*s.value), 0);
      return {};
    }
    value v = evaluate(*s.value);
    env_->variables["ans"] = v;
    return {{"ans", std::move(v)}};
  }

  printout<value> run(const assignment& s) {
    value v = evaluate(*s.value);
    if (s.indices.empty()) {
      env_->variables[s.target] = v;
      return {{s.target, std::move(v)}};
    }
    auto it = env_->variables.find(s.target);
    if (it == env_->variables.end())
      throw error("undefined name '" + s.target + "' (an indexed assignment needs an existing variable)",
                  s.target_span);
    value& target = it->second;
    std::vector<std::size_t> const where = indices_of(target, s.target, s.indices);
    if (v.size() != where.size())
      throw error("= assigns " + shape_of(v) + " to " + std::to_string(where.size()) + " element" +
                      (where.size() == 1 ? "" : "s") + " of " + s.target,
                  s.value->span);
    for (std::size_t k = 0; k < where.size(); ++k) target.elements[where[k]] = v.elements[k];
    target.complex = target.complex || v.complex;
    return {{s.target, target}};
  }

  printout<value> run(const function_statement& s) {
    env_->functions = with_function(env_->functions, s.definition);
    return {};
  }

  printout<value> run(const multi_assignment& s) {
    std::vector<value> items;
    if (auto [f, args] = user_call(*s.value); f)
      items = call_function(*f, *args, callee_span(*s.value), s.targets.size());
    else
      items = top_level_items(*s.value);
    if (items.size() != s.targets.size())
      throw error("[" + std::to_string(s.targets.size()) + " names] = a value of " + std::to_string(items.size()) +
                      " item" + (items.size() == 1 ? "" : "s"),
                  s.value->span);
    printout<value> out;
    for (std::size_t k = 0; k < items.size(); ++k) {
      env_->variables[s.targets[k]] = items[k];
      out.emplace_back(s.targets[k], std::move(items[k]));
    }
    return out;
  }

  /// `[a b [c d]]` gives its elements as written, a, b and [c d]; any other vector its scalars.
  std::vector<value> top_level_items(const expr& e) {
    if (const auto* m = std::get_if<matrix>(&e.node); m && m->rows.size() == 1) {
      std::vector<value> items;
      for (const auto& item : m->rows[0]) items.push_back(evaluate(*item));
      return items;
    }
    value v = evaluate(e);
    std::vector<value> items;
    for (const auto& x : v.elements) items.push_back(scalar(x, v.complex));
    return items;
  }

  bool is_mode_call(const call& c) const {
    return c.callee == "QuaternionMode" && !env_->variables.count(c.callee);
  }

  void set_mode(const call& c) {
    if (c.args.size() != 1)
      throw error("QuaternionMode takes 1 argument, got " + std::to_string(c.args.size()), c.callee_span);
    value const a = evaluate(*c.args[0]);
    std::optional<double> k;
    try {
      if (a.is_scalar()) k = backend_.as_integer(a.elements[0]);
    } catch (const error& err) {
      throw error(std::string("QuaternionMode: expected 0 (default) or 1 (dual): ") + err.what(), c.args[0]->span);
    }
    if (!k)
      throw error("QuaternionMode: expected 0 (default) or 1 (dual), got a " + shape_of(a) +
                      (a.is_scalar() ? " value that is not a constant" : " value"),
                  c.args[0]->span);
    try {
      env_->mode = quaternion_mode(*k);
    } catch (const error& err) {
      throw error(err.what(), c.args[0]->span);
    }
  }

  // ---- user functions and rebindings

  /// Points the evaluator at another scope for as long as it lives.
  class entered {
   public:
    entered(evaluator& e, scope<value>& s) : e_(e), saved_(e.env_) { e_.env_ = &s; }
    ~entered() { e_.env_ = saved_; }
    entered(const entered&) = delete;
    entered& operator=(const entered&) = delete;

   private:
    evaluator& e_;
    scope<value>* saved_;
  };

  const function_definition* find_function(const std::string& name) const {
    if (!env_->functions || env_->variables.count(name)) return nullptr;
    return env_->functions->find_function(name);
  }

  /// The user function `e` calls, `f(a, b)` or a bare `f`, and its arguments; null when `e` calls none.
  std::pair<const function_definition*, const std::vector<expr_ptr>*> user_call(const expr& e) const {
    static const std::vector<expr_ptr> no_arguments;
    if (const auto* c = std::get_if<call>(&e.node))
      if (const auto* f = find_function(c->callee)) return {f, &c->args};
    if (const auto* n = std::get_if<name>(&e.node))
      if (const auto* f = find_function(n->id)) return {f, &no_arguments};
    return {nullptr, nullptr};
  }

  /// The span of the callee of a user call, where its errors point.
  static source_span callee_span(const expr& e) {
    if (const auto* c = std::get_if<call>(&e.node)) return c->callee_span;
    return e.span;
  }

  /// A new scope for a call from the current one, or an error past max_call_depth.
  scope<value> callee_scope(const std::string& what, source_span at) const {
    scope<value> local;
    local.functions = env_->functions;
    local.standard = env_->standard;
    local.calls = env_->calls + 1;
    if (local.calls > max_call_depth)
      throw error("recursion deeper than " + std::to_string(max_call_depth) + " calls in " + what, at);
    return local;
  }

  /// Calls `f` with `args` evaluated here: a new scope with the parameters bound, in the default mode, the body
  /// run without printing. Returns the first `wanted` outputs.
  std::vector<value> call_function(const function_definition& f, const std::vector<expr_ptr>& args, source_span at,
                                   std::size_t wanted) {
    if (args.size() != f.params.size())
      throw error(f.name + " takes " + std::to_string(f.params.size()) + " argument" +
                      (f.params.size() == 1 ? "" : "s") + ", got " + std::to_string(args.size()),
                  at);
    if (wanted > f.outputs.size()) {
      if (f.outputs.empty()) throw error(f.name + " has no output, so it has no value", at);
      throw error(f.name + " has " + std::to_string(f.outputs.size()) + " output" + (f.outputs.size() == 1 ? "" : "s") +
                      ", " + std::to_string(wanted) + " are asked for",
                  at);
    }
    std::string const what = "'" + f.name + "'";
    scope<value> local = callee_scope(what, at);
    for (std::size_t k = 0; k < args.size(); ++k) local.variables[f.params[k]] = evaluate(*args[k]);
    {
      entered const in(*this, local);
      try {
        for (const auto& s : f.body) std::visit([&](const auto& node) { run(node); }, s.node);
      } catch (error& e) {
        e.called_from(what, f.file, at);
        throw;
      }
    }
    std::vector<value> out;
    for (std::size_t k = 0; k < wanted; ++k) {
      auto it = local.variables.find(f.outputs[k]);
      if (it == local.variables.end()) throw error(f.name + " did not set its output '" + f.outputs[k] + "'", at);
      out.push_back(std::move(it->second));
    }
    return out;
  }

  /// The rebinding in force for `target` applied to `args`, if any: not inside one of its own (there `target` is
  /// the standard operation), in the current mode, of the kinds it names.
  const rebinding* find_rebinding(const rebind_target& target, std::initializer_list<const value*> args) const {
    if (!env_->functions || env_->functions->rebindings.empty() || (env_->standard & rebind_bit(target)))
      return nullptr;
    for (const auto& r : env_->functions->rebindings) {
      if (r->target != target || (r->mode && *r->mode != env_->mode)) continue;
      bool match = true;
      std::size_t k = 0;
      for (const value* a : args) {
        if (k < r->kinds.size() && r->kinds[k] && !has_kind(a->rows, a->cols, a->complex, *r->kinds[k])) match = false;
        ++k;
      }
      if (match) return r.get();
    }
    return nullptr;
  }

  /// Evaluates a rebinding's expression with its parameters bound to `args`, in the current mode.
  value call_rebinding(const rebinding& r, std::initializer_list<const value*> args, source_span at) {
    std::string const what = "the rebinding of '" + r.spelling + "'";
    scope<value> local = callee_scope(what, at);
    local.mode = env_->mode;
    local.standard |= rebind_bit(r.target);
    std::size_t k = 0;
    for (const value* a : args) local.variables[r.params[k++]] = *a;
    entered const in(*this, local);
    try {
      return evaluate(*r.body);
    } catch (error& e) {
      e.called_from(what, r.file, at);
      throw;
    }
  }

  // ---- expressions

  value eval(const number& n, source_span) { return scalar(backend_.literal(n), n.imaginary); }

  value eval(const name& n, source_span span) {
    if (auto it = env_->variables.find(n.id); it != env_->variables.end()) return it->second;
    if (auto c = find_constant(n.id)) {
      switch (*c) {
        case constant::pi: return scalar(backend_.pi(), false);
        case constant::imaginary_unit: return scalar(backend_.constant({0, 1}), true);
        case constant::x0: {
          value v = shaped(1, 4, false);
          v.elements = {backend_.constant(1), backend_.constant(0), backend_.constant(0), backend_.constant(0)};
          return v;
        }
      }
    }
    if (const auto* f = find_function(n.id)) return call_function(*f, {}, span, 1)[0];
    if (find_builtin(n.id)) throw error("'" + n.id + "' is a function: call it with arguments", span);
    throw error("undefined name '" + n.id + "'" + octave_hint(n.id), span);
  }

  value eval(const unary& u, source_span) {
    value v = evaluate(*u.operand);
    if (u.op == unary_op::negate)
      for (auto& x : v.elements) x = backend_.negate(x);
    return v;
  }

  value eval(const conjugate& c, source_span span) {
    value v = evaluate(*c.operand);
    if (!v.is_quat()) throw error("° needs a quaternion (1x4 or 4x1), got " + shape_of(v));
    if (const rebinding* r = find_rebinding(quat_operator::conj, {&v})) return call_rebinding(*r, {&v}, span);
    return with_quat(v, backend_.conj(quat_of(v), v.complex));
  }

  value eval(const range&, source_span) { throw error("a range a:b is only allowed as an index, as in q(1:3)"); }

  /// `f()`, checked by the backend, with a mathc::error thrown by it placed at `span` (of its kind) unless a node
  /// inside placed it first: the innermost node names the place.
  template <class F>
  value located(source_span span, F f) {
    try {
      value v = f();
      if constexpr (checks_results<Backend>) backend_.check_result(v);
      return v;
    } catch (error& err) {
      err.at(span);
      throw;
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& err) {
      // A library's own exception (GiNaC's), placed at the innermost node and worded as ours.
      throw error(foreign_message(err), span);
    }
  }

  /// A left-deep chain `a + b - c*d + ...` is as deep as it is long, so its spine is walked by a loop, not by
  /// recursion: a chain of any length evaluates. The order is recursion's: the leftmost operand, then each right
  /// operand as its operator is applied.
  value evaluate_chain(const expr& top) {
    std::vector<const expr*> spine{&top};
    while (const auto* b = std::get_if<binary>(&spine.back()->node)) spine.push_back(b->lhs.get());
    value acc = evaluate(*spine.back());
    for (std::size_t k = spine.size() - 1; k-- > 0;) {
      const binary& b = std::get<binary>(spine[k]->node);
      acc = located(spine[k]->span, [&] {
        if (b.op == binary_op::equal) throw error("'==' states an identity: decide it with mathc-verify prove");
        value const rhs = evaluate(*b.rhs);
        return apply(b, acc, rhs, spine[k]->span);
      });
    }
    return acc;
  }

  value eval(const binary&, source_span) { throw error("a chain is evaluated by evaluate_chain"); }

  value apply(const binary& b, const value& lhs, const value& rhs, source_span span) {
    switch (b.op) {
      case binary_op::add: return elementwise(lhs, rhs, "+", [&](auto& x, auto& y) { return backend_.add(x, y); });
      case binary_op::subtract:
        return elementwise(lhs, rhs, "-", [&](auto& x, auto& y) { return backend_.subtract(x, y); });
      case binary_op::multiply: return multiply(lhs, rhs, span);
      case binary_op::divide:
        if (!rhs.is_scalar())
          throw error("/ between " + shape_of(lhs) + " and " + shape_of(rhs) + " (only division by a scalar)");
        return elementwise(lhs, rhs, "/", [&](auto& x, auto& y) { return backend_.divide(x, y); });
      case binary_op::power: return power(lhs, rhs, span);
      case binary_op::concat: return concat(lhs, rhs);
      case binary_op::equal: break;
    }
    throw error("unknown operator");
  }

  value multiply(const value& lhs, const value& rhs, source_span span) {
    if (lhs.is_scalar() || rhs.is_scalar())
      return elementwise(lhs, rhs, "*", [&](auto& x, auto& y) { return backend_.multiply(x, y); });
    if (lhs.is_quat() && rhs.is_quat() && lhs.rows == rhs.rows) {
      if (const rebinding* r = find_rebinding(quat_operator::cb, {&lhs, &rhs}))
        return call_rebinding(*r, {&lhs, &rhs}, span);
      return with_quat(lhs, backend_.cb(quat_of(lhs), quat_of(rhs), lhs.complex || rhs.complex, env_->mode),
                       lhs.complex || rhs.complex);
    }
    if (lhs.cols != rhs.rows)
      throw error("* between " + shape_of(lhs) + " and " + shape_of(rhs) +
                  " (the CB product takes two 4-vectors of the same orientation; a matrix product needs the "
                  "inner sizes to agree)");
    value out = shaped(lhs.rows, rhs.cols, lhs.complex || rhs.complex);
    for (std::size_t r = 0; r < lhs.rows; ++r)
      for (std::size_t c = 0; c < rhs.cols; ++c) {
        element sum = backend_.multiply(lhs(r, 0), rhs(0, c));
        for (std::size_t k = 1; k < lhs.cols; ++k) sum = backend_.add(sum, backend_.multiply(lhs(r, k), rhs(k, c)));
        out.elements.push_back(std::move(sum));
      }
    return transpose_fill(out);
  }

  value power(const value& lhs, const value& rhs, source_span span) {
    bool const complex = lhs.complex || rhs.complex;
    if (lhs.is_scalar() && rhs.is_scalar())
      return scalar(backend_.power(lhs.elements[0], rhs.elements[0], complex), complex);
    if (lhs.is_quat() && rhs.is_quat()) {
      if (const rebinding* r = find_rebinding(quat_operator::hamilton, {&lhs, &rhs}))
        return call_rebinding(*r, {&lhs, &rhs}, span);
      return with_quat(lhs, backend_.hamilton(quat_of(lhs), quat_of(rhs), complex, env_->mode), complex);
    }
    throw error("^ between " + shape_of(lhs) + " and " + shape_of(rhs) +
                " (the Hamilton product takes two 4-vectors, a power two scalars)");
  }

  /// `a <-> v`: a's elements, then v's; a column when both are columns, a row otherwise.
  value concat(const value& lhs, const value& rhs) {
    if (!lhs.is_vector() && !lhs.is_empty())
      throw error("<-> between " + shape_of(lhs) + " and " + shape_of(rhs) + " (it joins scalars and vectors)");
    if (!rhs.is_vector() && !rhs.is_empty())
      throw error("<-> between " + shape_of(lhs) + " and " + shape_of(rhs) + " (it joins scalars and vectors)");
    bool const column = lhs.cols == 1 && rhs.cols == 1 && (lhs.rows > 1 || rhs.rows > 1);
    value out;
    out.complex = lhs.complex || rhs.complex;
    out.elements = lhs.elements;
    out.elements.insert(out.elements.end(), rhs.elements.begin(), rhs.elements.end());
    out.rows = column ? out.elements.size() : 1;
    out.cols = column ? 1 : out.elements.size();
    return out;
  }

  value eval(const matrix& m, source_span) {
    std::vector<value> rows;
    for (const auto& row : m.rows) {
      std::vector<value> items;
      for (const auto& item : row) {
        value v = evaluate(*item);
        if (!v.is_empty()) items.push_back(std::move(v));
      }
      if (!items.empty()) rows.push_back(join_horizontally(items));
    }
    if (rows.empty()) return shaped(0, 0, false);
    return join_vertically(rows);
  }

  value join_horizontally(const std::vector<value>& items) {
    value out = shaped(items[0].rows, 0, false);
    for (const auto& v : items) {
      if (v.rows != out.rows)
        throw error("horizontal dimensions mismatch (" + shape_of(out) + " vs " + shape_of(v) + ")");
      out.elements.insert(out.elements.end(), v.elements.begin(), v.elements.end());
      out.cols += v.cols;
      out.complex = out.complex || v.complex;
    }
    return out;
  }

  value join_vertically(const std::vector<value>& rows) {
    value out = shaped(0, rows[0].cols, false);
    for (const auto& v : rows) {
      if (v.cols != out.cols)
        throw error("vertical dimensions mismatch (" + shape_of(out) + " vs " + shape_of(v) + ")");
      out.rows += v.rows;
      out.complex = out.complex || v.complex;
    }
    out.elements.resize(out.rows * out.cols, backend_.constant(0));
    std::size_t r0 = 0;
    for (const auto& v : rows) {
      for (std::size_t r = 0; r < v.rows; ++r)
        for (std::size_t c = 0; c < v.cols; ++c) out(r0 + r, c) = v(r, c);
      r0 += v.rows;
    }
    return out;
  }

  value eval(const call& c, source_span) {
    if (auto it = env_->variables.find(c.callee); it != env_->variables.end()) {
      const value& v = it->second;
      std::vector<std::size_t> const where = indices_of(v, c.callee, c.args);
      value out;
      out.complex = v.complex;
      for (auto k : where) out.elements.push_back(v.elements[k]);
      bool const column = v.cols == 1 && v.rows > 1;
      out.rows = column ? where.size() : 1;
      out.cols = column ? 1 : where.size();
      return out;
    }
    if (const auto* f = find_function(c.callee)) return call_function(*f, c.args, c.callee_span, 1)[0];
    auto const info = find_builtin(c.callee);
    if (!info) {
      if (find_constant(c.callee)) throw error("'" + c.callee + "' is a constant, not a function", c.callee_span);
      throw error("undefined function '" + c.callee + "'" + octave_hint(c.callee), c.callee_span);
    }
    if (info->overloads[0].mapping == mapping::statement)
      throw error("QuaternionMode(...) is a statement: it has no value", c.callee_span);
    if (static_cast<int>(c.args.size()) != info->arity)
      throw error(std::string(info->name) + " takes " + std::to_string(info->arity) + " argument" +
                      (info->arity == 1 ? "" : "s") + ", got " + std::to_string(c.args.size()),
                  c.callee_span);
    std::vector<value> args;
    for (const auto& a : c.args) args.push_back(evaluate(*a));
    if (const rebinding* r = rebinding_for(info->id, args)) {
      if (args.size() == 1) return call_rebinding(*r, {&args[0]}, c.callee_span);
      if (args.size() == 2) return call_rebinding(*r, {&args[0], &args[1]}, c.callee_span);
      return call_rebinding(*r, {&args[0], &args[1], &args[2]}, c.callee_span);
    }
    return apply(*info, args);
  }

  const rebinding* rebinding_for(builtin id, const std::vector<value>& args) const {
    switch (args.size()) {
      case 1: return find_rebinding(id, {&args[0]});
      case 2: return find_rebinding(id, {&args[0], &args[1]});
      case 3: return find_rebinding(id, {&args[0], &args[1], &args[2]});
      default: return nullptr;
    }
  }

  /// `f(args)` by the first of its overloads whose mapping fits the arguments, computed by the backend's member
  /// of f's name (core/lang/backend.hpp).
  value apply(const builtin_info& f, const std::vector<value>& args) {
    bool complex = false;
    for (const auto& a : args) complex = complex || a.complex;
    if (f.real_arguments && complex) {
      const value& a = *std::find_if(args.begin(), args.end(), [](const value& v) { return v.complex; });
      throw error(std::string(f.name) + ": expected " + expected_shapes(f) + ", got a complex " + shape_of(a));
    }
    return with_builtin(f.id, [&]<builtin F>() { return apply<F>(args, complex); });
  }

  /// `f(args[0], ..., args[N-1])`: a built-in's N arguments as the N parameters of its member.
  template <std::size_t N, class T, class F>
  static auto spread(const std::vector<T>& args, F f) {
    return [&]<std::size_t... I>(std::index_sequence<I...>) { return f(args[I]...); }(std::make_index_sequence<N>{});
  }

  /// apply() once the built-in is the constant F, so that its member is named; `complex`: any argument is.
  template <builtin F>
  value apply(const std::vector<value>& args, [[maybe_unused]] bool complex) {
    constexpr const builtin_info& f = info_of(F);
    [[maybe_unused]] constexpr auto arity = static_cast<std::size_t>(f.arity);
    [[maybe_unused]] auto member = [&](const auto&... a) { return builtin_member<F>::call(backend_, a...); };
    [[maybe_unused]] const value& x = args[0];
    // A mapping that F has not is never reached, and its call is not compiled: the backend need not have it.
    for (const overload& o : f.overloads) {
      bool const real_result = o.real_result;
      [[maybe_unused]] auto kind = [&](bool c) { return c && !real_result; };
      switch (o.mapping) {
        case mapping::each:
          if constexpr (takes(F, mapping::each))
            return map(x, kind(x.complex), [&](const element& e) { return member(e, x.complex); });
          break;
        case mapping::scalars:
          if constexpr (takes(F, mapping::scalars)) {
            if (!std::all_of(args.begin(), args.end(), [](const value& a) { return a.is_scalar(); })) break;
            return scalar(spread<arity>(args, [&](const auto&... a) { return member(a.elements[0]..., complex); }),
                          kind(complex));
          }
          break;
        case mapping::quaternion:
          if constexpr (takes(F, mapping::quaternion)) {
            if (!x.is_quat()) break;
            return with_quat(x, member(quat_of(x), x.complex, env_->mode), kind(x.complex));
          }
          break;
        case mapping::square_to_scalar:
          if constexpr (takes(F, mapping::square_to_scalar)) {
            if (x.rows != x.cols || x.is_empty()) break;
            return scalar(member(x), kind(complex));
          }
          break;
        case mapping::square_to_square:
          if constexpr (takes(F, mapping::square_to_square)) {
            if (x.rows != x.cols || x.is_empty()) break;
            value v = shaped(x.rows, x.cols, kind(complex));
            v.elements = member(x);
            return v;
          }
          break;
        case mapping::elements_to_scalar:
          if constexpr (takes(F, mapping::elements_to_scalar)) return scalar(member(x), kind(complex));
          break;
        case mapping::vectors_to_scalar:
          if constexpr (takes(F, mapping::vectors_to_scalar)) {
            if (!std::all_of(args.begin(), args.end(),
                             [&](const value& a) { return a.is_vector() && a.size() == x.size(); }))
              break;
            return scalar(spread<arity>(args, member), kind(complex));
          }
          break;
        case mapping::statement: break;
      }
    }
    std::string got;
    for (const auto& a : args) got += (got.empty() ? "" : ", ") + shape_of(a);
    throw error(std::string(f.name) + ": expected " + expected_shapes(f) + ", got " + got);
  }

  // ---- helpers

  /// The 0-based element offsets that `name(args)` selects in `v`: one index (linear) or two (row, column),
  /// each a constant integer or an inclusive range.
  std::vector<std::size_t> indices_of(const value& v, const std::string& var, const std::vector<expr_ptr>& args) {
    if (args.empty() || args.size() > 2)
      throw error(var + "(...) takes 1 or 2 indices, got " + std::to_string(args.size()));
    std::vector<std::vector<std::size_t>> axes;
    for (std::size_t a = 0; a < args.size(); ++a) {
      std::size_t const extent = args.size() == 1 ? v.size() : (a == 0 ? v.rows : v.cols);
      axes.push_back(index_list(*args[a], v, var, extent, args.size() == 1));
    }
    if (axes.size() == 1) return axes[0];
    std::vector<std::size_t> out;
    for (auto c : axes[1])
      for (auto r : axes[0]) out.push_back(c * v.rows + r);
    return out;
  }

  std::vector<std::size_t> index_list(const expr& e, const value& v, const std::string& var, std::size_t extent,
                                      bool linear) {
    std::string const elements = std::to_string(v.size()) + " element" + (v.size() == 1 ? "" : "s");
    std::string const has = linear ? elements : shape_of(v) + " shape";
    if (const auto* r = std::get_if<range>(&e.node)) {
      long const first = integer_of(*r->first), last = integer_of(*r->last);
      if (first <= last && (first < 0 || static_cast<std::size_t>(last) >= extent))
        throw error(var + "(" + std::to_string(first) + ":" + std::to_string(last) + ") but " + var + " has " + has +
                        ", indexed from 0",
                    e.span);
      std::vector<std::size_t> out;
      for (long k = first; k <= last; ++k) out.push_back(static_cast<std::size_t>(k));
      return out;
    }
    long const k = integer_of(e);
    if (k < 0 || static_cast<std::size_t>(k) >= extent)
      throw error(var + "(" + std::to_string(k) + ") but " + var + " has " + has + ", indexed from 0", e.span);
    return {static_cast<std::size_t>(k)};
  }

  long integer_of(const expr& e) {
    value const v = evaluate(e);
    std::optional<double> k;
    try {
      if (v.is_scalar()) k = backend_.as_integer(v.elements[0]);
    } catch (const error& err) {
      throw error(std::string("an index must be an integer constant: ") + err.what(), e.span);
    }
    if (!k) throw error("an index must be an integer constant, got a " + shape_of(v) + " value", e.span);
    if (std::abs(*k) > max_index) {
      // Checked before the conversion to long, which is undefined out of its range.
      char text[32];
      std::snprintf(text, sizeof text, "%g", *k);
      throw error(std::string("index ") + text + " is out of range", e.span);
    }
    return static_cast<long>(*k);
  }

  value shaped(std::size_t rows, std::size_t cols, bool complex) const {
    value v;
    v.rows = rows;
    v.cols = cols;
    v.complex = complex;
    return v;
  }

  value scalar(element x, bool complex) const {
    value v = shaped(1, 1, complex);
    v.elements.push_back(std::move(x));
    return v;
  }

  /// The row-major products of multiply() in column-major order.
  value transpose_fill(value v) const {
    std::vector<element> column_major;
    column_major.reserve(v.size());
    for (std::size_t c = 0; c < v.cols; ++c)
      for (std::size_t r = 0; r < v.rows; ++r) column_major.push_back(v.elements[r * v.cols + c]);
    v.elements = std::move(column_major);
    return v;
  }

  template <class F>
  value elementwise(const value& a, const value& b, const char* op, F f) const {
    bool const complex = a.complex || b.complex;
    if (a.is_scalar() && !b.is_scalar()) return map(b, complex, [&](const element& y) { return f(a.elements[0], y); });
    if (b.is_scalar() && !a.is_scalar()) return map(a, complex, [&](const element& x) { return f(x, b.elements[0]); });
    if (a.rows != b.rows || a.cols != b.cols)
      throw error(std::string(op) + " between " + shape_of(a) + " and " + shape_of(b));
    value out = shaped(a.rows, a.cols, complex);
    for (std::size_t k = 0; k < a.size(); ++k) out.elements.push_back(f(a.elements[k], b.elements[k]));
    return out;
  }

  template <class F>
  value map(const value& a, bool complex, F f) const {
    value out = shaped(a.rows, a.cols, complex);
    for (const auto& x : a.elements) out.elements.push_back(f(x));
    return out;
  }

  static quat4 quat_of(const value& v) { return {v.elements[0], v.elements[1], v.elements[2], v.elements[3]}; }

  /// A quaternion result in the orientation of `like`.
  value with_quat(const value& like, quat4 q) const { return with_quat(like, std::move(q), like.complex); }
  value with_quat(const value& like, quat4 q, bool complex) const {
    value v = shaped(like.rows, like.cols, complex);
    v.elements.assign(std::make_move_iterator(q.begin()), std::make_move_iterator(q.end()));
    return v;
  }

  Backend& backend_;
  scope<value>* env_;  ///< the current scope: a call points it at its own for as long as it runs
  int depth_ = 0;
};

}  // namespace mathc::lang
