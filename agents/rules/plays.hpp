// The rule-based player's choices, one function per situation; each returns this cycle's body
// command (none: stand still). Called by rules_decision (rules_agent.cpp).
#pragma once
#include <optional>

#include "agents/rules/context.hpp"

namespace agents::rules {

/// A kickable ball in play: shoot, pass, dribble, hold or clear (with_ball.cpp).
std::optional<sim::Command> play_with_ball(const Context& c);
/// A field player without the ball in play: intercept, block, mark or go home (without_ball.cpp).
std::optional<sim::Command> play_without_ball(const Context& c);
// The parts of play_without_ball, for a team that chooses among them itself (without_ball.cpp).
/// Our second-fastest field player to the ball (0: none), the locked taker left out.
int second_fastest_mate(const Context& c);
/// Run to this player's strategic position (attack or defence layout by who controls the ball).
std::optional<sim::Command> go_home(const Context& c);
/// Where a presser stands: between the opponents' ball (the lighthouse) and our goal.
sim::Vec2 block_point(const Context& c);
std::optional<sim::Command> block(const Context& c);
/// A defender's man (the opponent nearest its home, within kMarkRadius, in our half, not the
/// ball's) and the goal-side place to mark him from; none when there is no such man.
struct Marking {
  sim::Vec2 man, place;
};
std::optional<Marking> marking(const Context& c);
std::optional<sim::Command> mark(const Context& c);
/// The goalie in play (goalie.cpp).
std::optional<sim::Command> goalie_play_on(const Context& c);
/// The goalie's place between the ball and the goal, facing the ball (goalie.cpp).
std::optional<sim::Command> goalie_guard(const Context& c);
/// Before a kick-off and after a goal: move to the kick-off place (set_plays.cpp).
std::optional<sim::Command> kick_off_positioning(const Context& c);
/// Our set play: the taker goes to the ball and plays it, the others take their places.
std::optional<sim::Command> our_set_play(const Context& c);
/// Their set play or our offence (their free kick follows): take the places they leave us.
std::optional<sim::Command> their_set_play(const Context& c);
/// The shoot-out, our kick and theirs (set_plays.cpp).
std::optional<sim::Command> our_penalty(const Context& c);
std::optional<sim::Command> their_penalty(const Context& c);

/// The worth of having the ball at `p` (own frame): higher nearer the opponent's goal and in
/// front of it. Used to rank passes against keeping the ball.
double value_of(sim::Vec2 p);
/// The kick of the ball to the best safe receiver worth it (`pressed`: any safe receiver not
/// worse than keeping the ball); none when no pass qualifies.
std::optional<sim::Command> best_pass(const Context& c, bool pressed);
/// The pass of a set play: the best safe pass, else a long kick into the most open area ahead.
sim::Command set_play_kick(const Context& c);

}  // namespace agents::rules
