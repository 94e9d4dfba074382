// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/ast.cpp: the S-expression dump of a syntax tree, for tests and `--dump`, and its destruction;
// both walk the tree without recursion.
#include "core/lang/ast.hpp"

#include <cstdio>
#include <initializer_list>
#include <utility>
#include <vector>

namespace mathc::lang {

namespace {

/// The source spelling of an operator, which is also its name in a dump.
const char* spelling(binary_op op) {
  switch (op) {
    case binary_op::equal: return "==";
    case binary_op::concat: return "<->";
    case binary_op::add: return "+";
    case binary_op::subtract: return "-";
    case binary_op::multiply: return "*";
    case binary_op::divide: return "/";
    case binary_op::power: return "^";
  }
  return "?";
}

std::string format_number(const number& n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", n.value);
  return n.imaginary ? std::string(buf) + "i" : std::string(buf);
}

/// A step of the dump: an expression to dump, or text to append when `e` is null.
struct step {
  const expr* e;
  const char* text;
};

/// Appends `root`'s dump to `out`. Uses an explicit stack instead of recursion, since a chain `1+1+...` is
/// as deep as it is long.
void dump_to(const expr& root, std::string& out) {
  std::vector<step> pending{{&root, nullptr}};
  std::vector<step> later;  // the current node's remaining steps in reading order, pushed reversed
  while (!pending.empty()) {
    step const s = pending.back();
    pending.pop_back();
    if (!s.e) {
      out += s.text;
      continue;
    }
    later.clear();
    struct visitor {
      std::string& out;
      std::vector<step>& later;
      /// `(head`, then ` item` for each item, then `)`.
      void list(const std::string& head, std::initializer_list<const expr*> items) {
        out += '(';
        out += head;
        for (const expr* item : items) argument(item);
        later.push_back({nullptr, ")"});
      }
      void argument(const expr* item) {
        later.push_back({nullptr, " "});
        later.push_back({item, nullptr});
      }
      void operator()(const number& n) { out += format_number(n); }
      void operator()(const name& n) { out += n.id; }
      void operator()(const unary& u) { list(u.op == unary_op::negate ? "neg" : "pos", {u.operand.get()}); }
      void operator()(const binary& b) { list(spelling(b.op), {b.lhs.get(), b.rhs.get()}); }
      void operator()(const conjugate& c) { list("°", {c.operand.get()}); }
      void operator()(const range& r) { list(":", {r.first.get(), r.last.get()}); }
      void operator()(const call& c) {
        out += '(';
        out += c.callee;
        for (const auto& arg : c.args) argument(arg.get());
        later.push_back({nullptr, ")"});
      }
      void operator()(const matrix& m) {
        out += '[';
        for (std::size_t r = 0; r < m.rows.size(); ++r) {
          if (r > 0) later.push_back({nullptr, "; "});
          for (std::size_t c = 0; c < m.rows[r].size(); ++c) {
            if (c > 0) later.push_back({nullptr, " "});
            later.push_back({m.rows[r][c].get(), nullptr});
          }
        }
        later.push_back({nullptr, "]"});
      }
    };
    std::visit(visitor{out, later}, s.e->node);
    pending.insert(pending.end(), later.rbegin(), later.rend());
  }
}

/// Pushes the children of `e` onto the stack `top` (linked through expr::doomed_next), leaving `e` a leaf.
void detach_children(expr& e, expr_ptr& top) {
  auto push = [&top](expr_ptr& child) {
    if (!child) return;
    child->doomed_next = std::move(top);
    top = std::move(child);
  };
  struct visitor {
    decltype(push)& to_stack;
    void operator()(number&) {}
    void operator()(name&) {}
    void operator()(unary& u) { to_stack(u.operand); }
    void operator()(binary& b) {
      to_stack(b.lhs);
      to_stack(b.rhs);
    }
    void operator()(conjugate& c) { to_stack(c.operand); }
    void operator()(range& r) {
      to_stack(r.first);
      to_stack(r.last);
    }
    void operator()(call& c) {
      for (auto& arg : c.args) to_stack(arg);
    }
    void operator()(matrix& m) {
      for (auto& row : m.rows)
        for (auto& element : row) to_stack(element);
    }
  };
  std::visit(visitor{push}, e.node);
}

}  // namespace

expr::~expr() {
  expr_ptr top = std::move(doomed_next);
  detach_children(*this, top);
  while (top) {
    expr_ptr e = std::move(top);
    top = std::move(e->doomed_next);
    // Once its children are on the stack, destroying `e` frees only its own storage.
    detach_children(*e, top);
  }
}

std::string dump(const expr& e) {
  std::string out;
  dump_to(e, out);
  return out;
}

std::string dump(const statement& s) {
  struct visitor {
    std::string operator()(const expression_statement& x) { return dump(*x.value); }
    std::string operator()(const assignment& a) {
      std::string target = a.target;
      if (!a.indices.empty()) {
        target = "(" + a.target;
        for (const auto& index : a.indices) target += " " + dump(*index);
        target += ")";
      }
      return "(= " + target + " " + dump(*a.value) + ")";
    }
    std::string operator()(const multi_assignment& m) {
      std::string targets = "[";
      for (std::size_t i = 0; i < m.targets.size(); ++i) targets += (i > 0 ? " " : "") + m.targets[i];
      return "(= " + targets + "] " + dump(*m.value) + ")";
    }
    std::string operator()(const function_statement& f) {
      const function_definition& d = *f.definition;
      auto list = [](const std::vector<std::string>& names) {
        std::string out;
        for (std::size_t i = 0; i < names.size(); ++i) out += (i > 0 ? " " : "") + names[i];
        return out;
      };
      std::string out = "(function [" + list(d.outputs) + "] " + d.name + " (" + list(d.params) + ") (";
      for (std::size_t i = 0; i < d.body.size(); ++i) out += (i > 0 ? " " : "") + dump(d.body[i]);
      return out + "))";
    }
  };
  std::string out = std::visit(visitor{}, s.node);
  return s.silent ? out + ";" : out;
}

}  // namespace mathc::lang
