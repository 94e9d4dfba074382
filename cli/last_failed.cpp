// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/last_failed.hpp"

#include <cstdio>
#include <fstream>

namespace mathc::cli {

std::string last_failed_path(const std::string& baseline) {
  return baseline.empty() ? ".mathc-verify-lastfailed" : baseline + ".lastfailed";
}

std::set<std::string> read_last_failed(const std::string& path) {
  std::set<std::string> names;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) names.insert(line);
  return names;
}

bool write_last_failed(const std::string& path, const std::set<std::string>& before,
                       const std::vector<proofs::result>& results) {
  std::set<std::string> failed = before;
  for (const auto& r : results) {
    if (r.ok()) failed.erase(proofs::qualified_name(r));
    else failed.insert(proofs::qualified_name(r));
  }
  std::string const temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    for (const auto& name : failed) out << name << "\n";
    if (!out.flush()) return false;
  }
  return std::rename(temporary.c_str(), path.c_str()) == 0;
}

}  // namespace mathc::cli
