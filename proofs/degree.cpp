// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/degree.cpp: degrees as (numerator, denominator) pairs, every element of a value over one common
// denominator, so that sums of elements (a product's, a norm's) cost nothing.
#include "proofs/degree.hpp"

#include "core/lang/builtins.hpp"

#include <algorithm>
#include <map>
#include <string>

namespace mathc::proofs {
namespace {

struct degree {
  std::size_t num = 0, den = 0;
};

using bound = std::optional<degree>;

bound sum(bound a, bound b) {
  if (!a || !b) return std::nullopt;
  return degree{std::max(a->num + b->den, b->num + a->den), a->den + b->den};
}

bound product(bound a, bound b) {
  if (!a || !b) return std::nullopt;
  return degree{a->num + b->num, a->den + b->den};
}

bound reciprocal(bound a) {
  if (!a) return std::nullopt;
  return degree{a->den, a->num};
}

class degree_reader {
 public:
  explicit degree_reader(const identity& id) {
    for (const auto& b : id.scope)
      names_[b->name] = b->from == binding::source::input ? bound(degree{1, 0}) : read(*b->value);
  }

  bound read(const lang::expr& e) {
    return std::visit([&](const auto& node) { return read(node); }, e.node);
  }

 private:
  bound read(const lang::number&) { return degree{0, 0}; }
  bound read(const lang::name& n) {
    auto const it = names_.find(n.id);
    if (it != names_.end()) return it->second;
    return degree{0, 0};  // a constant: pi, x0, i
  }
  bound read(const lang::unary& u) { return read(*u.operand); }
  bound read(const lang::conjugate& c) { return read(*c.operand); }
  bound read(const lang::range&) { return degree{0, 0}; }

  bound read(const lang::matrix& m) {
    bound out = degree{0, 0};
    for (const auto& row : m.rows)
      for (const auto& item : row) out = sum(out, read(*item));  // a common denominator for all elements
    return out;
  }

  bound read(const lang::binary& b) {
    bound const lhs = read(*b.lhs), rhs = read(*b.rhs);
    switch (b.op) {
      case lang::binary_op::add:
      case lang::binary_op::subtract:
      case lang::binary_op::concat:
      case lang::binary_op::equal: return sum(lhs, rhs);
      case lang::binary_op::multiply: return product(lhs, rhs);
      case lang::binary_op::divide: return product(lhs, reciprocal(rhs));
      case lang::binary_op::power: {
        // A scalar power with a constant integer exponent; between quaternions `^` is a product.
        if (const auto* n = std::get_if<lang::number>(&b.rhs->node); n && !n->imaginary && rhs && rhs->num == 0) {
          double const k = n->value;
          if (!lhs || k != static_cast<long>(k) || k < 0 || k > 64) return std::nullopt;
          return degree{lhs->num * static_cast<std::size_t>(k), lhs->den * static_cast<std::size_t>(k)};
        }
        return product(lhs, rhs);
      }
    }
    return std::nullopt;
  }

  bound read(const lang::call& c) {
    if (auto it = names_.find(c.callee); it != names_.end()) return it->second;  // an index
    auto const f = lang::find_builtin(c.callee);
    if (!f || c.args.empty()) return std::nullopt;
    bound const x = read(*c.args[0]);
    switch (f->id) {
      case lang::builtin::cconj:
      case lang::builtin::real:
      case lang::builtin::imag: return x;
      case lang::builtin::sumsq:
      case lang::builtin::det: return product(x, x);
      case lang::builtin::dot: return c.args.size() == 2 ? product(x, read(*c.args[1])) : std::nullopt;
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
