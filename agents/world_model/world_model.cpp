#include "agents/world_model/world_model.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "agents/world_model/action_model.hpp"
#include "agents/world_model/field_marks.hpp"
#include "agents/world_model/motion_variance.hpp"
#include "agents/world_model/say_codec.hpp"
#include "agents/world_model/seen_quantities.hpp"
#include "agents/world_model/sighting_variance.hpp"
#include "sim/field.hpp"

namespace agents::world_model {
namespace {

using sim::PlayMode;
using sim::Vec2;

// Smallest variance a see fix is trusted to: its quantization errors repeat from see to see
// while the player stands still, so averaging them must not pretend to beat them.
constexpr double kMinFixVariance = 0.05 * 0.05;
// The head angle after a see is known to about this much (standard deviation, radians): it
// spreads the direction of one's own velocity.
const double kHeadSigma = sim::deg2rad(0.2);
// Of a ball within a player's reach that was not seen, about this share of its velocity
// variance under a full kick is added: that player may or may not have kicked it.
constexpr double kOthersKickShare = 0.5;
// A hearer checks a message's sender against the direction it heard the voice from only
// beyond this distance (m): nearer, a metre of the sender's quantization is a wide angle.
constexpr double kMinHeardCheckDistance = 3.0;
// Slack on that direction (degrees): the printed direction is truncated (1) and the
// hearer's body angle known to a fraction of a degree.
constexpr double kHeardDirSlackDeg = 1.5;
using sim::field::kGoalAreaHalfWidth;
using sim::field::kGoalAreaLength;
using sim::field::kPenaltyAreaHalfWidth;
using sim::field::kPenaltyAreaLength;
using sim::field::kPitchHalfLength;
using sim::field::kPitchHalfWidth;

bool is_body_command(sim::CommandType t) {
  switch (t) {
    case sim::CommandType::Dash: case sim::CommandType::Turn: case sim::CommandType::Kick:
    case sim::CommandType::Tackle: case sim::CommandType::Catch: case sim::CommandType::Move:
      return true;
    default:
      return false;
  }
}

bool is_shootout(PlayMode m) { return m >= PlayMode::PenaltySetup_Left && m <= PlayMode::PenaltyScore_Right; }

Vec2 truncate_to_pitch(Vec2 p) {
  return {std::clamp(p.x, -kPitchHalfLength, kPitchHalfLength), std::clamp(p.y, -kPitchHalfWidth, kPitchHalfWidth)};
}

}  // namespace

WorldModel::WorldModel(sim::Side side, int unum) : side_(side), unum_(unum) {
  opp_types_.fill(-1);
  // The committed body angle at connection (spec §1.1); a see replaces it.
  self_.body = side == sim::Side::Right ? sim::kPi : 0.0;
}

double WorldModel::view_half_angle(const sim::ServerParams& sp) const {
  // Synch-see cones (v18+ clients): 2/3, 4/3 and 2 times visible_angle (spec §4.9).
  const double factor = self_.view_width == sim::ViewWidth::Narrow ? 2.0 / 3.0
                        : self_.view_width == sim::ViewWidth::Wide ? 2.0 : 4.0 / 3.0;
  return sim::deg2rad(sp.visible_angle * factor) * 0.5;
}

void WorldModel::sent(const sim::Commands& commands) {
  sent_ = Sent{};
  sent_.mode = play_.mode;
  for (const sim::Command& c : commands) {
    if (is_body_command(c.type) && !sent_.body) sent_.body = c;
    if (c.type == sim::CommandType::TurnNeck && !sent_.neck_moment) sent_.neck_moment = c.a;
  }
}

void WorldModel::update(const AgentInput& in) {
  from_fullstate_ = false;
  heard_ = refused_ = 0;
  kicked_ = false;
  caught_ = false;
  collided_with_ball_ = false;
  n_entered_ = 0;
  if (in.percept == nullptr) return;  // before the first step: only the connection is known
  const sim::Percept& p = *in.percept;
  const SelfBelief before = self_;
  time_ = p.sense_body.time;
  hear_referee(p);

  if (in.fullstate != nullptr) {
    take_fullstate(in, *in.fullstate, p.sense_body);
  } else {
    update_self(in, p.sense_body, before);
    update_ball(in, before);
    const sim::ServerParams& sp = in.sp();
    // An opponent's type is not told: it may be as quick as the quickest type.
    PlayerMotion opp = player_motion(in.type(0), sp);
    opp.decay = sp.player_decay;
    for (const sim::PlayerType& t : *in.types) {
      const PlayerMotion m = player_motion(t, sp);
      opp.accel = std::max(opp.accel, m.accel);
      opp.speed_max = std::max(opp.speed_max, m.speed_max);
    }
    for (int u = 1; u <= sim::kTeamSize; ++u) {
      predict(mates_[static_cast<std::size_t>(u - 1)], player_motion(in.teammate_type(u), sp));
      predict(opps_[static_cast<std::size_t>(u - 1)], opp);
    }
    others_may_kick(in);
    hear_teammates(in, p);
    if (see_age_ < kNeverSeen) ++see_age_;
    if (p.see) see(in, *p.see);
  }
  last_count_ = p.sense_body.count;
  have_count_ = true;
  sent_ = Sent{};
}

void WorldModel::hear_referee(const sim::Percept& p) {
  for (const sim::Hear& h : p.referee) {
    const RefereeEvent e = play_.hear(h.message);
    if (e == RefereeEvent::GoalieCatch && play_.holder == side_) caught_ = true;
    if (e == RefereeEvent::Mode && n_entered_ < static_cast<int>(entered_.size()))
      entered_[static_cast<std::size_t>(n_entered_++)] = play_.mode;
  }
}

void WorldModel::take_fullstate(const AgentInput& in, const sim::FullState& fs, const sim::SenseBody& sb) {
  from_fullstate_ = true;
  time_ = fs.time;
  constexpr std::string_view kHeld = "goalie_catch_ball_";
  const std::string_view mode = fs.mode;
  if (mode.substr(0, kHeld.size()) == kHeld) {
    play_.holder = mode.substr(kHeld.size()) == "r" ? sim::Side::Right : sim::Side::Left;
    play_.mode = sim::sided(PlayMode::FreeKick_Left, play_.holder);
  } else if (const auto m = sim::playmode_from_name(mode)) {
    play_.mode = *m;
    play_.holder = sim::Side::Neutral;
  }
  (side_ == sim::Side::Right ? play_.score_right : play_.score_left) = fs.score_own;
  (side_ == sim::Side::Right ? play_.score_left : play_.score_right) = fs.score_opp;

  ball_.place({fs.ball_x, fs.ball_y});
  ball_.vel = {fs.ball_vx, fs.ball_vy};
  ball_.pos_age = ball_.vel_age = ball_.seen_age = 0;
  ball_.var = MotionVariance{};
  for (PlayerBelief& b : mates_) b = PlayerBelief{};
  for (PlayerBelief& b : opps_) b = PlayerBelief{};
  for (const sim::FullStatePlayer& fp : fs.players) {
    if (fp.unum < 1 || fp.unum > sim::kTeamSize) continue;
    const Vec2 pos{fp.x, fp.y}, vel{fp.vx, fp.vy};
    const double body = sim::normalize_angle(sim::deg2rad(fp.body));
    if (fp.side == side_ && fp.unum == unum_) {
      self_.pos = pos;
      self_.vel = vel;
      self_.body = body;
      self_.neck = sim::deg2rad(fp.neck);
      self_.located = true;
      self_.pos_age = 0;
      self_.pos_var = 0.0;
      self_.vel_var = 0.0;
      self_.stamina = fp.stamina;
      self_.effort = fp.effort;
      self_.recovery = fp.recovery;
      self_.capacity = fp.capacity;
      continue;
    }
    PlayerBelief& b = (fp.side == side_ ? mates_ : opps_)[static_cast<std::size_t>(fp.unum - 1)];
    b.seen = true;
    b.age = b.body_age = 0;
    b.pos = pos;
    b.vel = vel;
    b.body = body;
    b.body_known = true;
    b.var = MotionVariance{};
    b.goalie = fp.goalie;
    b.action = fp.action == 'k' || fp.action == 't' ? fp.action : 0;
    if (fp.side != side_) opp_types_[static_cast<std::size_t>(fp.unum - 1)] = fp.type;
  }
  self_.view_width = fs.view_width;
  self_.red_card = sb.card == sim::SenseBody::Card::Red;
  // The catch ban is not in the fullstate: count it from own catches as without it.
  if (self_.catch_ban > 0) --self_.catch_ban;
  if (sent_.body && sent_.body->type == sim::CommandType::Catch &&
      (sent_.mode == PlayMode::PlayOn || is_shootout(sent_.mode)))
    self_.catch_ban = std::max(0, in.sp().catch_ban_cycle - 1);
  kicked_ = have_count_ && sb.count.kick > last_count_.kick;
}

void WorldModel::update_self(const AgentInput& in, const sim::SenseBody& sb, const SelfBelief& before) {
  const sim::ServerParams& sp = in.sp();
  const sim::PlayerType& type = in.type(in.own_type());
  const sim::Counters& c = sb.count;
  const bool confirmed = have_count_;

  // Neck: the commanded turn, checked against the truncated head_angle.
  if (sent_.neck_moment && confirmed && c.turn_neck > last_count_.turn_neck)
    self_.neck = turned_neck(sp, self_.neck, *sent_.neck_moment);
  const Range neck_deg = truncated_degrees_range(sb.head_angle);
  if (!neck_deg.contains(sim::rad2deg(self_.neck))) self_.neck = sim::deg2rad(neck_deg.mid());

  // The body command of last cycle, where its counter confirms it.
  bool moved = false;
  if (self_.catch_ban > 0) --self_.catch_ban;
  if (sent_.body && confirmed) {
    const sim::Command& cmd = *sent_.body;
    switch (cmd.type) {
      case sim::CommandType::Turn:
        if (c.turn > last_count_.turn) self_.body = turned_body(type, sp, self_.body, cmd.a, before.vel.r());
        break;
      case sim::CommandType::Move:
        if (c.move > last_count_.move) {
          // The server mirrors a right player's move (spec §1.1).
          const double sign = side_ == sim::Side::Right ? -1.0 : 1.0;
          self_.pos = Vec2{cmd.a, cmd.b} * sign;
          self_.located = true;
          self_.pos_var = 0.0;
          moved = true;
        }
        break;
      case sim::CommandType::Kick:
        kicked_ = c.kick > last_count_.kick;
        break;
      case sim::CommandType::Catch:
        // A valid attempt (play_on or shoot-out, no ban) starts the ban (spec §4.7).
        if ((sent_.mode == PlayMode::PlayOn || is_shootout(sent_.mode)) && before.catch_ban == 0)
          self_.catch_ban = std::max(0, sp.catch_ban_cycle - 1);
        if (caught_ && c.catch_ > last_count_.catch_ && ball_.known) {
          // The goalie steps onto the ball's line, at ball_size + player_size, facing it (spec §4.7).
          const Vec2 to = ball_.pos - before.pos;
          self_.body = to.th();
          self_.pos = ball_.pos - to.normalized(sp.ball_size + type.player_size);
          moved = true;
        }
        break;
      default:
        break;
    }
  }

  // Velocity from sense_body: relative to the head, direction truncated (spec §8.1).
  const double dir = truncated_degrees_range(sb.speed_dir).mid();
  self_.vel = Vec2::polar(sb.speed, self_.head() + sim::deg2rad(dir));
  // The speed is rounded to 0.01, its direction truncated to a degree (a width of 1) and the
  // head known to kHeadSigma: radial and tangential spreads, averaged over the two axes.
  self_.vel_var = 0.5 * (uniform_variance(0.01) + uniform_variance(sb.speed * sim::deg2rad(1.0)) +
                         std::pow(sb.speed * kHeadSigma, 2));
  const bool collided = sb.collision_ball || sb.collision_player || sb.collision_post;
  double step_error = 0.015 + 0.02 * sb.speed / std::max(type.player_decay, 0.1);
  if (moved) {
    // The move (or the catch) placed the player; the step added the velocity, zero after them.
  } else if (!collided && type.player_decay > 0.0) {
    // The stored velocity is the step's displacement times the decay.
    self_.pos += self_.vel / type.player_decay;
  } else {
    // A collision multiplied the velocity by -0.1 after the move (spec §6.2): the
    // displacement was the old velocity plus the dash, then a small separation.
    Vec2 v = before.vel;
    if (sent_.body && sent_.body->type == sim::CommandType::Dash && confirmed && c.dash > last_count_.dash) {
      const sim::Command& d = *sent_.body;
      Vec2 a = dash_accel(type, sp, before.body, d.left.power, d.left.dir, before.effort);
      if (a.r() > sp.player_accel_max) a = a.normalized(sp.player_accel_max);
      v += a;
      if (v.r() > type.player_speed_max) v = v.normalized(type.player_speed_max);
    }
    self_.pos += v;
    step_error = 0.15;
  }
  self_.pos_var += step_error * step_error;
  if (self_.pos_age < kNeverSeen) ++self_.pos_age;

  // Stamina, effort and capacity are told; recovery follows the model (spec §5).
  if (sb.capacity > self_.capacity + 1.0 && sb.stamina >= sp.stamina_max) self_.recovery = 1.0;  // recoverAll
  else if (sb.stamina - self_.recovery * type.stamina_inc_max <= sp.recover_dec_thr * sp.stamina_max)
    self_.recovery = std::max(sp.recover_min, self_.recovery - sp.recover_dec);
  self_.stamina = sb.stamina;
  self_.effort = sb.effort;
  self_.capacity = sb.capacity;
  self_.view_width = sb.view_width;
  self_.red_card = sb.card == sim::SenseBody::Card::Red;
  collided_with_ball_ = sb.collision_ball;
}

void WorldModel::update_ball(const AgentInput& in, const SelfBelief& before) {
  const sim::ServerParams& sp = in.sp();
  const sim::PlayerType& type = in.type(in.own_type());
  if (kicked_ && ball_.known && sent_.body) {
    const sim::Command& k = *sent_.body;
    const Vec2 rel = ball_.pos - before.pos;
    ball_.vel = kicked_ball_velocity(type, sp, rel, ball_.vel, before.body, k.a, k.b);
    // Kick noise (spec §4.5): at most kick_rand·power/maxpower·(pos_rate + speed_rate) ≤ 2·kick_rand·power/maxpower.
    const double noise = 2.0 * type.kick_rand * std::fabs(k.a) / sp.maxpower;
    ball_.vel_error += noise;
    ball_.pos_error += noise;
    // The noise is a push of up to that size in any direction.
    ball_.var.vel += motion_noise_variance(1.0, noise);
  }
  // The ball does not move before the kick-off (spec §3.1).
  if (play_.mode != PlayMode::BeforeKickOff) ball_.predict(sp.ball_decay, sp.ball_rand, sp.ball_speed_max);
  const double touching = type.player_size + sp.ball_size;
  if (collided_with_ball_ && ball_.known && (ball_.pos - self_.pos).r() < touching + 0.5 + ball_.pos_error) {
    // Ball and player were pushed apart and both velocities multiplied by -0.1 (spec §6.2).
    const Vec2 rel = ball_.pos - self_.pos;
    if (!rel.is_zero()) ball_.pos = self_.pos + rel.normalized(touching);
    ball_.vel *= -0.1;
    ball_.pos_error = std::max(ball_.pos_error, 0.3);
    ball_.vel_error = std::max(ball_.vel_error, 0.2);
    ball_.var.at_least(bound_variance(0.3), bound_variance(0.2));
  }
  for (int i = 0; i < n_entered_; ++i) place_ball_for(in, entered_[static_cast<std::size_t>(i)]);
  if (play_.holder != sim::Side::Neutral && ball_.known) {
    ball_.vel = {0.0, 0.0};
    ball_.var.vel = 0.0;
    ball_.var.cov = 0.0;
    if (our_goalie_holds() && in.goalie) {
      // A held ball sits in front of its goalie (spec §3.3 step 3d).
      ball_.pos = self_.pos + Vec2::polar(type.player_size + sp.ball_size, self_.body);
      ball_.pos_error = std::sqrt(self_.pos_var);
      ball_.var = MotionVariance{self_.pos_var, 0.0, 0.0};
    }
  }
}

void WorldModel::place_ball_for(const AgentInput& in, PlayMode mode) {
  const sim::ServerParams& sp = in.sp();
  const Vec2 b = ball_.pos;
  const double ysign = b.y > 0.0 ? 1.0 : -1.0;
  switch (mode) {
    case PlayMode::BeforeKickOff: case PlayMode::KickOff_Left: case PlayMode::KickOff_Right:
      ball_.place({0.0, 0.0});
      return;
    case PlayMode::GoalKick_Left: case PlayMode::GoalKick_Right: {
      const double x = kPitchHalfLength - kGoalAreaLength;
      ball_.place({mode == PlayMode::GoalKick_Left ? -x : x, ysign * kGoalAreaHalfWidth});
      return;
    }
    case PlayMode::CornerKick_Left: case PlayMode::CornerKick_Right: {
      const double x = kPitchHalfLength - sp.ckick_margin;
      ball_.place({mode == PlayMode::CornerKick_Left ? x : -x, ysign * (kPitchHalfWidth - sp.ckick_margin)});
      return;
    }
    case PlayMode::KickIn_Left: case PlayMode::KickIn_Right:
      if (ball_.known) ball_.place(truncate_to_pitch(b));
      ball_.pos_error = 1.0;
      ball_.var.pos = bound_variance(1.0);
      return;
    case PlayMode::Drop_Ball: {
      Vec2 p = truncate_to_pitch(b);
      if (std::fabs(p.x) >= kPitchHalfLength - kPenaltyAreaLength && std::fabs(p.y) <= kPenaltyAreaHalfWidth)
        p = {(p.x > 0.0 ? 1.0 : -1.0) * (kPitchHalfLength - kPenaltyAreaLength), (p.y > 0.0 ? 1.0 : -1.0) * kPenaltyAreaHalfWidth};
      if (ball_.known) ball_.place(p);
      ball_.pos_error = 1.0;
      ball_.var.pos = bound_variance(1.0);
      return;
    }
    case PlayMode::PenaltySetup_Left: case PlayMode::PenaltySetup_Right:
      if (play_.shootout_goal_x != 0.0)
        ball_.place({(play_.shootout_goal_x > 0.0 ? 1.0 : -1.0) * (kPitchHalfLength - sp.pen_dist_x), 0.0});
      return;
    case PlayMode::PlayOn: case PlayMode::TimeOver:
    case PlayMode::PenaltyReady_Left: case PlayMode::PenaltyReady_Right:
    case PlayMode::PenaltyTaken_Left: case PlayMode::PenaltyTaken_Right:
    case PlayMode::PenaltyMiss_Left: case PlayMode::PenaltyMiss_Right:
    case PlayMode::PenaltyScore_Left: case PlayMode::PenaltyScore_Right:
      return;
    default:
      // Free kicks, offside, fouls, goals: the ball rests where the referee put it, somewhere
      // near where it was believed to be.
      ball_.vel = {0.0, 0.0};
      ball_.vel_error = 0.0;
      ball_.pos_error = std::max(ball_.pos_error, 2.0);
      ball_.var = MotionVariance{std::max(ball_.var.pos, bound_variance(2.0)), 0.0, 0.0};
      return;
  }
}

void WorldModel::see(const AgentInput& in, const sim::See& see) {
  const sim::ServerParams& sp = in.sp();
  see_age_ = 0;
  const Pose prior = self_.pose();
  const std::optional<PoseFit> fit = fit_pose(see, self_.located ? std::optional<Pose>(prior) : std::nullopt,
                                              sp.quantize_step_l);
  if (fit) {
    const double fit_var = std::max(fit->pos_sigma * fit->pos_sigma, kMinFixVariance);
    const double gate = 3.0 * std::sqrt(self_.pos_var + fit_var) + 0.3;
    if (self_.located && (fit->pose.pos - self_.pos).r() <= gate) {
      // Both are right to within their errors: weigh them.
      const double k = self_.pos_var / (self_.pos_var + fit_var);
      self_.pos += (fit->pose.pos - self_.pos) * k;
      self_.pos_var = std::max(self_.pos_var * fit_var / (self_.pos_var + fit_var), kMinFixVariance * 0.5);
    } else {
      // Moved by the referee, a collision, or never located: the see alone.
      self_.pos = fit->pose.pos;
      self_.pos_var = fit_var;
    }
    self_.body = sim::normalize_angle(fit->pose.head - self_.neck);
    self_.located = true;
    self_.pos_age = 0;
  }
  if (!self_.located) return;  // nothing else can be placed
  const Pose me = self_.pose();

  bool ball_seen = false;
  std::array<bool, sim::kTeamSize> mates_taken{}, opps_taken{};
  mates_taken[static_cast<std::size_t>(unum_ - 1)] = true;
  for (const sim::SeenObject& o : see.objects) {
    if (o.kind != sim::SeenKind::Ball) continue;
    if (!ball_seen) ball_.observe(o, me, self_.vel, sp.quantize_step, sp.ball_decay, self_.pos_var, self_.vel_var);
    ball_seen = true;
  }
  // The players: those the see names first, so that the others are matched to the tracks left.
  for (const bool named_pass : {true, false}) {
    for (const sim::SeenObject& o : see.objects) {
      if (o.kind != sim::SeenKind::Player || !o.has_dist) continue;
      const bool named = o.team_known && o.unum > 0;
      if (named != named_pass) continue;
      // Where the sighting puts its player, and how well, for matching it to a track.
      const Vec2 at = named ? Vec2{} : sighted_position(o, me, sp.quantize_step);
      const double sight_var =
          named ? 0.0 : sighting_variance(o, sp.quantize_step, self_.pos_var, self_.vel_var).pos;
      int unum = 0;
      TeamBelief* team = nullptr;
      std::array<bool, sim::kTeamSize>* taken = nullptr;
      if (o.team_known) {
        const bool mate = o.team == side_;
        team = mate ? &mates_ : &opps_;
        taken = mate ? &mates_taken : &opps_taken;
        unum = named ? o.unum : match_track(*team, *taken, mate ? unum_ : 0, at, sight_var, true);
        if (mate && unum == unum_) continue;
      } else {
        // Team unknown (a close (P), or beyond team_far_length): whichever team has a track
        // it fits; none is started for it.
        double sm = 0.0, sopp = 0.0;
        const int m = match_track(mates_, mates_taken, unum_, at, sight_var, false, &sm);
        const int op = match_track(opps_, opps_taken, 0, at, sight_var, false, &sopp);
        if (m != 0 && (op == 0 || sm <= sopp)) {
          unum = m;
          team = &mates_;
          taken = &mates_taken;
        } else if (op != 0) {
          unum = op;
          team = &opps_;
          taken = &opps_taken;
        }
      }
      if (unum < 1 || unum > sim::kTeamSize || team == nullptr) continue;
      (*taken)[static_cast<std::size_t>(unum - 1)] = true;
      const sim::PlayerType& type = team == &mates_ ? in.teammate_type(unum) : in.type(0);
      observe((*team)[static_cast<std::size_t>(unum - 1)], o, me, self_.vel, sp.quantize_step, self_.pos_var,
              self_.vel_var, max_velocity_variance(type.player_speed_max * type.player_decay));
    }
  }
  if (!ball_seen) ball_.missed(me, view_half_angle(sp), sp.visible_distance);
}

void WorldModel::others_may_kick(const AgentInput& in) {
  if (!ball_.known || play_.mode == PlayMode::BeforeKickOff) return;
  const sim::ServerParams& sp = in.sp();
  const double area = in.type(0).kickable_area(sp.ball_size);
  for (const TeamBelief* team : {&mates_, &opps_}) {
    for (int unum = 1; unum <= sim::kTeamSize; ++unum) {
      if (team == &mates_ && unum == unum_) continue;
      const PlayerBelief& p = (*team)[static_cast<std::size_t>(unum - 1)];
      if (!p.seen) continue;
      const double reach = area + 2.0 * std::sqrt(p.var.pos + ball_.var.pos);
      if ((p.pos - ball_.pos).r() > reach) continue;
      ball_.var.vel = std::max(ball_.var.vel, kOthersKickShare * max_velocity_variance(sp.ball_accel_max));
      return;
    }
  }
}

void WorldModel::hear_teammates(const AgentInput& in, const sim::Percept& p) {
  const sim::ServerParams& sp = in.sp();
  for (const sim::Hear& h : p.hears) {
    if (h.source != sim::Hear::Source::Teammate || h.partial) continue;
    if (h.unum < 1 || h.unum > sim::kTeamSize || h.unum == unum_) continue;
    const std::optional<SayMessage> m = decode_say(h.message);
    if (!m) {
      ++refused_;
      continue;
    }
    // The voice came from where the message says the sender was (it may have run a cycle since).
    const sim::PlayerType& type = in.teammate_type(h.unum);
    const Vec2 to = m->sender - self_.pos;
    if (self_.located && to.r() > kMinHeardCheckDistance) {
      const double spread = kSaySenderStep + type.player_speed_max + 3.0 * std::sqrt(self_.pos_var);
      const double slack = sim::rad2deg(std::atan2(spread, to.r())) + kHeardDirSlackDeg;
      const Range heard = truncated_degrees_range(h.dir);
      const double off = sim::normalize_angle(to.th() - self_.body - sim::deg2rad(heard.mid()));
      if (std::fabs(off) > sim::deg2rad(heard.half_width() + slack)) {
        ++refused_;
        continue;
      }
    }
    ++heard_;

    // The sender, said last cycle: its quantization, and a cycle's run since.
    PlayerBelief& mate = mates_[static_cast<std::size_t>(h.unum - 1)];
    const double sender_var = uniform_variance(kSaySenderStep) + max_velocity_variance(type.player_speed_max);
    if (!mate.seen || sender_var < mate.var.pos) {
      if (!mate.seen) {
        mate.vel = {0.0, 0.0};
        mate.var.vel = max_velocity_variance(type.player_speed_max * type.player_decay);
      }
      mate.pos = m->sender;
      mate.var.pos = sender_var;
      mate.var.cov = 0.0;
      mate.seen = true;
      mate.age = 1;
      mate.action = 0;
    }

    // The ball as the sender believed it last cycle, moved on by one step.
    if (!m->has_ball) continue;
    BallBelief told;
    told.pos = m->ball_pos;
    told.vel = m->ball_vel;
    told.var = MotionVariance{m->ball_pos_sigma * m->ball_pos_sigma + uniform_variance(kSayBallPosStep),
                              m->ball_vel_sigma * m->ball_vel_sigma + uniform_variance(kSayBallVelStep), 0.0};
    if (play_.mode != PlayMode::BeforeKickOff) told.predict(sp.ball_decay, sp.ball_rand, sp.ball_speed_max);
    if (ball_.known && !ball_.lost && told.var.pos >= ball_.var.pos) continue;
    ball_.pos = told.pos;
    ball_.vel = told.vel;
    ball_.var = told.var;
    ball_.pos_age = ball_.vel_age = m->ball_age + 1;
    // The bounds the see's gate uses: about two and a half standard deviations.
    ball_.pos_error = 2.5 * told.var.pos_sigma();
    ball_.vel_error = 2.5 * told.var.vel_sigma();
    ball_.known = true;
    ball_.lost = false;
    ball_.surprised = false;
    ball_.heard = true;
  }
}

}  // namespace agents::world_model
