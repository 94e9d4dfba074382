// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/degree.cpp: degrees as (numerator, denominator) pairs, every element of a value over one common
// denominator, so that sums of elements (a product's, a norm's) cost nothing.
#include "proofs/degree.hpp"

#include "core/lang/builtins.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace mathc::proofs {
namespace {

struct degree {
  std::size_t num = 0, den = 0;
  bool scalar = true;  ///< a 1x1 value: then `^` is a power, not the Hamilton product
};

using bound = std::optional<degree>;

bound sum(bound a, bound b) {
  if (!a || !b) return std::nullopt;
  return degree{std::max(a->num + b->den, b->num + a->den), a->den + b->den, a->scalar && b->scalar};
}

bound product(bound a, bound b) {
  if (!a || !b) return std::nullopt;
  return degree{a->num + b->num, a->den + b->den, a->scalar && b->scalar};
}

// 1/(p/q) = q/p, and for a complex p = q*conj(p)/|p|^2: a numerator of degree den + num over one of 2*num.
bound reciprocal(bound a) {
  if (!a) return std::nullopt;
  return degree{a->den + a->num, 2 * a->num, a->scalar};
}

bound as_quaternion(bound a) {
  if (a) a->scalar = false;
  return a;
}

class degree_reader {
 public:
  explicit degree_reader(const identity& id) {
    for (const auto& b : id.scope)
      names_[b->name] = b->from == binding::source::input ? bound(degree{1, 0, lang::components(b->kind) == 1})
                                                          : read(*b->value);
  }

  bound read(const lang::expr& e) {
    return std::visit([&](const auto& node) { return read(node); }, e.node);
  }

 private:
  bound read(const lang::number&) { return degree{0, 0}; }
  bound read(const lang::name& n) {
    auto const it = names_.find(n.id);
    if (it != names_.end()) return it->second;
    return degree{0, 0, n.id != "x0"};  // a constant: pi, x0, i
  }
  bound read(const lang::unary& u) { return read(*u.operand); }
  bound read(const lang::conjugate& c) { return read(*c.operand); }
  bound read(const lang::range&) { return degree{0, 0}; }

  bound read(const lang::matrix& m) {
    bound out = degree{0, 0};
    std::size_t items = 0;
    for (const auto& row : m.rows)
      for (const auto& item : row) out = sum(out, read(*item)), ++items;  // a common denominator for all elements
    return items == 1 ? out : as_quaternion(out);
  }

  /// A left-deep chain along its spine by a loop, as the evaluator walks it: it is as deep as it is long.
  bound read(const lang::binary& top) {
    std::vector<const lang::binary*> spine{&top};
    while (const auto* b = std::get_if<lang::binary>(&spine.back()->lhs->node)) spine.push_back(b);
    bound acc = read(*spine.back()->lhs);
    for (std::size_t k = spine.size(); k-- > 0;) acc = apply(*spine[k], acc, read(*spine[k]->rhs));
    return acc;
  }

  bound apply(const lang::binary& b, const bound& lhs, const bound& rhs) {
    switch (b.op) {
      case lang::binary_op::add:
      case lang::binary_op::subtract:
      case lang::binary_op::equal: return sum(lhs, rhs);
      case lang::binary_op::concat: return as_quaternion(sum(lhs, rhs));
      case lang::binary_op::multiply: return product(lhs, rhs);
      case lang::binary_op::divide: return product(lhs, reciprocal(rhs));
      case lang::binary_op::power: {
        if (!lhs || !rhs) return std::nullopt;
        if (!lhs->scalar && !rhs->scalar) return product(lhs, rhs);  // the Hamilton product
        // A scalar power: bounded only for a constant integer exponent, written as a number (or its negation).
        std::optional<double> k;
        if (const auto* n = std::get_if<lang::number>(&b.rhs->node); n && !n->imaginary) k = n->value;
        if (const auto* u = std::get_if<lang::unary>(&b.rhs->node); u && u->op == lang::unary_op::negate)
          if (const auto* n = std::get_if<lang::number>(&u->operand->node); n && !n->imaginary) k = -n->value;
        if (!k || *k != static_cast<long>(*k) || std::abs(*k) > 64 || !lhs->scalar) {
          if (lhs->num == 0 && lhs->den == 0 && rhs->num == 0 && rhs->den == 0) return degree{0, 0, lhs->scalar};
          return std::nullopt;  // k^y, k^0.5: not rational in the inputs
        }
        auto const n = static_cast<std::size_t>(std::abs(*k));
        degree const d{lhs->num * n, lhs->den * n, true};
        return *k < 0 ? reciprocal(d) : bound(d);
      }
    }
    return std::nullopt;
  }

  bound read(const lang::call& c) {
    if (auto it = names_.find(c.callee); it != names_.end()) {  // an index: one element, or several for a range
      bool const one = c.args.size() == 1 && !std::holds_alternative<lang::range>(c.args[0]->node);
      bound d = it->second;
      if (d) d->scalar = one;
      return d;
    }
    auto const f = lang::find_builtin(c.callee);
    if (!f || c.args.empty()) return std::nullopt;
    bound const x = read(*c.args[0]);
    switch (f->id) {
      case lang::builtin::cconj:
      case lang::builtin::real:
      case lang::builtin::imag: return x;
      case lang::builtin::sumsq: {
        bound d = product(x, x);
        if (d) d->scalar = true;
        return d;
      }
      case lang::builtin::det:
        // A complex quaternion's det has degree 2 in it; a matrix's, its size times that: no bound is read here.
        return std::nullopt;
      case lang::builtin::dot: {
        if (c.args.size() != 2) return std::nullopt;
        bound d = product(x, read(*c.args[1]));
        if (d) d->scalar = true;
        return d;
      }
      case lang::builtin::qinv:
      case lang::builtin::cinv: {
        // U°/sumsq(U) for a real quaternion. The complex ones are qinv(det(A))^(Ai° - i*Ar°) (default) and
        // qinv(Ar) - i*(qinv(Ar)^Ai^qinv(Ar)) (dual): the inverse plus a product of three factors bounds both.
        bound const inverse = product(x, reciprocal(product(x, x)));
        return sum(inverse, product(product(inverse, x), inverse));
      }
      default: return std::nullopt;
    }
  }

  std::map<std::string, bound> names_;
};

}  // namespace

std::optional<std::size_t> numerator_degree_bound(const identity& id) {
  // Loaded functions and rebound operators are not read: they could be anything.
  if (id.functions && !id.functions->empty()) return std::nullopt;
  degree_reader reader(id);
  bound const d = sum(reader.read(*id.lhs), reader.read(*id.rhs));
  if (!d) return std::nullopt;
  return d->num;
}

}  // namespace mathc::proofs
