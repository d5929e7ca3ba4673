#include "tools/lib/world_hash.hpp"

#include <cstring>

namespace pitch {

void WorldHash::add_bytes(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    hash_ ^= p[i];
    hash_ *= 0x100000001B3ull;  // FNV-1a 64 prime
  }
}

void WorldHash::add_u64(std::uint64_t v) {
  // Little-endian byte order whatever the host, so the signature is portable.
  unsigned char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
  add_bytes(b, sizeof b);
}

void WorldHash::add_double(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  add_u64(bits);
}

void WorldHash::add(const sim::World& w) {
  add_u64(static_cast<std::uint64_t>(w.time));
  add_u64(static_cast<std::uint64_t>(w.stoppage));
  add_u64(static_cast<std::uint64_t>(w.mode));
  for (int i = 0; i < 2; ++i) {
    add_u64(static_cast<std::uint64_t>(w.score[i]));
    add_u64(static_cast<std::uint64_t>(w.pen_score[i]));
    add_u64(static_cast<std::uint64_t>(w.pen_miss[i]));
  }
  add_double(w.ball.pos.x);
  add_double(w.ball.pos.y);
  add_double(w.ball.vel.x);
  add_double(w.ball.vel.y);
  for (const sim::Player& p : w.players) {
    add_u64(p.enabled ? 1u : 0u);
    add_u64(static_cast<std::uint64_t>(p.type));
    add_u64(p.state);
    add_double(p.pos.x);
    add_double(p.pos.y);
    add_double(p.vel.x);
    add_double(p.vel.y);
    add_double(p.body);
    add_double(p.neck);
    add_double(p.stamina);
    add_double(p.effort);
    add_double(p.recovery);
    add_double(p.capacity);
  }
}

}  // namespace pitch
