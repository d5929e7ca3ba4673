// The replay: one Simulator per trace, driven exactly as the recording harness drove
// rcssserver (README "How the server was driven"): per round r, the trainer commands one
// at a time, then each listed player's commands, then one step; the simulated state is
// then compared with the recorded row r+1. The replay is continuous: the simulated state
// is never reset to the recorded one. The one exception is what the README lists as
// random even with noise off: a tackle's success draw takes the recorded outcome (a catch
// inside the area has probability 1, so it needs nothing).
//
// After each step a sim::Perception (seeded with the trace's seed) builds every player's
// percept; its referee messages, sense_body (in the layout of the player's protocol version)
// and hear messages are formatted and compared, text for text and in order, with the
// sense_body and hear messages of row r+1's `received`. Row 0's received (the warm-up before
// round 0) is never compared, and the final row is reached by the step of the round before it.
// The see messages (traces whose header has recorded.see) are compared by a replay of their own
// (compare_sees, tools/conform/conform_see.hpp: its schedule needs a phase derived from the
// recording); each see is counted in the row of the segment that owns the round before it.
#include "tools/conform/conform.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "sim/conf_number.hpp"
#include "sim/match.hpp"
#include "sim/perceive.hpp"
#include "sim/text/percept_text.hpp"
#include "sim/simulator.hpp"
#include "tools/exit_codes.hpp"
#include "tools/conform/conform_received.hpp"

