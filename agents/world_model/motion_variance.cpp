#include "agents/world_model/motion_variance.hpp"

#include <algorithm>
#include <cmath>

namespace agents::world_model {

void MotionVariance::step(double decay, double vel_noise, double max_vel_var) {
  vel += vel_noise;
  cap_velocity(max_vel_var);
  // p' = p + v: Var(p') = Var(p) + 2 Cov(p, v) + Var(v), Cov(p', v) = Cov(p, v) + Var(v).
  pos += 2.0 * cov + vel;
  cov += vel;
  // v' = decay·v.
  cov *= decay;
  vel *= decay * decay;
}

void MotionVariance::cap_velocity(double max_var) {
  if (vel <= max_var) return;
  // Scaling the velocity's spread keeps the correlation: the covariance scales by its root.
  cov *= std::sqrt(max_var / vel);
  vel = max_var;
}

void MotionVariance::at_least(double p, double v) {
  pos = std::max(pos, p);
  vel = std::max(vel, v);
}

double MotionVariance::pos_sigma() const { return std::sqrt(std::max(pos, 0.0)); }
double MotionVariance::vel_sigma() const { return std::sqrt(std::max(vel, 0.0)); }

double motion_noise_variance(double rand, double speed) {
  const double a = rand * speed;
  return a * a / 6.0;
}

double uniform_variance(double width) { return width * width / 12.0; }

double max_velocity_variance(double speed) { return speed * speed / 2.0; }

double bound_variance(double bound) { return bound * bound / 3.0; }

}  // namespace agents::world_model
