// SPDX-License-Identifier: GPL-2.0-or-later
#include "tests/proofs/mutants.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

namespace mathc::test {
namespace {

using proofs::binding;
using proofs::identity;

/// Bytes [offset, offset + length) of the suite text replaced by `text`.
struct edit {
  std::size_t offset, length;
  std::string text;
};

std::string slice(const identity& id, const lang::source_span& s) { return id.file->text.substr(s.offset, s.length); }

/// The statement of `id` with `e` applied.
std::string apply(const identity& id, const edit& e) {
  const std::string& t = id.file->text;
  auto piece = [&](std::size_t from, std::size_t to) {
    if (e.offset < from || e.offset + e.length > to) return t.substr(from, to - from);
    return t.substr(from, e.offset - from) + e.text + t.substr(e.offset + e.length, to - e.offset - e.length);
  };
  std::string out = piece(id.lhs->span.offset, id.rhs->span.end());
  if (id.given_lhs) out += " given " + piece(id.given_lhs->span.offset, id.given_rhs->span.end());
  return out;
}

bool names_binding(const identity& id, const std::string& name) {
  for (const auto& b : id.scope)
    if (b->name == name) return true;
  return false;
}

/// The edits of each kind that apply to the expression `e`, walked depth first.
void collect(const identity& id, const lang::expr& e, std::map<std::string, std::vector<edit>>& out) {
  const std::string& t = id.file->text;
  std::visit(
      [&](const auto& node) {
        using T = std::decay_t<decltype(node)>;
        if constexpr (std::is_same_v<T, lang::binary>) {
          std::size_t const from = node.lhs->span.end(), to = node.rhs->span.offset;
          std::size_t const op = t.find_first_of("+-*^", from);
          if (op < to) {
            char const c = t[op];
            if (c == '+' || c == '-') out["sign"].push_back({op, 1, c == '+' ? "-" : "+"});
            if (c == '*' || c == '^') {
              out["product"].push_back({op, 1, c == '*' ? "^" : "*"});
              std::size_t const begin = node.lhs->span.offset, end = node.rhs->span.end();
              out["swap"].push_back({begin, end - begin, slice(id, node.rhs->span) + t.substr(from, to - from) +
                                                             slice(id, node.lhs->span)});
            }
          }
          collect(id, *node.lhs, out);
          collect(id, *node.rhs, out);
        } else if constexpr (std::is_same_v<T, lang::conjugate>) {
          out["conjugate-"].push_back({node.operand->span.end(), e.span.end() - node.operand->span.end(), ""});
          collect(id, *node.operand, out);
        } else if constexpr (std::is_same_v<T, lang::name>) {
          if (names_binding(id, node.id)) out["conjugate+"].push_back({e.span.end(), 0, "°"});
        } else if constexpr (std::is_same_v<T, lang::call>) {
          bool const indexed = names_binding(id, node.callee) && node.args.size() == 1;
          if (indexed)
            if (const auto* n = std::get_if<lang::number>(&node.args[0]->node); n && !n->imaginary) {
              out["index"].push_back({node.args[0]->span.offset, node.args[0]->span.length,
                                      std::to_string((static_cast<int>(n->value) + 1) % 4)});
              return;  // an index is not a constant to shift
            }
          for (const auto& a : node.args) collect(id, *a, out);
        } else if constexpr (std::is_same_v<T, lang::number>) {
          // A constant moved by 1e-12: 0 becomes 1e-12, n becomes (n+1e-12), 2i becomes (2i+1e-12i).
          std::string const literal = slice(id, e.span);
          std::string const tiny = node.imaginary ? "1e-12i" : "1e-12";
          out["shift"].push_back({e.span.offset, e.span.length, node.value == 0 ? tiny : "(" + literal + "+" + tiny + ")"});
        } else if constexpr (std::is_same_v<T, lang::unary>) {
          collect(id, *node.operand, out);
        }
      },
      e.node);
}

/// A factor that a condition does not need: a component of the identity's first quaternion input, or a real one.
std::string spare_factor(const identity& id) {
  for (const auto& b : id.scope)
    if (b->from == binding::source::input && b->kind == lang::input_kind::quat) return b->name + "(1)";
  for (const auto& b : id.scope)
    if (b->from == binding::source::input && b->kind == lang::input_kind::real) return b->name;
  return {};
}

}  // namespace

std::shared_ptr<lang::source_file> read_suite_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return std::make_shared<lang::source_file>(lang::source_file{path.string(), text.str()});
}

std::vector<mutant> mutants_of(const proofs::suite& s, std::size_t per_identity) {
  std::vector<mutant> out;
  for (const auto& id : s.identities) {
    if (id.expected != proofs::expectation::holds) continue;
    std::map<std::string, std::vector<edit>> edits;
    collect(id, *id.lhs, edits);
    collect(id, *id.rhs, edits);
    if (edits["shift"].empty()) {  // no constant: the right side moved instead
      std::string const rhs = slice(id, id.rhs->span);
      edits["shift"].push_back({id.rhs->span.offset, id.rhs->span.length, "(" + rhs + ")*(1+1e-12)"});
    }
    std::reverse(edits["shift"].begin(), edits["shift"].end());  // the right side's constants first
    std::vector<mutant> mine;
    if (id.given_lhs) {
      mine.push_back({id.suite + "." + id.name, "ungiven", slice(id, {id.lhs->span.offset, id.rhs->span.end() - id.lhs->span.offset})});
      std::string const f = spare_factor(id);
      if (!f.empty())
        edits["weaken"].push_back({id.given_lhs->span.offset, id.given_rhs->span.end() - id.given_lhs->span.offset,
                                   "(" + slice(id, id.given_lhs->span) + ")*" + f + " == (" +
                                       slice(id, id.given_rhs->span) + ")*" + f});
    }
    // One of each kind in turn, so that every identity is mutated in several ways.
    for (std::size_t round = 0; mine.size() < per_identity; ++round) {
      bool any = false;
      for (const auto& [kind, list] : edits) {
        if (round >= list.size() || mine.size() >= per_identity) continue;
        any = true;
        std::string const statement = apply(id, list[round]);
        if (statement != id.statement()) mine.push_back({id.suite + "." + id.name, kind, statement});
      }
      if (!any) break;
    }
    out.insert(out.end(), mine.begin(), mine.end());
  }
  return out;
}

std::string suite_with(const proofs::suite& s, const std::vector<mutant>& mutants) {
  const std::string& text = s.file->text;
  std::string out;
  std::size_t copied = 0, k = 0;
  for (const auto& id : s.identities) {
    std::size_t const eol = std::min(text.find('\n', id.span.end()), text.size());
    out += text.substr(copied, eol - copied) + "\n";
    copied = std::min(eol + 1, text.size());
    for (const auto& m : mutants)
      if (m.of == id.suite + "." + id.name) out += "fails " + id.name + "__m" + std::to_string(++k) + ": " + m.statement + "\n";
  }
  return out + text.substr(copied);
}

}  // namespace mathc::test
