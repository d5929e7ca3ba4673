// Heterogeneous player types (spec §2.3): the values of one type and their generation.
#pragma once
#include <cstdint>
#include <vector>

#include "sim/params.hpp"

namespace sim {

/// One player type as rcss's HeteroPlayer holds it (the v19 player_type message fields).
struct PlayerType {
  int id = 0;
  double player_speed_max = 1.05;
  double stamina_inc_max = 45.0;
  double player_decay = 0.4;
  double inertia_moment = 5.0;
  double dash_power_rate = 0.006;
  double player_size = 0.3;
  double kickable_margin = 0.7;
  double kick_rand = 0.1;
  double extra_stamina = 50.0;
  double effort_max = 1.0;
  double effort_min = 0.6;
  double kick_power_rate = 0.027;
  double foul_detect_probability = 0.5;
  double catchable_area_l_stretch = 1.0;
  // Observation lengths (identical for all types in v18/v19, spec §2.2).
  double unum_far_length = 20.0;
  double unum_too_far_length = 40.0;
  double team_far_length = 125.09596316435179;
  double team_too_far_length = 125.09596316435179;
  double player_max_observation_length = 125.09596316435179;
  double ball_vel_far_length = 20.0;
  double ball_vel_too_far_length = 40.0;
  double ball_max_observation_length = 125.09596316435179;
  double flag_chg_far_length = 20.0;
  double flag_chg_too_far_length = 40.0;
  double flag_max_observation_length = 125.09596316435179;
  double dist_noise_rate = 0.0125;
  double focus_dist_noise_rate = 0.0125;
  double land_dist_noise_rate = 0.00125;
  double land_focus_dist_noise_rate = 0.00125;

  /// player_size + ball_size + kickable_margin.
  double kickable_area(double ball_size) const { return player_size + ball_size + kickable_margin; }
};

/// Type 0: the default type built from the server parameters.
PlayerType default_player_type(const Params& params);

/// All player::player_types types: type 0 is the default, types 1.. are drawn in id order
/// from a std::mt19937 seeded with player::random_seed (or `simulator_seed` when it is < 0).
std::vector<PlayerType> generate_player_types(const Params& params, std::uint32_t simulator_seed);

}  // namespace sim