namespace pitch::conform {
namespace {

using sim::Player;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%x", v);
  return buf;
}

/// a - b for angles in degrees, in (-180, 180].
double angle_diff_deg(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

/// The view cone width in degrees as the game log writes it (spec §4.9).
double view_width_deg(const Player& p, double visible_angle_deg) {
  const double v = sim::deg2rad(visible_angle_deg);
  double w = v;
  switch (p.view_width) {
    case sim::ViewWidth::Narrow: w = p.synch_see ? v * 2.0 / 3.0 : v * 0.5; break;
    case sim::ViewWidth::Normal: w = p.synch_see ? v * 4.0 / 3.0 : v; break;
    case sim::ViewWidth::Wide: w = v * 2.0; break;
  }
  return sim::rad2deg(w);
}

std::array<int, kNumCounters> counters_of(const Player& p) {
  const sim::Counters& c = p.count;
  return {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.say, c.tackle, c.pointto,
          c.attentionto, c.change_focus};
}

constexpr const char* kCounterLabels[kNumCounters] = {
    "kick", "dash", "turn", "catch", "move", "turn_neck", "change_view", "say", "tackle", "pointto",
    "attentionto", "change_focus"};

std::string counts_text(const std::array<int, kNumCounters>& c) {
  std::string s;
  for (int i = 0; i < kNumCounters; ++i) {
    if (i) s += ' ';
    s += std::to_string(c[static_cast<std::size_t>(i)]);
  }
  return s;
}

/// Accumulates the comparison of simulated against recorded rows into a SegmentResult.
class Comparer {
 public:
  Comparer(const Trace& trace, const Options& options, bool exact_only)
      : trace_(trace), tol_(options.tolerance), exact_only_(exact_only) {}

  /// Compares the simulator's state with the recorded state of row `round`.
  void compare(SegmentResult& s, int round, const sim::Simulator& simulator, const RecordedState& rec) {
    const sim::World& w = simulator.world();
    ++s.cycles;
    bool mode_bad = false;
    if (rec.mode && w.mode != *rec.mode) {
      discrete(s, round, "playmode", std::string(sim::playmode_name(w.mode)), std::string(sim::playmode_name(*rec.mode)));
      mode_bad = true;
    }
    if (rec.score && (w.score[0] != (*rec.score)[0] || w.score[1] != (*rec.score)[1])) {
      discrete(s, round, "score", std::to_string(w.score[0]) + ":" + std::to_string(w.score[1]),
               std::to_string((*rec.score)[0]) + ":" + std::to_string((*rec.score)[1]));
      mode_bad = true;
    }
    if (w.time != rec.time) {
      discrete(s, round, "time", std::to_string(w.time), std::to_string(rec.time));
      mode_bad = true;
    }
    if (mode_bad) ++s.mode_mismatches;

    if (rec.ball && !exact_only_) {
      const sim::Ball& b = w.ball;
      cont(s, s.pos, round, "ball", "x", b.pos.x, rec.ball->x);
      cont(s, s.pos, round, "ball", "y", b.pos.y, rec.ball->y);
      cont(s, s.vel, round, "ball", "vx", b.vel.x, rec.ball->vx);
      cont(s, s.vel, round, "ball", "vy", b.vel.y, rec.ball->vy);
    }
    for (std::size_t i = 0; i < trace_.players.size(); ++i) {
      if (!rec.players[i]) continue;
      compare_player(s, round, trace_.players[i], w.at(trace_.players[i].slot),
                     *rec.players[i], simulator.sp().visible_angle);
    }
  }

  /// Compares the percepts built after the step that produced row `round` with the sense_body
  /// and hear messages that row records.
  void compare_percepts(SegmentResult& s, int round, const ReceivedRow& rec, bool sense_body_recorded,
                        const sim::Perception& perception) {
    if (!rec.recorded) return;
    std::vector<std::string> ours;
    std::vector<const std::string*> theirs;
    for (std::size_t i = 0; i < trace_.players.size(); ++i) {
      const TracePlayer& tp = trace_.players[i];
      const sim::Percept& p = perception.percept(tp.slot);
      ours.clear();
      for (const sim::Hear& h : p.referee) ours.push_back(sim::format_hear(h));
      if (sense_body_recorded) ours.push_back(sim::format_sense_body(p.sense_body, tp.version));
      for (const sim::Hear& h : p.hears) ours.push_back(sim::format_hear(h));
      theirs.clear();
      for (const std::string& m : rec.by_player[i])
        if (m.rfind("(sense_body ", 0) == 0 || m.rfind("(hear ", 0) == 0) theirs.push_back(&m);
      const std::size_t n = std::max(ours.size(), theirs.size());
      s.messages += static_cast<int>(n);
      for (std::size_t k = 0; k < n; ++k) {
        const std::string none = "(none)";
        const std::string& a = k < ours.size() ? ours[k] : none;
        const std::string& b = k < theirs.size() ? *theirs[k] : none;
        const std::string& any = k < ours.size() ? a : b;
        const bool body = any.rfind("(sense_body ", 0) == 0;
        ++(body ? s.sense_body_messages : s.hear_messages);
        if (a == b) continue;
        ++s.message_mismatches;
        ++(body ? s.sense_body_mismatches : s.hear_mismatches);
        if (!s.first_message.set()) s.first_message = {tp.id + (body ? ".sense_body" : ".hear"), round, a, b, 0.0};
        if (!s.first.set()) s.first = s.first_message;
      }
    }
  }

  static void finish(SegmentResult& s, double tol) {
    s.pass = s.pos <= tol && s.vel <= tol && s.angle <= tol && s.stamina <= tol && s.effort <= tol &&
             s.recovery <= tol && s.capacity <= tol && s.mode_mismatches == 0 && s.state_mismatches == 0 &&
             s.message_mismatches == 0 && s.see.messages_bad == 0;
  }

 private:
  void compare_player(SegmentResult& s, int round, const TracePlayer& tp, const Player& p, const PlayerState& r,
                      double visible_angle) {
    const std::string& id = tp.id;
    if (!exact_only_) {
      cont(s, s.pos, round, id, "x", p.pos.x, r.x);
      cont(s, s.pos, round, id, "y", p.pos.y, r.y);
      cont(s, s.vel, round, id, "vx", p.vel.x, r.vx);
      cont(s, s.vel, round, id, "vy", p.vel.y, r.vy);
      const double body = sim::rad2deg(p.body);
      const double neck = sim::rad2deg(p.neck);
      cont_err(s, s.angle, round, id, "body", body, r.body, std::fabs(angle_diff_deg(body, r.body)));
      cont_err(s, s.angle, round, id, "neck", neck, r.neck, std::fabs(angle_diff_deg(neck, r.neck)));
    }
    cont(s, s.stamina, round, id, "stamina", p.stamina, r.stamina);
    cont(s, s.effort, round, id, "effort", p.effort, r.effort);
    cont(s, s.recovery, round, id, "recovery", p.recovery, r.recovery);
    cont(s, s.capacity, round, id, "capacity", p.capacity, r.capacity);

    bool bad = false;
    if (p.state != r.state) {
      discrete(s, round, id + ".state", hex(p.state), hex(r.state));
      bad = true;
    }
    const auto counts = counters_of(p);
    for (std::size_t k = 0; k < kNumCounters; ++k) {
      if (counts[k] != r.counts[k]) {
        discrete(s, round, id + ".counts." + kCounterLabels[k], counts_text(counts), counts_text(r.counts));
        bad = true;
        break;
      }
    }
    if (p.type != r.type) {
      discrete(s, round, id + ".type", std::to_string(p.type), std::to_string(r.type));
      bad = true;
    }
    const double width = view_width_deg(p, visible_angle);
    if (p.view_high != r.view_high || !(std::fabs(width - r.view_width_deg) <= tol_)) {
      discrete(s, round, id + ".view", std::string(p.view_high ? "h " : "l ") + num(width),
               std::string(r.view_high ? "h " : "l ") + num(r.view_width_deg));
      bad = true;
    }
    const double focus_dir = sim::rad2deg(p.focus_dir);
    if (!(std::fabs(p.focus_dist - r.focus_dist) <= tol_) ||
        !(std::fabs(angle_diff_deg(focus_dir, r.focus_dir_deg)) <= tol_)) {
      discrete(s, round, id + ".focus_point", num(p.focus_dist) + " " + num(focus_dir),
               num(r.focus_dist) + " " + num(r.focus_dir_deg));
      bad = true;
    }
    if (bad) ++s.state_mismatches;
  }

  void cont(SegmentResult& s, double& bucket, int round, const std::string& obj, const char* field, double sim_v,
            double rec_v) {
    cont_err(s, bucket, round, obj, field, sim_v, rec_v, std::fabs(sim_v - rec_v));
  }

  void cont_err(SegmentResult& s, double& bucket, int round, const std::string& obj, const char* field,
                double sim_v, double rec_v, double err) {
    if (std::isnan(err)) err = INFINITY;  // a NaN in the simulation is the worst error there is
    if (err > bucket) bucket = err;
    if (!(err > tol_)) return;
    if (!s.first.set()) s.first = {obj + "." + field, round, num(sim_v), num(rec_v), err};
    if (err > s.worst.error) s.worst = {obj + "." + field, round, num(sim_v), num(rec_v), err};
  }

  void discrete(SegmentResult& s, int round, const std::string& field, std::string sim_v, std::string rec_v) {
    if (!s.first.set()) s.first = {field, round, std::move(sim_v), std::move(rec_v), 0.0};
  }

  const Trace& trace_;
  double tol_;
  bool exact_only_;
};

/// One KS probe of a noise-on trace: a field of one object, read `offset` rows after a
/// repetition's first round, or at its result row (`offset` < 0).
struct Probe {
  int object = -1;  ///< -1: the ball; otherwise a TracePlayer index
  const char* field = "x";
  int offset = -1;
  std::string name;
};

double probe_value(const Probe& pr, const RecordedState& s, bool& ok) {
  ok = true;
  if (pr.object < 0) {
    if (!s.ball) return ok = false, 0.0;
    const BallState& b = *s.ball;
    const std::string_view f = pr.field;
    return f == "x" ? b.x : f == "y" ? b.y : f == "vx" ? b.vx : b.vy;
  }
  const auto& p = s.players[static_cast<std::size_t>(pr.object)];
  if (!p) return ok = false, 0.0;
  const std::string_view f = pr.field;
  return f == "x" ? p->x : f == "y" ? p->y : f == "vx" ? p->vx : p->vy;
}

double probe_value(const Probe& pr, const Trace& t, const sim::World& w) {
  const std::string_view f = pr.field;
  sim::Vec2 pos, vel;
  if (pr.object < 0) {
    pos = w.ball.pos;
    vel = w.ball.vel;
  } else {
    const Player& p = w.at(t.players[static_cast<std::size_t>(pr.object)].slot);
    pos = p.pos;
    vel = p.vel;
  }
  return f == "x" ? pos.x : f == "y" ? pos.y : f == "vx" ? vel.x : vel.y;
}

/// The fields the README gives distributions for; for another noise-on scenario, the final
/// x and y of every recorded object.
std::vector<Probe> probes_for(const Trace& t) {
  auto starts = [&](const char* prefix) { return t.scenario.rfind(prefix, 0) == 0; };
  std::vector<Probe> probes;
  if (starts("noise_dash")) {
    probes = {{0, "x", -1, ""}, {0, "y", -1, ""}};
  } else if (starts("noise_kick")) {
    probes = {{-1, "vx", 1, ""}};
  } else if (starts("noise_roll")) {
    probes = {{-1, "x", -1, ""}, {-1, "y", -1, ""}};
  } else {
    const Segment* rep = nullptr;
    for (const Segment& s : t.segments)
      if (s.rep) rep = rep ? rep : &s;
    if (rep != nullptr) {
      if (rep->final_state.ball) probes.insert(probes.end(), {{-1, "x", -1, ""}, {-1, "y", -1, ""}});
      for (std::size_t i = 0; i < t.players.size(); ++i)
        if (rep->final_state.players[i])
          probes.insert(probes.end(), {{static_cast<int>(i), "x", -1, ""}, {static_cast<int>(i), "y", -1, ""}});
    }
  }
  for (Probe& p : probes) {
    p.name = (p.object < 0 ? std::string("ball") : t.players[static_cast<std::size_t>(p.object)].id) + "." +
             p.field + (p.offset < 0 ? std::string("@final") : "@+" + std::to_string(p.offset));
  }
  return probes;
}

/// Applies one trainer command as the trainer's (move ...), (recover), (change_mode ...) do.
void apply_trainer(sim::Simulator& simulator, const TrainerCommand& c) {
  switch (c.kind) {
    case TrainerCommand::Kind::MoveBall:
      // The direction field is parsed and ignored for the ball; without a velocity it is 0.
      simulator.trainer_move_ball(c.pos, c.vel.value_or(sim::Vec2{0.0, 0.0}));
      break;
    case TrainerCommand::Kind::MovePlayer: simulator.trainer_move_player(c.slot, c.pos, c.dir, c.vel); break;
    case TrainerCommand::Kind::Recover: simulator.trainer_recover(); break;
    case TrainerCommand::Kind::ChangeMode: simulator.trainer_change_mode(c.mode); break;
  }
}

}  // namespace

bool FileResult::pass() const {
  if (!note.empty() && segments.empty() && noise_fields.empty()) return false;
  for (const SegmentResult& s : segments)
    if (!s.pass) return false;
  for (const NoiseFieldResult& f : noise_fields)
    if (!f.pass) return false;
  return !noise || noise_deterministic.pass;
}

// One recorded round as a cycle: the trainer's commands, then each player's recorded commands,
// with the tackle draws the server made (read off the next show).
struct RoundReplay final : sim::CycleDriver {
  const Trace& t;
  const Round& round;
  const Round& next;
  const std::vector<int>& trace_index_of_slot;
  int& tackles_forced;
  std::optional<sim::Rng> reseed;  ///< a repetition of a noise segment starts its physics stream afresh

