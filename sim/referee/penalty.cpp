// PenaltyRef (spec §7.12): the penalty shoot-out after a drawn match: setup, ready, the
// kick, score or miss, position checks (with the server moving players itself when
// pen_coach_moves_players), fouls, and the end of the shoot-out.
#include <cmath>
#include <limits>

#include "sim/referee/components.hpp"

namespace sim::referee {
namespace {

bool is_setup(PlayMode pm) { return pm == PlayMode::PenaltySetup_Left || pm == PlayMode::PenaltySetup_Right; }
bool is_ready(PlayMode pm) { return pm == PlayMode::PenaltyReady_Left || pm == PlayMode::PenaltyReady_Right; }
bool is_taken(PlayMode pm) { return pm == PlayMode::PenaltyTaken_Left || pm == PlayMode::PenaltyTaken_Right; }
bool is_result(PlayMode pm) {
  return pm == PlayMode::PenaltyMiss_Left || pm == PlayMode::PenaltyMiss_Right ||
         pm == PlayMode::PenaltyScore_Left || pm == PlayMode::PenaltyScore_Right;
}

}  // namespace

void PenaltyRef::analyse() {
  start_penalty_shootout();
  analyse_impl();
  prev_ball_pos_ = core_.world().ball.pos;
}

void PenaltyRef::start_penalty_shootout() {
  const ServerParams& sp = core_.sp();
  if (!first_time_ || !sp.penalty_shoot_outs || core_.mode() == PlayMode::BeforeKickOff) return;
  if (core_.point(Side::Left) != core_.point(Side::Right)) return;
  const int ht = core_.half_time();
  const bool no_halves = ht < 0 && sp.nr_normal_halfs + sp.nr_extra_halfs == 0;
  const bool time_is_up =
      ht >= 0 && core_.world().time >= ht * sp.nr_normal_halfs + core_.extra_half_time() * sp.nr_extra_halfs;
  if (!no_halves && !time_is_up) return;

  pen_side_ = core_.rng().drand(0.0, 1.0) < 0.5 ? Side::Left : Side::Right;  // the goal used
  core_.clear_ball_catcher();
  core_.announce(pen_side_ == Side::Left ? "penalty_onfield_l" : "penalty_onfield_r");
  // penalty_init switches the taker, so this picks the second taker.
  cur_pen_taker_ = core_.rng().drand(0.0, 1.0) < 0.5 ? Side::Left : Side::Right;
  // The goalie that defends the far goal is brought near the shoot-out goal.
  const Side far_side = pen_side_ == Side::Left ? Side::Right : Side::Left;
  for (Player& p : core_.world().players) {
    if (p.enabled && p.side == far_side && p.goalie)
      p.pos = {-side_sign(pen_side_) * (kPitchLength / 2.0 - 10.0), 10.0};
  }
  penalty_init();
  first_time_ = false;
}

void PenaltyRef::analyse_impl() {
  if (!is_penalty_shootout(core_.mode())) return;
  if (timeover_) {
    core_.change_mode(PlayMode::TimeOver);
    return;
  }
  const PlayMode pm = core_.mode();
  bool left_ok = penalty_check_players(Side::Left);
  bool right_ok = penalty_check_players(Side::Right);
  // While ready or taken, the server keeps everyone in place itself.
  if (core_.sp().pen_coach_moves_players && (is_ready(pm) || is_taken(pm))) {
    if (!left_ok) penalty_place_all_players(Side::Left);
    if (!right_ok) penalty_place_all_players(Side::Right);
    left_ok = right_ok = true;
  }
  if (timer_ < 0) return;  // rcss only complains on stderr
  if (timer_ == 0) handle_timeout(left_ok, right_ok);
  else handle_timer(left_ok, right_ok);
}

void PenaltyRef::handle_timeout(bool left_ok, bool right_ok) {
  const PlayMode pm = core_.mode();
  if (core_.sp().pen_coach_moves_players && is_setup(pm)) {
    if (!left_ok) penalty_place_all_players(Side::Left);
    if (!right_ok) penalty_place_all_players(Side::Right);
    left_ok = right_ok = true;
  }
  if (is_result(pm)) {
    penalty_init();
  } else if (left_ok && right_ok) {
    if (pm == PlayMode::PenaltySetup_Left) core_.change_mode(PlayMode::PenaltyReady_Left);
    else if (pm == PlayMode::PenaltySetup_Right) core_.change_mode(PlayMode::PenaltyReady_Right);
    else if (pm == PlayMode::PenaltyTaken_Left || pm == PlayMode::PenaltyReady_Left) penalty_miss(Side::Left);
    else if (pm == PlayMode::PenaltyTaken_Right || pm == PlayMode::PenaltyReady_Right) penalty_miss(Side::Right);
  } else if (cur_pen_taker_ == Side::Left) {
    penalty_foul(!left_ok ? Side::Left : Side::Right);
  } else if (cur_pen_taker_ == Side::Right) {
    penalty_foul(!right_ok ? Side::Right : Side::Left);
  }
}

void PenaltyRef::handle_timer(bool left_ok, bool right_ok) {
  const PlayMode pm = core_.mode();
  --timer_;
  const Vec2 ball = core_.world().ball.pos;
  if (is_result(pm)) {
    core_.place_ball(cur_pen_taker_, ball);  // the ball stays frozen
    return;
  }
  if (left_ok && right_ok) {
    const double ball_size = core_.sp().ball_size;
    if (cross_goal_line(core_, pen_side_, prev_ball_pos_)) {
      if (pm == PlayMode::PenaltyTaken_Left) penalty_score(Side::Left);
      else if (pm == PlayMode::PenaltyTaken_Right) penalty_score(Side::Right);
      core_.place_ball(pen_side_, ball);
    } else if (std::fabs(ball.x) > kPitchLength * 0.5 + ball_size ||
               std::fabs(ball.y) > kPitchWidth * 0.5 + ball_size) {
      core_.place_ball(pen_side_, ball);
      if (pm == PlayMode::PenaltyTaken_Left) penalty_miss(Side::Left);
      else if (pm == PlayMode::PenaltyTaken_Right) penalty_miss(Side::Right);
    }
  } else if (is_ready(pm) || is_taken(pm)) {
    if (core_.sp().pen_coach_moves_players) {
      if (!left_ok) penalty_place_all_players(Side::Left);
      if (!right_ok) penalty_place_all_players(Side::Right);
    } else if (cur_pen_taker_ == Side::Left) {
      penalty_foul(!left_ok ? Side::Left : Side::Right);
    } else if (cur_pen_taker_ == Side::Right) {
      penalty_foul(!right_ok ? Side::Right : Side::Left);
    }
  }
}

void PenaltyRef::ball_caught(int slot) {
  const PlayMode pm = core_.mode();
  if (!is_penalty_shootout(pm)) return;
  const Player& catcher = core_.player(slot);
  if (is_taken(pm)) {
    if (catcher.side == cur_pen_taker_) {
      penalty_foul(opposite(cur_pen_taker_));  // the taker team's goalie caught it
    } else if (!in_penalty_area(pen_side_, core_.world().ball.pos, core_.sp().ball_size)) {
      penalty_foul(opposite(cur_pen_taker_));  // caught outside the area
    } else {
      penalty_miss(cur_pen_taker_);  // a legal save
    }
  } else if (is_ready(pm)) {
    penalty_foul(catcher.side);
  }
  core_.place_ball(Side::Neutral, core_.world().ball.pos);
}

void PenaltyRef::kick_taken(int slot, double /*accel*/) {
  if (!is_penalty_shootout(core_.mode())) return;
  const Player& kicker = core_.player(slot);
  const PlayMode pm = core_.mode();
  if (core_.world().ball_holder >= 0) {
    // kicked while a goalie holds the ball: rcss only complains
  } else if (is_setup(pm)) {
    penalty_foul(kicker.side);  // no kicking during the setup
  } else if (!core_.sp().pen_allow_mult_kicks && is_taken(pm) && kicker.side == cur_pen_taker_) {
    penalty_foul(cur_pen_taker_);
  } else if (is_ready(pm) || is_taken(pm)) {
    if (is_ready(pm) && kicker.side == cur_pen_taker_ && taken_set(cur_pen_taker_).count(kicker.unum) > 0) {
      penalty_foul(cur_pen_taker_);  // this player has already taken a kick
    } else if (last_taker_ >= 0 && core_.player(last_taker_).side == cur_pen_taker_ && last_taker_ != slot) {
      penalty_foul(cur_pen_taker_);  // only the taker may play the ball
    } else if (kicker.side != cur_pen_taker_ && !kicker.goalie) {
      penalty_foul(opposite(cur_pen_taker_));  // a defending field player played the ball
    } else {
      last_taker_ = slot;
    }
  }

  const PlayMode now = core_.mode();
  if (now == PlayMode::PenaltyReady_Left || now == PlayMode::PenaltyReady_Right) {
    std::set<int>& taken = taken_set(now == PlayMode::PenaltyReady_Left ? Side::Left : Side::Right);
    taken.insert(kicker.unum);
    if (static_cast<int>(taken.size()) == kTeamSize) taken.clear();
    core_.change_mode(now == PlayMode::PenaltyReady_Left ? PlayMode::PenaltyTaken_Left
                                                         : PlayMode::PenaltyTaken_Right);
  } else if (!is_taken(now)) {
    core_.place_ball(pen_side_, core_.world().ball.pos);  // a kick that was not allowed does not move the ball
  }
}

void PenaltyRef::tackle_taken(int slot, double accel, bool foul) {
  if (!is_penalty_shootout(core_.mode())) return;
  const FoulCheck c = check_foul(core_, slot, foul);
  if (c.charge || c.yellow || c.red) {
    penalty_foul(core_.player(slot).side == cur_pen_taker_ ? cur_pen_taker_ : opposite(cur_pen_taker_));
  } else {
    kick_taken(slot, accel);
  }
}

void PenaltyRef::play_mode_change(PlayMode pm) {
  if (!is_penalty_shootout(core_.mode())) return;
  const ServerParams& sp = core_.sp();
  if (is_setup(pm)) {
    last_taker_ = -1;
    timer_ = sp.pen_setup_wait;
  } else if (is_ready(pm)) {
    last_taker_ = -1;
    timer_ = sp.pen_ready_wait;
  } else if (is_taken(pm)) {
    timer_ = sp.pen_taken_wait;
  } else if (is_result(pm)) {
    last_taker_ = -1;
    timer_ = sp.pen_before_setup_wait;
  } else {
    last_taker_ = -1;
  }
}

void PenaltyRef::penalty_init() {
  cur_pen_taker_ = cur_pen_taker_ == Side::Left ? Side::Right : Side::Left;
  const PlayMode pm = cur_pen_taker_ == Side::Left ? PlayMode::PenaltySetup_Left : PlayMode::PenaltySetup_Right;
  core_.place_ball(pm, Side::Neutral,
                   {-side_sign(pen_side_) * (kPitchLength / 2.0 - core_.sp().pen_dist_x), 0.0});
}

void PenaltyRef::penalty_score(Side side) {
  core_.change_mode(side == Side::Right ? PlayMode::PenaltyScore_Right : PlayMode::PenaltyScore_Left);
  core_.penalty_score(side, true);
  ++pen_nr_taken_;
  penalty_check_score();
}

void PenaltyRef::penalty_miss(Side side) {
  core_.change_mode(side == Side::Left ? PlayMode::PenaltyMiss_Left : PlayMode::PenaltyMiss_Right);
  ++pen_nr_taken_;
  core_.penalty_score(side, false);
  penalty_check_score();
}

void PenaltyRef::penalty_foul(Side side) {
  core_.announce(side == Side::Left ? "penalty_foul_l" : "penalty_foul_r");
  // A foul by the taking side is a miss, by the defending side a goal.
  if (side == Side::Left && cur_pen_taker_ == Side::Left) penalty_miss(Side::Left);
  else if (side == Side::Right && cur_pen_taker_ == Side::Right) penalty_miss(Side::Right);
  else if (side == Side::Left) penalty_score(Side::Right);
  else penalty_score(Side::Left);
}

void PenaltyRef::penalty_check_score() {
  const ServerParams& sp = core_.sp();
  const World& w = core_.world();
  const int left = w.pen_score[0];
  const int right = w.pen_score[1];
  if (pen_nr_taken_ > 2 * sp.pen_nr_kicks) {
    // Sudden death: decided after every pair of kicks.
    if (pen_nr_taken_ % 2 == 0 && left != right) {
      core_.announce(left > right ? "penalty_winner_l" : "penalty_winner_r");
      timeover_ = true;
    } else if (pen_nr_taken_ % 2 == 0 && pen_nr_taken_ >= 2 * (sp.pen_nr_kicks + sp.pen_max_extra_kicks)) {
      // rcss puts this test in an `else if` after the one above, which can never be reached,
      // so its shoot-out never ends while level; we stop after the extra kicks as the spec says.
      if (sp.pen_random_winner) {
        const Side winner = core_.rng().drand(0.0, 1.0) < 0.5 ? Side::Left : Side::Right;
        core_.announce(winner == Side::Left ? "penalty_winner_l" : "penalty_winner_r");
        core_.set_penalty_winner(winner);
      } else {
        core_.announce("penalty_draw");
      }
      timeover_ = true;
    }
    return;
  }
  // Normal kicks: stop as soon as one side cannot catch up any more.
  const int kicks_left = sp.pen_nr_kicks - pen_nr_taken_ / 2;
  int max_left = left + kicks_left;
  int max_right = right + kicks_left;
  if (pen_nr_taken_ % 2 == 1) {
    if (cur_pen_taker_ == Side::Left) --max_left;
    else if (cur_pen_taker_ == Side::Right) --max_right;
  }
  if (max_left < right) {
    core_.announce("penalty_winner_r");
    core_.change_mode(PlayMode::TimeOver);  // rcss switches at once here, unlike the other endings
  } else if (max_right < left) {
    core_.announce("penalty_winner_l");
    timeover_ = true;
  }
}

bool PenaltyRef::penalty_check_players(Side side) {
  const PlayMode pm = core_.mode();
  if (is_result(pm)) return true;
  const World& w = core_.world();
  int outside_count = 0;
  int outside_player = -1;
  int goalie = -1;
  for (int slot = 0; slot < kNumPlayers; ++slot) {
    const Player& p = w.at(slot);
    if (!p.enabled || p.side != side) continue;
    if (p.goalie) {
      goalie = slot;
      continue;
    }
    if (!Circle{{0.0, 0.0}, kKickOffClearDistance - core_.player_size(p)}.contains(p.pos)) {
      ++outside_count;
      outside_player = slot;
    }
  }
  if (goalie < 0) return false;
  const Vec2 g = w.at(goalie).pos;
  bool ok = true;
  if (side == cur_pen_taker_) {
    if (outside_count == 0) {
      // Everyone is in the circle: the goalie takes the kick if it stands at the ball.
      if (is_setup(pm) && (g - w.ball.pos).r() <= 2.0) outside_player = goalie;
    } else if (std::fabs(g.x) < kPitchLength / 2.0 - 1.5 || std::fabs(g.y) < kPenaltyAreaWidth / 2.0 - 1.5) {
      ok = false;  // the taking side's goalie must wait off the pitch by a corner
    } else if (outside_count > 1) {
      ok = false;  // only the taker may be outside the circle
    } else if (is_setup(pm) && outside_count == 1 && outside_player >= 0 &&
               (core_.player(outside_player).pos - w.ball.pos).r() > 2.0) {
      ok = false;  // the taker must stand at the ball
    }
  } else {
    if (!is_taken(pm) && (std::fabs(g.x) < kPitchLength / 2.0 - core_.sp().pen_max_goalie_dist_x ||
                          std::fabs(g.y) > core_.sp().goal_width * 0.5))
      ok = false;  // the defending goalie must stay near its line
    if (outside_count != 0) ok = false;
  }
  if (ok && outside_player >= 0) {
    const int unum = core_.player(outside_player).unum;
    if ((side == Side::Left && pm == PlayMode::PenaltySetup_Left && left_taken_.count(unum) > 0) ||
        (side == Side::Right && pm == PlayMode::PenaltySetup_Right && right_taken_.count(unum) > 0))
      ok = false;  // a player who has already kicked
  }
  return ok;
}

void PenaltyRef::penalty_place_all_players(Side side) {
  if (side == cur_pen_taker_) place_taker_team_players();
  else place_other_team_players();
}

void PenaltyRef::place_taker_team_players() {
  World& w = core_.world();
  const bool taken = is_taken(core_.mode());
  const int taker = last_taker_ >= 0 ? last_taker_ : candidate_taker();
  const double gx = -side_sign(pen_side_) * (kPitchLength / 2.0 + 2.0);
  const Vec2 wait_bottom(gx, 25.0);
  const Vec2 wait_top(gx, -25.0);
  for (int slot = 0; slot < kNumPlayers; ++slot) {
    Player& p = w.at(slot);
    if (!p.enabled || p.side != cur_pen_taker_) continue;
    if (slot == taker) {
      if (!taken && (p.pos - w.ball.pos).r() > 2.0) p.pos = Circle{w.ball.pos, 2.0}.nearest_edge(p.pos);
    } else if (p.goalie) {
      const Circle wait{p.pos.y > 0.0 ? wait_bottom : wait_top, 2.0};
      if (!wait.contains(p.pos)) p.pos = wait.nearest_edge(p.pos);
    } else {
      const Circle centre{{0.0, 0.0}, kKickOffClearDistance - core_.player_size(p)};
      if (!centre.contains(p.pos)) p.pos = centre.nearest_edge(p.pos);
    }
  }
}

void PenaltyRef::place_other_team_players() {
  World& w = core_.world();
  const bool taken = is_taken(core_.mode());
  const double max_dist = core_.sp().pen_max_goalie_dist_x;
  const double goalie_line =
      pen_side_ == Side::Left ? -kPitchLength / 2.0 + max_dist : kPitchLength / 2.0 - max_dist;
  for (Player& p : w.players) {
    if (!p.enabled || p.side == cur_pen_taker_) continue;
    if (p.goalie) {
      if (taken) continue;  // the goalie is free once the kick is taken
      if (pen_side_ == Side::Left) {
        if (p.pos.x - goalie_line > 0.0) p.pos = {goalie_line - 1.5, 0.0};
      } else if (p.pos.x - goalie_line < 0.0) {
        p.pos = {goalie_line + 1.5, 0.0};
      }
    } else {
      const Circle centre{{0.0, 0.0}, kKickOffClearDistance - core_.player_size(p)};
      if (!centre.contains(p.pos)) p.pos = centre.nearest_edge(p.pos);
    }
  }
}

int PenaltyRef::candidate_taker() {
  const World& w = core_.world();
  const std::set<int>& taken = taken_set(cur_pen_taker_);
  int candidate = -1;
  int goalie = -1;
  double min_dist2 = std::numeric_limits<double>::max();
  for (int slot = 0; slot < kNumPlayers; ++slot) {
    const Player& p = w.at(slot);
    if (!p.enabled || p.side != cur_pen_taker_) continue;
    if (taken.count(p.unum) > 0) continue;  // has already kicked
    if (p.goalie) {
      goalie = slot;
      continue;
    }
    const double d2 = (p.pos - w.ball.pos).r2();
    if (d2 < min_dist2) {
      min_dist2 = d2;
      candidate = slot;
    }
  }
  return candidate >= 0 ? candidate : goalie;
}

}  // namespace sim::referee
