// SPDX-License-Identifier: GPL-2.0-or-later
// cli/input_options.hpp: `--vars` and `--mode`, the inputs of the commands that take one expression (prove,
// expand, matrix), declared once so they read and check the same everywhere.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace mathc::cli {

/// `--vars 'U V : quat; k : real'` into `vars`, `--mode default|dual` into `mode`.
inline void add_input_options(CLI::App& cmd, std::string& vars, std::string& mode) {
  cmd.add_option("--vars", vars, "Its inputs, as a suite declares them: 'U V : quat; k : real'")->type_name("DECLS");
  cmd.add_option("--mode", mode, "QuaternionMode of complex quaternions")
      ->check(CLI::IsMember({"default", "dual"}))
      ->capture_default_str();
}

}  // namespace mathc::cli
