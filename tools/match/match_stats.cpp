#include "tools/match/match_stats.hpp"

#include <cmath>
#include <cstddef>
#include <limits>

#include "sim/field.hpp"

namespace pitch {
namespace {

using sim::PlayMode;
using sim::Side;

std::size_t idx(Side s) { return static_cast<std::size_t>(sim::side_index(s)); }

// The side a sided play mode names ("_l" → Left), given its left variant.
bool mode_of_family(PlayMode m, PlayMode left_variant, Side& side) {
  if (m == left_variant) {
    side = Side::Left;
    return true;
  }
  if (m == sim::sided(left_variant, Side::Right)) {
    side = Side::Right;
    return true;
  }
  return false;
}

// The penalty shoot-out's modes: its kicks are not passes.
bool in_shootout(PlayMode mode) { return mode >= PlayMode::PenaltySetup_Left && mode <= PlayMode::PenaltyScore_Right; }

// A pending pass that the ball's going dead into `mode` ends as a failed attempt: not a
// goal, not the end of a half or of the match, not the shoot-out.
bool dead_ball_fails_pass(PlayMode mode) {
  if (mode == PlayMode::AfterGoal_Left || mode == PlayMode::AfterGoal_Right) return false;
  if (mode == PlayMode::BeforeKickOff || mode == PlayMode::TimeOver) return false;
  return !in_shootout(mode);
}

}  // namespace

double MatchStats::possession_share(int side_index) const {
  const long total = team[0].possession_cycles + team[1].possession_cycles;
  if (total == 0) return 0.5;
  return static_cast<double>(team[static_cast<std::size_t>(side_index)].possession_cycles) /
         static_cast<double>(total);
}

bool heads_into_goal(sim::Vec2 pos, sim::Vec2 vel, double decay, Side attacker, double half_length,
                     double goal_half_width) {
  const double dir = attacker == Side::Left ? 1.0 : -1.0;
  const double line_x = dir * half_length;
  const double dx = line_x - pos.x;            // signed distance to the goal line along x
  if (dx * dir < 0.0) return false;            // already beyond the line
  if (vel.x * dir <= 0.0) return false;        // at rest along x or moving away
  // The ball covers vel, vel·decay, vel·decay², ...: in all vel / (1 - decay).
  const double s = dx / vel.x;                 // multiples of vel needed to reach the line
  if (decay < 1.0 && s > 1.0 / (1.0 - decay)) return false;  // stops short of the line
  const double y_at_line = pos.y + vel.y * s;
  return std::fabs(y_at_line) <= goal_half_width;
}

MatchStatsCollector::MatchStatsCollector(const sim::ServerParams& sp)
    : half_length_(sim::field::kPitchHalfLength), goal_half_width_(sp.goal_width * 0.5), ball_decay_(sp.ball_decay) {}

void MatchStatsCollector::observe(const sim::World& world) {
  // Goals first: a goal scored in the same step as the kick that made it is one shot (the
  // goal), not a predicted shot plus a goal.
  for (std::size_t t = 0; t < 2; ++t) {
    const int scored = world.score[t] - prev_score_[t];
    for (int g = 0; g < scored; ++g) {
      ++stats_.team[t].goals;
      if (!shot_open_[t]) ++stats_.team[t].shots;
      shot_open_[t] = false;
    }
    prev_score_[t] = world.score[t];
  }

  // Cards.
  for (std::size_t slot = 0; slot < world.players.size(); ++slot) {
    const sim::Player& p = world.players[slot];
    Previous& prev = prev_[slot];
    TeamStats& team = stats_.team[idx(p.side)];
    if (p.yellow_cards > prev.yellow) team.yellow_cards += p.yellow_cards - prev.yellow;
    if (p.red_card && !prev.red) ++team.red_cards;
    prev.yellow = p.yellow_cards;
    prev.red = p.red_card;
  }

  const bool mode_changed = world.mode != prev_mode_;
  if (mode_changed) count_mode_entry(world);
  count_touches(world, mode_changed && world.mode != PlayMode::PlayOn);
  count_possession(world);
  prev_mode_ = world.mode;
}

void MatchStatsCollector::count_mode_entry(const sim::World& world) {
  Side side = Side::Neutral;
  const PlayMode m = world.mode;
  if (mode_of_family(m, PlayMode::OffSide_Left, side)) {
    ++stats_.team[idx(side)].offsides;
  } else if (mode_of_family(m, PlayMode::Foul_Charge_Left, side)) {
    ++stats_.team[idx(side)].fouls;
  } else if (mode_of_family(m, PlayMode::CornerKick_Left, side)) {
    ++stats_.team[idx(side)].corner_kicks;
  } else if (mode_of_family(m, PlayMode::FreeKick_Left, side) ||
             mode_of_family(m, PlayMode::IndFreeKick_Left, side)) {
    // The goalie's free kick after a catch starts with the ball in the goalie's hands.
    const bool after_catch = world.ball_holder >= 0 &&
                             world.at(world.ball_holder).side == side;
    if (!after_catch) ++stats_.team[idx(side)].free_kicks;
  }
}

void MatchStatsCollector::count_touches(const sim::World& world, bool ball_went_dead) {
  bool touched[2] = {false, false};
  bool kicked[2] = {false, false};
  int kicker[2] = {-1, -1};
  bool other_than_pending = false;
  for (std::size_t slot = 0; slot < world.players.size(); ++slot) {
    const sim::Player& p = world.players[slot];
    Previous& prev = prev_[slot];
    const bool kick = p.count.kick > prev.kicks;
    const bool tackle = p.count.tackle > prev.tackles && (p.state & sim::TACKLE) != 0 &&
                        (p.state & sim::TACKLE_FAULT) == 0;
    const bool caught = p.count.catch_ > prev.catches;
    const bool collided = (p.state & sim::BALL_COLLIDE) != 0;
    prev.kicks = p.count.kick;
    prev.tackles = p.count.tackle;
    prev.catches = p.count.catch_;
    if (!(kick || tackle || caught || collided)) continue;
    const std::size_t t = idx(p.side);
    touched[t] = true;
    if (static_cast<int>(slot) != pending_kicker_) other_than_pending = true;
    if (kick || tackle) {
      kicked[t] = true;
      if (kicker[t] < 0) kicker[t] = static_cast<int>(slot);
    }
  }
  const bool any_touch = touched[0] || touched[1];

  if (ball_went_dead) {
    // Out, goal, offside, foul, catch, half time: nothing pending survives.
    if (pending_kicker_ >= 0 && !pending_is_shot_ && dead_ball_fails_pass(world.mode))
      ++pass_attempts_[idx(world.at(pending_kicker_).side)];
    pending_kicker_ = -1;
    shot_open_ = {false, false};
    last_touch_side_ = Side::Neutral;
    return;
  }
  if (!any_touch) return;

  // A touch ends any open shot (a later goal is a new shot of the team credited).
  shot_open_ = {false, false};

  // Pass resolution: the first touch by another player after a kick.
  if (pending_kicker_ >= 0 && other_than_pending) {
    const std::size_t t = idx(world.at(pending_kicker_).side);
    const bool completed = touched[t] && !touched[1 - t];
    if (completed) ++stats_.team[t].passes;
    if ((completed || !pending_is_shot_) && !in_shootout(world.mode)) ++pass_attempts_[t];
    pending_kicker_ = -1;
  }

  // Last toucher, and a new kick that may become a pass or be a shot.
  if (touched[0] != touched[1]) last_touch_side_ = touched[0] ? Side::Left : Side::Right;
  if (kicked[0] != kicked[1] && touched[0] != touched[1]) {
    const std::size_t t = kicked[0] ? 0 : 1;
    pending_kicker_ = kicker[t];
    pending_is_shot_ = false;
    const Side attacker = t == 0 ? Side::Left : Side::Right;
    if (world.mode == PlayMode::PlayOn &&
        heads_into_goal(world.ball.pos, world.ball.vel, ball_decay_, attacker, half_length_, goal_half_width_)) {
      ++stats_.team[t].shots;
      shot_open_[t] = true;
      pending_is_shot_ = true;
    }
  } else if (kicked[0] || kicked[1]) {
    pending_kicker_ = -1;  // both teams at the ball in one step: contested, no pass, no shot
  }
}

void MatchStatsCollector::count_possession(const sim::World& world) {
  if (world.mode != PlayMode::PlayOn) return;
  ++stats_.play_on_cycles;
  Side side = last_touch_side_;
  if (side == Side::Neutral) {
    double best = std::numeric_limits<double>::infinity();
    for (const sim::Player& p : world.players) {
      if (!p.enabled) continue;
      const double d = (p.pos - world.ball.pos).r2();
      if (d < best) {
        best = d;
        side = p.side;
      } else if (d == best && p.side != side) {
        side = Side::Neutral;  // an exact tie between the teams: nobody
      }
    }
  }
  if (side != Side::Neutral) ++stats_.team[idx(side)].possession_cycles;
}

}  // namespace pitch
