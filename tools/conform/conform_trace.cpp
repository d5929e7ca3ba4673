// Reading a trace: one nlohmann::json value per line, checked field by field into the
// structs of conform_trace.hpp. Every accessor takes the line it reads from, so each
// error names file, line and key.
#include "tools/conform/conform_trace.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <variant>

#include "sim/config.hpp"
#include "sim/param_table.hpp"
#include "sim/world.hpp"

namespace pitch::conform {

using nlohmann::json;

namespace {

std::string located(const std::string& file, int line, const std::string& detail) {
  std::string s = file;
  if (line > 0) {
    s += ':';
    s += std::to_string(line);
  }
  s += ": ";
  s += detail;
  return s;
}

/// The field names of the `counts` array, in sim::Counters / kNumCounters order.
constexpr std::array<std::string_view, kNumCounters> kCounterNames{
    "kick", "dash", "turn", "catch", "move", "turn_neck", "change_view", "say", "tackle", "pointto",
    "attentionto", "change_focus"};

/// The header's state_bits names and the sim::StateBit values they must have.
struct NamedBit {
  std::string_view name;
  std::uint32_t bit;
};
constexpr NamedBit kStateBits[] = {
    {"STAND", sim::STAND}, {"KICK", sim::KICK}, {"KICK_FAULT", sim::KICK_FAULT}, {"GOALIE", sim::GOALIE},
    {"CATCH", sim::CATCH}, {"CATCH_FAULT", sim::CATCH_FAULT}, {"BALL_TO_PLAYER", sim::BALL_TO_PLAYER},
    {"PLAYER_TO_BALL", sim::PLAYER_TO_BALL}, {"DISCARD", sim::DISCARD}, {"LOST", sim::LOST},
    {"BALL_COLLIDE", sim::BALL_COLLIDE}, {"PLAYER_COLLIDE", sim::PLAYER_COLLIDE}, {"TACKLE", sim::TACKLE},
    {"TACKLE_FAULT", sim::TACKLE_FAULT}, {"BACK_PASS", sim::BACK_PASS},
    {"FREE_KICK_FAULT", sim::FREE_KICK_FAULT}, {"POST_COLLIDE", sim::POST_COLLIDE},
    {"FOUL_CHARGED", sim::FOUL_CHARGED}, {"YELLOW_CARD", sim::YELLOW_CARD}, {"RED_CARD", sim::RED_CARD},
    {"ILLEGAL_DEFENSE", sim::ILLEGAL_DEFENSE},
};

/// A PlayerType field by its player_type message name.
struct TypeField {
  std::string_view name;
  double sim::PlayerType::*member;
};
constexpr TypeField kTypeFields[] = {
    {"player_speed_max", &sim::PlayerType::player_speed_max},
    {"stamina_inc_max", &sim::PlayerType::stamina_inc_max},
    {"player_decay", &sim::PlayerType::player_decay},
    {"inertia_moment", &sim::PlayerType::inertia_moment},
    {"dash_power_rate", &sim::PlayerType::dash_power_rate},
    {"player_size", &sim::PlayerType::player_size},
    {"kickable_margin", &sim::PlayerType::kickable_margin},
    {"kick_rand", &sim::PlayerType::kick_rand},
    {"extra_stamina", &sim::PlayerType::extra_stamina},
    {"effort_max", &sim::PlayerType::effort_max},
    {"effort_min", &sim::PlayerType::effort_min},
    {"kick_power_rate", &sim::PlayerType::kick_power_rate},
    {"foul_detect_probability", &sim::PlayerType::foul_detect_probability},
    {"catchable_area_l_stretch", &sim::PlayerType::catchable_area_l_stretch},
    {"unum_far_length", &sim::PlayerType::unum_far_length},
    {"unum_too_far_length", &sim::PlayerType::unum_too_far_length},
    {"team_far_length", &sim::PlayerType::team_far_length},
    {"team_too_far_length", &sim::PlayerType::team_too_far_length},
    {"player_max_observation_length", &sim::PlayerType::player_max_observation_length},
    {"ball_vel_far_length", &sim::PlayerType::ball_vel_far_length},
    {"ball_vel_too_far_length", &sim::PlayerType::ball_vel_too_far_length},
    {"ball_max_observation_length", &sim::PlayerType::ball_max_observation_length},
    {"flag_chg_far_length", &sim::PlayerType::flag_chg_far_length},
    {"flag_chg_too_far_length", &sim::PlayerType::flag_chg_too_far_length},
    {"flag_max_observation_length", &sim::PlayerType::flag_max_observation_length},
    {"dist_noise_rate", &sim::PlayerType::dist_noise_rate},
    {"focus_dist_noise_rate", &sim::PlayerType::focus_dist_noise_rate},
    {"land_dist_noise_rate", &sim::PlayerType::land_dist_noise_rate},
    {"land_focus_dist_noise_rate", &sim::PlayerType::land_focus_dist_noise_rate},
};

/// Typed access to one line's JSON with file:line:key errors.
class Line {
 public:
  Line(const std::string& file, int line) : file_(file), line_(line) {}

