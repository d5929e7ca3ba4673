// The see message as rcssserver 19.0.0 builds it (src/visualsenderplayer.cpp): landmarks, the
// ball, players, lines; quantized or Gaussian distances; change terms; random name choices.
// Everything is written into a reserved vector of plain structs: no strings, no allocation per
// object. The arithmetic follows the server's expression order, because printed values (and
// their signed zeros) depend on it.
#include "sim/see.hpp"

#include <algorithm>
#include <cmath>

#include "sim/field.hpp"
#include "sim/landmarks.hpp"
#include "sim/perceive.hpp"

namespace sim {
namespace {

/// rcss quantize_step_dir, the step of the direction change; not a registered parameter in 19.0.0.
constexpr double kDirQStep = 0.1;
/// The most entries a see can hold: 55 landmarks, the ball, 21 other players, 2 lines.
constexpr std::size_t kMaxSeeObjects = kNumLandmarks + 1 + (kNumPlayers - 1) + 2;

/// The observation lengths that decide what an entry carries (spec §8.3).
struct Lengths {
  double unum_far, unum_too_far;   ///< the player's number
  double team_far, team_too_far;   ///< the player's team
  double ball_far, ball_too_far;   ///< the ball's change terms
  double flag_far, flag_too_far;   ///< a landmark's change terms
  double player_max, ball_max, flag_max;  ///< beyond these an object is not in view
  double point_too_far;            ///< scale of the pointing noise
};

Lengths lengths_for(const PlayerType& t, int version) {
  Lengths l{t.unum_far_length,
            t.unum_too_far_length,
            t.team_far_length,
            t.team_too_far_length,
            t.ball_vel_far_length,
            t.ball_vel_too_far_length,
            t.flag_chg_far_length,
            t.flag_chg_too_far_length,
            t.player_max_observation_length,
            t.ball_max_observation_length,
            t.flag_max_observation_length,
            t.team_too_far_length};
  if (version < 18) {
    // Older clients get the server's fixed lengths: unum 20/40 (also used for the ball and the
    // flags' change terms) and team 40/60.
    l.unum_far = l.ball_far = l.flag_far = 20.0;
    l.unum_too_far = l.ball_too_far = l.flag_too_far = 40.0;
    l.team_far = 40.0;
    l.team_too_far = 60.0;
  }
  return l;
}

/// The probability of leaving something out at noisy distance n: (n - far) / (too_far - far).
double drop_probability(double n, double far, double too_far) { return (n - far) / (too_far - far); }

/// Everything about the observer that every entry needs, computed once per see.
struct Observer {
  Vec2 pos, vel;
  double body = 0.0, neck = 0.0;  ///< committed angles
  double half_angle = 0.0;        ///< half the view cone (rad)
  int version = 19;
  bool high = true;
  bool gaussian = false;
  Vec2 focus;                     ///< focus point (v18+), else the own position
  bool focus_at_self = true;      ///< focus == pos exactly: the focus distance is the distance
  double qstep = 0.1, qstep_l = 0.01, visible_distance = 3.0;
  double dist_noise = 0.0, focus_noise = 0.0, land_dist_noise = 0.0, land_focus_noise = 0.0;
  Lengths len{};
  // A cheap pre-test that proves an object lies outside the view cone, so that atan2 is only
  // computed where the exact test can go either way: the head direction as a unit vector and
  // the cosine of half the cone widened by a margin far above the rounding of either test.
  Vec2 head_unit;
  double cos_limit = -2.0;  ///< -2: no pre-test (cone of 360 degrees or more)
};

/// The pre-test's margin (rad): the exact angle and the dot product differ by ~1e-15.
constexpr double kConeMargin = 1.0e-6;

/// True when the object is certainly neither in view nor close; the exact tests decide the rest.
bool surely_unseen(const Observer& o, Vec2 rel, double d, double max_length) {
  if (d <= o.visible_distance) return false;
  return d >= max_length || rel.x * o.head_unit.x + rel.y * o.head_unit.y < o.cos_limit * d;
}

/// The view cone in degrees (spec §4.9): synch-see 2V/3, 4V/3, 2V; classic V/2, V, 2V.
double view_angle_deg(const Player& p, double v) {
  switch (p.view_width) {
    case ViewWidth::Narrow: return p.synch_see ? v * 2.0 / 3.0 : v * 0.5;
    case ViewWidth::Normal: return p.synch_see ? v * 4.0 / 3.0 : v;
    case ViewWidth::Wide: break;
  }
  return v * 2.0;
}

Observer make_observer(const Simulator& sim, const Player& self) {
  const ServerParams& sp = sim.sp();
  const PlayerType& type = sim.type_of(self);
  Observer o;
  o.pos = self.pos;
  o.vel = self.vel;
  o.body = self.body;
  o.neck = self.neck;
  o.half_angle = deg2rad(view_angle_deg(self, sp.visible_angle)) * 0.5;
  o.version = self.version;
  o.high = self.view_high;
  o.gaussian = self.gaussian_see;
  o.focus = self.pos;
  if (self.version >= 18 && self.focus_dist != 0.0) {
    o.focus = self.pos + Vec2::polar(self.focus_dist, self.body + self.neck + self.focus_dir);
    o.focus_at_self = o.focus == self.pos;
  }
  o.qstep = sp.quantize_step;
  o.qstep_l = sp.quantize_step_l;
  o.visible_distance = sp.visible_distance;
  o.dist_noise = type.dist_noise_rate;
  o.focus_noise = type.focus_dist_noise_rate;
  o.land_dist_noise = type.land_dist_noise_rate;
  o.land_focus_noise = type.land_focus_dist_noise_rate;
  o.len = lengths_for(type, self.version);
  o.head_unit = Vec2::polar(1.0, self.body + self.neck);
  if (o.half_angle + kConeMargin < kPi) o.cos_limit = std::cos(o.half_angle + kConeMargin);
  return o;
}

/// Degrees as the protocol prints them: rounded from v7, truncated before (spec §8.2).
int to_deg(double rad, int version) {
  const double deg = rad2deg(rad);
  return version >= 7 ? static_cast<int>(std::rint(deg)) : static_cast<int>(deg);
}

/// The true distance of a relative position, as rcss's PVector::distance computes it.
double length(Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }

/// The direction of a relative position seen from the head: rcss angleFromBody, then the neck.
double head_dir(const Observer& o, Vec2 rel) { return normalize_angle(normalize_angle(rel.th() - o.body) - o.neck); }

/// The noisy distance n of an object at true distance d (spec §8.4).
double noisy_distance(const Observer& o, Rng& rng, double d, Vec2 obj_pos, bool landmark) {
  const double f = o.focus_at_self ? d : length(obj_pos - o.focus);
  if (o.gaussian) {
    const double rate = landmark ? o.land_dist_noise : o.dist_noise;
    const double focus_rate = landmark ? o.land_focus_noise : o.focus_noise;
    return std::max(0.0, rng.normal(d, d * rate + f * focus_rate));
  }
  return quantized_see_distance(d, f, landmark ? o.qstep_l : o.qstep);
}

/// DCHG and DIRCHG (spec §8.5), rcss calcVel of the active observation model.
void set_change(const Observer& o, Vec2 obj_vel, Vec2 rel, double d, double n, SeenObject& e) {
  e.has_change = true;
  if (d == 0.0) {
    e.dist_change = 0.0;
    e.dir_change = 0.0;
    return;
  }
  const Vec2 dv = obj_vel - o.vel;
  const Vec2 unit{rel.x / d, rel.y / d};
  double dist_chg = dv.x * unit.x + dv.y * unit.y;
  double dir_chg = dv.y * unit.x - dv.x * unit.y;
  dir_chg /= d;
  dir_chg = rad2deg(dir_chg);
  // The exact-zero test also catches -0, so DIRCHG never prints -0; DCHG keeps its sign.
  e.dir_change = dir_chg == 0.0 ? 0.0 : quantize(dir_chg, kDirQStep);
  if (o.gaussian) {
    dist_chg *= n / d;
    e.dist_change = quantize(dist_chg, 0.01);
  } else {
    e.dist_change = n * quantize(dist_chg / d, 0.02);
  }
}

void add_landmark(const Observer& o, Rng& rng, int id, See& out) {
  const Landmark& lm = landmarks()[static_cast<std::size_t>(id)];
  if (lm.min_version > o.version) return;
  const Vec2 rel = lm.pos - o.pos;
  const double d = length(rel);
  if (surely_unseen(o, rel, d, o.len.flag_max)) return;
  const double a = head_dir(o, rel);
  const bool in_view = std::fabs(a) < o.half_angle && d < o.len.flag_max;
  if (!in_view && !(d <= o.visible_distance)) return;
  SeenObject& e = out.objects.emplace_back();
  e.kind = lm.goal ? SeenKind::Goal : SeenKind::Flag;
  e.id = id;
  e.close = !in_view;
  e.dir = to_deg(a, o.version);
  if (!o.high) {
    e.has_dist = false;
    return;
  }
  const double n = noisy_distance(o, rng, d, lm.pos, /*landmark=*/true);
  e.dist = n;
  if (in_view && !rng.bernoulli(drop_probability(n, o.len.flag_far, o.len.flag_too_far)))
    set_change(o, Vec2{0.0, 0.0}, rel, d, n, e);
}

void add_ball(const Observer& o, Rng& rng, const Ball& ball, See& out) {
  const Vec2 rel = ball.pos - o.pos;
  const double d = length(rel);
  if (surely_unseen(o, rel, d, o.len.ball_max)) return;
  const double a = head_dir(o, rel);
  const bool in_view = std::fabs(a) < o.half_angle && d < o.len.ball_max;
  if (!in_view && !(d <= o.visible_distance)) return;
  SeenObject& e = out.objects.emplace_back();
  e.kind = SeenKind::Ball;
  e.close = !in_view;
  e.dir = to_deg(a, o.version);
  if (!o.high) {
    e.has_dist = false;
    return;
  }
  const double n = noisy_distance(o, rng, d, ball.pos, /*landmark=*/false);
  e.dist = n;
  if (in_view && !rng.bernoulli(drop_probability(n, o.len.ball_far, o.len.ball_too_far)))
    set_change(o, ball.vel, rel, d, n, e);
}

/// The pointing direction others see (spec §8.5): the arm's direction from the other's head,
/// turned into the observer's head frame, with Gaussian noise growing with distance.
int point_dir(const Observer& o, Rng& rng, const Player& other, double d) {
  const double other_head = other.body + other.neck;
  double dir = normalize_angle((other.arm_target - other.pos).th() - other_head);
  dir += other.neck + other.body - o.body - o.neck;
  double sigma = d / o.len.point_too_far;
  sigma = std::pow(sigma, 4);
  const double min_noise = deg2rad(2.5) * 0.5;
  sigma *= kPi - min_noise;
  sigma += min_noise;
  return to_deg(normalize_angle(rng.normal(dir, sigma)), o.version);
}

void add_player(const Observer& o, Rng& rng, const Player& other, int point_to_duration, See& out) {
  const Vec2 rel = other.pos - o.pos;
  const double d = length(rel);
  if (surely_unseen(o, rel, d, o.len.player_max)) return;
  const double a = head_dir(o, rel);
  const bool in_view = std::fabs(a) < o.half_angle && d < o.len.player_max;
  if (!in_view && !(d <= o.visible_distance)) return;
  SeenObject& e = out.objects.emplace_back();
  e.kind = SeenKind::Player;
  e.close = !in_view;
  e.dir = to_deg(a, o.version);
  e.has_dist = o.high;
  // The name needs the noisy distance in both qualities (low quality prints no distance).
  const double n = (o.high || in_view) ? noisy_distance(o, rng, d, other.pos, /*landmark=*/false) : 0.0;
  if (o.high) e.dist = n;
  if (!in_view) return;
  if (rng.bernoulli(drop_probability(n, o.len.team_far, o.len.team_too_far))) return;  // ((p) n DIR)
  e.team_known = true;
  e.team = other.side;
  const bool with_unum = !rng.bernoulli(drop_probability(n, o.len.unum_far, o.len.unum_too_far));
  if (with_unum) {
    e.unum = other.unum;
    e.goalie = other.goalie;
  }
  if (!o.high) return;  // low quality: (name DIR) only
  if (with_unum) {
    set_change(o, other.vel, rel, d, n, e);
    if (o.version >= 4) {
      e.has_body_head = true;
      e.body_dir = to_deg(normalize_angle(other.body - o.body - o.neck), o.version);
      e.head_dir = to_deg(normalize_angle(other.neck + other.body - o.body - o.neck), o.version);
    }
  }
  if (o.version >= 8 && other.arm_timer < point_to_duration) {
    e.pointing = true;
    e.point_dir = point_dir(o, rng, other, d);
  }
  if (o.version >= 8 && other.tackle_cycles > 0) {
    e.action = 't';
  } else if (o.version >= 13 && (other.state & (KICK | KICK_FAULT)) != 0) {
    e.action = 'k';
  }
}

/// One line (spec §8.6); false when it is not seen.
bool add_line(const Observer& o, int id, See& out) {
  const FieldLine& line = field_lines()[static_cast<std::size_t>(id)];
  double normal = 0.0, offset = 0.0;
  switch (id) {
    case 0:  // l: faces -x, or +x from behind it
      normal = o.pos.x < line.coord ? 0.0 : kPi;
      offset = line.coord - o.pos.x;
      break;
    case 1:
      normal = o.pos.x > line.coord ? kPi : 0.0;
      offset = line.coord - o.pos.x;
      break;
    case 2:
      normal = o.pos.y < line.coord ? kPi * 0.5 : -kPi * 0.5;
      offset = line.coord - o.pos.y;
      break;
    default:
      normal = o.pos.y > line.coord ? -kPi * 0.5 : kPi * 0.5;
      offset = line.coord - o.pos.y;
      break;
  }
  const double sight = normalize_angle(normal - o.body - o.neck);
  if (std::fabs(sight) >= kPi * 0.5) return false;
  double cross = offset * std::tan(sight);
  double limit = field::kPitchHalfLength;
  if (line.vertical) {
    cross = o.pos.y - cross;
    limit = field::kPitchHalfWidth;
  } else {
    cross += o.pos.x;
  }
  if (cross < -limit || cross > limit) return false;
  SeenObject& e = out.objects.emplace_back();
  e.kind = SeenKind::Line;
  e.id = id;
  e.dir = to_deg(sight > 0 ? sight - kPi * 0.5 : sight + kPi * 0.5, o.version);
  if (o.high) {
    e.dist = quantize(std::exp(quantize(std::log(std::fabs(offset / std::cos(sight)) + kEps), o.qstep_l)), 0.1);
  } else {
    e.has_dist = false;
  }
  return true;
}

}  // namespace

int see_interval(const Player& p) {
  if (p.synch_see) {
    switch (p.view_width) {
      case ViewWidth::Narrow: return 1;
      case ViewWidth::Normal: return 2;
      case ViewWidth::Wide: return 3;
    }
    return 2;
  }
  int interval = p.view_width == ViewWidth::Narrow ? 2 : p.view_width == ViewWidth::Normal ? 4 : 8;
  if (!p.view_high) interval /= 2;
  return interval;
}

bool see_try(Player& p) {
  ++p.see_counter;
  if (p.see_counter < see_interval(p)) return false;
  p.see_counter = 0;
  return true;
}

ClassicSeeTries classic_see_tries(int phase) {
  // Tries at 0, 40, 80 | 120, 150, 190 | 230, 270 ms; the commands are read at +60 ms.
  switch (((phase % 3) + 3) % 3) {
    case 0: return {2, 1};  // +0, +40 | +80
    case 1: return {2, 1};  // +20, +50 | +90
    default: return {1, 1};  // +30 | +70
  }
}

int classic_see_phase(const World& world) {
  // time + stoppage counts the steps (time stands still in stoppage modes, where stoppage
  // counts them); it only jumps back when time resumes, a one-cycle glitch of the grid.
  return (world.time + world.stoppage) % 3;
}

double quantized_see_distance(double dist, double focus_dist, double qstep) {
  const double quant_dist = std::exp(quantize(std::log(dist + kEps), qstep));
  const double quant_focus =
      focus_dist == dist ? quant_dist : std::exp(quantize(std::log(focus_dist + kEps), qstep));
  const double observed = std::max(0.0, dist - ((focus_dist - quant_focus) + (dist - quant_dist)) / 2.0);
  return quantize(observed, 0.1);
}

void build_see(const Simulator& sim, int slot, Rng& see_rng, See& out) {
  const World& w = sim.world();
  const Player& self = w.at(slot);
  const Observer o = make_observer(sim, self);
  out.time = w.time;
  out.objects.clear();
  out.objects.reserve(kMaxSeeObjects);

  for (int i = 0; i < kNumLandmarks; ++i) add_landmark(o, see_rng, i, out);
  add_ball(o, see_rng, w.ball, out);
  const int point_to_duration = sim.sp().point_to_duration;
  for (int i = 0; i < kNumPlayers; ++i) {
    const Player& other = w.at(i);
    if (i == slot || !other.enabled) continue;
    add_player(o, see_rng, other, point_to_duration, out);
  }
  // At most one line strictly inside the pitch, two outside it (corners).
  const bool inside = std::fabs(o.pos.x) < field::kPitchHalfLength && std::fabs(o.pos.y) < field::kPitchHalfWidth;
  const int max_lines = inside ? 1 : 2;
  int lines = 0;
  for (int i = 0; i < kNumFieldLines && lines < max_lines; ++i)
    if (add_line(o, i, out)) ++lines;
}

bool make_see_into(Simulator& sim, int slot, Rng& see_rng, See& out) {
  Player& p = sim.world().at(slot);
  if (!p.enabled) return false;
  const int tries = p.synch_see ? 1 : classic_see_tries(classic_see_phase(sim.world())).after_step;
  bool due = false;
  for (int i = 0; i < tries; ++i) due = see_try(p) || due;
  if (due) build_see(sim, slot, see_rng, out);
  return due;
}

bool make_classic_see_after_commands(Simulator& sim, int slot, Rng& see_rng, See& out) {
  Player& p = sim.world().at(slot);
  if (!p.enabled || p.synch_see) return false;
  const int tries = classic_see_tries(classic_see_phase(sim.world())).after_commands;
  bool due = false;
  for (int i = 0; i < tries; ++i) due = see_try(p) || due;
  if (due) build_see(sim, slot, see_rng, out);
  return due;
}

std::optional<See> make_see(Simulator& sim, int slot, Rng& see_rng) {
  See see;
  if (!make_see_into(sim, slot, see_rng, see)) return std::nullopt;
  return see;
}

}  // namespace sim
