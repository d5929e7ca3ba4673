// The simulator: one rcssserver "stadium" in process. As MuJoCo splits model and data, the
// parameters, player types and options are an immutable Model shared by every copy; the
// world, the physics random stream, the referees' state and the pending messages are the
// simulator's own, copied with it (a copy steps exactly as the original would).
// Player commands act when executed (spec §3.2); step() runs one cycle (§3.3).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/command.hpp"
#include "sim/params.hpp"
#include "sim/player_type.hpp"
#include "sim/rng.hpp"
#include "sim/world.hpp"

namespace sim {

class Referee;

/// Options that are not rcss parameters.
struct SimulatorOptions {
  bool referee_enabled = true;   ///< false: no referee at all (rcss coach_w_referee=0 with a trainer)
  bool shuffle_objects = true;   ///< seeded shuffle of the movable objects each step, as rcss does
};

/// What does not change during a match: parameters, player types, options.
struct Model {
  Params params;
  std::vector<PlayerType> types;  ///< indexed by type id; types[0] is the default type
  SimulatorOptions options;
};

class Simulator {
 public:
  /// Builds a stadium; player types are generated from `seed` (or player::random_seed).
  Simulator(const Params& params, std::uint64_t seed, SimulatorOptions options = {});
  /// Builds a stadium with the given player types (types[0] must be the default type).
  Simulator(const Params& params, std::vector<PlayerType> types, std::uint64_t seed,
            SimulatorOptions options = {});
  /// Builds a stadium on a shared model.
  Simulator(std::shared_ptr<const Model> model, std::uint64_t seed);
  ~Simulator();
  /// A copy shares the model and has its own copy of every piece of mutable state.
  Simulator(const Simulator& other);
  Simulator& operator=(const Simulator& other);

  const std::shared_ptr<const Model>& model() const { return model_; }
  const Params& params() const { return model_->params; }
  const ServerParams& sp() const { return model_->params.server; }
  const std::vector<PlayerType>& types() const { return model_->types; }
  const PlayerType& type_of(const Player& p) const { return model_->types[static_cast<std::size_t>(p.type)]; }
  World& world() { return world_; }
  const World& world() const { return world_; }
  Rng& rng() { return rng_; }
  Referee* referee() { return referee_.get(); }
  const Referee* referee() const { return referee_.get(); }
  const SimulatorOptions& options() const { return model_->options; }

  // --- set-up -------------------------------------------------------------
  /// Connects (enables) a player as rcss does at (init): parking position, recoverAll.
  /// `version` is the client protocol version: v18+ clients start in synch-see mode.
  void connect(Side side, int unum, bool goalie = false, int version = 19);
  void set_team_name(Side side, std::string name);
  /// Sets a connected player's type (before kick-off) and resets its stamina.
  void set_player_type(int slot, int type);
  /// Sets the types of a team's unums 1..11 from its configuration and exempts the team from
  /// the first kick-off's automatic assignment (spec §2.4). Each non-default type may be used at
  /// most player::pt_max times; type 0 is exempt, as with allow_mult_default_type.
  void fix_team_types(Side side, const std::array<int, kTeamSize>& types);
  bool types_fixed(Side side) const { return types_fixed_[static_cast<std::size_t>(side_index(side))]; }

  // --- commands and the step ------------------------------------------------
  /// Executes one command of player `slot` now (spec §3.2): turn/kick/tackle/catch/move act
  /// at once on the committed state; dash is recorded for the next step.
  void execute(int slot, const Command& command);
  void execute(int slot, const Commands& commands) {
    for (const auto& c : commands) execute(slot, c);
  }
  /// One simulation step in the rcss order (spec §3.3).
  void step();

  // --- services used by commands and referees ------------------------------
  /// Stadium::collisions (spec §6.2).
  void collisions();
  /// recoverAll for one player / all enabled players (spec §5).
  void recover(Player& p);
  void recover_all();
  /// Stadium::kickOff (spec §7.2): acts only at a half boundary.
  void kick_off();
  /// Changes the play mode through the referee (announces it, resets the referees' state).
  void change_mode(PlayMode mode);
  /// Records a referee announcement at the current time.
  void announce(std::string text);
  /// Removes and returns the announcements made since the last call.
  std::vector<RefereeMessage> take_announcements();
  /// The announcements made since take_announcements() last ran (left in place).
  const std::vector<RefereeMessage>& announcements() const { return pending_announcements_; }
  /// Stadium::ballCaught after a successful catch (spec §4.7).
  void ball_caught(int slot);

