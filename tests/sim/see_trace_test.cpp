// The see messages of the real server (observation.jsonl: v19 observers in synch-see mode;
// observation_v17.jsonl: one v17 observer in classic mode, every width x quality) against ours.
// The scenario is driven through a Simulator from the trace's own trainer and player commands,
// as the conformance replay does; every recorded see is then compared with the one we build at
// the same moment:
//  * the schedule: which rounds carry a see, and (classic mode) whether it came before the
//    cycle's commands or after them. A player's counter phase (and, classic, the phase of the
//    cycle in the 37.5 ms grid) depends on warm-up cycles before round 0; it is derived from the
//    first recorded sees and then has to reproduce every later one;
//  * every entry: exactly the same text, or, where the server draws at random (change terms,
//    team name, number), one of the other allowed forms with identical deterministic fields.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "sim/see.hpp"
#include "sim/see_text.hpp"
#include "sim/simulator.hpp"
#include "tools/lib/conform_trace.hpp"

namespace {

using pitch::conform::Trace;
using pitch::conform::TrainerCommand;
using sim::See;
using sim::SeenKind;
using sim::SeenObject;

const std::string kData = PITCH_TEST_DATA;

/// The recorded see messages of one round for one player, split by when they arrived.
struct RecordedSees {
  std::vector<std::string> before_sense_body;  ///< classic tries after the previous round's commands
  std::vector<std::string> after_sense_body;   ///< tries after this round's step
};

/// received[round][player index]
using Received = std::vector<std::vector<RecordedSees>>;

Received read_received(const Trace& t) {
  Received out(t.rounds.size(), std::vector<RecordedSees>(t.players.size()));
  std::ifstream in(t.path);
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json row = nlohmann::json::parse(line);
    if (row.value("type", "") != "cycle") continue;
    const int round = row.at("round").get<int>();
    const auto& received = row.at("received");
    for (std::size_t i = 0; i < t.players.size(); ++i) {
      if (!received.contains(t.players[i].id)) continue;
      bool body_seen = false;
      for (const auto& m : received.at(t.players[i].id)) {
        const std::string msg = m.get<std::string>();
        if (msg.rfind("(sense_body", 0) == 0) body_seen = true;
        if (msg.rfind("(see ", 0) != 0) continue;
        RecordedSees& r = out[static_cast<std::size_t>(round)][i];
        (body_seen ? r.after_sense_body : r.before_sense_body).push_back(msg);
      }
    }
  }
  return out;
}

void apply_trainer(sim::Simulator& s, const TrainerCommand& c) {
  switch (c.kind) {
    case TrainerCommand::Kind::MoveBall: s.trainer_move_ball(c.pos, c.vel.value_or(sim::Vec2{0.0, 0.0})); break;
    case TrainerCommand::Kind::MovePlayer: s.trainer_move_player(c.slot, c.pos, c.dir, c.vel); break;
    case TrainerCommand::Kind::Recover: s.trainer_recover(); break;
    case TrainerCommand::Kind::ChangeMode: s.trainer_change_mode(c.mode); break;
  }
}

/// The warm-up state of one player's see schedule: its counter before round 0's commands were
/// followed by tries, and (classic mode) the phase of round 0 in the 300 ms grid.
struct Phase {
  int counter = 0;
  int grid = 0;
  bool operator==(const Phase&) const = default;
};

/// One built see: the round whose received list holds it, and where in it.
struct Produced {
  int round = 0;
  bool before_sense_body = false;
  See see;
  /// Low quality prints no distance, but the name choices used one: the same see in high
  /// quality gives each entry's noisy distance (same objects, same order).
  See shadow;
};

