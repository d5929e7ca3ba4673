// A Simulator with the referee on and noise off, plus helpers to stage referee scenarios:
// connect players, place them and the ball as the trainer does, report kicks and touches to
// the referee directly (so the referee is tested apart from the kick physics), run steps and
// read the announcements with the time and stoppage time at which they were made.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "sim/referee/referee.hpp"
#include "sim/referee/components.hpp"
#include "sim/simulator.hpp"

namespace referee_test {

using sim::PlayMode;
using sim::Side;
using sim::Vec2;

inline sim::Params quiet_params() {
  sim::Params p;
  p.server.player_rand = 0.0;
  p.server.ball_rand = 0.0;
  p.server.kick_rand = 0.0;
  p.server.wind_none = true;
  p.player.allow_mult_default_type = true;  // keep every player type 0 unless a test wants otherwise
  return p;
}

class RefereeFixture : public ::testing::Test {
 protected:
  sim::Params params = quiet_params();
  std::unique_ptr<sim::Simulator> sim;

  /// Builds the simulator from `params` (call after adjusting them).
  void make(std::uint64_t seed = 1) {
    sim = std::make_unique<sim::Simulator>(params, seed);
    sim->set_team_name(Side::Left, "Left");
    sim->set_team_name(Side::Right, "Right");
  }
  sim::World& w() { return sim->world(); }
  sim::Referee& ref() { return *sim->referee(); }
  sim::referee::Core& core() { return sim->referee()->core(); }
  sim::Player& pl(int slot) { return w().at(slot); }

  /// Connects a player and puts it at (x, y) facing `body_deg`; returns its slot.
  int add(Side side, int unum, double x, double y, bool goalie = false, double body_deg = 0.0) {
    sim->connect(side, unum, goalie);
    const int slot = sim::slot_of(side, unum);
    sim->trainer_move_player(slot, {x, y}, body_deg, Vec2{0.0, 0.0});
    return slot;
  }
  void place(int slot, double x, double y) { sim->trainer_move_player(slot, {x, y}, std::nullopt, Vec2{0.0, 0.0}); }
  void ball(double x, double y, double vx = 0.0, double vy = 0.0) { sim->trainer_move_ball({x, y}, {vx, vy}); }
  void mode(PlayMode m) { sim->change_mode(m); }
  void step(int n = 1) {
    for (int i = 0; i < n; ++i) {
      sim->step();
      record();
    }
  }

  /// One announcement with the time it carries and the stoppage time when it was made.
  struct Heard {
    int time;
    std::string text;
  };
  std::vector<Heard> heard;
  void record() {
    for (auto& m : sim->take_announcements()) heard.push_back({m.time, m.text});
  }
  /// Announcements so far (recording pending ones first), then cleared.
  std::vector<Heard> take() {
    record();
    std::vector<Heard> out;
    out.swap(heard);
    return out;
  }
  std::vector<std::string> texts() {
    std::vector<std::string> out;
    for (auto& h : take()) out.push_back(h.text);
    return out;
  }
};

}  // namespace referee_test
