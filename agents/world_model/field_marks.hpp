// The field's landmarks as every client carries them (spec §1.3): the 55 flags and goals in
// the order a see message lists them (a see entry's id indexes this table), and the four
// lines. Global frame, metres. The goal-mouth flags stay at ±7.01 whatever goal_width is.
#pragma once
#include <array>

#include "sim/vec2.hpp"

namespace agents::world_model {

inline constexpr int kNumMarks = 55;

/// Positions of the flags and goals, index = see id (0 is `f c`, 8 `g r`, 11 `g l`, ...).
inline constexpr std::array<sim::Vec2, kNumMarks> kMarks = {{
    {0.0, 0.0}, {0.0, -34.0}, {0.0, 34.0},                          // f c, f c t, f c b
    {52.5, -34.0}, {52.5, 34.0}, {-52.5, -34.0}, {-52.5, 34.0},     // f r t, f r b, f l t, f l b
    {52.5, 7.01}, {52.5, 0.0}, {52.5, -7.01},                        // f g r b, g r, f g r t
    {-52.5, 7.01}, {-52.5, 0.0}, {-52.5, -7.01},                     // f g l b, g l, f g l t
    {36.0, 20.16}, {36.0, 0.0}, {36.0, -20.16},                      // f p r b, c, t
    {-36.0, 20.16}, {-36.0, 0.0}, {-36.0, -20.16},                   // f p l b, c, t
    {0.0, -39.0},                                                    // f t 0
    {10.0, -39.0}, {20.0, -39.0}, {30.0, -39.0}, {40.0, -39.0}, {50.0, -39.0},        // f t r 10..50
    {-10.0, -39.0}, {-20.0, -39.0}, {-30.0, -39.0}, {-40.0, -39.0}, {-50.0, -39.0},   // f t l 10..50
    {0.0, 39.0},                                                     // f b 0
    {10.0, 39.0}, {20.0, 39.0}, {30.0, 39.0}, {40.0, 39.0}, {50.0, 39.0},             // f b r 10..50
    {-10.0, 39.0}, {-20.0, 39.0}, {-30.0, 39.0}, {-40.0, 39.0}, {-50.0, 39.0},        // f b l 10..50
    {57.5, 0.0},                                                     // f r 0
    {57.5, -10.0}, {57.5, -20.0}, {57.5, -30.0},                     // f r t 10..30
    {57.5, 10.0}, {57.5, 20.0}, {57.5, 30.0},                        // f r b 10..30
    {-57.5, 0.0},                                                    // f l 0
    {-57.5, -10.0}, {-57.5, -20.0}, {-57.5, -30.0},                  // f l t 10..30
    {-57.5, 10.0}, {-57.5, 20.0}, {-57.5, 30.0},                     // f l b 10..30
}};

/// The lines, see id 0..3: l (x = -52.5), r (x = 52.5), t (y = -34), b (y = 34).
enum class FieldLine : int { Left = 0, Right = 1, Top = 2, Bottom = 3 };

inline constexpr double kHalfLength = 52.5;
inline constexpr double kHalfWidth = 34.0;

}  // namespace agents::world_model