  [[noreturn]] void fail(const std::string& key, const std::string& detail) const {
    throw TraceError(file_, line_, key.empty() ? detail : key + ": " + detail);
  }
  const json& field(const json& obj, const char* key, const std::string& ctx) const {
    if (!obj.is_object()) fail(ctx, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) fail(join(ctx, key), "missing");
    return *it;
  }
  const json* optional_field(const json& obj, const char* key) const {
    const auto it = obj.find(key);
    return it == obj.end() || it->is_null() ? nullptr : &*it;
  }
  double number(const json& v, const std::string& key) const {
    if (!v.is_number()) fail(key, "expected a number, got " + v.dump());
    return v.get<double>();
  }
  double number(const json& obj, const char* key, const std::string& ctx) const {
    return number(field(obj, key, ctx), join(ctx, key));
  }
  int integer(const json& v, const std::string& key) const {
    if (!v.is_number_integer()) fail(key, "expected an integer, got " + v.dump());
    return v.get<int>();
  }
  int integer(const json& obj, const char* key, const std::string& ctx) const {
    return integer(field(obj, key, ctx), join(ctx, key));
  }
  const std::string& string(const json& v, const std::string& key) const {
    if (!v.is_string()) fail(key, "expected a string, got " + v.dump());
    return v.get_ref<const std::string&>();
  }
  const std::string& string(const json& obj, const char* key, const std::string& ctx) const {
    return string(field(obj, key, ctx), join(ctx, key));
  }
  bool boolean(const json& obj, const char* key, const std::string& ctx) const {
    const json& v = field(obj, key, ctx);
    if (v.is_boolean()) return v.get<bool>();
    if (v.is_number_integer() && (v.get<int>() == 0 || v.get<int>() == 1)) return v.get<int>() == 1;
    fail(join(ctx, key), "expected a boolean, got " + v.dump());
  }
  static std::string join(const std::string& ctx, const char* key) {
    return ctx.empty() ? std::string(key) : ctx + "." + key;
  }
  int line() const { return line_; }

