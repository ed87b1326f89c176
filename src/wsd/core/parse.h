// The one parser of numbers written by users, for the command line and for configs alike
// (docs/command-line.md, "Values"). Integers are decimal with an optional sign ("+1", "-3", "02"),
// or a number in exponent or decimal form that is exactly an integer ("1e6", "1000.0", "1.");
// anything else — hex ("0x10"), surrounding spaces, trailing characters, a fraction, a value
// outside the type's range — is rejected, never clamped or truncated.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace wsd {

// A finite double, or the reason the text is not one.
struct ParsedNumber {
  std::optional<double> value;
  std::string problem;  // empty when value holds
};
ParsedNumber ParseNumber(std::string_view text);

// A long long, or the reason the text is not one.
struct ParsedInteger {
  std::optional<long long> value;
  std::string problem;
};
ParsedInteger ParseInteger(std::string_view text);

}  // namespace wsd
