// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/session.hpp"

#include "core/print.hpp"

namespace mathc::num {

std::string session::execute(const lang::statement& s) {
  lang::evaluator<numeric_backend> eval(backend_, scope_);
  std::string out;
  for (const auto& [name, v] : eval.execute(s)) out += format_assignment(name, backend_.lane(v, 0)) + "\n";
  return out;
}

}  // namespace mathc::num
