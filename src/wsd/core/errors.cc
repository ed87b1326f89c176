#include "wsd/core/errors.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace wsd {
namespace {
std::string Describe(const std::string& source, const std::string& key, const std::string& value,
                     const std::string& problem) {
  std::string text = OneLine(source, kMaxMessageField);
  if (!key.empty()) text += (text.empty() ? "" : ": ") + OneLine(key, kMaxMessageField);
  if (!value.empty()) text += " = " + OneLine(value, kMaxMessageField);
  return text + ": " + OneLine(problem, 4 * kMaxMessageField);
}
}  // namespace

std::string OneLine(const std::string& text, size_t max_bytes) {
  size_t end = std::min(text.size(), max_bytes);
  // Cut on a character boundary: never inside a UTF-8 sequence (continuation bytes are 10xxxxxx).
  while (end < text.size() && end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  std::string line;
  for (size_t i = 0; i < end; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') line += "\\n";
    else if (c == '\r') line += "\\r";
    else if (c == '\t') line += "\\t";
    else if (c < 0x20 || c == 0x7F) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", c);
      line += escaped;
    } else {
      line += static_cast<char>(c);
    }
  }
  if (end < text.size()) line += "… (" + std::to_string(text.size() - end) + " more bytes)";
  return line;
}

InputError::InputError(std::string source, std::string key, std::string value, std::string problem)
    : std::runtime_error(Describe(source, key, value, problem)),
      source_(std::move(source)),
      key_(std::move(key)),
      value_(std::move(value)),
      problem_(std::move(problem)) {}

void CheckFailed(const char* condition, const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "wsd: internal error at %s:%d: %s (%s)\n", file, line, what.c_str(), condition);
  std::abort();
}

}  // namespace wsd
