// The named thresholds of the rule-based player, each with what it decides. Distances in
// metres, times in cycles, own frame (the team attacks +x).
#pragma once

namespace agents::rules {

/// A shot is considered within this distance of the goal centre. The shot thresholds were
/// chosen over 40 rules vs rules matches (batch seed 101): with 28 m, margin 0 / -4 beyond
/// 12 m, and a pass safety of 1, the team shot 5 times and scored 1.4 goals per match; with
/// these values and kPassSafety 2 it shoots 18 times and scores 4.2 (helios-base vs
/// helios-base on rcssserver: 6.75), a long shot beating a lost ball in midfield.
inline constexpr double kShootRange = 35.0;
/// A shot is taken when every opponent reaches the shot's line no earlier than this many
/// cycles after the ball has crossed the goal line (negative: before; the reach model is
/// noise-free, takes the goalie's sure catch area, and the goalie's catch may still fail or
/// be late).
inline constexpr int kShotMargin = -3;
/// Within kMidShotRange the margin may be kMidShotMargin, within kCloseShotRange any margin
/// (a shot from there beats losing the ball in front of the goal).
inline constexpr double kMidShotRange = 28.0;
inline constexpr int kMidShotMargin = -8;
inline constexpr double kCloseShotRange = 20.0;

/// A pass is safe when its receiver gets the ball this many cycles before any opponent
/// (1 kept 0.47 of the passes, 2 keeps 0.46 and gains goals, 3 lost more balls in dribbles:
/// 0.42; see kShootRange).
inline constexpr int kPassSafety = 2;
/// A pass is made when the receiver's place is worth this much more than the kicker's own
/// (position value, see value_of), or the kicker is pressed.
inline constexpr double kPassGain = 2.0;
/// Passes to a receiver further than this are not tried (the kick noise grows with distance).
inline constexpr double kMaxPassDistance = 35.0;
/// Passes shorter than this are not worth a kick.
inline constexpr double kMinPassDistance = 4.0;
/// A teammate unseen for longer than this is not passed to.
inline constexpr int kMaxReceiverAge = 8;
/// Speed a pass should still have when it reaches the receiver (m/cycle).
inline constexpr double kPassEndSpeed = 0.9;

/// The kicker is pressed when an opponent can reach the ball within this many cycles.
inline constexpr int kPressedCycles = 1;
/// The ball is cleared instead of held when pressed in our own part of the pitch behind this x.
inline constexpr double kClearZoneX = -30.0;
/// The player holds the ball at most this many cycles in a row before it must play it on
/// (keeps play from sticking).
inline constexpr int kMaxHoldCycles = 12;

/// A dribble runs this many cycles behind the kicked ball before the next touch.
inline constexpr int kDribbleCycles = 3;
/// A dribble direction is open when no opponent reaches the dribble's point within the
/// dribble's cycles plus this margin.
inline constexpr int kDribbleSafety = 2;

/// A player intercepts when it reaches the ball first of the team and no later than this
/// many cycles after the fastest opponent (closing down a ball they will win).
inline constexpr int kInterceptLead = 6;
/// The second player presses (blocks) the opponent's ball carrier when the ball is behind
/// this x.
inline constexpr double kBlockZoneX = -25.0;
/// Defenders mark when the ball is (to be) behind this x.
inline constexpr double kMarkZoneX = -15.0;
/// Defenders mark opponents within this distance of their home position.
inline constexpr double kMarkRadius = 12.0;
/// A marker stands this far from its opponent, goal-side.
inline constexpr double kMarkDistance = 1.5;

/// Dash power when running home from far away, and when near (stamina keeping).
inline constexpr double kHomePowerFar = 90.0;
inline constexpr double kHomePowerNear = 45.0;
/// Home is "far" beyond this distance.
inline constexpr double kHomeFarDistance = 8.0;
/// Precision of positioning runs.
inline constexpr double kHomePrecision = 1.5;

/// A ball unseen for longer than this is searched for.
inline constexpr int kBallForgetCycles = 15;

/// Our set play: the taker waits this many cycles for the others to take their places
/// (well inside drop_ball_time, 100 cycles), and kicks at the latest after kSetPlayMaxWait.
inline constexpr int kSetPlayWait = 15;
inline constexpr int kSetPlayMaxWait = 60;
/// The goalie holds a caught ball this many cycles before its free kick.
inline constexpr int kGoalieHoldCycles = 20;
/// A released set-play taker stays off the ball at most this many cycles.
inline constexpr int kTakerLockCycles = 60;

/// Shoot-out: the taker shoots within this distance of the goal.
inline constexpr double kPenaltyShootRange = 14.0;

}  // namespace agents::rules