 private:
  const std::string& file_;
  int line_;
};

/// Sets one parameter from its JSON value through sim's name table.
void set_param(const Line& at, sim::Params& params, sim::ParamSection section, const std::string& name,
               const json& value, std::vector<std::string>& warnings) {
  const std::string key = std::string(sim::section_name(section)) + "_param." + name;
  const sim::ParamInfo* info = sim::find_param(section, name);
  if (info == nullptr) {
    warnings.push_back("header " + key + " is not a sim parameter (value " + value.dump() + " ignored)");
    return;
  }
  std::visit(
      [&](auto* field) {
        using T = std::remove_pointer_t<decltype(field)>;
        if constexpr (std::is_same_v<T, double>) {
          *field = at.number(value, key);
        } else if constexpr (std::is_same_v<T, int>) {
          // rcss prints some integers of integral value as doubles; accept those exactly.
          const double v = at.number(value, key);
          if (v != std::floor(v) || std::fabs(v) > 2147483647.0) at.fail(key, "expected an integer");
          *field = static_cast<int>(v);
        } else if constexpr (std::is_same_v<T, bool>) {
          if (value.is_boolean()) {
            *field = value.get<bool>();
          } else {
            const double v = at.number(value, key);
            if (v != 0.0 && v != 1.0) at.fail(key, "expected 0 or 1");
            *field = v == 1.0;
          }
        } else {
          *field = at.string(value, key);
        }
      },
      info->ref(params));
}

/// True when `header` is `derived` printed to 6 significant digits (the player_type message).
bool same_to_print_precision(double header, double derived) {
  const double scale = std::max(std::fabs(header), std::fabs(derived));
  return std::fabs(header - derived) <= 5.0e-6 * scale + 1e-300;
}

void read_header(const Line& at, const json& h, Trace& t) {
  t.scenario = at.string(h, "scenario", "");
  t.noise = at.string(h, "noise", "") != "off";
  t.referee_enabled = at.boolean(h, "referee_enabled", "");
  const json& seed = at.field(h, "simulator_random_seed", "");
  if (!seed.is_number_integer()) at.fail("simulator_random_seed", "expected an integer");
  t.seed = seed.get<std::uint64_t>();
  if (const json* n = at.optional_field(h, "n_rounds")) t.n_rounds_declared = at.integer(*n, "n_rounds");
  if (const json* rec = at.optional_field(h, "recorded")) {
    if (const json* see = at.optional_field(*rec, "see")) t.see_recorded = see->is_boolean() && see->get<bool>();
    if (const json* objects = at.optional_field(*rec, "cycle_row_objects")) {
      if (!objects->is_array()) at.fail("recorded.cycle_row_objects", "expected an array of names");
      t.rows_have_ball = t.rows_have_players = false;
      for (const json& o : *objects) {
        const std::string& name = at.string(o, "recorded.cycle_row_objects");
        if (name == "ball") t.rows_have_ball = true;
        else if (name == "players") t.rows_have_players = true;
        else at.fail("recorded.cycle_row_objects", "unknown object \"" + name + "\" (expected ball, players)");
      }
    }
  }

  const json& players = at.field(h, "players", "");
  if (!players.is_array() || players.empty()) at.fail("players", "expected a non-empty array");
  for (std::size_t i = 0; i < players.size(); ++i) {
    const std::string ctx = "players[" + std::to_string(i) + "]";
    const json& pj = players[i];
    TracePlayer p;
    p.id = at.string(pj, "id", ctx);
    p.team = at.string(pj, "team", ctx);
    const std::string& side = at.string(pj, "side", ctx);
    if (side != "l" && side != "r") at.fail(ctx + ".side", "expected \"l\" or \"r\", got \"" + side + "\"");
    p.side = side == "l" ? sim::Side::Left : sim::Side::Right;
    p.unum = at.integer(pj, "unum", ctx);
    if (p.unum < 1 || p.unum > sim::kTeamSize) at.fail(ctx + ".unum", "out of range 1..11");
    p.goalie = at.boolean(pj, "goalie", ctx);
    p.version = at.integer(pj, "version", ctx);
    p.slot = sim::slot_of(p.side, p.unum);
    for (const TracePlayer& q : t.players) {
      if (q.id == p.id || q.slot == p.slot) at.fail(ctx, "player " + p.id + " listed twice");
    }
    t.players.push_back(std::move(p));
  }

  // Parameters: compiled-in defaults, then every header value.
  t.params = sim::Params{};
  const json& sp = at.field(h, "server_param", "");
  const json& pp = at.field(h, "player_param", "");
  if (!sp.is_object()) at.fail("server_param", "expected an object");
  if (!pp.is_object()) at.fail("player_param", "expected an object");
  for (const auto& [name, value] : sp.items())
    set_param(at, t.params, sim::ParamSection::Server, name, value, t.warnings);
  for (const auto& [name, value] : pp.items())
    set_param(at, t.params, sim::ParamSection::Player, name, value, t.warnings);
  try {
    sim::validate(t.params);
  } catch (const sim::ConfigError& e) {
    at.fail("server_param", std::string("rejected by sim::validate: ") + e.what());
  }

  t.type0 = sim::default_player_type(t.params);
  if (const json* type = at.optional_field(h, "player_type_0")) {
    if (!type->is_object()) at.fail("player_type_0", "expected an object");
    for (const auto& item : type->items()) {
      // Named, not bound: clang 14 does not let a lambda capture a structured binding.
      const std::string& name = item.key();
      const json& value = item.value();
      const std::string key = "player_type_0." + name;
      if (name == "id") {
        if (at.integer(value, key) != 0) at.fail(key, "expected 0");
        continue;
      }
      const auto* f = std::find_if(std::begin(kTypeFields), std::end(kTypeFields),
                                   [&](const TypeField& tf) { return tf.name == name; });
      if (f == std::end(kTypeFields)) {
        t.warnings.push_back("header " + key + " is not a sim::PlayerType field (ignored)");
        continue;
      }
      const double v = at.number(value, key);
      double& derived = t.type0.*(f->member);
      if (!same_to_print_precision(v, derived)) {
        t.warnings.push_back("header " + key + " = " + value.dump() + " differs from the value derived from " +
                             "the parameters (" + std::to_string(derived) + "); using the header's");
        derived = v;
      }
    }
  }

  // The counters and state bits must mean what sim means by them.
  if (const json* order = at.optional_field(h, "counts_order")) {
    if (!order->is_array() || order->size() != kNumCounters) at.fail("counts_order", "expected 12 names");
    for (std::size_t i = 0; i < kNumCounters; ++i) {
      if (at.string((*order)[i], "counts_order") != kCounterNames[i])
        at.fail("counts_order", "expected the order kick, dash, turn, catch, move, turn_neck, change_view, say, "
                                "tackle, pointto, attentionto, change_focus");
    }
  }
  if (const json* bits = at.optional_field(h, "state_bits")) {
    if (!bits->is_object()) at.fail("state_bits", "expected an object");
    for (const auto& item : bits->items()) {
      const std::string& name = item.key();
      const json& value = item.value();
      const auto* b = std::find_if(std::begin(kStateBits), std::end(kStateBits),
                                   [&](const NamedBit& nb) { return nb.name == name; });
      const std::string key = "state_bits." + name;
      if (b == std::end(kStateBits)) {
        t.warnings.push_back("header " + key + " is not a sim::StateBit (state bits compared as recorded)");
      } else if (static_cast<std::uint32_t>(at.integer(value, key)) != b->bit) {
        at.fail(key, "differs from sim::StateBit");
      }
    }
  }
}

int player_index(const Trace& t, std::string_view id) {
  for (std::size_t i = 0; i < t.players.size(); ++i)
    if (t.players[i].id == id) return static_cast<int>(i);
  return -1;
}

PlayerState read_player(const Line& at, const json& pj, const std::string& ctx) {
  PlayerState p;
  p.type = at.integer(pj, "type", ctx);
  const int state = at.integer(pj, "state", ctx);
  if (state < 0) at.fail(ctx + ".state", "negative");
  p.state = static_cast<std::uint32_t>(state);
  p.x = at.number(pj, "x", ctx);
  p.y = at.number(pj, "y", ctx);
  p.vx = at.number(pj, "vx", ctx);
  p.vy = at.number(pj, "vy", ctx);
  p.body = at.number(pj, "body", ctx);
  p.neck = at.number(pj, "neck", ctx);
  p.stamina = at.number(pj, "stamina", ctx);
  p.effort = at.number(pj, "effort", ctx);
  p.recovery = at.number(pj, "recovery", ctx);
  p.capacity = at.number(pj, "capacity", ctx);
  const json& view = at.field(pj, "view", ctx);
  if (!view.is_array() || view.size() != 2) at.fail(ctx + ".view", "expected [quality, width]");
  const std::string& quality = at.string(view[0], ctx + ".view[0]");
  if (quality != "h" && quality != "l") at.fail(ctx + ".view[0]", "expected \"h\" or \"l\"");
  p.view_high = quality == "h";
  p.view_width_deg = at.number(view[1], ctx + ".view[1]");
  const json& focus = at.field(pj, "focus_point", ctx);
  if (!focus.is_array() || focus.size() != 2) at.fail(ctx + ".focus_point", "expected [dist, dir]");
  p.focus_dist = at.number(focus[0], ctx + ".focus_point[0]");
  p.focus_dir_deg = at.number(focus[1], ctx + ".focus_point[1]");
  const json& counts = at.field(pj, "counts", ctx);
  if (!counts.is_array() || counts.size() != kNumCounters) at.fail(ctx + ".counts", "expected 12 counters");
  for (std::size_t i = 0; i < kNumCounters; ++i) p.counts[i] = at.integer(counts[i], ctx + ".counts");
  return p;
}

/// Reads the state fields of a cycle row or a segment's `final` object.
RecordedState read_state(const Line& at, const json& obj, const Trace& t, const std::string& ctx) {
  RecordedState s;
  s.time = at.integer(obj, "time", ctx);
  const std::string& mode = at.string(obj, "playmode", ctx);
  s.mode = sim::playmode_from_name(mode);
  if (!s.mode) at.fail(Line::join(ctx, "playmode"), "unknown play mode \"" + mode + "\"");
  if (const json* score = at.optional_field(obj, "score")) {
    if (!score->is_array() || score->size() != 2) at.fail(Line::join(ctx, "score"), "expected [left, right]");
    s.score = std::array<int, 2>{at.integer((*score)[0], "score"), at.integer((*score)[1], "score")};
  }
  if (const json* ball = at.optional_field(obj, "ball")) {
    const std::string bctx = Line::join(ctx, "ball");
    s.ball = BallState{at.number(*ball, "x", bctx), at.number(*ball, "y", bctx), at.number(*ball, "vx", bctx),
                       at.number(*ball, "vy", bctx)};
  }
  s.players.resize(t.players.size());
  if (const json* players = at.optional_field(obj, "players")) {
    if (!players->is_object()) at.fail(Line::join(ctx, "players"), "expected an object");
    for (const auto& [id, pj] : players->items()) {
      const int i = player_index(t, id);
      const std::string pctx = Line::join(ctx, "players") + "." + id;
      if (i < 0) at.fail(pctx, "not in the header's players");
      s.players[static_cast<std::size_t>(i)] = read_player(at, pj, pctx);
    }
  }
  return s;
}

void read_cycle(const Line& at, const json& row, Trace& t) {
  Round r;
  r.line = at.line();
  r.round = at.integer(row, "round", "");
  if (r.round != static_cast<int>(t.rounds.size()))
    at.fail("round", "expected round " + std::to_string(t.rounds.size()) + ", got " + std::to_string(r.round));
  // The last row (the state after the last segment) belongs to no segment: seg is null.
  if (const json* seg = at.optional_field(row, "seg")) r.seg = at.string(*seg, "seg");
  // Round 0 is the before_kick_off cycle and has no state.
  const json* mode = at.optional_field(row, "playmode");
  if (mode != nullptr) {
    // A damaged row must not pass by comparing less: what the header says is recorded is there.
    if (t.rows_have_ball) at.field(row, "ball", "");
    if (t.rows_have_players) {
      const json& players = at.field(row, "players", "");
      if (players.is_object()) {
        for (const TracePlayer& p : t.players)
          if (players.find(p.id) == players.end()) at.fail("players." + p.id, "missing");
      }
    }
    r.state = read_state(at, row, t, "");
  }
  // Every row holds what its clients received; a row of a segment holds its commands and the
  // server log's key of them (the last row, after the last segment, has neither).
  if (at.field(row, "received", "").is_null()) at.fail("received", "missing (null)");
  if (!r.seg.empty()) {
    at.field(row, "commands", "");
    at.field(row, "server_log_key", "");
  }
  r.commands.resize(t.players.size());
  if (const json* commands = at.optional_field(row, "commands")) {
    if (!commands->is_object()) at.fail("commands", "expected an object");
    for (const auto& [who, list] : commands->items()) {
      const std::string key = "commands." + who;
      if (!list.is_array()) at.fail(key, "expected an array of strings");
      if (who == "trainer") {
        for (const json& c : list) {
          TrainerCommand tc;
          std::string error;
          if (!parse_trainer_command(at.string(c, key), t.players, tc, error)) at.fail(key, error);
          r.trainer.push_back(std::move(tc));
        }
        continue;
      }
      const int i = player_index(t, who);
      if (i < 0) at.fail(key, "not in the header's players");
      for (const json& c : list) {
        std::string error;
        if (!sim::parse_commands(at.string(c, key), r.commands[static_cast<std::size_t>(i)], &error))
          at.fail(key, error);
      }
    }
  }
  t.rounds.push_back(std::move(r));
}

std::optional<int> rep_of(const json& seg, const std::string& name) {
  if (const auto params = seg.find("params"); params != seg.end() && params->is_object()) {
    if (const auto rep = params->find("rep"); rep != params->end() && rep->is_number_integer())
      return rep->get<int>();
  }
  if (name.size() > 3 && name.compare(0, 3, "rep") == 0) {
    int n = 0;
    const auto res = std::from_chars(name.data() + 3, name.data() + name.size(), n);
    if (res.ec == std::errc() && res.ptr == name.data() + name.size()) return n;
  }
  return std::nullopt;
}

void read_segment(const Line& at, const json& row, Trace& t) {
  Segment s;
  s.line = at.line();
  s.name = at.string(row, "seg", "");
  s.first_round = at.integer(row, "first_round", "");
  s.last_round = at.integer(row, "last_round", "");
  s.result_round = at.integer(row, "result_round", "");
  if (s.first_round < 0 || s.last_round < s.first_round || s.result_round != s.last_round + 1)
    at.fail("", "segment " + s.name + ": bad rounds " + std::to_string(s.first_round) + ".." +
                    std::to_string(s.last_round) + " -> " + std::to_string(s.result_round));
  if (s.result_round >= static_cast<int>(t.rounds.size()))
    at.fail("result_round", "segment " + s.name + " ends after the last cycle row");
  for (int r = s.first_round; r <= s.last_round; ++r) {
    if (t.rounds[static_cast<std::size_t>(r)].seg != s.name)
      at.fail("", "segment " + s.name + ": round " + std::to_string(r) + " is in segment " +
                      t.rounds[static_cast<std::size_t>(r)].seg);
  }
  if (!t.segments.empty() && s.first_round != t.segments.back().result_round)
    at.fail("first_round", "segment " + s.name + " does not follow segment " + t.segments.back().name);
  s.rep = rep_of(row, s.name);
  s.final_state = read_state(at, at.field(row, "final", ""), t, "final");
  t.segments.push_back(std::move(s));
}

// --- trainer command text ------------------------------------------------------

/// Splits "(move (ball) 1 2)" into "(", "move", "(", "ball", ")", "1", "2", ")".
bool tokenize(std::string_view s, std::vector<std::string_view>& out) {
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      ++i;
    } else if (c == '(' || c == ')') {
      out.push_back(s.substr(i, 1));
      ++i;
    } else {
      const std::size_t start = i;
      while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != '\n' && s[i] != '(' && s[i] != ')') ++i;
      out.push_back(s.substr(start, i - start));
    }
  }
  return !out.empty();
}

