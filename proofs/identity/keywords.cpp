// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/identity/keywords.cpp: a recursive-descent parser, `or` binding loosest, then `and`, then `not`.
#include "proofs/identity/keywords.hpp"

#include "core/lang/error.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

namespace mathc::proofs {

struct keyword_expression::node {
  enum class kind { word, all, any, negation } what = kind::word;
  std::string word;  ///< lower case
  std::vector<std::unique_ptr<node>> parts;
};

namespace {

using node = keyword_expression::node;

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

class parser {
 public:
  explicit parser(std::string_view text) : text_(text) {}

  std::unique_ptr<node> whole() {
    auto e = either();
    skip_space();
    if (at_ < text_.size()) fail("expected 'and', 'or' or the end, got '" + next_token() + "'");
    return e;
  }

 private:
  std::unique_ptr<node> either() { return joined(node::kind::any, "or", &parser::both); }
  std::unique_ptr<node> both() { return joined(node::kind::all, "and", &parser::unary); }

  /// One or more `operand`s with `word` between them; one alone is itself.
  std::unique_ptr<node> joined(node::kind kind, std::string_view word, std::unique_ptr<node> (parser::*operand)()) {
    auto first = (this->*operand)();
    if (!keyword(word)) return first;
    auto n = std::make_unique<node>();
    n->what = kind;
    n->parts.push_back(std::move(first));
    do n->parts.push_back((this->*operand)());
    while (keyword(word));
    return n;
  }

  std::unique_ptr<node> unary() {
    if (keyword("not")) {
      auto n = std::make_unique<node>();
      n->what = node::kind::negation;
      n->parts.push_back(unary());
      return n;
    }
    skip_space();
    if (at_ < text_.size() && text_[at_] == '(') {
      ++at_;
      auto inner = either();
      skip_space();
      if (at_ >= text_.size() || text_[at_] != ')') fail("expected ')' to close the '('");
      ++at_;
      return inner;
    }
    std::string const word = next_token();
    if (word.empty() || word == ")" || word == "and" || word == "or")
      fail(word.empty() ? "expected a word, got the end" : "expected a word, got '" + word + "'");
    at_ += word.size();
    auto n = std::make_unique<node>();
    n->word = lower(word);
    return n;
  }

  /// Consumes `word` when it is the next token.
  bool keyword(std::string_view word) {
    skip_space();
    if (next_token() != word) return false;
    at_ += word.size();
    return true;
  }

  /// The token at the cursor, not consumed: a parenthesis, or a run of anything else but spaces.
  std::string next_token() {
    skip_space();
    if (at_ >= text_.size()) return "";
    if (text_[at_] == '(' || text_[at_] == ')') return std::string(1, text_[at_]);
    std::size_t end = at_;
    while (end < text_.size() && !std::isspace(static_cast<unsigned char>(text_[end])) && text_[end] != '(' &&
           text_[end] != ')')
      ++end;
    return std::string(text_.substr(at_, end - at_));
  }

  void skip_space() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw error("-k '" + std::string(text_) + "': at column " + std::to_string(at_ + 1) + ": " + what);
  }

  std::string_view text_;
  std::size_t at_ = 0;
};

bool evaluate(const node& n, const std::string& name) {
  switch (n.what) {
    case node::kind::word: return name.find(n.word) != std::string::npos;
    case node::kind::negation: return !evaluate(*n.parts[0], name);
    case node::kind::all:
      return std::all_of(n.parts.begin(), n.parts.end(), [&](const auto& p) { return evaluate(*p, name); });
    case node::kind::any:
      return std::any_of(n.parts.begin(), n.parts.end(), [&](const auto& p) { return evaluate(*p, name); });
  }
  return false;
}

}  // namespace

keyword_expression::keyword_expression(std::string_view text) : root_(parser(text).whole()) {}
keyword_expression::~keyword_expression() = default;
keyword_expression::keyword_expression(keyword_expression&&) noexcept = default;
keyword_expression& keyword_expression::operator=(keyword_expression&&) noexcept = default;

bool keyword_expression::matches(std::string_view qualified) const { return evaluate(*root_, lower(qualified)); }

}  // namespace mathc::proofs
