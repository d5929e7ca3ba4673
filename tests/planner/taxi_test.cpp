// Taxi exactly as spec maxq-op.md §4 and its task graph (§3, §4.10).
#include "planner/domains/taxi.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

namespace {

using planner::Action;
using planner::TaskRef;
using planner::Weighted;
using namespace planner::taxi;

static_assert(planner::EnumerableDomain<Taxi>);
static_assert(planner::HierarchicalDomain<Taxi>);
static_assert(planner::HasAbstractKeyBound<Taxi>);

// A source that returns chosen uniforms (u → the 64-bit word whose top 53 bits give u).
struct FixedUniforms final : planner::RandomSource {
  std::vector<double> values;
  std::size_t next_index = 0;
  std::uint64_t next() override {
    const double u = values.at(next_index++);
    return static_cast<std::uint64_t>(u * 0x1.0p53) << 11;
  }
};

// Dietterich's map drawn from blocked(): '|' where an East move out of the cell on the left
// or a West move out of the cell on the right is blocked.
std::string draw_walls(const Taxi& t) {
  std::string out;
  for (int y = 4; y >= 0; --y) {
    out += "|";
    for (int x = 0; x < 5; ++x) {
      out += "c";
      if (x < 4) {
        const bool e = t.blocked(x + 5 * y, kEast), w = t.blocked(x + 1 + 5 * y, kWest);
        out += e && w ? "|" : (e ? ">" : (w ? "<" : ":"));
      }
    }
    out += "|\n";
  }
  return out;
}

TEST(Taxi, StatePackingRoundTrips) {
  std::set<int> codes;
  for (int x = 0; x < 5; ++x)
    for (int y = 0; y < 5; ++y)
      for (int p = 0; p <= 4; ++p)
        for (int d = 0; d < 4; ++d) {
          const TaxiState s = Taxi::make_state(x, y, p, d);
          EXPECT_EQ(Taxi::x(s), x);
          EXPECT_EQ(Taxi::y(s), y);
          EXPECT_EQ(Taxi::passenger(s), p);
          EXPECT_EQ(Taxi::destination(s), d);
          codes.insert(s.code);
        }
  EXPECT_EQ(codes.size(), 500u);
  EXPECT_EQ(*codes.rbegin(), 499);
  const Taxi t;
  EXPECT_EQ(t.num_states(), 500);
  for (int i = 0; i < 500; ++i) EXPECT_EQ(t.state_index(t.state_at(i)), i);
  EXPECT_EQ(Taxi::state_name(Taxi::make_state(1, 3, 4, 3)), "(1,3,taxi,G)");
  EXPECT_EQ(Taxi::state_name(Taxi::make_state(0, 0, 1, 2)), "(0,0,R,B)");
}

TEST(Taxi, LandmarksInIndexOrder) {
  EXPECT_EQ(Taxi::kLandmarkCell[0], 0);   // Y (0,0)
  EXPECT_EQ(Taxi::kLandmarkCell[1], 20);  // R (0,4)
  EXPECT_EQ(Taxi::kLandmarkCell[2], 3);   // B (3,0)
  EXPECT_EQ(Taxi::kLandmarkCell[3], 24);  // G (4,4)
}

TEST(Taxi, StandardWallsAreDietterichsMap) {
  const Taxi t;
  EXPECT_EQ(draw_walls(t),
            "|c:c|c:c:c|\n"
            "|c:c|c:c:c|\n"
            "|c:c:c:c:c|\n"
            "|c|c:c|c:c|\n"
            "|c|c:c|c:c|\n");
  // Borders block outward moves.
  for (int i = 0; i < 5; ++i) {
    EXPECT_TRUE(t.blocked(i + 20, kNorth));
    EXPECT_TRUE(t.blocked(i, kSouth));
    EXPECT_TRUE(t.blocked(4 + 5 * i, kEast));
    EXPECT_TRUE(t.blocked(5 * i, kWest));
  }
  EXPECT_EQ(t.move_target(12, kNorth), 17);
  EXPECT_EQ(t.move_target(12, kSouth), 7);
  EXPECT_EQ(t.move_target(12, kEast), 13);
  EXPECT_EQ(t.move_target(12, kWest), 11);
}

TEST(Taxi, Reference2015WallsAreOneWay) {
  const Taxi t(TaxiOptions::reference2015());
  // x = 2 in rows 0, 1 blocks East and West; x = 3 there moves West into x = 2; x = 1
  // still moves East into x = 2.
  EXPECT_EQ(draw_walls(t),
            "|c:c|c:c:c|\n"
            "|c:c|c:c:c|\n"
            "|c:c:c:c:c|\n"
            "|c|c<c>c:c|\n"
            "|c|c<c>c:c|\n");
  EXPECT_EQ(t.move_target(2, kWest), 2);
  EXPECT_EQ(t.move_target(3, kWest), 2);
  EXPECT_EQ(t.move_target(1, kEast), 2);
  EXPECT_EQ(t.move_target(2, kEast), 2);
  EXPECT_EQ(t.max_steps(), 1024);
  EXPECT_EQ(Taxi().max_steps(), 128);
}

TEST(Taxi, MovesSlipSidewaysNeverBackAndAreNotMerged) {
  const Taxi t;
  std::vector<planner::Outcome<TaxiState>> out;
  const TaxiState centre = Taxi::make_state(2, 2, 0, 1);
  t.successors(centre, kNorth, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(Taxi::cell(out[0].next), 17);  // north 0.8
  EXPECT_EQ(Taxi::cell(out[1].next), 13);  // east 0.1
  EXPECT_EQ(Taxi::cell(out[2].next), 11);  // west 0.1
  EXPECT_EQ(out[0].probability, 0.8);
  EXPECT_EQ(out[1].probability, 0.1);
  EXPECT_EQ(out[2].probability, 0.1);
  for (const auto& o : out) EXPECT_EQ(o.reward, -1.0);
  out.clear();
  t.successors(centre, kWest, out);
  EXPECT_EQ(Taxi::cell(out[0].next), 11);  // west
  EXPECT_EQ(Taxi::cell(out[1].next), 7);   // south
  EXPECT_EQ(Taxi::cell(out[2].next), 17);  // north
  // From Y (0,0) going East: the wall keeps the taxi, the South slip hits the border,
  // the North slip moves; two outcomes in the same cell stay separate.
  out.clear();
  t.successors(Taxi::make_state(0, 0, 0, 1), kEast, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(Taxi::cell(out[0].next), 0);
  EXPECT_EQ(Taxi::cell(out[1].next), 0);
  EXPECT_EQ(Taxi::cell(out[2].next), 5);
}

TEST(Taxi, SamplingWalksTheCumulativeWeights) {
  const Taxi t;
  FixedUniforms u;
  u.values = {0.0, 0.7999, 0.8, 0.8999, 0.9, 0.9999};
  const TaxiState centre = Taxi::make_state(2, 2, 0, 1);
  const int expected[] = {17, 17, 13, 13, 11, 11};
  for (int k = 0; k < 6; ++k) {
    const auto o = t.sample(centre, kNorth, u);
    EXPECT_EQ(Taxi::cell(o.next), expected[k]) << k;
    EXPECT_EQ(o.reward, -1.0);
  }
  // Pickup and Putdown draw nothing.
  const auto o = t.sample(Taxi::make_state(0, 0, 0, 1), kPickup, u);
  EXPECT_EQ(u.next_index, 6u);
  EXPECT_EQ(Taxi::passenger(o.next), 4);
}

TEST(Taxi, PickupPutdownRewardsAndEffects) {
  const Taxi t;
  std::vector<planner::Outcome<TaxiState>> out;
  const TaxiState at_r = Taxi::make_state(0, 4, 1, 3);  // passenger waiting at R, taxi on R
  EXPECT_EQ(t.reward(at_r, kPickup), -1.0);
  t.successors(at_r, kPickup, out);
  EXPECT_EQ(out.at(0).next, Taxi::make_state(0, 4, 4, 3));
  EXPECT_EQ(t.reward(Taxi::make_state(0, 3, 1, 3), kPickup), -10.0);  // not on R
  EXPECT_EQ(t.reward(Taxi::make_state(0, 4, 4, 3), kPickup), -10.0);  // already in taxi
  EXPECT_EQ(t.reward(Taxi::make_state(4, 4, 4, 3), kPutdown), 20.0);  // on G, destination G
  out.clear();
  t.successors(Taxi::make_state(4, 4, 4, 3), kPutdown, out);
  EXPECT_EQ(out.at(0).next, Taxi::make_state(4, 4, 3, 3));
  EXPECT_TRUE(t.is_terminal(out.at(0).next));
  out.clear();
  t.successors(Taxi::make_state(0, 0, 4, 3), kPutdown, out);  // wrong landmark: stays in taxi
  EXPECT_EQ(out.at(0).next, Taxi::make_state(0, 0, 4, 3));
  EXPECT_EQ(out.at(0).reward, -10.0);
  EXPECT_EQ(t.reward(Taxi::make_state(4, 4, 0, 3), kPutdown), -10.0);  // passenger not in taxi
  for (Action a = 0; a < 4; ++a) EXPECT_EQ(t.reward(at_r, a), -1.0);
  EXPECT_FALSE(t.is_terminal(Taxi::make_state(4, 4, 4, 3)));
}

TEST(Taxi, StartStatesAreTheThreeHundredAndSampledUniformly) {
  const Taxi t;
  const auto starts = t.start_states();
  ASSERT_EQ(starts.size(), 300u);
  std::map<int, int> count;
  for (const auto& s : starts) {
    EXPECT_LT(Taxi::passenger(s), 4);
    EXPECT_NE(Taxi::passenger(s), Taxi::destination(s));
    count[s.code] = 0;
  }
  planner::SplitMix64Source rng(7);
  for (int i = 0; i < 30000; ++i) {
    const TaxiState s = t.sample_start(rng);
    ASSERT_TRUE(count.count(s.code)) << Taxi::state_name(s);
    ++count[s.code];
  }
  // 100 expected per state, sd 10: a 6-sd band.
  for (const auto& [code, n] : count) {
    EXPECT_GT(n, 40) << code;
    EXPECT_LT(n, 160) << code;
  }
}

TEST(Taxi, TasksInTheReferenceEnumOrder) {
  const Taxi t;
  const char* names[] = {"Root", "Get", "Put", "NavR", "NavY", "NavB", "NavG",
                         "Pickup", "Putdown", "North", "South", "East", "West"};
  ASSERT_EQ(t.num_tasks(), 13);
  for (int i = 0; i < 13; ++i) {
    EXPECT_EQ(Taxi::task_name(Taxi::task_at(i)), names[i]);
    EXPECT_EQ(t.task_index(Taxi::task_at(i)), i);
  }
  EXPECT_EQ(t.root(), Taxi::root_task());
  EXPECT_TRUE(t.is_primitive(Taxi::primitive_task(kWest)));
  EXPECT_FALSE(t.is_primitive(Taxi::nav_task(0)));
  for (Action a = 0; a < 6; ++a) EXPECT_EQ(t.primitive_action(Taxi::primitive_task(a)), a);
}

std::vector<std::string> child_names(const Taxi& t, TaskRef task) {
  std::vector<TaskRef> kids;
  t.children(task, Taxi::make_state(2, 2, 0, 1), kids);
  std::vector<std::string> out;
  for (const auto& k : kids) out.push_back(Taxi::task_name(k));
  return out;
}

TEST(Taxi, ChildrenInEnumOrder) {
  const Taxi t;
  using V = std::vector<std::string>;
  EXPECT_EQ(child_names(t, Taxi::root_task()), (V{"Get", "Put"}));
  EXPECT_EQ(child_names(t, Taxi::get_task()), (V{"NavR", "NavY", "NavB", "NavG", "Pickup"}));
  EXPECT_EQ(child_names(t, Taxi::put_task()), (V{"NavR", "NavY", "NavB", "NavG", "Putdown"}));
  for (int l = 0; l < 4; ++l) EXPECT_EQ(child_names(t, Taxi::nav_task(l)), (V{"North", "South", "East", "West"}));
  EXPECT_TRUE(child_names(t, Taxi::primitive_task(kNorth)).empty());
}

TEST(Taxi, Predicates) {
  const Taxi t;
  const TaxiState waiting = Taxi::make_state(1, 1, 2, 0);   // passenger at B, to Y
  const TaxiState riding = Taxi::make_state(0, 4, 4, 0);    // in taxi on R, to Y
  const TaxiState delivered = Taxi::make_state(0, 0, 0, 0);
  EXPECT_TRUE(t.is_active(Taxi::root_task(), waiting));
  EXPECT_FALSE(t.is_task_terminal(Taxi::root_task(), riding));
  EXPECT_TRUE(t.is_task_terminal(Taxi::root_task(), delivered));
  EXPECT_TRUE(t.is_active(Taxi::get_task(), waiting));
  EXPECT_FALSE(t.is_active(Taxi::get_task(), riding));
  EXPECT_TRUE(t.is_task_terminal(Taxi::get_task(), riding));
  EXPECT_FALSE(t.is_task_terminal(Taxi::get_task(), waiting));
  // Put while the passenger waits: neither active nor terminal (inapplicable, −∞).
  EXPECT_FALSE(t.is_active(Taxi::put_task(), waiting));
  EXPECT_FALSE(t.is_task_terminal(Taxi::put_task(), waiting));
  EXPECT_TRUE(t.is_active(Taxi::put_task(), riding));
  EXPECT_TRUE(t.is_task_terminal(Taxi::put_task(), delivered));
  EXPECT_TRUE(t.is_task_terminal(Taxi::nav_task(1), riding));  // on R
  EXPECT_FALSE(t.is_task_terminal(Taxi::nav_task(0), riding));
  EXPECT_TRUE(t.is_active(Taxi::nav_task(0), riding));
  EXPECT_TRUE(t.is_active(Taxi::primitive_task(kPickup), riding));
  EXPECT_TRUE(t.is_task_terminal(Taxi::primitive_task(kPickup), riding));
}

std::vector<Weighted<TaxiState>> completion(const Taxi& t, TaskRef parent, TaxiState s, TaskRef child) {
  std::vector<Weighted<TaxiState>> out;
  t.completion(parent, s, child, planner::CompletionRequest{}, out);
  return out;
}

TEST(Taxi, CompletionModelsEnumerated) {
  const Taxi t;
  const TaxiState waiting = Taxi::make_state(2, 2, 1, 3);  // passenger at R, to G
  auto get = completion(t, Taxi::root_task(), waiting, Taxi::get_task());
  ASSERT_EQ(get.size(), 1u);
  EXPECT_EQ(get[0].state, Taxi::make_state(0, 4, 4, 3));
  EXPECT_EQ(get[0].weight, 1.0);
  const TaxiState riding = Taxi::make_state(2, 2, 4, 3);
  auto put = completion(t, Taxi::root_task(), riding, Taxi::put_task());
  ASSERT_EQ(put.size(), 1u);
  EXPECT_EQ(put[0].state, Taxi::make_state(4, 4, 3, 3));
  for (TaskRef parent : {Taxi::get_task(), Taxi::put_task()})
    for (int l = 0; l < 4; ++l) {
      const auto nav = completion(t, parent, waiting, Taxi::nav_task(l));
      ASSERT_EQ(nav.size(), 1u);
      EXPECT_EQ(Taxi::cell(nav[0].state), Taxi::kLandmarkCell[l]);
      EXPECT_EQ(Taxi::passenger(nav[0].state), 1);
      EXPECT_EQ(Taxi::destination(nav[0].state), 3);
    }
  EXPECT_EQ(completion(t, Taxi::get_task(), waiting, Taxi::primitive_task(kPickup)).at(0).state, waiting);
  const TaxiState on_r = Taxi::make_state(0, 4, 1, 3);
  EXPECT_EQ(completion(t, Taxi::get_task(), on_r, Taxi::primitive_task(kPickup)).at(0).state,
            Taxi::make_state(0, 4, 4, 3));
  const TaxiState on_g = Taxi::make_state(4, 4, 4, 3);
  EXPECT_EQ(completion(t, Taxi::put_task(), on_g, Taxi::primitive_task(kPutdown)).at(0).state,
            Taxi::make_state(4, 4, 3, 3));
  EXPECT_EQ(completion(t, Taxi::put_task(), riding, Taxi::primitive_task(kPutdown)).at(0).state, riding);
  // Nav → a move: the exact three outcomes, as successors() gives them.
  const auto move = completion(t, Taxi::nav_task(0), waiting, Taxi::primitive_task(kEast));
  ASSERT_EQ(move.size(), 3u);
  EXPECT_EQ(Taxi::cell(move[0].state), 13);
  EXPECT_EQ(Taxi::cell(move[1].state), 7);
  EXPECT_EQ(Taxi::cell(move[2].state), 17);
  EXPECT_EQ(move[0].weight, 0.8);
  EXPECT_EQ(move[1].weight + move[2].weight, 0.2);
  EXPECT_THROW(completion(t, Taxi::root_task(), waiting, Taxi::primitive_task(kNorth)), std::logic_error);
}

TEST(Taxi, HeuristicsDepthsAndKeys) {
  const Taxi t;
  const TaxiState waiting = Taxi::make_state(2, 2, 1, 3);  // taxi (2,2), passenger R (0,4), to G (4,4)
  const TaxiState riding = Taxi::make_state(2, 2, 4, 3);
  EXPECT_EQ(t.heuristic(Taxi::root_task(), waiting), -4 - 1 - 4 - 1 + 20);
  EXPECT_EQ(t.heuristic(Taxi::root_task(), riding), -4 - 1 + 20);
  EXPECT_EQ(t.heuristic(Taxi::get_task(), waiting), -4 - 1);
  EXPECT_EQ(t.heuristic(Taxi::put_task(), riding), -4 - 1 + 20);
  EXPECT_EQ(t.heuristic(Taxi::nav_task(2), waiting), -3);  // to B (3,0)
  EXPECT_EQ(t.max_depth(Taxi::root_task()), 2);
  EXPECT_EQ(t.max_depth(Taxi::get_task()), 2);
  EXPECT_EQ(t.max_depth(Taxi::put_task()), 2);
  for (int l = 0; l < 4; ++l) EXPECT_EQ(t.max_depth(Taxi::nav_task(l)), 15);
  // Abstraction: Get ignores the destination, Put the passenger, Nav both.
  const TaxiState a = Taxi::make_state(3, 1, 2, 0), b = Taxi::make_state(3, 1, 2, 3), c = Taxi::make_state(3, 1, 4, 0);
  EXPECT_EQ(t.abstract_key(Taxi::get_task(), a), t.abstract_key(Taxi::get_task(), b));
  EXPECT_NE(t.abstract_key(Taxi::get_task(), a), t.abstract_key(Taxi::get_task(), c));
  EXPECT_EQ(t.abstract_key(Taxi::put_task(), a), t.abstract_key(Taxi::put_task(), c));
  EXPECT_NE(t.abstract_key(Taxi::put_task(), a), t.abstract_key(Taxi::put_task(), b));
  EXPECT_EQ(t.abstract_key(Taxi::nav_task(1), a), t.abstract_key(Taxi::nav_task(1), c));
  EXPECT_NE(t.abstract_key(Taxi::root_task(), a), t.abstract_key(Taxi::root_task(), b));
  // Keys are dense below their bounds, and distinct for distinct abstract states.
  for (int ti = 0; ti < 7; ++ti) {
    const TaskRef task = Taxi::task_at(ti);
    std::set<std::uint64_t> keys;
    for (int i = 0; i < 500; ++i) {
      const auto k = t.abstract_key(task, t.state_at(i));
      EXPECT_LT(k, t.abstract_key_bound(task));
      keys.insert(k);
    }
    const std::size_t expected = ti == 0 ? 500 : ti == 1 ? 125 : ti == 2 ? 100 : 25;
    EXPECT_EQ(keys.size(), expected) << Taxi::task_name(task);
  }
}

TEST(Taxi, BadOptionsAreRefused) {
  TaxiOptions o;
  o.max_steps = 0;
  EXPECT_THROW(Taxi{o}, std::invalid_argument);
}

}  // namespace