bool to_double(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  return res.ec == std::errc() && res.ptr == s.data() + s.size() && std::isfinite(v);
}

}  // namespace

TraceError::TraceError(std::string file, int line, std::string detail)
    : std::runtime_error(located(file, line, detail)), file_(std::move(file)), line_(line) {}

bool parse_trainer_command(const std::string& text, const std::vector<TracePlayer>& players,
                           TrainerCommand& out, std::string& error) {
  std::vector<std::string_view> tok;
  out = TrainerCommand{};
  out.text = text;
  auto bad = [&](const std::string& why) {
    error = "trainer command \"" + text + "\": " + why;
    return false;
  };
  if (!tokenize(text, tok) || tok.front() != "(" || tok.back() != ")" || tok.size() < 3)
    return bad("expected (NAME ...)");
  if (tok[1] == "recover") {
    if (tok.size() != 3) return bad("(recover) takes no arguments");
    out.kind = TrainerCommand::Kind::Recover;
    return true;
  }
  if (tok[1] == "change_mode") {
    if (tok.size() != 4) return bad("expected (change_mode MODE)");
    const auto mode = sim::playmode_from_name(tok[2]);
    if (!mode) return bad("unknown play mode");
    out.kind = TrainerCommand::Kind::ChangeMode;
    out.mode = *mode;
    return true;
  }
  if (tok[1] != "move") return bad("unsupported trainer command (move, recover, change_mode only)");
  // (move (ball) x y [dir [vx vy]]) / (move (player TEAM UNUM) x y [body [vx vy]])
  if (tok.size() < 4 || tok[2] != "(") return bad("expected (move (OBJECT) x y ...)");
  std::size_t i = 3;
  if (tok[i] == "ball") {
    out.kind = TrainerCommand::Kind::MoveBall;
    ++i;
  } else if (tok[i] == "player") {
    out.kind = TrainerCommand::Kind::MovePlayer;
    if (tok.size() < i + 3) return bad("expected (player TEAM UNUM)");
    const std::string_view team = tok[i + 1];
    std::optional<sim::Side> side;
    for (const TracePlayer& p : players)
      if (p.team == team) side = p.side;
    if (!side && team == "Left") side = sim::Side::Left;
    if (!side && team == "Right") side = sim::Side::Right;
    if (!side) return bad("unknown team \"" + std::string(team) + "\"");
    double unum = 0;
    if (!to_double(tok[i + 2], unum) || unum != std::floor(unum) || unum < 1 || unum > sim::kTeamSize)
      return bad("bad unum");
    out.slot = sim::slot_of(*side, static_cast<int>(unum));
    i += 3;
  } else {
    return bad("unknown object (ball or player only)");
  }
  if (i >= tok.size() || tok[i] != ")") return bad("expected ')' after the object");
  ++i;
  // The numbers up to the final ')': 2, 3 or 5 of them.
  std::array<double, 5> v{};
  std::size_t n = 0;
  for (; i + 1 < tok.size(); ++i) {
    if (n == v.size() || !to_double(tok[i], v[n])) return bad("bad number \"" + std::string(tok[i]) + "\"");
    ++n;
  }
  if (n != 2 && n != 3 && n != 5) return bad("expected x y [dir [vx vy]]");
  out.pos = {v[0], v[1]};
  if (n >= 3) out.dir = v[2];
  if (n == 5) out.vel = sim::Vec2{v[3], v[4]};
  return true;
}

