// SPDX-License-Identifier: GPL-2.0-or-later
// tests/fuzz/fuzz_engine.cpp: a libFuzzer target for the decision engine. The bytes are not text: they are a
// stream of choices from which a well-formed suite is built (inputs of the four kinds, `let`s and fixed values,
// `mode dual`, identities with `given` conditions, and optionally a definitions file of user functions and
// rebindings, a variant), so that nearly every input reaches the engine. Each identity is then decided in this
// process by the stages a runner's worker runs (proofs/run/runner.cpp): the trials and the exact check of a failing
// one (gather), the provisional verdict, the proof, the exact random points, the judge; then the result goes
// through the worker's wire format and the reports' formatting, and a counterexample is replayed from its token.
// Budgets are small (few trials, a low max_terms), and nothing forks.
//
// Any exception that is a mathc::error is an answer; anything else (a crash, a sanitizer report, another
// exception, a hang) is a finding. With MATHC_FUZZ_ENGINE_LOG=FILE, results that look wrong but do not crash
// (an identity built by sound rewriting refuted, a proof and a counterexample that disagree, a result that the
// wire format does not carry whole, a replayed counterexample that no longer refutes) are appended to FILE with
// their suite. MATHC_FUZZ_ENGINE_PRINT=1 prints each suite, the time of each stage and each verdict to stderr (to read
// a reproducer); MATHC_FUZZ_ENGINE_SUITE=FILE.mcv (with MATHC_FUZZ_ENGINE_DEFINITIONS=FILE) decides that suite
// instead of a generated one, to reduce a finding by hand: `MATHC_FUZZ_ENGINE_SUITE=x.mcv fuzz_engine /dev/null`.
#include "cli/evidence_text.hpp"
#include "core/lang/definitions.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/lang/error.hpp"
#include "proofs/exact/exact_points.hpp"
#include "proofs/gather/gather.hpp"
#include "proofs/judge/judge.hpp"
#include "proofs/identity/options.hpp"
#include "proofs/prove/prove.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/judge/verdict.hpp"
#include "proofs/run/wire.hpp"

#include <cxxabi.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <typeinfo>
#include <vector>

