// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/line_editor.hpp"

#include "core/lang/files.hpp"
#include "core/lang/source.hpp"

#include <signal.h>

#include <clocale>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string_view>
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

// The history file is libedit's format: a `_HiStOrY_V2_` line, then a line per entry with backslash, newline
// and blanks as octal escapes (strvis). It is read and written here rather than by libedit, whose read_history
// would block on a FIFO planted at its name and whose write_history writes through a link (core/lang/files.hpp).
constexpr const char* history_header = "_HiStOrY_V2_";

std::string encode_entry(std::string_view line) {
  std::string out;
  for (char c : line) {
    if (c == '\\' || c == '\n' || c == ' ' || c == '\t') {
      char octal[8];
      std::snprintf(octal, sizeof octal, "\\%03o", static_cast<unsigned char>(c));
      out += octal;
    } else {
      out += c;
    }
  }
  return out;
}

std::string decode_entry(std::string_view line) {
  std::string out;
  for (std::size_t k = 0; k < line.size(); ++k) {
    auto const digit = [&](std::size_t j, char top) { return line[j] >= '0' && line[j] <= top; };
    bool const octal = line[k] == '\\' && k + 3 < line.size() && digit(k + 1, '3') && digit(k + 2, '7') && digit(k + 3, '7');
    if (octal) {
      out += static_cast<char>((line[k + 1] - '0') * 64 + (line[k + 2] - '0') * 8 + (line[k + 3] - '0'));
      k += 3;
    } else {
      out += line[k];
    }
  }
  return out;
}

void load_history(const std::string& path) {
  std::string text;
  try {
    text = lang::read_file(path, lang::input_limit(), "larger than the input limit");
  } catch (const error& e) {
    if (e.kind() != error_kind::file) throw;
    return;  // none yet, or not a plain file: a session without the old history
  }
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line != history_header && !line.empty()) add_history(decode_entry(line).c_str());
}

void save_history(const std::string& path) {
  std::string text = std::string(history_header) + "\n";
  for (int k = 0; k < history_length; ++k)
    if (HIST_ENTRY* const e = history_get(history_base + k)) text += encode_entry(e->line) + "\n";
  try {
    lang::replace_file(path, text);
  } catch (const error& e) {
    if (e.kind() != error_kind::file) throw;
    // A history that cannot be kept loses only itself, as a shell's does.
  }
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
  if (!history_file_.empty()) load_history(history_file_);
}

line_editor::~line_editor() {
  active_completer = nullptr;
  rl_attempted_completion_function = nullptr;
}

namespace {

volatile std::sig_atomic_t interrupted = 0;
void on_interrupt(int) { interrupted = 1; }

}  // namespace

std::optional<std::string> line_editor::read(const std::string& prompt) {
  // Ctrl-C cancels the line being typed, as in Octave and Python, instead of ending the session: while libedit
  // reads, SIGINT only sets a flag, and the read it interrupts (no SA_RESTART) returns.
  struct sigaction cancel{}, before{};
  cancel.sa_handler = on_interrupt;
  sigemptyset(&cancel.sa_mask);
  ::sigaction(SIGINT, &cancel, &before);
  interrupted = 0;
  char* line = readline(prompt.c_str());
  ::sigaction(SIGINT, &before, nullptr);
  cancelled_ = interrupted != 0;
  if (cancelled_) {
    std::free(line);
    return std::string();
  }
  if (!line) return std::nullopt;
  std::string out(line);
  std::free(line);
  return out;
}

void line_editor::remember(const std::string& line) {
  if (line.find_first_not_of(" \t") == std::string::npos) return;
  add_history(line.c_str());
  if (!history_file_.empty()) save_history(history_file_);
}

}  // namespace mathc::cli
