#include "tools/races/races.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "agents/maxq/race.hpp"
#include "agents/maxq/soccer_domain.hpp"
#include "agents/skills/intercept_table.hpp"
#include "agents/skills/kick_to.hpp"
#include "agents/skills/nav_to.hpp"
#include "sim/field.hpp"
#include "sim/rng.hpp"
#include "sim/simulator.hpp"

namespace pitch {
namespace {

namespace maxq = agents::maxq;
namespace skills = agents::skills;
namespace field = sim::field;
using sim::Vec2;

constexpr int kKicker = 0;                     // left 1
constexpr int kReceiver = 1;                   // left 2
constexpr int kFirstOpponent = sim::kTeamSize;  // right 1, 2, 3
constexpr int kMaxOpponents = 3;
/// Kick commands after which a ball still at the kicker's feet is given up.
constexpr int kMaxKickCycles = 3;
/// The situations' own stream (the simulator's noise draws from its Physics stream).
constexpr std::uint64_t kSituationStream = 0x726163657300ull;
/// Where the ball and the unused opponents wait while players are placed (off the pitch).
constexpr Vec2 kBallAside{0.0, 60.0};

/// One player of a drawn situation.
struct Placed {
  Vec2 pos;
  double body_deg = 0.0;
  int type = 0;
};

struct Situation {
  Placed kicker, receiver;
  std::array<Placed, kMaxOpponents> opponents{};
  int n_opponents = 0;
  Vec2 ball;
  int lead = 0;
};

bool on_pitch(Vec2 p, double inset) {
  return std::fabs(p.x) <= field::kPitchHalfLength - inset && std::fabs(p.y) <= field::kPitchHalfWidth - inset;
}
bool off_pitch(Vec2 p) {
  return std::fabs(p.x) > field::kPitchHalfLength || std::fabs(p.y) > field::kPitchHalfWidth;
}

Vec2 polar(sim::Rng& rng, double r_lo, double r_hi) {
  return Vec2::polar(rng.drand(r_lo, r_hi), rng.drand(-sim::kPi, sim::kPi));
}

/// The stadium: kicker and receiver on the left, three opponents on the right, no referee
/// (the race judges the ball's end itself), play_on, every noise as the server has it.
class Stadium {
 public:
  explicit Stadium(std::uint64_t seed) {
    sim::SimulatorOptions o;
    o.referee_enabled = false;
    sim_ = std::make_unique<sim::Simulator>(sim::Params{}, seed, o);
    sim_->connect(sim::Side::Left, 1, false);
    sim_->connect(sim::Side::Left, 2, false);
    for (int u = 1; u <= kMaxOpponents; ++u) sim_->connect(sim::Side::Right, u, false);
    sim_->trainer_change_mode(sim::PlayMode::PlayOn);
    for (const sim::PlayerType& t : sim_->types()) areas_.emplace_back(sim_->sp(), t);
  }

  sim::Simulator& sim() { return *sim_; }
  const sim::ServerParams& sp() const { return sim_->sp(); }
  const sim::PlayerType& type(int t) const { return sim_->types()[static_cast<std::size_t>(t)]; }
  int type_count() const { return static_cast<int>(sim_->types().size()); }
  const sim::Player& player(int slot) const { return sim_->world().at(slot); }
  const sim::Ball& ball() const { return sim_->world().ball; }
  const skills::KickArea& area(int slot) const { return areas_[static_cast<std::size_t>(player(slot).type)]; }

  void place(const Situation& s) {
    sim_->trainer_move_ball(kBallAside, {});
    auto put = [&](int slot, const Placed& p) {
      sim_->set_player_type(slot, p.type);
      sim_->trainer_move_player(slot, p.pos, p.body_deg, Vec2{});
    };
    put(kKicker, s.kicker);
    put(kReceiver, s.receiver);
    for (int k = 0; k < kMaxOpponents; ++k) {
      if (k < s.n_opponents)
        put(kFirstOpponent + k, s.opponents[static_cast<std::size_t>(k)]);
      else
        sim_->trainer_move_player(kFirstOpponent + k, {-45.0 + 10.0 * k, 50.0}, 0.0, Vec2{});
    }
    sim_->trainer_move_ball(s.ball, {});
    for (sim::Player& p : sim_->world().players) p.collided_ball = p.collided_player = false;
  }

