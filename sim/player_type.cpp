#include "sim/player_type.hpp"

#include <random>
#include <utility>

namespace sim {
namespace {

constexpr double kEps = 1.0e-10;

// The draws rcssserver makes for types with libstdc++: uniform_real_distribution<double>
// over a std::mt19937 is generate_canonical<double, 53>, which takes two 32-bit outputs,
// sums them as doubles (g1 + g2·2^32), divides by 2^64 and keeps the result below 1.
// Written out here so the result does not depend on the standard library in use;
// std::mt19937's own output is fixed by the C++ standard.
class TypeDraws {
 public:
  explicit TypeDraws(std::uint32_t seed) : engine_(seed) {}

  double uniform(double lo, double hi) {
    const double g1 = static_cast<double>(engine_());
    const double g2 = static_cast<double>(engine_());
    double u = (g1 + g2 * 4294967296.0) / 18446744073709551616.0;
    if (u >= 1.0) u = 0x1.fffffffffffffp-1;  // nextafter(1, 0)
    return u * (hi - lo) + lo;
  }

  /// rcss HeteroPlayer::delta: min without drawing when the bounds are equal.
  double delta(double min, double max) {
    if (min == max) return min;
    if (min > max) std::swap(min, max);
    return uniform(min, max);
  }

 private:
  std::mt19937 engine_;
};

// One trial of HeteroPlayer's constructor (spec §2.3); true when the type is accepted.
bool draw_trial(const Params& params, TypeDraws& draws, PlayerType& t) {
  const ServerParams& sp = params.server;
  const PlayerParams& pp = params.player;

  double d = draws.delta(pp.player_speed_max_delta_min, pp.player_speed_max_delta_max);
  t.player_speed_max = sp.player_speed_max + d;
  t.stamina_inc_max = sp.stamina_inc_max + d * pp.stamina_inc_max_delta_factor;

  d = draws.delta(pp.player_decay_delta_min, pp.player_decay_delta_max);
  t.player_decay = sp.player_decay + d;
  t.inertia_moment = sp.inertia_moment + d * pp.inertia_moment_delta_factor;

  d = draws.delta(pp.dash_power_rate_delta_min, pp.dash_power_rate_delta_max);
  t.dash_power_rate = sp.dash_power_rate + d;
  t.player_size = sp.player_size + d * pp.player_size_delta_factor;

  // The v14 dash model overwrites dash_power_rate and stamina_inc_max.
  d = draws.delta(pp.new_dash_power_rate_delta_min, pp.new_dash_power_rate_delta_max);
  t.dash_power_rate = sp.dash_power_rate + d;
  t.stamina_inc_max = sp.stamina_inc_max + d * pp.new_stamina_inc_max_delta_factor;

  d = draws.delta(pp.kickable_margin_delta_min, pp.kickable_margin_delta_max);
  t.kickable_margin = sp.kickable_margin + d;
  t.kick_rand = sp.kick_rand + d * pp.kick_rand_delta_factor;

  d = draws.delta(pp.extra_stamina_delta_min, pp.extra_stamina_delta_max);
  t.extra_stamina = sp.extra_stamina + d;
  t.effort_max = sp.effort_init + d * pp.effort_max_delta_factor;
  t.effort_min = sp.effort_min + d * pp.effort_min_delta_factor;

  d = draws.delta(pp.kick_power_rate_delta_min, pp.kick_power_rate_delta_max);
  t.kick_power_rate = sp.kick_power_rate + d;
  t.foul_detect_probability = sp.foul_detect_probability + d * pp.foul_detect_probability_delta_factor;

  t.catchable_area_l_stretch = draws.delta(pp.catchable_area_l_stretch_min, pp.catchable_area_l_stretch_max);

  if (t.player_speed_max <= 0.0 || t.stamina_inc_max <= 0.0 || t.player_decay <= 0.0 ||
      t.inertia_moment < 0.0 || t.dash_power_rate <= 0.0 || t.player_size <= 0.0 ||
      t.kickable_margin <= 0.0 || t.kick_rand < 0.0 || t.extra_stamina < 0.0 || t.effort_max <= 0.0 ||
      t.effort_min <= 0.0) {
    return false;
  }
  const double real_speed_max = sp.maxpower * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
  return sp.player_speed_max_min - kEps < real_speed_max && real_speed_max < t.player_speed_max + kEps;
}

}  // namespace

PlayerType default_player_type(const Params& params) {
  const ServerParams& sp = params.server;
  PlayerType t;  // the observation lengths keep their v18/v19 constants
  t.id = 0;
  t.player_speed_max = sp.player_speed_max;
  t.stamina_inc_max = sp.stamina_inc_max;
  t.player_decay = sp.player_decay;
  t.inertia_moment = sp.inertia_moment;
  t.dash_power_rate = sp.dash_power_rate;
  t.player_size = sp.player_size;
  t.kickable_margin = sp.kickable_margin;
  t.kick_rand = sp.kick_rand;
  t.extra_stamina = sp.extra_stamina;
  t.effort_max = sp.effort_init;
  t.effort_min = sp.effort_min;
  t.kick_power_rate = sp.kick_power_rate;
  t.foul_detect_probability = sp.foul_detect_probability;
  t.catchable_area_l_stretch = 1.0;
  t.dist_noise_rate = sp.dist_noise_rate;
  t.focus_dist_noise_rate = sp.focus_dist_noise_rate;
  t.land_dist_noise_rate = sp.land_dist_noise_rate;
  t.land_focus_dist_noise_rate = sp.land_focus_dist_noise_rate;
  return t;
}

std::vector<PlayerType> generate_player_types(const Params& params, std::uint32_t simulator_seed) {
  const int count = params.player.player_types;
  std::vector<PlayerType> types;
  if (count <= 0) return types;
  types.reserve(static_cast<std::size_t>(count));
  const PlayerType base = default_player_type(params);
  types.push_back(base);

  const int seed = params.player.random_seed;
  TypeDraws draws(seed >= 0 ? static_cast<std::uint32_t>(seed) : simulator_seed);
  for (int id = 1; id < count; ++id) {
    PlayerType t = base;
    t.id = id;
    bool accepted = false;
    for (int trial = 0; trial < 1000 && !accepted; ++trial) accepted = draw_trial(params, draws, t);
    if (!accepted) {
      t = base;  // rcss falls back to the default type after 1000 rejected trials
      t.id = id;
    }
    types.push_back(t);
  }
  return types;
}

}  // namespace sim
