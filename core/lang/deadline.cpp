// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/lang/deadline.hpp"

#include "core/lang/error.hpp"

#include <chrono>
#include <cstdio>

namespace mathc::lang {
namespace {

using clock = std::chrono::steady_clock;

std::optional<clock::time_point> deadline;
double limit_seconds = 0;
unsigned calls = 0;

}  // namespace

void set_time_limit(std::optional<double> seconds) {
  deadline.reset();
  if (!seconds) return;
  limit_seconds = *seconds;
  deadline = clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(*seconds));
}

void check_time_limit() {
  // The clock is read once in 1024 calls: a node is microseconds, so the limit is met within milliseconds.
  if (!deadline || (++calls & 1023) != 0 || clock::now() < *deadline) return;
  char text[80];
  std::snprintf(text, sizeof text, "timed out after %g s (--timeout)", limit_seconds);
  throw error(text);
}

}  // namespace mathc::lang
