// WSD_ADDRESS_SANITIZER is defined in a build with AddressSanitizer (scripts/sanitize.sh): GCC
// defines __SANITIZE_ADDRESS__, clang 14 only answers __has_feature(address_sanitizer).
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define WSD_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WSD_ADDRESS_SANITIZER 1
#endif
#endif
