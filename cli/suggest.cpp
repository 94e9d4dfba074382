// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/suggest.hpp"

#include <algorithm>

namespace mathc::cli {

std::string no_match_message(const std::string& command, const std::vector<std::string>& globs,
                             const std::vector<std::string>& names) {
  std::string joined;
  for (const auto& g : globs) joined += (joined.empty() ? "" : " ") + g;
  std::string out = "mathc-verify " + command + ": error: --filter " + joined + " matches no identity; names are " +
                    "suite.name" + (names.empty() ? "" : ", as " + names[0]);
  std::vector<std::string> shorts;
  for (const auto& n : names) shorts.push_back(n.substr(n.find('.') + 1));
  std::vector<std::string> near;
  for (const auto& g : globs) {
    for (const auto& n : nearest(g, names, 3)) near.push_back(n);
    for (const auto& s : nearest(g, shorts, 3))
      for (std::size_t k = 0; k < names.size(); ++k)
        if (shorts[k] == s && std::find(near.begin(), near.end(), names[k]) == near.end()) near.push_back(names[k]);
  }
  if (!near.empty()) {
    out += "; the nearest:";
    for (std::size_t k = 0; k < near.size() && k < 5; ++k) out += " " + near[k];
  }
  return out + "\n";
}

}  // namespace mathc::cli
