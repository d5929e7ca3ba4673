// Core: registration and dispatch, the play-mode change, ball placement, kick-off and half
// time, scores, cards and the automatic type assignment. The placements shared by the
// referees are in sim/referee/placement.cpp.
#include "sim/referee/core.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <string>

#include "sim/referee/components.hpp"

namespace sim::referee {

Core::Core(Stadium& stadium) : stadium_(stadium) {
  // rcss registration order (Stadium::Stadium); the order decides which referee acts first.
  auto add = [this](auto component) {
    auto* raw = component.get();
    components_.push_back(std::move(component));
    return raw;
  };
  time_ = add(std::make_unique<TimeRef>(*this));
  ball_stuck_ = add(std::make_unique<BallStuckRef>(*this));
  offside_ = add(std::make_unique<OffsideRef>(*this));
  free_kick_ = add(std::make_unique<FreeKickRef>(*this));
  touch_ = add(std::make_unique<TouchRef>(*this));
  catch_ = add(std::make_unique<CatchRef>(*this));
  foul_ = add(std::make_unique<FoulRef>(*this));
  illegal_defense_ = add(std::make_unique<IllegalDefenseRef>(*this));
  penalty_ = add(std::make_unique<PenaltyRef>(*this));
}

Core::~Core() = default;

void Core::assign_state(const Core& other) {
  kick_off_side_ = other.kick_off_side_;
  penalty_winner_ = other.penalty_winner_;
  substitutions_ = other.substitutions_;
  *time_ = *other.time_;
  *ball_stuck_ = *other.ball_stuck_;
  *offside_ = *other.offside_;
  *free_kick_ = *other.free_kick_;
  *touch_ = *other.touch_;
  *catch_ = *other.catch_;
  *foul_ = *other.foul_;
  *illegal_defense_ = *other.illegal_defense_;
  *penalty_ = *other.penalty_;
}

// Indexing (not range-for) keeps the loops valid when a hook re-enters the Core.
void Core::analyse() {
  for (std::size_t i = 0; i < components_.size(); ++i) components_[i]->analyse();
}
void Core::kick_taken(int slot, double accel) {
  // Stadium::kickTaken releases the ball holder before the referees hear of the kick.
  clear_ball_catcher();
  for (std::size_t i = 0; i < components_.size(); ++i) components_[i]->kick_taken(slot, accel);
}
void Core::failed_kick_taken(int slot) {
  for (std::size_t i = 0; i < components_.size(); ++i) components_[i]->failed_kick_taken(slot);
}
void Core::tackle_taken(int slot, double accel, bool foul) {
  clear_ball_catcher();
  for (std::size_t i = 0; i < components_.size(); ++i) components_[i]->tackle_taken(slot, accel, foul);
}
void Core::failed_tackle_taken(int slot) {
  for (std::size_t i = 0; i < components_.size(); ++i) components_[i]->failed_tackle_taken(slot);
}
void Core::ball_touched(int slot) {
  for (std::size_t i = 0; i < components_.size(); ++i) components_[i]->ball_touched(slot);
}
void Core::ball_caught(int slot) {
  for (std::size_t i = 0; i < components_.size(); ++i) components_[i]->ball_caught(slot);
}
void Core::ball_punched(int slot) {
  for (std::size_t i = 0; i < components_.size(); ++i) components_[i]->ball_punched(slot);
}

bool Core::team_enabled(Side side) {
  if (!world().team_names[static_cast<std::size_t>(side_index(side))].empty()) return true;
  for (const Player& p : world().players)
    if (p.side == side && p.enabled) return true;
  return false;
}

bool Core::ball_kickable(const Player& p) const {
  const double area = stadium_.type_of(p).kickable_area(sp().ball_size);
  return (stadium_.world().ball.pos - p.pos).r2() <= area * area;
}

std::vector<Substitution> Core::take_substitutions() {
  std::vector<Substitution> out;
  out.swap(substitutions_);
  return out;
}

void Core::change_mode(PlayMode pm) {
  World& w = world();
  w.mode = pm;
  for (std::size_t i = 0; i < components_.size(); ++i) components_[i]->play_mode_change(pm);

  switch (pm) {
    case PlayMode::KickOff_Left: case PlayMode::KickIn_Left: case PlayMode::FreeKick_Left:
    case PlayMode::IndFreeKick_Left: case PlayMode::CornerKick_Left: case PlayMode::GoalKick_Left:
    case PlayMode::IllegalDefense_Right:
      kick_off_side_ = Side::Left;
      break;
    case PlayMode::KickOff_Right: case PlayMode::KickIn_Right: case PlayMode::FreeKick_Right:
    case PlayMode::IndFreeKick_Right: case PlayMode::CornerKick_Right: case PlayMode::GoalKick_Right:
    case PlayMode::IllegalDefense_Left:
      kick_off_side_ = Side::Right;
      break;
    case PlayMode::Drop_Ball:
      kick_off_side_ = Side::Neutral;
      break;
    default:
      break;
  }
  // Goals are announced by TouchRef as goal_X_N instead.
  if (pm != PlayMode::AfterGoal_Left && pm != PlayMode::AfterGoal_Right)
    announce(std::string(playmode_name(pm)));
}

void Core::place_ball(Side kick_off_side, Vec2 pos) {
  Ball& b = world().ball;
  b.pos = pos;
  b.vel = {0.0, 0.0};
  b.accel = {0.0, 0.0};
  kick_off_side_ = kick_off_side;
}

void Core::place_ball(PlayMode pm, Side kick_off_side, Vec2 pos) {
  place_ball(kick_off_side, pos);
  if (is_penalty_shootout(mode()) && (pm == PlayMode::PlayOn || pm == PlayMode::Drop_Ball)) return;
  change_mode(pm);
}

void Core::recovery_players() {
  for (Player& p : world().players)
    if (p.enabled) stadium_.recover(p);
}

void Core::kick_off() {
  // keepaway is not implemented (rcss would switch straight to play_on here).
  const int ht = half_time();
  const int eht = extra_half_time();
  const int normal = ht * sp().nr_normal_halfs;
  const int t = world().time;
  const bool at_boundary = ht <= 0 || (t <= normal && t % ht == 0) ||
                           (t > normal && eht > 0 && (t - normal) % eht == 0);
  if (!at_boundary) return;

  int current = t;
  int period = ht;
  if (current > normal) {
    current -= normal;
    period = eht;
  }
  const bool left = period <= 0 || (current / period) % 2 == 0;
  if (sp().nr_normal_halfs >= 0 && t < ht * sp().nr_normal_halfs) recovery_players();
  if (left) {
    place_ball(Side::Left, {0.0, 0.0});
    if (t == 0) assign_player_types();
    change_mode(PlayMode::KickOff_Left);
  } else {
    place_ball(Side::Right, {0.0, 0.0});
    change_mode(PlayMode::KickOff_Right);
  }
}

void Core::call_half_time(Side kick_off_side, int half_time_count) {
  World& w = world();
  clear_ball_catcher();
  place_ball(kick_off_side, {0.0, 0.0});
  change_mode(PlayMode::BeforeKickOff);
  const int normal_halves = sp().nr_normal_halfs;
  if (half_time_count < normal_halves) {
    w.time = half_time() * half_time_count;
  } else {
    w.time = half_time() * normal_halves + extra_half_time() * (half_time_count - normal_halves);
  }
  // Extra time starts with fresh stamina capacity, nothing else.
  if (half_time_count == normal_halves) {
    for (Player& p : w.players)
      if (p.enabled) p.capacity = sp().stamina_capacity;
  }
  w.wind_vector = -w.wind_vector;  // Weather::halfTime
}

void Core::substitute(Player& p, int slot, int type) {
  // Player::substitute: new type and recoverAll, transient state and cards cleared.
  stadium_.set_player_type(slot, type);
  p.state &= (STAND | GOALIE | DISCARD);
  p.yellow_cards = 0;
  p.red_card = false;
  substitutions_.push_back({slot, type});
}

void Core::assign_team_types(Side side) {
  if (pp().allow_mult_default_type || (sp().nr_normal_halfs == 0 && sp().nr_extra_halfs == 0)) return;
  if (stadium_.types_fixed(side)) return;
  // The World does not record coach substitutions; a player whose type is not 0 before the
  // first kick-off can only have been substituted, so that stands in for rcss's flag.
  auto substituted_type = [](const Player& p) { return p.type != 0 ? p.type : -1; };

  std::map<int, int> used;  // type -> use count; -1 = players not (yet) substituted
  std::deque<int> order;    // the goalie first, then unum order
  for (int slot = 0; slot < kNumPlayers; ++slot) {
    const Player& p = world().at(slot);
    if (!p.enabled || p.side != side) continue;
    ++used[substituted_type(p)];
    if (p.goalie) order.push_front(slot); else order.push_back(slot);
  }
  const int pt_max = pp().pt_max;
  const int n_types = std::min(pp().player_types, num_types());
  for (int slot : order) {
    Player& p = player(slot);
    const int old_type = substituted_type(p);
    if (old_type >= 0 && used[old_type] <= pt_max) continue;
    for (int type = 0; type < n_types; ++type) {
      if (used[type] >= pt_max) continue;
      ++used[type];
      --used[old_type];
      if (p.type != type) substitute(p, slot, type);
      break;
    }
  }
}

void Core::assign_player_types() {
  if (team_enabled(Side::Left)) assign_team_types(Side::Left);
  if (team_enabled(Side::Right)) assign_team_types(Side::Right);
}

void Core::score(Side side) {
  if (team_enabled(side)) ++world().score[static_cast<std::size_t>(side_index(side))];
}

void Core::penalty_score(Side side, bool scored) {
  if (!team_enabled(side)) return;
  World& w = world();
  const auto i = static_cast<std::size_t>(side_index(side));
  if (scored) ++w.pen_score[i]; else ++w.pen_miss[i];
  w.pen_taken = true;
}

void Core::set_player_state(int slot, std::uint32_t bits) {
  Player& p = player(slot);
  if (p.enabled) p.state |= bits;
}

void Core::punish_foul_play(int slot) {
  Player& p = player(slot);
  if (p.enabled) ++p.foul_count;
}

namespace {
std::string card_text(const char* what, const Player& p) {
  return std::string(what) + "_" + side_char(p.side) + "_" + std::to_string(p.unum);
}
}  // namespace

void Core::discard(int slot) {
  Player& p = player(slot);
  if (!(p.state & STAND)) return;
  // Player::disable: off the field at the parking position, only the cards kept.
  if (p.goalie && world().ball_holder == slot) clear_ball_catcher();
  p.enabled = false;
  p.state &= (YELLOW_CARD | RED_CARD);
  p.pos = {-p.unum * 3.0 * side_sign(p.side), -kPitchWidth * 0.5 - 3.0};
  p.vel = {0.0, 0.0};
  p.accel = {0.0, 0.0};
  p.state ^= DISCARD;  // rcss toggles the flag
}

void Core::red_card(int slot) {
  Player& p = player(slot);
  if (!p.enabled) return;
  announce(card_text("red_card", p));
  discard(slot);
  p.state &= ~static_cast<std::uint32_t>(YELLOW_CARD);
  p.state |= RED_CARD;
  p.red_card = true;
}

void Core::yellow_card(int slot) {
  Player& p = player(slot);
  if (!p.enabled) return;
  announce(card_text("yellow_card", p));
  if (p.yellow_cards > 0) {
    // A second yellow is a red: announced, then Player::redCard.
    announce(card_text("red_card", p));
    discard(slot);
    p.state &= ~static_cast<std::uint32_t>(YELLOW_CARD);
    p.state |= RED_CARD;
    p.red_card = true;
  } else {
    p.state |= YELLOW_CARD;
    ++p.yellow_cards;
  }
}

void Core::award_free_kick(Side side, Vec2 pos) {
  pos = truncate_to_pitch(pos);
  pos = move_out_of_penalty(opposite(side), pos);
  if (side == Side::Left) place_ball(PlayMode::FreeKick_Left, Side::Left, pos);
  else if (side == Side::Right) place_ball(PlayMode::FreeKick_Right, Side::Right, pos);
}

void Core::award_goal_kick(Side side, Vec2 pos) {
  pos.y = pos.y > 0.0 ? kGoalAreaWidth * 0.5 : -kGoalAreaWidth * 0.5;
  clear_ball_catcher();
  if (side == Side::Left) {
    pos.x = -kPitchLength * 0.5 + kGoalAreaLength;
    place_ball(PlayMode::GoalKick_Left, Side::Left, pos);
  } else {
    pos.x = kPitchLength * 0.5 - kGoalAreaLength;
    place_ball(PlayMode::GoalKick_Right, Side::Right, pos);
  }
}

void Core::award_drop_ball(Vec2 pos) {
  clear_ball_catcher();
  pos = truncate_to_pitch(pos);
  pos = move_out_of_penalty(Side::Neutral, pos);
  place_ball(PlayMode::Drop_Ball, Side::Neutral, pos);
  place_players_in_field();
  if (!is_penalty_shootout(mode())) change_mode(PlayMode::PlayOn);
}

void Core::award_kick_in(Side side, Vec2 pos) {
  clear_ball_catcher();
  pos = truncate_to_pitch(pos);
  place_ball(side == Side::Left ? PlayMode::KickIn_Left : PlayMode::KickIn_Right, side, pos);
}

void Core::award_corner_kick(Side side, Vec2 pos) {
  clear_ball_catcher();
  const double margin = sp().ckick_margin;
  pos.y = pos.y > 0.0 ? kPitchWidth * 0.5 - margin : -kPitchWidth * 0.5 + margin;
  if (side == Side::Left) {
    pos.x = kPitchLength * 0.5 - margin;
    place_ball(PlayMode::CornerKick_Left, Side::Left, pos);
  } else {
    pos.x = -kPitchLength * 0.5 + margin;
    place_ball(PlayMode::CornerKick_Right, Side::Right, pos);
  }
}

}  // namespace sim::referee
