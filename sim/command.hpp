// Player commands as plain structs (spec §4), plus the rcss text form of each.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/playmode.hpp"
#include "sim/world.hpp"

namespace sim {

enum class CommandType : std::uint8_t {
  Dash, Turn, TurnNeck, Kick, Tackle, Catch, Move, ChangeView, Say, PointTo, PointToOff,
  AttentionTo, AttentionToOff, ChangeFocus, SynchSee, GaussianSee, Ear,
};

/// One dash leg argument of the v19 bipedal form.
struct DashArg {
  bool given = false;
  double power = 0.0;
  double dir = 0.0;  ///< degrees
};

/// One player command. Which fields matter depends on `type`:
/// Dash: left/right (classic forms set both to the same power and dir, `bipedal` false);
/// Turn: a = moment; TurnNeck: a = moment; Kick: a = power, b = dir; Tackle: a = power or dir,
/// foul = intentional-foul flag; Catch: a = dir; Move: a = x, b = y; ChangeView: width, quality;
/// Say: message; PointTo: a = dist, b = dir; AttentionTo: message = our|opp|l|r|left|right|TEAMNAME, unum; ChangeFocus: a = dist moment, b = dir moment;
/// Ear: ear_on, message = the side token (empty: both sides), ear_complete / ear_partial = which kinds it sets.
struct Command {
  CommandType type = CommandType::Turn;
  double a = 0.0;
  double b = 0.0;
  DashArg left, right;
  bool bipedal = false;
  bool foul = false;
  ViewWidth width = ViewWidth::Normal;
  std::optional<bool> high_quality;  ///< change_view's quality when given
  int unum = 0;
  std::string message;               ///< say text, or attentionto / ear team token
  bool ear_on = true;                ///< ear: on or off
  bool ear_complete = true;          ///< ear: sets the complete messages (no kind given: both)
  bool ear_partial = true;           ///< ear: sets the partial messages

  static Command dash(double power, double dir = 0.0) {
    Command c; c.type = CommandType::Dash; c.left = {true, power, dir}; c.right = c.left; return c;
  }
  static Command dash_legs(DashArg l, DashArg r) {
    Command c; c.type = CommandType::Dash; c.left = l; c.right = r; c.bipedal = true; return c;
  }
  static Command turn(double moment) { Command c; c.type = CommandType::Turn; c.a = moment; return c; }
  static Command turn_neck(double moment) { Command c; c.type = CommandType::TurnNeck; c.a = moment; return c; }
  static Command kick(double power, double dir) {
    Command c; c.type = CommandType::Kick; c.a = power; c.b = dir; return c;
  }
  static Command tackle(double power_or_dir, bool foul = false) {
    Command c; c.type = CommandType::Tackle; c.a = power_or_dir; c.foul = foul; return c;
  }
  static Command catch_ball(double dir) { Command c; c.type = CommandType::Catch; c.a = dir; return c; }
  static Command move(double x, double y) { Command c; c.type = CommandType::Move; c.a = x; c.b = y; return c; }
  static Command change_view(ViewWidth w, std::optional<bool> high = std::nullopt) {
    Command c; c.type = CommandType::ChangeView; c.width = w; c.high_quality = high; return c;
  }
  static Command say(std::string msg) { Command c; c.type = CommandType::Say; c.message = std::move(msg); return c; }
  static Command pointto(double dist, double dir) {
    Command c; c.type = CommandType::PointTo; c.a = dist; c.b = dir; return c;
  }
  /// (ear (on|off [TEAM] [partial|complete])): `team` empty for both sides; kinds both when neither is given.
  static Command ear(bool on, std::string team = {}, bool complete = true, bool partial = true) {
    Command c; c.type = CommandType::Ear; c.ear_on = on; c.message = std::move(team);
    c.ear_complete = complete; c.ear_partial = partial; return c;
  }
  static Command change_focus(double dist, double dir) {
    Command c; c.type = CommandType::ChangeFocus; c.a = dist; c.b = dir; return c;
  }
};

/// The commands one player sends in one cycle, executed left to right.
using Commands = std::vector<Command>;

/// Parses rcss text commands, e.g. "(dash 100 0)(turn_neck 30)". Returns false and sets
/// `error` on the first malformed command (commands before it are kept, as rcss does).
bool parse_commands(std::string_view text, Commands& out, std::string* error = nullptr);

/// Writes a command in rcss text form, e.g. "(kick 100 -30)".
std::string format_command(const Command& c);

}  // namespace sim
