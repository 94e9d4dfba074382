// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/parser.hpp: the Math-c parser, recursive descent, one function per grammar rule
// (docs/language.md has the grammar). Errors are of kind `syntax`, at the span of the offending token.
#pragma once

#include "core/lang/ast.hpp"
#include "core/lang/source.hpp"

#include <cstddef>

namespace mathc::lang {

/// Statements separated by newlines, `,` or `;` (a `;` also silences the statement before it).
program parse_program(const source_file& file);

/// One expression filling all of `file.text` (surrounding whitespace and comments allowed).
expr_ptr parse_expression(const source_file& file);

/// The longest expression starting at `offset` in `file.text`, stopping before the first token that cannot
/// continue it (the suite parser uses this to read `LHS == RHS given P == Q`); `offset` is moved past it.
/// Spans are offsets in the whole file.
expr_ptr parse_expression_at(const source_file& file, std::size_t& offset);

/// The most deeply nested brackets and operands the parser accepts before it reports an error instead of
/// exhausting the stack.
inline constexpr int max_nesting = 256;

}  // namespace mathc::lang
