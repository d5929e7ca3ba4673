#include "agents/rules/rules_agent.hpp"

#include "agents/rules/plays.hpp"
#include "agents/rules/thresholds.hpp"
#include "agents/team_play/vision.hpp"
#include "agents/world_model/say_policy.hpp"
#include "sim/field.hpp"

namespace agents::rules {
namespace {

using sim::PlayMode;

bool is_penalty_setup(PlayMode m) { return m == PlayMode::PenaltySetup_Left || m == PlayMode::PenaltySetup_Right; }

bool ball_missing(const OwnFrame& f) { return !f.ball_known || f.ball_lost || f.ball_age > kBallForgetCycles; }

// A player believed on the ball now: seen recently within its kickable area (plus the belief's
// slack), or seen kicking close to it this cycle.
bool plays_ball(const OwnFrame& f, const PlayerView& p) {
  if (!p.enabled || p.age > 3) return false;
  const double area = p.kickable_area(f.sp().ball_size);
  const double d = (p.pos - f.ball).r();
  return d <= area + 0.3 || (p.age == 0 && p.action == 'k' && d <= area + 1.5);
}

// Whose touch a catch would follow is judged on the safe side of a back pass (spec §7.8).
// A player on the ball played it only on evidence of a touch: the ball changed course, or the
// player was seen kicking or tackling. An opponent's forward running alongside a back pass comes
// within reach of the ball without playing it (counted as its touch, the goalie's catch was a
// back pass: 4 of the 5 back-pass catches in 200 rules vs rules matches, seed 1).
// A course change right after one's own kick is no evidence of another's touch (the kick's
// noise, or a belief of the ball off before it: a kick-in taker released so by the teammate
// beside it made one of the 2 free-kick faults in 200 rules vs rules matches, seed 1).
bool course_changed_by_another(const OwnFrame& f) { return f.wm->ball().surprised && !f.wm->kicked(); }

bool touches(const OwnFrame& f, const PlayerView& p) {
  const bool seen_at_it = p.age == 0 && (p.action == 'k' || p.action == 't');
  return plays_ball(f, p) && (seen_at_it || course_changed_by_another(f));
}

// A teammate may have played the ball: it is on it, or the ball changed course with the
// teammate near it (a kick from the edge of its area seen late; the fifth of those catches).
bool mate_may_touch(const OwnFrame& f, const PlayerView& p) {
  if (p.goalie || p.unum == f.self_unum) return false;
  if (plays_ball(f, p)) return true;
  return course_changed_by_another(f) && p.enabled && p.age <= 3 &&
         (p.pos - f.ball).r() <= p.kickable_area(f.sp().ball_size) + 1.5;
}

}  // namespace

std::optional<sim::Command> rules_decision(const Context& c, PlayOnChooser* chooser) {
  const OwnFrame& f = c.f;
  const Situation situation = world_model::situation_of(f.mode(), f.side);
  const bool positioning = situation == Situation::BeforeKickOff || situation == Situation::AfterGoal;
  // Looking for a lost ball: turn on the spot (the neck sweeps as well, vision.cpp).
  if (!positioning && situation != Situation::Idle && ball_missing(f)) return sim::Command::turn(60.0);
  switch (situation) {
    case Situation::Idle:
      return std::nullopt;
    case Situation::BeforeKickOff:
    case Situation::AfterGoal:
      return kick_off_positioning(c);
    case Situation::PlayOn:
      if (c.me().goalie) return goalie_play_on(c);
      if (chooser != nullptr) return chooser->play_on(c);
      if (f.kickable(c.me()) && c.memory.locked_taker != c.me().unum) return play_with_ball(c);
      return play_without_ball(c);
    case Situation::OurSetPlay:
      return our_set_play(c);
    case Situation::TheirSetPlay:
    case Situation::OurOffence:
    case Situation::TheirOffence:
      return their_set_play(c);
    case Situation::OurPenalty:
      return our_penalty(c);
    case Situation::TheirPenalty:
      return their_penalty(c);
  }
  return std::nullopt;
}

void RulesAgent::act(const AgentInput& input, sim::Commands& out) {
  const std::size_t first = out.size();
  wm_.update(input);
  const OwnFrame f = world_model::make_own_frame(input, wm_);
  if (f.me().enabled) {
    if (!area_) area_.emplace(input.sp(), input.type(input.own_type()));
    remember(f);
    const Context c(f, memory_, *area_);
    const std::optional<sim::Command> body = rules_decision(c, chooser_.get());
    if (body) out.push_back(*body);
    if (world_model::situation_of(f.mode(), f.side) != Situation::Idle) {
      if (auto neck = team_play::choose_neck(f, body)) out.push_back(*neck);
      if (auto view = team_play::choose_view(f)) out.push_back(*view);
    }
    if (auto say = world_model::say_this_cycle(wm_)) out.push_back(sim::Command::say(*say));
    if (body && body->type == sim::CommandType::Move && f.our_goalie_holds) ++memory_.goalie_moves;
    // Cycles in a row with the ball at the feet in play (play is moved on after kMaxHoldCycles).
    memory_.hold_cycles = f.mode() == PlayMode::PlayOn && f.kickable(f.me()) ? memory_.hold_cycles + 1 : 0;
  }
  sent_.assign(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  wm_.sent(sent_);
}

void RulesAgent::remember(const OwnFrame& f) {
  Memory& m = memory_;
  const PlayMode mode = f.mode();
  const Situation now = world_model::situation_of(mode, f.side);
  const bool was_ours = m.mode != PlayMode::Count && world_model::situation_of(m.mode, f.side) == Situation::OurSetPlay;
  if (was_ours && f.wm->kicked()) m.took_set_play = true;
  if (mode != m.mode) {
    // A set play of ours that turned into play_on was ended by its taker's kick: the taker must
    // not touch the ball again before someone else does (free-kick fault, spec §7.9).
    if (was_ours && now == Situation::PlayOn) {
      m.locked_taker = m.took_set_play ? f.self_unum : 0;
      for (const PlayerView& p : f.mates)
        if (!m.took_set_play && p.unum != f.self_unum && p.age == 0 && p.action == 'k') m.locked_taker = p.unum;
      m.lock_age = 0;
    } else if (now != Situation::PlayOn) {
      m.locked_taker = 0;
    }
    m.took_set_play = false;
    m.goalie_moves = 0;
    m.mode = mode;
    m.mode_age = 0;
  } else {
    ++m.mode_age;
  }

  // Who plays the ball now. Our goalie's own touches do not count: only a teammate's kick
  // makes a catch a back pass.
  bool ours = false, theirs = false;
  for (const PlayerView& p : f.mates) ours = ours || mate_may_touch(f, p);
  if (!f.me().goalie) ours = ours || f.kickable(f.me());
  for (const PlayerView& p : f.opps) theirs = theirs || touches(f, p);

  if (m.locked_taker != 0) {
    // Released by another player's touch, on the same evidence as an opponent's: a teammate
    // standing by the kicked ball does not release it (a kick-in taker that played on next
    // to one made the one free-kick fault in 40 rules vs rules matches, batch seed 101).
    bool someone_else = theirs;
    for (const PlayerView& p : f.mates) someone_else = someone_else || (p.unum != m.locked_taker && touches(f, p));
    const PlayerView& taker = f.mates[static_cast<std::size_t>(m.locked_taker - 1)];
    if (f.wm->ball().surprised && m.lock_age > 2 && (f.ball - taker.pos).r() > 3.0) someone_else = true;
    if (++m.lock_age > kTakerLockCycles || someone_else) m.locked_taker = 0;
  }

  ++m.last_touch_age;
  const bool set_play = now == Situation::OurSetPlay || now == Situation::TheirSetPlay;
  if (set_play || ours || theirs) m.last_touch_age = 0;
  if (now == Situation::OurSetPlay) m.last_touch = f.side;
  else if (now == Situation::TheirSetPlay) m.last_touch = sim::opposite(f.side);
  else if (ours && theirs) m.last_touch = sim::Side::Neutral;
  else if (ours) m.last_touch = f.side;
  else if (theirs) m.last_touch = sim::opposite(f.side);
  // The ball changed course and nobody was seen at it: someone unseen played it, so whose
  // touch was last is not known (the goalie then does not catch: it could be a back pass).
  else if (f.wm->ball().surprised) m.last_touch = sim::Side::Neutral;

  if (is_penalty_setup(mode)) {
    m.penalty_goal_x = f.shootout_goal_x != 0.0
                           ? f.shootout_goal_x
                           : (f.to_global(f.ball).x < 0.0 ? -sim::field::kPitchHalfLength : sim::field::kPitchHalfLength);
    if (m.mode_age == 0 && now == Situation::OurPenalty) ++m.penalty_kicks;
  }
}

}  // namespace agents::rules
