// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/api/mathc.cpp: the façade of <mathc/mathc.hpp> over the session (core/session.hpp), the runner
// (proofs/run/runner.hpp) and the expansions (symbolic/print.hpp).
#include "proofs/api/mathc.hpp"

#include "core/lang/diagnostic.hpp"
#include "core/lang/parser.hpp"
#include "core/print.hpp"
#include "core/session.hpp"
#include "proofs/identity/select.hpp"
#include "proofs/identity/suite.hpp"
#include "proofs/identity/symbolic_value.hpp"
#include "proofs/run/runner.hpp"
#include "symbolic/print.hpp"

#include <optional>
#include <sstream>

namespace mathc {
namespace {

/// A rendered diagnostic without its final newline, as what() of the mathc::error thrown: a caller that prints it
/// shows the place and caret as the command does.
std::string without_final_newline(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

}  // namespace

std::vector<double> value::components() const {
  std::vector<double> out;
  for (const auto& z : elements_) {
    if (z.imag() != 0) throw error("the value " + to_string() + " is complex: read complex_components()");
    out.push_back(z.real());
  }
  return out;
}

std::string value::to_string() const {
  Eigen::MatrixXcd m(static_cast<Eigen::Index>(rows_), static_cast<Eigen::Index>(cols_));
  for (std::size_t k = 0; k < elements_.size(); ++k)
    m(static_cast<Eigen::Index>(k / cols_), static_cast<Eigen::Index>(k % cols_)) = elements_[k];
  return num::format_value(m);
}

value evaluate(const std::string& statements) {
  lang::source_file const file{"<evaluate>", statements};
  num::session session;
  std::optional<Eigen::MatrixXcd> last;
  try {
    for (const auto& s : lang::parse_program(file).statements)
      for (auto& [name, printed] : session.results(s)) last = std::move(printed);
  } catch (const error& e) {
    throw error(without_final_newline(lang::render(file, e)), e.kind());
  }
  if (!last) throw error("the statements print nothing: end the last one without ';'");
  std::vector<std::complex<double>> elements;
  for (Eigen::Index r = 0; r < last->rows(); ++r)
    for (Eigen::Index c = 0; c < last->cols(); ++c) elements.push_back((*last)(r, c));
  return {static_cast<std::size_t>(last->rows()), static_cast<std::size_t>(last->cols()), std::move(elements)};
}

decision decide(const std::string& identity, const std::string& vars, const proofs::run_options& options) {
  std::vector<proofs::suite> one;
  try {
    one.push_back(proofs::single_identity(identity, vars, quat_mode::standard));
  } catch (const error& e) {
    throw error(without_final_newline(lang::render(e)), e.kind());
  }
  proofs::result const r = proofs::run(proofs::identities_of(one), options).at(0);
  decision d;
  d.verdict = proofs::to_string(r.got);
  d.holds = proofs::meets(r.got, proofs::expectation::holds);
  if (r.counter) {
    for (const auto& v : r.counter->inputs) d.counterexample.push_back({v.name, v.components});
    d.difference = r.counter->difference;
    d.replay = r.counter->replay;
  }
  if (r.condition) d.condition = *r.condition + " = 0";
  if (r.diagnostic) d.error = lang::render(*r.diagnostic);
  else if (r.failure) d.error = r.failure->detail;
  return d;
}

std::string expand(const std::string& expression, const std::string& vars) {
  std::ostringstream err;
  auto const evaluated = proofs::evaluate_symbolically({"<expand>", expression}, vars, quat_mode::standard,
                                                       "error: ", err);
  if (!evaluated) throw error(without_final_newline(err.str()));
  sym::expand_options options;
  options.variables = evaluated->variables;
  return sym::to_text(sym::expansion_of(evaluated->value, options));
}

}  // namespace mathc