/// Replays the trace with the given phases; calls `on_see(player index, Produced)` for every see
/// that is due. `build` false skips building (schedule only).
template <class OnSee>
void replay(const Trace& t, const std::vector<Phase>& phases, bool build, std::uint64_t see_seed, OnSee on_see) {
  sim::SimulatorOptions options;
  options.referee_enabled = t.referee_enabled;
  sim::Simulator s(t.params, std::vector<sim::PlayerType>{t.type0}, t.seed, options);
  s.set_team_name(sim::Side::Left, "Left");
  s.set_team_name(sim::Side::Right, "Right");
  for (const auto& p : t.players) s.connect(p.side, p.unum, p.goalie, p.version);
  std::vector<sim::Rng> rngs;
  for (std::size_t i = 0; i < t.players.size(); ++i) rngs.emplace_back(see_seed, sim::StreamId::SeeNoiseBase, static_cast<int>(i));

  sim::Rng scratch(see_seed, 0x999);
  auto tries = [&](std::size_t i, int count, bool before_sense_body, int produced_round) {
    sim::Player& p = s.world().players[static_cast<std::size_t>(t.players[i].slot)];
    for (int k = 0; k < count; ++k) {
      if (!sim::see_try(p)) continue;
      Produced out;
      out.round = produced_round;
      out.before_sense_body = before_sense_body;
      if (build) sim::build_see(s, t.players[i].slot, rngs[i], out.see);
      if (build && !p.view_high) {
        p.view_high = true;
        sim::build_see(s, t.players[i].slot, scratch, out.shadow);
        p.view_high = false;
      }
      on_see(i, out);
    }
  };

  const int last = static_cast<int>(t.rounds.size()) - 1;
  for (int r = 0; r < last; ++r) {
    const auto& round = t.rounds[static_cast<std::size_t>(r)];
    for (const auto& c : round.trainer) apply_trainer(s, c);
    for (std::size_t i = 0; i < t.players.size(); ++i) s.execute(t.players[i].slot, round.commands[i]);
    if (r == 0) {
      for (std::size_t i = 0; i < t.players.size(); ++i)
        s.world().players[static_cast<std::size_t>(t.players[i].slot)].see_counter = phases[i].counter;
    }
    // Classic tries between the commands and the next step: they arrive before round r+1's sense_body.
    for (std::size_t i = 0; i < t.players.size(); ++i) {
      const sim::Player& p = s.world().players[static_cast<std::size_t>(t.players[i].slot)];
      if (p.synch_see) continue;
      tries(i, sim::classic_see_tries(r + phases[i].grid).after_commands, true, r + 1);
    }
    s.step();
    for (std::size_t i = 0; i < t.players.size(); ++i) {
      const sim::Player& p = s.world().players[static_cast<std::size_t>(t.players[i].slot)];
      const int count = p.synch_see ? 1 : sim::classic_see_tries(r + 1 + phases[i].grid).after_step;
      tries(i, count, false, r + 1);
    }
  }
}

/// The schedule as (round, before_sense_body) → count, one map per player.
using Schedule = std::map<std::pair<int, bool>, int>;

Schedule recorded_schedule(const Received& rec, std::size_t i) {
  Schedule s;
  for (std::size_t r = 0; r < rec.size(); ++r) {
    if (!rec[r][i].before_sense_body.empty()) s[{static_cast<int>(r), true}] = static_cast<int>(rec[r][i].before_sense_body.size());
    if (!rec[r][i].after_sense_body.empty()) s[{static_cast<int>(r), false}] = static_cast<int>(rec[r][i].after_sense_body.size());
  }
  return s;
}

/// The part of a schedule up to and including round `last`.
Schedule prefix(const Schedule& s, int last) {
  Schedule out;
  for (const auto& [k, v] : s)
    if (k.first <= last) out[k] = v;
  return out;
}

/// Derives each player's phase from its first recorded sees: the candidates that reproduce the
/// schedule up to the first recorded see; while several remain that disagree later, up to the
/// next one. Returns the phases and, per player, the number of sees that were used.
std::vector<Phase> derive_phases(const Trace& t, const Received& rec, std::vector<int>& used) {
  std::vector<Phase> candidates;
  for (int grid = 0; grid < 3; ++grid)
    for (int counter = 0; counter < 8; ++counter) candidates.push_back({counter, grid});
  // The schedule of every candidate (all players at once: their schedules are independent).
  std::vector<std::vector<Schedule>> predicted(candidates.size(), std::vector<Schedule>(t.players.size()));
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    std::vector<Phase> phases(t.players.size(), candidates[k]);
    replay(t, phases, false, 0, [&](std::size_t i, const Produced& p) { ++predicted[k][i][{p.round, p.before_sense_body}]; });
  }
  std::vector<Phase> out(t.players.size());
  used.assign(t.players.size(), 0);
  for (std::size_t i = 0; i < t.players.size(); ++i) {
    const Schedule want = recorded_schedule(rec, i);
    std::vector<std::size_t> alive;
    for (std::size_t k = 0; k < candidates.size(); ++k) alive.push_back(k);
    int n_used = 0;
    for (const auto& [key, count] : want) {
      std::vector<std::size_t> next;
      for (std::size_t k : alive)
        if (prefix(predicted[k][i], key.first) == prefix(want, key.first)) next.push_back(k);
      alive = next;
      n_used += count;
      bool agree = true;
      for (std::size_t k : alive) agree = agree && predicted[k][i] == predicted[alive.front()][i];
      if (alive.empty() || agree) break;
    }
    used[i] = n_used;
    if (!alive.empty()) out[i] = candidates[alive.front()];
  }
  return out;
}

