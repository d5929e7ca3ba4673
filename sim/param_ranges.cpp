#include "sim/param_ranges.hpp"

namespace sim {
namespace {

constexpr ParamSection S = ParamSection::Server;
constexpr ParamSection P = ParamSection::Player;
using R = ParamRange;

// Why each group: sizes, speeds, weights and periods divide or bound motion and
// time, so zero or negative breaks them; decays, probabilities and the stamina
// fractions are factors in [0,1]; noise rates and amounts are magnitudes.
// params_test checks that every name here exists in the table.
constexpr ParamRangeRule kRangeRules[] = {
    // geometry and objects
    {S, "ball_size", R::Positive},
    {S, "player_size", R::Positive},
    {S, "goal_width", R::Positive},
    {S, "catchable_area_l", R::Positive},
    {S, "catchable_area_w", R::Positive},
    {S, "ball_speed_max", R::Positive},
    {S, "player_speed_max", R::Positive},
    {S, "ball_weight", R::Positive},
    {S, "player_weight", R::Positive},
    {S, "ball_decay", R::Unit},
    {S, "player_decay", R::Unit},
    {S, "ball_accel_max", R::NonNegative},
    {S, "player_accel_max", R::NonNegative},
    {S, "player_speed_max_min", R::NonNegative},
    {S, "inertia_moment", R::NonNegative},
    {S, "kickable_margin", R::NonNegative},
    {S, "control_radius", R::NonNegative},
    // noise
    {S, "ball_rand", R::NonNegative},
    {S, "player_rand", R::NonNegative},
    {S, "kick_rand", R::NonNegative},
    {S, "tackle_rand_factor", R::NonNegative},
    {S, "prand_factor_l", R::NonNegative},
    {S, "prand_factor_r", R::NonNegative},
    {S, "kick_rand_factor_l", R::NonNegative},
    {S, "kick_rand_factor_r", R::NonNegative},
    {S, "wind_force", R::NonNegative},
    {S, "wind_rand", R::NonNegative},
    {S, "dist_noise_rate", R::NonNegative},
    {S, "focus_dist_noise_rate", R::NonNegative},
    {S, "land_dist_noise_rate", R::NonNegative},
    {S, "land_focus_dist_noise_rate", R::NonNegative},
    {S, "quantize_step", R::NonNegative},
    {S, "quantize_step_l", R::NonNegative},
    // actions
    {S, "dash_power_rate", R::NonNegative},
    {S, "kick_power_rate", R::NonNegative},
    {S, "dash_angle_step", R::NonNegative},
    {S, "side_dash_rate", R::NonNegative},
    {S, "back_dash_rate", R::NonNegative},
    {S, "tackle_dist", R::Positive},
    {S, "tackle_back_dist", R::NonNegative},
    {S, "tackle_width", R::Positive},
    {S, "tackle_exponent", R::NonNegative},
    {S, "tackle_power_rate", R::NonNegative},
    {S, "max_tackle_power", R::NonNegative},
    {S, "max_back_tackle_power", R::NonNegative},
    {S, "tackle_cycles", R::NonNegative},
    {S, "foul_exponent", R::NonNegative},
    {S, "foul_cycles", R::NonNegative},
    {S, "catch_ban_cycle", R::NonNegative},
    {S, "goalie_max_moves", R::NonNegative},
    {S, "point_to_ban", R::NonNegative},
    {S, "point_to_duration", R::NonNegative},
    // probabilities
    {S, "catch_probability", R::Unit},
    {S, "foul_detect_probability", R::Unit},
    {S, "red_card_probability", R::Unit},
    // stamina (stamina_capacity has no rule: rcss reads a negative capacity as unlimited)
    {S, "stamina_max", R::Positive},
    {S, "stamina_inc_max", R::NonNegative},
    {S, "extra_stamina", R::NonNegative},
    {S, "effort_init", R::Unit},
    {S, "effort_min", R::Unit},
    {S, "effort_dec_thr", R::Unit},
    {S, "effort_inc_thr", R::Unit},
    {S, "effort_dec", R::NonNegative},
    {S, "effort_inc", R::NonNegative},
    {S, "recover_init", R::Unit},
    {S, "recover_min", R::Unit},
    {S, "recover_dec_thr", R::Unit},
    {S, "recover_dec", R::NonNegative},
    // sensing
    {S, "visible_angle", R::Positive},
    {S, "visible_distance", R::Positive},
    {S, "audio_cut_dist", R::NonNegative},
    {S, "say_msg_size", R::NonNegative},
    {S, "hear_max", R::NonNegative},
    {S, "hear_inc", R::NonNegative},
    {S, "hear_decay", R::NonNegative},
    // referee and rules
    {S, "offside_active_area_size", R::NonNegative},
    {S, "offside_kick_margin", R::NonNegative},
    {S, "ball_stuck_area", R::NonNegative},
    {S, "stopped_ball_vel", R::NonNegative},
    {S, "ckick_margin", R::NonNegative},
    {S, "max_goal_kicks", R::NonNegative},
    {S, "drop_ball_time", R::NonNegative},
    {S, "illegal_defense_number", R::NonNegative},
    {S, "illegal_defense_duration", R::NonNegative},
    {S, "illegal_defense_dist_x", R::NonNegative},
    {S, "illegal_defense_width", R::NonNegative},
    {S, "pen_nr_kicks", R::KickCount},
    {S, "pen_max_extra_kicks", R::KickCount},
    {S, "pen_before_setup_wait", R::WaitCycles},
    {S, "pen_setup_wait", R::WaitCycles},
    {S, "pen_ready_wait", R::WaitCycles},
    {S, "pen_taken_wait", R::WaitCycles},
    // time
    {S, "half_time", R::HalfSeconds},
    {S, "extra_half_time", R::ExtraSeconds},
    {S, "nr_normal_halfs", R::HalfCount},
    {S, "nr_extra_halfs", R::HalfCount},
    {S, "simulator_step", R::StepMs},
    {S, "sense_body_step", R::Positive},
    {S, "send_step", R::Positive},
    {S, "send_vi_step", R::Positive},
    {S, "recv_step", R::Positive},
    {S, "slow_down_factor", R::SlowDown},
    {S, "kick_off_wait", R::WaitCycles},
    {S, "connect_wait", R::NonNegative},
    {S, "game_over_wait", R::NonNegative},
    {S, "synch_offset", R::NonNegative},
    {S, "synch_see_offset", R::NonNegative},
    {S, "synch_micro_sleep", R::NonNegative},
    // player::
    {P, "player_types", R::TypeCount},
    {P, "pt_max", R::AtLeastOne},
    {P, "subs_max", R::NonNegative},
};

// Bounds of one command argument or one angle range: a minimum above its maximum
// leaves no valid value to clamp to.
constexpr ParamOrderRule kOrderRules[] = {
    {S, "minpower", "maxpower"},
    {S, "minmoment", "maxmoment"},
    {S, "minneckmoment", "maxneckmoment"},
    {S, "minneckang", "maxneckang"},
    {S, "min_dash_power", "max_dash_power"},
    {S, "min_dash_angle", "max_dash_angle"},
    {S, "min_catch_angle", "max_catch_angle"},
    {S, "effort_min", "effort_init"},
    {S, "recover_min", "recover_init"},
};

bool in_range(ParamRange range, double v) {
  // Written so that NaN fails every check.
  switch (range) {
    case R::Positive: return v > 0.0;
    case R::NonNegative: return v >= 0.0;
    case R::Unit: return v >= 0.0 && v <= 1.0;
    case R::AtLeastOne: return v >= 1.0;
    case R::TypeCount: return v >= 1.0 && v <= 1000.0;
    case R::HalfSeconds: return v >= 1.0 && v <= 86400.0;
    case R::ExtraSeconds: return v >= 0.0 && v <= 86400.0;
    case R::HalfCount: return v >= 0.0 && v <= 100.0;
    case R::StepMs: return v >= 1.0 && v <= 32767.0;
    case R::SlowDown: return v >= 1.0 && v <= 100.0;
    case R::WaitCycles: return v >= 0.0 && v <= 10000.0;
    case R::KickCount: return v >= 0.0 && v <= 100.0;
  }
  return false;
}

}  // namespace

std::span<const ParamRangeRule> param_range_rules() { return kRangeRules; }

std::span<const ParamOrderRule> param_order_rules() { return kOrderRules; }

std::string_view range_description(ParamRange range) {
  switch (range) {
    case R::Positive: return "must be > 0";
    case R::NonNegative: return "must be >= 0";
    case R::Unit: return "must be in [0, 1]";
    case R::AtLeastOne: return "must be >= 1";
    case R::TypeCount: return "must be in [1, 1000]";
    case R::HalfSeconds: return "must be in [1, 86400] (seconds of a half; 0 would be a match without end)";
    case R::ExtraSeconds: return "must be in [0, 86400] (seconds of an extra half)";
    case R::HalfCount: return "must be in [0, 100]";
    case R::StepMs: return "must be in [1, 32767] (milliseconds)";
    case R::SlowDown: return "must be in [1, 100]";
    case R::WaitCycles: return "must be in [0, 10000] (cycles)";
    case R::KickCount: return "must be in [0, 100]";
  }
  return "is out of range";
}

std::string range_violation(const ParamInfo& info, double value) {
  for (const ParamRangeRule& rule : kRangeRules) {
    if (rule.section == info.section && rule.name == info.name) {
      return in_range(rule.range, value) ? std::string() : std::string(range_description(rule.range));
    }
  }
  return {};
}

}  // namespace sim
