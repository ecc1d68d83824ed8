// Checks of numeric options that say in words what is allowed, where
// CLI11's own (CLI::Range, CLI::PositiveNumber) print the type's whole range:
//   --run: "0" is not allowed: a run number is a whole number from 1
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <string>

#include "quoting/printable.hpp"

namespace solwave::cli {

// A whole number from low to high (high 0: no upper bound); what says what
// the number is ("a run number").
inline CLI::Validator whole_number(long low, long high, const std::string& what) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        long value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool whole = error == std::errc() && end == text.data() + text.size();
        if (whole && value >= low && (high == 0 || value <= high)) return {};
        std::string range = high == 0
                                ? "from " + std::to_string(low)
                                : "from " + std::to_string(low) + " to " + std::to_string(high);
        return "\"" + quoting::printable(text) + "\" is not allowed: " + what +
               " is a whole number " + range;
      },
      "", "");
}

// A finite real number of at least zero.
inline CLI::Validator non_negative_real(const std::string& what) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool number = error == std::errc() && end == text.data() + text.size();
        if (number && std::isfinite(value) && value >= 0) return {};
        return "\"" + quoting::printable(text) + "\" is not allowed: " + what +
               " is a finite number of 0 or more";
      },
      "", "");
}

}  // namespace solwave::cli

namespace solwave::cli {

// A finite real number above zero (a DX or a DT).
inline CLI::Validator positive_real(const std::string& what) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool number = error == std::errc() && end == text.data() + text.size();
        if (number && std::isfinite(value) && value > 0) return {};
        return "\"" + quoting::printable(text) + "\" is not allowed: " + what +
               " is a finite number above 0";
      },
      "", "");
}

}  // namespace solwave::cli
