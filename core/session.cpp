// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/session.hpp"

#include "core/print.hpp"

namespace mathc::num {

std::string session::execute(const lang::statement& s) {
  lang::evaluator<numeric_backend> eval(backend_, scope_);
  std::string out;
  for (const auto& [name, v] : eval.execute(s)) out += format_assignment(name, backend_.lane(v, 0), digits_) + "\n";
  return out;
}

bool session::clear(const std::string& name) {
  if (name.empty()) {
    bool const any = !scope_.variables.empty();
    scope_.variables.clear();
    return any;
  }
  return scope_.variables.erase(name) > 0;
}

}  // namespace mathc::num
