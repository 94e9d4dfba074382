// SPDX-License-Identifier: GPL-2.0-or-later
// tests/core/lang/parser_test.cpp: tests core/lang/parser.hpp with `{source, dump}` tables, as re2's
// parse_test does, and the page's transcripts (docs/algebra.md, "The page's examples").
#include "core/lang/parser.hpp"

#include "core/lang/diagnostic.hpp"

#include "tests/support/error_matchers.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

using namespace mathc::lang;
using mathc::error_kind;
using mathc::test::is_error;

namespace {

struct dump_case {
  const char* source;
  const char* dump;
};

std::string dump_expression(const std::string& text) {
  source_file const file{"<test>", text};
  try {
    return dump(*parse_expression(file));
  } catch (const mathc::error& e) {
    return "error: " + render(file, e);
  }
}

/// Each statement's dump, separated by ` | `.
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

void check_expressions(const std::vector<dump_case>& table) {
  for (const auto& c : table) {
    INFO("source: " << c.source);
    CHECK(dump_expression(c.source) == c.dump);
  }
}

void check_programs(const std::vector<dump_case>& table) {
  for (const auto& c : table) {
    INFO("source: " << c.source);
    CHECK(dump_program(c.source) == c.dump);
  }
}

/// The page's transcripts, `>>> ` stripped, one line per input, sessions separated by blank lines.
const char* const transcripts = R"(θ = cos(30*pi/180) <-> sin(30*pi/180)*[-0.3925 0.5607 0.7290]
V=[1.2 3.4 4.2 0];
V*θ*θ

q = cos(30*pi/180) <-> sin(30*pi/180)*[0.7290 0.5607 0.3925]
V=[0 1.2 3.4 4.2];
q^V^q°

[k1 k2 r] = [3 5 [2 4 3 0]];
d=[sumsq(r) 0 0 0];
A=heronf(k1,k2,sqrt(d(0)));
s=k1^2-k2^2 <-> 4*A*[0.666667 0.133333 0.733333];
B1=0.5*(qinv(x0*r)^d+qinv(x0*r)^s)
B2=0.5*(qinv(x0*r)^d-qinv(x0*r)^s)
B1=0.5*(qinv(x0*r)^d+qinv(x0*r)^s')
B2=0.5*(qinv(x0*r)^d-qinv(x0*r)^s')

M = [4-6i 4-6i;4-6i -4+6i];
cD1=[52;3^2-5^2+4i*heronf(3,5,sqrt(52))];
cD2=[52;3^2-5^2-4i*heronf(3,5,sqrt(52))];
cB = inv(M)*cD1
cB = inv(M)*cD2

q=cos(60*pi/180) <-> sin(60*pi/180)*[0.7290 0.5607 0.3925]
V=[0 1.2 3.4 4.2];
V(0)=-dot(q(1:3),V(1:3))/(1+q(0));
V
V^q°

[k1 k2 r] = [3 5 [2 4 3 0]];
d=[sumsq(r) 0 0 0];
A=heronf(k1,k2,sqrt(d(0)));
s=k1^2-k2^2 <-> 4*A*[0.666667 0.133333 0.733333];
cR=(x0*r)+1i*(x0*r);
cD=s+1i*d;
cB=qinv(cR)^cD
cD=s'+1i*d;
cB=qinv(cR)^cD
)";

}  // namespace

TEST_CASE("operator precedence", "[core][lang][parser]") {
  check_expressions({
      {"a + b * c", "(+ a (* b c))"},
      {"a * b + c", "(+ (* a b) c)"},
      {"a - b / c", "(- a (/ b c))"},
      {"a <-> b + c", "(<-> a (+ b c))"},
      {"a + b <-> c", "(<-> (+ a b) c)"},
      {"a == b <-> c", "(== a (<-> b c))"},
      {"a * b == c + d", "(== (* a b) (+ c d))"},
      {"-2^2", "(neg (^ 2 2))"},
      {"-a*b", "(* (neg a) b)"},
      {"a*-b", "(* a (neg b))"},
      {"+a", "(pos a)"},
      {"--a", "(neg (neg a))"},
      {"a - -b", "(- a (neg b))"},
      {"2^-1", "(^ 2 (neg 1))"},
      {"2^+1", "(^ 2 (pos 1))"},
      {"2^-1^2", "(^ (^ 2 (neg 1)) 2)"},
      {"2^--1", "(^ 2 (neg (neg 1)))"},
      {"a^b'", "(^ a (° b))"},
      {"a'^b", "(^ (° a) b)"},
      {"-q°", "(neg (° q))"},
      {"cos(t) <-> sin(t)*[nx ny nz]", "(<-> (cos t) (* (sin t) [nx ny nz]))"},
  });
}

TEST_CASE("operator associativity", "[core][lang][parser]") {
  check_expressions({
      // The page's CB rotation: `V*θ*θ` is `(V*θ)*θ`, not sumsq(θ)*V.
      {"V*θ*θ", "(* (* V θ) θ)"},
      {"U*(V*S)", "(* U (* V S))"},
      {"(U*V)*S", "(* (* U V) S)"},
      {"a/b/c", "(/ (/ a b) c)"},
      {"a*b/c", "(/ (* a b) c)"},
      {"a-b-c", "(- (- a b) c)"},
      {"a-b+c", "(+ (- a b) c)"},
      {"a <-> b <-> c", "(<-> (<-> a b) c)"},
      // `^` is left-associative as in Octave, and `°` binds tighter: q^V^q° is (q^V)^(q°).
      {"q^V^q°", "(^ (^ q V) (° q))"},
      {"q^(V^q°)", "(^ q (^ V (° q)))"},
      {"a^b^c", "(^ (^ a b) c)"},
  });
}

TEST_CASE("primaries and postfix operators", "[core][lang][parser]") {
  check_expressions({
      {"0.866025", "0.866025"},
      {"1e-3", "0.001"},
      {".5", "0.5"},
      {"2.", "2"},
      {"4i", "4i"},
      {"1j", "1i"},
      {"2.5e3i", "2500i"},
      {"4-6i", "(- 4 6i)"},
      {"θ", "θ"},
      {"x0", "x0"},
      {"q°", "(° q)"},
      {"q'", "(° q)"},
      {"q''", "(° (° q))"},
      {"q°'", "(° (° q))"},
      {"(q)°", "(° q)"},
      {"qinv(U)", "(qinv U)"},
      {"V(0)", "(V 0)"},
      {"f()", "(f)"},
      {"f (1)", "(f 1)"},
      {"heronf(k1,k2,sqrt(d(0)))", "(heronf k1 k2 (sqrt (d 0)))"},
      {"q(1:3)", "(q (: 1 3))"},
      {"V(1:n-1, 2)", "(V (: 1 (- n 1)) 2)"},
      {"f(a <-> b)", "(f (<-> a b))"},
      {"(((a)))", "a"},
      {"( a\n + b )", "(+ a b)"},
      {"f(1,\n 2)", "(f 1 2)"},
      {"  a + b  % a comment\n\n", "(+ a b)"},
      {"\n a", "a"},
  });
}

TEST_CASE("matrices", "[core][lang][parser]") {
  check_expressions({
      {"[]", "[]"},
      {"[1 2 3 4]", "[1 2 3 4]"},
      {"[1, 2, 3]", "[1 2 3]"},
      {"[1 2; 3 4]", "[1 2; 3 4]"},
      {"[1 2\n3 4]", "[1 2; 3 4]"},
      {"[\n1 2\n3 4\n]", "[1 2; 3 4]"},
      {"[1 2;;3 4;]", "[1 2; 3 4]"},
      {"[1 2 % first row\n 3 4]", "[1 2; 3 4]"},
      {"[52;3^2-5^2]", "[52; (- (^ 3 2) (^ 5 2))]"},
      {"[3 5 [2 4 3 0]]", "[3 5 [2 4 3 0]]"},
      {"[[1 2][3 4]]", "[[1 2] [3 4]]"},
      {"[-0.3925 0.5607 0.7290]", "[(neg 0.3925) 0.5607 0.729]"},
      {"[f(1) g(2, 3)]", "[(f 1) (g 2 3)]"},
  });
}

TEST_CASE("whitespace inside brackets separates elements as in Octave", "[core][lang][parser]") {
  check_expressions({
      {"[4 -6i]", "[4 (neg 6i)]"},
      {"[4-6i]", "[(- 4 6i)]"},
      {"[4 - 6i]", "[(- 4 6i)]"},
      {"[4- 6i]", "[(- 4 6i)]"},
      {"[4 +6i]", "[4 (pos 6i)]"},
      {"[4 + 6i]", "[(+ 4 6i)]"},
      {"[4-6i 4-6i;4-6i -4+6i]", "[(- 4 6i) (- 4 6i); (- 4 6i) (+ (neg 4) 6i)]"},
      {"[a (1)]", "[a 1]"},
      {"[a(1)]", "[(a 1)]"},
      {"[a' b']", "[(° a) (° b)]"},
      {"[a'b']", "[(° a) (° b)]"},
      {"[a° b°]", "[(° a) (° b)]"},
      {"[1 * 2]", "[(* 1 2)]"},
      {"[1 *2]", "[(* 1 2)]"},
      {"[a <-> b]", "[(<-> a b)]"},
      {"[a ^ b]", "[(^ a b)]"},
      {"[2^ -1]", "[(^ 2 (neg 1))]"},
      {"[1 - -2]", "[(- 1 (neg 2))]"},
      {"[a -b*c]", "[a (* (neg b) c)]"},
      {"[1 -2^2]", "[1 (neg (^ 2 2))]"},
      // The rule holds only directly inside the brackets, not inside parentheses within them.
      {"[(1 -2)]", "[(- 1 2)]"},
      {"[f(1 -2)]", "[(f (- 1 2))]"},
      {"[(1 -2) [3 -4]]", "[(- 1 2) [3 (neg 4)]]"},
      {"[f(1, -2) -3]", "[(f 1 (neg 2)) (neg 3)]"},
      // Outside brackets spaces mean nothing.
      {"4 -6i", "(- 4 6i)"},
      {"a (1)", "(a 1)"},
      // The page's own output lines parse as matrices too.
      {"[0.866025 -0.19625 0.28035 0.3645]", "[0.866025 (neg 0.19625) 0.28035 0.3645]"},
      {"[-1.11575+3.11575i 2.69858+1.30142i]", "[(+ (neg 1.11575) 3.11575i) (+ 2.69858 1.30142i)]"},
  });
}

TEST_CASE("statements", "[core][lang][parser]") {
  check_programs({
      {"V", "V"},
      {"V;", "V;"},
      {"V = 1", "(= V 1)"},
      {"V=[1.2 3.4 4.2 0];", "(= V [1.2 3.4 4.2 0]);"},
      {"V(0) = 1", "(= (V 0) 1)"},
      {"V(1:3) = [1 2 3];", "(= (V (: 1 3)) [1 2 3]);"},
      {"M(1, 2) = 3", "(= (M 1 2) 3)"},
      {"[k1 k2 r] = [3 5 [2 4 3 0]];", "(= [k1 k2 r] [3 5 [2 4 3 0]]);"},
      {"[a, b] = f(x)", "(= [a b] (f x))"},
      {"a == b", "(== a b)"},
      {"a = b == c", "(= a (== b c))"},
      {"a = 1, b = 2; c", "(= a 1) | (= b 2); | c"},
      {"a\nb\n\nc", "a | b | c"},
      {"a % comment\n; ;\n b;", "a | b;"},
      {"", ""},
      {"\n\n", ""},
      {"m = [1 2\n3 4]\nm", "(= m [1 2; 3 4]) | m"},
      {"x = f(1,\n2)", "(= x (f 1 2))"},
      {"θ = cos(30*pi/180) <-> sin(30*pi/180)*[-0.3925 0.5607 0.7290]",
       "(= θ (<-> (cos (/ (* 30 pi) 180)) (* (sin (/ (* 30 pi) 180)) [(neg 0.3925) 0.5607 0.729])))"},
      {"V(0)=-dot(q(1:3),V(1:3))/(1+q(0));",
       "(= (V 0) (/ (neg (dot (q (: 1 3)) (V (: 1 3)))) (+ 1 (q 0))));"},
      {"s=k1^2-k2^2 <-> 4*A*[0.666667 0.133333 0.733333];",
       "(= s (<-> (- (^ k1 2) (^ k2 2)) (* (* 4 A) [0.666667 0.133333 0.733333])));"},
      {"B1=0.5*(qinv(x0*r)^d+qinv(x0*r)^s')",
       "(= B1 (* 0.5 (+ (^ (qinv (* x0 r)) d) (^ (qinv (* x0 r)) (° s)))))"},
      {"M = [4-6i 4-6i;4-6i -4+6i];", "(= M [(- 4 6i) (- 4 6i); (- 4 6i) (+ (neg 4) 6i)]);"},
      {"cD1=[52;3^2-5^2+4i*heronf(3,5,sqrt(52))];",
       "(= cD1 [52; (+ (- (^ 3 2) (^ 5 2)) (* 4i (heronf 3 5 (sqrt 52))))]);"},
      {"cR=(x0*r)+1i*(x0*r);", "(= cR (+ (* x0 r) (* 1i (* x0 r))));"},
      {"cD=s'+1i*d;", "(= cD (+ (° s) (* 1i d)));"},
  });
}

TEST_CASE("every transcript line of the page parses", "[core][lang][parser][transcript]") {
  std::istringstream lines(transcripts);
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    ++count;
    INFO("line: " << line);
    CHECK_NOTHROW(parse_program({"<transcript>", line}));
    CHECK(parse_program({"<transcript>", line}).statements.size() == 1);
  }
  CHECK(count == 33);

