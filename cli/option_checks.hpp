// SPDX-License-Identifier: GPL-2.0-or-later
// cli/option_checks.hpp: the checks of numeric options, with plain messages. CLI11's own would take "-5" for an
// unsigned count as 2^64-5, let `nan` through as a positive number, and print ranges ending in 1.79e308.
#pragma once

#include "core/lang/deadline.hpp"
#include "proofs/run/worker.hpp"

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>

namespace mathc::cli {

inline constexpr std::uint64_t max_trials = 1'000'000'000'000;
inline constexpr std::uint64_t max_jobs = 4096;

/// `text` as a count: decimal digits only, at most `max`.
inline std::optional<std::uint64_t> parse_count(const std::string& text, std::uint64_t max) {
  if (text.empty() || text.size() > 19 || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  std::uint64_t const n = std::stoull(text);
  if (n > max) return std::nullopt;
  return n;
}

/// A whole number from 0 to `max`: trials, jobs.
inline CLI::Validator count_check(std::uint64_t max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        if (parse_count(text, max)) return {};
        return "expected a whole number from 0 to " + std::to_string(max) + ", got '" + text + "'";
      },
      "0.." + std::to_string(max));
}

/// `text` as a decimal number above 0 (`10`, `1.5`, `1e300`): not `nan`, `inf`, `0x10` (which strtod reads
/// as 16), 0, negative, or beyond the range of a double.
inline std::optional<double> parse_positive(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789.eE+-") != std::string::npos) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  double const v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || errno == ERANGE || !std::isfinite(v) || v <= 0) return std::nullopt;
  return v;
}

/// A duration in seconds: parse_positive.
inline CLI::Validator seconds_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (parse_positive(text)) return {};
        return "expected a number of seconds above 0, got '" + text + "'";
      },
      "SECONDS > 0");
}

/// A positive size such as --max-terms: parse_positive.
inline CLI::Validator positive_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (parse_positive(text)) return {};
        return "expected a number above 0, got '" + text + "'";
      },
      "N > 0");
}

/// A size in bytes with an optional K, M or G suffix (powers of 1024): `2G`, `512M`, `65536`.
inline std::optional<std::uint64_t> parse_bytes(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::uint64_t scale = 1;
  std::string digits = text;
  switch (text.back()) {
    case 'K': case 'k': scale = std::uint64_t{1} << 10; digits.pop_back(); break;
    case 'M': case 'm': scale = std::uint64_t{1} << 20; digits.pop_back(); break;
    case 'G': case 'g': scale = std::uint64_t{1} << 30; digits.pop_back(); break;
    default: break;
  }
  auto const n = parse_count(digits, (std::uint64_t{1} << 50) / scale);
  if (!n || *n == 0) return std::nullopt;
  return *n * scale;
}

inline CLI::Validator bytes_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (parse_bytes(text)) return {};
        return "expected a size above 0 such as 65536, 512M or 2G, got '" + text + "'";
      },
      "BYTES");
}

/// `--timeout` and `--max-memory`, which bound the work for one identity (or one expansion).
struct limit_settings {
  double timeout = 10;
  std::string max_memory = "2G";

  proofs::limits limits() const { return {timeout, *parse_bytes(max_memory)}; }  // bytes_check passed it
};

/// Puts the limits on this process, for a command that evaluates in it (`eval`, `doctest`, `repl`): the time
/// limit from now (lang::set_time_limit), the memory limit for good.
inline void limit_this_process(const limit_settings& s) {
  lang::set_time_limit(s.timeout);
  proofs::limit_address_space(*parse_bytes(s.max_memory));  // bytes_check passed it
}

/// Registers `--timeout` (`what` says what it bounds) and `--max-memory` on `cmd`.
inline void add_limit_options(CLI::App& cmd, limit_settings& s, const std::string& what) {
  cmd.add_option("--timeout", s.timeout, "Seconds for " + what)->check(seconds_check())->capture_default_str();
  cmd.add_option("--max-memory", s.max_memory, "Address space for " + what + " (K, M, G suffixes)")
      ->check(bytes_check())
      ->capture_default_str();
}

/// The status of a command stopped by `signal`: 128 + its number, as a shell reports it (130 for SIGINT).
inline int signal_status(int signal) { return 128 + signal; }

}  // namespace mathc::cli
