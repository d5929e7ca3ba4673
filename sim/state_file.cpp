// The state file: a writer and a reader visitor over the walk of sim/state_visit.hpp, and
// the model (parameters by their rcss names, the player types) around it.
#include "sim/state_file.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "sim/output_file.hpp"
#include "sim/param_table.hpp"

namespace sim {

template <class V, Is<PlayerType> T>
void visit_fields(V& v, T& t) {
  v.leaf("id", t.id);
  v.leaf("player_speed_max", t.player_speed_max);
  v.leaf("stamina_inc_max", t.stamina_inc_max);
  v.leaf("player_decay", t.player_decay);
  v.leaf("inertia_moment", t.inertia_moment);
  v.leaf("dash_power_rate", t.dash_power_rate);
  v.leaf("player_size", t.player_size);
  v.leaf("kickable_margin", t.kickable_margin);
  v.leaf("kick_rand", t.kick_rand);
  v.leaf("extra_stamina", t.extra_stamina);
  v.leaf("effort_max", t.effort_max);
  v.leaf("effort_min", t.effort_min);
  v.leaf("kick_power_rate", t.kick_power_rate);
  v.leaf("foul_detect_probability", t.foul_detect_probability);
  v.leaf("catchable_area_l_stretch", t.catchable_area_l_stretch);
  v.leaf("unum_far_length", t.unum_far_length);
  v.leaf("unum_too_far_length", t.unum_too_far_length);
  v.leaf("team_far_length", t.team_far_length);
  v.leaf("team_too_far_length", t.team_too_far_length);
  v.leaf("player_max_observation_length", t.player_max_observation_length);
  v.leaf("ball_vel_far_length", t.ball_vel_far_length);
  v.leaf("ball_vel_too_far_length", t.ball_vel_too_far_length);
  v.leaf("ball_max_observation_length", t.ball_max_observation_length);
  v.leaf("flag_chg_far_length", t.flag_chg_far_length);
  v.leaf("flag_chg_too_far_length", t.flag_chg_too_far_length);
  v.leaf("flag_max_observation_length", t.flag_max_observation_length);
  v.leaf("dist_noise_rate", t.dist_noise_rate);
  v.leaf("focus_dist_noise_rate", t.focus_dist_noise_rate);
  v.leaf("land_dist_noise_rate", t.land_dist_noise_rate);
  v.leaf("land_focus_dist_noise_rate", t.land_focus_dist_noise_rate);
}

template <class V, Is<SimulatorOptions> T>
void visit_fields(V& v, T& o) {
  v.leaf("referee_enabled", o.referee_enabled);
  v.leaf("shuffle_objects", o.shuffle_objects);
}

template <class V, Is<MatchOptions> T>
void visit_fields(V& v, T& o) {
  v.leaf("auto_kick_off", o.auto_kick_off);
  v.leaf("perceive", o.perceive);
  visit(v, "fixed_order", o.fixed_order);
}

namespace {

constexpr std::string_view kMagic = "pitch-match-state 1";

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + '"';
}

std::string format_double(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

/// Keeps the dotted path of the member being visited.
class Path {
 public:
  void enter(std::string_view name) { parts_.emplace_back(name); }
  void leave() { parts_.pop_back(); }
  std::string key(std::string_view leaf) const {
    std::string k;
    for (const std::string& p : parts_) k += p + '.';
    return k += leaf;
  }

 private:
  std::vector<std::string> parts_;
};

class Writer {
 public:
  static constexpr bool mutates = false;
  static constexpr bool names = true;
  void enter(std::string_view name) { path_.enter(name); }
  void leave() { path_.leave(); }
  template <class T>
  void leaf(std::string_view name, const T& x) {
    line(path_.key(name), value_text(x));
  }
  void line(const std::string& key, const std::string& value) { out_ += key + ' ' + value + '\n'; }
  std::string& text() { return out_; }

 private:
  template <class T>
  static std::string value_text(const T& x) {
    if constexpr (std::is_same_v<T, std::string>) {
      return quote(x);
    } else if constexpr (std::is_same_v<T, bool>) {
      return x ? "true" : "false";
    } else if constexpr (std::is_floating_point_v<T>) {
      return format_double(x);
    } else if constexpr (std::is_enum_v<T>) {
      return std::to_string(static_cast<long long>(x));
    } else {
      return std::to_string(x);
    }
  }

  Path path_;
  std::string out_;
};

/// The lines of a file, read one key at a time in the order of the walk.
class Lines {
 public:
  Lines(const std::string& text, std::string name) : name_(std::move(name)) {
    std::istringstream in(text);
    std::string l;
    while (std::getline(in, l)) lines_.push_back(l);
  }
  const std::string& name() const { return name_; }
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw StateFileError(name_ + ":" + std::to_string(next_) + ": " + (key.empty() ? "" : key + ": ") + why);
  }
  /// The value text of the next line, which must hold `key`.
  std::string take(const std::string& key) {
    if (next_ >= lines_.size()) {
      ++next_;
      fail(key, "missing (the file ends before it)");
    }
    const std::string& l = lines_[next_++];
    const std::size_t space = l.find(' ');
    const std::string found = l.substr(0, space);
    if (found != key) fail(key, "expected this key, found '" + found + "'");
    if (space == std::string::npos) fail(key, "no value");
    return l.substr(space + 1);
  }
  std::string take_line() { return next_ < lines_.size() ? lines_[next_++] : (++next_, std::string()); }
  void expect_end() {
    if (next_ < lines_.size()) {
      ++next_;
      fail("", "unexpected line after the end of the state: '" + lines_[next_ - 1] + "'");
    }
  }

 private:
  std::string name_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0;
};

template <class T>
bool enum_in_range(long long v) {
  if constexpr (std::is_same_v<T, Side>) return v == -1 || v == 0 || v == 1;
  if constexpr (std::is_same_v<T, PlayMode>) return v >= 0 && v < static_cast<long long>(PlayMode::Count);
  if constexpr (std::is_same_v<T, ViewWidth>) return v >= 0 && v <= 2;
  return false;
}

template <class T>
void parse_value(Lines& lines, const std::string& key, const std::string& text, T& x) {
  if constexpr (std::is_same_v<T, std::string>) {
    if (text.size() < 2 || text.front() != '"' || text.back() != '"') lines.fail(key, "expected a quoted string");
    std::string s;
    for (std::size_t i = 1; i + 1 < text.size(); ++i) {
      char c = text[i];
      if (c == '\\') {
        if (i + 2 >= text.size()) lines.fail(key, "a backslash ends the string");
        c = text[++i];
        if (c == 'n') c = '\n';
        else if (c != '"' && c != '\\') lines.fail(key, std::string("unknown escape \\") + c);
      }
      s += c;
    }
    x = std::move(s);
  } else if constexpr (std::is_same_v<T, bool>) {
    if (text == "true") x = true;
    else if (text == "false") x = false;
    else lines.fail(key, "expected true or false, found '" + text + "'");
  } else if constexpr (std::is_floating_point_v<T>) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size()) lines.fail(key, "expected a number, found '" + text + "'");
    x = v;
  } else if constexpr (std::is_enum_v<T>) {
    long long v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !enum_in_range<T>(v))
      lines.fail(key, "'" + text + "' is not a valid value");
    x = static_cast<T>(v);
  } else {
    T v{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size())
      lines.fail(key, "expected an integer in range, found '" + text + "'");
    x = v;
  }
}

