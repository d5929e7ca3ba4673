// What one player perceives in one cycle, as plain structs (spec §8): sense_body every cycle,
// see on its view schedule, hear, and fullstate when switched on. A formatter writes each one
// as the exact rcssserver text message and a parser reads such text back (sim/text/percept_text.hpp).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/playmode.hpp"
#include "sim/world.hpp"

namespace sim {

// ----------------------------------------------------------------------------------------
// sense_body (spec §8.1)

/// (sense_body T ...) with every v19 field. Angles in degrees as the message prints them.
struct SenseBody {
  int time = 0;
  bool view_high = true;                 ///< (view_mode high|low ...)
  ViewWidth view_width = ViewWidth::Normal;
  double stamina = 0.0, effort = 0.0, capacity = 0.0;
  double speed = 0.0;                    ///< Quantize(|v|, 0.01)
  int speed_dir = 0;                     ///< Rad2IDeg, relative to the head
  int head_angle = 0;                    ///< Rad2IDeg(neck)
  Counters count;                        ///< kick dash turn say turn_neck catch move change_view change_focus ...
  // (arm (movable m) (expires e) (target dist dir) (count c))
  int arm_movable = 0, arm_expires = 0;
  double arm_target_dist = 0.0, arm_target_dir = 0.0;
  // (focus (target none|SIDE UNUM) (count c))
  Side focus_side = Side::Neutral;       ///< Neutral: none
  int focus_unum = 0;
  // (tackle (expires e) (count c))
  int tackle_expires = 0;
  // (collision none|(ball)(player)(post))
  bool collision_ball = false, collision_player = false, collision_post = false;
  // (foul (charged f) (card none|yellow|red))
  int foul_charged = 0;
  enum class Card : std::uint8_t { None, Yellow, Red } card = Card::None;
  // (focus_point FD FDIR)
  double focus_dist = 0.0, focus_dir = 0.0;
};

// ----------------------------------------------------------------------------------------
// see (spec §8.2–§8.7)

/// What kind of object a see entry names.
enum class SeenKind : std::uint8_t { Flag, Goal, Ball, Player, Line };

/// One object of a see message. Fields that the entry does not carry are flagged absent.
struct SeenObject {
  SeenKind kind = SeenKind::Flag;
  /// Flags and goals: index into the landmark table (sim/landmarks.hpp); lines: 0 l, 1 r, 2 t, 3 b.
  int id = -1;
  bool close = false;          ///< outside the view cone: (F), (G), (B), (P)
  // Players: what is known of the name.
  bool team_known = false;     ///< "TEAM" given
  Side team = Side::Neutral;   ///< valid when team_known
  int unum = 0;                ///< 0 when not given
  bool goalie = false;
  // Distances and directions.
  bool has_dist = true;        ///< false in low quality
  double dist = 0.0;
  int dir = 0;                 ///< degrees, relative to the head
  bool has_change = false;     ///< DCHG DIRCHG given
  double dist_change = 0.0;
  double dir_change = 0.0;
  bool has_body_head = false;  ///< BODY HEAD given (players with a unum)
  int body_dir = 0, head_dir = 0;
  bool pointing = false;       ///< POINTDIR given
  int point_dir = 0;
  char action = 0;             ///< 't' tackling, 'k' kicked, 0 none
};

/// (see T OBJ...): landmarks, ball, players, lines, in the server's order.
struct See {
  int time = 0;
  std::vector<SeenObject> objects;
};

// ----------------------------------------------------------------------------------------
// hear (spec §8.9)

/// One (hear ...) message.
struct Hear {
  enum class Source : std::uint8_t { Referee, Self, Teammate, Opponent, Coach, OnlineCoachLeft, OnlineCoachRight };
  int time = 0;
  Source source = Source::Referee;
  int dir = 0;                 ///< Rad2IDeg relative to the listener's body (players only)
  int unum = 0;                ///< teammates only
  bool partial = false;        ///< beyond capacity with partial hearing: no message
  std::string message;         ///< referee: the announcement, e.g. "kick_off_l"; players: the said text
};

// ----------------------------------------------------------------------------------------
// fullstate (spec §8.8)

struct FullStatePlayer {
  Side side = Side::Left;
  int unum = 0;
  bool goalie = false;
  int type = 0;
  double x = 0, y = 0, vx = 0, vy = 0, body = 0, neck = 0;  ///< global frame, degrees
  bool pointing = false;
  double arm_dist = 0, arm_dir = 0;  ///< radians, unconverted, for every entry (Q8); the own arm in degrees is FullState::arm_target_dir
  double focus_dist = 0, focus_dir = 0;
  double stamina = 0, effort = 0, recovery = 0, capacity = 0;
  char action = 0;             ///< 't', 'k', 'f' or 0
  char card = 0;               ///< 'y', 'r' or 0
};

struct FullState {
  int time = 0;
  std::string mode;            ///< play-mode string (goalie_catch_ball_l|r while held)
  bool view_high = true;
  ViewWidth view_width = ViewWidth::Normal;
  Counters count;
  int arm_movable = 0, arm_expires = 0;
  double arm_target_dist = 0.0, arm_target_dir = 0.0;
  int score_own = 0, score_opp = 0;
  double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
  std::vector<FullStatePlayer> players;
};

// ----------------------------------------------------------------------------------------

/// A substitution told to a player: (change_player_type UNUM TYPE) when the substituted player
/// is a teammate, (change_player_type UNUM) when it is an opponent (type -1). rcssserver sends
/// it at once to every enabled player of version 7 or later, so it comes before the referee's
/// message of the kick-off that made it (spec rcss-protocol §2.4).
struct PlayerTypeChange {
  int unum = 0;
  int type = -1;  ///< -1: an opponent, not told the type
  bool operator==(const PlayerTypeChange&) const = default;
};

/// Everything one player receives after one step, in the order a v19 client gets it in synch
/// mode: the referee messages (sent at once when announced, so before the sense_body), the
/// sense_body, fullstate (if on), the player and coach messages queued for this cycle, then see
/// when due.
struct Percept {
  std::vector<PlayerTypeChange> player_types;  ///< substitutions since the last step
  std::vector<Hear> referee;
  SenseBody sense_body;
  std::optional<FullState> fullstate;
  std::vector<Hear> hears;
  std::optional<See> see;
};

}  // namespace sim
