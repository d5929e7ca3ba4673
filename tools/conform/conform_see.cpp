// How the see comparison works: the schedule is derived first (a replay per candidate phase,
// building nothing), then one replay with the derived phases builds every see, and each is
// compared entry by entry with the recorded one at the same place of the same round.
#include "tools/conform/conform_see.hpp"

#include <array>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "sim/match.hpp"
#include "sim/see.hpp"
#include "sim/text/see_text.hpp"
#include "sim/simulator.hpp"

namespace pitch::conform {

void SeeTally::add(const SeeTally& o) {
  messages += o.messages;
  messages_exact += o.messages_exact;
  messages_random_only += o.messages_random_only;
  messages_bad += o.messages_bad;
  entries += o.entries;
  entries_exact += o.entries_exact;
  entries_random += o.entries_random;
  entries_bad += o.entries_bad;
  entries_deterministic += o.entries_deterministic;
  entries_deterministic_exact += o.entries_deterministic_exact;
  form_change += o.form_change;
  form_team += o.form_team;
  form_unum += o.form_unum;
  form_change_rcss_dropped += o.form_change_rcss_dropped;
  form_team_rcss_dropped += o.form_team_rcss_dropped;
  form_unum_rcss_dropped += o.form_unum_rcss_dropped;
  kept_expected += o.kept_expected;
  kept_variance += o.kept_variance;
  kept_rcss += o.kept_rcss;
  kept_ours += o.kept_ours;
  random_choices += o.random_choices;
}

namespace {

using sim::See;
using sim::SeenKind;
using sim::SeenObject;

/// The recorded see messages of one round for one player, split by when they arrived.
struct RecordedSees {
  std::vector<std::string> before_sense_body;  ///< classic tries after the previous round's commands
  std::vector<std::string> after_sense_body;   ///< tries after this round's step
};

/// rec[round][player index]
using RecordedRounds = std::vector<std::vector<RecordedSees>>;

RecordedRounds read_recorded_sees(const Trace& t) {
  RecordedRounds out(t.rounds.size(), std::vector<RecordedSees>(t.players.size()));
  std::ifstream in(t.path, std::ios::binary);
  if (!in) throw TraceError(t.path, 0, "cannot open");
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    nlohmann::json row;
    try {
      row = nlohmann::json::parse(line);
    } catch (const nlohmann::json::parse_error& e) {
      throw TraceError(t.path, line_no, std::string("invalid JSON: ") + e.what());
    }
    if (!row.is_object() || row.value("type", "") != "cycle") continue;
    const auto round = row.find("round");
    if (round == row.end() || !round->is_number_integer() || round->get<long>() < 0 ||
        round->get<long>() >= static_cast<long>(t.rounds.size()))
      throw TraceError(t.path, line_no, "round: not a round of this trace");
    const auto received = row.find("received");
    if (received == row.end() || !received->is_object()) continue;
    for (std::size_t i = 0; i < t.players.size(); ++i) {
      const auto list = received->find(t.players[i].id);
      if (list == received->end() || !list->is_array()) continue;
      bool body_seen = false;
      for (const auto& m : *list) {
        if (!m.is_string()) continue;  // read_received reports it
        const std::string& msg = m.get_ref<const std::string&>();
        if (msg.rfind("(sense_body", 0) == 0) body_seen = true;
        if (msg.rfind("(see ", 0) != 0) continue;
        RecordedSees& r = out[static_cast<std::size_t>(round->get<long>())][i];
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

/// The team names the replay gives the simulator (the trace's, else Left / Right).
std::array<std::string, 2> team_names(const Trace& t) {
  std::array<std::string, 2> names = {"", ""};
  for (const TracePlayer& p : t.players) {
    std::string& n = names[static_cast<std::size_t>(sim::side_index(p.side))];
    if (n.empty()) n = p.team;
  }
  if (names[0].empty()) names[0] = "Left";
  if (names[1].empty()) names[1] = "Right";
  return names;
}

/// The warm-up state of one player's see schedule: its counter before round 0's commands were
/// followed by tries, and (classic mode) the phase of round 0 in the 300 ms grid.
struct Phase {
  int counter = 0;
  int grid = 0;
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
  sim::Simulator stadium(t.params, std::vector<sim::PlayerType>{t.type0}, t.seed, options);
  const auto names = team_names(t);
  stadium.set_team_name(sim::Side::Left, names[0]);
  stadium.set_team_name(sim::Side::Right, names[1]);
  for (const auto& p : t.players) stadium.connect(p.side, p.unum, p.goalie, p.version);
  // The recorded commands in the trace's order; the trainer kicks off; the sees are built
  // here, on the schedule under test, so the match builds no percepts of its own.
  sim::MatchOptions match_options;
  match_options.auto_kick_off = false;
  match_options.perceive = false;
  std::vector<std::size_t> index_of_slot(sim::kNumPlayers, 0);
  for (std::size_t i = 0; i < t.players.size(); ++i) {
    match_options.fixed_order.push_back(t.players[i].slot);
    index_of_slot[static_cast<std::size_t>(t.players[i].slot)] = i;
  }
  sim::Match match(std::move(stadium), t.seed, std::move(match_options));
  sim::Simulator& s = match.sim();
  std::vector<sim::Rng> rngs;
  for (std::size_t i = 0; i < t.players.size(); ++i) rngs.emplace_back(see_seed, sim::StreamId::SeeNoiseBase, static_cast<int>(i));

  sim::Rng scratch(see_seed, 0x999);
  auto tries = [&](std::size_t i, int count, bool before_sense_body, int produced_round) {
    sim::Player& p = s.world().at(t.players[i].slot);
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

  struct RoundSees final : sim::CycleDriver {
    const Trace& t;
    const std::vector<Phase>& phases;
    const std::vector<std::size_t>& index_of_slot;
    decltype(tries)& see_tries;
    int r = 0;
    RoundSees(const Trace& trace, const std::vector<Phase>& ph, const std::vector<std::size_t>& index, decltype(tries)& st)
        : t(trace), phases(ph), index_of_slot(index), see_tries(st) {}
    const sim::Player& player(const sim::Match& m, std::size_t i) const {
      return m.world().at(t.players[i].slot);
    }

    void before_commands(sim::Match& m) override {
      for (const auto& c : t.rounds[static_cast<std::size_t>(r)].trainer) apply_trainer(m.sim(), c);
    }
    void decide(const sim::Match&, int slot, sim::Commands& out) override {
      out = t.rounds[static_cast<std::size_t>(r)].commands[index_of_slot[static_cast<std::size_t>(slot)]];
    }
    void after_commands(sim::Match& m) override {
      if (r == 0) {
        for (std::size_t i = 0; i < t.players.size(); ++i)
          m.sim().world().at(t.players[i].slot).see_counter = phases[i].counter;
      }
      // Classic tries between the commands and the next step: they arrive before round r+1's sense_body.
      for (std::size_t i = 0; i < t.players.size(); ++i) {
        if (player(m, i).synch_see) continue;
        see_tries(i, sim::classic_see_tries(r + phases[i].grid).after_commands, true, r + 1);
      }
    }
    void after_step(sim::Match& m) override {
      for (std::size_t i = 0; i < t.players.size(); ++i) {
        const int count = player(m, i).synch_see ? 1 : sim::classic_see_tries(r + 1 + phases[i].grid).after_step;
        see_tries(i, count, false, r + 1);
      }
    }
  } driver(t, phases, index_of_slot, tries);

  const int last = static_cast<int>(t.rounds.size()) - 1;
  for (int r = 0; r < last; ++r) {
    driver.r = r;
    match.play_cycle(driver);
  }
}

/// The schedule as (round, before_sense_body) → count, one map per player.
using Schedule = std::map<std::pair<int, bool>, int>;

Schedule recorded_schedule(const RecordedRounds& rec, std::size_t i) {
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
std::vector<Phase> derive_phases(const Trace& t, const RecordedRounds& rec, std::vector<int>& used) {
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

void choice(SeeTally& y, double p, bool rcss_kept, bool ours_kept) {
  ++y.random_choices;
  y.kept_expected += 1.0 - p;
  y.kept_variance += p * (1.0 - p);
  y.kept_rcss += rcss_kept ? 1 : 0;
  y.kept_ours += ours_kept ? 1 : 0;
}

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
int count_choices(const SeenObject& rec, const SeenObject& ours, double n, int version, SeeTally& y) {
  if (rec.close || rec.kind == SeenKind::Line) return 0;
  const int before = y.random_choices;
  if (rec.kind != SeenKind::Player) {
    if (!rec.has_dist) return 0;  // low quality: no change terms at all
    const DropRule& rule = rec.kind == SeenKind::Ball ? kBallRule : kFlagRule;
    if (rule.random(n)) choice(y, rule.p(n), rec.has_change, ours.has_change);
    return y.random_choices - before;
  }
  const DropRule team = team_rule(version);
  if (team.random(n)) choice(y, team.p(n), rec.team_known, ours.team_known);
  if (rec.team_known && ours.team_known && kUnumRule.random(n)) choice(y, kUnumRule.p(n), rec.unum > 0, ours.unum > 0);
  return y.random_choices - before;
}

/// Which random form an allowed difference is.
enum class Form { None, Change, Team, Unum };

/// Compares one entry; true if it matches exactly or differs only where the server draws.
/// `n` is the noisy distance of the entry (printed, or from the high-quality shadow).
bool entry_allowed(const SeenObject& rec, const SeenObject& ours, double n, int version, std::string& why,
                   Form& form) {
  const DropRule team = team_rule(version);
  form = Form::None;
  if (rec.kind != ours.kind || rec.close != ours.close || rec.id != ours.id) return why = "different object", false;
  if (rec.has_dist != ours.has_dist || rec.dist != ours.dist) return why = "distance", false;
  if (rec.dir != ours.dir) return why = "direction", false;
  if (rec.kind != SeenKind::Player || rec.close) {
    if (rec.has_change == ours.has_change) {
      if (rec.dist_change != ours.dist_change || rec.dir_change != ours.dir_change) return why = "change terms", false;
      return true;
    }
    const DropRule& rule = rec.kind == SeenKind::Ball ? kBallRule : kFlagRule;
    if (rec.close || !rule.random(n)) return why = "change terms present/absent where that is not random", false;
    form = Form::Change;
    return true;
  }
  if (rec.team_known != ours.team_known) {
    if (!team.random(n)) return why = "team name present/absent where that is not random", false;
    form = Form::Team;
    return true;
  }
  if (!rec.team_known) return true;
  if (rec.team != ours.team) return why = "team", false;
  const bool rec_unum = rec.unum > 0, our_unum = ours.unum > 0;
  if (rec_unum != our_unum) {
    if (!kUnumRule.random(n)) return why = "number present/absent where that is not random", false;
    if (rec.action != ours.action) return why = "action flag", false;
    form = Form::Unum;
    return true;
  }
  if (rec.unum != ours.unum || rec.goalie != ours.goalie) return why = "number", false;
  if (rec.has_change != ours.has_change || rec.dist_change != ours.dist_change || rec.dir_change != ours.dir_change)
    return why = "player change terms", false;
  if (rec.has_body_head != ours.has_body_head || rec.body_dir != ours.body_dir || rec.head_dir != ours.head_dir)
    return why = "body/head", false;
  if (rec.pointing != ours.pointing || rec.action != ours.action) return why = "pointing/action", false;
  return true;
}

/// Compares one message into `m` (its tally, and the first difference when it is wrong).
void compare_message(const std::string& recorded, const See& ours, const See& shadow, const sim::SeeTextStyle& style,
                     SeeMessageResult& m) {
  SeeTally& y = m.tally;
  ++y.messages;
  const std::string text = sim::format_see(ours, style);
  auto wrong_message = [&](const std::string& why, int entries) {
    ++y.messages_bad;
    y.entries += entries;
    y.entries_bad += entries;
    m.why = why;
    m.ours = text;
    m.rec = recorded;
  };
  See rec, mine;
  try {
    rec = sim::parse_see(recorded, style);
  } catch (const std::exception& e) {
    return wrong_message(std::string("recorded see does not parse: ") + e.what(), 0);
  }
  if (sim::format_see(rec, style) != recorded) {
    return wrong_message("recorded see is not written back the same (parse/format round trip)",
                         static_cast<int>(rec.objects.size()));
  }
  mine = sim::parse_see(text, style);
  if (rec.time != mine.time || rec.objects.size() != mine.objects.size())
    return wrong_message("different objects", static_cast<int>(rec.objects.size()));
  bool bad = false;
  for (std::size_t k = 0; k < rec.objects.size(); ++k) {
    ++y.entries;
    const std::string a = sim::format_see_object(rec.objects[k], style);
    const std::string b = sim::format_see_object(mine.objects[k], style);
    const double n = rec.objects[k].has_dist ? rec.objects[k].dist : shadow.objects.at(k).dist;
    const bool random = rec.objects[k].kind == mine.objects[k].kind &&
                        count_choices(rec.objects[k], mine.objects[k], n, style.version, y) > 0;
    if (!random) ++y.entries_deterministic;
    if (!random && a == b) ++y.entries_deterministic_exact;
    if (a == b) {
      ++y.entries_exact;
      continue;
    }
    std::string why;
    Form form = Form::None;
    if (entry_allowed(rec.objects[k], mine.objects[k], n, style.version, why, form)) {
      ++y.entries_random;
      const SeenObject& r = rec.objects[k];
      if (form == Form::Change) ++y.form_change, y.form_change_rcss_dropped += r.has_change ? 0 : 1;
      if (form == Form::Team) ++y.form_team, y.form_team_rcss_dropped += r.team_known ? 0 : 1;
      if (form == Form::Unum) ++y.form_unum, y.form_unum_rcss_dropped += r.unum > 0 ? 0 : 1;
    } else {
      ++y.entries_bad;
      if (!bad) {
        m.why = why + " (entry " + std::to_string(k) + ")";
        m.ours = b;
        m.rec = a;
      }
      bad = true;
    }
  }
  if (bad) ++y.messages_bad;
  else if (text == recorded) ++y.messages_exact;
  else ++y.messages_random_only;
}

}  // namespace

SeeReport compare_sees(const Trace& t, std::uint64_t see_seed) {
  SeeReport report;
  const RecordedRounds rec = read_recorded_sees(t);
  std::vector<int> used;
  const std::vector<Phase> phases = derive_phases(t, rec, used);

  // Replay with the derived phases, building every see.
  std::vector<std::vector<Produced>> produced(t.players.size());
  replay(t, phases, true, see_seed, [&](std::size_t i, const Produced& p) { produced[i].push_back(p); });

  const auto names = team_names(t);
  report.players.resize(t.players.size());
  for (std::size_t i = 0; i < t.players.size(); ++i) {
    const sim::SeeTextStyle style{t.players[i].version, {names[0], names[1]}};
    SeePlayerInfo& info = report.players[i];
    info.phase_counter = phases[i].counter;
    info.phase_grid = phases[i].grid;
    info.phase_from = used[i];
    Schedule ours;
    for (const Produced& p : produced[i]) ++ours[{p.round, p.before_sense_body}];
    const Schedule want = recorded_schedule(rec, i);
    for (const auto& [k, v] : want) info.sees += v;
    report.schedule_sees += info.sees;
    if (ours != want) {
      // Not compared message by message: each slot where the counts differ is one wrong see.
      info.schedule_ok = report.schedule_ok = false;
      Schedule all = want;
      for (const auto& [k, v] : ours) all.emplace(k, 0);
      for (const auto& [k, v] : all) {
        const int a = ours.count(k) ? ours.at(k) : 0, b = want.count(k) ? want.at(k) : 0;
        if (a == b) continue;
        SeeMessageResult m;
        m.round = k.first;
        m.player = i;
        m.tally.messages = m.tally.messages_bad = 1;
        m.why = std::string("see schedule (") + (k.second ? "before" : "after") + " sense_body; phase counter " +
                std::to_string(phases[i].counter) + ", grid " + std::to_string(phases[i].grid) + ")";
        m.ours = std::to_string(a) + " sees";
        m.rec = std::to_string(b) + " sees";
        report.total.add(m.tally);
        report.messages.push_back(std::move(m));
      }
      continue;
    }
    // Same schedule: compare the messages in order.
    std::map<std::pair<int, bool>, int> index;
    for (const Produced& p : produced[i]) {
      const RecordedSees& r = rec[static_cast<std::size_t>(p.round)][i];
      const auto& list = p.before_sense_body ? r.before_sense_body : r.after_sense_body;
      const int k = index[{p.round, p.before_sense_body}]++;
      SeeMessageResult m;
      m.round = p.round;
      m.player = i;
      compare_message(list[static_cast<std::size_t>(k)], p.see, p.shadow, style, m);
      report.total.add(m.tally);
      report.messages.push_back(std::move(m));
    }
  }
  return report;
}

}  // namespace pitch::conform
