// The three recorded referee traces (out_of_bounds, catch, goal_offside) replayed through
// the Simulator with its referee: per round the trainer commands, the player commands and
// one step, then the play mode, time, score, ball and player positions of the next row and
// the referee messages the players heard in it ("(hear T referee MSG)", in order).
// Noise is off in these traces, so the replay is deterministic; see README in tests/data/rcss.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "sim/command.hpp"
#include "sim/match.hpp"
#include "sim/referee/referee.hpp"
#include "sim/simulator.hpp"

namespace {

using nlohmann::json;
using sim::Side;
using sim::Vec2;

std::vector<json> read_trace(const std::string& name) {
  std::ifstream in(std::string(PITCH_TEST_DATA) + "/rcss/" + name);
  EXPECT_TRUE(in) << name;
  std::vector<json> rows;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) rows.push_back(json::parse(line));
  return rows;
}

/// Splits "(move (player Left 1) 40 0 0 0 0)" into {"move", "player", "Left", "1", "40", ...}.
std::vector<std::string> tokens(std::string text) {
  for (char& c : text)
    if (c == '(' || c == ')') c = ' ';
  std::istringstream in(text);
  std::vector<std::string> out;
  std::string t;
  while (in >> t) out.push_back(t);
  return out;
}

void apply_trainer(sim::Simulator& s, const std::string& command) {
  const auto t = tokens(command);
  ASSERT_FALSE(t.empty()) << command;
  if (t[0] == "change_mode") {
    const auto m = sim::playmode_from_name(t.at(1));
    ASSERT_TRUE(m) << command;
    s.trainer_change_mode(*m);
  } else if (t[0] == "recover") {
    s.trainer_recover();
  } else if (t[0] == "move" && t.at(1) == "ball") {
    const Vec2 pos(std::stod(t.at(2)), std::stod(t.at(3)));
    Vec2 vel;
    if (t.size() >= 7) vel = {std::stod(t[5]), std::stod(t[6])};
    s.trainer_move_ball(pos, vel);
  } else if (t[0] == "move" && t.at(1) == "player") {
    const Side side = t.at(2) == "Left" ? Side::Left : Side::Right;
    const int slot = sim::slot_of(side, std::stoi(t.at(3)));
    const Vec2 pos(std::stod(t.at(4)), std::stod(t.at(5)));
    std::optional<double> body;
    std::optional<Vec2> vel;
    if (t.size() >= 7) body = std::stod(t[6]);
    if (t.size() >= 9) vel = Vec2(std::stod(t[7]), std::stod(t[8]));
    s.trainer_move_player(slot, pos, body, vel);
  } else {
    FAIL() << "unknown trainer command " << command;
  }
}

/// The referee messages in one player's received list: "(hear T referee MSG)" -> "T MSG".
std::vector<std::string> heard_from_referee(const json& received) {
  std::vector<std::string> out;
  for (const auto& m : received) {
    const auto t = tokens(m.get<std::string>());
    if (t.size() == 4 && t[0] == "hear" && t[2] == "referee") out.push_back(t[1] + " " + t[3]);
  }
  return out;
}

struct Mismatch {
  int count = 0;
  std::string first;
  void note(int round, const std::string& what) {
    if (count++ == 0) first = "round " + std::to_string(round) + ": " + what;
  }
};

