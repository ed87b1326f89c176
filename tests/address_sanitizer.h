// WSD_ADDRESS_SANITIZER is defined in a build with AddressSanitizer (scripts/sanitize.sh): GCC
// defines __SANITIZE_ADDRESS__, clang 14 only answers __has_feature(address_sanitizer).
// kSanitizerTimeScale is how many times longer a test's wall-clock budget or guard is in this
// build: its code, instrumented at -O1 (Eigen's expression templates are not inlined), runs 10-100
// times slower than the Release build's (docs/limits.md, "Sanitizers").
#pragma once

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
}  // namespace wsd
