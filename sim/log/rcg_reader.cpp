#include "sim/log/rcg_reader.hpp"

#include <zlib.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>

#include "sim/params_list.hpp"

namespace sim {

RcgError::RcgError(std::string file, int line, std::string problem)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + problem),
      file_(std::move(file)), line_(line), problem_(std::move(problem)) {}

const std::string* RcgParams::find(const std::string& name) const {
  const auto it = values.find(name);
  return it == values.end() ? nullptr : &it->second;
}

namespace {

// A cursor over one line. Every failure names the file and line.
class Cursor {
 public:
  Cursor(std::string_view text, const std::string& file, int line)
      : p_(text.data()), end_(text.data() + text.size()), file_(file), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const { throw RcgError(file_, line_, what); }

  void skip_ws() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t')) ++p_;
  }
  bool at_end() {
    skip_ws();
    return p_ >= end_;
  }
  /// True (and consumed) when the next non-blank character is `c`.
  bool accept(char c) {
    skip_ws();
    if (p_ < end_ && *p_ == c) {
      ++p_;
      return true;
    }
    return false;
  }
  bool peek(char c) {
    skip_ws();
    return p_ < end_ && *p_ == c;
  }
  void expect(char c, const char* where) {
    skip_ws();
    if (p_ >= end_) fail(std::string("unexpected end of line in ") + where + " (expected '" + c + "')");
    if (*p_ != c) fail(std::string("expected '") + c + "' in " + where + ", found '" + *p_ + "'");
    ++p_;
  }
  /// A bare word: up to blank or parenthesis.
  std::string_view token(const char* where) {
    skip_ws();
    const char* b = p_;
    while (p_ < end_ && *p_ != ' ' && *p_ != '\t' && *p_ != '(' && *p_ != ')') ++p_;
    if (p_ == b) fail(std::string(p_ >= end_ ? "unexpected end of line" : "missing word") + " in " + where);
    return {b, static_cast<std::size_t>(p_ - b)};
  }
  void expect_word(std::string_view word, const char* where) {
    const std::string_view t = token(where);
    if (t != word) fail("expected '" + std::string(word) + "' in " + where + ", found '" + std::string(t) + "'");
  }
  double number(const char* where) {
    skip_ws();
    double v = 0.0;
    const auto res = std::from_chars(p_, end_, v);
    if (res.ec != std::errc() || !delimited(res.ptr)) fail_value("a number", where);
    p_ = res.ptr;
    return v;
  }
  long long integer(const char* where) {
    skip_ws();
    long long v = 0;
    const auto res = std::from_chars(p_, end_, v);
    if (res.ec != std::errc() || !delimited(res.ptr)) fail_value("an integer", where);
    p_ = res.ptr;
    return v;
  }
  int int32(const char* where) {
    const long long v = integer(where);
    if (v < -2147483648LL || v > 2147483647LL) fail(std::string("integer out of range in ") + where);
    return static_cast<int>(v);
  }
  /// STATE: "0" or "0x" followed by hex digits (std::showbase).
  std::uint32_t state(const char* where) {
    const std::string_view t = token(where);
    if (t == "0") return 0;
    std::uint32_t v = 0;
    if (t.size() < 3 || t[0] != '0' || (t[1] != 'x' && t[1] != 'X')) fail_word("a hex state", t, where);
    const auto res = std::from_chars(t.data() + 2, t.data() + t.size(), v, 16);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size()) fail_word("a hex state", t, where);
    return v;
  }
  Side side(const char* where) {
    const std::string_view t = token(where);
    if (t == "l") return Side::Left;
    if (t == "r") return Side::Right;
    fail_word("a side l|r", t, where);
  }
  /// `"..."` without escapes (rcss writes none).
  std::string_view quoted(const char* where) {
    expect('"', where);
    const char* b = p_;
    while (p_ < end_ && *p_ != '"') ++p_;
    if (p_ >= end_) fail(std::string("unterminated string in ") + where);
    std::string_view s(b, static_cast<std::size_t>(p_ - b));
    ++p_;
    return s;
  }
  const char* pos() const { return p_; }
  const char* end() const { return end_; }
  int line() const { return line_; }

 private:
  bool delimited(const char* q) const {
    return q >= end_ || *q == ' ' || *q == '\t' || *q == ')' || *q == '(';
  }
  [[noreturn]] void fail_value(const char* what, const char* where) const {
    if (p_ >= end_) fail(std::string("unexpected end of line in ") + where + " (expected " + what + ")");
    const char* q = p_;
    while (q < end_ && *q != ' ' && *q != ')' && *q != '(') ++q;
    if (q == p_) ++q;  // show the delimiter that stands where the value should be
    fail_word(what, std::string_view(p_, static_cast<std::size_t>(q - p_)), where);
  }
  [[noreturn]] void fail_word(const char* what, std::string_view got, const char* where) const {
    fail(std::string("expected ") + what + " in " + where + ", found '" + std::string(got) + "'");
  }

  const char* p_;
  const char* end_;
  const std::string& file_;
  int line_;
};

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}