  /// Makes the next tackle's success draw come out as `success` instead of drawing
  /// (for replaying recorded runs, where the server's own draw is known). It applies to the
  /// next tackle command only and is dropped if that tackle never reaches the draw.
  void force_next_tackle_outcome(bool success) { forced_tackle_ = success; }
  /// Messages said in the last cycle, in execution order (heard next cycle).
  struct Said {
    int slot;
    std::string message;
  };
  const std::vector<Said>& said() const { return said_; }
  /// Every player's position when the first message of the last cycle was said (the range
  /// test of hear measures at say time, spec §8.9). Valid while said() is not empty.
  const std::array<Vec2, kNumPlayers>& say_positions() const { return say_positions_; }

  // --- trainer (offline coach) ---------------------------------------------
  /// (move (ball) x y [dir [vx vy]]): position and velocity; a held ball is released.
  void trainer_move_ball(Vec2 pos, Vec2 vel);
  /// (move (player T U) x y [body [vx vy]]): global frame, body in degrees clamped to
  /// [minmoment, maxmoment] (not normalised, as rcss); collisions after.
  void trainer_move_player(int slot, Vec2 pos, std::optional<double> body_deg, std::optional<Vec2> vel);
  /// (recover): recoverAll for every player.
  void trainer_recover() { recover_all(); }
  /// (change_mode MODE).
  void trainer_change_mode(PlayMode mode) { change_mode(mode); }

  /// Every member of the mutable state, for sim/state_visit.hpp (defined in sim/match.hpp).
  template <class V, class Self>
  static void visit_state(V& v, Self& s);

 private:
  /// Copies every piece of mutable state of `other` (the model is set by the caller).
  void copy_state(const Simulator& other);
  void apply_legs_effect(Player& p);
  void reset_command_flags(Player& p);
  void move_objects();
  void update_stamina(Player& p);
  void reset_state(Player& p);
  /// Runs the end-of-step state reset (spec §3.3 step 9) once the step's output has been read:
  /// before the next command, trainer action or step.
  void finish_previous_step();
  void integrate(bool is_ball, int slot);
  void goal_posts(Vec2& pos, Vec2& vel, Vec2& disp, double size, Player* player);
  Vec2 wind(double weight, Vec2 vel);
  bool ball_kickable(const Player& p) const;
  /// The player's motion noise rate: player_rand, times prand_factor_l/r with team_actuator_noise.
  double player_rand(const Player& p) const;
  /// The player's kick noise rate: the type's kick_rand, times kick_rand_factor_l/r with team_actuator_noise.
  double kick_rand(const Player& p) const;
  /// True in the modes in which a kick has no effect (spec §4.5).
  bool kick_forbidden() const;

  void do_dash(Player& p, const Command& c);
  void do_turn(Player& p, const Command& c);
  void do_turn_neck(Player& p, const Command& c);
  void do_kick(Player& p, const Command& c);
  void do_tackle(Player& p, const Command& c);
  void do_catch(Player& p, const Command& c);
  void do_move(Player& p, const Command& c);
  void do_change_view(Player& p, const Command& c);
  void do_say(Player& p, const Command& c);
  void do_pointto(Player& p, const Command& c);
  void do_attentionto(Player& p, const Command& c);
  void do_change_focus(Player& p, const Command& c);
  void do_ear(Player& p, const Command& c);
  /// The side a team token of attentionto / ear names for player p: our, opp, l, left, r,
  /// right or a team name; Neutral when it names none.
  Side side_of_token(const Player& p, const std::string& team) const;

  std::shared_ptr<const Model> model_;
  World world_;
  Rng rng_;
  std::unique_ptr<Referee> referee_;
  std::vector<RefereeMessage> pending_announcements_;
  std::vector<Said> said_;
  std::array<Vec2, kNumPlayers> say_positions_{};
  std::optional<bool> forced_tackle_;
  bool reset_pending_ = false;
  std::array<bool, 2> types_fixed_{false, false};
  std::vector<int> movable_;  ///< shuffle buffer of one step (not state): -1 = ball, else player slot
};

}  // namespace sim