  RoundReplay(const Trace& trace, const Round& r, const Round& n, const std::vector<int>& index, int& forced)
      : t(trace), round(r), next(n), trace_index_of_slot(index), tackles_forced(forced) {}

  void before_commands(sim::Match& match) override {
    if (reseed) match.sim().rng() = *reseed;
    for (const TrainerCommand& c : round.trainer) apply_trainer(match.sim(), c);
  }
  void decide(const sim::Match&, int slot, sim::Commands& out) override {
    out = round.commands[static_cast<std::size_t>(trace_index_of_slot[static_cast<std::size_t>(slot)])];
  }
  void before_execute(sim::Match& match, int slot, const sim::Command& c) override {
    const auto i = static_cast<std::size_t>(trace_index_of_slot[static_cast<std::size_t>(slot)]);
    if (c.type == sim::CommandType::Tackle && next.state && next.state->players[i]) {
      // TACKLE in the next show means the success draw was made: TACKLE alone is a success,
      // TACKLE|TACKLE_FAULT a failed draw. TACKLE_FAULT alone is a certain failure (no draw).
      const std::uint32_t bits = next.state->players[i]->state;
      if (bits & sim::TACKLE) {
        match.sim().force_next_tackle_outcome((bits & sim::TACKLE_FAULT) == 0);
        ++tackles_forced;
      }
    }
  }
};

FileResult replay_trace(const Trace& t, const Options& options) {
  FileResult out;
  out.path = t.path;
  out.scenario = t.scenario;
  out.noise = t.noise;
  out.warnings = t.warnings;

  sim::SimulatorOptions sim_options;
  sim_options.referee_enabled = t.referee_enabled;
  const sim::Params params = options.params_from_conf ? sim::as_read_from_conf(t.params) : t.params;
  const sim::PlayerType type0 = options.params_from_conf ? sim::default_player_type(params) : t.type0;
  sim::Simulator simulator(params, std::vector<sim::PlayerType>{type0}, t.seed, sim_options);
  bool named[2] = {false, false};
  for (const TracePlayer& p : t.players) {
    const int side = sim::side_index(p.side);
    if (!named[side]) simulator.set_team_name(p.side, p.team);
    named[side] = true;
  }
  if (!named[0]) simulator.set_team_name(sim::Side::Left, "Left");
  if (!named[1]) simulator.set_team_name(sim::Side::Right, "Right");
  bool old_protocol = false;
  for (const TracePlayer& p : t.players) {
    // Clients before v18 do not start in synch-see mode (spec §4.9).
    simulator.connect(p.side, p.unum, p.goalie, p.version);
    if (p.version < 18) old_protocol = true;
  }
  // The recorded run: trainer commands first, then the players' in the trace's order; the
  // trainer kicks off. The percepts are built right after each step, to be compared.
  sim::MatchOptions match_options;
  match_options.auto_kick_off = false;
  std::vector<int> trace_index_of_slot(sim::kNumPlayers, -1);
  for (std::size_t i = 0; i < t.players.size(); ++i) {
    match_options.fixed_order.push_back(t.players[i].slot);
    trace_index_of_slot[static_cast<std::size_t>(t.players[i].slot)] = static_cast<int>(i);
  }
  sim::Match match(std::move(simulator), t.seed, std::move(match_options));
  const Received received = read_received(t);

  // The segment that owns each round's commands; its row collects the comparison of row r+1.
  std::vector<int> seg_of_round(t.rounds.size(), -1);
  for (std::size_t k = 0; k < t.segments.size(); ++k)
    for (int r = t.segments[k].first_round; r <= t.segments[k].last_round; ++r)
      seg_of_round[static_cast<std::size_t>(r)] = static_cast<int>(k);

  std::vector<SegmentResult> rows(t.segments.size());
  for (std::size_t k = 0; k < t.segments.size(); ++k) rows[k].segment = t.segments[k].name;
  SegmentResult& exact = out.noise_deterministic;
  exact.segment = "(all rounds, exact fields)";
  Comparer comparer(t, options, /*exact_only=*/t.noise);

  const std::vector<Probe> probes = t.noise ? probes_for(t) : std::vector<Probe>{};
  std::vector<NoiseFieldResult> fields(probes.size());
  for (std::size_t k = 0; k < probes.size(); ++k) fields[k].field = probes[k].name;

  int tackles_forced = 0;
  std::string abort_note;
  const int last_round = static_cast<int>(t.rounds.size()) - 2;  // the last row is only compared against
  try {
    for (int r = 0; r <= last_round; ++r) {
      const Round& round = t.rounds[static_cast<std::size_t>(r)];
      const Round& next = t.rounds[static_cast<std::size_t>(r + 1)];
      const int k = seg_of_round[static_cast<std::size_t>(r)];
      const Segment* seg = k >= 0 ? &t.segments[static_cast<std::size_t>(k)] : nullptr;
      RoundReplay replay{t, round, next, trace_index_of_slot, tackles_forced};
      if (t.noise && seg != nullptr && seg->rep && r == seg->first_round)
        replay.reseed = sim::Rng(options.noise_seed + static_cast<std::uint64_t>(*seg->rep), sim::StreamId::Physics);
      match.play_cycle(replay);
      match.sense();
      const sim::Simulator& replayed = match.sim();
      const sim::Perception& perception = *match.percepts();

      // read_trace guarantees that the segments cover rounds 0 .. last_round.
      SegmentResult& row = t.noise ? exact : rows[static_cast<std::size_t>(k)];
      comparer.compare(row, r + 1, replayed, *next.state);
      comparer.compare_percepts(row, r + 1, received.rows[static_cast<std::size_t>(r + 1)],
                                received.sense_body_recorded, perception);

      if (t.noise && seg != nullptr && seg->rep) {
        for (std::size_t p = 0; p < probes.size(); ++p) {
          const Probe& pr = probes[p];
          const int target = pr.offset < 0 ? seg->result_round : seg->first_round + pr.offset;
          if (target != r + 1 || target > seg->result_round) continue;
          bool ok = false;
          const RecordedState& rec = pr.offset < 0 ? seg->final_state : *next.state;
          const double v = probe_value(pr, rec, ok);
          if (!ok) continue;
          fields[p].recorded.push_back(v);
          fields[p].simulated.push_back(probe_value(pr, t, replayed.world()));
        }
      }
    }
  } catch (const std::exception& e) {
    abort_note = std::string("replay aborted: ") + e.what();
  }

  if (t.see_recorded && abort_note.empty()) {
    try {
      const SeeReport sees = compare_sees(t);
      for (const SeeMessageResult& m : sees.messages) {
        const int k = m.round >= 1 ? seg_of_round[static_cast<std::size_t>(m.round - 1)] : -1;
        SegmentResult& row = t.noise ? exact : k >= 0 ? rows[static_cast<std::size_t>(k)] : exact;
        row.see.add(m.tally);
        if (m.tally.messages_bad > 0 && !row.first_see.set()) {
          row.first_see = {t.players[m.player].id + ".see: " + m.why, m.round, m.ours, m.rec, 0.0};
          if (!row.first.set()) row.first = row.first_see;
        }
      }
    } catch (const std::exception& e) {
      abort_note = std::string("see comparison aborted: ") + e.what();
    }
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    SegmentResult& row = rows[k];
    Comparer::finish(row, options.tolerance);
    if (old_protocol) row.note += std::string(row.note.empty() ? "" : "; ") + "pre-v18 player started without synch_see";
  }
  Comparer::finish(exact, options.tolerance);
  if (tackles_forced > 0) out.note = std::to_string(tackles_forced) + " tackle outcomes taken from the recording";
  if (!abort_note.empty()) {
    out.note = abort_note;
    for (SegmentResult& row : rows) {
      row.pass = false;
      if (row.note.empty()) row.note = "not replayed to the end";
    }
    exact.pass = false;
  }
  if (t.noise) {
    for (NoiseFieldResult& f : fields) {
      f.ks = ks_two_sample(f.recorded, f.simulated, options.alpha);
      f.pass = !f.ks.reject && f.ks.n > 0 && abort_note.empty();
    }
    out.noise_fields = std::move(fields);
  } else {
    out.segments = std::move(rows);
  }
  return out;
}

std::vector<std::string> trace_files(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw TraceError(path, 0, "no such file or directory");
  if (!fs::is_directory(st)) return {path};
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(path, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".jsonl") files.push_back(e.path().string());
  }
  if (ec) throw TraceError(path, 0, "cannot list: " + ec.message());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw TraceError(path, 0, "no .jsonl traces in this directory");
  return files;
}