// `(NAME (k v)(k v)...)`: the header parameter lists and the player_type lines.
RcgParams parse_param_list(Cursor& c, const char* head, const char* where) {
  RcgParams params;
  c.expect('(', where);
  c.expect_word(head, where);
  for (;;) {
    if (c.accept(')')) break;
    c.expect('(', where);
    std::string name(c.token(where));
    std::string value;
    if (c.peek('"')) value = std::string(c.quoted(where));
    else value = std::string(c.token(where));
    c.expect(')', where);
    if (params.values.count(name)) c.fail(std::string("parameter '") + name + "' given twice in " + where);
    params.order.push_back(name);
    params.values.emplace(std::move(name), std::move(value));
  }
  if (!c.at_end()) c.fail(std::string("unexpected text after ") + where);
  params.line = c.line();
  return params;
}

void parse_player(Cursor& c, RcgFrame& frame, std::array<bool, kNumPlayers>& seen, int version, int index) {
  const char* where = "player element";
  if (c.peek(')')) c.fail("show line has " + std::to_string(index) + " player entries, expected 22");
  c.expect('(', where);
  c.expect('(', where);
  const Side side = c.side(where);
  const int unum = c.int32(where);
  c.expect(')', where);
  if (unum < 1 || unum > kTeamSize) c.fail("player unum " + std::to_string(unum) + " out of range 1..11");
  const int slot = slot_of(side, unum);
  if (seen[slot]) c.fail(std::string("player (") + side_char(side) + ' ' + std::to_string(unum) + ") listed twice");
  seen[slot] = true;
  RcgPlayer& p = frame.players[slot];
  p.side = side;
  p.unum = unum;
  p.type = c.int32(where);
  p.state = c.state(where);
  p.x = c.number(where);
  p.y = c.number(where);
  p.vx = c.number(where);
  p.vy = c.number(where);
  p.body = c.number(where);
  p.neck = c.number(where);
  if (!c.peek('(')) {  // arm target while pointing
    p.pointing = true;
    p.point_x = c.number(where);
    p.point_y = c.number(where);
  }
  bool have_v = false, have_s = false, have_c = false;
  while (c.accept('(')) {
    const std::string_view tag = c.token(where);
    if (tag == "v") {
      const std::string_view quality = c.token("view element");
      if (quality == "h") p.view_high = true;
      else if (quality == "l") p.view_high = false;
      else c.fail("expected view quality h|l, found '" + std::string(quality) + "'");
      p.view_width = c.number("view element");
      have_v = true;
    } else if (tag == "fp") {
      if (version < 6) c.fail("(fp ...) element in a version 5 log");
      p.has_focus_point = true;
      p.focus_dist = c.number("focus element");
      p.focus_dir = c.number("focus element");
    } else if (tag == "s") {
      p.stamina = c.number("stamina element");
      p.effort = c.number("stamina element");
      p.recovery = c.number("stamina element");
      p.capacity = c.number("stamina element");
      have_s = true;
    } else if (tag == "f") {
      p.attention_side = c.side("attention element");
      p.attention_unum = c.int32("attention element");
    } else if (tag == "c") {
      const int expected = version >= 6 ? 12 : 11;
      int n = 0;
      while (!c.peek(')')) {
        if (n >= expected) c.fail("count element has more than " + std::to_string(expected) + " values");
        p.counts[static_cast<std::size_t>(n++)] = c.int32("count element");
      }
      if (n != expected)
        c.fail("count element has " + std::to_string(n) + " values, expected " + std::to_string(expected));
      have_c = true;
    } else {
      c.fail("unknown player element '(" + std::string(tag) + "'");
    }
    c.expect(')', where);
  }
  if (!have_v) c.fail("player element without (v ...)");
  if (version >= 6 && !p.has_focus_point) c.fail("player element without (fp ...)");
  if (!have_s) c.fail("player element without (s ...)");
  if (!have_c) c.fail("player element without (c ...)");
  c.expect(')', where);
}

