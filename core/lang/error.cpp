// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/lang/error.hpp"

#include "core/lang/diagnostic.hpp"

#include <utility>

namespace mathc {

error::error(std::string message, error_kind kind) : kind_(kind), message_(std::move(message)), text_(message_) {}

error::error(std::string message, lang::source_span span, error_kind kind) : error(std::move(message), kind) {
  span_ = span;
}

error& error::at(lang::source_span span) {
  if (!span_) span_ = span;
  return *this;
}

error& error::in(std::shared_ptr<const lang::source_file> file) {
  for (auto& later : also_) later.in(file);
  if (span_ && !file_) file_ = std::move(file);
  return *this;
}

error& error::followed_by(std::vector<error> more) {
  for (auto& e : more) also_.push_back(std::move(e));
  return *this;
}

error& error::named(std::string name) {
  name_ = std::move(name);
  return *this;
}

error& error::called_from(std::string callee, std::shared_ptr<const lang::source_file> file, lang::source_span call) {
  // A span is in the callee's file unless the error names its own; the call is in the caller's text.
  trace_.push_back({std::move(callee), span_ ? (file_ ? std::move(file_) : std::move(file)) : nullptr, span_});
  file_ = nullptr;
  span_ = call;
  text_ = message_ + lang::render_trace(trace_);
  return *this;
}

}  // namespace mathc