// --- reporting ------------------------------------------------------------------

namespace {

std::string err_text(double v) {
  if (v == 0.0) return "0";
  if (std::isinf(v)) return "inf";
  char buf[24];
  std::snprintf(buf, sizeof buf, "%.1e", v);
  return buf;
}

std::string field_error_text(const FieldError& f) {
  if (!f.set()) return "";
  std::string s = "r" + std::to_string(f.round) + " " + f.field + " sim=" + f.sim + " rec=" + f.rec;
  if (f.error > 0.0) s += " (err " + err_text(f.error) + ")";
  return s;
}

std::string worst_text(const SegmentResult& s) {
  if (s.worst.set()) return s.worst.field + " " + err_text(s.worst.error) + " @r" + std::to_string(s.worst.round);
  if (s.first.set()) return s.first.field + " @r" + std::to_string(s.first.round);
  return "";
}

struct Table {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> details;  // printed under the row of the same index (may be empty)

  void print(std::ostream& out) const {
    std::vector<std::size_t> width;
    for (const auto& r : rows)
      for (std::size_t c = 0; c < r.size(); ++c) {
        if (width.size() <= c) width.push_back(0);
        width[c] = std::max(width[c], r[c].size());
      }
    for (std::size_t i = 0; i < rows.size(); ++i) {
      std::string line;
      for (std::size_t c = 0; c < rows[i].size(); ++c) {
        std::string cell = rows[i][c];
        if (c + 1 < rows[i].size()) cell.resize(width[c], ' ');
        line += cell;
        if (c + 1 < rows[i].size()) line += "  ";
      }
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out << line << '\n';
      if (i < details.size() && !details[i].empty()) out << details[i];
    }
  }
};

std::vector<std::string> segment_cells(const std::string& scenario, const SegmentResult& s, bool exact_only) {
  auto cont = [&](double v) { return exact_only ? std::string("-") : err_text(v); };
  std::string worst = worst_text(s);
  if (s.first_see.set() && s.first.field != s.first_see.field) worst += (worst.empty() ? "" : "; ") + std::string("see wrong: ") + s.first_see.field;
  if (!s.note.empty()) worst += worst.empty() ? s.note : "; " + s.note;
  return {scenario,
          s.segment,
          std::to_string(s.cycles),
          cont(s.pos),
          cont(s.vel),
          cont(s.angle),
          err_text(s.stamina),
          err_text(s.effort),
          err_text(s.recovery),
          err_text(s.capacity),
          std::to_string(s.mode_mismatches),
          std::to_string(s.state_mismatches),
          std::to_string(s.message_mismatches) + "/" + std::to_string(s.messages),
          s.see.messages > 0 ? std::to_string(s.see.messages_bad) + "/" + std::to_string(s.see.messages) : "-",
          s.pass ? "PASS" : "FAIL",
          worst};
}

nlohmann::json field_error_json(const FieldError& f) {
  if (!f.set()) return nullptr;
  return {{"field", f.field}, {"round", f.round}, {"sim", f.sim}, {"rec", f.rec}, {"error", f.error}};
}

nlohmann::json see_json(const SeeTally& y) {
  return {{"messages", y.messages},
          {"identical", y.messages_exact},
          {"random_forms", y.messages_random_only},
          {"wrong", y.messages_bad},
          {"entries", y.entries},
          {"entries_identical", y.entries_exact},
          {"entries_random_forms", y.entries_random},
          {"entries_wrong", y.entries_bad},
          {"forms",
           {{"change_terms", {{"entries", y.form_change}, {"rcss_dropped", y.form_change_rcss_dropped}}},
            {"team", {{"entries", y.form_team}, {"rcss_dropped", y.form_team_rcss_dropped}}},
            {"unum", {{"entries", y.form_unum}, {"rcss_dropped", y.form_unum_rcss_dropped}}}}}};
}

/// The see entries by form: "13458 entries: 12461 identical, 997 in another allowed form (change
/// terms 757: rcss dropped them 380, we did 377; ...), 0 wrong".
std::string form_text(const SeeTally& y) {
  auto form = [](const char* what, int n, int rcss) {
    return std::string(what) + " " + std::to_string(n) + " (rcss dropped " + std::to_string(rcss) + ", we did " +
           std::to_string(n - rcss) + ")";
  };
  return std::to_string(y.entries) + " entries: " + std::to_string(y.entries_exact) + " identical, " +
         std::to_string(y.entries_random) + " in another allowed form: " +
         form("change terms", y.form_change, y.form_change_rcss_dropped) + ", " +
         form("team", y.form_team, y.form_team_rcss_dropped) + ", " + form("unum", y.form_unum, y.form_unum_rcss_dropped) +
         "; " + std::to_string(y.entries_bad) + " wrong";
}

/// The messages of every row, by kind.
struct MessageTotals {
  long sense_body = 0, sense_body_bad = 0, hear = 0, hear_bad = 0;
  SeeTally see;
  void add(const SegmentResult& s) {
    sense_body += s.sense_body_messages;
    sense_body_bad += s.sense_body_mismatches;
    hear += s.hear_messages;
    hear_bad += s.hear_mismatches;
    see.add(s.see);
  }
};

MessageTotals message_totals(const std::vector<FileResult>& results) {
  MessageTotals t;
  for (const FileResult& f : results) {
    for (const SegmentResult& s : f.segments) t.add(s);
    if (f.noise) t.add(f.noise_deterministic);
  }
  return t;
}

nlohmann::json segment_json(const SegmentResult& s, bool exact_only) {
  nlohmann::json j = {{"segment", s.segment},
                      {"cycles", s.cycles},
                      {"stamina_err", s.stamina},
                      {"effort_err", s.effort},
                      {"recovery_err", s.recovery},
                      {"capacity_err", s.capacity},
                      {"mode_mismatches", s.mode_mismatches},
                      {"state_mismatches", s.state_mismatches},
                      {"messages", s.messages},
                      {"message_mismatches", s.message_mismatches},
                      {"first_message", field_error_json(s.first_message)},
                      {"sense_body", {{"messages", s.sense_body_messages}, {"mismatches", s.sense_body_mismatches}}},
                      {"hear", {{"messages", s.hear_messages}, {"mismatches", s.hear_mismatches}}},
                      {"see", see_json(s.see)},
                      {"first_see", field_error_json(s.first_see)},
                      {"pass", s.pass},
                      {"worst", field_error_json(s.worst)},
                      {"first", field_error_json(s.first)},
                      {"note", s.note}};
  if (!exact_only) {  // an infinite error (NaN in the simulation) is written as null
    j["pos_err"] = s.pos;
    j["vel_err"] = s.vel;
    j["angle_err"] = s.angle;
  }
  return j;
}

}  // namespace

