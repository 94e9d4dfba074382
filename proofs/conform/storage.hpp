// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/storage.hpp: the order in which an implementation stores a quaternion's components, and the
// conversions of calls and answers between it and Math-c's scalar-first order.
#pragma once

#include "proofs/conform/implementation.hpp"

#include <memory>
#include <optional>
#include <string_view>

namespace mathc::proofs::conform {

/// Where the scalar part is stored: first, as Math-c writes [w x y z], or last, as Eigen stores (x, y, z, w).
enum class storage { scalar_first, scalar_last };

/// "w x y z" or "x y z w".
const char* to_string(storage s);
/// The storage spelled "wxyz" or "xyzw"; nullopt for anything else.
std::optional<storage> parse_storage(std::string_view name);

/// `c`'s arguments as an implementation with storage `s` takes them: each quaternion (each of a complex one's two
/// parts) reordered.
call stored(const call& c, storage s);
/// An answer of `id` given in storage `s`, reordered to scalar first.
answer read_back(const answer& a, op id, storage s);
/// The inverse of stored(): arguments written in storage `s`, in scalar-first order.
call read_back(const call& c, storage s);
/// The inverse of read_back(answer): a scalar-first answer as storage `s` writes it.
answer stored(const answer& a, op id, storage s);

/// `impl` called in storage `s`: conform's calls reordered on the way in, its answers on the way out, so that
/// a library that stores (x, y, z, w) is tested on its arithmetic, its order aside (`conform --storage xyzw`).
std::unique_ptr<implementation> reordered(std::unique_ptr<implementation> impl, storage s);

}  // namespace mathc::proofs::conform
