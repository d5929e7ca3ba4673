// The field's landmarks as every client carries them (spec §1.3): the 55 flags and goals in
// the order a see message lists them (a see entry's id indexes this table), and the four
// lines. Global frame, metres. The goal-mouth flags stay at ±7.01 whatever goal_width is.
#pragma once
#include <array>

#include "sim/field.hpp"
#include "sim/vec2.hpp"

namespace agents::world_model {

inline constexpr int kNumMarks = 55;

namespace marks_detail {
// Shorthands for kMarks (sim/field.hpp): the goal and touch lines' |x| and |y|, the goal-mouth
// flags' |y|, the penalty area's front line and sides, the outer flags' |x| and |y|.
inline constexpr double kHalfL = sim::field::kPitchHalfLength, kHalfW = sim::field::kPitchHalfWidth, kGoalY = sim::field::kGoalFlagY;
inline constexpr double kPenX = sim::field::kPenaltyAreaFrontX, kPenY = sim::field::kPenaltyAreaHalfWidth;
inline constexpr double kOutX = sim::field::kOuterFlagX, kOutY = sim::field::kOuterFlagY;
}  // namespace marks_detail

/// Positions of the flags and goals, index = see id (0 is `f c`, 8 `g r`, 11 `g l`, ...).
inline constexpr std::array<sim::Vec2, kNumMarks> kMarks = [] {
  using namespace marks_detail;
  return std::array<sim::Vec2, kNumMarks>{{
    {0.0, 0.0}, {0.0, -kHalfW}, {0.0, kHalfW},                                              // f c, f c t, f c b
    {kHalfL, -kHalfW}, {kHalfL, kHalfW}, {-kHalfL, -kHalfW}, {-kHalfL, kHalfW},             // f r t, f r b, f l t, f l b
    {kHalfL, kGoalY}, {kHalfL, 0.0}, {kHalfL, -kGoalY},                                     // f g r b, g r, f g r t
    {-kHalfL, kGoalY}, {-kHalfL, 0.0}, {-kHalfL, -kGoalY},                                  // f g l b, g l, f g l t
    {kPenX, kPenY}, {kPenX, 0.0}, {kPenX, -kPenY},                                          // f p r b, c, t
    {-kPenX, kPenY}, {-kPenX, 0.0}, {-kPenX, -kPenY},                                       // f p l b, c, t
    {0.0, -kOutY},                                                                          // f t 0
    {10.0, -kOutY}, {20.0, -kOutY}, {30.0, -kOutY}, {40.0, -kOutY}, {50.0, -kOutY},         // f t r 10..50
    {-10.0, -kOutY}, {-20.0, -kOutY}, {-30.0, -kOutY}, {-40.0, -kOutY}, {-50.0, -kOutY},    // f t l 10..50
    {0.0, kOutY},                                                                           // f b 0
    {10.0, kOutY}, {20.0, kOutY}, {30.0, kOutY}, {40.0, kOutY}, {50.0, kOutY},              // f b r 10..50
    {-10.0, kOutY}, {-20.0, kOutY}, {-30.0, kOutY}, {-40.0, kOutY}, {-50.0, kOutY},         // f b l 10..50
    {kOutX, 0.0},                                                                           // f r 0
    {kOutX, -10.0}, {kOutX, -20.0}, {kOutX, -30.0},                                         // f r t 10..30
    {kOutX, 10.0}, {kOutX, 20.0}, {kOutX, 30.0},                                            // f r b 10..30
    {-kOutX, 0.0},                                                                          // f l 0
    {-kOutX, -10.0}, {-kOutX, -20.0}, {-kOutX, -30.0},                                      // f l t 10..30
    {-kOutX, 10.0}, {-kOutX, 20.0}, {-kOutX, 30.0},                                         // f l b 10..30
  }};
}();

/// The lines, see id 0..3: l (x = -52.5), r (x = 52.5), t (y = -34), b (y = 34).
enum class FieldLine : int { Left = 0, Right = 1, Top = 2, Bottom = 3 };

}  // namespace agents::world_model