class Parser {
 public:
  explicit Parser(const std::string& name) { log_.path = name; }

  void line(std::string_view text, int number) {
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    Cursor c(text, log_.path, number);
    if (number == 1) {
      if (text == "ULG6") log_.version = 6;
      else if (text == "ULG5") log_.version = 5;
      else if (starts_with(text, "ULG")) c.fail("unsupported rcg version '" + std::string(text) + "' (5 or 6 are read)");
      else c.fail("not a text game log (first line must be ULG5 or ULG6)");
      return;
    }
    if (text.empty()) return;
    if (starts_with(text, "(show ")) show(c);
    else if (starts_with(text, "(playmode ")) playmode(c);
    else if (starts_with(text, "(team ")) team(c);
    else if (starts_with(text, "(msg ")) msg(c, text);
    else if (starts_with(text, "(server_param ")) log_.server_params = parse_param_list(c, "server_param", "server_param");
    else if (starts_with(text, "(player_param ")) log_.player_params = parse_param_list(c, "player_param", "player_param");
    else if (starts_with(text, "(player_type ")) log_.player_types.push_back(parse_param_list(c, "player_type", "player_type"));
    else if (starts_with(text, "(team_graphic_")) log_.team_graphics.emplace_back(text);
    else {
      const std::string_view head = text.substr(0, std::min<std::size_t>(text.size(), 20));
      c.fail("unknown record '" + std::string(head) + "'");
    }
  }

  RcgLog take() { return std::move(log_); }
  void reserve_frames(std::size_t n) { log_.frames.reserve(n); }
  bool empty() const { return log_.version == 0; }

 private:
  void show(Cursor& c) {
    c.expect('(', "show line");
    c.expect_word("show", "show line");
    RcgFrame& f = log_.frames.emplace_back();
    f.time = c.int32("show line");
    if (log_.frames.size() > 1) {
      const RcgFrame& prev = log_.frames[log_.frames.size() - 2];
      if (f.time < prev.time)
        c.fail("show time " + std::to_string(f.time) + " goes back from " + std::to_string(prev.time));
      // No stoppage time in the log: a viewer numbers repeated lines T,1, T,2, ...
      f.stoppage = f.time == prev.time ? prev.stoppage + 1 : 0;
    }
    f.mode = mode_;
    f.team_names = team_.names;
    f.score = team_.score;
    f.has_penalties = team_.has_penalties;
    f.pen_score = team_.pen_score;
    f.pen_miss = team_.pen_miss;
    c.expect('(', "ball element");
    c.expect('(', "ball element");
    c.expect_word("b", "ball element");
    c.expect(')', "ball element");
    f.ball_x = c.number("ball element");
    f.ball_y = c.number("ball element");
    f.ball_vx = c.number("ball element");
    f.ball_vy = c.number("ball element");
    c.expect(')', "ball element");
    std::array<bool, kNumPlayers> seen{};
    for (int i = 0; i < kNumPlayers; ++i) parse_player(c, f, seen, log_.version, i);
    if (!c.peek(')')) c.fail("show line has more than 22 player entries");
    c.expect(')', "show line");
    if (!c.at_end()) c.fail("unexpected text after the show line");
  }

  void playmode(Cursor& c) {
    c.expect('(', "playmode line");
    c.expect_word("playmode", "playmode line");
    c.int32("playmode line");
    const std::string_view name = c.token("playmode line");
    const auto mode = playmode_from_name(name);
    if (!mode) c.fail("unknown play mode '" + std::string(name) + "'");
    c.expect(')', "playmode line");
    if (!c.at_end()) c.fail("unexpected text after the playmode line");
    mode_ = *mode;
  }

