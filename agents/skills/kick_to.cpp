#include "agents/skills/kick_to.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "agents/skills/opponent_reach.hpp"
#include "sim/field.hpp"

namespace agents::skills {
namespace {

/// Reach margin (m) beyond which an opponent no longer lowers a plan's quality.
constexpr double kSafetyCap = 1.0;
/// Quality of a whole unused final push, in metres of reach margin: plans whose last kick
/// has push to spare survive the noise of the earlier kicks with the planned number of kicks.
constexpr double kSlackWeight = 0.5;
/// First speed (m/cycle) a safe plan may give up against a faster unsafe one when the
/// requested speed is out of reach.
constexpr double kSpeedSlack = 0.1;
/// Reach margin of a place when no opponent is given.
constexpr double kNoOpponent = 1.0e9;
/// Relative rounding allowed when a push is compared with the largest one.
constexpr double kTolerance = 1.0e-9;
/// Part of the largest push an intermediate kick leaves unused, so that its power is never
/// clipped and the ball lands exactly on the planned place.
constexpr double kIntermediateSlack = 1.0e-6;

/// Speeds sampled, from ball_speed_max down, when the kick directions are limited.
constexpr int kSpeedSamples = 32;
/// Halvings that refine a sampled speed.
constexpr int kSpeedRefinements = 20;
/// Result of the fastest-speed searches when no speed along the direction is possible.
constexpr double kNoSpeed = -1.0;

/// The fastest speed s in [0, speed_max] along unit `u` with |s·u − v| <= accel (any push
/// direction); kNoSpeed when there is none.
double fastest_along(sim::Vec2 u, sim::Vec2 v, double accel, double speed_max) {
  const double t = u.dot(v);
  const double disc = accel * accel - v.r2() + t * t;
  if (disc < 0.0) return kNoSpeed;
  const double root = std::sqrt(disc);
  const double hi = t + root, lo = t - root;
  if (hi < 0.0 || lo > speed_max) return kNoSpeed;
  return std::min(hi, speed_max);
}

bool on_pitch(sim::Vec2 p) {
  return std::fabs(p.x) <= sim::field::kPitchHalfLength && std::fabs(p.y) <= sim::field::kPitchHalfWidth;
}

}  // namespace

/// What the search knows before it looks at sequences: the kicker's centres, the places
/// around it at cycles 1 and 2 in the caller's frame, their reach margins, and the balls
/// the first kick can put there.
class KickPlanner::Search {
 public:
  Search(const KickArea& area, const Mover& me, const BallState& ball, std::span<const Mover> opponents)
      : area_(area), sp_(area.sp()), me_(me), ball_(ball) {
    for (int k = 0; k <= kMaxKicks; ++k) kicker_[static_cast<std::size_t>(k)] = drifted(me, k);
    const double cb = std::cos(me.body), sb = std::sin(me.body);
    const std::size_t n = area.places().size();
    rel_.resize(n);
    max2_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const KickPlace& place = area.places()[i];
      rel_[i] = {place.rel.x * cb - place.rel.y * sb, place.rel.x * sb + place.rel.y * cb};
      const double m = place.max_accel * (1.0 - kIntermediateSlack);
      max2_[i] = m * m;
    }
    std::vector<ReachDisc> discs(opponents.size());
    for (int c = 0; c < 2; ++c) {
      for (std::size_t o = 0; o < opponents.size(); ++o) discs[o] = reach_disc(sp_, opponents[o], c + 1);
      Cycle& cy = cycle_[static_cast<std::size_t>(c)];
      cy.at.resize(n);
      cy.safety.assign(n, kNoOpponent);
      cy.usable.assign(n, 1);
      const sim::Vec2 centre = kicker_[static_cast<std::size_t>(c + 1)];
      for (std::size_t i = 0; i < n; ++i) {
        const sim::Vec2 p = centre + rel(i);
        cy.at[i] = p;
        if (!on_pitch(p)) cy.usable[i] = 0;
        for (const ReachDisc& d : discs) cy.safety[i] = std::min(cy.safety[i], d.margin(p));
      }
    }
    // The first kick: which places the ball can be put at for cycle 1, and by what velocity.
    rel0_ = ball.pos - me.pos;
    kickable_ = rel0_.r() <= area.kickable_dist();
    if (!kickable_) return;
    for (std::size_t i = 0; i < n; ++i) {
      if (!cycle_[0].usable[i]) continue;
      const sim::Vec2 w = cycle_[0].at[i] - ball.pos;
      if (w.r2() > sp_.ball_speed_max * sp_.ball_speed_max) continue;
      if (!push_ok(rel0_, -1, w - ball.vel)) continue;
      first_.push_back({i, w});
    }
  }