  bool kickable(int slot) const {
    const double area = type(player(slot).type).kickable_area(sp().ball_size);
    return (ball().pos - player(slot).pos).r2() <= area * area;
  }

  skills::Mover mover(int slot) const {
    const sim::Player& p = player(slot);
    skills::Mover m;
    m.pos = p.pos;
    m.vel = p.vel;
    m.body = p.body;
    m.type = &type(p.type);
    m.stamina = p.stamina;
    m.effort = p.effort;
    m.recovery = p.recovery;
    m.capacity = p.capacity;
    m.goalie = p.goalie;
    return m;
  }

 private:
  std::unique_ptr<sim::Simulator> sim_;
  std::vector<skills::KickArea> areas_;
};

int draw_type(sim::Rng& rng, int n_types, double hetero_share) {
  if (n_types <= 1 || !rng.bernoulli(hetero_share)) return 0;
  return 1 + rng.irand(n_types - 1);
}

/// Kicker, ball, receiver and lead; the opponents come after the pass's target is known.
Situation draw_pass(sim::Rng& rng, const Stadium& st, double hetero_share) {
  Situation s;
  s.kicker.type = draw_type(rng, st.type_count(), hetero_share);
  s.receiver.type = draw_type(rng, st.type_count(), hetero_share);
  s.kicker.pos = {rng.drand(-45.0, 45.0), rng.drand(-30.0, 30.0)};
  s.kicker.body_deg = rng.drand(-180.0, 180.0);
  const sim::PlayerType& kt = st.type(s.kicker.type);
  const double body = kt.player_size + st.sp().ball_size + 0.1;
  s.ball = s.kicker.pos + polar(rng, body, kt.kickable_area(st.sp().ball_size) - 0.15);
  do {
    s.receiver.pos = s.kicker.pos + polar(rng, 5.0, 32.0);
  } while (!on_pitch(s.receiver.pos, 1.0));
  s.receiver.body_deg = rng.drand(-180.0, 180.0);
  s.lead = rng.irand(maxq::kLeads);
  return s;
}

/// 1–3 opponents around the pass from the ball to `target`: on or beside its line, around
/// the target, or anywhere near the ball, at least 2 m from the ball and 1.2 m from each
/// other player.
void draw_opponents(sim::Rng& rng, const Stadium& st, double hetero_share, Vec2 target, Situation& s) {
  const int wanted = 1 + rng.irand(kMaxOpponents);
  const Vec2 line = target - s.ball;
  const Vec2 across = Vec2{-line.y, line.x}.normalized(1.0);
  std::vector<Vec2> taken = {s.kicker.pos, s.receiver.pos};
  s.n_opponents = 0;
  for (int k = 0; k < wanted; ++k) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      Vec2 q;
      switch (rng.irand(3)) {
        case 0: q = s.ball + line * rng.drand(0.05, 1.3) + across * rng.drand(-10.0, 10.0); break;
        case 1: q = target + polar(rng, 1.0, 15.0); break;
        default: q = s.ball + polar(rng, 3.0, 30.0); break;
      }
      const bool clear = std::all_of(taken.begin(), taken.end(), [&](Vec2 o) { return (q - o).r() >= 1.2; });
      if (!on_pitch(q, 0.5) || (q - s.ball).r() < 2.0 || !clear) continue;
      Placed& o = s.opponents[static_cast<std::size_t>(s.n_opponents++)];
      o.pos = q;
      o.body_deg = rng.drand(-180.0, 180.0);
      o.type = draw_type(rng, st.type_count(), hetero_share);
      taken.push_back(q);
      break;
    }
  }
}

