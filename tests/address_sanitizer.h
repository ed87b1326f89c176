// WSD_ADDRESS_SANITIZER is defined in a build with AddressSanitizer (scripts/sanitize.sh): GCC
// defines __SANITIZE_ADDRESS__, clang 14 only answers __has_feature(address_sanitizer).
// kSanitizerTimeScale is how many times longer a test's wall-clock budget or guard is in this
// build: its code, instrumented at -O1 (Eigen's expression templates are not inlined), runs 10-100
// times slower than the Release build's (docs/limits.md, "Sanitizers").
#pragma once

#include <string>

#if defined(__SANITIZE_ADDRESS__)
#define WSD_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WSD_ADDRESS_SANITIZER 1
#endif
#endif

namespace wsd {
#if defined(WSD_ADDRESS_SANITIZER)
inline constexpr double kSanitizerTimeScale = 20.0;
#else
inline constexpr double kSanitizerTimeScale = 1.0;
#endif

// The shell prefix that caps the memory of the command after it at `megabytes` and kills it after
// `seconds`: a safety net, so that a regressed guard fails its test instead of hanging the suite or
// exhausting the machine. The cap is on address space (ulimit -v), except under AddressSanitizer,
// whose shadow memory needs terabytes of it: there ASan's own hard_rss_limit_mb caps the resident
// set (its background thread aborts the process past the limit).
inline std::string MemoryAndTimeCap(int megabytes, int seconds) {
  const std::string timeout = "timeout -s KILL " + std::to_string(seconds) + " ";
#if defined(WSD_ADDRESS_SANITIZER)
  return "ASAN_OPTIONS=\"${ASAN_OPTIONS}:hard_rss_limit_mb=" + std::to_string(megabytes) + "\" " + timeout;
#else
  return "ulimit -v " + std::to_string(megabytes * 1024) + "; " + timeout;
#endif
}
}  // namespace wsd
