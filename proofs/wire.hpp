// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/wire.hpp: a result as one line of JSON, the message a worker process sends the runner, read back whole.
#pragma once

#include "proofs/verdict.hpp"

#include <string>

namespace mathc::proofs {

/// One line of JSON with no newline in it; every field of `r`, doubles that are not finite included.
std::string serialize(const result& r);

/// The result `serialize` wrote; text that is not one is a mathc::error.
result deserialize(const std::string& text);

}  // namespace mathc::proofs
