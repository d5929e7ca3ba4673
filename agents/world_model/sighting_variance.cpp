#include "agents/world_model/sighting_variance.hpp"

#include "agents/world_model/motion_variance.hpp"
#include "agents/world_model/seen_quantities.hpp"
#include "sim/vec2.hpp"

namespace agents::world_model {
namespace {

// The head angle the observer believes is off by a fraction of a degree (the pose fit's
// error): a spread of about this much (standard deviation, radians) on every direction.
const double kHeadSigma = sim::deg2rad(0.2);
// The width of a printed direction's rounding (Rad2IDegRound: whole degrees).
const double kDirectionStep = sim::deg2rad(1.0);
// Widths of the change terms' rounding: r_dist/d to 0.02, r_dir to 0.1 degree per cycle.
constexpr double kDistChangeRatioStep = 0.02;
const double kDirChangeStep = sim::deg2rad(0.1);

}  // namespace

SightingVariance sighting_variance(const sim::SeenObject& seen, double quantize_step, double self_pos_var,
                                   double self_vel_var) {
  SightingVariance v;
  const Range dist = seen_distance_range(seen.dist, quantize_step);
  const double r = dist.mid();
  const double radial = uniform_variance(dist.hi - dist.lo);
  const double tangential = uniform_variance(r * kDirectionStep) + r * r * kHeadSigma * kHeadSigma;
  v.pos = 0.5 * (radial + tangential) + self_pos_var;
  if (seen.has_change) {
    const double vr = uniform_variance(kDistChangeRatioStep * r);
    const double vt = uniform_variance(kDirChangeStep * r);
    v.vel = 0.5 * (vr + vt) + self_vel_var;
    v.has_vel = true;
  }
  return v;
}

}  // namespace agents::world_model