struct Tally {
  int messages = 0, messages_exact = 0, messages_random_only = 0, messages_bad = 0;
  int entries = 0, entries_exact = 0, entries_random = 0, entries_bad = 0;
  int entries_deterministic = 0, entries_deterministic_exact = 0;  ///< entries without any random part
  std::vector<std::string> failures;
  /// The random choices (an entry part kept with probability 1 - P, 0 < P < 1): how many were
  /// expected to be kept, their variance, and how many rcss and we kept.
  double kept_expected = 0.0, kept_variance = 0.0;
  int kept_rcss = 0, kept_ours = 0, random_choices = 0;

  void choice(double p, bool rcss_kept, bool ours_kept) {
    ++random_choices;
    kept_expected += 1.0 - p;
    kept_variance += p * (1.0 - p);
    kept_rcss += rcss_kept ? 1 : 0;
    kept_ours += ours_kept ? 1 : 0;
  }
};

/// The probability of dropping a part at noisy distance n, for an observer of `version`.
struct DropRule {
  double far, too_far;
  double p(double n) const { return (n - far) / (too_far - far); }
  bool random(double n) const { return p(n) > 0.0 && p(n) < 1.0; }
};

const DropRule kFlagRule{20.0, 40.0}, kBallRule{20.0, 40.0}, kUnumRule{20.0, 40.0};
DropRule team_rule(int version) {
  return version >= 18 ? DropRule{125.09596316435179, 125.09596316435179} : DropRule{40.0, 60.0};
}

/// Records the random choices of one entry pair in the tally; returns how many there were.
int count_choices(const SeenObject& rec, const SeenObject& ours, double n, int version, Tally& tally) {
  if (rec.close || rec.kind == SeenKind::Line) return 0;
  const int before = tally.random_choices;
  if (rec.kind != SeenKind::Player) {
    if (!rec.has_dist) return 0;  // low quality: no change terms at all
    const DropRule& rule = rec.kind == SeenKind::Ball ? kBallRule : kFlagRule;
    if (rule.random(n)) tally.choice(rule.p(n), rec.has_change, ours.has_change);
    return tally.random_choices - before;
  }
  const DropRule team = team_rule(version);
  if (team.random(n)) tally.choice(team.p(n), rec.team_known, ours.team_known);
  if (rec.team_known && ours.team_known && kUnumRule.random(n))
    tally.choice(kUnumRule.p(n), rec.unum > 0, ours.unum > 0);
  return tally.random_choices - before;
}


