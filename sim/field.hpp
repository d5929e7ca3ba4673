// The fixed geometry of the pitch (spec §1.2, §1.3): the compile-time constants of rcss
// src/field.h / serverparam.h, in metres, global frame (x from the left goal to the right
// goal, y positive towards the bottom touch line). The only source of these numbers in the
// tree; server::goal_width is a parameter (sim/params_list.hpp), not one of them.
//
// The derived constants are exact: halving a double and adding or subtracting these
// values introduce no rounding, which the static_asserts below check against the decimal
// literals the code used to carry.
#pragma once

#include "sim/vec2.hpp"

namespace sim::field {

/// rcss PITCH_LENGTH: goal line to goal line.
inline constexpr double kPitchLength = 105.0;
/// rcss PITCH_WIDTH: touch line to touch line.
inline constexpr double kPitchWidth = 68.0;
/// Half of PITCH_LENGTH: the goal lines are x = ±52.5.
inline constexpr double kPitchHalfLength = kPitchLength / 2.0;
/// Half of PITCH_WIDTH: the touch lines are y = ±34.
inline constexpr double kPitchHalfWidth = kPitchWidth / 2.0;
/// rcss PITCH_MARGIN: the strip outside the lines where players may stand and the outer
/// flags are.
inline constexpr double kPitchMargin = 5.0;

/// rcss CENTER_CIRCLE_R: the centre circle's radius, also the distance the opponents are
/// kept from the ball at kick-offs and free kicks.
inline constexpr double kCenterCircleRadius = 9.15;

/// rcss PENALTY_AREA_LENGTH: depth of the penalty area from the goal line.
inline constexpr double kPenaltyAreaLength = 16.5;
/// rcss PENALTY_AREA_WIDTH: extent of the penalty area along the goal line.
inline constexpr double kPenaltyAreaWidth = 40.32;
/// Half of PENALTY_AREA_WIDTH: the penalty area's sides are y = ±20.16.
inline constexpr double kPenaltyAreaHalfWidth = kPenaltyAreaWidth / 2.0;
/// |x| of the penalty area's front line (PITCH_LENGTH/2 − PENALTY_AREA_LENGTH = 36).
inline constexpr double kPenaltyAreaFrontX = kPitchHalfLength - kPenaltyAreaLength;
/// rcss PENALTY_SPOT_DIST: the penalty mark's distance from the goal line.
inline constexpr double kPenaltySpotDist = 11.0;

/// rcss GOAL_AREA_LENGTH: depth of the goal area from the goal line.
inline constexpr double kGoalAreaLength = 5.5;
/// rcss GOAL_AREA_WIDTH: extent of the goal area along the goal line.
inline constexpr double kGoalAreaWidth = 18.32;
/// Half of GOAL_AREA_WIDTH: the goal area's sides are y = ±9.16.
inline constexpr double kGoalAreaHalfWidth = kGoalAreaWidth / 2.0;
/// |x| of the goal area's front line (PITCH_LENGTH/2 − GOAL_AREA_LENGTH = 47).
inline constexpr double kGoalAreaFrontX = kPitchHalfLength - kGoalAreaLength;

/// rcss GOAL_WIDTH, the default goal mouth. The play uses the parameter server::goal_width;
/// this constant only places the goal-mouth flags, which rcss fixes whatever the parameter is.
inline constexpr double kGoalWidth = 14.02;
/// |y| of the goal-mouth flags `f g r t` ... (GOAL_WIDTH/2 = 7.01).
inline constexpr double kGoalFlagY = kGoalWidth / 2.0;
/// rcss GOAL_DEPTH: how far the goal reaches behind the goal line.
inline constexpr double kGoalDepth = 2.44;
/// rcss GOAL_POST_RADIUS: the posts stand just outside the mouth, centred on the goal line.
inline constexpr double kGoalPostRadius = 0.06;

/// rcss CORNER_ARC_R: radius of the corner arcs.
inline constexpr double kCornerArcRadius = 1.0;

/// |x| of the outer flags beyond the goal lines (`f r 0`, `f l t 10`, ...: 57.5).
inline constexpr double kOuterFlagX = kPitchHalfLength + kPitchMargin;
/// |y| of the outer flags beyond the touch lines (`f t 0`, `f b r 10`, ...: 39).
inline constexpr double kOuterFlagY = kPitchHalfWidth + kPitchMargin;

/// Centre of the left goal's mouth (`g l`).
inline constexpr Vec2 kLeftGoal{-kPitchHalfLength, 0.0};
/// Centre of the right goal's mouth (`g r`).
inline constexpr Vec2 kRightGoal{kPitchHalfLength, 0.0};

static_assert(kPitchHalfLength == 52.5 && kPitchHalfWidth == 34.0);
static_assert(kPenaltyAreaHalfWidth == 20.16 && kPenaltyAreaFrontX == 36.0);
static_assert(kGoalAreaHalfWidth == 9.16 && kGoalAreaFrontX == 47.0);
static_assert(kGoalFlagY == 7.01);
static_assert(kOuterFlagX == 57.5 && kOuterFlagY == 39.0);

}  // namespace sim::field
