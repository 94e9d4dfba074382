// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/repl.hpp"

#include "cli/cli.hpp"
#include "cli/columns.hpp"
#include "cli/line_editor.hpp"
#include "core/lang/builtins.hpp"
#include "core/lang/deadline.hpp"
#include "core/lang/diagnostic.hpp"
#include "core/lang/value.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <new>
#include <set>
#include <sstream>

namespace mathc::cli {

namespace {

struct session_command {
  std::string_view name, usage, summary;
};

constexpr session_command session_commands[] = {
    {"help", "help [NAME]", "this list, or what the built-in, constant or command NAME is"},
    {"who", "who", "the variables, with their shapes and kinds"},
    {"clear", "clear [NAME...]", "forget every variable, or those named"},
    {"format", "format long|short", "print 16 or 6 significant digits (Math-c prints 6)"},
    {"digits", "digits [N]", "show, or set to N (1 to 17), the significant digits printed"},
    {"load", "load FILE", "run the statements of FILE (a .m file of functions, say) in this session"},
    {"exit", "exit, quit", "end the session (so does Ctrl-D)"},
    {"quit", "quit", "end the session"},
};

struct constant_help {
  std::string_view name, summary;
};

constexpr constant_help constants[] = {
    {"pi", "3.14159..., the ratio of a circle's circumference to its diameter"},
    {"i", "the imaginary unit (so is j): 4i, 1+2i"},
    {"j", "the imaginary unit (so is i)"},
    {"x0", "the quaternion [1 0 0 0], the identity of the Hamilton product"},
};

/// A call's parameters as help shows them: `qinv(x)`, `dot(a, b)`.
std::string signature(const lang::builtin_info& f) {
  static constexpr std::string_view one[] = {"x"}, many[] = {"a", "b", "c"};
  std::string out = std::string(f.name) + "(";
  for (int k = 0; k < f.arity; ++k) out += std::string(k ? ", " : "") + std::string(f.arity == 1 ? one[0] : many[k]);
  return out + ")";
}

bool is_statement(const lang::builtin_info& f) { return f.overloads[0].mapping == lang::mapping::statement; }

std::vector<std::string> words_of(const std::string& input) {
  std::istringstream in(input);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

/// An input is a session command when its first word is one and no word after it begins an assignment or a call
/// (`digits = 3` assigns a variable).
bool is_command(const std::vector<std::string>& words) {
  if (words.empty()) return false;
  if (std::none_of(std::begin(session_commands), std::end(session_commands),
                   [&](const auto& c) { return c.name == words[0]; }))
    return false;
  return words.size() == 1 || (words[1][0] != '=' && words[1][0] != '(');
}

}  // namespace

std::string help_text() {
  std::string out = "Type Math-c statements: a value is printed unless the statement ends in ';'.\n\nCommands:\n";
  for (const auto& c : session_commands)
    if (c.name != "quit") out += "  " + pad(c.usage, 18) + std::string(c.summary) + "\n";
  out += "\nBuilt-in functions:\n";
  for (const auto& f : lang::all_builtins())
    out += "  " + pad(is_statement(f) ? "QuaternionMode(0|1)" : signature(f), 18) + " " + std::string(f.summary) + "\n";
  out += "\nConstants: pi, i and j (the imaginary unit), x0 (the quaternion [1 0 0 0]).\n";
  out += "Operators: ^ Hamilton product, * CB product (or a scaling, or a matrix product), + - /, ° or ' conjugate,\n"
         "<-> a scalar and a vector joined into a quaternion, V(0) and q(1:3) indices from 0.\n";
  return out;
}

std::string help_text(std::string_view name) {
  if (auto const f = lang::find_builtin(name))
    return (is_statement(*f) ? "QuaternionMode(0|1)" : signature(*f)) + ": " + std::string(f->summary) + "\n  takes " +
           lang::expected_shapes(*f) + "\n";
  for (const auto& c : constants)
    if (c.name == name) return std::string(c.name) + ": " + std::string(c.summary) + "\n";
  for (const auto& c : session_commands)
    if (c.name == name) return std::string(c.usage) + ": " + std::string(c.summary) + "\n";
  return "";
}

reply interpreter::respond(const std::string& input) {
  ++inputs_;
  auto const words = words_of(input);
  if (is_command(words)) return command(words[0], {words.begin() + 1, words.end()});
  return statements(input);
}

reply interpreter::command(const std::string& word, const std::vector<std::string>& args) {
  reply r;
  auto const usage_error = [&](const std::string& message) {
    r.err = "error: " + message + "\n";
    return r;
  };
  if (word == "exit" || word == "quit") {
    r.quit = true;
  } else if (word == "help") {
    if (args.empty()) {
      r.out = help_text();
    } else {
      for (const auto& name : args) {
        std::string const h = help_text(name);
        if (h.empty()) {
          std::string const hint = lang::octave_hint(name);
          return usage_error("'" + name + "' is not a built-in, constant or command" +
                             (hint.empty() ? "; 'help' lists them" : hint));
        }
        r.out += h;
      }
    }
  } else if (word == "who") {
    for (const auto& [name, v] : session_.variables().variables)
      r.out += "  " + pad(name, 10) + " " + lang::shape_of(v) + (v.complex ? " complex" : " real") + "\n";
  } else if (word == "clear") {
    if (args.empty()) session_.clear();
    for (const auto& name : args)
      if (!session_.clear(name)) return usage_error("clear: no variable '" + name + "'");
  } else if (word == "format") {
    if (args.size() > 1 || (!args.empty() && args[0] != "long" && args[0] != "short"))
      return usage_error("format takes 'long' or 'short'");
    session_.set_digits(!args.empty() && args[0] == "long" ? num::long_digits : num::short_digits);
  } else if (word == "load") {
    if (args.size() != 1) return usage_error("load takes one file name");
    try {
      auto const file = std::make_shared<lang::source_file>(lang::read_source(args[0]));
      session_.run(*file, [&](const std::string& printed) { r.out += printed; });
    } catch (const error& e) {
      r.err = lang::render(e);  // its place in the file, or the file that cannot be read
    }
  } else if (word == "digits") {
    if (args.empty()) {
      r.out = std::to_string(session_.digits()) + "\n";
    } else {
      char* end = nullptr;
      long const n = args.size() == 1 ? std::strtol(args[0].c_str(), &end, 10) : 0;
      if (args.size() != 1 || *end != '\0' || n < 1 || n > 17) return usage_error("digits takes a whole number from 1 to 17");
      session_.set_digits(static_cast<int>(n));
    }
  }
  return r;
}

reply interpreter::statements(const std::string& input) {
  reply r;
  lang::source_file const file{"<input " + std::to_string(inputs_) + ">", input};
  try {
    session_.run(file, [&](const std::string& printed) { r.out += printed; });
  } catch (const error& e) {
    std::string_view const message = e.what();
    r.err = e.span() ? lang::render(file, e) : "error: " + std::string(message) + "\n";
    r.incomplete = e.kind() == error_kind::syntax && e.span() && e.span()->offset >= input.size() &&
                   message.ends_with("got end of input") && message.find(" to close ") != std::string_view::npos;
    if (r.incomplete) --inputs_;  // the next line continues this input
  } catch (const std::bad_alloc&) {
    r.err = "error: out of memory (--max-memory)\n";  // what it held is freed; the session goes on
  }
  return r;
}

std::vector<std::string> interpreter::completions(std::string_view prefix) const {
  std::set<std::string> words;
  for (const auto& c : session_commands) words.emplace(c.name);
  for (const auto& f : lang::all_builtins()) words.emplace(f.name);
  for (const auto& c : constants) words.emplace(c.name);
  for (const auto& [name, v] : session_.variables().variables) words.insert(name);
  std::vector<std::string> out;
  for (const auto& w : words)
    if (w.starts_with(prefix)) out.push_back(w);
  return out;
}

namespace {

error too_long(std::size_t line_number, const std::string& what) {
  return error(what + " longer than the input limit of " + std::to_string(lang::input_limit()) +
                   " bytes (--max-input sets it)",
               error_kind::file)
      .named("<stdin>:" + std::to_string(line_number));
}

/// The next line of `in`, without its newline; nullopt at the end of the input. Throws an error of kind `file` when a
/// line is longer than the input limit: `repl < /dev/zero` has no newline to stop at.
std::optional<std::string> bounded_line(std::istream& in, std::size_t line_number) {
  std::string line;
  std::streambuf* const buffer = in.rdbuf();
  for (int c = buffer->sbumpc();; c = buffer->sbumpc()) {
    if (c == std::char_traits<char>::eof()) return line.empty() ? std::nullopt : std::optional<std::string>(line);
    if (c == '\n') return line;
    if (line.size() >= lang::input_limit()) throw too_long(line_number, "a line");
    line.push_back(static_cast<char>(c));
  }
}

}  // namespace

int run_repl(std::istream& in, std::ostream& out, std::ostream& err, bool terminal, const std::string& history_file,
             std::optional<double> seconds, const std::vector<std::string>& loads) {
  interpreter session;
  for (const auto& path : loads) {  // --load: as `load FILE` typed first; a file that fails ends the start
    reply const r = session.respond("load " + path);
    out << r.out;
    err << r.err;
    if (!r.err.empty()) return exit_bad_input;
  }
  std::optional<line_editor> editor;
  if (terminal) {
    editor.emplace(history_file, [&](std::string_view prefix) { return session.completions(prefix); });
    out << "mathc-verify: Math-c at a prompt. 'help' lists what you can type; Ctrl-D ends.\n";
  }
  std::size_t line_number = 0;
  auto const read = [&](const char* prompt) -> std::optional<std::string> {
    ++line_number;
    std::optional<std::string> line = editor ? editor->read(prompt) : bounded_line(in, line_number);
    if (line && line->size() > lang::input_limit()) throw too_long(line_number, "a line");
    return line;
  };
  bool failed = false, quit = false;
  std::string pending;  // the lines of an input still open
  reply r;
  while (!quit) {
    std::optional<std::string> line;
    try {
      line = read(pending.empty() ? ">> " : ".. ");
      // An input left open (a bracket never closed) is bounded as a whole, too.
      if (line && pending.size() + line->size() > lang::input_limit()) throw too_long(line_number, "an input");
    } catch (const error& e) {
      if (e.kind() != error_kind::file) throw;
      err << lang::render(e);
      return exit_bad_input;
    }
    if (!line) break;
    if (editor && editor->cancelled()) {  // Ctrl-C: the input is dropped, the session and its variables go on
      pending.clear();
      out << "\n" << std::flush;
      continue;
    }
    if (editor) editor->remember(*line);
    pending += pending.empty() ? *line : "\n" + *line;
    lang::set_time_limit(seconds);
    r = session.respond(pending);
    lang::set_time_limit(std::nullopt);
    if (r.incomplete) continue;
    pending.clear();
    out << r.out << std::flush;
    err << r.err << std::flush;
    failed = failed || !r.err.empty();
    quit = r.quit;
  }
  if (!pending.empty()) {  // the input ended inside a bracket: the error it is
    err << r.err;
    failed = true;
  }
  if (editor && !quit) out << "\n";  // Ctrl-D left the cursor after the prompt
  return failed && !terminal ? 2 : 0;
}

std::string default_history_file() {
  if (const char* set = std::getenv("MATHC_HISTORY")) return set;
  const char* home = std::getenv("HOME");
  return home && *home ? std::string(home) + "/.mathc_verify_history" : "";
}

}  // namespace mathc::cli
