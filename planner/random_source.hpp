// The random source the planner draws from. The planner never includes sim: callers
// pass any generator through this small interface (sim::Rng fits it with a two-line
// adapter), so planner results reproduce exactly when the source does.
#pragma once
#include <cstdint>

namespace planner {

/// A source of 64-bit random words. uniform01() is derived from next() in one fixed
/// way (the top 53 bits), the same conversion sim::Rng uses, so an adapter over a
/// sim::Rng gives the planner the very doubles the simulator would draw.
struct RandomSource {
  virtual ~RandomSource() = default;
  /// Next raw 64-bit output.
  virtual std::uint64_t next() = 0;
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

/// A self-contained SplitMix64 source, for planner tests and stand-alone use.
class SplitMix64Source final : public RandomSource {
 public:
  explicit SplitMix64Source(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() override;

 private:
  std::uint64_t state_;
};

}  // namespace planner
