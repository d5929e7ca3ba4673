#include "agents/skills/kick_area.hpp"

#include <algorithm>
#include <cmath>

#include "agents/world_model/action_model.hpp"

namespace agents::skills {
namespace {

/// Relative error allowed when a push is compared with the largest one (rounding only).
constexpr double kAccelTolerance = 1.0e-9;

bool within_moments(const sim::ServerParams& sp, double dir_deg) {
  return dir_deg >= sp.minmoment && dir_deg <= sp.maxmoment;
}

/// The kick direction (degrees, relative to the body) pointing the other way.
double reversed(double dir_deg) { return sim::rad2deg(sim::normalize_angle(sim::deg2rad(dir_deg) + sim::kPi)); }

}  // namespace

double max_kick_accel(const sim::ServerParams& sp, const sim::PlayerType& type, sim::Vec2 rel, double body,
                      double dir) {
  const double area = type.kickable_area(sp.ball_size);
  if (rel.r2() > area * area) return 0.0;
  const double rate = world_model::kick_rate(type, sp, rel, body);
  const double d = sim::rad2deg(sim::normalize_angle(dir - body));
  // A positive power pushes along the command's direction, a negative one against it.
  double power = 0.0;
  if (within_moments(sp, d)) power = std::max(power, sp.maxpower);
  if (within_moments(sp, reversed(d))) power = std::max(power, -sp.minpower);
  return std::min(power * rate, sp.ball_accel_max);
}

std::optional<sim::Command> kick_for_accel(const sim::ServerParams& sp, const sim::PlayerType& type, sim::Vec2 rel,
                                           double body, sim::Vec2 accel) {
  const double rate = world_model::kick_rate(type, sp, rel, body);
  if (rate <= 0.0) return std::nullopt;
  const double len = accel.r();
  if (len > sp.ball_accel_max * (1.0 + kAccelTolerance)) return std::nullopt;
  const double power = len / rate;
  const double d = sim::rad2deg(sim::normalize_angle(accel.th() - body));
  if (within_moments(sp, d) && power <= sp.maxpower * (1.0 + kAccelTolerance))
    return sim::Command::kick(std::min(power, sp.maxpower), d);
  const double back = reversed(d);
  if (within_moments(sp, back) && power <= -sp.minpower * (1.0 + kAccelTolerance))
    return sim::Command::kick(-std::min(power, -sp.minpower), back);
  return std::nullopt;
}

sim::Vec2 drifted(const Mover& m, int cycles) {
  sim::Vec2 p = m.pos, v = m.vel;
  for (int k = 0; k < cycles; ++k) {
    p += v;
    v *= m.type->player_decay;
  }
  return p;
}

KickArea::KickArea(const sim::ServerParams& sp, const sim::PlayerType& type) : sp_(&sp), type_(&type) {
  collision_dist_ = type.player_size + sp.ball_size;
  kickable_dist_ = type.kickable_area(sp.ball_size);
  all_directions_ = sp.minmoment <= -180.0 && sp.maxmoment >= 180.0;
  const double inner = collision_dist_ + kBodyClearance;
  const double outer = kickable_dist_ - kEdgeClearance;
  for (int ring = 0; ring < kRings; ++ring) {
    const double r = inner + (outer - inner) * ring / (kRings - 1);
    const int n = std::max(kMinRingPlaces, static_cast<int>(std::lround(kOuterRingPlaces * r / outer)));
    // Alternate rings are offset by half a step, so that the places interleave.
    const double offset = (ring % 2) * sim::kPi / n;
    for (int k = 0; k < n; ++k) {
      const sim::Vec2 rel = sim::Vec2::polar(r, offset + 2.0 * sim::kPi * k / n - sim::kPi);
      // Body frame: body angle 0; the largest push over all directions when they are all open.
      const double accel = all_directions_ ? max_kick_accel(sp, type, rel, 0.0, 0.0) : 0.0;
      places_.push_back({rel, accel});
    }
  }
}

}  // namespace agents::skills
