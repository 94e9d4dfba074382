// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/external.hpp"

namespace mathc::num {
namespace {

std::shared_ptr<const external_operators>& slot() {
  static std::shared_ptr<const external_operators> ops;
  return ops;
}

}  // namespace

void use_external_operators(std::shared_ptr<const external_operators> ops) { slot() = std::move(ops); }

const external_operators* external() { return slot().get(); }

}  // namespace mathc::num
