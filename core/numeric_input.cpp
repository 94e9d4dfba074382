// SPDX-License-Identifier: GPL-2.0-or-later
// core/numeric_input.cpp: one element per component, the component's row of lanes.
#include "core/numeric_input.hpp"

#include "core/lang/error.hpp"

#include <string>

namespace mathc::num {

numeric_backend::value numeric_input(const numeric_backend& b, lang::input_kind kind,
                                     const Eigen::Ref<const Eigen::MatrixXcd>& lanes_by_component) {
  auto const n = static_cast<Eigen::Index>(lang::components(kind));
  if (lanes_by_component.rows() != n || lanes_by_component.cols() != b.lanes())
    throw error(std::string("numeric_input: a ") + lang::to_string(kind) + " over " + std::to_string(b.lanes()) +
                " lanes needs a " + std::to_string(n) + "x" + std::to_string(b.lanes()) + " matrix, got " +
                std::to_string(lanes_by_component.rows()) + "x" + std::to_string(lanes_by_component.cols()));
  numeric_backend::value v;
  v.rows = 1;
  v.cols = static_cast<std::size_t>(n);
  v.complex = lang::is_complex(kind);
  for (Eigen::Index k = 0; k < n; ++k) {
    auto const row = lanes_by_component.row(k).transpose().array();
    v.elements.push_back(v.complex ? lane_column(row.real(), row.imag()) : lane_column(row.real()));
  }
  return v;
}

}  // namespace mathc::num
