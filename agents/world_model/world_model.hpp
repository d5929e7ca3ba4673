// One player's belief about the match, built only from what a client receives: the
// connection facts in AgentInput and each cycle's percept (spec §8). Own position and head
// angle come from the seen flags and lines (self_localization.hpp), own velocity and
// stamina from sense_body, the ball and the other players from their see entries, the play
// mode and score from the referee's messages. Between sees it dead-reckons from the commands
// it sent and the counters of sense_body that confirm them, as rcss clients do. Every belief
// carries the variance of its position and velocity (motion_variance.hpp). Teammates' say
// messages (say_codec.hpp) are merged where they are more certain than the own belief. With
// the fullstate message (server::fullstate_l/r) it takes that instead. Global frame throughout.
#pragma once
#include <array>
#include <optional>

#include "agents/team.hpp"
#include "agents/world_model/ball_belief.hpp"
#include "agents/world_model/play_state.hpp"
#include "agents/world_model/player_belief.hpp"
#include "agents/world_model/self_localization.hpp"
#include "sim/command.hpp"

namespace agents::world_model {

/// What the player believes of itself.
struct SelfBelief {
  sim::Vec2 pos, vel;          ///< global frame
  double body = 0.0;           ///< global body angle (rad)
  double neck = 0.0;           ///< neck angle relative to the body (rad)
  bool located = false;        ///< a see (or a move) has fixed the position
  int pos_age = kNeverSeen;    ///< cycles since a see fixed the position
  double pos_var = 1e4;        ///< variance of each position coordinate (m²)
  double vel_var = 0.0;        ///< variance of each velocity coordinate ((m/cycle)², sense_body's rounding)
  double stamina = 8000.0, effort = 1.0, recovery = 1.0, capacity = 0.0;
  sim::ViewWidth view_width = sim::ViewWidth::Normal;
  int catch_ban = 0;           ///< steps until a catch can succeed again (counted from own catches)
  bool red_card = false;       ///< sent off: the server ignores this player from now on

  double head() const { return sim::normalize_angle(body + neck); }
  Pose pose() const { return {pos, head()}; }
};

class WorldModel {
 public:
  WorldModel(sim::Side side, int unum);

  /// Takes this cycle's input (call once per cycle, before deciding).
  void update(const AgentInput& in);
  /// Records what the agent sends this cycle, for the next update's dead reckoning.
  void sent(const sim::Commands& commands);

  sim::Side side() const { return side_; }
  int unum() const { return unum_; }
  int time() const { return time_; }
  const PlayState& play() const { return play_; }
  sim::PlayMode mode() const { return play_.mode; }
  int score_own() const { return play_.score(side_); }
  int score_opp() const { return play_.score(sim::opposite(side_)); }

  const SelfBelief& self() const { return self_; }
  const BallBelief& ball() const { return ball_; }
  const TeamBelief& teammates() const { return mates_; }   ///< own entry unused
  const TeamBelief& opponents() const { return opps_; }
  /// Teammate (`teammate` true) or opponent `unum` (1..11); oneself is not in it (see self()).
  const PlayerBelief& player(bool teammate, int unum) const {
    return (teammate ? mates_ : opps_)[static_cast<std::size_t>(unum - 1)];
  }
  /// The messages understood this cycle from teammates (say_codec.hpp), and those refused
  /// (not a message of this codec, or at odds with where the hearer heard it from).
  int heard_messages() const { return heard_; }
  int refused_messages() const { return refused_; }
  /// An opponent's type id where the fullstate told it; -1 (unknown) otherwise.
  int opponent_type(int unum) const { return opp_types_[static_cast<std::size_t>(unum - 1)]; }

  /// True when this cycle's belief came from the fullstate message.
  bool from_fullstate() const { return from_fullstate_; }
  /// Cycles since the last see (0: this cycle).
  int see_age() const { return see_age_; }
  /// True when the kick sent last cycle reached the ball (sense_body's kick count rose).
  bool kicked() const { return kicked_; }
  /// True when the own goalie holds the ball (its catch, until its free kick is taken).
  bool our_goalie_holds() const { return play_.holder == side_; }
  /// Half the view cone of the current view width (synch-see widths: 60, 120, 180 degrees).
  double view_half_angle(const sim::ServerParams& sp) const;

 private:
  struct Sent {
    std::optional<sim::Command> body;   // first body command
    std::optional<double> neck_moment;  // turn_neck
    sim::PlayMode mode = sim::PlayMode::Count;
  };

  void hear_referee(const sim::Percept& p);
  void take_fullstate(const AgentInput& in, const sim::FullState& fs, const sim::SenseBody& sb);
  void update_self(const AgentInput& in, const sim::SenseBody& sb, const SelfBelief& before);
  void update_ball(const AgentInput& in, const SelfBelief& before);
  void place_ball_for(const AgentInput& in, sim::PlayMode mode);
  void see(const AgentInput& in, const sim::See& see);
  void others_may_kick(const AgentInput& in);
  void hear_teammates(const AgentInput& in, const sim::Percept& p);

  sim::Side side_;
  int unum_;
  int time_ = 0;
  PlayState play_;
  SelfBelief self_;
  BallBelief ball_;
  TeamBelief mates_{}, opps_{};
  std::array<int, sim::kTeamSize> opp_types_{};
  sim::Counters last_count_{};
  bool have_count_ = false;
  Sent sent_;
  bool from_fullstate_ = false;
  bool kicked_ = false;
  bool caught_ = false;        // own catch heard this cycle
  bool collided_with_ball_ = false;  // sense_body's (collision (ball)) this cycle
  int see_age_ = kNeverSeen;
  int heard_ = 0, refused_ = 0;  // teammates' messages this cycle
  // Modes entered this cycle, in order, for the referee's ball placements.
  std::array<sim::PlayMode, 8> entered_{};
  int n_entered_ = 0;
};

}  // namespace agents::world_model
