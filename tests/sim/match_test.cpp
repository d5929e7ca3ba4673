// sim::Match: one copyable, hashable, savable match state, and one cycle in one function.
#include "sim/match.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/text/percept_text.hpp"
#include "sim/text/see_text.hpp"
#include "sim/state_file.hpp"
#include "sim/state_hash.hpp"

namespace {

using sim::Command;
using sim::Match;
using sim::Vec2;

// A chasing driver that reads the true world (a test stand-in for agents): the player
// nearest the ball runs to it and kicks it at the opponent goal, the others drift, and
// every kind of command that leaves state behind is sent now and then.
struct Chasers final : sim::CycleDriver {
  sim::Rng rng{7, 99};
  void decide(const Match& m, int slot, sim::Commands& out) override {
    const sim::World& w = m.world();
    const sim::Player& p = w.at(slot);
    if (!p.enabled) return;
    const Vec2 to_ball = w.ball.pos - p.pos;
    // Only the player of each team nearest the ball plays it; the others hold their ground.
    bool nearest = true;
    for (const sim::Player& q : w.players)
      if (q.enabled && q.side == p.side && &q != &p && (w.ball.pos - q.pos).r() < to_ball.r()) nearest = false;
    const double sign = p.side == sim::Side::Left ? 1.0 : -1.0;
    const double body_deg = p.body * 180.0 / 3.14159265358979323846;
    if (w.mode == sim::PlayMode::BeforeKickOff) {
      if (rng.uniform01() < 0.2) out.push_back(Command::move(-sign * (5.0 + p.unum * 3.0), -20.0 + p.unum * 3.5));
      return;
    }
    // The right team takes its set plays but does not defend: the left one scores, and the
    // referee's goal, kick-off and restart handling is part of every scenario.
    const bool defends = p.side == sim::Side::Left || w.mode != sim::PlayMode::PlayOn;
    if (!defends || (!nearest && !(p.goalie && to_ball.r() < 2.0))) {
      if (rng.uniform01() < 0.1) out.push_back(Command::turn(rng.drand(-30.0, 30.0)));
    } else if (to_ball.r() < 1.0) {
      const Vec2 goal{sign * 52.5, rng.drand(-6.0, 6.0)};
      const Vec2 to_goal = goal - p.pos;
      out.push_back(Command::kick(rng.drand(70.0, 100.0), std::atan2(to_goal.y, to_goal.x) * 180.0 / 3.14159265358979323846 - body_deg));
    } else if (p.goalie && to_ball.r() < 2.0) {
      out.push_back(Command::catch_ball(std::atan2(to_ball.y, to_ball.x) * 180.0 / 3.14159265358979323846 - body_deg));
    } else if (to_ball.r() < 2.0 && rng.uniform01() < 0.1) {
      // Each draw named in turn: a call's arguments are evaluated in no fixed order (gcc takes
      // the last first, clang the first), and the scenario must be the same from both.
      const bool foul = rng.uniform01() < 0.3;
      out.push_back(Command::tackle(rng.drand(-90.0, 90.0), foul));
    } else {
      double a = std::atan2(to_ball.y, to_ball.x) * 180.0 / 3.14159265358979323846 - body_deg;
      while (a > 180.0) a -= 360.0;
      while (a < -180.0) a += 360.0;
      if (std::fabs(a) > 15.0) out.push_back(Command::turn(a));
      else {
        const double dir = rng.uniform01() < 0.2 ? rng.drand(-90.0, 90.0) : 0.0;  // drawn first, as gcc did
        out.push_back(Command::dash(rng.drand(30.0, 100.0), dir));
      }
    }
    const double u = rng.uniform01();
    if (u < 0.05) out.push_back(Command::say("ball " + std::to_string(slot)));
    else if (u < 0.10) out.push_back(Command::turn_neck(rng.drand(-90.0, 90.0)));
    else if (u < 0.12) out.push_back(Command::change_view(sim::ViewWidth::Wide));
    else if (u < 0.14) out.push_back(Command::pointto(10.0, 30.0));
    else if (u < 0.16) out.push_back(Command::change_focus(1.0, 5.0));
  }
};

std::shared_ptr<const sim::Model> noisy_model() {
  sim::Params p;
  p.server.half_time = 30;  // 300-cycle halves
  const std::uint32_t seed = 5;
  return std::make_shared<const sim::Model>(sim::Model{p, sim::generate_player_types(p, seed), {}});
}

Match new_match() {
  Match m(noisy_model(), 5);
  for (sim::Side side : {sim::Side::Left, sim::Side::Right}) {
    m.sim().set_team_name(side, side == sim::Side::Left ? "L" : "R");
    for (int unum = 1; unum <= sim::kTeamSize; ++unum) m.sim().connect(side, unum, unum == 1);
  }
  return m;
}

// What every player would receive from the state as it is now, as text (the state hash does
// not cover the percepts: they follow from the state when it is sensed).
std::string percepts_now(const Match& m) {
  Match copy = m;
  copy.sense();
  std::string out;
  for (int slot = 0; slot < sim::kNumPlayers; ++slot) {
    const sim::Percept& p = copy.percepts()->percept(slot);
    for (const sim::Hear& h : p.referee) out += sim::format_hear(h);
    out += sim::format_sense_body(p.sense_body);
    for (const sim::Hear& h : p.hears) out += sim::format_hear(h);
    if (p.see) out += sim::format_see(*p.see, sim::see_text_style(copy.sim(), slot));
    out += '\n';
  }
  return out;
}

void play(Match& m, Chasers& d, int cycles) {
  for (int i = 0; i < cycles && m.world().mode != sim::PlayMode::TimeOver; ++i) m.play_cycle(d);
}

TEST(Match, OneCycleIsOneStep) {
  Match m = new_match();
  Chasers d;
  EXPECT_EQ(m.percepts(), nullptr);  // before the first step nothing has arrived
  m.play_cycle(d);
  EXPECT_EQ(m.steps(), 1);
  EXPECT_FALSE(m.sensed());          // the step's percepts are built when the next cycle starts
  m.play_cycle(d);
  EXPECT_EQ(m.steps(), 2);
  // auto mode: kick-off after kick_off_wait steps in before_kick_off
  play(m, d, m.sim().sp().kick_off_wait + 2);
  EXPECT_NE(m.world().mode, sim::PlayMode::BeforeKickOff);
}

TEST(Match, CopyPlaysOnExactlyAlike) {
  Match a = new_match();
  Chasers da;
  play(a, da, 250);
  ASSERT_GT(a.world().time, 100);
  Match b = a;  // branch: the copy has its own state, referees included
  Chasers db = da;
  EXPECT_EQ(sim::state_hash(a), sim::state_hash(b));
  int goals = 0;
  for (int i = 0; i < 400 && a.world().mode != sim::PlayMode::TimeOver; ++i) {
    a.play_cycle(da);
    b.play_cycle(db);
    ASSERT_EQ(sim::state_hash(a), sim::state_hash(b)) << "cycle " << i;
    goals = a.world().score[0] + a.world().score[1];
  }
  EXPECT_GT(goals, 0) << "the scenario should reach the referee's goal handling";
  // The copy is independent: stepping only one of them makes them differ.
  a.play_cycle(da);
  EXPECT_NE(sim::state_hash(a), sim::state_hash(b));
}

TEST(Match, AssignmentRestoresAState) {
  // A planner's use: play on from a state, then go back to it by assignment.
  Match a = new_match();
  Chasers da;
  play(a, da, 260);
  const Match saved = a;
  const Chasers saved_driver = da;
  play(a, da, 80);
  const std::uint64_t after = sim::state_hash(a);
  a = saved;  // referees included: their state, judging `a`
  EXPECT_EQ(sim::state_hash(a), sim::state_hash(saved));
  Chasers again = saved_driver;
  play(a, again, 80);
  EXPECT_EQ(sim::state_hash(a), after);
}

TEST(Match, SenseDoesNotChangeWhatFollows) {
  // Sensing inside after_step (as conformance replays do) or at the start of the next cycle
  // builds the same percepts from the same state.
  Match a = new_match();
  Chasers d;
  play(a, d, 120);
  Match b = a;
  b.sense();
  Chasers d2 = d;
  a.play_cycle(d);
  b.play_cycle(d2);
  EXPECT_EQ(sim::state_hash(a), sim::state_hash(b));
}

// Changes the k-th leaf of the walk (counting from 0) and counts the leaves.
struct Perturb {
  static constexpr bool mutates = true;
  static constexpr bool names = false;
  long target = -1;
  long seen = 0;
  void enter(std::string_view) {}
  void leave() {}
  template <class T>
  void leaf(std::string_view, T& x) {
    if (seen++ != target) return;
    if constexpr (std::is_same_v<T, bool>) x = !x;
    else if constexpr (std::is_same_v<T, std::string>) x += "!";
    else if constexpr (std::is_same_v<T, sim::Side>) x = x == sim::Side::Left ? sim::Side::Right : sim::Side::Left;
    else if constexpr (std::is_enum_v<T>) x = static_cast<T>(static_cast<int>(x) == 0 ? 1 : 0);
    else if constexpr (std::is_floating_point_v<T>) x = x + 1.0;
    else x = x + 1;
  }
};

TEST(StateHash, EveryMemberChangesTheHash) {
  Match m = new_match();
  Chasers d;
  play(m, d, 200);
  const std::uint64_t h = sim::state_hash(m);
  Perturb count;
  visit(count, "state", m);
  ASSERT_GT(count.seen, 1500);  // 22 players × ~50 members, the referees, the streams: ~1,900
  for (long k = 0; k < count.seen; ++k) {
    Match changed = m;
    Perturb p;
    p.target = k;
    visit(p, "state", changed);
    ASSERT_NE(sim::state_hash(changed), h) << "leaf " << k;
  }
}

TEST(StateFile, RoundTripIsExactAndPlaysOnAlike) {
  Match a = new_match();
  Chasers da;
  play(a, da, 330);  // into the second half, after goals and set plays
  const std::string text = sim::format_match_state(a, 5);
  sim::SavedMatch loaded = sim::parse_match_state(text, "mem");
  EXPECT_EQ(loaded.seed, 5u);
  EXPECT_EQ(sim::format_match_state(loaded.match, 5), text);
  EXPECT_EQ(sim::state_hash(loaded.match), sim::state_hash(a));
  Chasers db = da;
  int says = 0;
  for (int i = 0; i < 300 && a.world().mode != sim::PlayMode::TimeOver; ++i) {
    a.play_cycle(da);
    loaded.match.play_cycle(db);
    ASSERT_EQ(sim::state_hash(a), sim::state_hash(loaded.match)) << "cycle " << i;
    if (i % 10 == 0) {
      // A state saved now reads back into the same state, percepts to come included.
      const sim::SavedMatch again = sim::parse_match_state(sim::format_match_state(a, 5), "mem");
      ASSERT_EQ(percepts_now(again.match), percepts_now(a)) << "cycle " << i;
      says += static_cast<int>(a.sim().said().size());
    }
  }
  EXPECT_GT(says, 0);
}

TEST(StateFile, RefusesASensedState) {
  Match a = new_match();
  Chasers d;
  play(a, d, 3);
  a.sense();
  EXPECT_THROW(sim::format_match_state(a, 1), std::logic_error);
}

std::string error_of(const std::string& text) {
  try {
    sim::parse_match_state(text, "s.state");
  } catch (const sim::StateFileError& e) {
    return e.what();
  }
  return "";
}

TEST(StateFile, BadFilesNameLineAndKey) {
  Match a = new_match();
  Chasers d;
  play(a, d, 60);
  const std::string text = sim::format_match_state(a, 5);
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(text.substr(start, nl - start));
  auto joined = [&](const std::vector<std::string>& ls) {
    std::string s;
    for (const auto& l : ls) s += l + '\n';
    return s;
  };
  auto line_of = [&](const std::string& key) {
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (lines[i].rfind(key + ' ', 0) == 0) return i;
    ADD_FAILURE() << key;
    return std::size_t{0};
  };

  EXPECT_EQ(error_of("hello\n"), "s.state:1: not a pitch match state (the first line is not 'pitch-match-state 1')");

  const std::size_t bx = line_of("match.sim.world.ball.pos.x");
  auto bad = lines;
  bad[bx] = "match.sim.world.ball.pos.x fast";
  EXPECT_EQ(error_of(joined(bad)), "s.state:" + std::to_string(bx + 1) +
                                       ": match.sim.world.ball.pos.x: expected a number, found 'fast'");

  bad = lines;
  bad[bx] = "match.sim.world.ball.pos.z 1";
  EXPECT_EQ(error_of(joined(bad)), "s.state:" + std::to_string(bx + 1) +
                                       ": match.sim.world.ball.pos.x: expected this key, found 'match.sim.world.ball.pos.z'");

  const std::size_t mode = line_of("match.sim.world.mode");
  bad = lines;
  bad[mode] = "match.sim.world.mode 200";
  EXPECT_NE(error_of(joined(bad)).find(":" + std::to_string(mode + 1) + ": match.sim.world.mode: '200' is not a valid value"),
            std::string::npos);

  const std::size_t holder = line_of("match.sim.world.ball_holder");
  bad = lines;
  bad[holder] = "match.sim.world.ball_holder 22";
  EXPECT_EQ(error_of(joined(bad)), "s.state: match.sim.world.ball_holder: 22 is not -1 or a slot 0..21");

  const std::size_t touched = line_of("match.sim.referee.touch_ref.last_touched");
  bad = lines;
  bad[touched] = "match.sim.referee.touch_ref.last_touched 40";
  EXPECT_EQ(error_of(joined(bad)), "s.state: match.sim.referee.touch_ref.last_touched: 40 is not -1 or a slot 0..21");

  const std::size_t order0 = line_of("match.order.0");
  bad = lines;
  bad[order0] = "match.order.0 " + lines[line_of("match.order.1")].substr(std::string("match.order.1 ").size());
  EXPECT_NE(error_of(joined(bad)).find("match.order"), std::string::npos);

  bad.assign(lines.begin(), lines.begin() + static_cast<long>(bx));
  EXPECT_EQ(error_of(joined(bad)), "s.state:" + std::to_string(bx + 1) +
                                       ": match.sim.world.ball.pos.x: missing (the file ends before it)");

  bad = lines;
  bad.push_back("extra 1");
  EXPECT_EQ(error_of(joined(bad)), "s.state:" + std::to_string(lines.size() + 1) +
                                       ": unexpected line after the end of the state: 'extra 1'");

  const std::size_t size = line_of("match.sim.said.size");
  bad = lines;
  bad[size] = "match.sim.said.size 99999999999";
  EXPECT_NE(error_of(joined(bad)).find("more than 100000 elements"), std::string::npos);
}

TEST(StateFile, WriteReplacesOnlyRegularFiles) {
  Match a = new_match();
  Chasers d;
  play(a, d, 5);
  const auto dir = std::filesystem::temp_directory_path() / "pitch_state_file_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.state").string();
  sim::write_match_state(path, a, 5);
  EXPECT_EQ(sim::state_hash(sim::read_match_state(path).match), sim::state_hash(a));
  EXPECT_THROW(sim::write_match_state(dir.string(), a, 5), sim::StateFileError);  // a directory
  EXPECT_TRUE(std::filesystem::is_directory(dir));
  EXPECT_THROW(sim::read_match_state((dir / "missing.state").string()), sim::StateFileError);
  std::filesystem::remove_all(dir);
}

}  // namespace
