// The individual rcss referees, in registration order (spec §3.3 step 5): TimeRef,
// BallStuckRef, OffsideRef, FreeKickRef, TouchRef, CatchRef, FoulRef, IllegalDefenseRef
// and PenaltyRef. (KeepawayRef is not implemented: `keepaway` is off by default and is
// ignored here.) Each keeps only its own state; all effects go through the Core.
#pragma once
#include <set>
#include <vector>

#include "sim/referee_core.hpp"

namespace sim::referee {

/// Half time, extra time and time up (spec §7.2).
class TimeRef final : public Component {
 public:
  using Component::Component;
  void analyse() override;
  int half_time_count() const { return half_time_count_; }

 private:
  int half_time_count_ = 0;  ///< rcss keeps this in a function-static variable
};

/// A ball that stays within ball_stuck_area for drop_ball_time steps of play_on (spec §7.6).
class BallStuckRef final : public Component {
 public:
  using Component::Component;
  void analyse() override;

 private:
  Vec2 last_ball_pos_;
  int counter_ = 0;
};

/// Offside marking, calls and the offside restart (spec §7.7), and the kick-off half rule (§7.3).
class OffsideRef final : public Component {
 public:
  using Component::Component;
  void analyse() override;
  void kick_taken(int slot, double accel) override { set_offside_mark(slot, accel); }
  void failed_kick_taken(int slot) override { check_intentional_action(slot); }
  void tackle_taken(int slot, double accel, bool) override { set_offside_mark(slot, accel); }
  void failed_tackle_taken(int slot) override { check_intentional_action(slot); }
  void ball_touched(int slot) override { set_offside_mark(slot, 0.0); }
  void play_mode_change(PlayMode pm) override;

  struct Candidate {
    int slot;
    Vec2 mark;  ///< (offside line, player y) when marked
  };
  const std::vector<Candidate>& candidates() const { return candidates_; }
  Side last_kicker_side() const { return last_kicker_side_; }

 private:
  void check_intentional_action(int slot);
  void set_offside_mark(int slot, double accel);
  void call_offside();
  void check_player_after_offside();

  int last_kick_time_ = -1;
  int last_kick_stoppage_time_ = -1;
  double last_kick_accel_ = 0.0;
  Side last_kicker_side_ = Side::Neutral;
  std::vector<Candidate> candidates_;
  Vec2 offside_pos_;
  int after_offside_time_ = 0;
};

/// Set plays → play_on, drop-ball timers, goal kicks, free-kick faults (spec §7.6, §7.9).
class FreeKickRef final : public Component {
 public:
  using Component::Component;
  void analyse() override;
  void kick_taken(int slot, double accel) override;
  void tackle_taken(int slot, double accel, bool) override { kick_taken(slot, accel); }
  void ball_touched(int slot) override;
  void play_mode_change(PlayMode pm) override;

  int timer() const { return timer_; }

 private:
  void call_free_kick_fault(Side side, Vec2 pos);
  void place_players_for_goal_kick();
  bool ball_stopped();
  bool too_many_goal_kicks() const;

  int timer_ = -1;
  bool kick_taken_ = false;
  int goal_kick_count_ = 0;
  int kick_taker_ = -1;
  int kick_taker_dashes_ = 0;
  int after_free_kick_fault_time_ = 0;
};

/// Goals, ball out of play, the last toucher, indirect mode, the after-goal pause (spec §7.4, §7.5).
class TouchRef final : public Component {
 public:
  using Component::Component;
  void analyse() override;
  void kick_taken(int slot, double accel) override;
  void tackle_taken(int slot, double accel, bool) override { kick_taken(slot, accel); }
  void ball_touched(int slot) override { kick_taken(slot, 0.0); }
  void play_mode_change(PlayMode pm) override;

  int last_touched() const { return last_touched_; }
  bool indirect_mode() const { return indirect_mode_; }

 private:
  void analyse_impl();
  bool check_goal();

