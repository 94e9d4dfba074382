// SPDX-License-Identifier: GPL-2.0-or-later
#include "cli/suggest.hpp"

#include <algorithm>
#include <numeric>

namespace mathc::cli {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t const above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::vector<std::string> nearest(std::string_view word, const std::vector<std::string>& candidates, std::size_t most) {
  std::size_t const limit = std::max<std::size_t>(2, word.size() / 3);
  std::vector<std::pair<std::size_t, std::size_t>> scored;  // distance, index
  for (std::size_t k = 0; k < candidates.size(); ++k)
    if (std::size_t const d = edit_distance(word, candidates[k]); d <= limit) scored.emplace_back(d, k);
  std::stable_sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (std::size_t k = 0; k < scored.size() && k < most; ++k) out.push_back(candidates[scored[k].second]);
  return out;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  auto const near = nearest(word, candidates);
  return near.empty() ? "" : "; did you mean '" + near[0] + "'?";
}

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
