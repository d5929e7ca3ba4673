// How uncertain one moving object's belief is, and how that grows as rcss moves it (spec
// §3.4): per global coordinate, the variance of the position, of the velocity and their
// covariance. The two axes are taken as independent and alike (one isotropic 2×2 covariance
// per object). A step without a sighting does what the simulator does to the true state: the
// motion noise joins the velocity, the position moves by the velocity, the velocity decays;
// what the object could have done unseen (a dash, a kick) joins as more velocity noise.
#pragma once

namespace agents::world_model {

struct MotionVariance {
  double pos = 0.0;  ///< variance of each position coordinate (m²)
  double vel = 0.0;  ///< variance of each velocity coordinate ((m/cycle)²)
  double cov = 0.0;  ///< covariance of position and velocity along one axis

  /// One step of the rcss motion: `vel_noise` (variance per coordinate) joins the velocity,
  /// whose variance then stays within `max_vel_var` (what a speed cap allows), then pos += vel,
  /// vel *= decay.
  void step(double decay, double vel_noise, double max_vel_var = 1e300);
  /// The velocity cannot be less certain than `max_var` (a bound on the speed): caps it, and
  /// the covariance with it.
  void cap_velocity(double max_var);
  /// Widens the position variance to at least `p` and the velocity's to at least `v`.
  void at_least(double p, double v);
  /// Standard deviation of each position coordinate (m).
  double pos_sigma() const;
  /// Standard deviation of each velocity coordinate (m/cycle).
  double vel_sigma() const;
};

/// Variance per coordinate of the rcss motion noise v += polar(drand(0, rand·|v|), drand(-pi, pi)):
/// a radius uniform in [0, a] in a uniform direction, E[r²]/2 = a²/6.
double motion_noise_variance(double rand, double speed);

/// Variance of a value uniform over an interval of width `width`: width²/12.
double uniform_variance(double width);

/// The largest variance per coordinate of a velocity of magnitude at most `speed` in an
/// unknown direction (all of it on the circle of radius `speed`): speed²/2.
double max_velocity_variance(double speed);

/// The variance of each coordinate of a ± `bound` error (uniform within it): bound²/3.
double bound_variance(double bound);

}  // namespace agents::world_model
