// Integer command-line options are checked as text before CLI11 converts
// them, so "--spp 99999999999" or "--threads 1.5" is refused with the range
// the option takes ("--spp: must be a whole number from 1 to 2147483647, got
// '99999999999'") rather than CLI11's raw "Could not convert", and no value
// reaches the program outside what its type and its use can hold.
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <string>

namespace limner::app {

inline CLI::Validator whole_number(long long min, long long max) {
  const std::string range = "from " + std::to_string(min) + " to " + std::to_string(max);
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        long long value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || error != std::errc() || stop != end || value < min || value > max)
          return "must be a whole number " + range + ", got '" + text + "'";
        return {};
      },
      "INT " + range);
}

}  // namespace limner::app