/// The pass's model from the stadium's true state, as a `maxq` kicker with everyone in
/// sight (age 0) plans it.
maxq::Macro pass_model(maxq::SoccerDomain& domain, const Stadium& st, int n_opponents, int lead) {
  const sim::ServerParams& sp = st.sp();
  maxq::DomainSetup setup;
  setup.sp = &sp;
  maxq::SoccerState s;
  auto add = [&](int slot, bool opponent) {
    const sim::Player& p = st.player(slot);
    setup.players[static_cast<std::size_t>(slot)] = maxq::player_info(st.type(p.type), p.goalie, opponent, 0, sp);
    s.pos[static_cast<std::size_t>(slot)] = p.pos;
  };
  add(kKicker, false);
  add(kReceiver, false);
  for (int k = 0; k < n_opponents; ++k) add(kFirstOpponent + k, true);
  s.ball = st.ball().pos;
  s.holder = s.actor = kKicker;
  s.phase = maxq::Phase::Ours;
  s.key = maxq::SoccerDomain::hash(s);
  domain.begin(setup);
  return domain.macro(s, maxq::kPassBase + kReceiver * maxq::kLeads + lead);
}

/// Who has the ball now, if anyone (the ball off the pitch first, as the model's path ends).
std::optional<PassEnd> judge(const Stadium& st, int n_opponents) {
  if (off_pitch(st.ball().pos)) return PassEnd::Out;
  const bool ours = st.kickable(kReceiver);
  bool theirs = false;
  for (int k = 0; k < n_opponents; ++k) theirs = theirs || st.kickable(kFirstOpponent + k);
  if (ours && theirs) return PassEnd::Tie;
  if (ours) return PassEnd::Received;
  if (theirs) return PassEnd::Taken;
  return std::nullopt;
}

/// Kicks and races one placed pass; nullopt when the ball never left the kicker.
std::optional<SimulatedPass> race(Stadium& st, const maxq::Macro& m, int n_opponents, skills::InterceptTable& table) {
  sim::Simulator& sim = st.sim();
  const sim::ServerParams& sp = st.sp();
  SimulatedPass pass;
  pass.advantage = m.advantage;
  pass.p = m.p;
  pass.opponents = n_opponents;
  // The kick, as maxq_play's carry_out sends it (Context::kick_to with max_speed(target, 2)),
  // planned again every cycle until the ball has left the kicker; the others wait for it.
  std::vector<skills::Mover> opponents;
  while (st.kickable(kKicker)) {
    if (pass.kicks == kMaxKickCycles) return std::nullopt;
    opponents.clear();
    for (int k = 0; k < n_opponents; ++k) opponents.push_back(st.mover(kFirstOpponent + k));
    const skills::Mover me = st.mover(kKicker);
    const skills::BallState ball{st.ball().pos, st.ball().vel};
    const skills::KickTarget target = skills::KickTarget::at(m.target);
    const auto speeds = skills::max_kick_speeds(st.area(kKicker), me, ball, target, opponents);
    const skills::KickPlan plan =
        skills::kick_to(st.area(kKicker), me, ball, target, std::min(m.speed, speeds[1]), opponents);
    if (plan.kicks == 0) return std::nullopt;
    sim.execute(kKicker, plan.first);
    sim.step();
    ++pass.kicks;
    ++pass.cycles;
    if (const auto end = judge(st, n_opponents); end && *end != PassEnd::Received) {
      pass.end = *end;
      return pass;
    }
  }
  // The race: the receiver and the opponents run their interceptions (Context::intercept)
  // from the true state every cycle.
  std::array<skills::TablePlayer, 1 + kMaxOpponents> players{};
  skills::DashPolicy policy;
  policy.power = sp.max_dash_power;
  for (int c = 0;; ++c) {
    if (const auto end = judge(st, n_opponents)) {
      pass.end = *end;
      return pass;
    }
    if (c == kMaxRaceCycles) {
      pass.end = PassEnd::Unresolved;
      return pass;
    }
    const int n = 1 + n_opponents;
    for (int k = 0; k < n; ++k) {
      skills::TablePlayer& tp = players[static_cast<std::size_t>(k)];
      const int slot = k == 0 ? kReceiver : kFirstOpponent + k - 1;
      tp.mover = st.mover(slot);
      tp.teammate = k == 0;
      tp.self = k == 0;
      tp.unum = st.player(slot).unum;
    }
    table.build({st.ball().pos, st.ball().vel}, std::span(players.data(), static_cast<std::size_t>(n)), sp);
    for (int k = 0; k < n; ++k) {
      const int slot = k == 0 ? kReceiver : kFirstOpponent + k - 1;
      const skills::Interception& it = table.of(k);
      const skills::Mover& me = players[static_cast<std::size_t>(k)].mover;
      if (it.reachable()) {
        sim.execute(slot, skills::nav_plan_by(me, it.goal, it.cycles, sp, policy).command);
      } else {
        const auto path = table.ball_path();
        const Vec2 to = path.empty() ? st.ball().pos : path.back();
        sim.execute(slot, skills::nav_plan(me, {to, 0.5, false}, sp, policy).command);
      }
    }
    sim.step();
    ++pass.cycles;
  }
}