  bool kickable() const { return kickable_; }

  /// The offset of place i from the kicker, in the caller's frame.
  sim::Vec2 rel(std::size_t i) const { return rel_[i]; }

  /// The largest push on a ball at `rel` (place `place`, or -1 for the ball's own place
  /// now) in the direction of `accel`; whether `accel` is within it.
  double max_push(sim::Vec2 r, int place, sim::Vec2 accel) const {
    if (area_.all_directions() && place >= 0) return area_.places()[static_cast<std::size_t>(place)].max_accel;
    const double dir = area_.all_directions() ? me_.body : accel.th();
    return max_kick_accel(sp_, area_.type(), r, me_.body, dir);
  }
  /// Whether an intermediate kick can push a ball at `r` (place `place`) by `accel`.
  bool push_ok(sim::Vec2 r, int place, sim::Vec2 accel) const {
    if (area_.all_directions() && place >= 0) return accel.r2() <= max2_[static_cast<std::size_t>(place)];
    const double m = max_push(r, place, accel) * (1.0 - kIntermediateSlack);
    return accel.r2() <= m * m;
  }

  /// The fastest first speed along `u` a last kick gives a ball at `r` (place `place`, -1
  /// for now) moving at `v`, the ball ending the step clear of the kicker (at `kicker_after`,
  /// from `b`); kNoSpeed when none.
  double fastest(sim::Vec2 u, sim::Vec2 v, sim::Vec2 r, int place, sim::Vec2 b, sim::Vec2 kicker_after) const {
    const double vmax = sp_.ball_speed_max;
    double speed = kNoSpeed;
    if (area_.all_directions()) {
      speed = fastest_along(u, v, max_push(r, place, u), vmax);
    } else {
      // Limited directions: the pushes form sectors; the largest sampled feasible speed, refined.
      const auto feasible = [&](double speed_try) {
        const sim::Vec2 a = u * speed_try - v;
        const double m = max_kick_accel(sp_, area_.type(), r, me_.body, a.th());
        return a.r2() <= m * m;
      };
      const double step = vmax / kSpeedSamples;
      for (int k = kSpeedSamples; k >= 0 && speed < 0.0; --k) {
        if (!feasible(step * k)) continue;
        double lo = step * k, hi = std::min(vmax, lo + step);
        for (int h = 0; h < kSpeedRefinements && k < kSpeedSamples; ++h) {
          const double mid = 0.5 * (lo + hi);
          (feasible(mid) ? lo : hi) = mid;
        }
        speed = lo;
      }
    }
    if (speed < 0.0) return kNoSpeed;
    const double clear = area_.collision_dist() + kBodyClearance;
    return (b + u * speed - kicker_after).r2() >= clear * clear ? speed : kNoSpeed;
  }

  /// Calls f(kicks, first_w, via1, via2, ball_at_last_kick, ball_vel_before_it, rel, place,
  /// kicker_after, safety) for every sequence of `kicks` kicks.
  template <class F>
  void sequences(int kicks, F&& f) const {
    const double decay = sp_.ball_decay;
    const double vmax2 = sp_.ball_speed_max * sp_.ball_speed_max;
    if (kicks == 1) {
      f(1, sim::Vec2{}, sim::Vec2{}, sim::Vec2{}, ball_.pos, ball_.vel, rel0_, -1, kicker_[1], kNoOpponent);
      return;
    }
    for (const First& fk : first_) {
      const sim::Vec2 b1 = cycle_[0].at[fk.place];
      const double s1 = cycle_[0].safety[fk.place];
      if (kicks == 2) {
        f(2, fk.w, b1, sim::Vec2{}, b1, fk.w * decay, rel(fk.place), static_cast<int>(fk.place), kicker_[2], s1);
        continue;
      }
      const sim::Vec2 v1 = fk.w * decay;
      const sim::Vec2 r1 = rel(fk.place);
      const Cycle& c2 = cycle_[1];
      for (std::size_t j = 0; j < c2.at.size(); ++j) {
        if (!c2.usable[j]) continue;
        const sim::Vec2 w2 = c2.at[j] - b1;
        if (w2.r2() > vmax2) continue;
        if (!push_ok(r1, static_cast<int>(fk.place), w2 - v1)) continue;
        f(3, fk.w, b1, c2.at[j], c2.at[j], w2 * decay, rel(j), static_cast<int>(j), kicker_[3],
          std::min(s1, c2.safety[j]));
      }
    }
  }

