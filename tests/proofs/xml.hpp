// SPDX-License-Identifier: GPL-2.0-or-later
// tests/proofs/xml.hpp: a small, strict XML reader for checking the JUnit report: well-formedness (matched tags,
// quoted unique attributes, known entities, no stray `<` or `&`, one root) and the tree, to count elements.
// It reads what write_junit writes: no DTD, no CDATA, no processing instruction but the XML declaration.
#pragma once

#include <cctype>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace mathc::test {

struct xml_element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<std::unique_ptr<xml_element>> children;
  std::string text;  ///< character data directly inside, entities decoded

  std::vector<const xml_element*> all(const std::string& tag) const {
    std::vector<const xml_element*> out;
    for (const auto& c : children)
      if (c->name == tag) out.push_back(c.get());
    return out;
  }
  const xml_element* first(const std::string& tag) const {
    for (const auto& c : children)
      if (c->name == tag) return c.get();
    return nullptr;
  }
  std::string attr(const std::string& key) const {
    auto it = attributes.find(key);
    return it == attributes.end() ? std::string() : it->second;
  }
};

class xml_reader {
 public:
  explicit xml_reader(std::string text) : s_(std::move(text)) {}

  /// The root element; throws std::runtime_error naming the offset of the first fault.
  std::unique_ptr<xml_element> parse() {
    if (s_.compare(0, 5, "<?xml") == 0) {
      auto end = s_.find("?>");
      if (end == std::string::npos) fail("unterminated XML declaration");
      i_ = end + 2;
    }
    skip_space();
    auto root = element();
    skip_space();
    if (i_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("xml: " + why + " at offset " + std::to_string(i_));
  }
  bool at_end() const { return i_ >= s_.size(); }
  void skip_space() {
    while (!at_end() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r')) ++i_;
  }
  static bool name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ':';
  }
  std::string name() {
    std::size_t const start = i_;
    while (!at_end() && name_char(s_[i_])) ++i_;
    if (i_ == start) fail("expected a name");
    return s_.substr(start, i_ - start);
  }
  static void check_char(unsigned char c, const xml_reader& r) {
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') r.fail("control character");
  }
  /// Decodes `&...;` at i_.
  std::string entity() {
    auto end = s_.find(';', i_);
    if (end == std::string::npos) fail("unterminated entity");
    std::string const e = s_.substr(i_ + 1, end - i_ - 1);
    i_ = end + 1;
    if (e == "amp") return "&";
    if (e == "lt") return "<";
    if (e == "gt") return ">";
    if (e == "quot") return "\"";
    if (e == "apos") return "'";
    if (e.size() > 1 && e[0] == '#') {
      long const code = e[1] == 'x' ? std::stol(e.substr(2), nullptr, 16) : std::stol(e.substr(1));
      if (code < 0x20 && code != 9 && code != 10 && code != 13) fail("character reference to a control character");
      if (code < 0x80) return std::string(1, static_cast<char>(code));
      return "?";
    }
    fail("unknown entity &" + e + ";");
  }
  std::string attribute_value() {
    if (at_end() || (s_[i_] != '"' && s_[i_] != '\'')) fail("expected a quoted attribute value");
    char const quote = s_[i_++];
    std::string out;
    while (true) {
      if (at_end()) fail("unterminated attribute value");
      char const c = s_[i_];
      if (c == quote) break;
      if (c == '<') fail("'<' in an attribute value");
      check_char(static_cast<unsigned char>(c), *this);
      if (c == '&') out += entity();
      else out += s_[i_++];
    }
    ++i_;
    return out;
  }
  std::unique_ptr<xml_element> element() {
    if (at_end() || s_[i_] != '<') fail("expected '<'");
    ++i_;
    auto e = std::make_unique<xml_element>();
    e->name = name();
    while (true) {
      skip_space();
      if (at_end()) fail("unterminated start tag");
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return e;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      std::string const key = name();
      skip_space();
      if (at_end() || s_[i_] != '=') fail("expected '=' after attribute " + key);
      ++i_;
      skip_space();
      if (!e->attributes.emplace(key, attribute_value()).second) fail("duplicate attribute " + key);
    }
    while (true) {
      if (at_end()) fail("unclosed element <" + e->name + ">");
      if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        std::string const closing = name();
        if (closing != e->name) fail("</" + closing + "> closes <" + e->name + ">");
        skip_space();
        if (at_end() || s_[i_] != '>') fail("expected '>'");
        ++i_;
        return e;
      }
      if (s_[i_] == '<') {
        e->children.push_back(element());
        continue;
      }
      char const c = s_[i_];
      check_char(static_cast<unsigned char>(c), *this);
      if (c == '&') e->text += entity();
      else if (c == '>' && i_ >= 2 && s_.compare(i_ - 2, 2, "]]") == 0) fail("']]>' in text");
      else e->text += s_[i_++];
    }
  }

  std::string s_;
  std::size_t i_ = 0;
};

inline std::unique_ptr<xml_element> parse_xml(const std::string& text) { return xml_reader(text).parse(); }

}  // namespace mathc::test
