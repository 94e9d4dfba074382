// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/identity/sides.hpp: an identity's two sides (and its condition's) evaluated by either backend, its bindings
// first, in declaration order, in the identity's mode.
#pragma once

#include "core/lang/error.hpp"
#include "core/lang/evaluate.hpp"
#include "proofs/identity/suite.hpp"
#include "symbolic/print.hpp"

#include <optional>
#include <set>
#include <utility>
#include <string>

namespace mathc::proofs {

template <class Backend>
struct sides {
  typename Backend::value lhs, rhs;
  std::optional<typename Backend::value> given_lhs, given_rhs;
};

/// A mismatch of shapes is an error at the two sides `p` and `q` it is between.
template <class Value>
void same_shape(const Value& a, const Value& b, const char* what, const lang::expr& p, const lang::expr& q) {
  if (a.rows != b.rows || a.cols != b.cols)
    throw error(std::string(what) + " have different shapes: " + lang::shape_of(a) + " and " + lang::shape_of(b),
                merge(p.span, q.span));
}

/// The names that `id`'s condition uses (with `with_sides`, its two sides too), directly or through the bindings
/// they use: the `let`s worth evaluating. One that is not used can neither fail nor cost anything.
std::set<std::string> names_used(const identity& id, bool with_sides);

/// Binds `id`'s scope in `env`: every input, by `input(b, k)` for the k-th input binding `b`, and each `let`
/// that `wanted` accepts (by name), evaluated by `eval` in declaration order.
template <class Backend, class Input, class Wanted>
void bind_scope(const identity& id, lang::evaluator<Backend>& eval, lang::scope<typename Backend::value>& env,
                Input& input, Wanted wanted) {
  std::size_t k = 0;
  for (const auto& b : id.scope) {
    if (b->from == binding::source::input) env.variables[b->name] = input(*b, k++);
    else if (wanted(b->name)) env.variables[b->name] = eval.evaluate(*b->value);
  }
}

/// The two sides of `id`'s condition evaluated with `backend`, and only the bindings they use: a `let` the
/// condition does not need can neither fail nor cost anything there. Nullopt without a condition.
template <class Backend, class Input>
std::optional<std::pair<typename Backend::value, typename Backend::value>> evaluate_condition(Backend& backend,
                                                                                            const identity& id,
                                                                                            Input input) {
  if (!id.given_lhs) return std::nullopt;
  lang::scope<typename Backend::value> env;
  env.mode = id.mode;
  env.functions = id.functions;
  lang::evaluator<Backend> eval(backend, env);
  std::set<std::string> const used = names_used(id, false);
  bind_scope(id, eval, env, input, [&](const std::string& name) { return used.count(name) != 0; });
  auto out = std::pair{eval.evaluate(*id.given_lhs), eval.evaluate(*id.given_rhs)};
  same_shape(out.first, out.second, "the condition's sides", *id.given_lhs, *id.given_rhs);
  return out;
}

/// Evaluates `id` with `backend`, and only the `let`s it uses; `input(b, k)` gives the value of the k-th input
/// binding `b`.
template <class Backend, class Input>
sides<Backend> evaluate_sides(Backend& backend, const identity& id, Input input) {
  lang::scope<typename Backend::value> env;
  env.mode = id.mode;
  env.functions = id.functions;
  lang::evaluator<Backend> eval(backend, env);
  std::set<std::string> const used = names_used(id, true);
  bind_scope(id, eval, env, input, [&](const std::string& name) { return used.count(name) != 0; });
  sides<Backend> out{eval.evaluate(*id.lhs), eval.evaluate(*id.rhs), std::nullopt, std::nullopt};
  if (id.given_lhs) {
    out.given_lhs = eval.evaluate(*id.given_lhs);
    out.given_rhs = eval.evaluate(*id.given_rhs);
  }
  same_shape(out.lhs, out.rhs, "the identity's sides", *id.lhs, *id.rhs);
  if (out.given_lhs) same_shape(*out.given_lhs, *out.given_rhs, "the condition's sides", *id.given_lhs, *id.given_rhs);
  // `P == Q and R == S`: each equation's sides, not only the joined ones, must have one shape.
  const lang::expr* p = id.given_lhs.get();
  const lang::expr* q = id.given_rhs.get();
  for (std::size_t k = 1; k < id.given_parts; ++k) {
    const auto& pj = std::get<lang::binary>(p->node);
    const auto& qj = std::get<lang::binary>(q->node);
    same_shape(eval.evaluate(*pj.rhs), eval.evaluate(*qj.rhs), "the sides of a condition after 'and'", *pj.rhs, *qj.rhs);
    p = pj.lhs.get();
    q = qj.lhs.get();
  }
  if (id.given_parts > 1)
    same_shape(eval.evaluate(*p), eval.evaluate(*q), "the sides of the condition's first equation", *p, *q);
  return out;
}

/// The inputs of `id` in declaration order: every expression printed about it orders its terms by them.
inline std::vector<sym::variable> variables_of(const identity& id) {
  std::vector<sym::variable> out;
  for (const auto& b : id.scope)
    if (b->from == binding::source::input) out.push_back({b->name, b->kind});
  return out;
}

/// The number of input bindings of `id`.
inline std::size_t input_count(const identity& id) {
  std::size_t n = 0;
  for (const auto& b : id.scope) n += b->from == binding::source::input;
  return n;
}

}  // namespace mathc::proofs

namespace mathc::proofs {

/// The names of the inputs that `id` uses, through its sides, its condition and the bindings they use.
std::vector<std::string> used_inputs(const identity& id);

}  // namespace mathc::proofs
