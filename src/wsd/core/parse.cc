#include "wsd/core/parse.h"

#include <charconv>
#include <cmath>

namespace wsd {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// The text without one leading '+' (std::from_chars takes '-' only).
std::string_view WithoutPlus(std::string_view text) {
  return !text.empty() && text[0] == '+' && text.size() > 1 && text[1] != '-' ? text.substr(1) : text;
}

bool LooksHex(std::string_view text) {
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) text.remove_prefix(1);
  return text.size() > 1 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
}

}  // namespace

ParsedNumber ParseNumber(std::string_view text) {
  if (text.empty()) return {std::nullopt, "expected a number, got nothing"};
  if (LooksHex(text)) return {std::nullopt, "expected a decimal number (hexadecimal is not accepted)"};
  const std::string_view digits = WithoutPlus(text);
  const char first = digits.empty() ? '\0' : digits[0];
  if (!(IsDigit(first) || first == '-' || first == '.')) return {std::nullopt, "expected a number"};
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) return {std::nullopt, "number out of the range of a double"};
  if (error != std::errc() || end != digits.data() + digits.size()) return {std::nullopt, "expected a number"};
  if (!std::isfinite(value)) return {std::nullopt, "expected a finite number"};
  return {value, ""};
}

ParsedInteger ParseInteger(std::string_view text) {
  if (text.empty()) return {std::nullopt, "expected an integer, got nothing"};
  if (LooksHex(text)) return {std::nullopt, "expected a decimal integer (hexadecimal is not accepted)"};
  const std::string_view digits = WithoutPlus(text);
  long long value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range)
    return {std::nullopt, "integer out of range (beyond ±9223372036854775807)"};
  if (error == std::errc() && end == digits.data() + digits.size()) return {value, ""};
  // "1e6", "1000.0", "1.": a number that is exactly an integer.
  const ParsedNumber number = ParseNumber(text);
  if (!number.value) return {std::nullopt, "expected an integer"};
  const double x = *number.value;
  if (x != std::floor(x)) return {std::nullopt, "expected an integer, not a fraction"};
  // 2^63 is exactly representable; every double below it in magnitude converts exactly.
  if (!(x >= -9223372036854775808.0 && x < 9223372036854775808.0))
    return {std::nullopt, "integer out of range (beyond ±9223372036854775807)"};
  return {static_cast<long long>(x), ""};
}

}  // namespace wsd
