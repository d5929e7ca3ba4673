// A 64-bit FNV-1a hash of world states: the behaviour signature of `pitch bench`.
// Doubles are hashed by their bit patterns, so any change in any result shows.
#pragma once
#include <cstddef>
#include <cstdint>

#include "sim/world.hpp"

namespace pitch {

class WorldHash {
 public:
  /// Adds one world state: time, stoppage, mode, scores, ball, and every player's
  /// enabled flag, type, state bits, position, velocity, angles and stamina values.
  void add(const sim::World& world);
  /// Adds raw bytes (FNV-1a, byte by byte).
  void add_bytes(const void* data, std::size_t size);
  void add_u64(std::uint64_t v);
  void add_double(double v);
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xCBF29CE484222325ull;  // FNV-1a 64 offset basis
};

}  // namespace pitch