  SECTION("and the whole text parses as one program") {
    program const p = parse_program({"<transcript>", transcripts});
    REQUIRE(p.statements.size() == 33);
    CHECK(dump(p.statements[2]) == "(* (* V θ) θ)");
    CHECK(dump(p.statements[5]) == "(^ (^ q V) (° q))");
    CHECK(dump(p.statements[6]) == "(= [k1 k2 r] [3 5 [2 4 3 0]]);");
    CHECK(dump(p.statements[23]) == "(^ V (° q))");
    CHECK(dump(p.statements[32]) == "(= cB (^ (qinv cR) cD))");
  }
}

TEST_CASE("spans cover their source", "[core][lang][parser]") {
  std::string const text = "x = (a + b)*qinv(U)";
  program const p = parse_program({"<test>", text});
  REQUIRE(p.statements.size() == 1);
  const auto& a = std::get<assignment>(p.statements[0].node);
  auto spelled = [&](source_span s) { return text.substr(s.offset, s.length); };
  CHECK(spelled(a.target_span) == "x");
  CHECK(spelled(a.value->span) == "(a + b)*qinv(U)");
  const auto& product = std::get<binary>(a.value->node);
  CHECK(spelled(product.lhs->span) == "(a + b)");
  CHECK(spelled(product.rhs->span) == "qinv(U)");
  CHECK(spelled(std::get<call>(product.rhs->node).callee_span) == "qinv");
  CHECK(spelled(p.statements[0].span) == text);

  std::string const multi = "[k1 k2] = f";
  program const q = parse_program({"<test>", multi});
  const auto& m = std::get<multi_assignment>(q.statements[0].node);
  REQUIRE(m.target_spans.size() == 2);
  CHECK(multi.substr(m.target_spans[1].offset, m.target_spans[1].length) == "k2");
}