/// Compares one entry; true if it matches exactly or differs only where the server draws.
/// `n` is the noisy distance of the entry (printed, or from the high-quality shadow).
bool entry_allowed(const SeenObject& rec, const SeenObject& ours, double n, int version, std::string& why) {
  const DropRule &flag = kFlagRule, &ball = kBallRule, &unum = kUnumRule;
  const DropRule team = team_rule(version);
  if (rec.kind != ours.kind || rec.close != ours.close || rec.id != ours.id) return why = "different object", false;
  if (rec.has_dist != ours.has_dist || rec.dist != ours.dist) return why = "distance", false;
  if (rec.dir != ours.dir) return why = "direction", false;
  if (rec.kind != SeenKind::Player || rec.close) {
    if (rec.has_change == ours.has_change) {
      if (rec.dist_change != ours.dist_change || rec.dir_change != ours.dir_change) return why = "change terms", false;
      return true;
    }
    const DropRule& rule = rec.kind == SeenKind::Ball ? ball : flag;
    if (rec.close || !rule.random(n)) return why = "change terms present/absent where that is not random", false;
    return true;
  }
  if (rec.team_known != ours.team_known) {
    if (!team.random(n)) return why = "team name present/absent where that is not random", false;
    return true;
  }
  if (!rec.team_known) return true;
  if (rec.team != ours.team) return why = "team", false;
  const bool rec_unum = rec.unum > 0, our_unum = ours.unum > 0;
  if (rec_unum != our_unum) {
    if (!unum.random(n)) return why = "number present/absent where that is not random", false;
    return rec.action == ours.action || (why = "action flag", false);
  }
  if (rec.unum != ours.unum || rec.goalie != ours.goalie) return why = "number", false;
  if (rec.has_change != ours.has_change || rec.dist_change != ours.dist_change || rec.dir_change != ours.dir_change)
    return why = "player change terms", false;
  if (rec.has_body_head != ours.has_body_head || rec.body_dir != ours.body_dir || rec.head_dir != ours.head_dir)
    return why = "body/head", false;
  if (rec.pointing != ours.pointing || rec.action != ours.action) return why = "pointing/action", false;
  return true;
}

void compare_message(const std::string& recorded, const See& ours, const See& shadow, const sim::SeeTextStyle& style,
                     const std::string& where, Tally& tally) {
  ++tally.messages;
  const std::string text = sim::format_see(ours, style);
  const See rec = sim::parse_see(recorded, style);
  EXPECT_EQ(sim::format_see(rec, style), recorded) << "round trip of " << where;
  const See mine = sim::parse_see(text, style);
  if (rec.time != mine.time || rec.objects.size() != mine.objects.size()) {
    ++tally.messages_bad;
    tally.entries += static_cast<int>(rec.objects.size());
    tally.entries_bad += static_cast<int>(rec.objects.size());
    tally.failures.push_back(where + ": different objects\n  rcss: " + recorded + "\n  ours: " + text);
    return;
  }
  bool bad = false;
  for (std::size_t k = 0; k < rec.objects.size(); ++k) {
    ++tally.entries;
    const std::string a = sim::format_see_object(rec.objects[k], style);
    const std::string b = sim::format_see_object(mine.objects[k], style);
    const double n = rec.objects[k].has_dist ? rec.objects[k].dist : shadow.objects.at(k).dist;
    const bool random = rec.objects[k].kind == mine.objects[k].kind &&
                        count_choices(rec.objects[k], mine.objects[k], n, style.version, tally) > 0;
    if (!random) ++tally.entries_deterministic;
    if (!random && a == b) ++tally.entries_deterministic_exact;
    if (a == b) {
      ++tally.entries_exact;
      continue;
    }
    std::string why;
    if (entry_allowed(rec.objects[k], mine.objects[k], n, style.version, why)) {
      ++tally.entries_random;
    } else {
      ++tally.entries_bad;
      bad = true;
      tally.failures.push_back(where + ": " + why + ": rcss " + a + " ours " + b);
    }
  }
  if (bad) ++tally.messages_bad;
  else if (text == recorded) ++tally.messages_exact;
  else ++tally.messages_random_only;
}

struct FileResult {
  Tally tally;
  int schedule_sees = 0;
  bool schedule_ok = true;
};

