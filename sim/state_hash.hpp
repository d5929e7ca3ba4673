// A 64-bit FNV-1a hash of a whole match state: every member sim/state_visit.hpp walks, doubles
// by their bit patterns, so any difference in any member shows.
#pragma once
#include <bit>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

#include "sim/state_visit.hpp"

namespace sim {

/// FNV-1a over bytes.
class Fnv1a64 {
 public:
  void add_bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      hash_ ^= p[i];
      hash_ *= 0x100000001B3ull;  // FNV-1a 64 prime
    }
  }
  void add_u64(std::uint64_t v) {
    unsigned char bytes[8];
    for (int i = 0; i < 8; ++i) bytes[i] = static_cast<unsigned char>(v >> (8 * i));
    add_bytes(bytes, sizeof bytes);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xCBF29CE484222325ull;  // FNV-1a 64 offset basis
};

/// The visitor behind state_hash(): each leaf's value (names are fixed by the walk).
class StateHasher {
 public:
  static constexpr bool mutates = false;
  static constexpr bool names = false;
  void enter(std::string_view) {}
  void leave() {}
  template <class T>
  void leaf(std::string_view, const T& x) {
    using U = std::remove_cvref_t<T>;
    if constexpr (std::is_same_v<U, std::string>) {
      h_.add_u64(x.size());
      h_.add_bytes(x.data(), x.size());
    } else if constexpr (std::is_same_v<U, double>) {
      h_.add_u64(std::bit_cast<std::uint64_t>(x));
    } else if constexpr (std::is_enum_v<U>) {
      h_.add_u64(static_cast<std::uint64_t>(x));
    } else {
      h_.add_u64(static_cast<std::uint64_t>(x));
    }
  }
  std::uint64_t value() const { return h_.value(); }

 private:
  Fnv1a64 h_;
};

/// The hash of every member of `x` (a Match, a Simulator, a World, ...).
template <class T>
std::uint64_t state_hash(const T& x) {
  StateHasher h;
  visit(h, "state", x);
  return h.value();
}

}  // namespace sim