void print_table(std::ostream& out, const std::vector<FileResult>& results, bool failures_only) {
  Table det;
  det.rows.push_back({"scenario", "segment", "cycles", "pos", "vel", "angle", "stamina", "effort", "recovery",
                      "capacity", "mode", "state", "percept", "see", "result", "worst / note"});
  det.details.push_back("");
  Table ks;
  ks.rows.push_back({"scenario", "field", "n", "m", "D", "D_crit", "p", "result"});
  int seg_pass = 0, seg_fail = 0, ks_pass = 0, ks_fail = 0;
  long messages = 0, message_mismatches = 0;
  for (const FileResult& f : results) {
    auto add = [&](const SegmentResult& s, bool exact_only) {
      (s.pass ? seg_pass : seg_fail)++;
      messages += s.messages;
      message_mismatches += s.message_mismatches;
      if (failures_only && s.pass) return;
      det.rows.push_back(segment_cells(f.scenario, s, exact_only));
      std::string detail;
      if (!s.pass && s.first.set()) detail = "    first divergence: " + field_error_text(s.first) + "\n";
      if (!s.pass && s.worst.set() && s.worst.round != s.first.round)
        detail += "    worst:            " + field_error_text(s.worst) + "\n";
      if (!s.pass && s.first_message.set()) {
        detail += "    first percept mismatch: r" + std::to_string(s.first_message.round) + " " +
                  s.first_message.field + "\n      sim: " + s.first_message.sim + "\n      rec: " +
                  s.first_message.rec + "\n";
      }
      if (!s.pass && s.first_see.set()) {
        detail += "    first see mismatch: r" + std::to_string(s.first_see.round) + " " + s.first_see.field +
                  "\n      sim: " + s.first_see.sim + "\n      rec: " + s.first_see.rec + "\n";
      }
      det.details.push_back(detail);
    };
    for (const SegmentResult& s : f.segments) add(s, false);
    if (f.noise) add(f.noise_deterministic, true);
    for (const NoiseFieldResult& n : f.noise_fields) {
      (n.pass ? ks_pass : ks_fail)++;
      if (failures_only && n.pass) continue;
      char d[24], c[24], p[24];
      std::snprintf(d, sizeof d, "%.4f", n.ks.d);
      std::snprintf(c, sizeof c, "%.4f", n.ks.critical_d);
      std::snprintf(p, sizeof p, "%.3g", n.ks.p_value);
      ks.rows.push_back({f.scenario, n.field, std::to_string(n.ks.n), std::to_string(n.ks.m), d, c, p,
                         n.pass ? "PASS" : "FAIL"});
    }
  }
  for (const FileResult& f : results) {
    for (const std::string& w : f.warnings) out << "warning: " << f.path << ": " << w << '\n';
    if (!f.note.empty()) out << "note: " << f.path << ": " << f.note << '\n';
  }
  det.print(out);
  if (ks.rows.size() > 1) {
    out << '\n';
    ks.print(out);
  }
  const MessageTotals mt = message_totals(results);
  Table kinds;
  kinds.rows.push_back({"message", "compared", "identical", "random forms", "wrong", "entries"});
  kinds.rows.push_back({"sense_body", std::to_string(mt.sense_body), std::to_string(mt.sense_body - mt.sense_body_bad),
                        "-", std::to_string(mt.sense_body_bad), ""});
  kinds.rows.push_back({"hear", std::to_string(mt.hear), std::to_string(mt.hear - mt.hear_bad), "-",
                        std::to_string(mt.hear_bad), ""});
  const SeeTally& y = mt.see;
  kinds.rows.push_back({"see", std::to_string(y.messages), std::to_string(y.messages_exact),
                        std::to_string(y.messages_random_only), std::to_string(y.messages_bad),
                        form_text(y)});
  out << '\n';
  kinds.print(out);
  out << '\n'
      << "conform: " << results.size() << " traces; " << seg_pass + seg_fail << " rows: " << seg_pass << " PASS, "
      << seg_fail << " FAIL";
  if (ks_pass + ks_fail > 0) out << "; " << ks_pass + ks_fail << " KS fields: " << ks_pass << " PASS, " << ks_fail << " FAIL";
  out << "; " << messages << " sense_body/hear messages compared, " << message_mismatches << " differ";
  out << "; " << y.messages << " see messages compared: " << y.messages_exact << " identical, "
      << y.messages_random_only << " in allowed random forms, " << y.messages_bad << " wrong";
  out << '\n';
}

