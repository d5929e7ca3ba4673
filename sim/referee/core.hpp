// The stadium-level referee machinery of rcss (spec §7): the play-mode change with its
// announcements and notifications (Stadium::changePlayMode), ball placement for set plays,
// kick-off and half time, cards, scores, and the player placements the referees share
// (clearPlayersFromBall, placePlayersInTheirField, placePlayersInField). It owns the
// individual referees (Component) and calls them in rcss registration order.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/referee/referee.hpp"
#include "sim/referee/geometry.hpp"
#include "sim/referee/stadium.hpp"

namespace sim::referee {

class Core;
class TimeRef;
class BallStuckRef;
class OffsideRef;
class FreeKickRef;
class TouchRef;
class CatchRef;
class FoulRef;
class IllegalDefenseRef;
class PenaltyRef;

/// One rcss referee: every hook defaults to "ignore".
class Component {
 public:
  explicit Component(Core& core) : core_(core) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  /// Copies nothing of the base: a referee copied into another Core keeps its own Core, so
  /// a derived referee's defaulted assignment copies exactly its own state.
  Component& operator=(const Component&) { return *this; }

  virtual void analyse() {}
  virtual void kick_taken(int /*slot*/, double /*accel*/) {}
  virtual void failed_kick_taken(int /*slot*/) {}
  virtual void tackle_taken(int /*slot*/, double /*accel*/, bool /*foul*/) {}
  virtual void failed_tackle_taken(int /*slot*/) {}
  virtual void ball_touched(int /*slot*/) {}
  virtual void ball_caught(int /*slot*/) {}
  virtual void ball_punched(int /*slot*/) {}
  /// Called after the mode is set, before the kick-off side changes and before the announcement.
  virtual void play_mode_change(PlayMode /*pm*/) {}

 protected:
  Core& core_;
};

class Core {
 public:
  explicit Core(Stadium& stadium);
  ~Core();
  Core(const Core&) = delete;
  Core& operator=(const Core&) = delete;

  /// Copies every referee's state from `other` (a Core of another stadium); the stadium
  /// each Core judges stays its own.
  void assign_state(const Core& other);
  /// Every member of the state, for sim/state_visit.hpp (defined in sim/referee/components.hpp).
  template <class V, class Self>
  static void visit_state(V& v, Self& core);

  // --- dispatch to the referees, in registration order ---------------------
  void analyse();
  void kick_taken(int slot, double accel);
  void failed_kick_taken(int slot);
  void tackle_taken(int slot, double accel, bool foul);
  void failed_tackle_taken(int slot);
  void ball_touched(int slot);
  void ball_caught(int slot);
  void ball_punched(int slot);

  // --- access ---------------------------------------------------------------
  /// The individual referees (for inspection by tests and tools).
  const OffsideRef& offside_ref() const { return *offside_; }
  const FreeKickRef& free_kick_ref() const { return *free_kick_; }
  const TouchRef& touch_ref() const { return *touch_; }
  const PenaltyRef& penalty_ref() const { return *penalty_; }
  World& world() { return stadium_.world(); }
  const ServerParams& sp() const { return stadium_.params().server; }
  const PlayerParams& pp() const { return stadium_.params().player; }
  Rng& rng() { return stadium_.rng(); }
  Player& player(int slot) { return world().at(slot); }
  double player_size(const Player& p) const { return stadium_.type_of(p).player_size; }
  const PlayerType& type_of(const Player& p) const { return stadium_.type_of(p); }
  int num_types() const { return stadium_.num_types(); }
  PlayMode mode() { return world().mode; }
  Side kick_off_side() const { return kick_off_side_; }
  /// Half and extra-half lengths in cycles (rcss halfTime(), extraHalfTime()).
  int half_time() const { return sp().half_time_cycles(); }
  int extra_half_time() const { return sp().extra_half_time_cycles(); }
  /// rcss Team::enabled(): the team has a name; here also any connected player counts.
  bool team_enabled(Side side);
  int point(Side side) { return world().score[static_cast<std::size_t>(side_index(side))]; }
  bool ball_kickable(const Player& p) const;
  /// The shoot-out winner recorded by penaltyWinner (coin toss), Neutral if none.
  Side penalty_winner() const { return penalty_winner_; }
  /// Type changes made since the last call.
  std::vector<Substitution> take_substitutions();
  /// Type changes made and not taken, oldest first (left in place).
  const std::vector<Substitution>& substitutions() const { return substitutions_; }

  // --- stadium services -----------------------------------------------------
  void collisions() { stadium_.collisions(); }
  void announce(std::string text) { stadium_.announce(std::move(text)); }
  /// Stadium::changePlayMode (spec §7.1).
  void change_mode(PlayMode pm);
  /// Stadium::placeBall(side, pos): ball at pos, at rest; sets the kick-off side.
  void place_ball(Side kick_off_side, Vec2 pos);
  /// Stadium::placeBall(pm, side, pos): as above, then changes the mode (never to play_on or
  /// drop_ball during a shoot-out).
  void place_ball(PlayMode pm, Side kick_off_side, Vec2 pos);
  void clear_ball_catcher() { world().ball_holder = -1; }

  /// Stadium::kickOff (spec §7.2).
  void kick_off();
  /// Stadium::callHalfTime (spec §7.2).
  void call_half_time(Side kick_off_side, int half_time_count);
  /// recoverAll for every enabled player.
  void recovery_players();
  /// Team::assignPlayerTypes for both teams (spec §2.4).
  void assign_player_types();

  void score(Side side);
  void penalty_score(Side side, bool scored);
  void set_penalty_winner(Side side) { penalty_winner_ = side; }
  void yellow_card(int slot);
  void red_card(int slot);
  void punish_foul_play(int slot);
  /// Player::discard: disables the player (parking position, at rest) and marks it DISCARD.
  void discard(int slot);
  void set_player_state(int slot, std::uint32_t bits);

  // --- placements (sim/referee/placement.cpp) --------------------------------
  /// Stadium::placePlayersInField: players outside 115×78 go to its nearest edge.
  void place_players_in_field();
  /// Referee::placePlayersInTheirField (spec §7.3).
  void place_players_in_their_field();
  /// Referee::clearPlayersFromBall (spec §7.6); Neutral clears both teams.
  void clear_players_from_ball(Side side);

  // --- set-play awards (Referee::award*) --------------------------------------
  void award_free_kick(Side side, Vec2 pos);
  void award_goal_kick(Side side, Vec2 pos);
  void award_drop_ball(Vec2 pos);
  void award_kick_in(Side side, Vec2 pos);
  void award_corner_kick(Side side, Vec2 pos);

 private:
  void substitute(Player& p, int slot, int type);
  void assign_team_types(Side side);

  Stadium& stadium_;
  Side kick_off_side_ = Side::Left;
  Side penalty_winner_ = Side::Neutral;
  std::vector<Substitution> substitutions_;
  std::vector<std::unique_ptr<Component>> components_;
  TimeRef* time_ = nullptr;
  BallStuckRef* ball_stuck_ = nullptr;
  OffsideRef* offside_ = nullptr;
  FreeKickRef* free_kick_ = nullptr;
  TouchRef* touch_ = nullptr;
  CatchRef* catch_ = nullptr;
  FoulRef* foul_ = nullptr;
  IllegalDefenseRef* illegal_defense_ = nullptr;
  PenaltyRef* penalty_ = nullptr;
};

}  // namespace sim::referee
