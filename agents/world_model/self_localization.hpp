// Own position and global head angle from one see message. A client is never told either:
// it knows the landmark positions (field_marks.hpp) and sees each flag's distance and its
// direction relative to the head. The fit is a weighted least-squares (Gauss-Newton) fit of
// position and head angle to every named flag and goal, each residual weighted by what its
// quantization allows (spec §8.4: the distance to within its log step, the direction to
// within half a degree), with the seen lines (§8.6) as measurements of the head angle.
#pragma once
#include <optional>

#include "sim/percept.hpp"
#include "sim/vec2.hpp"

namespace agents::world_model {

/// A position and a global head angle (body + neck, radians).
struct Pose {
  sim::Vec2 pos;
  double head = 0.0;
};

/// The fitted pose and how well it fits.
struct PoseFit {
  Pose pose;
  int marks = 0;           ///< flags and goals used
  double rms = 0.0;        ///< root mean square of the normalized residuals (at most about 1 when consistent)
  double pos_sigma = 0.0;  ///< standard deviation of each position coordinate (m), from the fit
};

/// The fit, or nothing when the see names no flag or goal with a distance. `prior` (e.g. the
/// dead-reckoned pose) picks between the readings of a line the player may stand on either
/// side of, and seeds the fit when no line is seen. `quantize_step_l` is the server's
/// landmark quantization step (0.01).
std::optional<PoseFit> fit_pose(const sim::See& see, const std::optional<Pose>& prior, double quantize_step_l);

/// The head angle a seen line implies when the player stands on the given side of it
/// (`outside`: beyond the line, off the pitch), from its printed direction DIR (spec §8.6).
/// A DIR of 0 (the view axis parallel to the line) is ambiguous; `plus` picks sigma = +90°.
double head_from_line(int line_id, int dir_deg, bool outside, bool plus = true);

}  // namespace agents::world_model
