// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/line_editor.hpp"

#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <editline/readline.h>

namespace mathc::cli {

namespace {

constexpr int history_size = 1000;

// libedit calls plain functions: the active editor's completer, and the matches of the word being completed.
line_editor::completer active_completer;
std::vector<std::string> matches;
std::size_t next_match = 0;

char* generate(const char* text, int state) {
  if (state == 0) {
    matches = active_completer ? active_completer(text) : std::vector<std::string>{};
    next_match = 0;
  }
  if (next_match >= matches.size()) return nullptr;
  return ::strdup(matches[next_match++].c_str());
}

char** complete(const char* text, int, int) {
  rl_attempted_completion_over = 1;  // no file names when nothing matches
  return rl_completion_matches(text, generate);
}

}  // namespace

line_editor::line_editor(std::string history_file, completer complete_word) : history_file_(std::move(history_file)) {
  // Multi-byte characters (`°`, `θ`) are edited as one only under the user's character type; numbers are
  // printed under LC_NUMERIC, which stays "C".
  std::setlocale(LC_CTYPE, "");
  active_completer = std::move(complete_word);
  rl_readline_name = "mathc-verify";
  rl_attempted_completion_function = complete;
  rl_completion_append_character = '\0';  // a name is followed by '(' or an operator, not a blank
  rl_basic_word_break_characters = " \t\n()[];,=+-*/^'<>&|!~:";
  using_history();
  stifle_history(history_size);
  if (!history_file_.empty()) read_history(history_file_.c_str());
}

line_editor::~line_editor() {
  active_completer = nullptr;
  rl_attempted_completion_function = nullptr;
}

std::optional<std::string> line_editor::read(const std::string& prompt) {
  char* line = readline(prompt.c_str());
  if (!line) return std::nullopt;
  std::string out(line);
  std::free(line);
  return out;
}

void line_editor::remember(const std::string& line) {
  if (line.find_first_not_of(" \t") == std::string::npos) return;
  add_history(line.c_str());
  if (!history_file_.empty()) write_history(history_file_.c_str());
}

}  // namespace mathc::cli
