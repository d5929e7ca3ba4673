// What every fuzz target shares: the input as text, split into a selector byte and the rest.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <string_view>

namespace pitch::fuzz {

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// The first byte chooses a variant (parser, protocol version, file name); the rest is the text.
struct Selected {
  unsigned choice = 0;
  std::string_view text;
};
inline Selected select(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return {};
  return {data[0], text_of(data + 1, size - 1)};
}

/// A property that must hold for every input: abort (a finding for libFuzzer) naming it.
inline void require(bool holds, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

}  // namespace pitch::fuzz
