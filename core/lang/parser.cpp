// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/parser.cpp: a recursive descent parser with one token of lookahead, one function per rule of
// docs/language.md. Left-associative operators are loops, so a long chain `1+1+...+1` uses no stack; the
// rules that do recurse (brackets, parentheses, prefix signs) count their depth and stop at max_nesting.
#include "core/lang/parser.hpp"

#include "core/lang/builtins.hpp"
#include "core/lang/definitions.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/lang/lexer.hpp"
#include "core/lang/token.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mathc::lang {

namespace {

/// What the innermost open bracket is; it decides what a newline and a space mean.
enum class context {
  top,      ///< a newline ends the statement
  paren,    ///< `( )` of a group or a call: a newline is a space
  bracket,  ///< `[ ]`: a newline ends a row, and spaces separate elements
};

template <class Node>
expr_ptr make(Node node, source_span span) {
  auto e = std::make_unique<expr>();
  e->node = std::move(node);
  e->span = span;
  return e;
}

class parser {
 public:
  parser(const source_file& file, std::size_t offset, std::shared_ptr<const source_file> shared = nullptr)
      : file_(file), shared_(std::move(shared)), text_(file.text), lexer_(file.text, offset) {
    current_ = lexer_.next();
  }

  program parse_program();
  definitions parse_definitions(definitions_kind kind);
  expr_ptr parse_whole_expression();
  expr_ptr parse_expression();

 private:
  /// Counts one level of nesting for as long as it lives.
  class nesting {
   public:
    nesting(parser& p, const token& at) : p_(p) {
      if (p_.depth_ >= max_nesting)
        throw error("expression nested too deeply (more than " + std::to_string(max_nesting) + " levels)", at.span,
                    error_kind::syntax);
      ++p_.depth_;
    }
    ~nesting() { --p_.depth_; }
    nesting(const nesting&) = delete;
    nesting& operator=(const nesting&) = delete;

   private:
    parser& p_;
  };

  /// Enters a bracket for as long as it lives.
  class inside {
   public:
    inside(parser& p, context c) : p_(p) { p_.contexts_.push_back(c); }
    ~inside() { p_.contexts_.pop_back(); }
    inside(const inside&) = delete;
    inside& operator=(const inside&) = delete;

   private:
    parser& p_;
  };

  context innermost() const { return contexts_.back(); }

  /// The lookahead token; inside parentheses a newline is skipped as a space.
  const token& peek() {
    while (current_.kind == token_kind::newline && innermost() == context::paren) current_ = lexer_.next();
    return current_;
  }
  bool at(token_kind kind) { return peek().kind == kind; }
  token take() {
    token const t = peek();
    current_ = lexer_.next();
    return t;
  }

  /// "expected X, got Y" at `got`; an invalid token is reported as what is wrong with it instead.
  [[noreturn]] void fail(const std::string& expected, const token& got) const {
    if (got.kind == token_kind::invalid)
      throw error(std::string(got.problem) + " " + describe(got, text_), got.span, error_kind::syntax);
    throw error("expected " + expected + ", got " + describe(got, text_), got.span, error_kind::syntax);
  }

  /// A ':' outside an argument: Octave's `1:4`, which Math-c has only as an index.
  [[noreturn]] static void fail_range(const token& colon) {
    throw error("a range a:b is only an index in Math-c, as in q(1:3); write a vector's elements: [1 2 3 4]",
                colon.span, error_kind::syntax);
  }

  /// True if `t` can begin an expression (so, inside brackets, a new element).
  static bool starts_expression(const token& t) {
    switch (t.kind) {
      case token_kind::number:
      case token_kind::imaginary:
      case token_kind::identifier:
      case token_kind::lparen:
      case token_kind::lbracket:
      case token_kind::plus:
      case token_kind::minus:
        return true;
      default:
        return false;
    }
  }

