// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/diagnostic.cpp: the one place where an error's span becomes `file:line:col:` and a caret line, and
// its calls ` (in 'f' at lib.m:3:7)`.
#include "core/lang/diagnostic.hpp"

#include <algorithm>
#include <string_view>

namespace mathc::lang {

namespace {

bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

/// A source line longer than this many code points is shown as an excerpt around the caret.
constexpr std::size_t max_shown = 100;
constexpr std::size_t shown_before = 40;

/// `at` moved by `count` code points (backwards when `count` is negative), staying within [begin, end].
std::size_t step(std::string_view text, std::size_t at, long count, std::size_t begin, std::size_t end) {
  for (; count < 0 && at > begin; ++count) {
    --at;
    while (at > begin && is_continuation(text[at])) --at;
  }
  for (; count > 0 && at < end; --count) {
    ++at;
    while (at < end && is_continuation(text[at])) ++at;
  }
  return at;
}

constexpr const char* replacement = "\xEF\xBF\xBD";  // U+FFFD

/// Whether the well-formed `n`-byte sequence at `at` may be shown as it is.
bool shown_as_is(std::string_view text, std::size_t at, std::size_t n) {
  auto const u = static_cast<unsigned char>(text[at]);
  if (n == 1) return u >= 0x20 ? u != 0x7F : u == '\n' || u == '\t';
  if (n == 2) return !(u == 0xC2 && static_cast<unsigned char>(text[at + 1]) < 0xA0);  // C1 controls
  if (n == 3) return !(text.compare(at, 2, "\xEF\xBF") == 0 && (static_cast<unsigned char>(text[at + 2]) & 0xFE) == 0xBE);
  return true;
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t k = 0; k < text.size();) {
    std::size_t const n = utf8_length(text, k);
    if (n == 0) {
      // One U+FFFD per byte that starts a malformed sequence, none for a stray continuation byte: the caret line
      // counts columns so.
      if (!is_continuation(text[k])) out += replacement;
      ++k;
      continue;
    }
    if (shown_as_is(text, k, n)) out.append(text.substr(k, n));
    else out += replacement;
    k += n;
  }
  return out;
}

namespace {

/// The argument `span` lies in, as a text of its own with the span moved into it; else `file` and `span`.
std::pair<source_file, source_span> as_written(const source_file& file, source_span span) {
  for (const auto& a : file.arguments)
    if (span.offset >= a.offset && span.offset <= a.offset + a.length) {
      source_span moved{span.offset - a.offset + a.start, std::min(span.length, a.offset + a.length - span.offset)};
      return {source_file(a.name, a.whole), moved};
    }
  return {file, span};
}

}  // namespace

std::string render(const source_file& whole, source_span whole_span, const std::string& message) {
  auto const [file, span] = as_written(whole, whole_span);
  std::string_view const text = file.text;
  std::size_t offset = std::min(span.offset, text.size());
  // The end of a text that ends with a newline is shown just past its last character, not on an empty line.
  if (offset == text.size() && offset > 0 && text[offset - 1] == '\n') --offset;
  std::size_t const span_end = std::max(offset, std::min(span.end(), text.size()));

  location const where = locate(text, offset);
  std::size_t line_begin = offset;
  while (line_begin > 0 && text[line_begin - 1] != '\n') --line_begin;
  std::size_t line_end = text.find('\n', line_begin);
  if (line_end == std::string_view::npos) line_end = text.size();
  std::string_view line = text.substr(line_begin, line_end - line_begin);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);

  std::string out = printable(file.name) + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
                    ": error: " + printable(message) + "\n";
  // A long line (a generated identity, a megabyte of input) is cut to an excerpt around the place, marked `...`.
  std::size_t const full_end = line_begin + line.size();
  std::size_t shown_begin = line_begin, shown_end = full_end;
  if (step(text, line_begin, static_cast<long>(max_shown), line_begin, full_end) < full_end) {
    shown_begin = step(text, offset, -static_cast<long>(shown_before), line_begin, full_end);
    shown_end = step(text, shown_begin, static_cast<long>(max_shown), line_begin, full_end);
  }
  std::string_view const excerpt = text.substr(shown_begin, shown_end - shown_begin);
  std::string const lead = shown_begin > line_begin ? "..." : "";
  out += lead;
  // Bytes that are not UTF-8, and control characters, are shown as U+FFFD, one column each as the caret line
  // counts them; a tab stays, so that the caret lines up.
  out += printable(excerpt);
  if (shown_end < full_end) out += "...";
  out += '\n';
  out += std::string(lead.size(), ' ');
  // One caret-line character per code point; tabs are kept so that the caret lines up with the source.
  for (std::size_t i = shown_begin; i < offset; ++i) {
    if (text[i] == '\t')
      out += '\t';
    else if (!is_continuation(text[i]))
      out += ' ';
  }
  out += '^';
  std::size_t const underline_end = std::min(span_end, shown_end);
  for (std::size_t i = offset + 1; i < underline_end; ++i)
    if (!is_continuation(text[i])) out += '~';
  out += '\n';
  return out;
}

std::string diagnostic::place() const {
  if (!file) return name;
  location const l = where();
  return as_written(*file, span).first.name + ":" + std::to_string(l.line) + ":" + std::to_string(l.column);
}

location diagnostic::where() const {
  if (!file) return location{0, 0};
  auto const [text, at] = as_written(*file, span);
  return locate(text.text, at.offset);
}

std::string render(const diagnostic& d) {
  if (d.file) return render(*d.file, d.span, d.message);
  return (d.name.empty() ? "" : printable(d.name) + ": ") + "error: " + printable(d.message) + "\n";
}

diagnostic diagnostic_of(const error& e, std::shared_ptr<const source_file> file, std::string name) {
  if (e.span()) {
    std::shared_ptr<const source_file> in = e.file() ? e.file() : std::move(file);
    if (in) return diagnostic{e.what(), std::move(in), *e.span(), {}};
  }
  return diagnostic{e.what(), nullptr, {}, e.name().empty() ? std::move(name) : e.name()};
}

std::string render(const error& e) { return render(diagnostic_of(e)); }

std::string render(const source_file& file, const error& e) {
  if (e.span() && !e.file()) return render(file, *e.span(), e.what());
  return render(e);
}

std::string render_trace(const std::vector<call_frame>& trace) {
  if (trace.empty()) return "";
  const call_frame& inner = trace.front();
  std::string const place = inner.file && inner.span ? diagnostic{{}, inner.file, *inner.span, {}}.place() : "";
  return " (in " + inner.callee + (place.empty() ? "" : " at " + place) + ")";
}

}  // namespace mathc::lang
