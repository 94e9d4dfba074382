// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/deadline.hpp: the time limit of the commands that evaluate in their own process (`eval`, `doctest`,
// `repl`): a deadline the evaluator checks as it goes, so that 2^40 calls of fan-out functions end with a message
// where they ran, not never. The engine's own work is bounded by its workers (proofs/run/worker.hpp) instead.
#pragma once

#include <optional>
#include <string>

namespace mathc::lang {

/// From now, evaluation may go on for `seconds` more; nullopt: without a limit (the default).
void set_time_limit(std::optional<double> seconds);

/// Throws mathc::error("timed out after N s (--timeout)") once the limit set last has passed. Cheap: the
/// evaluator calls it at every node.
void check_time_limit();

}  // namespace mathc::lang