  /// True at an identifier spelled `word`.
  bool at_word(std::string_view word) {
    return at(token_kind::identifier) && text_.substr(peek().span.offset, peek().span.length) == word;
  }
  std::string spelling(const token& t) const { return std::string(text_.substr(t.span.offset, t.span.length)); }
  /// The token after the lookahead one.
  token peek_second() {
    peek();
    lexer probe = lexer_;
    return probe.next();
  }
  /// `line:col` of `span`, for messages that point at another place.
  std::string where(source_span span) const { return position(file_, span); }
  /// The file as a shared_ptr, for the definitions that keep it; a copy when the caller gave none.
  std::shared_ptr<const source_file> shared_file() {
    if (!shared_) shared_ = std::make_shared<const source_file>(file_);
    return shared_;
  }
  /// A statement's end: an optional ';' or ',', then a newline or the end of input.
  void end_of_line(const char* after);

  /// A statement or, at `function`, a definition; `defined` holds the file's functions so far.
  statement parse_top_statement(std::map<std::string, source_span>& defined);
  std::shared_ptr<const function_definition> parse_function();
  void parse_rebind(definitions& out);
  statement parse_statement();
  statement make_assignment(expr_ptr target, expr_ptr value);
  expr_ptr parse_concat();
  expr_ptr parse_additive();
  expr_ptr parse_multiplicative();
  expr_ptr parse_unary();
  expr_ptr parse_power();
  expr_ptr parse_power_operand();
  expr_ptr parse_postfix();
  expr_ptr parse_primary();
  expr_ptr parse_group();
  expr_ptr parse_call(const token& callee);
  expr_ptr parse_argument();
  expr_ptr parse_matrix();

