// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/last_failed.hpp"

#include "core/lang/files.hpp"
#include "core/lang/source.hpp"

#include <sstream>

namespace mathc::cli {

std::string last_failed_path(const std::string& baseline) {
  return baseline.empty() ? ".mathc-verify-lastfailed" : baseline + ".lastfailed";
}

std::set<std::string> read_last_failed(const std::string& path) {
  std::set<std::string> names;
  std::string text;
  try {
    text = lang::read_file(path, lang::input_limit(), "larger than the input limit");
  } catch (const error& e) {
    if (e.kind() != error_kind::file) throw;
    return names;  // no cache, or one that is not a plain file of names: as if none
  }
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) names.insert(line);
  return names;
}

void write_last_failed(const std::string& path, const std::set<std::string>& before,
                       const std::vector<proofs::result>& results) {
  std::set<std::string> failed = before;
  for (const auto& r : results) {
    if (r.ok()) failed.erase(proofs::qualified_name(r));
    else failed.insert(proofs::qualified_name(r));
  }
  std::string text;
  for (const auto& name : failed) text += name + "\n";
  lang::replace_file(path, text);
}

}  // namespace mathc::cli
