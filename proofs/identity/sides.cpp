// SPDX-License-Identifier: GPL-2.0-or-later
#include "proofs/identity/sides.hpp"

#include <set>

namespace mathc::proofs {
namespace {

void collect_names(const lang::expr& e, std::set<std::string>& out) {
  for_each_name(e, [&](const std::string& name, lang::source_span, bool) { out.insert(name); });
}

}  // namespace

std::set<std::string> names_used(const identity& id, bool with_sides) {
  std::set<std::string> names;
  if (with_sides) {
    collect_names(*id.lhs, names);
    collect_names(*id.rhs, names);
  }
  if (id.given_lhs) {
    collect_names(*id.given_lhs, names);
    collect_names(*id.given_rhs, names);
  }
  // A binding's value may use earlier bindings: walk them from the last back.
  for (auto it = id.scope.rbegin(); it != id.scope.rend(); ++it)
    if ((*it)->value && names.count((*it)->name)) collect_names(*(*it)->value, names);
  return names;
}

std::vector<std::string> used_inputs(const identity& id) {
  std::set<std::string> const names = names_used(id, true);
  std::vector<std::string> out;
  for (const auto& b : id.scope)
    if (b->from == binding::source::input && names.count(b->name)) out.push_back(b->name);
  return out;
}

}  // namespace mathc::proofs