  const source_file& file_;
  std::shared_ptr<const source_file> shared_;
  std::string_view text_;
  lexer lexer_;
  token current_;
  std::vector<context> contexts_{context::top};
  int depth_ = 0;
};

/// program: { separator | statement }
/// separator: newline | ';' | ','
program parser::parse_program() {
  program p;
  std::map<std::string, source_span> defined;
  while (!at(token_kind::end)) {
    if (at(token_kind::newline) || at(token_kind::semicolon) || at(token_kind::comma)) {
      take();
      continue;
    }
    p.statements.push_back(parse_top_statement(defined));
  }
  return p;
}

statement parser::parse_top_statement(std::map<std::string, source_span>& defined) {
  if (!at_word("function")) return parse_statement();
  statement s;
  auto f = parse_function();
  if (auto it = defined.find(f->name); it != defined.end())
    throw error("redefining '" + f->name + "' (first defined at " + where(it->second) + ")", f->name_span,
                error_kind::syntax);
  defined[f->name] = f->span;
  s.span = f->span;
  s.node = function_statement{std::move(f)};
  return s;
}

void parser::end_of_line(const char* after) {
  if (at(token_kind::semicolon) || at(token_kind::comma)) take();
  if (!at(token_kind::newline) && !at(token_kind::end)) fail(std::string("end of line after ") + after, peek());
}

/// function: 'function' [ outputs '=' ] NAME [ '(' [ NAME { ',' NAME } ] ')' ] body ( 'end' | 'endfunction' )
/// outputs: NAME | '[' [ NAME { [ ',' ] NAME } ] ']'
/// body: { separator | statement }, where `end` or `endfunction` alone on its line closes the function
// `end` is a keyword only there: anywhere else it is an ordinary name.
std::shared_ptr<const function_definition> parser::parse_function() {
  auto f = std::make_shared<function_definition>();
  token const keyword = take();
  auto check_unique = [&](const std::vector<std::string>& names, const token& t, const char* what) {
    for (const auto& n : names)
      if (n == spelling(t)) throw error(std::string(what) + " '" + n + "' appears twice", t.span, error_kind::syntax);
  };
  if (at(token_kind::lbracket)) {
    take();
    while (!at(token_kind::rbracket)) {
      if (!f->outputs.empty() && at(token_kind::comma)) take();
      if (!at(token_kind::identifier)) fail("an output name or ']'", peek());
      token const t = take();
      check_unique(f->outputs, t, "output");
      f->outputs.push_back(spelling(t));
      f->output_spans.push_back(t.span);
    }
    take();
    if (!at(token_kind::assign)) fail("'=' after the outputs", peek());
    take();
  } else if (at(token_kind::identifier) && peek_second().kind == token_kind::assign) {
    token const t = take();
    f->outputs.push_back(spelling(t));
    f->output_spans.push_back(t.span);
    take();
  }
  if (!at(token_kind::identifier)) fail("the function's name", peek());
  token const name = take();
  f->name = spelling(name);
  f->name_span = name.span;
  if (find_builtin(f->name))
    throw error("'" + f->name + "' is a built-in function and cannot be redefined (a variant file can rebind it)",
                name.span, error_kind::syntax);
  if (find_constant(f->name))
    throw error("'" + f->name + "' is a constant and cannot be a function", name.span, error_kind::syntax);
  if (f->name == "function" || f->name == "end" || f->name == "endfunction")
    throw error("'" + f->name + "' is a keyword and cannot be a function's name", name.span, error_kind::syntax);
  if (at(token_kind::lparen)) {
    inside const in(*this, context::paren);
    take();
    while (!at(token_kind::rparen)) {
      if (!f->params.empty()) {
        if (!at(token_kind::comma)) fail("',' or ')' in the parameter list", peek());
        take();
      }
      if (!at(token_kind::identifier)) fail("a parameter name", peek());
      token const t = take();
      check_unique(f->params, t, "parameter");
      f->params.push_back(spelling(t));
      f->param_spans.push_back(t.span);
    }
    take();
  }
  end_of_line("the function's header");
  std::string const opened = where(keyword.span);
  for (;;) {
    if (at(token_kind::newline) || at(token_kind::semicolon) || at(token_kind::comma)) {
      take();
      continue;
    }
    if (at(token_kind::end)) fail("'end' to close function '" + f->name + "' (opened at " + opened + ")", peek());
    if (at_word("end") || at_word("endfunction")) {
      token_kind const next = peek_second().kind;
      if (next == token_kind::newline || next == token_kind::end || next == token_kind::semicolon ||
          next == token_kind::comma) {
        token const close = take();
        end_of_line("'end'");
        f->span = merge(keyword.span, close.span);
        break;
      }
    }
    if (at_word("function"))
      throw error("a function cannot be defined inside another (function '" + f->name + "', opened at " + opened +
                      ", has no 'end' before this)",
                  peek().span, error_kind::syntax);
    f->body.push_back(parse_statement());
  }
  f->file = shared_file();
  return f;
}

/// definitions: { separator | function | 'variant' NAME | rebind }
// 'variant' and 'rebind' only in a variant file, whose 'variant' line comes before anything else.
definitions parser::parse_definitions(definitions_kind kind) {
  definitions out;
  std::map<std::string, source_span> defined;
  bool const variant = kind == definitions_kind::variant;
  while (!at(token_kind::end)) {
    if (at(token_kind::newline) || at(token_kind::semicolon) || at(token_kind::comma)) {
      take();
      continue;
    }
    if (variant && at_word("variant")) {
      token const t = take();
      if (!out.variant.empty())
        throw error("a second 'variant' line (this file is variant '" + out.variant + "')", t.span, error_kind::syntax);
      if (!at(token_kind::identifier)) fail("the variant's name", peek());
      out.variant = spelling(take());
      end_of_line("the variant's name");
      continue;
    }
    if (variant && out.variant.empty()) fail("'variant NAME' first", peek());
    if (variant && at_word("rebind")) {
      parse_rebind(out);
      continue;
    }
    if (!at_word("function"))
      fail(variant ? "'rebind', 'function' or end of input" : "'function', a comment or end of input", peek());
    statement s = parse_top_statement(defined);
    auto f = std::get<function_statement>(s.node).definition;
    out.functions[f->name] = std::move(f);
  }
  if (variant && out.variant.empty()) fail("a 'variant NAME' line", peek());
  return out;
}

/// rebind: 'rebind' [ 'default' | 'dual' ] target '=' expression
/// target: NAME '(' param { ',' param } ')' | NAME ( '*' | '^' ) NAME | NAME ( '°' | "'" )
/// param: NAME [ ':' KIND ]
void parser::parse_rebind(definitions& out) {
  token const keyword = take();
  auto r = std::make_shared<rebinding>();
  if ((at_word("default") || at_word("dual")) && peek_second().kind == token_kind::identifier)
    r->mode = parse_mode(spelling(take()));
  if (!at(token_kind::identifier)) fail("a built-in call 'NAME(...)', 'U * V', 'U ^ V' or 'U°' after 'rebind'", peek());
  token const first = take();
  auto add_param = [&](const token& t) {
    for (const auto& p : r->params)
      if (p == spelling(t)) throw error("parameter '" + p + "' appears twice", t.span, error_kind::syntax);
    r->params.push_back(spelling(t));
    r->kinds.push_back(std::nullopt);
  };
  source_span target_span = first.span;
  if (at(token_kind::lparen)) {
    r->spelling = spelling(first);
    auto const info = find_builtin(r->spelling);
    if (!info) {
      if (find_constant(r->spelling))
        throw error("cannot rebind '" + r->spelling + "': it is a constant, not a built-in function", first.span,
                    error_kind::syntax);
      throw error("cannot rebind '" + r->spelling + "': not a built-in function", first.span, error_kind::syntax);
    }
    if (info->id == builtin::quaternion_mode)
      throw error("cannot rebind 'QuaternionMode': it sets the mode, it computes nothing", first.span,
                  error_kind::syntax);
    r->target = info->id;
    inside const in(*this, context::paren);
    token const open = take();
    while (!at(token_kind::rparen)) {
      if (!r->params.empty()) {
        if (!at(token_kind::comma)) fail("',' or ')' in the parameter list", peek());
        take();
      }
      if (!at(token_kind::identifier)) fail("a parameter name", peek());
      add_param(take());
      if (at(token_kind::colon)) {
        take();
        if (!at(token_kind::identifier)) fail("a kind (real, complex, quat or cquat)", peek());
        token const k = take();
        auto const kind = parse_input_kind(spelling(k));
        if (!kind)
          throw error("unknown kind '" + spelling(k) + "' (expected real, complex, quat or cquat)", k.span,
                      error_kind::syntax);
        r->kinds.back() = kind;
      }
    }
    token const close = take();
    if (static_cast<int>(r->params.size()) != info->arity)
      throw error(r->spelling + " takes " + std::to_string(info->arity) + " argument" + (info->arity == 1 ? "" : "s") +
                      ", the rebinding has " + std::to_string(r->params.size()),
                  merge(open.span, close.span), error_kind::syntax);
  } else if (at(token_kind::star) || at(token_kind::caret)) {
    token const op = take();
    r->target = op.kind == token_kind::star ? quat_operator::cb : quat_operator::hamilton;
    r->spelling = op.kind == token_kind::star ? "*" : "^";
    target_span = op.span;
    add_param(first);
    if (!at(token_kind::identifier)) fail("a parameter name after '" + r->spelling + "'", peek());
    add_param(take());
  } else if (at(token_kind::degree) || at(token_kind::apostrophe)) {
    target_span = take().span;
    r->target = quat_operator::conj;
    r->spelling = "°";
    add_param(first);
  } else if (at(token_kind::plus) || at(token_kind::minus) || at(token_kind::slash) || at(token_kind::concat) ||
             at(token_kind::equal_equal)) {
    token const op = peek();
    throw error("cannot rebind '" + spelling(op) +
                    "': only the quaternion operators '*' (the CB product), '^' (the Hamilton product) and "
                    "'°' can be rebound",
                op.span, error_kind::syntax);
  } else {
    fail("'(', '*', '^' or '°' after '" + spelling(first) + "'", peek());
  }
  if (!at(token_kind::assign)) fail("'=' and the rebinding's expression", peek());
  take();
  r->body = parse_expression();
  end_of_line("the rebinding");
  r->span = merge(keyword.span, r->body->span);
  r->file = shared_file();
  for (const auto& q : out.rebindings)
    if (overlap(*q, *r))
      throw error("rebinding '" + r->spelling + "' twice (first at " + where(q->span) + ")", target_span,
                  error_kind::syntax);
  out.rebindings.push_back(std::move(r));
}

/// statement: expression [ '=' expression ] [ ';' | ',' ]   -- then a newline or the end
// The left side is parsed as an expression and then turned into a target: NAME, NAME '(' args ')', or
// '[' NAME { [','] NAME } ']'.
statement parser::parse_statement() {
  expr_ptr first = parse_expression();
  statement s;
  if (at(token_kind::assign)) {
    take();
    expr_ptr value = parse_expression();
    s = make_assignment(std::move(first), std::move(value));
  } else {
    s.span = first->span;
    s.node = expression_statement{std::move(first)};
  }
  if (at(token_kind::semicolon)) {
    take();
    s.silent = true;
  } else if (at(token_kind::comma)) {
    take();
  } else if (at(token_kind::colon)) {
    fail_range(peek());
  } else if (!at(token_kind::newline) && !at(token_kind::end)) {
    fail("';', ',' or end of line", peek());
  }
  return s;
}

statement parser::make_assignment(expr_ptr target, expr_ptr value) {
  statement s;
  s.span = merge(target->span, value->span);
  // `(a) = 1` is rejected as Octave does; the span of a parenthesized expression starts at its '('.
  auto const bare = [&](const expr& e) { return text_[e.span.offset] != '('; };
  if (auto* n = std::get_if<name>(&target->node); n && bare(*target)) {
    s.node = assignment{n->id, target->span, {}, std::move(value)};
    return s;
  }
  if (auto* c = std::get_if<call>(&target->node); c && bare(*target) && !c->args.empty()) {
    s.node = assignment{c->callee, c->callee_span, std::move(c->args), std::move(value)};
    return s;
  }
  if (auto* m = std::get_if<matrix>(&target->node); m && bare(*target) && m->rows.size() == 1) {
    multi_assignment multi;
    for (const auto& element : m->rows[0]) {
      auto* n = std::get_if<name>(&element->node);
      if (!n || !bare(*element)) throw error("invalid assignment target", element->span, error_kind::syntax);
      multi.targets.push_back(n->id);
      multi.target_spans.push_back(element->span);
    }
    multi.value = std::move(value);
    s.node = std::move(multi);
    return s;
  }
  throw error("invalid assignment target", target->span, error_kind::syntax);
}

/// expression: concat [ '==' concat ]
// `==` is not associative, and appears only at the top of an expression: not inside ( ), [ ] or arguments.
expr_ptr parser::parse_expression() {
  expr_ptr lhs = parse_concat();
  if (!at(token_kind::equal_equal)) return lhs;
  take();
  expr_ptr rhs = parse_concat();
  if (at(token_kind::equal_equal)) throw error("'==' cannot be chained", peek().span, error_kind::syntax);
  source_span const span = merge(lhs->span, rhs->span);
  return make(binary{binary_op::equal, std::move(lhs), std::move(rhs)}, span);
}

/// concat: additive { '<->' additive }
expr_ptr parser::parse_concat() {
  expr_ptr lhs = parse_additive();
  while (at(token_kind::concat)) {
    take();
    expr_ptr rhs = parse_additive();
    source_span const span = merge(lhs->span, rhs->span);
    lhs = make(binary{binary_op::concat, std::move(lhs), std::move(rhs)}, span);
  }
  return lhs;
}

/// additive: multiplicative { ('+' | '-') multiplicative }
// Directly inside [ ], a sign with a space before it and none after it starts a new element: `[4 -6i]`.
expr_ptr parser::parse_additive() {
  expr_ptr lhs = parse_multiplicative();
  while (at(token_kind::plus) || at(token_kind::minus)) {
    token const op = peek();
    if (innermost() == context::bracket && op.space_before && !op.space_after) break;
    take();
    expr_ptr rhs = parse_multiplicative();
    source_span const span = merge(lhs->span, rhs->span);
    binary_op const kind = op.kind == token_kind::plus ? binary_op::add : binary_op::subtract;
    lhs = make(binary{kind, std::move(lhs), std::move(rhs)}, span);
  }
  return lhs;
}

/// multiplicative: unary { ('*' | '/') unary }
expr_ptr parser::parse_multiplicative() {
  expr_ptr lhs = parse_unary();
  while (at(token_kind::star) || at(token_kind::slash)) {
    binary_op const kind = take().kind == token_kind::star ? binary_op::multiply : binary_op::divide;
    expr_ptr rhs = parse_unary();
    source_span const span = merge(lhs->span, rhs->span);
    lhs = make(binary{kind, std::move(lhs), std::move(rhs)}, span);
  }
  return lhs;
}

/// unary: ('-' | '+') unary | power
// So `-2^2` is `-(2^2)`.
expr_ptr parser::parse_unary() {
  if (!at(token_kind::minus) && !at(token_kind::plus)) return parse_power();
  token const op = peek();
  nesting const level(*this, op);
  take();
  expr_ptr operand = parse_unary();
  source_span const span = merge(op.span, operand->span);
  unary_op const kind = op.kind == token_kind::minus ? unary_op::negate : unary_op::plus;
  return make(unary{kind, std::move(operand)}, span);
}

/// power: postfix { '^' power_operand }
// Left-associative, as in Octave: `q^V^q°` is `(q^V)^(q°)`.
expr_ptr parser::parse_power() {
  expr_ptr lhs = parse_postfix();
  while (at(token_kind::caret)) {
    take();
    expr_ptr rhs = parse_power_operand();
    source_span const span = merge(lhs->span, rhs->span);
    lhs = make(binary{binary_op::power, std::move(lhs), std::move(rhs)}, span);
  }
  return lhs;
}

/// power_operand: ('-' | '+') power_operand | postfix
// The sign binds only the operand: `2^-1^2` is `(2^(-1))^2`, as in Octave.
expr_ptr parser::parse_power_operand() {
  if (!at(token_kind::minus) && !at(token_kind::plus)) return parse_postfix();
  token const op = peek();
  nesting const level(*this, op);
  take();
  expr_ptr operand = parse_power_operand();
  source_span const span = merge(op.span, operand->span);
  unary_op const kind = op.kind == token_kind::minus ? unary_op::negate : unary_op::plus;
  return make(unary{kind, std::move(operand)}, span);
}

/// postfix: primary { '°' | ''' }
expr_ptr parser::parse_postfix() {
  expr_ptr operand = parse_primary();
  while (at(token_kind::degree) || at(token_kind::apostrophe)) {
    source_span const span = merge(operand->span, take().span);
    operand = make(conjugate{std::move(operand)}, span);
  }
  return operand;
}

/// primary: number | imaginary | NAME | call | group | matrix
expr_ptr parser::parse_primary() {
  token const t = peek();
  switch (t.kind) {
    case token_kind::number:
    case token_kind::imaginary:
      take();
    {
      bool const imaginary = t.kind == token_kind::imaginary;
      std::string digits = spelling(t);
      if (imaginary) digits.pop_back();
      return make(number{t.value, imaginary, std::move(digits)}, t.span);
    }
    case token_kind::identifier: {
      take();
      // Inside [ ], `a (1)` is two elements and `a(1)` one call.
      if (at(token_kind::lparen) && !(innermost() == context::bracket && peek().space_before)) return parse_call(t);
      return make(name{std::string(text_.substr(t.span.offset, t.span.length))}, t.span);
    }
    case token_kind::lparen:
      return parse_group();
    case token_kind::lbracket:
      return parse_matrix();
    default:
      fail("an expression", t);
  }
}

/// group: '(' concat ')'
// The group's span includes its parentheses.
expr_ptr parser::parse_group() {
  token const open = peek();
  nesting const level(*this, open);
  inside const in(*this, context::paren);
  take();
  expr_ptr e = parse_concat();
  if (!at(token_kind::rparen)) fail("')' to close '('", peek());
  e->span = merge(open.span, take().span);
  return e;
}

/// call: NAME '(' [ argument { ',' argument } ] ')'
expr_ptr parser::parse_call(const token& callee) {
  token const open = peek();
  nesting const level(*this, open);
  inside const in(*this, context::paren);
  take();
  call c{std::string(text_.substr(callee.span.offset, callee.span.length)), callee.span, {}};
  if (!at(token_kind::rparen)) {
    c.args.push_back(parse_argument());
    while (at(token_kind::comma)) {
      take();
      c.args.push_back(parse_argument());
    }
    if (!at(token_kind::rparen)) fail("')' to close '('", peek());
  }
  source_span const span = merge(callee.span, take().span);
  return make(std::move(c), span);
}

/// argument: concat [ ':' concat ]
expr_ptr parser::parse_argument() {
  expr_ptr first = parse_concat();
  if (!at(token_kind::colon)) return first;
  take();
  expr_ptr last = parse_concat();
  source_span const span = merge(first->span, last->span);
  return make(range{std::move(first), std::move(last)}, span);
}

/// matrix: '[' { row | row_separator } ']'
/// row: concat { [','] concat }
/// row_separator: ';' | newline
// Elements need no ',' between them: after a complete element, a token that can start an expression starts
// the next one. Empty rows (`[1 2;;3 4]`, a newline after '[') are dropped.
expr_ptr parser::parse_matrix() {
  token const open = peek();
  nesting const level(*this, open);
  inside const in(*this, context::bracket);
  take();
  matrix m;
  std::vector<expr_ptr> row;
  auto end_row = [&] {
    if (!row.empty()) m.rows.push_back(std::move(row));
    row.clear();
  };
  while (!at(token_kind::rbracket)) {
    token const t = peek();
    if (t.kind == token_kind::semicolon || t.kind == token_kind::newline) {
      take();
      end_row();
    } else if (t.kind == token_kind::comma && !row.empty()) {
      take();
      if (!starts_expression(peek())) fail("an expression", peek());
      row.push_back(parse_concat());
    } else if (starts_expression(t)) {
      row.push_back(parse_concat());
    } else if (t.kind == token_kind::comma) {
      fail("an expression", t);
    } else if (t.kind == token_kind::colon) {
      fail_range(t);
    } else {
      fail("']' to close '['", t);
    }
  }
  end_row();
  source_span const span = merge(open.span, take().span);
  return make(std::move(m), span);
}

expr_ptr parser::parse_whole_expression() {
  while (at(token_kind::newline)) take();
  expr_ptr e = parse_expression();
  while (at(token_kind::newline)) take();
  if (!at(token_kind::end)) fail("end of input", peek());
  return e;
}

}  // namespace

program parse_program(const source_file& file) { return parser(file, 0).parse_program(); }

definitions parse_definitions(std::shared_ptr<const source_file> file, definitions_kind kind) {
  const source_file& f = *file;
  return parser(f, 0, std::move(file)).parse_definitions(kind);
}

expr_ptr parse_expression(const source_file& file) { return parser(file, 0).parse_whole_expression(); }

expr_ptr parse_expression_at(const source_file& file, std::size_t& offset) {
  expr_ptr e = parser(file, offset).parse_expression();
  offset = e->span.end();
  return e;
}

}  // namespace mathc::lang
