#include "agents/maxq/possession_value.hpp"

#include <algorithm>
#include <cmath>

#include "sim/field.hpp"

namespace agents::maxq {
namespace {

/// The value falls by e every kValueLength metres from the goal mouth, and a ball wide of
/// the goal is worth what a ball kWideFactor times as far straight in front would be.
constexpr double kValueLength = 16.0;
constexpr double kWideFactor = 1.6;

}  // namespace

double possession_value(sim::Vec2 p) {
  const double dx = sim::field::kPitchHalfLength - p.x;
  const double dy = std::max(0.0, std::fabs(p.y) - 4.0);
  const double d = std::sqrt(dx * dx + kWideFactor * kWideFactor * dy * dy);
  return kMaxPossessionValue * std::exp(-d / kValueLength);
}

}  // namespace agents::maxq
