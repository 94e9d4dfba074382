// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/implementation.hpp: an implementation of the algebra under test, whatever drives it: a C plugin
// loaded into this process (mathc_conform.h) or a program spoken to over a line protocol (docs/conform.md).
#pragma once

#include "proofs/conform/operators.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mathc::proofs::conform {

class implementation {
 public:
  virtual ~implementation() = default;
  /// How reports name it: the plugin's file, the program's command line.
  virtual std::string name() const = 0;
  virtual bool provides(op id) const = 0;
  /// The answers to `calls`, each of one operator this implementation provides, in order. What the
  /// implementation does wrong is an answer; what makes it unusable (a broken reply, a program that died or
  /// stopped answering) is a mathc::error.
  virtual std::vector<answer> evaluate(const std::vector<call>& calls) = 0;
  /// `n` calls of `id` in `mode` on arrays laid out as the batched functions of mathc_conform.h take them:
  /// arguments `a` (and `b`) of n * width doubles, results `r` of n * result_width, `status[t]` 0 for a value.
  /// A plugin calls its mathc_<name>_n on them as they are, the rate `conform` can drive it at; the default
  /// goes through evaluate().
  virtual void evaluate_arrays(op id, quat_mode mode, std::size_t n, const double* a, const double* b, double* r,
                               int* status);
};

/// A call as the line protocol asks it, {"op": "hamilton", "args": [[...], [...]]} with "mode" where the operator
/// has one; the JSON report writes calls the same way.
nlohmann::ordered_json request_of(const call& c);

/// What the plugins are doing, for a process that watches this one from outside (`conform` runs a plugin in a
/// child it watches, so that a plugin that crashes or never returns is reported, not fatal): the function it is
/// in, and counts of calls into plugins begun and ended.
struct plugin_activity {
  std::atomic<std::uint64_t> entered{0}, returned{0};
  char function[32] = {};
};

/// Where load_plugin()'s plugins record their activity from now on (memory shared with the watcher); null for
/// nowhere, the default.
void record_plugin_activity(plugin_activity* where);

/// The shared library at `path`, with the mathc_* functions it exports. A library that does not load, or exports
/// none of them, is a mathc::error of kind file.
std::unique_ptr<implementation> load_plugin(const std::string& path);

/// The program `command` (run by /bin/sh), asked which operators it provides, then one request a line. A reply
/// that takes longer than `timeout_seconds` is a mathc::error, and the program is stopped.
std::unique_ptr<implementation> start_program(const std::string& command, double timeout_seconds);

}  // namespace mathc::proofs::conform
