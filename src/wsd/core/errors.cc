#include "wsd/core/errors.h"

#include <cstdio>
#include <cstdlib>

namespace wsd {
namespace {
std::string Describe(const std::string& source, const std::string& key, const std::string& value,
                     const std::string& problem) {
  std::string text = source;
  if (!key.empty()) text += (text.empty() ? "" : ": ") + key;
  if (!value.empty()) text += " = " + value;
  return text + ": " + problem;
}
}  // namespace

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
