// Errors, three tiers (docs/architecture.md, "Errors"):
//  - a bug is an assertion (WSD_CHECK): it aborts with file and line;
//  - bad user input is an InputError carrying the source (file or flag), the key path and the
//    offending value; the CLI turns it into exit code 2 and one line;
//  - an expected numerical outcome (no convergence, no path) is a status in a result record,
//    never an exception.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace wsd {

class InputError : public std::runtime_error {
 public:
  // source: a file path or "command line"; key: a key path such as "joints[1].limits" or a flag
  // such as "--order"; value: the offending value as the user wrote it; problem: what is wrong.
  InputError(std::string source, std::string key, std::string value, std::string problem);

  const std::string& source() const { return source_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string source_, key_, value_, problem_;
};

// Input that is valid but that one back end cannot serve (e.g. cut-joint:K has no rule for that
// many joints). The CLI treats it as bad input (exit 2); a sweep records the run as `unsupported`
// and goes on, where any other error in a run is `failed`.
class UnsupportedError : public InputError {
 public:
  using InputError::InputError;
};

// The longest source, key or value shown in a message, in bytes (the problem text: 4×).
inline constexpr size_t kMaxMessageField = 200;
// A key or value taken from a file (any source but "command line", "environment" and a Python
// function "wsd.…") is cut shorter: a message names the file and the position, and quotes its
// bytes only as a short escaped token (an unreadable file such as /etc/shadow is never echoed).
inline constexpr size_t kMaxFileKeyShown = 80;
inline constexpr size_t kMaxFileValueShown = 32;
// `text` on one line: control characters and bytes that are not well-formed UTF-8 escaped (\n, \t,
// \r, \xNN), at most max_bytes of output (cut between characters, never inside an escape or a
// UTF-8 sequence) followed by the count of input bytes left out. Every InputError message is built
// from it, so an error is always one line of bounded length.
std::string OneLine(const std::string& text, size_t max_bytes);

// Formats anything streamable, for error values: ToText(3.5) == "3.5".
template <typename T>
std::string ToText(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

[[noreturn]] void CheckFailed(const char* condition, const char* file, int line, const std::string& what);

}  // namespace wsd

// An internal invariant: failing it is a bug in wsd, not in the user's input.
#define WSD_CHECK(condition, what)                                                \
  do {                                                                            \
    if (!(condition)) ::wsd::CheckFailed(#condition, __FILE__, __LINE__, (what)); \
  } while (0)
