// The world state of one match: ball, 22 players, play mode, score and time (spec §2, §3).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/playmode.hpp"
#include "sim/vec2.hpp"

namespace sim {

inline constexpr int kTeamSize = 11;
inline constexpr int kNumPlayers = 22;

/// Player state bits as rcss logs them (src/types.h, spec §11.1).
enum StateBit : std::uint32_t {
  STAND = 0x1, KICK = 0x2, KICK_FAULT = 0x4, GOALIE = 0x8, CATCH = 0x10, CATCH_FAULT = 0x20,
  BALL_TO_PLAYER = 0x40, PLAYER_TO_BALL = 0x80, DISCARD = 0x100, LOST = 0x200,
  BALL_COLLIDE = 0x400, PLAYER_COLLIDE = 0x800, TACKLE = 0x1000, TACKLE_FAULT = 0x2000,
  BACK_PASS = 0x4000, FREE_KICK_FAULT = 0x8000, POST_COLLIDE = 0x10000, FOUL_CHARGED = 0x20000,
  YELLOW_CARD = 0x40000, RED_CARD = 0x80000, ILLEGAL_DEFENSE = 0x100000,
};

/// Slot index 0..10 are left unums 1..11, 11..21 right unums 1..11.
inline constexpr int slot_of(Side side, int unum) { return (side == Side::Right ? kTeamSize : 0) + unum - 1; }

/// View width (spec §4.9).
enum class ViewWidth : std::uint8_t { Narrow, Normal, Wide };

/// The ball.
struct Ball {
  Vec2 pos;    ///< position (m)
  Vec2 vel;    ///< velocity (m/cycle), stored after the cycle's decay
  Vec2 accel;  ///< acceleration accumulated since the last step
};

/// One leg's pending command for the next step (v19 leg model).
struct Leg {
  bool dash = false;   ///< a DASH command is held
  bool used = false;   ///< the leg was used this cycle (turn/move/tackle mark both)
  double power = 0.0;  ///< clamped power
  double dir = 0.0;    ///< clamped, stepped direction (degrees)
};

/// Command counters as sense_body and the rcg (c ...) element report them.
struct Counters {
  int kick = 0, dash = 0, turn = 0, catch_ = 0, move = 0, turn_neck = 0, change_view = 0,
      say = 0, tackle = 0, pointto = 0, attentionto = 0, change_focus = 0;
};

/// One player slot.
struct Player {
  Side side = Side::Left;
  int unum = 1;             ///< 1..11
  bool enabled = false;     ///< connected and on the field
  bool goalie = false;
  int type = 0;             ///< player type id
  int version = 19;         ///< client protocol version (see message layout, v18+ synch-see)

  Vec2 pos, vel, accel;
  double body = 0.0;          ///< committed body angle (rad, global)
  double neck = 0.0;          ///< committed neck angle (rad, relative to body)
  double body_pending = 0.0;  ///< angle written by turn / dash rotation, committed in the step
  double neck_pending = 0.0;  ///< angle written by turn_neck, committed in the step

  double stamina = 8000.0, effort = 1.0, recovery = 1.0, capacity = 130600.0;
  std::uint32_t state = 0;   ///< StateBit mask

  Counters count;
  int kick_cycles = 0, dash_cycles = 0, tackle_cycles = 0, foul_cycles = 0;
  bool command_done = false;   ///< a body command was accepted this cycle
  bool turn_neck_done = false;
  Leg leg_l, leg_r;

  // View and focus.
  ViewWidth view_width = ViewWidth::Normal;
  bool view_high = true;
  bool synch_see = true;
  double focus_dist = 0.0;   ///< change_focus distance (m)
  double focus_dir = 0.0;    ///< change_focus direction (rad, relative to head)
  int see_counter = 0;       ///< see schedule counter (spec §8.2)
  bool gaussian_see = false;

  // Arm (pointto).
  int arm_timer = 20;        ///< starts at point_to_duration
  Vec2 arm_target;           ///< absolute pointed point while pointing

  // attentionto.
  Side attention_side = Side::Neutral;
  int attention_unum = 0;

  // Goalie.
  int catch_ban = 0;
  int goalie_moves_since_catch = 0;

  // Fouls and cards.
  int yellow_cards = 0;
  bool red_card = false;
  int foul_count = 0;

  // Hearing capacities (spec §8.9).
  int hear_capacity_our = 1, hear_capacity_opp = 1;
  // (ear ...) settings by the speaker's side [left, right]: rcss default complete on, partial off.
  std::array<bool, 2> ear_complete{true, true};
  std::array<bool, 2> ear_partial{false, false};

  // Collision flags since the last sense_body.
  bool collided_ball = false, collided_player = false, collided_post = false;
};

/// A referee announcement (spec §7.13), heard by players and written to the logs.
struct RefereeMessage {
  int time = 0;
  std::string text;
};

/// The whole match state.
struct World {
  Ball ball;
  std::array<Player, kNumPlayers> players;
  PlayMode mode = PlayMode::BeforeKickOff;
  int time = 0;               ///< game cycle
  int stoppage = 0;           ///< steps since time last advanced
  std::array<int, 2> score{0, 0};         ///< [left, right]
  std::array<int, 2> pen_score{0, 0};     ///< shoot-out goals
  std::array<int, 2> pen_miss{0, 0};      ///< shoot-out misses
  bool pen_taken = false;                 ///< any shoot-out kick taken (rcg team line)
  std::array<std::string, 2> team_names{"", ""};
  int ball_holder = -1;       ///< slot of the goalie holding the ball, or -1
  Vec2 wind_vector;           ///< per-match wind
  double wind_rand = 0.0;

  Player& player(Side side, int unum) { return players[slot_of(side, unum)]; }
  const Player& player(Side side, int unum) const { return players[slot_of(side, unum)]; }
  /// The player in slot 0..21 (slot_of: 0..10 left unums 1..11, 11..21 right); unchecked,
  /// like players[].
  Player& at(int slot) { return players[static_cast<std::size_t>(slot)]; }
  const Player& at(int slot) const { return players[static_cast<std::size_t>(slot)]; }
};

}  // namespace sim