  void team(Cursor& c) {
    const char* where = "team line";
    c.expect('(', where);
    c.expect_word("team", where);
    RcgTeamRecord r;
    r.time = c.int32(where);
    for (int i = 0; i < 2; ++i) {
      const std::string_view name = c.token(where);
      r.names[i] = name == "null" ? std::string() : std::string(name);
    }
    r.score[0] = c.int32(where);
    r.score[1] = c.int32(where);
    if (!c.peek(')')) {
      r.has_penalties = true;
      r.pen_score[0] = c.int32(where);
      r.pen_miss[0] = c.int32(where);
      r.pen_score[1] = c.int32(where);
      r.pen_miss[1] = c.int32(where);
    }
    c.expect(')', where);
    if (!c.at_end()) c.fail("unexpected text after the team line");
    team_ = r;
    log_.team_records.push_back(std::move(r));
  }

  void msg(Cursor& c, std::string_view text) {
    const char* where = "msg line";
    c.expect('(', where);
    c.expect_word("msg", where);
    RcgMessage m;
    m.time = c.int32(where);
    m.board = c.int32(where);
    c.expect('"', where);
    // The text is not escaped: it runs to the last quote, which the closing ')' follows.
    std::size_t close = text.size();
    while (close > 0 && (text[close - 1] == ' ' || text[close - 1] == '\t')) --close;
    if (close == 0 || text[close - 1] != ')') c.fail("unexpected end of line in msg line (expected '\")')");
    --close;
    while (close > 0 && (text[close - 1] == ' ' || text[close - 1] == '\t')) --close;
    const std::size_t start = static_cast<std::size_t>(c.pos() - text.data());
    if (close <= start || text[close - 1] != '"') c.fail("unterminated string in msg line");
    m.text = std::string(text.substr(start, close - 1 - start));
    m.frame = static_cast<int>(log_.frames.size());
    if (m.board == 1 && starts_with(m.text, "(result ")) {
      log_.has_result = true;
      log_.result = m.text;
    }
    log_.messages.push_back(std::move(m));
  }

  RcgLog log_;
  PlayMode mode_ = PlayMode::BeforeKickOff;
  RcgTeamRecord team_;
};

// Reads a whole file through zlib, which passes plain files through unchanged.
// Expected size of the text: a gzip member ends with its uncompressed size mod 2^32.
std::size_t size_hint(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return 0;
  unsigned char head[2] = {0, 0};
  unsigned char tail[4] = {0, 0, 0, 0};
  std::size_t hint = 0;
  if (std::fread(head, 1, 2, f) == 2 && std::fseek(f, 0, SEEK_END) == 0) {
    const long size = std::ftell(f);
    if (head[0] == 0x1f && head[1] == 0x8b) {
      if (size >= 4 && std::fseek(f, -4, SEEK_END) == 0 && std::fread(tail, 1, 4, f) == 4)
        hint = tail[0] | (tail[1] << 8) | (tail[2] << 16) | (static_cast<std::size_t>(tail[3]) << 24);
    } else if (size > 0) {
      hint = static_cast<std::size_t>(size);
    }
  }
  std::fclose(f);
  return hint;
}

// The line where readable data stops (for errors about the compressed stream).
int line_of_end(const std::string& data) {
  int line = 1;
  for (char ch : data) line += ch == '\n';
  return line;
}

std::string slurp(const std::string& path) {
  gzFile gz = gzopen(path.c_str(), "rb");
  if (!gz) throw RcgError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  gzbuffer(gz, 1 << 18);
  std::string data;
  data.reserve(size_hint(path) + (1 << 20));
  constexpr std::size_t kChunk = 1 << 20;
  for (;;) {
    const std::size_t old = data.size();
    data.resize(old + kChunk);
    const int n = gzread(gz, data.data() + old, static_cast<unsigned>(kChunk));
    if (n < 0) {
      int err = 0;
      const std::string msg = gzerror(gz, &err);
      data.resize(old);
      gzclose(gz);
      throw RcgError(path, line_of_end(data), "compressed data is damaged or truncated (" + msg + ")");
    }
    data.resize(old + static_cast<std::size_t>(n));
    if (n == 0) break;
  }
  // At the end of the input gzread just stops; Z_BUF_ERROR says the stream ended mid-member.
  int err = Z_OK;
  gzerror(gz, &err);
  gzclose(gz);
  if (err == Z_BUF_ERROR) throw RcgError(path, line_of_end(data), "compressed data is truncated (unexpected end of file)");
  return data;
}

