// SPDX-License-Identifier: GPL-2.0-or-later
// cli/line_editor.hpp: reading lines at a terminal with editing, completion and a history kept across sessions,
// through BSD libedit (Debian's libedit-dev; its licence, BSD, leaves ours GPL-2.0-or-later, where GNU readline's
// would make it GPL-3).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mathc::cli {

class line_editor {
 public:
  using completer = std::function<std::vector<std::string>(std::string_view prefix)>;

  /// Reads the history from `history_file` (none when empty). libedit's state is the process's: one editor at a
  /// time.
  line_editor(std::string history_file, completer complete);
  ~line_editor();
  line_editor(const line_editor&) = delete;
  line_editor& operator=(const line_editor&) = delete;

  /// The next line without its newline, or nothing at the end of input (Ctrl-D). Ctrl-C gives an empty line,
  /// and cancelled() is true until the next read.
  std::optional<std::string> read(const std::string& prompt);
  /// Whether Ctrl-C ended the last read.
  bool cancelled() const { return cancelled_; }

  /// Adds a line to the history, and writes the history out at once: a session ended by a signal keeps it.
  void remember(const std::string& line);

 private:
  std::string history_file_;
  bool cancelled_ = false;
};

}  // namespace mathc::cli
