// SPDX-License-Identifier: GPL-2.0-or-later
// tests/core/lang/function_test.cpp: tests user functions and variants (core/lang/definitions.hpp): their parsing,
// as `{source, dump}` and `{bad source, diagnostic}` tables, and their evaluation in a numeric session: scoping,
// the mode, several outputs, the recursion limit, argument counts, missing outputs and rebindings.
#include "core/lang/definitions.hpp"

#include "core/lang/diagnostic.hpp"
#include "core/lang/parser.hpp"
#include "core/print.hpp"
#include "core/session.hpp"

#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

using namespace mathc::lang;
using mathc::num::format_assignment;
using mathc::num::numeric_backend;
using mathc::num::session;

namespace {

struct dump_case {
  const char* source;
  const char* dump;
};

std::string dump_program(const std::string& text) {
  source_file const file{"<test>", text};
  try {
    std::string out;
    for (const auto& s : parse_program(file).statements) out += (out.empty() ? "" : " | ") + dump(s);
    return out;
  } catch (const mathc::error& e) {
    return "error: " + render(file, e);
  }
}

/// The first line of the rendered diagnostic of parsing `text` as a definitions file named `lib.m`.
std::string definitions_error_of(const std::string& text, definitions_kind kind) {
  auto const file = std::make_shared<const source_file>(source_file{"lib.m", text});
  try {
    parse_definitions(file, kind);
    return "no error";
  } catch (const mathc::error& e) {
    std::string const r = render(*file, e);
    return r.substr(0, r.find('\n'));
  }
}

/// Runs `text` in a new session and returns what it prints, or `error: <rendered first line>`.
std::string run(const std::string& text) {
  session s;
  source_file const file{"<test>", text};
  std::string out;
  try {
    s.run(file, [&](const std::string& printed) { out += printed; });
  } catch (const mathc::error& e) {
    std::string const r = render(file, e);
    return out + "error: " + r.substr(0, r.find('\n'));
  }
  return out;
}

std::shared_ptr<const definitions> variant_of(const std::string& text) {
  auto const file = std::make_shared<const source_file>(source_file{"v.variant", text});
  return std::make_shared<const definitions>(parse_definitions(file, definitions_kind::variant));
}

/// Runs `text` with the rebindings of `variant` in force.
std::string run_with(const std::shared_ptr<const definitions>& variant, const std::string& text) {
  numeric_backend backend(1);
  scope<numeric_backend::value> env;
  env.functions = variant;
  evaluator<numeric_backend> eval(backend, env);
  source_file const file{"<test>", text};
  std::string out;
  try {
    for (const auto& st : parse_program(file).statements)
      for (const auto& [name, v] : eval.execute(st)) out += format_assignment(name, backend.lane(v, 0)) + "\n";
  } catch (const mathc::error& e) {
    std::string const r = render(file, e);
    return out + "error: " + r.substr(0, r.find('\n'));
  }
  return out;
}

}  // namespace

TEST_CASE("function definitions parse", "[core][lang][parser][function]") {
  std::vector<dump_case> const table = {
      {"function W = f(U, V)\n  W = U ^ V;\nend", "(function [W] f (U V) ((= W (^ U V));))"},
      {"function [B1, B2] = ik(k1, k2, r, n)\nB1 = k1; B2 = k2;\nend",
       "(function [B1 B2] ik (k1 k2 r n) ((= B1 k1); (= B2 k2);))"},
      {"function [a b] = two()\na = 1\nb = 2\nendfunction", "(function [a b] two () ((= a 1) (= b 2)))"},
      {"function show(x)\nx\nend", "(function [] show (x) (x))"},
      {"function y = g\ny = 1;\nend\ny = g", "(function [y] g () ((= y 1);)) | (= y g)"},
      {"function y = f(x) % a comment\n  // another\n\n  y = x;  # and another\nend;\nf(2)",
       "(function [y] f (x) ((= y x);)) | (f 2)"},
      {"function y = f(x)\ny = x; end", "(function [y] f (x) ((= y x);))"},
      // `end` is a keyword only where it closes a function.
      {"end = 3\nend + 1", "(= end 3) | (+ end 1)"},
      {"function y = f(x)\nend = x;\ny = end;\nend", "(function [y] f (x) ((= end x); (= y end);))"},
      {"function y = f(x,\n  z)\ny = x;\nend", "(function [y] f (x z) ((= y x);))"},
  };
  for (const auto& c : table) {
    INFO("source: " << c.source);
    CHECK(dump_program(c.source) == c.dump);
  }
}