Trace read_trace(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TraceError(path, 0, "cannot open");
  return read_trace(in, path);
}

Trace parse_trace(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  return read_trace(in, path);
}

Trace read_trace(std::istream& in, const std::string& path) {
  Trace t;
  t.path = path;
  std::string text;
  int line_no = 0;
  enum class Part { Header, Cycles, Segments, Done } part = Part::Header;
  while (std::getline(in, text)) {
    ++line_no;
    if (text.empty() || text == "\r") continue;
    const Line at(path, line_no);
    json row;
    try {
      row = json::parse(text);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e400
      throw TraceError(path, line_no, std::string("invalid JSON: ") + e.what());
    }
    const std::string& type = at.string(row, "type", "");
    if (type == "header") {
      if (part != Part::Header) at.fail("type", "a second header");
      read_header(at, row, t);
      part = Part::Cycles;
    } else if (type == "cycle") {
      if (part != Part::Cycles) at.fail("type", part == Part::Header ? "cycle before the header" : "cycle after the segments");
      read_cycle(at, row, t);
    } else if (type == "segment") {
      if (part != Part::Cycles && part != Part::Segments) at.fail("type", "segment out of place");
      part = Part::Segments;
      read_segment(at, row, t);
    } else if (type == "footer") {
      if (part != Part::Segments) at.fail("type", "footer before the segments");
      part = Part::Done;
    } else {
      at.fail("type", "unknown line type \"" + type + "\"");
    }
  }
  if (in.bad()) throw TraceError(path, line_no, "read error");
  if (part == Part::Header) throw TraceError(path, line_no, "no header");
  if (t.rounds.empty()) throw TraceError(path, line_no, "no cycle rows");
  if (t.segments.empty()) throw TraceError(path, line_no, "no segment rows");
  if (part != Part::Done) throw TraceError(path, line_no, "truncated: no footer");
  if (t.n_rounds_declared >= 0 && t.n_rounds_declared != static_cast<int>(t.rounds.size()))
    throw TraceError(path, 1, "n_rounds: header says " + std::to_string(t.n_rounds_declared) + ", the file has " +
                                  std::to_string(t.rounds.size()) + " cycle rows");
  if (t.segments.front().first_round != 0)
    throw TraceError(path, t.segments.front().line, "first_round: the first segment must start at round 0");
  if (t.segments.back().result_round != static_cast<int>(t.rounds.size()) - 1)
    throw TraceError(path, t.segments.back().line,
                     "result_round: the last segment must end at the last cycle row (round " +
                         std::to_string(t.rounds.size() - 1) + ")");
  for (std::size_t r = 1; r < t.rounds.size(); ++r) {
    if (!t.rounds[r].state) throw TraceError(path, t.rounds[r].line, "playmode: only round 0 may lack a state");
  }
  return t;
}

}  // namespace pitch::conform