class Reader {
 public:
  static constexpr bool mutates = true;
  static constexpr bool names = true;
  explicit Reader(Lines& lines) : lines_(lines) {}
  void enter(std::string_view name) { path_.enter(name); }
  void leave() { path_.leave(); }
  template <class T>
  void leaf(std::string_view name, T& x) {
    const std::string key = path_.key(name);
    parse_value(lines_, key, lines_.take(key), x);
    // A size bounds what follows: no file can make the reader allocate without limit.
    if constexpr (std::is_same_v<T, std::size_t>)
      if (name == "size" && x > kMaxElements) lines_.fail(key, "more than " + std::to_string(kMaxElements) + " elements");
  }

 private:
  static constexpr std::size_t kMaxElements = 100000;
  Lines& lines_;
  Path path_;
};

/// Checks every member that holds a player slot (-1: none): a file must not make the
/// referees index out of the 22 players.
class SlotCheck {
 public:
  static constexpr bool mutates = false;
  static constexpr bool names = true;
  explicit SlotCheck(Lines& lines) : lines_(lines) {}
  void enter(std::string_view name) { path_.enter(name); }
  void leave() { path_.leave(); }
  template <class T>
  void leaf(std::string_view name, const T& x) {
    if constexpr (std::is_same_v<T, int>) {
      static constexpr std::string_view kSlotNames[] = {"slot", "ball_holder", "last_touched", "last_indirect_kicker",
                                                         "kick_taker", "last_back_passer", "before_last_back_passer",
                                                         "last_taker"};
      for (std::string_view s : kSlotNames)
        if (name == s && (x < -1 || x >= kNumPlayers))
          throw StateFileError(lines_.name() + ": " + path_.key(name) + ": " + std::to_string(x) +
                               " is not -1 or a slot 0..21");
    }
  }

