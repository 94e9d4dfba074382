// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/value.hpp: a Math-c value, a matrix of backend elements. The numeric backend's element holds one
// number per trial of a batch, the symbolic backend's one expression, so the evaluator walks a tree once for a
// whole batch and its shape rules (what `*` means between two operands) are written once for both backends.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace mathc::lang {

template <class Element>
struct basic_value {
  std::size_t rows = 0, cols = 0;
  /// The value's kind, decided statically: complex once an imaginary literal or a complex input flows into it,
  /// even where its imaginary part happens to be 0 (so `qinv` takes its complex-quaternion meaning).
  bool complex = false;
  std::vector<Element> elements;  ///< column-major, rows * cols of them

  Element& operator()(std::size_t r, std::size_t c) { return elements[c * rows + r]; }
  const Element& operator()(std::size_t r, std::size_t c) const { return elements[c * rows + r]; }
  std::size_t size() const { return elements.size(); }
  bool is_scalar() const { return rows == 1 && cols == 1; }
  bool is_empty() const { return elements.empty(); }
  /// A 1x4 or 4x1 vector: what `*` and `^` take for quaternions.
  bool is_quat() const { return (rows == 1 && cols == 4) || (rows == 4 && cols == 1); }
  bool is_vector() const { return rows == 1 || cols == 1; }
};

/// "1x4", as messages name a shape.
template <class Element>
std::string shape_of(const basic_value<Element>& v) {
  return std::to_string(v.rows) + "x" + std::to_string(v.cols);
}

}  // namespace mathc::lang