  const KickArea& area() const { return area_; }
  const sim::ServerParams& sp() const { return sp_; }
  sim::Vec2 rel0() const { return rel0_; }
  const Mover& me() const { return me_; }
  const BallState& ball() const { return ball_; }

 private:
  struct Cycle {
    std::vector<sim::Vec2> at;
    std::vector<double> safety;
    std::vector<char> usable;
  };
  struct First {
    std::size_t place;
    sim::Vec2 w;  ///< the ball's velocity right after the first kick
  };
  const KickArea& area_;
  const sim::ServerParams& sp_;
  const Mover me_;
  const BallState ball_;
  std::vector<sim::Vec2> rel_;  ///< each place's offset from the kicker, in the caller's frame
  std::vector<double> max2_;    ///< each place's largest intermediate push, squared
  std::array<sim::Vec2, kMaxKicks + 1> kicker_{};
  std::array<Cycle, 2> cycle_;
  sim::Vec2 rel0_;
  bool kickable_ = false;
  std::vector<First> first_;
};

namespace {

/// One sequence as the choice compares them.
struct Candidate {
  bool valid = false;
  int kicks = 0;
  sim::Vec2 first_w;  ///< the ball's velocity after the first kick (several kicks)
  sim::Vec2 vel;      ///< after the last kick
  std::array<sim::Vec2, kMaxKicks - 1> via{};
  double safety = 0.0;
  double quality = 0.0;
};

/// Better among sequences that reach the speed: safe ones first, then fewer kicks, then
/// quality; among unsafe ones the safest.
bool better_reaching(const Candidate& a, const Candidate& b) {
  if (!b.valid) return true;
  const bool sa = a.safety >= 0.0, sb = b.safety >= 0.0;
  if (sa != sb) return sa;
  if (sa) {
    if (a.kicks != b.kicks) return a.kicks < b.kicks;
    return a.quality > b.quality;
  }
  if (a.safety != b.safety) return a.safety > b.safety;
  return a.kicks < b.kicks;
}

/// Better among sequences that fall short: faster, then fewer kicks.
bool faster(const Candidate& a, const Candidate& b) {
  if (!b.valid) return true;
  const double sa = a.vel.r(), sb = b.vel.r();
  if (sa != sb) return sa > sb;
  return a.kicks < b.kicks;
}

KickPlan to_plan(const KickPlanner::Search& s, const Candidate& c, bool reached) {
  KickPlan plan;
  plan.kicks = c.kicks;
  plan.ball_vel = c.vel;
  plan.speed = c.vel.r();
  plan.reached = reached;
  plan.via = c.via;
  plan.safety = c.safety;
  const sim::Vec2 accel = (c.kicks == 1 ? c.vel : c.first_w) - s.ball().vel;
  const auto cmd = kick_for_accel(s.sp(), s.area().type(), s.rel0(), s.me().body, accel);
  plan.first = cmd ? *cmd : sim::Command::kick(0.0, 0.0);
  return plan;
}

}  // namespace

sim::Vec2 KickTarget::unit_from(sim::Vec2 from) const {
  if (!is_point) return sim::Vec2::polar(1.0, dir);
  const sim::Vec2 d = point - from;
  return d.is_zero() ? sim::Vec2{1.0, 0.0} : d.normalized(1.0);
}

KickPlanner::KickPlanner(const KickArea& area, const Mover& me, const BallState& ball,
                         std::span<const Mover> opponents)
    : search_(std::make_unique<const Search>(area, me, ball, opponents)) {}
KickPlanner::~KickPlanner() = default;
KickPlanner::KickPlanner(KickPlanner&&) noexcept = default;
KickPlanner& KickPlanner::operator=(KickPlanner&&) noexcept = default;

bool KickPlanner::kickable() const { return search_->kickable(); }

