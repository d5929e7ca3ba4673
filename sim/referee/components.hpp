// The individual rcss referees, in registration order (spec §3.3 step 5): TimeRef,
// BallStuckRef, OffsideRef, FreeKickRef, TouchRef, CatchRef, FoulRef, IllegalDefenseRef
// and PenaltyRef. (KeepawayRef is not implemented: `keepaway` is off by default and is
// ignored here.) Each keeps only its own state; all effects go through the Core.
#pragma once
#include <set>
#include <vector>

#include "sim/referee/core.hpp"
#include "sim/state_visit.hpp"

namespace sim::referee {

/// Half time, extra time and time up (spec §7.2).
class TimeRef final : public Component {
 public:
  using Component::Component;
  void analyse() override;
  int half_time_count() const { return half_time_count_; }


  /// Every member of the state, for sim/state_visit.hpp.
  template <class V, class Self>
  static void visit_state(V& v, Self& s) {
    visit(v, "half_time_count", s.half_time_count_);
  }

 private:
  int half_time_count_ = 0;  ///< rcss keeps this in a function-static variable
};

/// A ball that stays within ball_stuck_area for drop_ball_time steps of play_on (spec §7.6).
class BallStuckRef final : public Component {
 public:
  using Component::Component;
  void analyse() override;


  /// Every member of the state, for sim/state_visit.hpp.
  template <class V, class Self>
  static void visit_state(V& v, Self& s) {
    visit(v, "last_ball_pos", s.last_ball_pos_);
    visit(v, "counter", s.counter_);
  }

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

    template <class V, class Self>
    static void visit_state(V& v, Self& c) {
      v.leaf("slot", c.slot);
      visit(v, "mark", c.mark);
    }
  };
  const std::vector<Candidate>& candidates() const { return candidates_; }
  Side last_kicker_side() const { return last_kicker_side_; }


  /// Every member of the state, for sim/state_visit.hpp.
  template <class V, class Self>
  static void visit_state(V& v, Self& s) {
    visit(v, "last_kick_time", s.last_kick_time_);
    visit(v, "last_kick_stoppage_time", s.last_kick_stoppage_time_);
    visit(v, "last_kick_accel", s.last_kick_accel_);
    visit(v, "last_kicker_side", s.last_kicker_side_);
    visit(v, "candidates", s.candidates_);
    visit(v, "offside_pos", s.offside_pos_);
    visit(v, "after_offside_time", s.after_offside_time_);
  }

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


  /// Every member of the state, for sim/state_visit.hpp.
  template <class V, class Self>
  static void visit_state(V& v, Self& s) {
    visit(v, "timer", s.timer_);
    visit(v, "kick_taken", s.kick_taken_);
    visit(v, "goal_kick_count", s.goal_kick_count_);
    visit(v, "kick_taker", s.kick_taker_);
    visit(v, "kick_taker_dashes", s.kick_taker_dashes_);
    visit(v, "after_free_kick_fault_time", s.after_free_kick_fault_time_);
  }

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


  /// Every member of the state, for sim/state_visit.hpp.
  template <class V, class Self>
  static void visit_state(V& v, Self& s) {
    visit(v, "last_touched", s.last_touched_);
    visit(v, "last_touched_time", s.last_touched_time_);
    visit(v, "last_touched_accel", s.last_touched_accel_);
    visit(v, "last_indirect_kicker", s.last_indirect_kicker_);
    visit(v, "indirect_mode", s.indirect_mode_);
    visit(v, "after_goal_time", s.after_goal_time_);
    visit(v, "prev_ball_pos", s.prev_ball_pos_);
  }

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


  /// Every member of the state, for sim/state_visit.hpp.
  template <class V, class Self>
  static void visit_state(V& v, Self& s) {
    visit(v, "last_back_passer_time", s.last_back_passer_time_);
    visit(v, "last_back_passer", s.last_back_passer_);
    visit(v, "before_last_back_passer", s.before_last_back_passer_);
    visit(v, "team_l_touched", s.team_l_touched_);
    visit(v, "team_r_touched", s.team_r_touched_);
    visit(v, "after_back_pass_time", s.after_back_pass_time_);
    visit(v, "after_catch_fault_time", s.after_catch_fault_time_);
  }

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


  /// Every member of the state, for sim/state_visit.hpp.
  template <class V, class Self>
  static void visit_state(V& v, Self& s) {
    visit(v, "after_foul_time", s.after_foul_time_);
  }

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


  /// Every member of the state, for sim/state_visit.hpp.
  template <class V, class Self>
  static void visit_state(V& v, Self& s) {
    visit(v, "left_counter", s.left_counter_);
    visit(v, "right_counter", s.right_counter_);
    visit(v, "last_kicker_side", s.last_kicker_side_);
    visit(v, "last_kick_time", s.last_kick_time_);
    visit(v, "after_illegal_defense_time", s.after_illegal_defense_time_);
  }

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


  /// Every member of the state, for sim/state_visit.hpp.
  template <class V, class Self>
  static void visit_state(V& v, Self& s) {
    visit(v, "first_time", s.first_time_);
    visit(v, "timer", s.timer_);
    visit(v, "pen_nr_taken", s.pen_nr_taken_);
    visit(v, "pen_side", s.pen_side_);
    visit(v, "cur_pen_taker", s.cur_pen_taker_);
    visit(v, "left_taken", s.left_taken_);
    visit(v, "right_taken", s.right_taken_);
    visit(v, "last_taker", s.last_taker_);
    visit(v, "prev_ball_pos", s.prev_ball_pos_);
    visit(v, "timeover", s.timeover_);
  }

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

template <class V, Is<Substitution> T>
void visit_fields(V& v, T& s) {
  v.leaf("slot", s.slot);
  v.leaf("type", s.type);
}

template <class V, class Self>
void Core::visit_state(V& v, Self& core) {
  v.leaf("kick_off_side", core.kick_off_side_);
  v.leaf("penalty_winner", core.penalty_winner_);
  visit(v, "substitutions", core.substitutions_);
  visit(v, "time_ref", *core.time_);
  visit(v, "ball_stuck_ref", *core.ball_stuck_);
  visit(v, "offside_ref", *core.offside_);
  visit(v, "free_kick_ref", *core.free_kick_);
  visit(v, "touch_ref", *core.touch_);
  visit(v, "catch_ref", *core.catch_);
  visit(v, "foul_ref", *core.foul_);
  visit(v, "illegal_defense_ref", *core.illegal_defense_);
  visit(v, "penalty_ref", *core.penalty_);
}

}  // namespace sim::referee
