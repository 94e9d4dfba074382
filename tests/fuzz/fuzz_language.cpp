// SPDX-License-Identifier: GPL-2.0-or-later
// tests/fuzz/fuzz_language.cpp: a libFuzzer target for the language: the bytes as a program run by a numeric
// session, as `mathc-verify eval` runs it, and, when they are one expression, evaluated over symbolic inputs as
// `expand` evaluates it. Any error must be a mathc::error with a place that renders; anything else (a crash, a
// sanitizer report, another exception, a hang) is a finding.
#include "core/lang/error.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/lang/evaluate.hpp"
#include "core/lang/parser.hpp"
#include "core/session.hpp"
#include "symbolic/symbolic_backend.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace {

using namespace mathc;

void run_numeric(const lang::source_file& file) {
  num::session session;
  try {
    session.run(file, [](const std::string&) {});
  } catch (const error& e) {
    (void)lang::render(file, e);
  }
}

void run_symbolic(const lang::source_file& file) {
  lang::expr_ptr expr;
  try {
    expr = lang::parse_expression(file);
  } catch (const error&) {
    return;  // not one expression: the numeric run covered the parser
  }
  sym::symbolic_backend backend;
  lang::scope<sym::symbolic_backend::value> env;
  for (auto [name, kind] : {std::pair{"U", lang::input_kind::quat}, std::pair{"V", lang::input_kind::quat},
                            std::pair{"A", lang::input_kind::cquat}, std::pair{"k", lang::input_kind::real},
                            std::pair{"z", lang::input_kind::complex}})
    env.variables[name] = sym::symbolic_input(name, kind);
  lang::evaluator<sym::symbolic_backend> ev(backend, env);
  try {
    (void)ev.evaluate(*expr);
  } catch (const error& e) {
    (void)lang::render(file, e);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  lang::source_file const file{"<fuzz>", std::string(reinterpret_cast<const char*>(data), size)};
  run_numeric(file);
  run_symbolic(file);
  return 0;
}
