#include "agents/world_model/seen_quantities.hpp"

#include <algorithm>
#include <cmath>

namespace agents::world_model {

Range seen_distance_range(double n, double step) {
  // Quantize(q, 0.1) = n means q lies within 0.05 of n; q is a grid point exp(k·step), and
  // rint(ln d / step) = k means ln d lies within half a step of k·step.
  constexpr double kSlack = 1e-9;
  const double q_lo = n - 0.05 - kSlack;
  const double q_hi = n + 0.05 + kSlack;
  if (q_hi <= 0.0) return {0.0, 0.0};
  const double k_hi = std::floor(std::log(q_hi) / step);
  double k_lo = q_lo > 0.0 ? std::ceil(std::log(q_lo) / step) : -1e300;
  if (k_lo > k_hi) {
    // No grid point rounds to n (the grid is coarser than 0.1 far away): the nearest one.
    const double k = std::rint(std::log(std::max(n, 1e-9)) / step);
    return {std::exp((k - 0.5) * step), std::exp((k + 0.5) * step)};
  }
  const double lo = q_lo > 0.0 ? std::exp((k_lo - 0.5) * step) : 0.0;
  return {lo, std::exp((k_hi + 0.5) * step)};
}

Range dist_change_ratio_range(double dist_change, double n) {
  if (n <= 0.0) return {-0.01, 0.01};
  const double c = std::rint(dist_change / n / 0.02) * 0.02;
  return {c - 0.01, c + 0.01};
}

Range dir_change_range(double dir_change) { return {dir_change - 0.05, dir_change + 0.05}; }

Range rounded_degrees_range(int d) { return {d - 0.5, d + 0.5}; }

Range truncated_degrees_range(int d) {
  if (d > 0) return {static_cast<double>(d), d + 1.0};
  if (d < 0) return {d - 1.0, static_cast<double>(d)};
  return {-1.0, 1.0};
}

Range speed_range(double a) { return {std::max(0.0, a - 0.005), a + 0.005}; }

}  // namespace agents::world_model
