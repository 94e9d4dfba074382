// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/sides.hpp"

#include <set>

namespace mathc::proofs {
namespace {

void collect_names(const lang::expr& e, std::set<std::string>& out) {
  std::vector<const lang::expr*> work{&e};  // no recursion: a suite's expressions can be long chains
  while (!work.empty()) {
    const lang::expr* x = work.back();
    work.pop_back();
    std::visit(
        [&](const auto& node) {
          using T = std::decay_t<decltype(node)>;
          if constexpr (std::is_same_v<T, lang::name>) {
            out.insert(node.id);
          } else if constexpr (std::is_same_v<T, lang::unary> || std::is_same_v<T, lang::conjugate>) {
            work.push_back(node.operand.get());
          } else if constexpr (std::is_same_v<T, lang::binary>) {
            work.push_back(node.lhs.get());
            work.push_back(node.rhs.get());
          } else if constexpr (std::is_same_v<T, lang::call>) {
            out.insert(node.callee);
            for (const auto& a : node.args) work.push_back(a.get());
          } else if constexpr (std::is_same_v<T, lang::range>) {
            work.push_back(node.first.get());
            work.push_back(node.last.get());
          } else if constexpr (std::is_same_v<T, lang::matrix>) {
            for (const auto& row : node.rows)
              for (const auto& item : row) work.push_back(item.get());
          }
        },
        x->node);
  }
}

}  // namespace

std::vector<std::string> used_inputs(const identity& id) {
  std::set<std::string> names;
  collect_names(*id.lhs, names);
  collect_names(*id.rhs, names);
  if (id.given_lhs) {
    collect_names(*id.given_lhs, names);
    collect_names(*id.given_rhs, names);
  }
  // A binding's value may use earlier bindings: walk them from the last back.
  for (auto it = id.scope.rbegin(); it != id.scope.rend(); ++it)
    if ((*it)->value && names.count((*it)->name)) collect_names(*(*it)->value, names);
  std::vector<std::string> out;
  for (const auto& b : id.scope)
    if (b->from == binding::source::input && names.count(b->name)) out.push_back(b->name);
  return out;
}

}  // namespace mathc::proofs
