// Google Benchmarks of the sensors: Perception::sense for 22 players after a step (referee
// messages, sense_body, hear, see on its schedule), with and without a say from every player,
// and hear and sense_body alone. Run: build/tools/pitch_benchmarks --benchmark_filter=Perception
#include <benchmark/benchmark.h>

#include <array>
#include <memory>
#include <string>

#include "sim/hear.hpp"
#include "sim/perceive.hpp"
#include "sim/simulator.hpp"

namespace {

using sim::Side;

// 22 players spread over the pitch in play_on, 300 cycles into a run of dashes and turns, so
// that players, the ball and the see cones are in ordinary positions.
std::unique_ptr<sim::Simulator> mid_game(std::uint64_t seed) {
  auto s = std::make_unique<sim::Simulator>(sim::Params{}, seed);
  s->set_team_name(Side::Left, "left");
  s->set_team_name(Side::Right, "right");
  for (Side side : {Side::Left, Side::Right})
    for (int unum = 1; unum <= sim::kTeamSize; ++unum) {
      s->connect(side, unum, unum == 1);
      const double x = -sim::side_sign(side) * (5.0 + 4.0 * unum);
      const double y = -30.0 + 6.0 * unum;
      s->execute(sim::slot_of(side, unum), sim::Command::move(side == Side::Left ? x : -x, y));
    }
  s->kick_off();
  for (int cycle = 0; cycle < 300; ++cycle) {
    for (int slot = 0; slot < sim::kNumPlayers; ++slot)
      s->execute(slot, (cycle + slot) % 10 == 0 ? sim::Command::turn(30.0) : sim::Command::dash(60.0));
    s->step();
  }
  return s;
}

/// Perception::sense for all 22 players of a mid-game state (no says).
void BM_PerceptionSense(benchmark::State& state) {
  auto s = mid_game(1);
  sim::Perception perception(1);
  long sees = 0;
  for (auto _ : state) {
    perception.sense(*s);
    sees += perception.percept(0).see.has_value();
    benchmark::DoNotOptimize(perception.percept(21).sense_body.stamina);
  }
  state.counters["players"] = sim::kNumPlayers;
  state.counters["see_share_l1"] = static_cast<double>(sees) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PerceptionSense);

/// The same with a say from every player in the cycle (22 messages to deliver to 22 listeners);
/// the hear capacities are refilled each iteration, as the step would.
void BM_PerceptionSenseWithSays(benchmark::State& state) {
  auto s = mid_game(1);
  for (int slot = 0; slot < sim::kNumPlayers; ++slot)
    s->execute(slot, sim::Command::say(std::string("p").append(std::to_string(slot))));
  s->step();  // the says are those of the cycle just simulated until the next command
  sim::Perception perception(1);
  std::size_t heard = 0;
  for (auto _ : state) {
    for (sim::Player& p : s->world().players) p.hear_capacity_our = p.hear_capacity_opp = 1;
    perception.sense(*s);
    heard += perception.percept(0).hears.size();
  }
  state.counters["hears_l1"] = static_cast<double>(heard) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PerceptionSenseWithSays);

/// make_hears alone: a say from every player, delivered to the 22 listeners.
void BM_Hear22(benchmark::State& state) {
  auto s = mid_game(1);
  for (int slot = 0; slot < sim::kNumPlayers; ++slot)
    s->execute(slot, sim::Command::say(std::string("p").append(std::to_string(slot))));
  s->step();
  std::array<sim::Vec2, sim::kNumPlayers> pos{};
  for (int slot = 0; slot < sim::kNumPlayers; ++slot)
    pos[static_cast<std::size_t>(slot)] = s->world().at(slot).pos;
  sim::Rng rng(1, sim::StreamId::SeeNoiseBase, 0);
  std::vector<sim::Hear> out;
  for (auto _ : state) {
    for (int slot = 0; slot < sim::kNumPlayers; ++slot) {
      sim::Player& p = s->world().at(slot);
      p.hear_capacity_our = p.hear_capacity_opp = 1;
      out.clear();
      sim::make_hears(*s, slot, pos, sim::Ear{}, rng, out);
      benchmark::DoNotOptimize(out.data());
    }
  }
}
BENCHMARK(BM_Hear22);

/// make_sense_body for the 22 players alone.
void BM_SenseBody22(benchmark::State& state) {
  auto s = mid_game(1);
  for (auto _ : state) {
    for (int slot = 0; slot < sim::kNumPlayers; ++slot) {
      sim::SenseBody b = sim::make_sense_body(*s, slot);
      benchmark::DoNotOptimize(b);
    }
  }
}
BENCHMARK(BM_SenseBody22);

}  // namespace
