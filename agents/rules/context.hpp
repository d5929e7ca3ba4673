// What the rule-based player reasons on in one cycle: its own-frame view of the belief, the
// interception table of the believed ball, and its memory; plus the calls into the shared
// skills (agents/skills) in that frame. Built once per cycle by RulesAgent::act.
#pragma once
#include <array>
#include <optional>

#include <vector>

#include "agents/skills/intercept_table.hpp"
#include "agents/skills/kick_area.hpp"
#include "agents/skills/mover.hpp"
#include "agents/world_model/own_frame.hpp"
#include "agents/world_model/situation.hpp"
#include "sim/command.hpp"

namespace agents::rules {

using world_model::OwnFrame;
using world_model::PlayerView;
using world_model::Situation;

/// What a rules player remembers between cycles.
struct Memory {
  sim::PlayMode mode = sim::PlayMode::Count;  ///< mode believed last cycle
  int mode_age = 0;                           ///< cycles in the current mode (0 on entry)
  bool took_set_play = false;                 ///< this player kicked the ball in the current set play of ours
  int locked_taker = 0;                       ///< set-play taker that must not touch the ball again yet
  int lock_age = 0;
  sim::Side last_touch = sim::Side::Neutral;  ///< side that last played the ball (our goalie aside)
  int last_touch_age = 0;                     ///< cycles since that touch was seen (or the set play)
  int hold_cycles = 0;                        ///< cycles in a row this player held the ball
  int penalty_kicks = 0;                      ///< our shoot-out kicks so far
  double penalty_goal_x = 0.0;                ///< global x of the shoot-out goal (0 unknown)
  int goalie_moves = 0;                       ///< moves made in the current goalie free kick
};

/// The two sides' first reach of one ball path (skills::kUnreachable: never).
struct Race {
  int mate = skills::kUnreachable;  ///< the receiver's cycles
  int opp = skills::kUnreachable;   ///< the fastest opponent's cycles
};

class Context {
 public:
  /// `area` is this player's kick grid (its type's).
  Context(const OwnFrame& frame, const Memory& memory, const skills::KickArea& area);

  const OwnFrame& f;
  const Memory& memory;

  const PlayerView& me() const { return f.me(); }
  const sim::ServerParams& sp() const { return f.sp(); }
  /// Player `index` as the skills see it: unum-1 for teammates, 11 + unum-1 for opponents.
  const skills::Mover& mover(int index) const { return movers_[static_cast<std::size_t>(index)]; }
  /// The interception of the believed ball by player `index` (as mover()); unreachable for
  /// a player not known. Exact for every player as fast as the first of its side; for the
  /// others (who cannot be first) a lower bound of their cycles (lower_bound set, no plan).
  const skills::Interception& intercept_of(int index) const;
  /// This player's own interception, exact (solved when first asked, if intercept_of has
  /// only its lower bound).
  const skills::Interception& self_intercept() const;
  /// Cycles to the believed ball of teammate `unum` (kUnreachable: not known).
  int mate_cycles(int unum) const { return intercept_of(unum - 1).cycles; }
  /// Our fastest to the ball (the goalie only inside its area; the locked taker left out), 0: none.
  int fastest_mate() const { return fastest_mate_; }
  int fastest_mate_cycles() const { return fastest_mate_ == 0 ? skills::kUnreachable : mate_cycles(fastest_mate_); }
  /// The fastest opponent's index (11 + unum-1), -1 when none reaches the ball.
  int fastest_opp() const { return fastest_opp_; }
  int fastest_opp_cycles() const { return fastest_opp_ < 0 ? skills::kUnreachable : intercept_of(fastest_opp_).cycles; }
  /// The ball where the fastest player of either side gets it (the ball itself when nobody does).
  sim::Vec2 lighthouse() const;
  /// The offside line (own frame): the second-last opponent's x, at least the ball's and 0.
  double offside_x() const { return offside_x_; }
  /// Our side controls the ball: our fastest gets there before theirs (a tie, a ball both
  /// can play, is theirs: the safe side).
  bool we_control() const { return fastest_mate_cycles() < fastest_opp_cycles(); }

  /// The race for a ball kicked now from `from` with velocity `vel`: `receiver`'s cycles
  /// (0: our fastest but the kicker) against the opponents' fastest.
  Race race(sim::Vec2 from, sim::Vec2 vel, int receiver) const;

  // Skills, in the own frame, for this player.
  /// NavTo: none once within `precision`.
  std::optional<sim::Command> go_to(sim::Vec2 target, double precision, double power) const;
  std::optional<sim::Command> face(sim::Vec2 target, double tolerance_deg) const;
  std::optional<sim::Command> intercept() const;
  /// True in our set plays: a second touch by the taker would be a free-kick fault, so every
  /// kick plan is a single kick (speeds capped at what one kick reaches).
  bool single_kick() const { return single_kick_; }
  /// The first kick of the plan sending the ball to `target` at first speed `speed`.
  sim::Command kick_to(sim::Vec2 target, double speed) const;
  /// The fastest first speed towards `target` reachable within `kicks` kicks.
  double max_speed(sim::Vec2 target, int kicks) const;
  /// A kick-and-run (or, facing away, the turn with the ball first) toward `direction`
  /// that keeps the ball out of the opponents' reach; none when there is none.
  std::optional<sim::Command> dribble(double direction) const;
  /// Keeping the ball away from the opponents (a turn towards their goal when no kick is needed).
  sim::Command hold() const;
  /// The fastest kick into the most open direction ahead.
  sim::Command clear() const;

 private:
  void solve_contenders();

  const skills::KickArea& area_;
  std::array<skills::Mover, 2 * sim::kTeamSize> movers_{};
  std::array<int, 2 * sim::kTeamSize> table_index_{};  ///< index in the table's input, -1: not known
  std::vector<skills::TablePlayer> players_;
  std::vector<skills::Mover> opponents_;               ///< the known opponents, for the kick skills
  skills::InterceptTable table_;                       ///< the believed ball's path, solved per player
  mutable std::vector<skills::Interception> found_;    ///< per table player: exact, or the lower bound
  bool single_kick_ = false;
  int fastest_mate_ = 0;
  int fastest_opp_ = -1;
  double offside_x_ = 0.0;
};

}  // namespace agents::rules