TEST_CASE("parse_expression_at reads the longest expression and stops", "[core][lang][parser]") {
  source_file const file{"<suite>", "holds transform: U*V == (x0*V)^(U*x0) given V(3) == 0\nnext"};
  std::size_t offset = file.text.find(':') + 1;
  expr_ptr const lhs = parse_expression_at(file, offset);
  CHECK(dump(*lhs) == "(== (* U V) (^ (* x0 V) (* U x0)))");
  CHECK(file.text.substr(offset, 6) == " given");

  offset = file.text.find("given") + 5;
  expr_ptr const given = parse_expression_at(file, offset);
  CHECK(dump(*given) == "(== (V 3) 0)");
  CHECK(offset == file.text.find('\n'));
  CHECK(given->span.offset == file.text.find("V(3)"));

  SECTION("stopping before a token that cannot continue the expression") {
    source_file const f{"<suite>", "a + b; c"};
    std::size_t at = 0;
    CHECK(dump(*parse_expression_at(f, at)) == "(+ a b)");
    CHECK(at == 5);
  }
  SECTION("an invalid character after the expression is left to the caller") {
    source_file const f{"<suite>", "a + b $"};
    std::size_t at = 0;
    CHECK(dump(*parse_expression_at(f, at)) == "(+ a b)");
    CHECK(at == 5);
  }
  SECTION("a missing expression is an error") {
    source_file const f{"<suite>", "holds x:\n"};
    std::size_t at = 8;
    CHECK_THROWS_MATCHES(parse_expression_at(f, at), mathc::error,
                         is_error(error_kind::syntax, "expected an expression, got end of line"));
  }
}