double logistic(double z) { return 1.0 / (1.0 + std::exp(-z)); }

const char* end_name(PassEnd e) {
  switch (e) {
    case PassEnd::Received: return "received";
    case PassEnd::Taken: return "taken";
    case PassEnd::Tie: return "tie";
    case PassEnd::Out: return "out";
    default: return "unresolved";
  }
}

}  // namespace

RaceData simulate_passes(const RaceOptions& options) {
  Stadium st(options.seed);
  sim::Rng rng(options.seed, kSituationStream);
  maxq::SoccerDomain domain;
  skills::InterceptTable table;
  RaceData data;
  data.passes.reserve(static_cast<std::size_t>(std::max(0, options.passes)));
  while (static_cast<int>(data.passes.size()) < options.passes) {
    Situation s = draw_pass(rng, st, options.hetero_share);
    st.place(s);
    // The target first (it does not depend on the opponents), then the opponents around it.
    const maxq::Macro bare = pass_model(domain, st, 0, s.lead);
    if (!bare.applicable) {
      ++data.refused;
      continue;
    }
    draw_opponents(rng, st, options.hetero_share, bare.target, s);
    if (s.n_opponents == 0) {
      ++data.refused;
      continue;
    }
    st.place(s);
    const maxq::Macro m = pass_model(domain, st, s.n_opponents, s.lead);
    if (!m.applicable) {
      ++data.refused;
      continue;
    }
    if (maxq::race_lead(m.advantage) != m.advantage && !rng.bernoulli(options.tail_share)) {
      ++data.thinned;
      continue;
    }
    if (const auto pass = race(st, m, s.n_opponents, table))
      data.passes.push_back(*pass);
    else
      ++data.unkicked;
  }
  return data;
}

std::vector<AdvantageRow> by_advantage(std::span<const SimulatedPass> passes) {
  std::vector<AdvantageRow> rows;
  for (int a = -maxq::kSureLead; a <= maxq::kSureLead; ++a) rows.push_back({a, 0, 0});
  for (const SimulatedPass& p : passes) {
    AdvantageRow& r = rows[static_cast<std::size_t>(std::clamp(p.advantage, -maxq::kSureLead, maxq::kSureLead) + maxq::kSureLead)];
    ++r.passes;
    r.received += p.received() ? 1 : 0;
  }
  return rows;
}

double RaceFit::probability(int advantage) const { return logistic(bias + slope * maxq::race_lead(advantage)); }

RaceFit fit_race(std::span<const AdvantageRow> rows) {
  // Newton's method on the binomial log-likelihood of the rows (it is concave: the steps
  // converge from 0 unless the data separate, where the iterations stop at the cap).
  RaceFit fit;
  for (const AdvantageRow& r : rows)
    if (std::abs(r.advantage) < maxq::kSureLead) fit.passes += r.passes;
  for (fit.iterations = 1; fit.iterations <= 100; ++fit.iterations) {
    double g0 = 0.0, g1 = 0.0, h00 = 0.0, h01 = 0.0, h11 = 0.0;
    for (const AdvantageRow& r : rows) {
      if (std::abs(r.advantage) >= maxq::kSureLead || r.passes == 0) continue;
      const double x = maxq::race_lead(r.advantage), p = fit.probability(r.advantage);
      const double residual = r.received - r.passes * p, w = r.passes * p * (1.0 - p);
      g0 += residual;
      g1 += residual * x;
      h00 += w;
      h01 += w * x;
      h11 += w * x * x;
    }
    const double det = h00 * h11 - h01 * h01;
    if (det <= 0.0) break;
    const double d0 = (h11 * g0 - h01 * g1) / det, d1 = (h00 * g1 - h01 * g0) / det;
    fit.bias += d0;
    fit.slope += d1;
    if (std::fabs(d0) + std::fabs(d1) < 1e-12) break;
  }
  fit.log_likelihood = 0.0;
  for (const AdvantageRow& r : rows) {
    if (std::abs(r.advantage) >= maxq::kSureLead || r.passes == 0) continue;
    const double p = fit.probability(r.advantage);
    fit.log_likelihood += r.received * std::log(p) + (r.passes - r.received) * std::log(1.0 - p);
  }
  return fit;
}

