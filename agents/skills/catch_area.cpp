#include "agents/skills/catch_area.hpp"

#include <algorithm>
#include <cmath>

namespace agents::skills {
namespace {

/// Taken off the area's length and half width, so that a ball found inside is inside for
/// the server's own rounding too (m).
constexpr double kCatchEdgeMargin = 1.0e-6;

}  // namespace

double sure_catch_length(const sim::PlayerType& type, const sim::ServerParams& sp) {
  return sp.catchable_area_l - sp.catchable_area_l * (type.catchable_area_l_stretch - 1.0);
}

double sure_catch_reach(const sim::PlayerType& type, const sim::ServerParams& sp) {
  const double l = sure_catch_length(type, sp);
  const double w = 0.5 * sp.catchable_area_w;
  return std::sqrt(l * l + w * w);
}

std::optional<double> sure_catch_direction(const Mover& goalie, sim::Vec2 ball, const sim::ServerParams& sp) {
  const double length = sure_catch_length(*goalie.type, sp) - kCatchEdgeMargin;
  const double half_width = 0.5 * sp.catchable_area_w - kCatchEdgeMargin;
  const sim::Vec2 rel = ball - goalie.pos;
  const double dist2 = rel.r2();
  if (length <= 0.0 || half_width <= 0.0 || dist2 > length * length + half_width * half_width) return std::nullopt;
  const double dmin = sim::deg2rad(sp.min_catch_angle);
  const double dmax = sim::deg2rad(sp.max_catch_angle);
  if (dist2 == 0.0) return sim::rad2deg(std::clamp(0.0, dmin, dmax));
  // In the frame turned by the catch direction the ball lies at angle psi = phi − dir; it is
  // inside when |psi| ∈ [lo, hi]: cos psi ≥ 0, dist·cos psi ≤ length, dist·|sin psi| ≤ half width.
  const double dist = std::sqrt(dist2);
  const double phi = sim::normalize_angle(rel.th() - goalie.body);
  const double lo = dist <= length ? 0.0 : std::acos(length / dist);
  const double hi = dist <= half_width ? 0.5 * sim::kPi : std::asin(half_width / dist);
  if (lo > hi) return std::nullopt;
  // dir = phi − psi (+ a turn), within [dmin, dmax]: keep the widest overlap, and its middle.
  double best_width = -1.0;
  double best_dir = 0.0;
  for (const double sign : {1.0, -1.0}) {
    const double psi_lo = sign > 0.0 ? lo : -hi;
    const double psi_hi = sign > 0.0 ? hi : -lo;
    for (const double wrap : {-2.0 * sim::kPi, 0.0, 2.0 * sim::kPi}) {
      const double a = std::max(dmin, phi - psi_hi + wrap);
      const double b = std::min(dmax, phi - psi_lo + wrap);
      if (b >= a && b - a > best_width) {
        best_width = b - a;
        best_dir = 0.5 * (a + b);
      }
    }
  }
  if (best_width < 0.0) return std::nullopt;
  return sim::rad2deg(best_dir);
}

}  // namespace agents::skills
