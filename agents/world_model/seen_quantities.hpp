// What the printed numbers of a see or sense_body allow the true values to be: the inverse
// of the rcss quantization (spec §8.1, §8.4, §8.5), as closed intervals.
#pragma once

namespace agents::world_model {

/// A closed interval of possible true values.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  double mid() const { return 0.5 * (lo + hi); }
  double half_width() const { return 0.5 * (hi - lo); }
  bool contains(double v) const { return v >= lo && v <= hi; }
  /// `v` moved into the interval.
  double clamp(double v) const { return v < lo ? lo : (v > hi ? hi : v); }
};

/// True distances that the quantization model (default focus) prints as `n`:
/// Quantize(exp(rint(ln d / step)·step), 0.1) = n. `step` is quantize_step (ball, players)
/// or quantize_step_l (flags, goals, lines).
Range seen_distance_range(double n, double step);

/// r_dist/d for a printed DCHG at printed distance `n` (DCHG = n·Quantize(r_dist/d, 0.02)).
Range dist_change_ratio_range(double dist_change, double n);

/// r_dir in degrees per cycle for a printed DIRCHG (Quantize(r_dir, 0.1)).
Range dir_change_range(double dir_change);

/// Degrees that Rad2IDegRound prints as `d` (see directions, BODY, HEAD).
Range rounded_degrees_range(int d);

/// Degrees that Rad2IDeg (truncation toward zero) prints as `d` (sense_body speed
/// direction and head angle): [d, d+1) above zero, (d-1, d] below, (-1, 1) at zero.
Range truncated_degrees_range(int d);

/// Speeds that Quantize(|v|, 0.01) prints as `a` (never below 0).
Range speed_range(double a);

}  // namespace agents::world_model
