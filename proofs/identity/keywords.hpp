// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/identity/keywords.hpp: `run -k EXPR`, pytest's keyword expressions: words matched as substrings of an
// identity's `suite.name`, case-insensitively, joined by `and`, `or`, `not` and parentheses.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace mathc::proofs {

class keyword_expression {
 public:
  /// `text` parsed: `cb and not assoc`, `(inverse or qinv) and dual`. A malformed one is a mathc::error naming
  /// the column and what was expected there.
  explicit keyword_expression(std::string_view text);
  ~keyword_expression();
  keyword_expression(keyword_expression&&) noexcept;
  keyword_expression& operator=(keyword_expression&&) noexcept;

  /// Whether `qualified` (`suite.name`) satisfies the expression.
  bool matches(std::string_view qualified) const;

  struct node;

 private:
  std::unique_ptr<node> root_;
};

}  // namespace mathc::proofs
