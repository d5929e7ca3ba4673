// Whether this test was built with AddressSanitizer (the PITCH_SANITIZE build), for the few
// tests whose means do not work under it: ASan reserves terabytes of address space for its
// shadow memory, so an address-space limit (ulimit -v) keeps a sanitized binary from starting;
// such a test limits what the allocator may hold instead.
#pragma once

namespace pitch::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace pitch::testing
