// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/identity/select.cpp: `--filter`, `--shard` and `--seed`.
#include "proofs/identity/select.hpp"

#include "core/lang/diagnostic.hpp"

#include <fnmatch.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <random>

namespace mathc::proofs {
namespace {

/// A non-negative integer of at most 64 bits in `base`, or false.
bool parse_unsigned(std::string_view text, int base, std::uint64_t& value) {
  if (text.empty()) return false;
  value = 0;
  for (char c : text) {
    int digit;
    if (c >= '0' && c <= '9') digit = c - '0';
    else if (base == 16 && c >= 'a' && c <= 'f') digit = c - 'a' + 10;
    else if (base == 16 && c >= 'A' && c <= 'F') digit = c - 'A' + 10;
    else return false;
    if (digit >= base) return false;
    if (value > (std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(digit)) / base) return false;
    value = value * base + static_cast<std::uint64_t>(digit);
  }
  return true;
}

/// The `*.mcv` files directly in `dir`, sorted by name.
std::vector<std::string> suites_in(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".mcv" && entry.is_regular_file(ec)) found.push_back(entry.path().string());
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

shard parse_shard(std::string_view text) {
  auto const slash = text.find('/');
  std::uint64_t index = 0, count = 0;
  if (slash == std::string_view::npos || !parse_unsigned(text.substr(0, slash), 10, index) ||
      !parse_unsigned(text.substr(slash + 1), 10, count))
    throw error("--shard " + std::string(text) + ": expected I/N, e.g. 2/4");
  if (count == 0) throw error("--shard " + std::string(text) + ": N must be at least 1");
  if (index < 1 || index > count)
    throw error("--shard " + std::string(text) + ": I must be between 1 and " + std::to_string(count));
  return shard{static_cast<std::size_t>(index), static_cast<std::size_t>(count)};
}

std::optional<shard> shard_from_environment(const std::function<const char*(const char*)>& getenv) {
  for (auto [total_name, index_name] : {std::pair{"GTEST_TOTAL_SHARDS", "GTEST_SHARD_INDEX"},
                                        std::pair{"TEST_TOTAL_SHARDS", "TEST_SHARD_INDEX"}}) {
    const char* total = getenv(total_name);
    const char* index = getenv(index_name);
    if (!total && !index) continue;
    std::uint64_t count = 0, at = 0;
    if (!total || !index || !parse_unsigned(total, 10, count) || !parse_unsigned(index, 10, at) || count == 0 ||
        at >= count)
      throw error(std::string(total_name) + "=" + (total ? total : "(unset)") + " and " + index_name + "=" +
                  (index ? index : "(unset)") + ": expected a count N >= 1 and an index from 0 to N-1");
    return shard{static_cast<std::size_t>(at) + 1, static_cast<std::size_t>(count)};
  }
  return std::nullopt;
}

std::uint64_t random_seed() {
  auto const now = static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
  std::random_device device;
  std::uint64_t const entropy = (static_cast<std::uint64_t>(device()) << 32) ^ device();
  // splitmix64's finaliser, so seeds of runs started close together still differ in every bit.
  std::uint64_t z = now ^ entropy ^ (static_cast<std::uint64_t>(::getpid()) << 17);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t parse_seed(std::string_view text) {
  if (text == "random") return random_seed();
  std::uint64_t value = 0;
  bool const hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
  if (!(hex ? parse_unsigned(text.substr(2), 16, value) : parse_unsigned(text, 10, value)))
    throw error("--seed " + std::string(text) + ": expected a non-negative 64-bit integer or 'random'");
  return value;
}

bool matches_glob(const std::string& glob, const std::string& qualified) {
  return ::fnmatch(glob.c_str(), qualified.c_str(), 0) == 0;
}

std::vector<std::size_t> select(const std::vector<std::string>& qualified, const std::vector<std::string>& filters,
                                shard part, const keyword_expression* keywords) {
  std::vector<std::size_t> chosen;
  if (part.count == 0) part = shard{};
  std::size_t matched = 0;
  for (std::size_t k = 0; k < qualified.size(); ++k) {
    bool match = filters.empty();
    for (const auto& glob : filters) match = match || matches_glob(glob, qualified[k]);
    if (!match || (keywords && !keywords->matches(qualified[k]))) continue;
    if (matched % part.count == part.index - 1) chosen.push_back(k);
    ++matched;
  }
  return chosen;
}

std::vector<std::string> suite_files(const std::vector<std::string>& named, const std::vector<std::string>& dirs) {
  namespace fs = std::filesystem;
  if (!named.empty()) {
    std::vector<std::string> out;
    for (const auto& path : named) {
      std::error_code ec;
      if (!fs::is_directory(path, ec)) {
        out.push_back(path);
        continue;
      }
      std::vector<std::string> const found = suites_in(path);
      if (found.empty()) throw error("no suite files (*.mcv) in " + path, error_kind::file);
      out.insert(out.end(), found.begin(), found.end());
    }
    return out;
  }
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<std::string> const found = suites_in(dir);
    if (!found.empty()) return found;
  }
  std::string tried;
  for (const auto& dir : dirs) tried += (tried.empty() ? "" : ", ") + dir;
  throw error("no suite files (*.mcv) in " + (tried.empty() ? std::string("any proofs directory") : tried) +
              ": name them, or set MATHC_PROOFS to a directory of them");
}

std::string render(const file_error& f) {
  std::string out = lang::render(f.diagnostic);
  for (const auto& d : f.more) out += lang::render(d);
  if (!f.more.empty()) out += f.file + ": " + std::to_string(f.more.size() + 1) + " errors\n";
  return out;
}

loaded_suites load_suites(const std::vector<std::string>& paths, const std::shared_ptr<const lang::definitions>& extra) {
  loaded_suites out;
  for (const auto& path : paths) {
    std::shared_ptr<lang::source_file> file;
    try {
      file = std::make_shared<lang::source_file>(lang::read_source(path));
    } catch (const error& e) {
      if (e.kind() != error_kind::file) throw;
      out.errors.push_back({path, lang::diagnostic_of(e), {}});
      continue;
    }
    try {
      // Every error of the file at once: the lines that do not parse, then the names the others do not define.
      std::vector<error> errors;
      suite s = parse_suite(file, &errors);
      add_definitions(s, extra);
      try {
        check_names(s);
      } catch (const error& e) {
        if (e.kind() != error_kind::syntax) throw;
        errors.push_back(e);
        errors.insert(errors.end(), e.also().begin(), e.also().end());
      }
      if (!errors.empty()) {
        std::stable_sort(errors.begin(), errors.end(), [](const error& a, const error& b) {
          return (a.span() ? a.span()->offset : 0) < (b.span() ? b.span()->offset : 0);
        });
        error first = errors.front();
        throw first.followed_by({errors.begin() + 1, errors.end()});
      }
      auto const same = std::find_if(out.suites.begin(), out.suites.end(), [&](const suite& t) { return t.name == s.name; });
      if (same != out.suites.end()) {
        std::string const message = "suite '" + s.name + "' is also defined in " +
                                    out.paths[static_cast<std::size_t>(same - out.suites.begin())];
        out.errors.push_back({path, {message, nullptr, {}, path}, {}});
        continue;
      }
      out.suites.push_back(std::move(s));
      out.paths.push_back(path);
    } catch (const error& e) {
      // At its place: in this file, in a file it loads, or, without one, about this file.
      file_error f{path, lang::diagnostic_of(e, file, path), {}};
      for (const error& later : e.also()) f.more.push_back(lang::diagnostic_of(later, file, path));
      out.errors.push_back(std::move(f));
    }
  }
  return out;
}

std::vector<const identity*> identities_of(const std::vector<suite>& suites) {
  std::vector<const identity*> out;
  for (const auto& s : suites)
    for (const auto& id : s.identities) out.push_back(&id);
  return out;
}

}  // namespace mathc::proofs
