// Per-team match statistics read from the world state after every step: goals, shots,
// possession, passes completed, offsides, fouls, cards, corner and free kicks. The
// collector is a run_match StepObserver; it only reads sim::World, so a test can feed it
// constructed states.
//
// Definitions (all per team; arrays are [left, right]):
//  - touch: in one step a player touched the ball when its kick counter rose (a kick that
//    reached the ball), its tackle counter rose with TACKLE and without TACKLE_FAULT (a
//    tackle that pushed the ball), its catch counter rose (a catch or a punch), or it has
//    BALL_COLLIDE. A "kick" below is a kick or a tackle.
//  - goals: rises of World::score (the shoot-out's pen_score is not counted here).
//  - shots: a kick in a step that ends in play_on after which the ball, rolling freely with
//    ball_decay and no noise (total reach vel / (1 - decay)), crosses the opponent's goal
//    line (x = ±52.5) with its centre within the goal mouth (|y| <= goal_width / 2); and
//    every goal not already preceded by such a shot since the last touch (a deflected goal
//    or an own goal counts as a shot of the team credited). So shots >= goals.
//  - possession: counted in the steps that end in play_on; the team of the last player to
//    touch the ball since the ball was last dead (any mode other than play_on), or, before
//    anyone touched it, the team of the player nearest the ball (none on an exact tie).
//    possession_share = team cycles / both teams' cycles.
//  - passes completed: a kick by a player, then the next touch by another player is by a
//    team mate, with the ball live in between (a step that ends in a newly entered mode
//    other than play_on cancels the pass: ball out, goal, offside, foul, catch). Touches by
//    the kicker himself keep the pass pending; a step touched by both teams completes none.
//  - pass attempts (not in the batch row; `pitch stats` reports them): every pending kick
//    of the pass rule above that ends, either at the next touch by another player (a team
//    mate alone: completed; an opponent or both teams: failed) or when the ball goes dead
//    before that touch (out, offside, foul, a catch: failed). A kick counted as a shot is
//    an attempt only when a team mate receives it (it is then a completed pass too); a ball
//    going dead by a goal, the end of a half or in the shoot-out ends no attempt. So
//    passes <= pass attempts. A dribble is a chain of kicks by one player: one attempt,
//    resolved as above.
//  - offsides: entries into offside_l / offside_r, for the team called offside.
//  - fouls: entries into foul_charge_l / foul_charge_r, for the team that fouled.
//  - yellow / red cards: rises of Player::yellow_cards, and red_card turning true (rcss makes
//    a second yellow a red: it counts as one red, the yellow count stays 1).
//  - corner kicks: entries into corner_kick_l / _r, for the team awarded.
//  - free kicks: entries into free_kick_* and indirect_free_kick_* for the team awarded,
//    except the goalie's free kick after a catch (the ball is held when the mode starts).
// The shoot-out modes count nothing but are not play_on either.
#pragma once
#include <array>

#include "sim/params.hpp"
#include "sim/simulator.hpp"
#include "sim/world.hpp"

namespace pitch {

/// One team's counts over a match.
struct TeamStats {
  int goals = 0;
  int shots = 0;
  int passes = 0;        ///< passes completed
  int offsides = 0;
  int fouls = 0;
  int yellow_cards = 0;
  int red_cards = 0;
  int corner_kicks = 0;
  int free_kicks = 0;
  long possession_cycles = 0;
  friend bool operator==(const TeamStats&, const TeamStats&) = default;
};

/// Both teams' counts, [left, right].
struct MatchStats {
  std::array<TeamStats, 2> team;
  long play_on_cycles = 0;  ///< steps that ended in play_on
  /// possession_cycles of `side_index` over both teams' possession cycles; 0.5 when neither has any.
  double possession_share(int side_index) const;
  friend bool operator==(const MatchStats&, const MatchStats&) = default;
};

/// True if a ball at `pos` moving with `vel` (as stored after a step, already decayed) and
/// rolling on with `decay` per cycle would cross the goal line of the team opposite
/// `attacker` (x = +half_length for the left team, -half_length for the right) with its
/// centre at |y| <= goal_half_width. A ball beyond the line already, at rest or moving away
/// is not heading in.
bool heads_into_goal(sim::Vec2 pos, sim::Vec2 vel, double decay, sim::Side attacker, double half_length,
                     double goal_half_width);

class MatchStatsCollector {
 public:
  /// Takes goal_width and ball_decay from the parameters; the pitch is rcss's 105 m long.
  explicit MatchStatsCollector(const sim::ServerParams& sp);

  /// Reads the world after one step. The first call compares with a world before any
  /// command (all counters zero, before_kick_off, score 0-0).
  void observe(const sim::World& world);
  /// The StepObserver form: observe(sim.world()).
  void operator()(const sim::Simulator& sim) { observe(sim.world()); }

  const MatchStats& stats() const { return stats_; }
  /// Pass attempts per side [left, right] (see the definitions above).
  const std::array<int, 2>& pass_attempts() const { return pass_attempts_; }

 private:
  struct Previous {
    int kicks = 0, tackles = 0, catches = 0, yellow = 0;
    bool red = false;
  };
  void count_mode_entry(const sim::World& world);
  void count_touches(const sim::World& world, bool ball_went_dead);
  void count_possession(const sim::World& world);

  double half_length_;
  double goal_half_width_;
  double ball_decay_;
  MatchStats stats_;
  std::array<Previous, sim::kNumPlayers> prev_{};
  sim::PlayMode prev_mode_ = sim::PlayMode::BeforeKickOff;
  std::array<int, 2> prev_score_{0, 0};
  int pending_kicker_ = -1;                 ///< slot of the kick that may become a pass
  bool pending_is_shot_ = false;            ///< that kick was counted as a shot
  std::array<int, 2> pass_attempts_{0, 0};
  std::array<bool, 2> shot_open_{false, false};  ///< a shot counted, no touch since
  sim::Side last_touch_side_ = sim::Side::Neutral;
};

}  // namespace pitch
