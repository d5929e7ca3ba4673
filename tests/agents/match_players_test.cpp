// agents::MatchPlayers: 22 agents as the driver of sim::Match cycles; a branched match
// (state and agents copied) plays on exactly as the original.
#include "agents/match_players.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "agents/registry.hpp"
#include "sim/log/rcg_writer.hpp"
#include "sim/state_hash.hpp"

namespace {

namespace fs = std::filesystem;

// The agents, and after each step one rcg record.
struct Logged final : agents::MatchPlayers {
  sim::RcgWriter* log = nullptr;
  using agents::MatchPlayers::MatchPlayers;
  void after_step(sim::Match& m) override { log->write_cycle(m.world(), m.sim().params()); }
};

sim::Match chaser_match(std::uint64_t seed) {
  sim::Params p;
  p.server.half_time = 30;
  p.server.nr_extra_halfs = 0;
  p.server.penalty_shoot_outs = false;
  sim::Simulator s(p, seed);
  for (sim::Side side : {sim::Side::Left, sim::Side::Right}) {
    s.set_team_name(side, "chaser");
    for (int unum = 1; unum <= sim::kTeamSize; ++unum) s.connect(side, unum, unum == 1);
  }
  return sim::Match(std::move(s), seed);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(MatchPlayers, BranchedMatchWritesTheSameLog) {
  const auto team = agents::make_team("chaser");
  sim::Match a = chaser_match(3);
  Logged pa(*team, *team, 3);
  const fs::path dir = fs::temp_directory_path() / "pitch_match_players_test";
  fs::create_directories(dir);
  // Play the first 200 cycles unlogged, then branch: match and agents copied.
  sim::RcgWriter unused((dir / "prefix.rcg").string());
  unused.write_header(a.sim().params(), a.sim().types());
  pa.log = &unused;
  for (int i = 0; i < 200; ++i) a.play_cycle(pa);
  sim::Match b = a;
  Logged pb = pa;
  sim::RcgWriter la((dir / "a.rcg").string()), lb((dir / "b.rcg").string());
  la.write_header(a.sim().params(), a.sim().types());
  lb.write_header(b.sim().params(), b.sim().types());
  pa.log = &la;
  pb.log = &lb;
  while (a.world().mode != sim::PlayMode::TimeOver) {
    a.play_cycle(pa);
    b.play_cycle(pb);
  }
  EXPECT_EQ(b.world().mode, sim::PlayMode::TimeOver);
  EXPECT_EQ(sim::state_hash(a), sim::state_hash(b));
  const std::string pa_path = la.close({}), pb_path = lb.close({});
  const std::string ta = slurp(pa_path), tb = slurp(pb_path);
  EXPECT_GT(ta.size(), 100000u);
  EXPECT_EQ(ta, tb);
  fs::remove_all(dir);
}

TEST(MatchPlayers, CopiesAreIndependentAgents) {
  // A copied squad whose original plays on keeps its own beliefs: stepping the copy's match
  // from the branch point with the copy gives the original's commands again.
  const auto team = agents::make_team("chaser");
  sim::Match a = chaser_match(4);
  agents::MatchPlayers pa(*team, *team, 4);
  for (int i = 0; i < 150; ++i) a.play_cycle(pa);
  const sim::Match branch = a;
  const agents::MatchPlayers branch_players = pa;
  for (int i = 0; i < 50; ++i) a.play_cycle(pa);
  const std::uint64_t after = sim::state_hash(a);
  sim::Match again = branch;
  agents::MatchPlayers again_players = branch_players;
  for (int i = 0; i < 50; ++i) again.play_cycle(again_players);
  EXPECT_EQ(sim::state_hash(again), after);
  EXPECT_NE(sim::state_hash(branch), after);
}

}  // namespace