// Header value parsers for params_from_log / player_types_from_log.
bool parse_value(const std::string& s, double& out) {
  const auto res = std::from_chars(s.data(), s.data() + s.size(), out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size();
}
bool parse_value(const std::string& s, int& out) {
  const auto res = std::from_chars(s.data(), s.data() + s.size(), out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size();
}
bool parse_value(const std::string& s, bool& out) {
  if (s == "1" || s == "true" || s == "on") out = true;
  else if (s == "0" || s == "false" || s == "off") out = false;
  else return false;
  return true;
}
bool parse_value(const std::string& s, std::string& out) {
  out = s;
  return true;
}

template <class T>
void apply(const RcgLog& log, const RcgParams& params, const char* section, const char* name, T& field) {
  const std::string* v = params.find(name);
  if (v && !parse_value(*v, field))
    throw RcgError(log.path, params.line, std::string("bad value '") + *v + "' for " + section + "::" + name);
}

// View width and synch-see from the logged degrees (spec §4.9).
void recover_view(Player& p, double deg, double visible_angle) {
  auto near = [&](double v) { return std::fabs(deg - v) < 5e-4; };
  p.synch_see = true;
  if (near(visible_angle * 2.0)) p.view_width = ViewWidth::Wide;
  else if (near(visible_angle * 4.0 / 3.0)) p.view_width = ViewWidth::Normal;
  else if (near(visible_angle * 2.0 / 3.0)) p.view_width = ViewWidth::Narrow;
  else if (near(visible_angle)) {
    p.view_width = ViewWidth::Normal;
    p.synch_see = false;
  } else if (near(visible_angle * 0.5)) {
    p.view_width = ViewWidth::Narrow;
    p.synch_see = false;
  } else {
    p.view_width = ViewWidth::Normal;
  }
}

// rcss Deg2Rad(a) = a * DEG2RAD.
constexpr double kDeg2Rad = kPi / 180.0;

}  // namespace

RcgLog parse_rcg(const std::string& text, const std::string& name) {
  Parser parser(name);
  // Frames are large (22 players); one reservation avoids moving them all while growing.
  std::size_t shows = 0;
  for (std::size_t at = text.find("(show "); at != std::string::npos; at = text.find("\n(show ", at + 1)) ++shows;
  parser.reserve_frames(shows);
  int number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    parser.line(std::string_view(text).substr(pos, nl - pos), ++number);
    pos = nl + 1;
  }
  if (parser.empty()) throw RcgError(name, 1, "empty file (expected ULG5 or ULG6)");
  return parser.take();
}

RcgLog read_rcg(const std::string& path) { return parse_rcg(slurp(path), path); }

Params params_from_log(const RcgLog& log) {
  Params p;
#define PITCH_RCG_APPLY(type, name, value) apply(log, log.server_params, "server", #name, p.server.name);
  PITCH_SERVER_PARAMS(PITCH_RCG_APPLY)
#undef PITCH_RCG_APPLY
#define PITCH_RCG_APPLY(type, name, value) apply(log, log.player_params, "player", #name, p.player.name);
  PITCH_PLAYER_PARAMS(PITCH_RCG_APPLY)
#undef PITCH_RCG_APPLY
  return p;
}

