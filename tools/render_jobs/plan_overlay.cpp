#include "tools/render_jobs/plan_overlay.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "render/overlays.hpp"

namespace pitch {

std::vector<std::unique_ptr<render::Overlay>> plan_overlays(const agents::PlanView& view) {
  std::vector<std::unique_ptr<render::Overlay>> out;
  // Drawn last to first, so that the chosen option's arrow is on top.
  for (auto it = view.options.rbegin(); it != view.options.rend(); ++it) {
    auto t = std::make_unique<render::TargetOverlay>();
    using K = agents::PlanView::Option::Kind;
    t->kind = it->kind == K::Pass ? render::TargetOverlay::Kind::Pass
              : it->kind == K::Shot ? render::TargetOverlay::Kind::Shot
                                    : render::TargetOverlay::Kind::Dribble;
    t->from = view.from;
    t->to = it->to;
    t->label = fmt::format("{}{} {:.2f}", it->chosen ? "» " : "", it->label, it->value);
    if (!it->chosen) t->color = render::Color{200, 200, 200, 170};
    out.push_back(std::move(t));
  }
  return out;
}

PlanSubject parse_plan_subject(const std::string& text) {
  const std::size_t colon = text.find(':');
  const std::string side = text.substr(0, colon);
  PlanSubject s;
  if (colon == std::string::npos || (side != "left" && side != "right"))
    throw std::invalid_argument("--overlay-player '" + text + "': expected left:N or right:N (N 1..11)");
  s.side = side == "left" ? sim::Side::Left : sim::Side::Right;
  const std::string n = text.substr(colon + 1);
  if (n.empty() || n.size() > 2 || n.find_first_not_of("0123456789") != std::string::npos || std::stoi(n) < 1 ||
      std::stoi(n) > sim::kTeamSize)
    throw std::invalid_argument("--overlay-player '" + text + "': expected left:N or right:N (N 1..11)");
  s.unum = std::stoi(n);
  return s;
}

void PlanTracker::decided(int time, int slot, const agents::PlanView* view) {
  if (view == nullptr) return;
  const sim::Side side = slot < sim::kTeamSize ? sim::Side::Left : sim::Side::Right;
  const int unum = slot % sim::kTeamSize + 1;
  const bool wanted = subject_.side ? (*subject_.side == side && subject_.unum == unum) : view->holder;
  if (!wanted) return;
  view_ = *view;
  time_ = time;
}

std::vector<std::unique_ptr<render::Overlay>> PlanTracker::overlays(int time) const {
  if (!view_ || time - time_ > kPlanViewCycles) return {};
  return plan_overlays(*view_);
}

}  // namespace pitch