  int last_touched_ = -1;
  int last_touched_time_ = 0;
  double last_touched_accel_ = 0.0;
  int last_indirect_kicker_ = -1;
  bool indirect_mode_ = false;
  int after_goal_time_ = 0;
  Vec2 prev_ball_pos_;
};

/// Goalie catches: free kick, catch fault, back pass; the held ball leaving the area (spec §7.8).
class CatchRef final : public Component {
 public:
  using Component::Component;
  void analyse() override;
  void kick_taken(int slot, double accel) override;
  void tackle_taken(int slot, double accel, bool) override { kick_taken(slot, accel); }
  void ball_touched(int slot) override;
  void ball_caught(int slot) override;
  void ball_punched(int slot) override;
  void play_mode_change(PlayMode pm) override;

 private:
  void call_back_pass(Side side);
  void call_catch_fault(Side side, Vec2 pos);

  int last_back_passer_time_ = 0;
  int last_back_passer_ = -1;
  int before_last_back_passer_ = -1;
  bool team_l_touched_ = false;
  bool team_r_touched_ = false;
  int after_back_pass_time_ = 0;
  int after_catch_fault_time_ = 0;
};

/// The outcome of Referee::checkFoul.
struct FoulCheck {
  bool charge = false;
  bool yellow = false;
  bool red = false;
};
/// Referee::checkFoul (spec §7.10): judges a successful tackle by `tackler`; foul-charges
/// (freezes) every opponent with the ball kickable when the tackle was an intentional foul.
FoulCheck check_foul(Core& core, int tackler, bool foul);

/// Fouls and cards after successful tackles, and the foul restart (spec §7.10).
class FoulRef final : public Component {
 public:
  using Component::Component;
  void analyse() override;
  void tackle_taken(int slot, double accel, bool foul) override;
  void play_mode_change(PlayMode pm) override;

 private:
  void call_foul(int tackler);

  int after_foul_time_ = 0;
};

/// Too many defenders in their own zone for too long (spec §7.11; off unless illegal_defense_number ≠ 0).
class IllegalDefenseRef final : public Component {
 public:
  using Component::Component;
  void analyse() override;
  void kick_taken(int slot, double accel) override;
  void tackle_taken(int slot, double accel, bool) override { kick_taken(slot, accel); }
  void play_mode_change(PlayMode pm) override;

 private:
  bool enabled() const { return core_.sp().illegal_defense_number != 0; }

  int left_counter_ = 0;
  int right_counter_ = 0;
  Side last_kicker_side_ = Side::Neutral;
  int last_kick_time_ = -1;
  int after_illegal_defense_time_ = 0;
};

/// The penalty shoot-out (spec §7.12).
class PenaltyRef final : public Component {
 public:
  using Component::Component;
  void analyse() override;
  void kick_taken(int slot, double accel) override;
  void tackle_taken(int slot, double accel, bool foul) override;
  void ball_caught(int slot) override;
  void ball_punched(int slot) override { ball_caught(slot); }
  void play_mode_change(PlayMode pm) override;

  Side pen_side() const { return pen_side_; }
  Side current_taker() const { return cur_pen_taker_; }
  int kicks_taken() const { return pen_nr_taken_; }

 private:
  void start_penalty_shootout();
  void analyse_impl();
  void handle_timeout(bool left_ok, bool right_ok);
  void handle_timer(bool left_ok, bool right_ok);
  void penalty_init();
  void penalty_foul(Side side);
  void penalty_check_score();
  bool penalty_check_players(Side side);
  void penalty_place_all_players(Side side);
  void place_taker_team_players();
  void place_other_team_players();
  int candidate_taker();
  void penalty_miss(Side side);
  void penalty_score(Side side);
  std::set<int>& taken_set(Side side) { return side == Side::Left ? left_taken_ : right_taken_; }

  bool first_time_ = true;  ///< rcss keeps this in a function-static variable
  int timer_ = -1;
  int pen_nr_taken_ = 0;
  Side pen_side_ = Side::Neutral;
  Side cur_pen_taker_ = Side::Neutral;
  std::set<int> left_taken_;   ///< unums that have taken a kick
  std::set<int> right_taken_;
  int last_taker_ = -1;
  Vec2 prev_ball_pos_;
  bool timeover_ = false;
};

/// rcss Referee::crossGoalLine(side, prev): the ball crossed `side`'s goal line between the
/// goal posts since `prev` (spec §7.5).
bool cross_goal_line(Core& core, Side side, Vec2 prev);

}  // namespace sim::referee
