#include "tools/stats/stats_row.hpp"

#include <cmath>
#include <cstddef>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace pitch {
namespace {

using ojson = nlohmann::ordered_json;

// The per-side counts of the batch row after shots and possession, in its order.
struct Count {
  const char* key;
  int TeamStats::*field;
};
constexpr Count kRowCounts[] = {{"passes", &TeamStats::passes},
                                {"offsides", &TeamStats::offsides},
                                {"fouls", &TeamStats::fouls},
                                {"yellow_cards", &TeamStats::yellow_cards},
                                {"red_cards", &TeamStats::red_cards},
                                {"corner_kicks", &TeamStats::corner_kicks},
                                {"free_kicks", &TeamStats::free_kicks}};

ojson completion(double v) { return std::isnan(v) ? ojson(nullptr) : ojson(v); }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_number(double v) { return std::isnan(v) ? std::string() : fmt::format("{}", v); }

}  // namespace

std::string stats_line(const LogStats& s) {
  const auto& t = s.stats.team;
  ojson j;
  j["log"] = s.path;
  j["version"] = s.version;
  j["left"] = s.teams[0];
  j["right"] = s.teams[1];
  j["score"] = s.score;
  j["penalty_score"] = s.penalty_score;
  j["penalties"] = s.penalties;
  j["shots"] = {t[0].shots, t[1].shots};
  j["possession"] = {s.stats.possession_share(0), s.stats.possession_share(1)};
  j["possession_cycles"] = {t[0].possession_cycles, t[1].possession_cycles};
  for (const Count& c : kRowCounts) j[c.key] = {t[0].*c.field, t[1].*c.field};
  j["play_on_cycles"] = s.stats.play_on_cycles;
  j["cycles"] = s.cycles;
  j["passes_attempted"] = s.pass_attempts;
  j["pass_completion"] = {completion(s.pass_completion(0)), completion(s.pass_completion(1))};
  j["kick_offs"] = s.extras.kick_offs;
  j["goals_by_half"] = s.extras.goals_by_half;
  j["ball_third_cycles"] = s.extras.ball_third_cycles;
  return j.dump();
}

std::string stats_csv_header() {
  std::string h = "log,version,left,right,score_l,score_r,penalty_score_l,penalty_score_r,penalties";
  for (const char* k : {"shots", "possession", "passes", "offsides", "fouls", "yellow_cards", "red_cards",
                        "corner_kicks", "free_kicks", "passes_attempted", "pass_completion", "kick_offs"})
    h += fmt::format(",{0}_l,{0}_r", k);
  h += ",play_on_cycles,cycles";
  h += ",goals_first_half_l,goals_first_half_r,goals_second_half_l,goals_second_half_r,goals_extra_time_l,"
       "goals_extra_time_r";
  return h + ",ball_left_third_cycles,ball_middle_third_cycles,ball_right_third_cycles";
}

std::string stats_csv_row(const LogStats& s) {
  const auto& t = s.stats.team;
  std::string r = fmt::format("{},{},{},{},{},{},{},{},{}", csv_field(s.path), s.version, csv_field(s.teams[0]),
                              csv_field(s.teams[1]), s.score[0], s.score[1], s.penalty_score[0], s.penalty_score[1],
                              s.penalties ? "true" : "false");
  r += fmt::format(",{},{}", t[0].shots, t[1].shots);
  r += fmt::format(",{},{}", s.stats.possession_share(0), s.stats.possession_share(1));
  for (const Count& c : kRowCounts) r += fmt::format(",{},{}", t[0].*c.field, t[1].*c.field);
  r += fmt::format(",{},{}", s.pass_attempts[0], s.pass_attempts[1]);
  r += fmt::format(",{},{}", csv_number(s.pass_completion(0)), csv_number(s.pass_completion(1)));
  r += fmt::format(",{},{}", s.extras.kick_offs[0], s.extras.kick_offs[1]);
  r += fmt::format(",{},{}", s.stats.play_on_cycles, s.cycles);
  // Two normal halves and extra time: halves beyond the second (nr_normal_halfs > 2) are
  // counted in the JSON line only.
  const auto& g = s.extras.goals_by_half;
  auto goals = [&](std::size_t half, std::size_t side) { return half < g.size() ? g[half][side] : 0; };
  const std::size_t extra = g.empty() ? 0 : g.size() - 1;
  r += fmt::format(",{},{},{},{}", g.size() > 1 ? goals(0, 0) : 0, g.size() > 1 ? goals(0, 1) : 0,
                   g.size() > 2 ? goals(1, 0) : 0, g.size() > 2 ? goals(1, 1) : 0);
  r += fmt::format(",{},{}", goals(extra, 0), goals(extra, 1));
  const auto& th = s.extras.ball_third_cycles;
  return r + fmt::format(",{},{},{}", th[0], th[1], th[2]);
}

}  // namespace pitch