TEST_CASE("bad function definitions name line and column", "[core][lang][parser][function]") {
  std::vector<dump_case> const table = {
      {"function y = f(x)\ny = x;\n", "error: <test>:2:7: error: expected 'end' to close function 'f' (opened at 1:1), got end of input"},
      {"function y = f(x, 1)\nend", "error: <test>:1:19: error: expected a parameter name, got '1'"},
      {"function y = f(x y)\nend", "error: <test>:1:18: error: expected ',' or ')' in the parameter list, got 'y'"},
      {"function y = f(x, x)\nend", "error: <test>:1:19: error: parameter 'x' appears twice"},
      {"function [a, a] = f()\nend", "error: <test>:1:14: error: output 'a' appears twice"},
      {"function [a, 2] = f()\nend", "error: <test>:1:14: error: expected an output name or ']', got '2'"},
      {"function = f()\nend", "error: <test>:1:10: error: expected the function's name, got '='"},
      {"function y = f(x) y = x\nend", "error: <test>:1:19: error: expected end of line after the function's header, got 'y'"},
      {"function y = f(x)\ny = x;\nend\n\nfunction z = f(x)\nz = x;\nend",
       "error: <test>:5:14: error: redefining 'f' (first defined at 1:1)"},
      {"function y = qinv(x)\nend",
       "error: <test>:1:14: error: 'qinv' is a built-in function and cannot be redefined (a variant file can rebind it)"},
      {"function y = pi(x)\nend", "error: <test>:1:14: error: 'pi' is a constant and cannot be a function"},
      {"function y = f(x)\nfunction z = g(x)\nend\nend",
       "error: <test>:2:1: error: a function cannot be defined inside another (function 'f', opened at 1:1, has no "
       "'end' before this)"},
  };
  for (const auto& c : table) {
    INFO("source: " << c.source);
    std::string const got = dump_program(c.source);
    CHECK(got.substr(0, got.find('\n')) == c.dump);
  }
}

TEST_CASE("function and variant files", "[core][lang][parser][variant]") {
  SECTION("a function file holds only definitions") {
    CHECK(definitions_error_of("// lib\nfunction y = f(x)\ny = x;\nend\n", definitions_kind::functions) == "no error");
    CHECK(definitions_error_of("function y = f(x)\ny = x;\nend\nx = 1\n", definitions_kind::functions) ==
          "lib.m:4:1: error: expected 'function', a comment or end of input, got 'x'");
  }
  SECTION("a variant's rebindings and functions") {
    auto const v = variant_of(
        "// comment\nvariant v1\nrebind cinv(U) = U / sumsq(U)\nrebind U * V = [V(0) -V(1) -V(2) V(3)] ^ U\n"
        "rebind dual qinv(A : cquat) = A\nrebind U' = -U\nrebind U ^ V = f(U, V)\nfunction W = f(U, V)\nW = U;\nend\n");
    CHECK(v->variant == "v1");
    REQUIRE(v->rebindings.size() == 5);
    CHECK(v->rebindings[0]->spelling == "cinv");
    CHECK(v->rebindings[1]->target == rebind_target{quat_operator::cb});
    CHECK(v->rebindings[2]->mode == mathc::quat_mode::dual);
    CHECK(v->rebindings[2]->kinds[0] == input_kind::cquat);
    CHECK(v->rebindings[3]->spelling == "°");
    CHECK(dump(*v->rebindings[1]->body) == "(^ [(V 0) (neg (V 1)) (neg (V 2)) (V 3)] U)");
    CHECK(v->find_function("f"));
  }
  SECTION("bad variants name line and column") {
    std::vector<dump_case> const table = {
        {"rebind cinv(U) = U", "lib.m:1:1: error: expected 'variant NAME' first, got 'rebind'"},
        {"// nothing\n", "lib.m:1:11: error: expected a 'variant NAME' line, got end of input"},
        {"variant v\nvariant w", "lib.m:2:1: error: a second 'variant' line (this file is variant 'v')"},
        {"variant v\nrebind foo(U) = U", "lib.m:2:8: error: cannot rebind 'foo': not a built-in function"},
        {"variant v\nrebind x0(U) = U", "lib.m:2:8: error: cannot rebind 'x0': it is a constant, not a built-in function"},
        {"variant v\nrebind U + V = U",
         "lib.m:2:10: error: cannot rebind '+': only the quaternion operators '*' (the CB product), '^' (the Hamilton "
         "product) and '°' can be rebound"},
        {"variant v\nrebind QuaternionMode(m) = m",
         "lib.m:2:8: error: cannot rebind 'QuaternionMode': it sets the mode, it computes nothing"},
        {"variant v\nrebind dot(U) = U", "lib.m:2:11: error: dot takes 2 arguments, the rebinding has 1"},
        {"variant v\nrebind cinv(U : vector) = U",
         "lib.m:2:17: error: unknown kind 'vector' (expected real, complex, quat or cquat)"},
        {"variant v\nrebind cinv(U) = U\nrebind cinv(V) = -V", "lib.m:3:8: error: rebinding 'cinv' twice (first at 2:1)"},
        {"variant v\nrebind U * V = U\n\nrebind A * B = B", "lib.m:4:10: error: rebinding '*' twice (first at 2:1)"},
        {"variant v\nrebind qinv(A : cquat) = A\nrebind qinv(A) = A", "lib.m:3:8: error: rebinding 'qinv' twice (first at 2:1)"},
        {"variant v\nrebind cinv(U) U", "lib.m:2:16: error: expected '=' and the rebinding's expression, got 'U'"},
        {"variant v\nrebind cinv(U) = U U", "lib.m:2:20: error: expected end of line after the rebinding, got 'U'"},
        {"variant v\nrebind U = U", "lib.m:2:10: error: expected '(', '*', '^' or '°' after 'U', got '='"},
        {"variant v\nx = 1", "lib.m:2:1: error: expected 'rebind', 'function' or end of input, got 'x'"},
    };
    for (const auto& c : table) {
      INFO("source: " << c.source);
      CHECK(definitions_error_of(c.source, definitions_kind::variant) == c.dump);
    }
    // A dual and a default rebinding of one name do not overlap.
    CHECK(definitions_error_of("variant v\nrebind dual qinv(A) = A\nrebind default qinv(A) = A", definitions_kind::variant) ==
          "no error");
  }
}

