// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/builtin_member.hpp: from a built-in to the backend member of its name, made from the list
// core/lang/builtins.inc. builtin_member<builtin::qinv>::call(b, q, complex, mode) is b.qinv(q, complex, mode),
// and with_builtin(id, f) calls f.template operator()<F>() with the run-time id as the constant F, so that the
// evaluator names each member without a switch of its own. What each member takes: core/lang/backend.hpp.
#pragma once

#include "core/lang/builtins.hpp"

#include <utility>

namespace mathc::lang {

/// Calls the member of a backend that computes `F`; it exists only where the backend has that member with those
/// arguments, so the concept lang::backend can ask for it.
template <builtin F>
struct builtin_member;

#define MATHC_BUILTIN(id, ...)                                                           \
  template <>                                                                            \
  struct builtin_member<builtin::id> {                                                   \
    template <class Backend, class... Args>                                              \
    static auto call(const Backend& b, const Args&... args) -> decltype(b.id(args...)) { \
      return b.id(args...);                                                              \
    }                                                                                    \
  };
#include "core/lang/builtins.inc"
#undef MATHC_BUILTIN

/// `f.template operator()<id>()`: one switch, made from the list, for every use of a built-in's member.
template <class F>
auto with_builtin(builtin id, F&& f) {
  switch (id) {
#define MATHC_BUILTIN(name, ...) \
  case builtin::name: return std::forward<F>(f).template operator()<builtin::name>();
#include "core/lang/builtins.inc"
#undef MATHC_BUILTIN
  }
  __builtin_unreachable();  // every enumerator has its case (std::unreachable is C++23)
}

}  // namespace mathc::lang
