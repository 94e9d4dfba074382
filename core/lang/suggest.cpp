// SPDX-License-Identifier: GPL-2.0-or-later
#include "core/lang/suggest.hpp"

#include <algorithm>
#include <numeric>

namespace mathc::lang {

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
    // A word all of whose characters would change is not a typo of the other (`W` is not `U`).
    if (std::size_t const d = edit_distance(word, candidates[k]); d <= limit && d < word.size()) scored.emplace_back(d, k);
    else if (word.size() >= 3 && candidates[k].size() >= 3 &&
             (word.starts_with(candidates[k]) || std::string_view(candidates[k]).starts_with(word)))
      scored.emplace_back(limit + 1, k);  // a prefix: further than any near word, but near
  std::stable_sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (std::size_t k = 0; k < scored.size() && k < most; ++k) out.push_back(candidates[scored[k].second]);
  return out;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  auto const near = nearest(word, candidates);
  return near.empty() ? "" : "; did you mean '" + near[0] + "'?";
}

}  // namespace mathc::lang
