// A frame: what one picture of a match shows, taken from the world state or from a show line
// of an rcg log. The renderer draws a Frame; keeping it a plain copy means drawing never
// reaches back into a running simulation.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "sim/params.hpp"
#include "sim/player_type.hpp"
#include "sim/log/rcg_reader.hpp"
#include "sim/world.hpp"

namespace render {

/// One player as drawn.
struct FramePlayer {
  sim::Side side = sim::Side::Left;
  int unum = 1;
  bool enabled = false;
  bool goalie = false;
  sim::Vec2 pos;
  double body_deg = 0.0;  ///< global body direction, degrees

  int type = 0;                  ///< player type id
  sim::Vec2 vel;                 ///< m/cycle
  double neck_deg = 0.0;         ///< head angle relative to the body, degrees
  double view_width_deg = 90.0;  ///< the view cone's full width, degrees (as an rcg logs it)
  bool view_high = true;         ///< view quality high
  double stamina = 8000.0;
  double stamina_max = 8000.0;   ///< server::stamina_max (the same for every type)
  double effort = 1.0, recovery = 1.0;
  double size = 0.3;             ///< player_size of its type (m)
  double kickable_area = 1.085;  ///< player_size + ball_size + kickable_margin of its type (m)
  std::uint32_t state = 0;       ///< sim::StateBit mask (KICK, TACKLE, *_COLLIDE, CATCH, cards, GOALIE, ...)
  bool pointing = false;
  sim::Vec2 point_to;            ///< absolute arm target while pointing

  bool has(std::uint32_t bit) const { return (state & bit) != 0; }
  /// Global head direction (body + neck), degrees.
  double head_deg() const { return body_deg + neck_deg; }
};

/// One picture of a match.
struct Frame {
  int time = 0;
  int stoppage = 0;  ///< 0 for the first picture at `time`, 1.. for stoppage repeats
  sim::PlayMode mode = sim::PlayMode::BeforeKickOff;
  std::array<std::string, 2> team_names;
  std::array<int, 2> score{0, 0};
  bool has_penalties = false;        ///< a shoot-out has started
  std::array<int, 2> pen_score{0, 0};
  std::array<int, 2> pen_miss{0, 0};
  sim::Vec2 ball;
  sim::Vec2 ball_vel;                ///< m/cycle
  double ball_size = 0.085;          ///< server::ball_size (m)
  double goal_width = 14.02;         ///< server::goal_width (m)
  std::vector<sim::Vec2> ball_trail; ///< earlier ball positions, oldest first (BallTrail fills it)
  std::array<FramePlayer, sim::kNumPlayers> players;
};

/// Copies what a picture shows out of the world state, with the default parameters.
Frame make_frame(const sim::World& world);
/// The same with the match's parameters and player types (sizes, stamina_max, view angles).
/// A player whose type id is not in `types` uses the default type of `params`.
Frame make_frame(const sim::World& world, const sim::Params& params, const std::vector<sim::PlayerType>& types);
/// A show line of an rcg log (pitch's or rcssserver's), with the log's parameters and types
/// (sim::params_from_log, sim::player_types_from_log).
Frame make_frame(const sim::RcgFrame& frame, const sim::Params& params, const std::vector<sim::PlayerType>& types);

/// Keeps the last positions of the ball across frames for the trail. Feed it the frames in
/// play order; a picture of an earlier time or a jump of more than `max_gap` cycles (a seek
/// in a log) starts the trail over.
class BallTrail {
 public:
  /// `max_step`: the farthest the ball can travel in one cycle (rcss ball_speed_max, m).
  explicit BallTrail(std::size_t length = 10, int max_gap = 50, double max_step = 3.0);
  /// Sets frame.ball_trail to the positions recorded before it (oldest first, at most
  /// `length`), then records the frame's ball. A repeated picture of the same instant with
  /// the ball where it was adds nothing. The trail starts over when time runs backwards or
  /// jumps past `max_gap`, and when the ball jumped farther than it can travel (max_step per
  /// cycle, plus a collision's push): the referee or the trainer placed it (a kick-off after
  /// a goal, a drop ball), and a trail across the pitch would show a flight that never was.
  void apply(Frame& frame);
  void clear();
  std::size_t length() const { return length_; }

 private:
  std::size_t length_;
  int max_gap_;
  double max_step_;
  int last_time_ = -1;
  std::deque<sim::Vec2> points_;
};

}  // namespace render
