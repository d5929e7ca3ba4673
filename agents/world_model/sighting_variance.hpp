// How well one see entry of the ball or a player places it (spec §8.4, §8.5): the rcss
// quantization leaves the true distance anywhere in its log-step interval, the direction
// within half a degree of the printed one, and the change terms within their rounding.
// Taken as uniform over those intervals, they give a variance per global coordinate
// (radial and tangential spreads averaged: the belief keeps one isotropic variance), to
// which the observer's own uncertainty adds.
#pragma once
#include "sim/percept.hpp"

namespace agents::world_model {

struct SightingVariance {
  double pos = 0.0;      ///< variance of each position coordinate (m²)
  double vel = 0.0;      ///< variance of each velocity coordinate, when has_vel ((m/cycle)²)
  bool has_vel = false;  ///< the entry carries change terms
};

/// The variances of a sighting with a distance (`seen.has_dist`), seen by an observer whose
/// own position and velocity have variances `self_pos_var` and `self_vel_var`.
/// `quantize_step` is the server's quantize_step (0.1).
SightingVariance sighting_variance(const sim::SeenObject& seen, double quantize_step, double self_pos_var,
                                   double self_vel_var);

}  // namespace agents::world_model