std::vector<PlayerType> player_types_from_log(const RcgLog& log) {
  std::vector<PlayerType> types;
  for (const RcgParams& tp : log.player_types) {
    PlayerType t;
#define PITCH_RCG_TYPE_FIELD(name) apply(log, tp, "player_type", #name, t.name);
    PITCH_RCG_TYPE_FIELD(id)
    PITCH_RCG_TYPE_FIELD(player_speed_max)
    PITCH_RCG_TYPE_FIELD(stamina_inc_max)
    PITCH_RCG_TYPE_FIELD(player_decay)
    PITCH_RCG_TYPE_FIELD(inertia_moment)
    PITCH_RCG_TYPE_FIELD(dash_power_rate)
    PITCH_RCG_TYPE_FIELD(player_size)
    PITCH_RCG_TYPE_FIELD(kickable_margin)
    PITCH_RCG_TYPE_FIELD(kick_rand)
    PITCH_RCG_TYPE_FIELD(extra_stamina)
    PITCH_RCG_TYPE_FIELD(effort_max)
    PITCH_RCG_TYPE_FIELD(effort_min)
    PITCH_RCG_TYPE_FIELD(kick_power_rate)
    PITCH_RCG_TYPE_FIELD(foul_detect_probability)
    PITCH_RCG_TYPE_FIELD(catchable_area_l_stretch)
    PITCH_RCG_TYPE_FIELD(unum_far_length)
    PITCH_RCG_TYPE_FIELD(unum_too_far_length)
    PITCH_RCG_TYPE_FIELD(team_far_length)
    PITCH_RCG_TYPE_FIELD(team_too_far_length)
    PITCH_RCG_TYPE_FIELD(player_max_observation_length)
    PITCH_RCG_TYPE_FIELD(ball_vel_far_length)
    PITCH_RCG_TYPE_FIELD(ball_vel_too_far_length)
    PITCH_RCG_TYPE_FIELD(ball_max_observation_length)
    PITCH_RCG_TYPE_FIELD(flag_chg_far_length)
    PITCH_RCG_TYPE_FIELD(flag_chg_too_far_length)
    PITCH_RCG_TYPE_FIELD(flag_max_observation_length)
    PITCH_RCG_TYPE_FIELD(dist_noise_rate)
    PITCH_RCG_TYPE_FIELD(focus_dist_noise_rate)
    PITCH_RCG_TYPE_FIELD(land_dist_noise_rate)
    PITCH_RCG_TYPE_FIELD(land_focus_dist_noise_rate)
#undef PITCH_RCG_TYPE_FIELD
    types.push_back(t);
  }
  return types;
}

World world_from_frame(const RcgFrame& frame, const Params& params) {
  World w;
  w.time = frame.time;
  w.stoppage = frame.stoppage;
  w.mode = frame.mode;
  w.team_names = frame.team_names;
  w.score = frame.score;
  w.pen_score = frame.pen_score;
  w.pen_miss = frame.pen_miss;
  w.pen_taken = frame.has_penalties;
  w.ball.pos = {frame.ball_x, frame.ball_y};
  w.ball.vel = {frame.ball_vx, frame.ball_vy};
  for (int i = 0; i < kNumPlayers; ++i) {
    const RcgPlayer& r = frame.players[static_cast<std::size_t>(i)];
    Player& p = w.at(i);
    p.side = i < kTeamSize ? Side::Left : Side::Right;
    p.unum = i % kTeamSize + 1;
    p.enabled = r.state != 0;
    p.state = r.state;
    p.goalie = (r.state & GOALIE) != 0;
    p.red_card = (r.state & RED_CARD) != 0;
    p.type = r.type;
    p.pos = {r.x, r.y};
    p.vel = {r.vx, r.vy};
    p.body = r.body * kDeg2Rad;
    p.neck = r.neck * kDeg2Rad;
    p.body_pending = p.body;
    p.neck_pending = p.neck;
    p.arm_timer = r.pointing ? 0 : params.server.point_to_duration;
    p.arm_target = {r.point_x, r.point_y};
    p.view_high = r.view_high;
    recover_view(p, r.view_width, params.server.visible_angle);
    p.focus_dist = r.focus_dist;
    p.focus_dir = r.focus_dir * kDeg2Rad;
    p.stamina = r.stamina;
    p.effort = r.effort;
    p.recovery = r.recovery;
    p.capacity = r.capacity;
    p.attention_side = r.attention_side;
    p.attention_unum = r.attention_unum;
    const auto& n = r.counts;
    p.count = Counters{n[0], n[1], n[2], n[3], n[4], n[5], n[6], n[7], n[8], n[9], n[10], n[11]};
  }
  return w;
}

}  // namespace sim