namespace {

using namespace mathc;

// ---------------------------------------------------------------------------------------------------------------
// The choice stream. Exhausted, every choice is 0: option 0 is always the simplest (a leaf, no more lines), so a
// short input is a small suite and generation always ends.

class choices {
 public:
  choices(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  unsigned byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  /// 0 .. n-1 (n <= 256).
  unsigned pick(unsigned n) { return n <= 1 ? 0 : byte() % n; }
  /// With probability about num/den; false once exhausted, and for a 0 byte (libFuzzer's inputs have many).
  bool chance(unsigned num, unsigned den) { return pos_ < size_ && pick(den) >= den - num; }
  bool exhausted() const { return pos_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

// ---------------------------------------------------------------------------------------------------------------
// Expressions: a small typed tree, printed fully parenthesised, so that the sides can be rewritten soundly.

enum class ty { real, complex, quat, cquat };

struct node;
using node_ptr = std::shared_ptr<const node>;
struct node {
  enum class form { leaf, binary, negate, conj, call, concat, row, index } kind = form::leaf;
  ty type = ty::real;
  std::string text;  ///< a leaf's text, an operator, a callee, an indexed name
  std::vector<node_ptr> kids;
};

node_ptr make(node::form k, ty t, std::string text, std::vector<node_ptr> kids = {}) {
  auto n = std::make_shared<node>();
  n->kind = k;
  n->type = t;
  n->text = std::move(text);
  n->kids = std::move(kids);
  return n;
}
node_ptr leaf(ty t, std::string text) { return make(node::form::leaf, t, std::move(text)); }
node_ptr binary(ty t, const char* op, node_ptr a, node_ptr b) { return make(node::form::binary, t, op, {a, b}); }
node_ptr call(ty t, std::string f, std::vector<node_ptr> args) { return make(node::form::call, t, std::move(f), std::move(args)); }
node_ptr negate(node_ptr a) { return make(node::form::negate, a->type, "-", {a}); }
node_ptr conj(node_ptr a, const char* mark = "°") { return make(node::form::conj, a->type, mark, {a}); }

std::string print(const node& n) {
  auto kid = [&](std::size_t k) { return print(*n.kids[k]); };
  auto list = [&] {
    std::string out;
    for (std::size_t k = 0; k < n.kids.size(); ++k) out += (k ? ", " : "") + kid(k);
    return out;
  };
  switch (n.kind) {
    case node::form::leaf: return n.text;
    case node::form::binary: return "(" + kid(0) + " " + n.text + " " + kid(1) + ")";
    case node::form::negate: return "(-" + kid(0) + ")";
    case node::form::conj: return "(" + kid(0) + ")" + n.text;
    case node::form::call: return n.text + "(" + list() + ")";
    case node::form::concat: return "(" + kid(0) + " <-> " + kid(1) + ")";
    case node::form::row: return "[" + list() + "]";
    case node::form::index: return n.text + "(" + kid(0) + ")";
  }
  return "";
}

bool is_scalar(ty t) { return t == ty::real || t == ty::complex; }
const char* kind_name(ty t) {
  switch (t) {
    case ty::real: return "real";
    case ty::complex: return "complex";
    case ty::quat: return "quat";
    case ty::cquat: return "cquat";
  }
  return "real";
}

struct named {
  std::string name;
  ty type;
  bool tainted = false;  ///< its value may not be of `type` (a value of another type was put in it)
};

/// A user function the expressions may call: its name, its parameters' types and its (first) output's.
struct function_sig {
  std::string name;
  std::vector<ty> params;
  ty result;
  bool tainted = false;  ///< its body may not give a `result`
};

// ---------------------------------------------------------------------------------------------------------------
// The generator.

constexpr int max_depth = 4;
constexpr int max_nodes = 14;  // per expression

class generator {
 public:
  explicit generator(choices& in) : in_(in) {}

  std::vector<named> scope;              ///< the names an expression may use
  std::vector<function_sig> functions;  ///< the user functions it may call

  /// An expression of type `t`, at most max_depth deep and max_nodes large, its exponents' product at most 8.
  node_ptr expression(ty t, int depth_limit = max_depth) {
    nodes_ = 0;
    power_budget_ = 8;
    return gen(t, max_depth - depth_limit);
  }

  /// Whether a node generated since the last clear may not be of its nominal type: then a rewrite that the types
  /// say is sound may not be.
  bool tainted = false;

  node_ptr gen(ty t, int depth) {
    // Now and then a value of another type: the shape errors are answers too.
    if (in_.chance(1, 64)) {
      ty const other = static_cast<ty>(in_.pick(4));
      tainted = tainted || other != t;
      t = other;
    }
    if (depth >= max_depth || nodes_ >= max_nodes || in_.exhausted()) return leaf_of(t);
    ++nodes_;
    switch (t) {
      case ty::real: return gen_real(depth + 1);
      case ty::complex: return gen_complex(depth + 1);
      case ty::quat: return gen_quat(depth + 1);
      case ty::cquat: return gen_cquat(depth + 1);
    }
    return leaf_of(t);
  }

  /// A leaf of type `t`: a name of that type in scope, or a constant.
  node_ptr leaf_of(ty t) {
    std::vector<const named*> fit;
    for (const auto& n : scope)
      if (n.type == t) fit.push_back(&n);
    unsigned const c = in_.pick(fit.empty() ? 2 : 5);
    if (!fit.empty() && c >= 2) {
      const named& n = *fit[in_.pick(static_cast<unsigned>(fit.size()))];
      tainted = tainted || n.tainted;
      return leaf(t, n.name);
    }
    if (c == 1 && t == ty::real) {
      // A component of a quaternion in scope.
      for (const auto& n : scope)
        if (n.type == ty::quat && in_.chance(1, 2)) return index_of(n, ty::real);
    }
    return constant(t);
  }

  node_ptr constant(ty t) {
    static const char* const reals[] = {"1", "2", "0", "3", "(-1)", "(1/2)", "pi", "0.5", "(-2)", "7",
                                        "(1/3)", "10", "1e3", "1e-3", "(-3/4)", "2.5"};
    static const char* const complexes[] = {"1i", "(1+2i)", "(2-1i)", "(-3i)", "(0.5+0.5i)", "(1-1i)"};
    static const char* const quats[] = {"x0", "[1, 2, 3, 4]", "[0, 1, 0, 0]", "[0, 0, 1, 0]", "[0, 0, 0, 1]",
                                        "[0, 0, 0, 0]", "[2, -1, 0, 3]", "[1, 1, 1, 1]", "[0.5, 0, -0.5, 2]"};
    static const char* const cquats[] = {"[1+2i, 0, 1i, 3]", "[0, 1i, 0, 0]", "[1, 1i, 0, 0]", "(x0 + 1i*[0, 1, 0, 0])",
                                         "[1i, 2, -1i, 0.5]", "[0, 0, 0, 0]"};
    switch (t) {
      case ty::real: return leaf(t, reals[in_.pick(std::size(reals))]);
      case ty::complex: return leaf(t, complexes[in_.pick(std::size(complexes))]);
      case ty::quat: return leaf(t, quats[in_.pick(std::size(quats))]);
      case ty::cquat: return leaf(t, cquats[in_.pick(std::size(cquats))]);
    }
    return leaf(t, "1");
  }

  /// `U(2)`, `A(0)`; now and then an index out of range or not an integer (an error).
  node_ptr index_of(const named& n, ty result) {
    static const char* const indices[] = {"0", "1", "2", "3", "0", "1", "2", "3", "4", "(1/2)", "(-1)"};
    unsigned const k = in_.pick(64) == 0 ? 8 + in_.pick(3) : in_.pick(4);
    return make(node::form::index, result, n.name, {leaf(ty::real, indices[k])});
  }

  /// An exponent: a small constant, within the budget; rarely an expression with inputs in it.
  node_ptr exponent(int depth) {
    static const char* const small[] = {"2", "(-1)", "0", "1", "(1/2)", "3", "(-2)", "4", "(3/2)", "0.5"};
    static const int weight[] = {2, 1, 0, 1, 1, 3, 2, 4, 2, 1};
    if (in_.chance(1, 16) && power_budget_ >= 2) {
      power_budget_ = 1;
      return gen(ty::real, std::max(depth, max_depth - 1));
    }
    unsigned k = in_.pick(std::size(small));
    if (weight[k] > power_budget_) k = 3;  // `1`
    power_budget_ /= std::max(weight[k], 1);
    return leaf(ty::real, small[k]);
  }

  node_ptr user_call(ty t, int depth) {
    std::vector<const function_sig*> fit;
    for (const auto& f : functions)
      if (f.result == t) fit.push_back(&f);
    if (fit.empty()) return nullptr;
    const function_sig& f = *fit[in_.pick(static_cast<unsigned>(fit.size()))];
    tainted = tainted || f.tainted;
    std::vector<node_ptr> args;
    for (ty p : f.params) args.push_back(gen(p, depth));
    return call(t, f.name, std::move(args));
  }

  node_ptr gen_real(int d) {
    switch (in_.pick(22)) {
      case 0: return leaf_of(ty::real);
      case 1: return binary(ty::real, "+", gen(ty::real, d), gen(ty::real, d));
      case 2: return binary(ty::real, "-", gen(ty::real, d), gen(ty::real, d));
      case 3: return binary(ty::real, "*", gen(ty::real, d), gen(ty::real, d));
      case 4: return binary(ty::real, "/", gen(ty::real, d), gen(ty::real, d));
      case 5: return negate(gen(ty::real, d));
      case 6: {
        auto base = gen(ty::real, d), e = exponent(d);
        // A negative base to a fractional power is complex: a "real" that may not be.
        if (e->kind != node::form::leaf || e->text.find_first_of("/.") != std::string::npos) tainted = true;
        return binary(ty::real, "^", base, e);
      }
      case 7: return call(ty::real, "sumsq", {gen(in_.chance(1, 3) ? ty::cquat : ty::quat, d)});
      case 8: return call(ty::real, "dot", [&] { auto a = gen(ty::quat, d); return std::vector{a, gen(ty::quat, d)}; }());
      case 9: return call(ty::real, "abs", {gen(in_.chance(1, 2) ? ty::complex : ty::real, d)});
      case 10: return call(ty::real, in_.chance(1, 2) ? "real" : "imag", {gen(ty::complex, d)});
      case 11: return call(ty::real, "sqrt", {gen(ty::real, d)});
      case 12: return call(ty::real, in_.chance(1, 2) ? "cos" : "sin", {gen(ty::real, d)});
      case 13: {
        auto a = gen(ty::real, d), b = gen(ty::real, d);
        return call(ty::real, "heronf", {a, b, gen(ty::real, d)});
      }
      case 14: return call(ty::real, "unitV", {gen(ty::real, d)});
      case 15:
      case 16:
        for (const auto& n : scope)
          if (n.type == ty::quat && in_.chance(1, 2)) return index_of(n, ty::real);
        return leaf_of(ty::real);
      case 17:
        if (auto c = user_call(ty::real, d)) return c;
        return leaf_of(ty::real);
      case 18: return call(ty::real, "det", {gen(ty::quat, d)});  // a 4-vector's: not a scalar, a shape error
      default: return leaf_of(ty::real);
    }
  }

  node_ptr gen_complex(int d) {
    switch (in_.pick(16)) {
      case 0: return leaf_of(ty::complex);
      case 1: return binary(ty::complex, "+", gen(ty::complex, d), gen(ty::complex, d));
      case 2: return binary(ty::complex, "-", gen(ty::complex, d), gen(ty::real, d));
      case 3: return binary(ty::complex, "*", gen(ty::complex, d), gen(ty::complex, d));
      case 4: return binary(ty::complex, "/", gen(ty::complex, d), gen(ty::complex, d));
      case 5: return negate(gen(ty::complex, d));
      case 6: return binary(ty::complex, "^", gen(ty::complex, d), exponent(d));
      case 7: return call(ty::complex, "cj", {gen(ty::complex, d)});
      case 8: return call(ty::complex, "sqrt", {gen(ty::complex, d)});
      case 9: return call(ty::complex, "dot", [&] { auto a = gen(ty::cquat, d); return std::vector{a, gen(ty::cquat, d)}; }());
      case 10:
        for (const auto& n : scope)
          if (n.type == ty::cquat && in_.chance(1, 2)) return index_of(n, ty::complex);
        return leaf_of(ty::complex);
      case 11: return binary(ty::complex, "+", gen(ty::real, d), binary(ty::complex, "*", leaf(ty::complex, "1i"), gen(ty::real, d)));
      case 12:
        if (auto c = user_call(ty::complex, d)) return c;
        return leaf_of(ty::complex);
      case 13: return call(ty::complex, in_.chance(1, 2) ? "cos" : "unitV", {gen(ty::complex, d)});
      default: return leaf_of(ty::complex);
    }
  }

  node_ptr gen_quat(int d) {
    switch (in_.pick(30)) {
      case 0: return leaf_of(ty::quat);
      case 1: return binary(ty::quat, "+", gen(ty::quat, d), gen(ty::quat, d));
      case 2: return binary(ty::quat, "-", gen(ty::quat, d), gen(ty::quat, d));
      case 3:
      case 4: return binary(ty::quat, "*", gen(ty::quat, d), gen(ty::quat, d));
      case 5:
      case 6: return binary(ty::quat, "^", gen(ty::quat, d), gen(ty::quat, d));
      case 7: return binary(ty::quat, "*", gen(ty::real, d), gen(ty::quat, d));
      case 8: return binary(ty::quat, "*", gen(ty::quat, d), gen(ty::real, d));
      case 9: return binary(ty::quat, "/", gen(ty::quat, d), gen(ty::real, d));
      case 10: return negate(gen(ty::quat, d));
      case 11: return conj(gen(ty::quat, d), in_.chance(1, 4) ? "'" : "°");
      case 12: return call(ty::quat, "qinv", {gen(ty::quat, d)});
      case 13: return call(ty::quat, "cinv", {gen(ty::quat, d)});
      case 14: return call(ty::quat, "unitV", {gen(ty::quat, d)});
      case 15: return call(ty::quat, in_.chance(1, 2) ? "real" : "imag", {gen(ty::cquat, d)});
      case 16: return call(ty::quat, "det", {gen(ty::cquat, d)});
      case 17: {
        // s <-> [a b c], or s <-> V(1:3)
        auto s = gen(ty::real, d);
        if (in_.chance(1, 2))
          for (const auto& n : scope)
            if (n.type == ty::quat)
              return make(node::form::concat, ty::quat, "",
                          {s, make(node::form::index, ty::quat, n.name, {leaf(ty::real, "1:3")})});
        auto a = gen(ty::real, d), b = gen(ty::real, d);
        return make(node::form::concat, ty::quat, "", {s, make(node::form::row, ty::quat, "", {a, b, gen(ty::real, d)})});
      }
      case 18: {
        auto a = gen(ty::real, d), b = gen(ty::real, d), c = gen(ty::real, d);
        return make(node::form::row, ty::quat, "", {a, b, c, gen(ty::real, d)});
      }
      case 19: return call(ty::quat, in_.chance(1, 2) ? "abs" : "cj", {gen(ty::quat, d)});
      case 20: return call(ty::quat, in_.chance(1, 2) ? "cos" : "sin", {gen(ty::quat, d)});
      case 21:
        if (auto c = user_call(ty::quat, d)) return c;
        return leaf_of(ty::quat);
      case 22: return call(ty::quat, "sqrt", {gen(ty::quat, d)});
      case 23: return binary(ty::quat, "*", leaf(ty::quat, "x0"), gen(ty::quat, d));
      default: return leaf_of(ty::quat);
    }
  }

  node_ptr gen_cquat(int d) {
    switch (in_.pick(22)) {
      case 0: return leaf_of(ty::cquat);
      case 1: return binary(ty::cquat, "+", gen(ty::cquat, d), gen(ty::cquat, d));
      case 2: return binary(ty::cquat, "-", gen(ty::cquat, d), gen(ty::quat, d));
      case 3: return binary(ty::cquat, "*", gen(ty::cquat, d), gen(ty::cquat, d));
      case 4:
      case 5: return binary(ty::cquat, "^", gen(ty::cquat, d), gen(ty::cquat, d));
      case 6: return binary(ty::cquat, "*", gen(ty::complex, d), gen(ty::cquat, d));
      case 7: return binary(ty::cquat, "/", gen(ty::cquat, d), gen(ty::complex, d));
      case 8: return negate(gen(ty::cquat, d));
      case 9: return conj(gen(ty::cquat, d));
      case 10: return call(ty::cquat, "cj", {gen(ty::cquat, d)});
      case 11:
      case 12: return call(ty::cquat, "qinv", {gen(ty::cquat, d)});
      case 13:
        return binary(ty::cquat, "+", gen(ty::quat, d), binary(ty::cquat, "*", leaf(ty::complex, "1i"), gen(ty::quat, d)));
      case 14: return binary(ty::cquat, "^", gen(ty::quat, d), gen(ty::cquat, d));
      case 15:
        if (auto c = user_call(ty::cquat, d)) return c;
        return leaf_of(ty::cquat);
      case 16: return call(ty::cquat, "unitV", {gen(ty::cquat, d)});
      default: return leaf_of(ty::cquat);
    }
  }

  // -------------------------------------------------------------------------------------------------------------
  // Sound rewrites: an identity LHS == rewrite(LHS) holds wherever both sides are defined (without a variant).

  /// `n` with one or more rewrites applied at nodes chosen by the stream.
  node_ptr rewrite(const node_ptr& n, int budget) {
    if (budget <= 0) return n;
    // Go into a kid, or rewrite here.
    if (!n->kids.empty() && n->kind != node::form::index && in_.chance(2, 3)) {
      auto copy = std::make_shared<node>(*n);
      std::size_t const k = in_.pick(static_cast<unsigned>(n->kids.size()));
      copy->kids[k] = rewrite(n->kids[k], budget);
      if (in_.chance(1, 3) && copy->kids.size() > 1) {
        std::size_t const other = (k + 1) % copy->kids.size();
        copy->kids[other] = rewrite(copy->kids[other], budget - 1);
      }
      return copy;
    }
    return rewrite_here(n);
  }

  node_ptr rewrite_here(const node_ptr& n) {
    const node& x = *n;
    ty const t = x.type;
    bool const real_quat = t == ty::quat;
    if (x.kind == node::form::binary && x.text == std::string("+")) return binary(t, "+", x.kids[1], x.kids[0]);
    if (x.kind == node::form::binary && x.text == std::string("-") && in_.chance(1, 2))
      return binary(t, "+", x.kids[0], binary(x.kids[1]->type, "*", leaf(ty::real, "(-1)"), x.kids[1]));
    if (x.kind == node::form::binary && x.text == std::string("*")) {
      ty const a = x.kids[0]->type, b = x.kids[1]->type;
      if (is_scalar(a) || is_scalar(b)) return binary(t, "*", x.kids[1], x.kids[0]);  // a scaling commutes
      if (a == ty::quat && b == ty::quat)  // the CB product's defining transform
        return binary(ty::quat, "^", binary(ty::quat, "*", leaf(ty::quat, "x0"), x.kids[1]),
                      binary(ty::quat, "*", x.kids[0], leaf(ty::quat, "x0")));
    }
    if (x.kind == node::form::binary && x.text == std::string("^") && !is_scalar(x.kids[0]->type) &&
        !is_scalar(x.kids[1]->type))
      return conj(binary(t, "^", conj(x.kids[1]), conj(x.kids[0])));  // (a^b)° = b°^a°
    if (x.kind == node::form::binary && x.text == std::string("^") && is_scalar(t) && x.kids[1]->text == "2")
      return binary(t, "*", x.kids[0], x.kids[0]);
    if (x.kind == node::form::binary && x.text == std::string("/") && is_scalar(x.kids[1]->type) && in_.chance(1, 2))
      return binary(t, "*", x.kids[0], binary(x.kids[1]->type, "^", x.kids[1], leaf(ty::real, "(-1)")));
    if (x.kind == node::form::call && x.text == "sumsq" && x.kids[0]->type == ty::quat)
      return call(ty::real, "dot", {x.kids[0], x.kids[0]});
    if (x.kind == node::form::call && x.text == "qinv" && x.kids[0]->type == ty::quat && real_quat)
      return binary(ty::quat, "/", conj(x.kids[0]), call(ty::real, "sumsq", {x.kids[0]}));
    if (x.kind == node::form::negate) return binary(t, "*", leaf(ty::real, "(-1)"), x.kids[0]);
    if (x.kind == node::form::binary && x.text == std::string("*") && t == ty::real &&
        x.kids[1]->kind == node::form::binary && x.kids[1]->text == std::string("+"))
      return binary(t, "+", binary(t, "*", x.kids[0], x.kids[1]->kids[0]), binary(t, "*", x.kids[0], x.kids[1]->kids[1]));
    switch (in_.pick(4)) {
      case 0: return is_scalar(t) ? binary(t, "+", n, leaf(ty::real, "0")) : conj(conj(n));
      case 1: return is_scalar(t) ? binary(t, "*", leaf(ty::real, "1"), n) : binary(t, "^", n, leaf(ty::quat, "x0"));
      case 2: return is_scalar(t) ? call(t, "cj", {call(t, "cj", {n})}) : binary(t, "^", leaf(ty::quat, "x0"), n);
      default: return binary(t, "-", binary(t, "+", n, n), n);
    }
  }

  /// `n` with one leaf replaced: usually no longer equal.
  node_ptr mutate(const node_ptr& n) {
    if (!n->kids.empty() && n->kind != node::form::index && in_.chance(3, 4)) {
      auto copy = std::make_shared<node>(*n);
      std::size_t const k = in_.pick(static_cast<unsigned>(n->kids.size()));
      copy->kids[k] = mutate(n->kids[k]);
      return copy;
    }
    return gen(n->type, max_depth - 1);
  }

 private:
  choices& in_;
  int nodes_ = 0;
  int power_budget_ = 8;
};

// ---------------------------------------------------------------------------------------------------------------
// The suite and its definitions.

struct generated {
  std::string suite, definitions;
  bool variant = false;  ///< the definitions rebind something: the rewrites need not be sound
  std::vector<bool> sound;  ///< per identity: its RHS is a sound rewrite of its LHS
};

/// The names each kind of input may take: their symbols (U0.., Ar0.., zr, zi) clash with nothing.
const char* const input_names[4][3] = {{"k", "m", "n"}, {"z", "w", "s"}, {"U", "V", "W"}, {"A", "B", "C"}};

ty pick_type(choices& in) {
  static const ty weighted[] = {ty::quat, ty::quat, ty::quat, ty::real, ty::cquat, ty::cquat, ty::complex, ty::quat};
  return weighted[in.pick(std::size(weighted))];
}

std::string definitions_text(choices& in, generator& g, std::vector<function_sig>& sigs, bool& variant) {
  std::string text;
  std::vector<named> const outer = g.scope;
  // Functions: f, then g, which may call f. Their bodies see only their parameters.
  unsigned const nfunctions = in.pick(3);
  for (unsigned f = 0; f < nfunctions; ++f) {
    function_sig sig{f == 0 ? "f" : "g", {}, pick_type(in)};
    unsigned const nparams = 1 + in.pick(2);
    static const char* const params[] = {"a", "b"};
    g.scope.clear();
    std::string head = "function ";
    bool const two_outputs = in.chance(1, 8);
    head += two_outputs ? "[y, y2] = " : "y = ";
    head += sig.name + "(";
    for (unsigned p = 0; p < nparams; ++p) {
      sig.params.push_back(pick_type(in));
      g.scope.push_back({params[p], sig.params.back()});
      head += (p ? ", " : "") + std::string(params[p]);
    }
    text += head + ")\n";
    if (in.chance(1, 6)) text += "  QuaternionMode(1)\n";
    g.tainted = false;
    if (in.chance(1, 2)) {
      ty const lt = pick_type(in);
      text += "  t = " + print(*g.expression(lt, 3)) + ";\n";
      g.scope.push_back({"t", lt, g.tainted});
    }
    if (!in.chance(1, 32)) text += "  y = " + print(*g.expression(sig.result, 3)) + ";\n";  // else: y never set
    sig.tainted = g.tainted;
    if (two_outputs) text += "  y2 = " + print(*g.expression(pick_type(in), 2)) + ";\n";
    text += "end\n";
    g.functions.push_back(sig);  // after its body: no recursion
    sigs.push_back(sig);
  }
  // Rebindings: a variant.
  struct target {
    const char* head;  ///< the rebinding's left side, after `rebind [mode]`
    std::vector<named> params;
    ty result;
  };
  static const target targets[] = {
      {"cinv(a)", {{"a", ty::quat}}, ty::quat},
      {"qinv(a : quat)", {{"a", ty::quat}}, ty::quat},
      {"qinv(a : cquat)", {{"a", ty::cquat}}, ty::cquat},
      {"a * b", {{"a", ty::quat}, {"b", ty::quat}}, ty::quat},
      {"a ^ b", {{"a", ty::quat}, {"b", ty::quat}}, ty::quat},
      {"a°", {{"a", ty::quat}}, ty::quat},
      {"sumsq(a : quat)", {{"a", ty::quat}}, ty::real},
      {"unitV(a : quat)", {{"a", ty::quat}}, ty::quat},
      {"det(a : cquat)", {{"a", ty::cquat}}, ty::quat},
      {"dot(a : quat, b : quat)", {{"a", ty::quat}, {"b", ty::quat}}, ty::real},
      {"sqrt(a : real)", {{"a", ty::real}}, ty::real},
      {"cj(a : cquat)", {{"a", ty::cquat}}, ty::cquat},
  };
  unsigned const nrebinds = in.chance(1, 3) ? 1 + in.pick(2) : 0;
  std::string rebinds;
  std::vector<unsigned> used;
  for (unsigned r = 0; r < nrebinds; ++r) {
    unsigned const k = in.pick(std::size(targets));
    if (std::find(used.begin(), used.end(), k) != used.end() && !in.chance(1, 8)) continue;  // else: a clash
    used.push_back(k);
    static const char* const modes[] = {"", "", "dual ", "default "};
    g.scope = targets[k].params;
    rebinds += std::string("rebind ") + modes[in.pick(4)] + targets[k].head + " = " +
               print(*g.expression(targets[k].result, 3)) + "\n";
  }
  g.scope = outer;
  if (!rebinds.empty()) {
    variant = true;
    text = "variant fuzz\n" + rebinds + text;
  }
  return text;
}

/// The two sides of a condition `P == Q`, mostly with inputs in P: a component, a norm, a scalar equation.
std::pair<node_ptr, node_ptr> condition(choices& in, generator& g) {
  std::vector<const named*> quats, cquats, reals;
  for (const auto& n : g.scope) {
    if (n.type == ty::quat) quats.push_back(&n);
    if (n.type == ty::cquat) cquats.push_back(&n);
    if (n.type == ty::real) reals.push_back(&n);
  }
  auto one = [&](const std::vector<const named*>& v) { return *v[in.pick(static_cast<unsigned>(v.size()))]; };
  switch (in.pick(7)) {
    case 1:
      if (!quats.empty()) return {g.index_of(one(quats), ty::real), g.constant(ty::real)};  // U(3) == 0
      break;
    case 2:
      if (!quats.empty()) return {call(ty::real, "sumsq", {leaf(ty::quat, one(quats).name)}), g.constant(ty::real)};
      break;
    case 3:
      if (!cquats.empty()) {
        std::string const a = one(cquats).name;
        return {call(ty::real, "sumsq", {call(ty::quat, "real", {leaf(ty::cquat, a)})}),
                call(ty::real, "sumsq", {call(ty::quat, "imag", {leaf(ty::cquat, a)})})};
      }
      break;
    case 4:
      if (!reals.empty()) return {leaf(ty::real, one(reals).name), g.expression(ty::real, 2)};  // k == ...
      break;
    case 5: {
      ty const t = in.chance(1, 2) ? ty::quat : ty::real;  // a quaternion equation, or an expression
      node_ptr const a = g.expression(t, 2);
      return {a, in.chance(1, 2) ? g.constant(t) : g.expression(t, 2)};
    }
    default: break;
  }
  node_ptr const a = g.expression(ty::real, 3);
  return {a, in.chance(1, 2) ? g.constant(ty::real) : g.expression(ty::real, 2)};
}

generated generate(choices& in) {
  generated out;
  generator g(in);
  std::vector<function_sig> sigs;
  if (in.chance(1, 3)) out.definitions = definitions_text(in, g, sigs, out.variant);
  g.functions = sigs;

  std::string text = "suite fuzz\n";
  // Inputs: one to four, of the four kinds.
  unsigned used[4] = {};
  unsigned const ninputs = 1 + in.pick(4);
  for (unsigned v = 0; v < ninputs; ++v) {
    ty const t = pick_type(in);
    unsigned const k = static_cast<unsigned>(t);
    if (used[k] == 3) continue;
    std::string const name = input_names[k][used[k]++];
    text += "vars " + name + " : " + kind_name(t) + "\n";
    g.scope.push_back({name, t});
  }
  // A fixed value: the same at every trial.
  if (in.chance(1, 6)) {
    ty const t = in.chance(1, 2) ? ty::real : ty::quat;
    std::vector<named> const inputs = g.scope;
    g.scope.clear();
    g.tainted = false;
    node_ptr const value = g.expression(t, 2);
    g.scope = inputs;
    text += "vars c = " + print(*value) + "\n";
    g.scope.push_back({"c", t, g.tainted});
  }
  // Derived inputs.
  static const char* const lets[] = {"q", "p"};
  unsigned const nlets = in.chance(1, 3) ? 1 + in.pick(2) : 0;
  for (unsigned l = 0; l < nlets; ++l) {
    ty const t = pick_type(in);
    g.tainted = false;
    text += std::string("let ") + lets[l] + " = " + print(*g.expression(t, 3)) + "\n";
    g.scope.push_back({lets[l], t, g.tainted});
  }
  // Identities: one or two, each perhaps in dual mode.
  unsigned const nids = 1 + (in.chance(1, 4) ? 1 : 0);
  for (unsigned n = 0; n < nids; ++n) {
    if (in.chance(1, 4)) text += in.chance(3, 4) ? "mode dual\n" : "mode default\n";
    ty const t = pick_type(in);
    g.tainted = false;
    node_ptr const lhs = g.expression(t);
    bool const typed = !g.tainted;  // every node of the LHS is of its nominal type
    node_ptr rhs;
    bool sound = false;
    switch (in.pick(6)) {
      case 0:
      case 1:
      case 2:
        rhs = g.rewrite(lhs, 1 + static_cast<int>(in.pick(3)));
        sound = typed;
        break;
      case 3: rhs = g.mutate(lhs); break;
      default: rhs = g.expression(t); break;
    }
    std::string line = std::string(in.chance(1, 2) ? "holds" : "fails") + " t" + std::to_string(n) + ": " +
                       print(*lhs) + " == " + print(*rhs);
    if (in.chance(1, 4)) {
      // A condition: a scalar equation (or a quaternion one), perhaps two.
      unsigned const parts = 1 + (in.chance(1, 4) ? 1 : 0);
      for (unsigned p = 0; p < parts; ++p) {
        auto [a, b] = condition(in, g);
        line += (p ? " and " : " given ") + print(*a) + " == " + print(*b);
      }
    }
    text += line + "\n";
    out.sound.push_back(sound && !out.variant);
  }
  out.suite = std::move(text);
  return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Deciding, as a worker does.

std::string demangled(const std::type_info& t) {
  int status = 0;
  char* name = abi::__cxa_demangle(t.name(), nullptr, nullptr, &status);
  std::string out = status == 0 && name ? name : t.name();
  std::free(name);
  return out;
}

const generated* current = nullptr;  // for the messages of a finding

void log_soft(const char* what, const proofs::result& r) {
  static const char* const path = std::getenv("MATHC_FUZZ_ENGINE_LOG");
  if (!path || !current) return;
  if (FILE* f = std::fopen(path, "a")) {
    std::fprintf(f, "=== %s: %s\n", what, cli::evidence_line(r).c_str());
    if (!current->definitions.empty()) std::fprintf(f, "--- definitions\n%s", current->definitions.c_str());
    std::fprintf(f, "--- suite\n%s\n", current->suite.c_str());
    std::fclose(f);
  }
}

bool const print_results = std::getenv("MATHC_FUZZ_ENGINE_PRINT") != nullptr;

void describe(const char* what, const proofs::result& r) {
  std::fprintf(stderr, "%s: %s (%zu trials, %zu skipped)%s%s\n", what, cli::evidence_line(r).c_str(), r.trials.run,
               r.trials.skipped, r.counter ? "\n    replay: " : "", r.counter ? r.counter->replay.c_str() : "");
}

/// The formatting a report applies to a result.
void format(const proofs::result& r) {
  (void)cli::evidence_line(r);
  (void)cli::message_of(r);
  (void)proofs::qualified_name(r);
  if (r.counter) {
    (void)cli::format_counterexample(*r.counter);
    (void)cli::format_sides(*r.counter);
    (void)cli::format_inputs(r.counter->inputs);
  }
  if (r.condition) (void)cli::shown_condition(r);
  if (r.diagnostic) (void)lang::render(*r.diagnostic);
}

/// With MATHC_FUZZ_ENGINE_PRINT, the seconds since the last call, after `stage`.
void lap(const char* stage) {
  static auto last = std::chrono::steady_clock::now();
  auto const now = std::chrono::steady_clock::now();
  if (print_results && stage)
    std::fprintf(stderr, "  %s: %.3f s\n", stage, std::chrono::duration<double>(now - last).count());
  last = now;
}

proofs::result decide(const proofs::identity& id, const proofs::run_options& options) {
  try {
    lap(nullptr);
    proofs::numeric_evidence ev = proofs::gather(id, options);
    lap("gather");
    if (options.replay) return proofs::judge(id, options, std::move(ev), std::nullopt, std::nullopt, 0);  // as a worker
    // The provisional verdict a worker sends before its proof, through the wire.
    proofs::result const provisional = proofs::judge(id, options, ev, std::nullopt, std::nullopt, 0);
    (void)proofs::deserialize(proofs::serialize(provisional));
    std::optional<proofs::proof> const pr = proofs::prove(id, options.max_terms);
    lap("prove");
    auto const points = proofs::draw_exact_points(id, options, ev, pr);
    lap("exact_points");
    return proofs::judge(id, options, std::move(ev), pr, points, 0);
  } catch (const error& e) {
    proofs::result r = proofs::failed(id, {proofs::failure::kind::evaluation, e.what(), {}}, 0);
    if (e.span()) r.diagnostic = lang::diagnostic_of(e, id.file);
    return r;
  }
}

void decide_all(const generated& g) {
  auto const file = std::make_shared<const lang::source_file>(lang::source_file{"<fuzz>.mcv", g.suite});
  proofs::suite s;
  try {
    s = proofs::parse_suite(file);
    if (!g.definitions.empty()) {
      auto const defs_file = std::make_shared<const lang::source_file>(
          lang::source_file{g.variant ? "<fuzz>.variant" : "<fuzz>.m", g.definitions});
      try {
        auto const defs = std::make_shared<const lang::definitions>(lang::parse_definitions(
            defs_file, g.variant ? lang::definitions_kind::variant : lang::definitions_kind::functions));
        proofs::add_definitions(s, defs);
      } catch (const error& e) {
        (void)lang::render(*defs_file, e);
        return;
      }
    }
    for (const auto& id : s.identities) proofs::check_names(id);
  } catch (const error& e) {
    (void)lang::render(*file, e);
    return;
  }

  for (std::size_t k = 0; k < s.identities.size(); ++k) {
    const proofs::identity& id = s.identities[k];
    proofs::run_options options;
    options.trials = 24;
    options.seed = 20261213;
    options.max_terms = 3000;
    proofs::result const r = decide(id, options);
    format(r);
    if (print_results) describe(id.name.c_str(), r);
    // The worker's wire: the runner reads back what the worker wrote.
    std::string const line = proofs::serialize(r);
    proofs::result const back = proofs::deserialize(line);
    if (proofs::serialize(back) != line) log_soft("WIRE (serialize . deserialize is not the identity)", r);
    if (r.failure && r.failure->what == proofs::failure::kind::proof_contradicted) log_soft("DISAGREE", r);
    if (k < g.sound.size() && g.sound[k] && (r.got == proofs::verdict::refuted || r.got == proofs::verdict::conditional))
      log_soft("ORACLE (a sound rewrite refuted)", r);
    // A counterexample replayed from its token, as `run --replay` does.
    if (r.counter && !r.counter->replay.empty()) {
      proofs::run_options replay = options;
      replay.replay = r.counter->replay;
      proofs::result const again = decide(id, replay);
      format(again);
      if (print_results) describe("  replayed", again);
      if (!id.given_lhs && r.got == proofs::verdict::refuted && again.got != proofs::verdict::refuted)
        log_soft("REPLAY (the counterexample's token does not refute)", again);
    }
  }
}

/// The text of the file at `path`, or "" when there is none.
std::string read_text(const char* path) {
  std::string out;
  if (!path) return out;
  if (FILE* f = std::fopen(path, "rb")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) out.append(buffer, n);
    std::fclose(f);
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // MATHC_FUZZ_ENGINE_SUITE=FILE (and MATHC_FUZZ_ENGINE_DEFINITIONS=FILE, a variant when it has a `variant`
  // line) decides that suite instead of a generated one: to reduce a finding by hand, as text.
  static const char* const suite_file = std::getenv("MATHC_FUZZ_ENGINE_SUITE");
  choices in(data, size);
  generated g;
  if (suite_file) {
    g.suite = read_text(suite_file);
    g.definitions = read_text(std::getenv("MATHC_FUZZ_ENGINE_DEFINITIONS"));
    g.variant = g.definitions.find("variant") != std::string::npos;
  } else {
    g = generate(in);
  }
  current = &g;
  if (print_results) {
    if (!g.definitions.empty()) std::fprintf(stderr, "--- definitions\n%s", g.definitions.c_str());
    std::fprintf(stderr, "--- suite\n%s", g.suite.c_str());
  }
  try {
    decide_all(g);
  } catch (const error&) {
    // an answer: a mathc::error out of the formatting or the wire
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_engine: an exception that is not a mathc::error: %s: %s\n--- definitions\n%s--- suite\n%s",
                 demangled(typeid(e)).c_str(), e.what(), g.definitions.c_str(), g.suite.c_str());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz_engine: an exception that is not a std::exception\n--- definitions\n%s--- suite\n%s",
                 g.definitions.c_str(), g.suite.c_str());
    std::abort();
  }
  current = nullptr;
  return 0;
}