nlohmann::json results_json(const std::vector<FileResult>& results) {
  nlohmann::json files = nlohmann::json::array();
  bool all = true;
  for (const FileResult& f : results) {
    nlohmann::json segs = nlohmann::json::array();
    for (const SegmentResult& s : f.segments) segs.push_back(segment_json(s, false));
    nlohmann::json noise = nlohmann::json::array();
    for (const NoiseFieldResult& n : f.noise_fields) {
      noise.push_back({{"field", n.field},
                       {"n", n.ks.n},
                       {"m", n.ks.m},
                       {"d", n.ks.d},
                       {"critical_d", n.ks.critical_d},
                       {"p_value", n.ks.p_value},
                       {"pass", n.pass}});
    }
    nlohmann::json j = {{"path", f.path},         {"scenario", f.scenario}, {"noise", f.noise},
                        {"pass", f.pass()},       {"warnings", f.warnings}, {"note", f.note},
                        {"segments", segs},       {"ks_fields", noise}};
    if (f.noise) j["exact"] = segment_json(f.noise_deterministic, true);
    all = all && f.pass();
    files.push_back(std::move(j));
  }
  const MessageTotals mt = message_totals(results);
  nlohmann::json kinds = {
      {"sense_body", {{"messages", mt.sense_body}, {"identical", mt.sense_body - mt.sense_body_bad}, {"wrong", mt.sense_body_bad}}},
      {"hear", {{"messages", mt.hear}, {"identical", mt.hear - mt.hear_bad}, {"wrong", mt.hear_bad}}},
      {"see", see_json(mt.see)}};
  return {{"pass", all}, {"files", files}, {"messages", kinds}};
}

int run_conform(const std::vector<std::string>& paths, const Options& options, bool json, bool failures_only,
                std::ostream& out, std::ostream& err) {
  int rc = kExitOk;
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    try {
      const std::vector<std::string> found = trace_files(p);
      files.insert(files.end(), found.begin(), found.end());
    } catch (const TraceError& e) {
      err << "pitch conform: " << e.what() << '\n';
      rc = kExitBadInput;
    }
  }
  std::vector<FileResult> results;
  for (const std::string& f : files) {
    try {
      const Trace trace = read_trace(f);
      results.push_back(replay_trace(trace, options));
    } catch (const TraceError& e) {
      err << "pitch conform: " << e.what() << '\n';
      rc = kExitBadInput;
    }
  }
  if (rc == kExitOk) {
    for (const FileResult& r : results)
      if (!r.pass()) rc = kExitFail;
  }
  if (json) {
    nlohmann::json j = results_json(results);
    j["exit_code"] = rc;
    out << j.dump(1) << '\n';
  } else if (!results.empty()) {
    print_table(out, results, failures_only);
  }
  return rc;
}

}  // namespace pitch::conform
