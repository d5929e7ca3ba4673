// Heterogeneous player types (spec §2.3): type 0 from the server parameters, and the
// drawn types reproducing the real rcssserver's values for a given random_seed.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <map>
#include <random>
#include <regex>
#include <string>

#include "sim/player_type.hpp"

namespace {

// rcss prints doubles with the ostream default: 6 significant digits, %g style.
std::string g6(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Every field of a type as rcss names and prints it in a player_type message.
std::map<std::string, std::string> printed_fields(const sim::PlayerType& t) {
  return {
      {"id", std::to_string(t.id)},
      {"player_speed_max", g6(t.player_speed_max)},
      {"stamina_inc_max", g6(t.stamina_inc_max)},
      {"player_decay", g6(t.player_decay)},
      {"inertia_moment", g6(t.inertia_moment)},
      {"dash_power_rate", g6(t.dash_power_rate)},
      {"player_size", g6(t.player_size)},
      {"kickable_margin", g6(t.kickable_margin)},
      {"kick_rand", g6(t.kick_rand)},
      {"extra_stamina", g6(t.extra_stamina)},
      {"effort_max", g6(t.effort_max)},
      {"effort_min", g6(t.effort_min)},
      {"kick_power_rate", g6(t.kick_power_rate)},
      {"foul_detect_probability", g6(t.foul_detect_probability)},
      {"catchable_area_l_stretch", g6(t.catchable_area_l_stretch)},
      {"unum_far_length", g6(t.unum_far_length)},
      {"unum_too_far_length", g6(t.unum_too_far_length)},
      {"team_far_length", g6(t.team_far_length)},
      {"team_too_far_length", g6(t.team_too_far_length)},
      {"player_max_observation_length", g6(t.player_max_observation_length)},
      {"ball_vel_far_length", g6(t.ball_vel_far_length)},
      {"ball_vel_too_far_length", g6(t.ball_vel_too_far_length)},
      {"ball_max_observation_length", g6(t.ball_max_observation_length)},
      {"flag_chg_far_length", g6(t.flag_chg_far_length)},
      {"flag_chg_too_far_length", g6(t.flag_chg_too_far_length)},
      {"flag_max_observation_length", g6(t.flag_max_observation_length)},
      {"dist_noise_rate", g6(t.dist_noise_rate)},
      {"focus_dist_noise_rate", g6(t.focus_dist_noise_rate)},
      {"land_dist_noise_rate", g6(t.land_dist_noise_rate)},
      {"land_focus_dist_noise_rate", g6(t.land_focus_dist_noise_rate)},
  };
}

// The player_type lines of the recorded rcg header, each as name → printed text.
std::vector<std::map<std::string, std::string>> recorded_types(const std::string& path) {
  std::vector<std::map<std::string, std::string>> types;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return types;
  static const std::regex item(R"(\((\w+) ([^()]*)\))");
  char buf[65536];
  std::string line;
  while (gzgets(f, buf, sizeof buf)) {
    line += buf;
    if (line.empty() || line.back() != '\n') continue;
    if (line.starts_with("(show ")) break;  // the header is over
    if (line.starts_with("(player_type ")) {
      std::map<std::string, std::string> fields;
      for (auto it = std::sregex_iterator(line.begin(), line.end(), item); it != std::sregex_iterator(); ++it) {
        fields[(*it)[1]] = (*it)[2];
      }
      types.push_back(fields);
    }
    line.clear();
  }
  gzclose(f);
  return types;
}

sim::Params with_seed(int seed) {
  sim::Params p;
  p.player.random_seed = seed;
  return p;
}

TEST(PlayerType, DefaultTypeComesFromServerParams) {
  sim::Params p;
  const sim::PlayerType t = sim::default_player_type(p);
  EXPECT_EQ(t.id, 0);
  EXPECT_EQ(t.player_speed_max, 1.05);
  EXPECT_EQ(t.kickable_area(p.server.ball_size), 0.3 + 0.085 + 0.7);
  p.server.kick_rand = 0.25;
  p.server.stamina_inc_max = 30.0;
  p.server.effort_init = 0.9;
  p.server.effort_min = 0.5;
  p.server.dist_noise_rate = 0.02;
  const sim::PlayerType u = sim::default_player_type(p);
  EXPECT_EQ(u.kick_rand, 0.25);
  EXPECT_EQ(u.stamina_inc_max, 30.0);
  EXPECT_EQ(u.effort_max, 0.9);
  EXPECT_EQ(u.effort_min, 0.5);
  EXPECT_EQ(u.dist_noise_rate, 0.02);
  EXPECT_EQ(u.catchable_area_l_stretch, 1.0);
}

// Spec §2.3 test vector, from the real server with player::random_seed=42.
TEST(PlayerType, SpecTestVectorSeed42) {
  const auto types = sim::generate_player_types(with_seed(42), 0);
  ASSERT_EQ(types.size(), 18u);
  const sim::PlayerType& a = types[1];
  EXPECT_EQ(a.id, 1);
  EXPECT_EQ(g6(a.player_decay), "0.459309");
  EXPECT_EQ(g6(a.inertia_moment), "6.48271");
  EXPECT_EQ(g6(a.dash_power_rate), "0.00516687");
  EXPECT_EQ(g6(a.stamina_inc_max), "49.9988");
  EXPECT_EQ(g6(a.kickable_margin), "0.755938");
  EXPECT_EQ(g6(a.kick_rand), "0.155938");
  EXPECT_EQ(g6(a.extra_stamina), "79.8425");
  EXPECT_EQ(g6(a.effort_max), "0.88063");
  EXPECT_EQ(g6(a.effort_min), "0.48063");
  EXPECT_EQ(g6(a.catchable_area_l_stretch), "1.13375");
  const sim::PlayerType& b = types[2];
  EXPECT_EQ(g6(b.player_decay), "0.319995");
  EXPECT_EQ(g6(b.dash_power_rate), "0.0057185");
  EXPECT_EQ(g6(b.kickable_margin), "0.666742");
  EXPECT_EQ(g6(b.extra_stamina), "57.1433");
  EXPECT_EQ(g6(b.catchable_area_l_stretch), "1.19527");
}

// All 18 types the real server printed for the seed it recorded in the rcg header
// (player::random_seed 1797177211), every field to the printed 6 digits.
TEST(PlayerType, ReproducesTheRecordedMatchTypes) {
  const auto recorded = recorded_types(std::string(PITCH_TEST_DATA) + "/rcg/helios-vs-helios-600cycles.rcg.gz");
  ASSERT_EQ(recorded.size(), 18u);
  const auto types = sim::generate_player_types(with_seed(1797177211), 0);
  ASSERT_EQ(types.size(), recorded.size());
  for (std::size_t i = 0; i < types.size(); ++i) {
    const auto ours = printed_fields(types[i]);
    EXPECT_EQ(ours.size(), recorded[i].size()) << "type " << i;
    for (const auto& [name, text] : recorded[i]) {
      const auto it = ours.find(name);
      ASSERT_NE(it, ours.end()) << "type " << i << ": no field " << name;
      EXPECT_EQ(it->second, text) << "type " << i << " field " << name;
    }
  }
}

TEST(PlayerType, NegativeRandomSeedUsesTheSimulatorSeed) {
  const auto from_param = sim::generate_player_types(with_seed(42), 7);
  const auto from_sim = sim::generate_player_types(with_seed(-1), 42);
  ASSERT_EQ(from_param.size(), from_sim.size());
  for (std::size_t i = 0; i < from_sim.size(); ++i) {
    EXPECT_EQ(from_param[i].player_decay, from_sim[i].player_decay);
    EXPECT_EQ(from_param[i].extra_stamina, from_sim[i].extra_stamina);
  }
  const auto other = sim::generate_player_types(with_seed(-1), 43);
  EXPECT_NE(other[1].player_decay, from_sim[1].player_decay);
}

// delta(min, max) with min == max draws nothing: with every range but extra_stamina
// collapsed, type 1's extra stamina is the engine's very first draw.
TEST(PlayerType, EqualBoundsDoNotDraw) {
  sim::Params p = with_seed(42);
  p.player.player_decay_delta_min = p.player.player_decay_delta_max = 0.0;
  p.player.new_dash_power_rate_delta_min = p.player.new_dash_power_rate_delta_max = 0.0;
  p.player.kickable_margin_delta_min = p.player.kickable_margin_delta_max = 0.0;
  p.player.catchable_area_l_stretch_min = p.player.catchable_area_l_stretch_max = 1.1;
  const auto types = sim::generate_player_types(p, 0);
  std::mt19937 engine(42);
  const double g1 = static_cast<double>(engine());
  const double g2 = static_cast<double>(engine());
  const double u = (g1 + g2 * 4294967296.0) / 18446744073709551616.0;
  EXPECT_EQ(types[1].extra_stamina, 50.0 + u * 50.0);
  EXPECT_EQ(types[1].player_decay, 0.4);
  EXPECT_EQ(types[1].catchable_area_l_stretch, 1.1);
}

TEST(PlayerType, ReversedBoundsAreSwapped) {
  sim::Params p = with_seed(42);
  std::swap(p.player.player_decay_delta_min, p.player.player_decay_delta_max);
  std::swap(p.player.extra_stamina_delta_min, p.player.extra_stamina_delta_max);
  const auto swapped = sim::generate_player_types(p, 0);
  const auto normal = sim::generate_player_types(with_seed(42), 0);
  EXPECT_EQ(swapped[1].player_decay, normal[1].player_decay);
  EXPECT_EQ(swapped[5].extra_stamina, normal[5].extra_stamina);
}

TEST(PlayerType, RejectedTrialsFallBackToTheDefault) {
  sim::Params p = with_seed(42);
  p.server.player_speed_max_min = 2.0;  // no drawn type can reach it
  const auto types = sim::generate_player_types(p, 0);
  ASSERT_EQ(types.size(), 18u);
  for (const sim::PlayerType& t : types) {
    EXPECT_EQ(t.player_decay, 0.4);
    EXPECT_EQ(t.extra_stamina, 50.0);
  }
  EXPECT_EQ(types[17].id, 17);
}

TEST(PlayerType, CountFollowsPlayerTypes) {
  sim::Params p = with_seed(1);
  p.player.player_types = 1;
  EXPECT_EQ(sim::generate_player_types(p, 0).size(), 1u);
  p.player.player_types = 30;
  const auto types = sim::generate_player_types(p, 0);
  ASSERT_EQ(types.size(), 30u);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(types[i].id, i);
}

// Over many seeds every drawn type lies in the ranges of spec §2.3 and passes the
// acceptance test.
TEST(PlayerType, DrawnTypesStayInTheirRanges) {
  for (int seed = 0; seed < 200; ++seed) {
    const auto types = sim::generate_player_types(with_seed(seed), 0);
    for (std::size_t i = 1; i < types.size(); ++i) {
      const sim::PlayerType& t = types[i];
      EXPECT_GE(t.player_decay, 0.3);
      EXPECT_LE(t.player_decay, 0.5);
      EXPECT_GE(t.dash_power_rate, 0.0048);
      EXPECT_LE(t.dash_power_rate, 0.0068);
      EXPECT_GE(t.kickable_margin, 0.6);
      EXPECT_LE(t.kickable_margin, 0.8);
      EXPECT_GE(t.extra_stamina, 50.0);
      EXPECT_LE(t.extra_stamina, 100.0);
      EXPECT_GE(t.catchable_area_l_stretch, 1.0);
      EXPECT_LE(t.catchable_area_l_stretch, 1.3);
      EXPECT_EQ(t.player_size, 0.3);
      EXPECT_EQ(t.player_speed_max, 1.05);
      const double real_speed_max = 100.0 * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
      EXPECT_GT(real_speed_max, 0.75 - 1e-10);
      EXPECT_LT(real_speed_max, 1.05 + 1e-10);
    }
  }
}

}  // namespace
