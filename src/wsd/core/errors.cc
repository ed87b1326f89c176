#include "wsd/core/errors.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace wsd {
namespace {
// Whether `source` names a file (its keys and values are then the file's own bytes), not the
// command line, the environment or a Python function.
bool IsFileSource(const std::string& source) {
  return source != "command line" && source != "environment" && source.rfind("wsd.", 0) != 0;
}

std::string Describe(const std::string& source, const std::string& key, const std::string& value,
                     const std::string& problem) {
  const bool from_file = IsFileSource(source);
  std::string text = OneLine(source, kMaxMessageField);
  if (!key.empty()) text += (text.empty() ? "" : ": ") + OneLine(key, from_file ? kMaxFileKeyShown : kMaxMessageField);
  if (!value.empty()) text += " = " + OneLine(value, from_file ? kMaxFileValueShown : kMaxMessageField);
  return text + ": " + OneLine(problem, 4 * kMaxMessageField);
}
}  // namespace

namespace {
// The length of the well-formed UTF-8 sequence starting at text[i] (1 … 4), or 0 if there is none.
size_t Utf8SequenceAt(const std::string& text, size_t i) {
  const unsigned char lead = static_cast<unsigned char>(text[i]);
  const size_t length = lead >= 0xF0 && lead <= 0xF4 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC2 && lead < 0xE0 ? 2 : 0;
  if (length == 0 || i + length > text.size()) return 0;
  for (size_t k = 1; k < length; ++k)
    if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return 0;
  return length;
}
}  // namespace

std::string OneLine(const std::string& text, size_t max_bytes) {
  std::string line;
  size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    std::string piece;
    size_t used = 1;
    if (c == '\n') {
      piece = "\\n";
    } else if (c == '\r') {
      piece = "\\r";
    } else if (c == '\t') {
      piece = "\\t";
    } else if (c >= 0x20 && c < 0x7F) {
      piece.assign(1, static_cast<char>(c));
    } else if (c >= 0x80 && (used = Utf8SequenceAt(text, i)) > 0) {
      piece = text.substr(i, used);
    } else {
      used = 1;
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", c);
      piece = escaped;
    }
    if (line.size() + piece.size() > max_bytes) break;
    line += piece;
    i += used;
  }
  if (i < text.size()) line += "… (" + std::to_string(text.size() - i) + " more bytes)";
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
