// Seeded random streams with a specified output (xoshiro256**, seeded by
// SplitMix64) and our own conversions to doubles, so that draws reproduce on
// every platform and standard library. One stream per purpose (DESIGN.md).
#pragma once
#include <cmath>
#include <cstdint>
#include <utility>

namespace sim {

/// Stream ids: each purpose draws from its own stream, seeded from (match seed, id).
enum class StreamId : std::uint64_t {
  Physics = 1,        ///< motion/kick/tackle noise, shuffles, referee draws
  CommandOrder = 2,   ///< the order in which the 22 players' commands reach the server each cycle
  SeeNoiseBase = 0x100,  ///< + player slot: that player's perception noise
  AgentBase = 0x200,     ///< + player slot: that agent's own sampling
};

inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// xoshiro256** generator with the rcss draw helpers (spec §0).
class Rng {
 public:
  Rng() : Rng(0, 0) {}
  Rng(std::uint64_t seed, std::uint64_t stream) { reseed(seed, stream); }
  Rng(std::uint64_t seed, StreamId stream, int offset = 0)
      : Rng(seed, static_cast<std::uint64_t>(stream) + static_cast<std::uint64_t>(offset)) {}

  void reseed(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t sm = seed ^ (stream * 0xD1B54A32D192ED03ull);
    for (auto& w : s_) w = splitmix64(sm);
  }

  /// Next raw 64-bit output.
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// rcss drand(lo, hi): swaps reversed bounds; returns (lo+hi)/2 without drawing
  /// when hi - lo < 1e-10; otherwise uniform in [lo, hi).
  double drand(double lo, double hi) {
    if (lo > hi) std::swap(lo, hi);
    if (hi - lo < 1.0e-10) return (lo + hi) * 0.5;
    return lo + (hi - lo) * uniform01();
  }

  /// rcss irand(n): uniform integer in [0, n-1]; 0 without drawing when n <= 1.
  int irand(int n) {
    if (n <= 1) return 0;
    return static_cast<int>(next() % static_cast<std::uint64_t>(n));
  }

  /// Bernoulli(p); draws only when 0 < p < 1 (rcss decide()).
  bool bernoulli(double p) {
    if (p >= 1.0) return true;
    if (p <= 0.0) return false;
    return uniform01() < p;
  }

  /// Normal(mean, sd) by the Box-Muller transform (two uniforms per draw).
  double normal(double mean, double sd) {
    double u1 = uniform01();
    if (u1 < 1e-300) u1 = 1e-300;
    const double u2 = uniform01();
    return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  }

  /// Fisher-Yates shuffle of [first, last).
  template <class It>
  void shuffle(It first, It last) {
    const auto n = last - first;
    for (auto i = n - 1; i > 0; --i) {
      const auto j = static_cast<decltype(i)>(next() % static_cast<std::uint64_t>(i + 1));
      std::swap(first[i], first[j]);
    }
  }

  /// The generator's four state words, for sim/state_visit.hpp.
  template <class V, class Self>
  static void visit_state(V& v, Self& r) {
    v.leaf("s0", r.s_[0]);
    v.leaf("s1", r.s_[1]);
    v.leaf("s2", r.s_[2]);
    v.leaf("s3", r.s_[3]);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace sim
