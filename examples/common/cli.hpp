#pragma once
// Command-line helpers shared by the scenario tools (hulk_sim, compare, scalability).
#include <cstdlib>
#include <optional>
#include <string>

namespace cli {

/// `text` as a number in [lo, hi], or nothing (not a number, trailing characters, out of range).
inline std::optional<double> number_in(const char* text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(v >= lo && v <= hi)) return std::nullopt;
  return v;
}

/// The message of a bad number: "FLAG needs a number in [lo, hi], got 'TEXT'".
inline std::string bad_number(const std::string& flag, const char* text, double lo, double hi) {
  return flag + " needs a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + text + "'";
}

}  // namespace cli
