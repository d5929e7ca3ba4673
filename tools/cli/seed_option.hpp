// The check of a --seed argument: a whole number 0..2^64-1 written in decimal digits, as the
// results files and logs print it. CLI11 alone would clamp "-1", "18446744073709551616" and
// "1e23" to one seed silently; these are refused with the reason instead.
#pragma once
#include <charconv>
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace pitch {

inline CLI::Validator seed_text() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
        if (digits && res.ec == std::errc() && res.ptr == text.data() + text.size()) return {};
        const std::string shown = text.size() > 40 ? text.substr(0, 40) + "..." : text;
        return "'" + shown + "' is not a seed: expected a whole number from 0 to 18446744073709551615 in decimal digits";
      },
      "SEED");
}

}  // namespace pitch