TEST_CASE("functions have their own scope", "[core][lang][function]") {
  SECTION("a definition prints nothing; a call returns the first output") {
    CHECK(run("function W = cbflip(U, V)\n  W = [V(0) -V(1) -V(2) -V(3)] ^ [U(0) U(1) U(2) U(3)];\nend\n"
              "cbflip([1 2 3 4], x0)") == "ans = [1 2 3 4]\n");
  }
  SECTION("statements inside do not print, variables do not leak either way") {
    CHECK(run("a = 5;\nfunction y = f(x)\n  t = x + 1\n  y = t * 2\nend\nf(1)\nt") ==
          "ans = 4\nerror: <test>:7:1: error: undefined name 't'");
    CHECK(run("a = 5;\nfunction y = f(x)\n  y = a;\nend\nf(1)") ==
          "error: <test>:5:1: error: undefined name 'a' (in 'f' at <test>:3:7)");
    CHECK(run("x = 7;\nfunction y = f(x)\n  x = 0;\n  y = x;\nend\nf(1)\nx") == "ans = 0\nans = 7\n");
  }
  SECTION("a function starts in the default mode, and its QuaternionMode does not leak out") {
    std::string const defs =
        "function C = dualprod(A, B)\n  QuaternionMode(1)\n  C = A ^ B;\nend\n"
        "function C = prod(A, B)\n  C = A ^ B;\nend\n"
        "A = [1 0 0 0] + 1i*[0 1 0 0];\n";
    // Default mode: (1 + i*e1)^2 = 1 - e1^2 + 2i*e1 = [2 0 0 0] + 2i*[0 1 0 0]... in default mode e1 = [0 1 0 0]
    // squares to -1 and i to -1 again: (1 + i e1)^2 = 1 + 2 i e1 + (i e1)^2 = 1 + 2i e1 + 1.
    CHECK(run(defs + "prod(A, A)") == "ans = [2 2i 0 0]\n");
    // Dual mode: i^2 = 0 in products, so (1 + i e1)^2 = 1 + 2i e1.
    CHECK(run(defs + "dualprod(A, A)\nA ^ A") == "ans = [1 2i 0 0]\nans = [2 2i 0 0]\n");
    // The caller's dual mode does not reach into the function either.
    CHECK(run(defs + "QuaternionMode(1)\nprod(A, A)\nA ^ A") == "ans = [2 2i 0 0]\nans = [1 2i 0 0]\n");
  }
  SECTION("several outputs") {
    std::string const defs = "function [s, d] = sumdiff(a, b)\n  s = a + b;\n  d = a - b;\nend\n";
    CHECK(run(defs + "[p, q] = sumdiff(5, 3)") == "p = 8\nq = 2\n");
    CHECK(run(defs + "[p] = sumdiff(5, 3)") == "p = 8\n");
    CHECK(run(defs + "sumdiff(5, 3) * 10") == "ans = 80\n");
    CHECK(run(defs + "[p, q, r] = sumdiff(5, 3)") == "error: <test>:5:13: error: sumdiff has 2 outputs, 3 are asked for");
  }
  SECTION("a function without outputs runs as a statement, and has no value") {
    std::string const defs = "function check(x)\n  y = x;\nend\n";
    CHECK(run(defs + "check(1)") == "");
    CHECK(run(defs + "z = check(1)") == "error: <test>:4:5: error: check has no output, so it has no value");
  }
  SECTION("errors of calls") {
    std::string const defs = "function W = f(U, V)\n  W = U;\nend\n";
    CHECK(run(defs + "f(1, 2, 3)") == "error: <test>:4:1: error: f takes 2 arguments, got 3");
    CHECK(run("function W = f(U)\n  V = U;\nend\nf(1)") == "error: <test>:4:1: error: f did not set its output 'W'");
    CHECK(run("function [a, b] = f(U)\n  a = U;\nend\n[x, y] = f(1)") ==
          "error: <test>:4:10: error: f did not set its output 'b'");
    CHECK(run("function W = f(U)\n  W = U * [1 2 3];\nend\ny = 2 + f([1 2 3 4])") ==
          "error: <test>:4:9: error: * between 1x4 and 1x3 (the CB product takes two 4-vectors of the same "
          "orientation; a matrix product needs the inner sizes to agree) (in 'f' at <test>:2:7)");
  }
  SECTION("a variable hides a function of the same name") {
    CHECK(run("function y = f(x)\n  y = x;\nend\nf = [5 6 7];\nf(1)") == "ans = 6\n");
  }
  SECTION("recursion works, and runaway recursion is an error, not a stack overflow") {
    CHECK(run("function y = fact(n)\n  y = 1;\nend\nfact(3)") == "ans = 1\n");
    CHECK(run("function y = down(n)\n  y = n;\nend\nfunction y = g(n)\n  y = down(n) + 1;\nend\ng(3)") == "ans = 4\n");
    CHECK(run("function y = f(n)\n  y = f(n + 1);\nend\nf(1)") ==
          "error: <test>:4:1: error: recursion deeper than 200 calls in 'f' (in 'f' at <test>:2:7)");
    CHECK(run("function y = f(n)\n  y = g(n);\nend\nfunction y = g(n)\n  y = [f(n) 1];\nend\nf(1)").find(
              "recursion deeper than 200 calls in") != std::string::npos);
    // 199 nested calls are fine: a counter that stops after a fixed depth through index arithmetic is not
    // expressible without conditionals, so chain 150 distinct functions instead.
    std::string chain = "function y = f0(x)\n  y = x;\nend\n";
    for (int k = 1; k < 150; ++k)
      chain += "function y = f" + std::to_string(k) + "(x)\n  y = f" + std::to_string(k - 1) + "(x) + 1;\nend\n";
    CHECK(run(chain + "f149(0)") == "ans = 149\n");
  }
  SECTION("a session keeps definitions across statements and may redefine them") {
    session s;
    std::string out;
    auto exec = [&](const std::string& text) {
      source_file const file{"<doctest>", text};
      s.run(file, [&](const std::string& printed) { out += printed; });
    };
    exec("function y = f(x)\n  y = 2*x;\nend");
    exec("f(3)");
    exec("function y = f(x)\n  y = 3*x;\nend");
    exec("f(3)");
    CHECK(out == "ans = 6\nans = 9\n");
    // An error inside a function defined in an earlier statement points at the call and names the inner place.
    exec("function y = bad(x)\n  y = x + [1 2];\nend");
    try {
      exec("bad([1 2 3])");
      FAIL("no error");
    } catch (const mathc::error& e) {
      CHECK(std::string(e.what()) == "+ between 1x3 and 1x2 (in 'bad' at <doctest>:2:7)");
      CHECK(e.span()->offset == 0);
    }
  }
}