FileResult check_file(const std::string& name) {
  FileResult result;
  const Trace t = pitch::conform::read_trace(kData + "/rcss/" + name);
  const Received rec = read_received(t);
  std::vector<int> used;
  const std::vector<Phase> phases = derive_phases(t, rec, used);

  // Replay with the derived phases, building every see.
  std::vector<std::vector<Produced>> produced(t.players.size());
  replay(t, phases, true, 20240101, [&](std::size_t i, const Produced& p) { produced[i].push_back(p); });

  for (std::size_t i = 0; i < t.players.size(); ++i) {
    const sim::SeeTextStyle style{t.players[i].version, {"Left", "Right"}};
    Schedule ours;
    for (const Produced& p : produced[i]) ++ours[{p.round, p.before_sense_body}];
    const Schedule want = recorded_schedule(rec, i);
    int n = 0;
    for (const auto& [k, v] : want) n += v;
    result.schedule_sees += n;
    if (ours != want) {
      result.schedule_ok = false;
      ADD_FAILURE() << name << " " << t.players[i].id << ": see schedule differs (phase counter " << phases[i].counter
                    << ", grid " << phases[i].grid << ")";
      continue;
    }
    std::cout << "[ see      ] " << name << " " << t.players[i].id << " (v" << t.players[i].version << "): " << n
              << " sees, phase derived from the first " << used[i] << "\n";
    // Same schedule: compare the messages in order.
    std::map<std::pair<int, bool>, int> index;
    for (const Produced& p : produced[i]) {
      const RecordedSees& r = rec[static_cast<std::size_t>(p.round)][i];
      const auto& list = p.before_sense_body ? r.before_sense_body : r.after_sense_body;
      const int k = index[{p.round, p.before_sense_body}]++;
      const std::string where = name + " round " + std::to_string(p.round) + " " + t.players[i].id;
      compare_message(list[static_cast<std::size_t>(k)], p.see, p.shadow, style, where, result.tally);
    }
  }
  const Tally& y = result.tally;
  std::cout << "[ see      ] " << name << ": " << y.messages << " see messages: " << y.messages_exact << " identical, "
            << y.messages_random_only << " differing only in random parts, " << y.messages_bad << " wrong; "
            << y.entries << " entries: " << y.entries_exact << " identical, " << y.entries_random
            << " another allowed random form, " << y.entries_bad << " wrong\n";
  std::cout << "[ see      ] " << name << ": " << y.entries_deterministic << " entries without a random part, "
            << y.entries_deterministic_exact << " of them identical\n";
  std::cout << "[ see      ] " << name << ": " << y.random_choices << " random choices (0 < P < 1): kept "
            << y.kept_rcss << " by rcss, " << y.kept_ours << " by us, " << y.kept_expected << " +- "
            << std::sqrt(y.kept_variance) << " expected\n";
  for (std::size_t k = 0; k < y.failures.size() && k < 20; ++k) std::cout << "  " << y.failures[k] << "\n";
  return result;
}

/// Both the server's and our random choices agree with P = (n - far)/(too_far - far): the number
/// of parts kept lies within 4 standard deviations of its expectation (spec §8.3).
void expect_choices_consistent(const Tally& y) {
  ASSERT_GT(y.random_choices, 50);
  const double sd = std::sqrt(y.kept_variance);
  EXPECT_NEAR(y.kept_rcss, y.kept_expected, 4.0 * sd) << "the server's choices do not fit the model";
  EXPECT_NEAR(y.kept_ours, y.kept_expected, 4.0 * sd) << "our choices do not fit the model";
}

TEST(SeeTrace, V19SynchSeeObserversMatchTheServer) {
  const FileResult r = check_file("observation.jsonl");
  EXPECT_TRUE(r.schedule_ok);
  EXPECT_GT(r.tally.messages, 100);
  EXPECT_EQ(r.tally.messages, r.schedule_sees);
  EXPECT_EQ(r.tally.messages_bad, 0);
  EXPECT_EQ(r.tally.entries_bad, 0);
  // Most entries carry nothing random; the rest must not all be the other form.
  EXPECT_GT(r.tally.entries_exact, r.tally.entries * 3 / 4);
  EXPECT_EQ(r.tally.entries_deterministic_exact, r.tally.entries_deterministic);
  expect_choices_consistent(r.tally);
}

TEST(SeeTrace, V17ClassicObserverEveryWidthAndQualityMatchesTheServer) {
  const FileResult r = check_file("observation_v17.jsonl");
  EXPECT_TRUE(r.schedule_ok);
  EXPECT_GT(r.tally.messages, 100);
  EXPECT_EQ(r.tally.messages, r.schedule_sees);
  EXPECT_EQ(r.tally.messages_bad, 0);
  EXPECT_EQ(r.tally.entries_bad, 0);
  EXPECT_GT(r.tally.entries_exact, r.tally.entries * 3 / 4);
  EXPECT_EQ(r.tally.entries_deterministic_exact, r.tally.entries_deterministic);
  expect_choices_consistent(r.tally);
}

}  // namespace
