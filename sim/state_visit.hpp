// The mutable state of a match, walked member by member under stable names. One list of
// members serves every use that must see all of them: the state hash (sim/state_hash.hpp),
// the state file (sim/state_file.hpp) and the tests that change each member in turn.
//
// A visitor V provides
//   static constexpr bool mutates;            // true when it writes the members (reading a file)
//   static constexpr bool names;              // true when it uses the names (files, messages)
//   void enter(std::string_view name);        // a nested value begins
//   void leave();                             // ... and ends
//   template <class T> void leaf(std::string_view name, T& value);
// where T (const unless V::mutates) is bool, an integer, an enum, double or std::string.
// Containers are walked element by element; a vector's size and an optional's presence are
// leaves too, so a reading visitor resizes before it fills.
#pragma once
#include <array>
#include <concepts>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "sim/vec2.hpp"
#include "sim/world.hpp"

namespace sim {

/// T is U, const or not: lets one visit_fields overload serve both const and mutable walks.
template <class T, class U>
concept Is = std::same_as<std::remove_const_t<T>, U>;

template <class T>
concept StateLeaf = std::is_arithmetic_v<std::remove_const_t<T>> || std::is_enum_v<std::remove_const_t<T>> ||
                    Is<T, std::string>;

template <class V, class T>
void visit(V& v, std::string_view name, T& x);

namespace detail {
template <class T>
struct IsStdArray : std::false_type {};
template <class T, std::size_t N>
struct IsStdArray<std::array<T, N>> : std::true_type {};
template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};
template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <class T>
struct IsSet : std::false_type {};
template <class T>
struct IsSet<std::set<T>> : std::true_type {};

template <class V, class T>
void visit_elements(V& v, T& container) {
  std::size_t i = 0;
  for (auto& e : container) {
    // Element names ("0", "1", ...) are made only for visitors that read names.
    if constexpr (V::names) visit(v, std::to_string(i++), e);
    else visit(v, std::string_view(), e);
  }
}
}  // namespace detail

// --- the structs of sim/world.hpp -------------------------------------------------------------

template <class V, Is<Vec2> T>
void visit_fields(V& v, T& x) {
  v.leaf("x", x.x);
  v.leaf("y", x.y);
}

template <class V, Is<Ball> T>
void visit_fields(V& v, T& b) {
  visit(v, "pos", b.pos);
  visit(v, "vel", b.vel);
  visit(v, "accel", b.accel);
}

template <class V, Is<Leg> T>
void visit_fields(V& v, T& l) {
  v.leaf("dash", l.dash);
  v.leaf("used", l.used);
  v.leaf("power", l.power);
  v.leaf("dir", l.dir);
}

template <class V, Is<Counters> T>
void visit_fields(V& v, T& c) {
  v.leaf("kick", c.kick);
  v.leaf("dash", c.dash);
  v.leaf("turn", c.turn);
  v.leaf("catch", c.catch_);
  v.leaf("move", c.move);
  v.leaf("turn_neck", c.turn_neck);
  v.leaf("change_view", c.change_view);
  v.leaf("say", c.say);
  v.leaf("tackle", c.tackle);
  v.leaf("pointto", c.pointto);
  v.leaf("attentionto", c.attentionto);
  v.leaf("change_focus", c.change_focus);
}

