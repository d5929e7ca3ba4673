#include "tools/stats/measures.hpp"

#include <array>
#include <cmath>
#include <cstddef>

#include <fmt/format.h>

namespace pitch {
namespace {

// The two per-team slots in output order: [first, second] side indices and their suffixes.
struct Order {
  std::array<std::size_t, 2> side{0, 1};
  std::array<const char*, 2> suffix{"_l", "_r"};
};

Order order_for(const std::array<std::string, 2>& teams, const Perspective& view, const std::string& source) {
  Order o;
  if (view.team.empty()) return o;
  o.suffix = {"_team", "_opp"};
  if (teams[0] == view.team) return o;
  if (teams[1] == view.team) {
    o.side = {1, 0};
    return o;
  }
  throw PerspectiveError(fmt::format("{}: team '{}' played neither side (left '{}', right '{}')", source, view.team,
                                     teams[0], teams[1]));
}

class Builder {
 public:
  Builder(MatchMeasures& m, const Order& o) : m_(m), o_(o) {}
  /// One value per team: `of(side index)`.
  template <class F>
  void per_team(const char* name, F of) {
    for (std::size_t k = 0; k < 2; ++k) m_.values.emplace_back(std::string(name) + o_.suffix[k], of(o_.side[k]));
  }
  void per_match(const char* name, double v) { m_.values.emplace_back(name, v); }

 private:
  MatchMeasures& m_;
  const Order& o_;
};

double share(long part, long whole) {
  return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : std::nan("");
}

// The statistics both sources have, in the batch row's order.
void add_row_counts(Builder& b, const MatchStats& s, const std::array<int, 2>& score) {
  b.per_team("goals", [&](std::size_t t) { return score[t]; });
  b.per_team("shots", [&](std::size_t t) { return s.team[t].shots; });
  b.per_team("possession", [&](std::size_t t) { return s.possession_share(static_cast<int>(t)); });
  b.per_team("passes", [&](std::size_t t) { return s.team[t].passes; });
  b.per_team("offsides", [&](std::size_t t) { return s.team[t].offsides; });
  b.per_team("fouls", [&](std::size_t t) { return s.team[t].fouls; });
  b.per_team("yellow_cards", [&](std::size_t t) { return s.team[t].yellow_cards; });
  b.per_team("red_cards", [&](std::size_t t) { return s.team[t].red_cards; });
  b.per_team("corner_kicks", [&](std::size_t t) { return s.team[t].corner_kicks; });
  b.per_team("free_kicks", [&](std::size_t t) { return s.team[t].free_kicks; });
}

}  // namespace

MatchMeasures measures_of(const LogStats& s, const Perspective& view) {
  MatchMeasures m;
  m.source = s.path;
  const Order o = order_for(s.teams, view, s.path);
  Builder b(m, o);
  add_row_counts(b, s.stats, s.score);
  b.per_match("play_on_cycles", static_cast<double>(s.stats.play_on_cycles));
  b.per_match("cycles", s.cycles);
  b.per_team("passes_attempted", [&](std::size_t t) { return s.pass_attempts[t]; });
  b.per_team("pass_completion", [&](std::size_t t) { return s.pass_completion(static_cast<int>(t)); });
  b.per_team("kick_offs", [&](std::size_t t) { return s.extras.kick_offs[t]; });
  if (s.extras.goals_by_half.size() >= 3) {  // two normal halves and extra time
    b.per_team("goals_first_half", [&](std::size_t t) { return s.extras.goals_by_half[0][t]; });
    b.per_team("goals_second_half", [&](std::size_t t) { return s.extras.goals_by_half[1][t]; });
  }
  const auto& thirds = s.extras.ball_third_cycles;
  const long in_play = thirds[0] + thirds[1] + thirds[2];
  // The left team attacks the right third (x > 17.5 m), the right team the left third.
  b.per_team("attacking_third", [&](std::size_t t) { return share(thirds[t == 0 ? 2 : 0], in_play); });
  b.per_match("middle_third", share(thirds[1], in_play));
  return m;
}

MatchMeasures measures_of(const MatchRow& row, const Perspective& view, const std::string& source) {
  MatchMeasures m;
  m.source = source;
  const Order o = order_for(row.teams, view, source);
  Builder b(m, o);
  add_row_counts(b, row.stats, row.score);
  b.per_match("play_on_cycles", static_cast<double>(row.stats.play_on_cycles));
  b.per_match("cycles", row.cycles);
  return m;
}

}  // namespace pitch
