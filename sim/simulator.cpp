// Stadium construction, command dispatch, the order of one step (spec §3.3) and the trainer.
#include "sim/simulator.hpp"

#include <algorithm>
#include <stdexcept>

#include "sim/field.hpp"
#include "sim/referee/referee.hpp"
#include "sim/referee/core.hpp"

namespace sim {

namespace {
// Where rcss parks a player that is not on the field: 3 m apart per unum on the own side,
// 3 m beyond the bottom touch line (spec §2.5, §11.1).
Vec2 parking_position(Side side, int unum) { return {-unum * 3.0 * side_sign(side), -field::kPitchHalfWidth - 3.0}; }
}  // namespace

Simulator::Simulator(const Params& params, std::uint64_t seed, SimulatorOptions options)
    : Simulator(params, generate_player_types(params, static_cast<std::uint32_t>(seed)), seed, options) {}

Simulator::Simulator(const Params& params, std::vector<PlayerType> types, std::uint64_t seed,
                     SimulatorOptions options)
    : Simulator(std::make_shared<const Model>(Model{params, std::move(types), options}), seed) {}

Simulator::Simulator(std::shared_ptr<const Model> model, std::uint64_t seed)
    : model_(std::move(model)), rng_(seed, StreamId::Physics) {
  if (model_->types.empty()) throw std::invalid_argument("Simulator: no player types");
  for (int slot = 0; slot < kNumPlayers; ++slot) {
    Player& p = world_.at(slot);
    p.side = slot < kTeamSize ? Side::Left : Side::Right;
    p.unum = slot % kTeamSize + 1;
    p.enabled = false;
    // Parking position of an unconnected slot (spec §2.5, §11.1).
    p.pos = parking_position(p.side, p.unum);
    p.stamina = model_->params.server.stamina_max;
    p.capacity = model_->params.server.stamina_capacity;
    p.arm_timer = model_->params.server.point_to_duration;
    p.hear_capacity_our = p.hear_capacity_opp = model_->params.server.hear_max;
  }
  // Wind (spec §3.5).
  const ServerParams& sp = model_->params.server;
  if (sp.wind_none) {
    world_.wind_vector = {0.0, 0.0};
    world_.wind_rand = 0.0;
  } else if (sp.wind_random) {
    const double r = rng_.drand(0.0, 100.0);
    const double th = rng_.drand(-kPi, kPi);
    world_.wind_vector = Vec2::polar(r, th);
    world_.wind_rand = rng_.drand(0.0, 0.5);
  } else {
    world_.wind_vector = Vec2::polar(sp.wind_force, deg2rad(sp.wind_dir));
    world_.wind_rand = sp.wind_rand;
  }
  if (model_->options.referee_enabled) referee_ = std::make_unique<Referee>(*this);
  movable_.reserve(kNumPlayers + 1);
}

Simulator::Simulator(const Simulator& other) : model_(other.model_) {
  copy_state(other);
  movable_.reserve(kNumPlayers + 1);
}

Simulator& Simulator::operator=(const Simulator& other) {
  if (this != &other) {
    model_ = other.model_;
    copy_state(other);
  }
  return *this;
}

void Simulator::copy_state(const Simulator& other) {
  world_ = other.world_;
  rng_ = other.rng_;
  pending_announcements_ = other.pending_announcements_;
  said_ = other.said_;
  say_positions_ = other.say_positions_;
  forced_tackle_ = other.forced_tackle_;
  reset_pending_ = other.reset_pending_;
  types_fixed_ = other.types_fixed_;
  // The copy's referees judge the copy: a Core over this stadium, with the other's state.
  if (!other.referee_) {
    referee_.reset();
    return;
  }
  if (!referee_) referee_ = std::make_unique<Referee>(*this);
  referee_->core().assign_state(other.referee_->core());
}

Simulator::~Simulator() = default;

void Simulator::connect(Side side, int unum, bool goalie, int version) {
  if (unum < 1 || unum > kTeamSize) throw std::invalid_argument("connect: unum out of range");
  finish_previous_step();
  Player& p = world_.player(side, unum);
  p.enabled = true;
  p.goalie = goalie;
  p.type = 0;
  p.pos = parking_position(side, unum);
  p.vel = p.accel = {0.0, 0.0};
  // Q1: only the committed angle faces the own direction; the pending angle stays 0.
  p.body = side == Side::Left ? 0.0 : kPi;
  p.body_pending = 0.0;
  p.neck = p.neck_pending = 0.0;
  p.state = STAND | (goalie ? GOALIE : 0u);
  p.version = version;
  p.synch_see = version >= 18;  // v18+ clients start in synch-see mode
  p.view_width = ViewWidth::Normal;
  p.view_high = true;
  recover(p);
}

void Simulator::set_team_name(Side side, std::string name) {
  world_.team_names[static_cast<std::size_t>(side_index(side))] = std::move(name);
}

void Simulator::set_player_type(int slot, int type) {
  if (type < 0 || type >= static_cast<int>(model_->types.size()))
    throw std::invalid_argument("set_player_type: type out of range");
  Player& p = world_.at(slot);
  p.type = type;
  recover(p);
}

void Simulator::fix_team_types(Side side, const std::array<int, kTeamSize>& types) {
  std::vector<int> used(model_->types.size(), 0);
  for (int type : types) {
    if (type < 0 || type >= static_cast<int>(model_->types.size()))
      throw std::invalid_argument("player type " + std::to_string(type) + " out of range [0, " +
                                  std::to_string(model_->types.size() - 1) + "]");
    if (type != 0 && ++used[static_cast<std::size_t>(type)] > model_->params.player.pt_max)
      throw std::invalid_argument("player type " + std::to_string(type) + " used more than player::pt_max = " +
                                  std::to_string(model_->params.player.pt_max) + " times");
  }
  for (int unum = 1; unum <= kTeamSize; ++unum) set_player_type(slot_of(side, unum), types[static_cast<std::size_t>(unum - 1)]);
  types_fixed_[static_cast<std::size_t>(side_index(side))] = true;
}

void Simulator::announce(std::string text) {
  pending_announcements_.push_back({world_.time, std::move(text)});
}

std::vector<RefereeMessage> Simulator::take_announcements() {
  std::vector<RefereeMessage> out;
  out.swap(pending_announcements_);
  return out;
}

void Simulator::change_mode(PlayMode mode) {
  finish_previous_step();
  if (referee_) {
    referee_->change_mode(mode);
  } else {
    world_.mode = mode;
    announce(std::string(playmode_name(mode)));
  }
}

void Simulator::kick_off() {
  finish_previous_step();
  if (referee_) referee_->kick_off();
}

bool Simulator::ball_kickable(const Player& p) const {
  const double area = type_of(p).kickable_area(model_->params.server.ball_size);
  return (world_.ball.pos - p.pos).r2() <= area * area;
}

void Simulator::execute(int slot, const Command& c) {
  finish_previous_step();
  Player& p = world_.at(slot);
  if (!p.enabled) return;
  switch (c.type) {
    case CommandType::Dash: do_dash(p, c); break;
    case CommandType::Turn: do_turn(p, c); break;
    case CommandType::TurnNeck: do_turn_neck(p, c); break;
    case CommandType::Kick: do_kick(p, c); break;
    case CommandType::Tackle: do_tackle(p, c); break;
    case CommandType::Catch: do_catch(p, c); break;
    case CommandType::Move: do_move(p, c); break;
    case CommandType::ChangeView: do_change_view(p, c); break;
    case CommandType::Say: do_say(p, c); break;
    case CommandType::PointTo:
    case CommandType::PointToOff: do_pointto(p, c); break;
    case CommandType::AttentionTo:
    case CommandType::AttentionToOff: do_attentionto(p, c); break;
    case CommandType::ChangeFocus: do_change_focus(p, c); break;
    case CommandType::Ear: do_ear(p, c); break;
    case CommandType::SynchSee:
      p.synch_see = true;
      p.view_high = true;
      break;
    case CommandType::GaussianSee: p.gaussian_see = true; break;
  }
}

void Simulator::reset_command_flags(Player& p) {
  if (p.kick_cycles >= 0) --p.kick_cycles;
  if (p.dash_cycles >= 0) --p.dash_cycles;
  if (p.tackle_cycles > 0) --p.tackle_cycles;
  if (p.foul_cycles > 0) --p.foul_cycles;
  if (p.kick_cycles <= 0 && p.tackle_cycles == 0 && p.foul_cycles == 0) p.command_done = false;
  p.turn_neck_done = false;
  p.leg_l = Leg{};
  p.leg_r = Leg{};
}

void Simulator::reset_state(Player& p) {
  std::uint32_t keep = STAND | GOALIE | DISCARD | YELLOW_CARD | RED_CARD;
  if (p.kick_cycles > 0) keep |= KICK | KICK_FAULT;
  if (p.tackle_cycles > 0) keep |= TACKLE | TACKLE_FAULT;
  if (p.foul_cycles > 0) keep |= FOUL_CHARGED;
  p.state &= keep;
}

void Simulator::finish_previous_step() {
  if (!reset_pending_) return;
  reset_pending_ = false;
  for (Player& p : world_.players) {
    reset_state(p);
    // Collision flags are cleared once the sense_body after the step has been read.
    p.collided_ball = p.collided_player = p.collided_post = false;
  }
  said_.clear();
}

void Simulator::step() {
  finish_previous_step();
  const ServerParams& sp = model_->params.server;

  // 1. Leg effects, command flags, arm timers.
  for (Player& p : world_.players) {
    if (!p.enabled) continue;
    apply_legs_effect(p);
    reset_command_flags(p);
    ++p.arm_timer;
  }

  // 3./4. Movement and time bookkeeping for the current mode (spec §3.1).
  const PlayMode mode_at_start = world_.mode;
  const bool stoppage_mode = is_stoppage_mode(mode_at_start);
  if (mode_at_start == PlayMode::BeforeKickOff) {
    // turnMovableObjects: commit angles, zero velocities and accelerations.
    for (Player& p : world_.players) {
      if (!p.enabled) continue;
      p.body = p.body_pending;
      p.neck = p.neck_pending;
      p.vel = p.accel = {0.0, 0.0};
    }
    world_.ball.vel = world_.ball.accel = {0.0, 0.0};
    ++world_.stoppage;
  } else if (mode_at_start == PlayMode::TimeOver) {
    ++world_.stoppage;
  } else {
    if (stoppage_mode) world_.ball_holder = -1;
    // No referee hook here: as in rcss, the "previous ball position" of the goal-line test
    // is the one the last analyse() left.
    move_objects();
    if (stoppage_mode) {
      ++world_.stoppage;
    } else {
      ++world_.time;
      world_.stoppage = 0;
    }
  }

  // 5. Referees.
  if (referee_ && mode_at_start != PlayMode::TimeOver) referee_->analyse();
  if (stoppage_mode && world_.mode != mode_at_start) {
    // Leaving a stoppage mode advances time after the referees have run (spec §3.1).
    ++world_.time;
    world_.stoppage = 0;
  }

  // 6. Stamina and capacities.
  for (Player& p : world_.players) {
    if (!p.enabled) continue;
    update_stamina(p);
    p.hear_capacity_our = std::min(p.hear_capacity_our + sp.hear_inc, sp.hear_max);
    p.hear_capacity_opp = std::min(p.hear_capacity_opp + sp.hear_inc, sp.hear_max);
    if (p.catch_ban > 0) --p.catch_ban;
  }

  // 9. resetState runs after the step's output (log, sense_body) has been produced.
  reset_pending_ = true;
}

void Simulator::ball_caught(int slot) {
  const Player& g = world_.at(slot);
  const bool shootout = world_.mode >= PlayMode::PenaltySetup_Left && world_.mode <= PlayMode::PenaltyScore_Right;
  if (!shootout) announce(g.side == Side::Left ? "goalie_catch_ball_l" : "goalie_catch_ball_r");
  collisions();
  if (referee_) {
    referee_->ball_touched(slot);
    referee_->ball_caught(slot);
  }
  if (world_.mode == PlayMode::FreeKick_Left || world_.mode == PlayMode::FreeKick_Right)
    world_.ball_holder = slot;
}

void Simulator::trainer_move_ball(Vec2 pos, Vec2 vel) {
  finish_previous_step();
  world_.ball.pos = pos;
  world_.ball.vel = vel;
  world_.ball_holder = -1;
}

void Simulator::trainer_move_player(int slot, Vec2 pos, std::optional<double> body_deg,
                                    std::optional<Vec2> vel) {
  finish_previous_step();
  Player& p = world_.at(slot);
  p.pos = pos;
  if (body_deg) {
    // rcss clamps the trainer's angle into [minmoment, maxmoment] and does not normalise it:
    // a trainer (move (player Right 2) -35 -2 185 0 0) then (kick 100 0) left the player with
    // body 180 in rcssserver 19.0.0 (its sense_body said (speed 0 -180) and the ball ran exactly
    // along -x), where normalising gave -175 (spec rcss-protocol §6.3). The same rule holds for
    // every move that takes an angle, as rcssserver's source shows: the trainer's and the
    // monitor's (move (player T U) x y ang ...) clamp ang into [minmoment, maxmoment], then
    // convert to radians, and nothing normalises the body later; the monitor's
    // (dispplayer side unum x y ang) converts its integer angle without clamping. A ball's move
    // parses the angle field and ignores it; the players' own move has none.
    const double clamped = std::clamp(*body_deg, model_->params.server.minmoment, model_->params.server.maxmoment);
    p.body = p.body_pending = deg2rad(clamped);
  }
  if (vel) p.vel = *vel;
  collisions();
}

}  // namespace sim