KickPlan KickPlanner::plan(const KickTarget& target, double speed, int max_kicks) const {
  const Search& s = *search_;
  if (!s.kickable()) return {};
  const KickArea& area = s.area();
  const BallState& ball = s.ball();
  const sim::ServerParams& sp = area.sp();
  const double wanted = std::clamp(speed, 0.0, sp.ball_speed_max);
  const bool possible = speed <= sp.ball_speed_max;
  const double clear_dist = area.collision_dist() + kBodyClearance;
  const sim::Vec2 fixed_dir = target.unit_from(ball.pos);  // the direction, when not a point
  const auto unit = [&](sim::Vec2 b) { return target.is_point ? target.unit_from(b) : fixed_dir; };

  Candidate reaching, shortfall_safe, shortfall_any;
  for (int kicks = 1; kicks <= std::clamp(max_kicks, 1, kMaxKicks); ++kicks) {
    // A safe sequence of fewer kicks is never beaten by a longer one.
    if (reaching.valid && reaching.safety >= 0.0) break;
    s.sequences(kicks, [&](int n, sim::Vec2 w1, sim::Vec2 via1, sim::Vec2 via2, sim::Vec2 b, sim::Vec2 v, sim::Vec2 r,
                           int place, sim::Vec2 kicker_after, double safety) {
      const sim::Vec2 u = unit(b);
      const auto candidate = [&](sim::Vec2 vel, double quality) {
        Candidate c;
        c.valid = true;
        c.kicks = n;
        c.first_w = w1;
        c.via = {via1, via2};
        c.safety = safety;
        c.vel = vel;
        c.quality = quality;
        return c;
      };
      // The requested velocity, if this last kick can give it without the ball hitting the kicker.
      const sim::Vec2 wanted_vel = u * wanted;
      const sim::Vec2 push = wanted_vel - v;
      const double max_push = s.max_push(r, place, push);
      if (possible && push.r2() <= max_push * max_push * (1.0 + kTolerance) &&
          (b + wanted_vel - kicker_after).r2() >= clear_dist * clear_dist) {
        // Only a safe sequence can beat a safe one, and only with as few kicks.
        if (reaching.valid && reaching.safety >= 0.0 && (safety < 0.0 || n > reaching.kicks)) return;
        const double slack = max_push > 0.0 ? 1.0 - push.r() / max_push : 0.0;
        const Candidate c = candidate(wanted_vel, std::min(safety, kSafetyCap) + kSlackWeight * slack);
        if (better_reaching(c, reaching)) reaching = c;
        return;
      }
      if (reaching.valid) return;
      const double fastest = s.fastest(u, v, r, place, b, kicker_after);
      if (fastest < 0.0) return;
      const Candidate c = candidate(u * fastest, 0.0);
      if (safety >= 0.0 && faster(c, shortfall_safe)) shortfall_safe = c;
      if (faster(c, shortfall_any)) shortfall_any = c;
    });
  }
  if (reaching.valid) return to_plan(s, reaching, true);
  if (!shortfall_any.valid) return {};
  const bool safe_enough = shortfall_safe.valid && shortfall_safe.vel.r() >= shortfall_any.vel.r() - kSpeedSlack;
  return to_plan(s, safe_enough ? shortfall_safe : shortfall_any, false);
}

std::array<double, kMaxKicks> KickPlanner::max_speeds(const KickTarget& target) const {
  std::array<double, kMaxKicks> best{};
  const Search& s = *search_;
  if (!s.kickable()) return best;
  const sim::Vec2 fixed_dir = target.unit_from(s.ball().pos);  // the direction, when not a point
  for (int kicks = 1; kicks <= kMaxKicks; ++kicks) {
    double& out = best[static_cast<std::size_t>(kicks - 1)];
    if (kicks > 1) out = best[static_cast<std::size_t>(kicks - 2)];
    s.sequences(kicks, [&](int, sim::Vec2, sim::Vec2, sim::Vec2, sim::Vec2 b, sim::Vec2 v, sim::Vec2 r, int place,
                           sim::Vec2 kicker_after, double safety) {
      if (safety < 0.0) return;
      const sim::Vec2 u = target.is_point ? target.unit_from(b) : fixed_dir;
      out = std::max(out, s.fastest(u, v, r, place, b, kicker_after));
    });
  }
  return best;
}

KickPlan kick_to(const KickArea& area, const Mover& me, const BallState& ball, const KickTarget& target, double speed,
                 std::span<const Mover> opponents, int max_kicks) {
  return KickPlanner(area, me, ball, opponents).plan(target, speed, max_kicks);
}

std::array<double, kMaxKicks> max_kick_speeds(const KickArea& area, const Mover& me, const BallState& ball,
                                              const KickTarget& target, std::span<const Mover> opponents) {
  return KickPlanner(area, me, ball, opponents).max_speeds(target);
}

}  // namespace agents::skills