void replay(const std::string& name) {
  const auto rows = read_trace(name);
  ASSERT_GT(rows.size(), 2u);
  const json& header = rows[0];
  ASSERT_TRUE(header.at("referee_enabled").get<bool>());

  sim::Params params;
  params.server.player_rand = 0.0;
  params.server.ball_rand = 0.0;
  params.server.kick_rand = 0.0;
  params.server.wind_none = true;
  params.player.allow_mult_default_type = true;
  sim::Simulator s(params, header.at("simulator_random_seed").get<std::uint64_t>());
  s.set_team_name(Side::Left, "Left");
  s.set_team_name(Side::Right, "Right");

  struct P {
    std::string id;
    int slot;
  };
  std::vector<P> players;
  for (const auto& p : header.at("players")) {
    const Side side = p.at("side").get<std::string>() == "l" ? Side::Left : Side::Right;
    const int unum = p.at("unum").get<int>();
    s.connect(side, unum, p.at("goalie").get<bool>());
    players.push_back({p.at("id").get<std::string>(), sim::slot_of(side, unum)});
  }
  const std::string listener = players.front().id;

  std::vector<const json*> cycles;
  for (const auto& r : rows)
    if (r.value("type", "") == "cycle") cycles.push_back(&r);

  // The recorded cycles through Match::play_cycle: the trainer's commands, then the players'
  // in the header's order; the trainer kicks off; the referee's messages are read here.
  sim::MatchOptions options;
  options.auto_kick_off = false;
  options.perceive = false;
  for (const P& p : players) options.fixed_order.push_back(p.slot);
  sim::Match match(std::move(s), header.at("simulator_random_seed").get<std::uint64_t>(), options);
  struct Recorded final : sim::CycleDriver {
    const std::vector<P>& players;
    const json* cmds = nullptr;
    explicit Recorded(const std::vector<P>& p) : players(p) {}
    void before_commands(sim::Match& m) override {
      if (cmds->contains("trainer"))
        for (const auto& c : cmds->at("trainer")) apply_trainer(m.sim(), c.get<std::string>());
    }
    void decide(const sim::Match&, int slot, sim::Commands& out) override {
      for (const P& p : players) {
        if (p.slot != slot || !cmds->contains(p.id)) continue;
        for (const auto& c : cmds->at(p.id)) {
          std::string error;
          if (!sim::parse_commands(c.get<std::string>(), out, &error)) ADD_FAILURE() << error;
        }
      }
    }
  } trace_driver(players);

  Mismatch modes, positions, messages;
  for (std::size_t i = 0; i + 1 < cycles.size(); ++i) {
    const json& row = *cycles[i];
    const json& next = *cycles[i + 1];
    const int round = next.at("round").get<int>();
    trace_driver.cmds = &row.at("commands");
    match.play_cycle(trace_driver);

    std::vector<std::string> said;
    for (const auto& m : match.sim().take_announcements()) said.push_back(std::to_string(m.time) + " " + m.text);
    std::vector<std::string> recorded;
    if (next.contains("received") && next.at("received").contains(listener))
      recorded = heard_from_referee(next.at("received").at(listener));
    if (said != recorded) {
      std::string a, b;
      for (auto& x : said) a += "[" + x + "]";
      for (auto& x : recorded) b += "[" + x + "]";
      messages.note(round, "said " + a + " heard " + b);
    }

    if (next.at("playmode").is_null()) continue;
    const sim::World& w = match.world();
    const std::string mode(sim::playmode_name(w.mode));
    if (mode != next.at("playmode").get<std::string>() || w.time != next.at("time").get<int>() ||
        w.score[0] != next.at("score")[0].get<int>() || w.score[1] != next.at("score")[1].get<int>())
      modes.note(round, mode + " t" + std::to_string(w.time) + " vs " + next.at("playmode").get<std::string>() +
                            " t" + std::to_string(next.at("time").get<int>()));
    auto near = [](double a, double b) { return std::fabs(a - b) <= 1e-6; };
    const json& b = next.at("ball");
    if (!near(w.ball.pos.x, b.at("x")) || !near(w.ball.pos.y, b.at("y")) || !near(w.ball.vel.x, b.at("vx")) ||
        !near(w.ball.vel.y, b.at("vy")))
      positions.note(round, "ball");
    for (const P& p : players) {
      const json& r = next.at("players").at(p.id);
      const sim::Player& q = w.at(p.slot);
      if (!near(q.pos.x, r.at("x")) || !near(q.pos.y, r.at("y")))
        positions.note(round, p.id + " at (" + std::to_string(q.pos.x) + ", " + std::to_string(q.pos.y) + ") vs (" +
                                  std::to_string(r.at("x").get<double>()) + ", " +
                                  std::to_string(r.at("y").get<double>()) + ")");
    }
  }
  EXPECT_EQ(modes.count, 0) << name << " play mode/time/score, first " << modes.first;
  EXPECT_EQ(messages.count, 0) << name << " referee messages, first " << messages.first;
  EXPECT_EQ(positions.count, 0) << name << " positions, first " << positions.first;
}

TEST(RefereeTrace, OutOfBounds) { replay("out_of_bounds.jsonl"); }
TEST(RefereeTrace, Catch) { replay("catch.jsonl"); }
TEST(RefereeTrace, GoalOffside) { replay("goal_offside.jsonl"); }

}  // namespace