std::vector<ProbabilityBin> by_probability(std::span<const SimulatedPass> passes, int bins) {
  std::vector<ProbabilityBin> out(static_cast<std::size_t>(bins));
  for (int b = 0; b < bins; ++b) {
    out[static_cast<std::size_t>(b)].lo = static_cast<double>(b) / bins;
    out[static_cast<std::size_t>(b)].hi = static_cast<double>(b + 1) / bins;
  }
  for (const SimulatedPass& p : passes) {
    const int b = std::clamp(static_cast<int>(p.p * bins), 0, bins - 1);
    ProbabilityBin& bin = out[static_cast<std::size_t>(b)];
    ++bin.passes;
    bin.received += p.received() ? 1 : 0;
    bin.predicted += p.p;
  }
  for (ProbabilityBin& bin : out)
    if (bin.passes > 0) bin.predicted /= bin.passes;
  return out;
}

std::string races_csv(std::span<const SimulatedPass> passes) {
  std::string s = "advantage,p,end,opponents,kicks,cycles\n";
  for (const SimulatedPass& p : passes)
    s += fmt::format("{},{:.6f},{},{},{},{}\n", p.advantage, p.p, end_name(p.end), p.opponents, p.kicks, p.cycles);
  return s;
}

std::string format_races(const RaceOptions& options, const RaceData& data, double seconds) {
  std::string s;
  const auto passes = std::span<const SimulatedPass>(data.passes);
  std::array<int, 5> ends{};
  int multi = 0;
  for (const SimulatedPass& p : passes) {
    ++ends[static_cast<std::size_t>(p.end)];
    multi += p.kicks > 1 ? 1 : 0;
  }
  s += fmt::format("races: {} passes (seed {}, heterogeneous share {:.2f}, tail share {:.2f}) in {:.1f} s; {} "
                   "situations refused by the pass model, {} passes beyond the clamp left out, {} not kicked away\n",
                   passes.size(), options.seed, options.hetero_share, options.tail_share, seconds, data.refused,
                   data.thinned, data.unkicked);
  s += "ends:";
  for (int e = 0; e < 5; ++e) s += fmt::format(" {} {}", end_name(static_cast<PassEnd>(e)), ends[static_cast<std::size_t>(e)]);
  s += fmt::format("; kicked with more than one kick: {}\n\n", multi);
  const std::vector<AdvantageRow> rows = by_advantage(passes);
  const RaceFit fit = fit_race(rows);
  s += "advantage   passes  observed   model     fit\n";
  for (const AdvantageRow& r : rows) {
    if (r.passes == 0) continue;
    const bool sure = std::abs(r.advantage) >= maxq::kSureLead;
    s += fmt::format("{:>9} {:>8} {:>9.3f} {:>7.3f} {:>7}\n", r.advantage, r.passes, r.observed(),
                     maxq::race_probability(r.advantage), sure ? std::string("-") : fmt::format("{:.3f}", fit.probability(r.advantage)));
  }
  s += fmt::format("\nfit (|advantage| < {}, {} passes, {} Newton steps): kRaceBias = {:.4f}, kRaceSlope = {:.4f}, "
                   "log-likelihood {:.1f}\n\n",
                   maxq::kSureLead, fit.passes, fit.iterations, fit.bias, fit.slope, fit.log_likelihood);
  s += "model p bin   passes  predicted  observed   diff\n";
  for (const ProbabilityBin& b : by_probability(passes)) {
    if (b.passes == 0) continue;
    s += fmt::format("[{:.1f}, {:.1f})  {:>8} {:>10.3f} {:>9.3f} {:>+6.3f}\n", b.lo, b.hi, b.passes, b.predicted,
                     b.observed(), b.observed() - b.predicted);
  }
  return s;
}

}  // namespace pitch
