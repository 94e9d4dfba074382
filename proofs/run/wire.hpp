// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/run/wire.hpp: the messages between the runner and its worker processes, each one line of JSON read back
// whole: the runner's request (an identity, and which stages decide it), and the worker's replies (a provisional
// result after the trials, then the final one).
#pragma once

#include "proofs/judge/verdict.hpp"

#include <string>

namespace mathc::proofs {

/// One line of JSON with no newline in it; every field of `r`, doubles that are not finite included.
std::string serialize(const result& r);

/// The result `serialize` wrote; text that is not one is a mathc::error.
result deserialize(const std::string& text);

/// Which stages decide an identity: all of them, or, after a worker broke a limit on its proof, all but the proof,
/// with exact random points in its place.
enum class stages { all, without_proof };

/// The runner's request to a worker: decide identity `index` of those the worker was forked with.
struct request {
  std::size_t index = 0;
  stages which = stages::all;
  friend bool operator==(const request&, const request&) = default;
};
std::string serialize(const request& q);
/// The request `serialize` wrote; anything else is a mathc::error.
request parse_request(const std::string& text);

/// A worker's reply: the verdict if the proof does not finish (`final` false, sent after the trials), or the
/// final one.
struct reply {
  bool final = false;
  result outcome;
};
std::string serialize(const reply& r);
/// The reply `serialize` wrote; anything else is a mathc::error.
reply parse_reply(const std::string& text);

}  // namespace mathc::proofs