template <class V, Is<Player> T>
void visit_fields(V& v, T& p) {
  v.leaf("side", p.side);
  v.leaf("unum", p.unum);
  v.leaf("enabled", p.enabled);
  v.leaf("goalie", p.goalie);
  v.leaf("type", p.type);
  v.leaf("version", p.version);
  visit(v, "pos", p.pos);
  visit(v, "vel", p.vel);
  visit(v, "accel", p.accel);
  v.leaf("body", p.body);
  v.leaf("neck", p.neck);
  v.leaf("body_pending", p.body_pending);
  v.leaf("neck_pending", p.neck_pending);
  v.leaf("stamina", p.stamina);
  v.leaf("effort", p.effort);
  v.leaf("recovery", p.recovery);
  v.leaf("capacity", p.capacity);
  v.leaf("state", p.state);
  visit(v, "count", p.count);
  v.leaf("kick_cycles", p.kick_cycles);
  v.leaf("dash_cycles", p.dash_cycles);
  v.leaf("tackle_cycles", p.tackle_cycles);
  v.leaf("foul_cycles", p.foul_cycles);
  v.leaf("command_done", p.command_done);
  v.leaf("turn_neck_done", p.turn_neck_done);
  visit(v, "leg_l", p.leg_l);
  visit(v, "leg_r", p.leg_r);
  v.leaf("view_width", p.view_width);
  v.leaf("view_high", p.view_high);
  v.leaf("synch_see", p.synch_see);
  v.leaf("focus_dist", p.focus_dist);
  v.leaf("focus_dir", p.focus_dir);
  v.leaf("see_counter", p.see_counter);
  v.leaf("gaussian_see", p.gaussian_see);
  v.leaf("arm_timer", p.arm_timer);
  visit(v, "arm_target", p.arm_target);
  v.leaf("attention_side", p.attention_side);
  v.leaf("attention_unum", p.attention_unum);
  v.leaf("catch_ban", p.catch_ban);
  v.leaf("goalie_moves_since_catch", p.goalie_moves_since_catch);
  v.leaf("yellow_cards", p.yellow_cards);
  v.leaf("red_card", p.red_card);
  v.leaf("foul_count", p.foul_count);
  v.leaf("hear_capacity_our", p.hear_capacity_our);
  v.leaf("hear_capacity_opp", p.hear_capacity_opp);
  visit(v, "ear_complete", p.ear_complete);
  visit(v, "ear_partial", p.ear_partial);
  v.leaf("collided_ball", p.collided_ball);
  v.leaf("collided_player", p.collided_player);
  v.leaf("collided_post", p.collided_post);
}

template <class V, Is<RefereeMessage> T>
void visit_fields(V& v, T& m) {
  v.leaf("time", m.time);
  v.leaf("text", m.text);
}

template <class V, Is<World> T>
void visit_fields(V& v, T& w) {
  visit(v, "ball", w.ball);
  visit(v, "players", w.players);
  v.leaf("mode", w.mode);
  v.leaf("time", w.time);
  v.leaf("stoppage", w.stoppage);
  visit(v, "score", w.score);
  visit(v, "pen_score", w.pen_score);
  visit(v, "pen_miss", w.pen_miss);
  v.leaf("pen_taken", w.pen_taken);
  visit(v, "team_names", w.team_names);
  v.leaf("ball_holder", w.ball_holder);
  visit(v, "wind_vector", w.wind_vector);
  v.leaf("wind_rand", w.wind_rand);
}

// --- the walk ---------------------------------------------------------------------------------

/// Visits `x` under `name`: a leaf, a container, or a value with visit_fields (found by
/// argument-dependent lookup) or a static visit_state (for classes with private state).
template <class V, class T>
void visit(V& v, std::string_view name, T& x) {
  using U = std::remove_const_t<T>;
  if constexpr (StateLeaf<T>) {
    v.leaf(name, x);
  } else if constexpr (detail::IsStdArray<U>::value) {
    v.enter(name);
    detail::visit_elements(v, x);
    v.leave();
  } else if constexpr (detail::IsVector<U>::value) {
    v.enter(name);
    std::size_t n = x.size();
    v.leaf("size", n);
    if constexpr (V::mutates) x.resize(n);
    detail::visit_elements(v, x);
    v.leave();
  } else if constexpr (detail::IsOptional<U>::value) {
    v.enter(name);
    bool has = x.has_value();
    v.leaf("has", has);
    if constexpr (V::mutates) {
      if (has && !x) x.emplace();
      if (!has) x.reset();
    }
    if (x) visit(v, "value", *x);
    v.leave();
  } else if constexpr (detail::IsSet<U>::value) {
    // Walked as its sorted elements; a writing visitor rebuilds the set from them.
    std::vector<typename U::value_type> elements(x.begin(), x.end());
    visit(v, name, elements);
    if constexpr (V::mutates) x = U(elements.begin(), elements.end());
  } else if constexpr (requires { U::visit_state(v, x); }) {
    v.enter(name);
    U::visit_state(v, x);
    v.leave();
  } else {
    v.enter(name);
    visit_fields(v, x);
    v.leave();
  }
}

}  // namespace sim