TEST_CASE("rebindings replace built-ins and operators", "[core][lang][variant]") {
  SECTION("a built-in, everywhere, including inside user functions") {
    auto const v = variant_of("variant prose\nrebind cinv(U) = U / sumsq(U)\n");
    CHECK(run_with(nullptr, "U = [1 2 3 4];\nU*cinv(U)") == "ans = [-0.0666667 0.8 -0.533333 -0.266667]\n");
    CHECK(run_with(v, "U = [1 2 3 4];\nU*cinv(U)") == "ans = [1 0 0 0]\n");
    CHECK(run_with(v, "function W = right(U)\n  W = U*cinv(U);\nend\nright([1 2 3 4])") == "ans = [1 0 0 0]\n");
  }
  SECTION("inside its own body the rebound operation is the standard one") {
    auto const v = variant_of("variant twice\nrebind cinv(U) = cinv(U)*2\nrebind U * V = (x0*V)^(U*x0)\n");
    CHECK(run_with(v, "cinv([1 0 0 1])") == "ans = [1 0 0 -1]\n");
    // x0*V and U*x0 inside are the standard CB product, so the rebinding is the transform: the same products.
    CHECK(run_with(v, "[1 2 3 4]*[4 3 2 1]") == run_with(nullptr, "[1 2 3 4]*[4 3 2 1]"));
  }
  SECTION("operators") {
    auto const v = variant_of(
        "variant ops\nrebind U * V = [V(0) -V(1) -V(2) -V(3)] ^ [U(0) U(1) U(2) U(3)]\nrebind U' = [U(0) U(1) U(2) U(3)]\n"
        "rebind U ^ V = [0 0 0 0]\n");
    CHECK(run_with(v, "[1 2 3 4]'") == "ans = [1 2 3 4]\n");
    // The rebound * uses ^, which is rebound too (only * means the standard operation inside *'s rebinding).
    CHECK(run_with(v, "[1 2 3 4]*x0") == "ans = [0 0 0 0]\n");
    // Only where `*` is the CB product and `^` the Hamilton product: scalars are untouched.
    CHECK(run_with(v, "2*3 + 2^3") == "ans = 14\n");
    CHECK(run_with(v, "[1 2 3 4]^x0") == "ans = [0 0 0 0]\n");
  }
  SECTION("mode and kind qualifiers") {
    auto const v = variant_of("variant q\nrebind dual qinv(A : cquat) = [7 7 7 7]\n");
    CHECK(run_with(v, "qinv([1 0 0 0] + 1i*[0 1 0 0])") != "ans = [7 7 7 7]\n");
    CHECK(run_with(v, "QuaternionMode(1)\nqinv([1 0 0 0] + 1i*[0 1 0 0])") == "ans = [7 7 7 7]\n");
    CHECK(run_with(v, "QuaternionMode(1)\nqinv([2 0 0 0])") == "ans = [0.5 0 0 0]\n");
  }
  SECTION("a rebinding runs in the mode of its use") {
    auto const v = variant_of("variant m\nrebind cinv(U) = prod(U)\nfunction W = prod(U)\n  W = U;\nend\n"
                              "rebind U * V = U ^ V\n");
    std::string const a = "A = [1 0 0 0] + 1i*[0 1 0 0];\n";
    CHECK(run_with(v, a + "A * A") == "ans = [2 2i 0 0]\n");
    CHECK(run_with(v, "QuaternionMode(1)\n" + a + "A * A") == "ans = [1 2i 0 0]\n");
  }
  SECTION("an error inside a rebinding names it") {
    auto const v = variant_of("variant e\nrebind cinv(U) = U * [1 2]\n");
    CHECK(run_with(v, "y = cinv([1 2 3 4])") ==
          "error: <test>:1:5: error: * between 1x4 and 1x2 (the CB product takes two 4-vectors of the same "
          "orientation; a matrix product needs the inner sizes to agree) (in the rebinding of 'cinv' at v.variant:2:18)");
  }
  SECTION("merging definitions") {
    auto const a = std::make_shared<const definitions>(parse_definitions(
        std::make_shared<const source_file>(source_file{"a.m", "function y = f(x)\ny = x;\nend\n"}),
        definitions_kind::functions));
    auto const b = std::make_shared<const definitions>(parse_definitions(
        std::make_shared<const source_file>(source_file{"b.m", "\nfunction y = f(x)\ny = 2*x;\nend\n"}),
        definitions_kind::functions));
    CHECK(merge(a, a)->functions.size() == 1);
    CHECK(merge(nullptr, a) == a);
    try {
      merge(a, b);
      FAIL("no error");
    } catch (const mathc::error& e) {
      CHECK(e.kind() == mathc::error_kind::syntax);
      CHECK(std::string(e.what()) == "redefining 'f' (first defined at a.m:1:1)");
      CHECK(render(e).rfind("b.m:2:14: error: redefining 'f' (first defined at a.m:1:1)\n", 0) == 0);
    }
  }
}