 private:
  Lines& lines_;
  Path path_;
};

void write_params(Writer& w, const Params& params) {
  for (const ParamInfo& info : param_table()) {
    const std::string key = "model." + info.key();
    std::visit(
        [&](const auto* p) {
          using T = std::remove_cvref_t<decltype(*p)>;
          if constexpr (std::is_same_v<T, std::string>) w.line(key, quote(*p));
          else if constexpr (std::is_same_v<T, bool>) w.line(key, *p ? "true" : "false");
          else if constexpr (std::is_same_v<T, double>) w.line(key, format_double(*p));
          else w.line(key, std::to_string(*p));
        },
        info.cref(params));
  }
}

void read_params(Lines& lines, Params& params) {
  for (const ParamInfo& info : param_table()) {
    const std::string key = "model." + info.key();
    const std::string text = lines.take(key);
    std::visit([&](auto* p) { parse_value(lines, key, text, *p); }, info.ref(params));
  }
}

}  // namespace

std::string format_match_state(const Match& match, std::uint64_t seed) {
  if (match.sensed())
    throw std::logic_error("format_match_state: the state is taken between a step and its sensing");
  Writer w;
  w.text() += std::string(kMagic) + '\n';
  w.line("seed", std::to_string(seed));
  const Model& model = *match.sim().model();
  write_params(w, model.params);
  w.enter("model");
  visit(w, "types", model.types);
  visit(w, "options", model.options);
  w.leave();
  visit(w, "options", match.options());
  visit(w, "match", match);
  return std::move(w.text());
}

SavedMatch parse_match_state(const std::string& text, const std::string& name) {
  Lines lines(text, name);
  if (lines.take_line() != kMagic) lines.fail("", "not a pitch match state (the first line is not '" + std::string(kMagic) + "')");
  std::uint64_t seed = 0;
  parse_value(lines, "seed", lines.take("seed"), seed);
  Reader r(lines);
  auto model = std::make_shared<Model>();
  read_params(lines, model->params);
  r.enter("model");
  visit(r, "types", model->types);
  if (model->types.empty()) lines.fail("model.types.size", "no player types");
  for (std::size_t i = 0; i < model->types.size(); ++i)
    if (model->types[i].id != static_cast<int>(i)) lines.fail("model.types", "type " + std::to_string(i) + " has id " + std::to_string(model->types[i].id));
  visit(r, "options", model->options);
  r.leave();
  MatchOptions options;
  visit(r, "options", options);
  for (int slot : options.fixed_order)
    if (slot < 0 || slot >= kNumPlayers) lines.fail("options.fixed_order", "slot " + std::to_string(slot) + " out of range");
  SavedMatch saved{seed, Match(std::shared_ptr<const Model>(std::move(model)), seed, std::move(options))};
  visit(r, "match", saved.match);
  // Values that index something: a file must not make the simulator read out of bounds.
  const World& w = saved.match.world();
  for (const Player& p : w.players)
    if (p.type < 0 || p.type >= static_cast<int>(saved.match.sim().types().size()))
      lines.fail("match.sim.world.players", "a player has type " + std::to_string(p.type) + ", which the model lacks");
  SlotCheck slots(lines);
  visit(slots, "match", saved.match);
  std::array<bool, kNumPlayers> in_order{};
  for (int slot : saved.match.order()) {
    if (slot < 0 || slot >= kNumPlayers || in_order[static_cast<std::size_t>(slot)])
      lines.fail("match.order", "not an order of the 22 slots");
    in_order[static_cast<std::size_t>(slot)] = true;
  }
  lines.expect_end();
  return saved;
}

void write_match_state(const std::string& path, const Match& match, std::uint64_t seed) {
  try {
    write_file_replacing(path, format_match_state(match, seed));
  } catch (const OutputFileError& e) {
    throw StateFileError(std::string("cannot write the state file: ") + e.what());
  }
}

SavedMatch read_match_state(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw StateFileError(path + ": cannot open the state file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_match_state(text.str(), path);
}

}  // namespace sim
