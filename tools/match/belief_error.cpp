#include "tools/match/belief_error.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "agents/team.hpp"
#include "agents/world_model/say_policy.hpp"
#include "sim/match.hpp"

namespace pitch {
namespace {

namespace wm = agents::world_model;

// The 95 % circle of a 2-D normal with variance s² per coordinate has radius sqrt(-2 ln 0.05)·s.
const double kCircle95 = std::sqrt(-2.0 * std::log(0.05));

double quantile(std::vector<float>& v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

const char* item_name(BeliefItem item) {
  switch (item) {
    case BeliefItem::OwnPosition: return "own position";
    case BeliefItem::Ball: return "ball";
    case BeliefItem::BallVelocity: return "ball velocity";
    case BeliefItem::Teammates: return "teammates";
    case BeliefItem::Opponents: return "opponents";
  }
  return "?";
}

}  // namespace

void BeliefErrors::sample(BeliefItem item, double error, double variance, int age) {
  auto& row = samples_[static_cast<std::size_t>(item)];
  const bool inside = error <= kCircle95 * std::sqrt(std::max(variance, 0.0));
  auto put = [&](BeliefSubset s) {
    Samples& x = row[static_cast<std::size_t>(s)];
    x.errors.push_back(static_cast<float>(error));
    if (inside) ++x.inside;
  };
  put(BeliefSubset::All);
  if (age == 0) put(BeliefSubset::SeenNow);
  if (age >= kUnseenCycles) put(BeliefSubset::Unseen5);
}

void BeliefErrors::add(const sim::World& world, int slot, const wm::WorldModel& b) {
  const sim::Player& me = world.at(slot);
  if (!me.enabled) return;
  const auto miss = [&](BeliefItem item) { ++missing_[static_cast<std::size_t>(item)]; };

  const wm::SelfBelief& self = b.self();
  if (self.located) sample(BeliefItem::OwnPosition, (self.pos - me.pos).r(), self.pos_var, self.pos_age);
  else miss(BeliefItem::OwnPosition);

  const wm::BallBelief& ball = b.ball();
  if (ball.known) {
    sample(BeliefItem::Ball, (ball.pos - world.ball.pos).r(), ball.var.pos, ball.seen_age);
    sample(BeliefItem::BallVelocity, (ball.vel - world.ball.vel).r(), ball.var.vel, ball.seen_age);
  } else {
    miss(BeliefItem::Ball);
    miss(BeliefItem::BallVelocity);
  }

  for (int other = 0; other < sim::kNumPlayers; ++other) {
    if (other == slot) continue;
    const sim::Player& p = world.at(other);
    if (!p.enabled) continue;
    const bool mate = p.side == me.side;
    const BeliefItem item = mate ? BeliefItem::Teammates : BeliefItem::Opponents;
    const wm::PlayerBelief& q = b.player(mate, p.unum);
    if (!q.seen) {
      miss(item);
      continue;
    }
    sample(item, (q.pos - p.pos).r(), q.var.pos, q.age);
  }
}

ErrorSummary BeliefErrors::summary(BeliefItem item, BeliefSubset subset) const {
  Samples s = samples_[static_cast<std::size_t>(item)][static_cast<std::size_t>(subset)];
  ErrorSummary out;
  out.n = static_cast<long>(s.errors.size());
  if (out.n == 0) return out;
  out.median = quantile(s.errors, 0.5);
  out.p95 = quantile(s.errors, 0.95);
  out.in95 = static_cast<double>(s.inside) / static_cast<double>(out.n);
  return out;
}

BeliefReport measure_belief(const MatchConfig& config, bool say) {
  BeliefReport report;
  report.said = say;
  MatchConfig c = config;
  c.write_log = false;
  const DecideObserver decided = [&report, say](const sim::Match& match, int slot, const agents::Agent& agent,
                                                sim::Commands& out) {
    ++report.decisions;
    const wm::WorldModel* belief = agent.belief();
    if (belief == nullptr) {
      ++report.without_belief;
      return;
    }
    report.errors.add(match.world(), slot, *belief);
    report.heard += belief->heard_messages();
    if (!say) return;
    for (const sim::Command& command : out)
      if (command.type == sim::CommandType::Say) return;  // the team speaks for itself
    if (const auto message = wm::say_this_cycle(*belief)) out.push_back(sim::Command::say(*message));
  };
  report.result = run_match(c, {}, decided);
  return report;
}

std::string format_belief_report(const BeliefReport& r) {
  std::string out = fmt::format("belief of {} vs {}, seed {}: {} cycles, {} agent decisions measured", r.result.teams[0],
                                r.result.teams[1], r.result.seed, r.result.cycles, r.decisions - r.without_belief);
  if (r.without_belief > 0) out += fmt::format(" ({} by agents without a belief left out)", r.without_belief);
  if (r.said) out += fmt::format("; the agents said say_this_cycle's message, {} heard", r.heard);
  out += "\nerror: median / p95 in m (ball velocity in m/cycle); in95: share inside the belief's own 95 % circle\n";
  out += fmt::format("{:<14}|{:^34}|{:^34}|{:^34}| {}\n", "", "all", "seen this cycle",
                     fmt::format("not seen for >= {} cycles", kUnseenCycles), "no belief");
  out += fmt::format("{:<14}|", "item");
  for (int s = 0; s < kBeliefSubsets; ++s) out += fmt::format("{:>9} {:>7} {:>7} {:>7} |", "n", "median", "p95", "in95");
  out += "\n";
  for (int i = 0; i < kBeliefItems; ++i) {
    const BeliefItem item = static_cast<BeliefItem>(i);
    out += fmt::format("{:<14}|", item_name(item));
    for (int s = 0; s < kBeliefSubsets; ++s) {
      const ErrorSummary e = r.errors.summary(item, static_cast<BeliefSubset>(s));
      if (e.n == 0) out += fmt::format("{:>9} {:>7} {:>7} {:>7} |", 0, "-", "-", "-");
      else if (item == BeliefItem::BallVelocity)
        out += fmt::format("{:>9} {:>7.3f} {:>7.3f} {:>7.2f} |", e.n, e.median, e.p95, e.in95);
      else
        out += fmt::format("{:>9} {:>7.2f} {:>7.2f} {:>7.2f} |", e.n, e.median, e.p95, e.in95);
    }
    out += fmt::format(" {}\n", r.errors.missing(item));
  }
  return out;
}

}  // namespace pitch
