// `pitch match --frames DIR --overlay plan`: a planning agent's last decision drawn over the
// match (agents::PlanView): an arrow to each of its best options with the option's name and
// value, the chosen one in its kind's colour, the alternatives in grey.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agents/plan_view.hpp"
#include "render/match_renderer.hpp"
#include "sim/world.hpp"

namespace pitch {

/// The overlays of one plan view.
std::vector<std::unique_ptr<render::Overlay>> plan_overlays(const agents::PlanView& view);

/// Whose plan is drawn: a player ("left:9", "right:1"), or none given: the ball holder's.
struct PlanSubject {
  std::optional<sim::Side> side;
  int unum = 0;
};
/// Parses "left:N" / "right:N" (N 1..11); throws std::invalid_argument naming the text.
PlanSubject parse_plan_subject(const std::string& text);

/// Keeps the plan to draw as the agents decide: the subject's latest, or the latest of an
/// agent that held the ball, for at most kPlanViewCycles cycles after it was made.
class PlanTracker {
 public:
  explicit PlanTracker(PlanSubject subject) : subject_(subject) {}
  /// After agent `slot` (0..21) has decided at `time`.
  void decided(int time, int slot, const agents::PlanView* view);
  /// The overlays for a frame of `time` (none when no recent plan).
  std::vector<std::unique_ptr<render::Overlay>> overlays(int time) const;
  static constexpr int kPlanViewCycles = 10;

 private:
  PlanSubject subject_;
  std::optional<agents::PlanView> view_;
  int time_ = -1;
};

}  // namespace pitch
