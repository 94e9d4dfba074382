// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/session.hpp"

#include "core/print.hpp"

namespace mathc::num {

std::vector<std::pair<std::string, Eigen::MatrixXcd>> session::results(const lang::statement& s) {
  lang::evaluator<numeric_backend> eval(backend_, scope_);
  std::vector<std::pair<std::string, Eigen::MatrixXcd>> out;
  for (const auto& [name, v] : eval.execute(s)) out.emplace_back(name, backend_.lane(v, 0));
  return out;
}

std::string session::execute(const lang::statement& s) {
  std::string out;
  for (const auto& [name, value] : results(s)) out += format_assignment(name, value, digits_) + "\n";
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
