#include "wsd/core/build_info.h"

#include <ctime>
#include <fstream>

#include "wsd_git_describe.h"

namespace wsd {

std::string GitCommit() { return WSD_GIT_DESCRIBE; }
std::string BuildType() { return WSD_BUILD_TYPE; }
std::string CompilerName() { return WSD_CXX_COMPILER; }

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

namespace {
std::string FormatUtc(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[64];
  std::strftime(text, sizeof text, format, &utc);
  return text;
}
}  // namespace

std::string UtcStamp() { return FormatUtc("%Y%m%dT%H%M%SZ"); }
std::string UtcIsoTime() { return FormatUtc("%Y-%m-%dT%H:%M:%SZ"); }

}  // namespace wsd
