// SPDX-License-Identifier: GPL-2.0-or-later
// symbolic/size.hpp: how large an expression is, counted only as far as a bound, so that asking whether a tree of
// millions of nodes is "small" costs the bound, not the tree.
#pragma once

#include <ginac/ex.h>

#include <cstddef>

namespace mathc::sym {

/// The number of nodes of `e` in preorder, counted only as far as `bound` + 1: the result is over `bound`
/// exactly when `e` has more than `bound` nodes.
inline std::size_t nodes_up_to(const GiNaC::ex& e, std::size_t bound) {
  std::size_t count = 0;
  for (auto it = e.preorder_begin(); it != e.preorder_end() && count <= bound; ++it) ++count;
  return count;
}

}  // namespace mathc::sym
