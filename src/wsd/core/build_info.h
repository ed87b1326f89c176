// What a results folder's meta.json records about the build and the machine.
#pragma once

#include <string>

namespace wsd {

std::string GitCommit();     // `git describe --always --dirty` of the source tree when it was built
std::string BuildType();     // CMAKE_BUILD_TYPE
std::string CompilerName();  // e.g. "GNU 12.2.0"
std::string CpuModel();      // /proc/cpuinfo "model name", or "unknown"
std::string UtcStamp();      // "20261213T031500Z", for folder names
std::string UtcIsoTime();    // "2026-12-13T03:15:00Z"

}  // namespace wsd
