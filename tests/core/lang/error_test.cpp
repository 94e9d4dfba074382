// SPDX-License-Identifier: GPL-2.0-or-later
// tests/core/lang/error_test.cpp: tests core/lang/error.hpp: the one error value carries its kind, its file and
// span and the calls it came out of, and render() (core/lang/diagnostic.hpp) writes them as every command does.
#include "core/lang/error.hpp"

#include "core/lang/definitions.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/lang/evaluate.hpp"
#include "core/lang/parser.hpp"
#include "core/numeric_backend.hpp"

#include <catch2/catch.hpp>

#include <memory>
#include <optional>
#include <string>

using namespace mathc::lang;
using mathc::error_kind;
using mathc::num::numeric_backend;

namespace {

/// The error of running `text` (named `<test>`) with the functions of `library` (named `lib.m`) in force.
std::optional<mathc::error> error_of(const std::string& library, const std::string& text) {
  auto const lib = std::make_shared<const source_file>(source_file{"lib.m", library});
  auto const file = std::make_shared<const source_file>(source_file{"<test>", text});
  numeric_backend backend(1);
  scope<numeric_backend::value> env;
  env.functions = std::make_shared<const definitions>(parse_definitions(lib, definitions_kind::functions));
  evaluator<numeric_backend> eval(backend, env);
  try {
    for (const auto& s : parse_program(*file).statements) eval.execute(s);
  } catch (mathc::error& e) {
    e.in(file);  // as the runner and the commands place it: in the text they ran
    return e;
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("an error inside loaded functions carries its kind, place and calls", "[core][lang][error]") {
  std::string const library =
      "function y = f(x)\n"
      "  y = 2*g(x);\n"
      "end\n"
      "function y = g(x)\n"
      "  y = qinv(x);\n"
      "end\n";
  auto const failed = error_of(library, "U = [1 2 3 4];\nz = U + f([0 0 0 0])\n");
  REQUIRE(failed);
  const mathc::error& e = *failed;

  CHECK(e.kind() == error_kind::domain);
  CHECK(e.message() == "qinv: [0 0 0 0] is not invertible (sumsq is 0)");
  // Placed at the outermost call, in the text that made it.
  REQUIRE(e.file());
  CHECK(e.file()->name == "<test>");
  REQUIRE(e.span());
  CHECK(e.span()->offset == std::string("U = [1 2 3 4];\nz = U + ").size());
  CHECK(e.span()->length == 1);
  // Innermost first: qinv(x) in g, at lib.m:5:7, then g(x) in f, at lib.m:2:9.
  REQUIRE(e.trace().size() == 2);
  CHECK(e.trace()[0].callee == "'g'");
  CHECK(e.trace()[0].file->name == "lib.m");
  CHECK(e.trace()[0].span->offset == library.find("qinv(x)"));
  CHECK(e.trace()[0].span->length == std::string("qinv(x)").size());
  CHECK(e.trace()[1].callee == "'f'");
  CHECK(e.trace()[1].file->name == "lib.m");
  CHECK(e.trace()[1].span->offset == library.find("g(x)"));

  // The message a report shows names the innermost place only; render() adds the outer one and the caret.
  CHECK(std::string(e.what()) == "qinv: [0 0 0 0] is not invertible (sumsq is 0) (in 'g' at lib.m:5:7)");
  CHECK(render(e) ==
        "<test>:2:9: error: qinv: [0 0 0 0] is not invertible (sumsq is 0) (in 'g' at lib.m:5:7)\n"
        "z = U + f([0 0 0 0])\n"
        "        ^\n");
  diagnostic const d = diagnostic_of(e);
  CHECK(d.place() == "<test>:2:9");
  CHECK(d.message == e.what());
}

TEST_CASE("an error without a place inside a call names the call only", "[core][lang][error]") {
  // An index count is checked outside any node, so the error has no place inside 'h'.
  auto const failed = error_of("function y = h(x)\n  y = x;\n  y(1, 2, 3) = x;\nend\n", "h(1)\n");
  REQUIRE(failed);
  const mathc::error& e = *failed;
  CHECK(e.kind() == error_kind::other);
  REQUIRE(e.trace().size() == 1);
  CHECK(!e.trace()[0].span);
  CHECK(!e.trace()[0].file);
  CHECK(render_trace(e.trace()) == " (in 'h')");
  CHECK(render(e) == "<test>:1:1: error: y(...) takes 1 or 2 indices, got 3 (in 'h')\nh(1)\n^\n");
}

TEST_CASE("an error is placed by whoever knows the place", "[core][lang][error]") {
  SECTION("a span, then its file") {
    mathc::error e("expected ')', got end of input", source_span{4, 0}, error_kind::syntax);
    CHECK(!e.file());
    CHECK(render(e) == "error: expected ')', got end of input\n");  // a span without its text renders no place
    auto const file = std::make_shared<const source_file>(source_file{"<eval>", "(1 +"});
    e.at({0, 1});  // an outer node does not move it
    CHECK(e.span()->offset == 4);
    e.in(file);
    CHECK(render(e) == "<eval>:1:5: error: expected ')', got end of input\n(1 +\n    ^\n");
    CHECK(render(source_file{"other", "x"}, e) == render(e));  // its own file wins
  }
  SECTION("only a name") {
    mathc::error e("cannot read the file: No such file or directory", error_kind::file);
    e.named("proofs/missing.mcv");
    e.in(std::make_shared<const source_file>(source_file{"unused", ""}));  // no span: no file either
    CHECK(!e.file());
    CHECK(render(e) == "proofs/missing.mcv: error: cannot read the file: No such file or directory\n");
    CHECK(diagnostic_of(e, nullptr, "ignored").name == "proofs/missing.mcv");
  }
  SECTION("nothing, until the caller names what it was reading") {
    mathc::error const e("no suite files");
    CHECK(e.kind() == error_kind::other);
    CHECK(render(e) == "error: no suite files\n");
    CHECK(render(diagnostic_of(e, nullptr, "proofs/x.mcv")) == "proofs/x.mcv: error: no suite files\n");
  }
}