TEST_CASE("deep nesting is an error, not a stack overflow", "[core][lang][parser][nesting]") {
  auto const message = is_error(error_kind::syntax, "expression nested too deeply (more than 256 levels)");
  auto nested_error_offset = [](const std::string& text) -> std::size_t {
    try {
      parse_expression({"<test>", text});
    } catch (const mathc::error& e) {
      if (std::string(e.what()) == "expression nested too deeply (more than 256 levels)") return e.span()->offset;
      throw;
    }
    return std::string::npos;
  };

  SECTION("256 levels parse, 257 do not") {
    CHECK_NOTHROW(parse_expression({"<test>", std::string(256, '(') + "1" + std::string(256, ')')}));
    CHECK_NOTHROW(parse_expression({"<test>", std::string(256, '[') + "1" + std::string(256, ']')}));
    CHECK(nested_error_offset(std::string(257, '(') + "1" + std::string(257, ')')) == 256);
  }
  SECTION("10,000 open parentheses or brackets") {
    CHECK_THROWS_MATCHES(parse_expression({"<test>", std::string(10000, '(')}), mathc::error, message);
    CHECK_THROWS_MATCHES(parse_expression({"<test>", std::string(10000, '[')}), mathc::error, message);
    CHECK(nested_error_offset(std::string(10000, '[')) == 256);
    CHECK_THROWS_MATCHES(parse_program({"<test>", "x = " + std::string(10000, '(')}), mathc::error, message);
  }
  SECTION("nested calls") {
    std::string text;
    for (int i = 0; i < 10000; ++i) text += "f(";
    CHECK_THROWS_MATCHES(parse_expression({"<test>", text}), mathc::error, message);
  }
  SECTION("signs and parentheses: -(-(-(...") {
    std::string text;
    for (int i = 0; i < 100000; ++i) text += "-(";
    text += "1" + std::string(100000, ')');
    CHECK(nested_error_offset(text) == 256);
    CHECK_THROWS_MATCHES(parse_expression({"<test>", std::string(100000, '-') + "1"}), mathc::error, message);
    CHECK_THROWS_MATCHES(parse_expression({"<test>", "2^" + std::string(100000, '-') + "1"}), mathc::error, message);
  }
  SECTION("a 100,000-long left-associative chain parses, since it nests nothing") {
    for (const char* op : {"+", "*", "^", "<->"}) {
      INFO("operator " << op);
      std::string text = "1";
      for (int i = 0; i < 100000; ++i) text += std::string(op) + "1";
      expr_ptr e;
      REQUIRE_NOTHROW(e = parse_expression({"<test>", text}));
      CHECK(e->span.length == text.size());
      // Dumping and destroying the tree, 100,000 deep, do not recurse either.
      CHECK(dump(*e).size() > text.size());
    }
    std::string conjugates = "q" + std::string(100000, '\'');
    CHECK_NOTHROW(parse_expression({"<test>", conjugates}));
  }
}
