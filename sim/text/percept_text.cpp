// Writing and reading the sense_body, hear and fullstate messages. The writers follow the
// rcssserver serializers field by field (a space before every group, the version decides which
// groups exist); the readers walk the text with a small cursor and stop at the first character
// that does not fit the layout, naming what was expected there.
#include "sim/text/percept_text.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace sim {

void append_number(std::string& out, double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%g", v);
  out.append(buf, static_cast<std::size_t>(n));
}

std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

namespace {

const char* width_name(ViewWidth w) {
  switch (w) {
    case ViewWidth::Narrow: return "narrow";
    case ViewWidth::Wide: return "wide";
    case ViewWidth::Normal: break;
  }
  return "normal";
}

/// " (NAME N)"
void group(std::string& out, const char* name, int n) {
  out += " (";
  out += name;
  out += ' ';
  out += std::to_string(n);
  out += ')';
}

void append_int(std::string& out, int n) { out += std::to_string(n); }

void append_arm(std::string& out, int movable, int expires, double dist, double dir, int count) {
  out += " (arm (movable ";
  append_int(out, movable);
  out += ") (expires ";
  append_int(out, expires);
  out += ") (target ";
  append_number(out, dist);
  out += ' ';
  append_number(out, dir);
  out += ") (count ";
  append_int(out, count);
  out += "))";
}

}  // namespace

std::string format_sense_body(const SenseBody& s, int v) {
  std::string out;
  out.reserve(400);
  out += "(sense_body ";
  append_int(out, s.time);
  out += " (view_mode ";
  out += s.view_high ? "high " : "low ";
  out += width_name(s.view_width);
  out += ") (stamina ";
  append_number(out, s.stamina);
  out += ' ';
  append_number(out, s.effort);
  if (v >= 13) {
    out += ' ';
    append_number(out, s.capacity);
  }
  out += ") (speed ";
  append_number(out, s.speed);
  if (v >= 6) {
    out += ' ';
    append_int(out, s.speed_dir);
  }
  out += ')';
  if (v >= 5) group(out, "head_angle", s.head_angle);
  group(out, "kick", s.count.kick);
  group(out, "dash", s.count.dash);
  group(out, "turn", s.count.turn);
  group(out, "say", s.count.say);
  if (v >= 5) group(out, "turn_neck", s.count.turn_neck);
  if (v >= 7) {
    group(out, "catch", s.count.catch_);
    group(out, "move", s.count.move);
    group(out, "change_view", s.count.change_view);
  }
  if (v >= 18) group(out, "change_focus", s.count.change_focus);
  if (v >= 8) {
    append_arm(out, s.arm_movable, s.arm_expires, s.arm_target_dist, s.arm_target_dir, s.count.pointto);
    out += " (focus (target ";
    if (s.focus_side == Side::Neutral) {
      out += "none";
    } else {
      out += side_char(s.focus_side);
      out += ' ';
      append_int(out, s.focus_unum);
    }
    out += ") (count ";
    append_int(out, s.count.attentionto);
    out += ")) (tackle (expires ";
    append_int(out, s.tackle_expires);
    out += ") (count ";
    append_int(out, s.count.tackle);
    out += "))";
  }
  if (v >= 12) {
    out += " (collision";
    if (s.collision_ball) out += " (ball)";
    if (s.collision_player) out += " (player)";
    if (s.collision_post) out += " (post)";
    if (!s.collision_ball && !s.collision_player && !s.collision_post) out += " none";
    out += ')';
  }
  if (v >= 14) {
    out += " (foul (charged ";
    append_int(out, s.foul_charged);
    out += ") (card ";
    out += s.card == SenseBody::Card::Red ? "red" : s.card == SenseBody::Card::Yellow ? "yellow" : "none";
    out += "))";
  }
  if (v >= 18) {
    out += " (focus_point ";
    append_number(out, s.focus_dist);
    out += ' ';
    append_number(out, s.focus_dir);
    out += ')';
  }
  out += ')';
  return out;
}

std::string format_player_type_change(const PlayerTypeChange& c) {
  std::string out = "(change_player_type ";
  append_int(out, c.unum);
  if (c.type >= 0) {
    out += ' ';
    append_int(out, c.type);
  }
  out += ')';
  return out;
}

std::string format_hear(const Hear& h) {
  std::string out = "(hear ";
  append_int(out, h.time);
  auto quoted = [&out](const std::string& m) {
    out += " \"";
    out += m;
    out += '"';
  };
  switch (h.source) {
    case Hear::Source::Referee:
      out += " referee ";
      out += h.message;
      break;
    case Hear::Source::Self:
      out += " self";
      quoted(h.message);
      break;
    case Hear::Source::Teammate:
      if (h.partial) {
        out += " our ";
        append_int(out, h.unum);
      } else {
        out += ' ';
        append_int(out, h.dir);
        out += " our ";
        append_int(out, h.unum);
        quoted(h.message);
      }
      break;
    case Hear::Source::Opponent:
      if (h.partial) {
        out += " opp";
      } else {
        out += ' ';
        append_int(out, h.dir);
        out += " opp";
        quoted(h.message);
      }
      break;
    case Hear::Source::Coach:
    case Hear::Source::OnlineCoachLeft:
    case Hear::Source::OnlineCoachRight:
      out += h.source == Hear::Source::Coach             ? " coach"
             : h.source == Hear::Source::OnlineCoachLeft ? " online_coach_left"
                                                         : " online_coach_right";
      if (!h.message.empty() && h.message.front() == '(') {
        out += ' ';
        out += h.message;  // a CLang message
      } else {
        quoted(h.message);
      }
      break;
  }
  out += ')';
  return out;
}

std::string format_fullstate(const FullState& f, int v) {
  std::string out;
  out.reserve(200 + 120 * f.players.size());
  out += "(fullstate ";
  append_int(out, f.time);
  out += " (pmode ";
  out += f.mode;
  out += ") (vmode ";
  out += f.view_high ? "high " : "low ";
  out += width_name(f.view_width);
  out += ") (count ";
  const Counters& c = f.count;
  for (int n : {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view}) {
    append_int(out, n);
    out += ' ';
  }
  append_int(out, c.say);
  if (v >= 18) {
    out += ' ';
    append_int(out, c.change_focus);
  }
  out += ')';
  append_arm(out, f.arm_movable, f.arm_expires, f.arm_target_dist, f.arm_target_dir, c.pointto);
  out += " (score ";
  append_int(out, f.score_own);
  out += ' ';
  append_int(out, f.score_opp);
  out += ") ((b) ";
  for (double x : {f.ball_x, f.ball_y, f.ball_vx}) {
    append_number(out, x);
    out += ' ';
  }
  append_number(out, f.ball_vy);
  out += ')';
  for (const FullStatePlayer& p : f.players) {
    out += " ((p ";
    out += side_char(p.side);
    out += ' ';
    append_int(out, p.unum);
    if (p.goalie) out += " g";
    if (v >= 14 || !p.goalie) {
      out += ' ';
      append_int(out, p.type);
    }
    out += ')';
    for (double x : {p.x, p.y, p.vx, p.vy, p.body, p.neck}) {
      out += ' ';
      append_number(out, x);
    }
    if (p.pointing) {
      out += ' ';
      append_number(out, p.arm_dist);
      out += ' ';
      append_number(out, p.arm_dir);
    }
    if (v >= 18) {
      out += " (focus_point ";
      append_number(out, p.focus_dist);
      out += ' ';
      append_number(out, p.focus_dir);
      out += ')';
    }
    out += " (stamina ";
    append_number(out, p.stamina);
    out += ' ';
    append_number(out, p.effort);
    out += ' ';
    append_number(out, p.recovery);
    if (v >= 13) {
      out += ' ';
      append_number(out, p.capacity);
    }
    out += ')';
    if (v >= 13 && p.action != 0 && (p.action != 'f' || v >= 14)) {
      out += ' ';
      out += p.action;
    }
    if (v >= 14 && p.card != 0) {
      out += ' ';
      out += p.card;
    }
    out += ')';
  }
  out += ')';
  return out;
}

// --- reading ------------------------------------------------------------------------------

namespace {

/// A cursor over one message; the first failure is kept with its offset.
class Reader {
 public:
  Reader(std::string_view text, const char* what) : text_(text), what_(what) {}

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  bool at_end() const { return pos_ == text_.size(); }
  bool peek(std::string_view s) const { return ok() && text_.substr(pos_, s.size()) == s; }

  /// Consumes `s` exactly.
  void expect(std::string_view s) {
    if (!ok()) return;
    if (text_.substr(pos_, s.size()) != s) {
      std::string quoted = "'";
      quoted.append(s);
      quoted += '\'';
      return fail(quoted);
    }
    pos_ += s.size();
  }
  /// Consumes `s` if it is next.
  bool accept(std::string_view s) {
    if (!peek(s)) return false;
    pos_ += s.size();
    return true;
  }

  int integer() {
    if (!ok()) return 0;
    const std::string tok = token();
    char* end = nullptr;
    const long v = tok.empty() ? 0 : std::strtol(tok.c_str(), &end, 10);
    if (tok.empty() || *end != '\0') {
      fail("an integer");
      return 0;
    }
    pos_ += tok.size();
    return static_cast<int>(v);
  }

  double number() {
    if (!ok()) return 0.0;
    const std::string tok = token();
    char* end = nullptr;
    const double v = tok.empty() ? 0.0 : std::strtod(tok.c_str(), &end);
    if (tok.empty() || *end != '\0') {
      fail("a number");
      return 0.0;
    }
    pos_ += tok.size();
    return v;
  }

  /// A word up to the next space or parenthesis.
  std::string word() {
    if (!ok()) return {};
    const std::string tok = token();
    if (tok.empty()) fail("a word");
    pos_ += tok.size();
    return tok;
  }

  /// "TEXT": the text between the quotes.
  std::string quoted() {
    expect("\"");
    if (!ok()) return {};
    const std::size_t close = text_.find('"', pos_);
    if (close == std::string_view::npos) {
      fail("a closing '\"'");
      return {};
    }
    std::string s(text_.substr(pos_, close - pos_));
    pos_ = close + 1;
    return s;
  }

  /// Everything up to (not including) the message's final ')'.
  std::string rest_before_final_paren() {
    if (!ok()) return {};
    if (text_.empty() || text_.back() != ')' || pos_ >= text_.size()) {
      fail("a message and the closing ')'");
      return {};
    }
    std::string s(text_.substr(pos_, text_.size() - 1 - pos_));
    pos_ = text_.size() - 1;
    return s;
  }

  void end() {
    expect(")");
    if (ok() && !at_end()) fail("the end of the message");
  }

  void fail(const std::string& expected) {
    if (!ok()) return;
    error_ = what_;
    error_ += ": at offset ";
    error_ += std::to_string(pos_);
    error_ += ": expected ";
    error_ += expected;
    error_ += ", found ";
    if (pos_ >= text_.size()) {
      error_ += "the end of the text";
    } else {
      error_ += '\'';
      error_.append(text_.substr(pos_, 12));
      error_ += text_.size() - pos_ > 12 ? "...'" : "'";
    }
  }

 private:
  std::string token() const {
    std::size_t e = pos_;
    while (e < text_.size() && text_[e] != ' ' && text_[e] != '(' && text_[e] != ')') ++e;
    return std::string(text_.substr(pos_, e - pos_));
  }

  std::string_view text_;
  const char* what_;
  std::size_t pos_ = 0;
  std::string error_;
};

bool finish(const Reader& r, std::string* error) {
  if (r.ok()) return true;
  if (error) *error = r.error();
  return false;
}

void read_view(Reader& r, bool& high, ViewWidth& width) {
  const std::string q = r.word();
  if (r.ok() && q != "high" && q != "low") r.fail("high or low");
  high = q == "high";
  r.expect(" ");
  const std::string w = r.word();
  if (w == "narrow") width = ViewWidth::Narrow;
  else if (w == "normal") width = ViewWidth::Normal;
  else if (w == "wide") width = ViewWidth::Wide;
  else if (r.ok()) r.fail("narrow, normal or wide");
}

/// " (NAME N)"
int read_group(Reader& r, const char* name) {
  r.expect(" (");
  r.expect(name);
  r.expect(" ");
  const int n = r.integer();
  r.expect(")");
  return n;
}

void read_arm(Reader& r, int& movable, int& expires, double& dist, double& dir, int& count) {
  r.expect(" (arm (movable ");
  movable = r.integer();
  r.expect(") (expires ");
  expires = r.integer();
  r.expect(") (target ");
  dist = r.number();
  r.expect(" ");
  dir = r.number();
  r.expect(") (count ");
  count = r.integer();
  r.expect("))");
}

Side read_side(Reader& r) {
  const std::string s = r.word();
  if (s == "l") return Side::Left;
  if (s == "r") return Side::Right;
  if (r.ok()) r.fail("l or r");
  return Side::Neutral;
}

}  // namespace

bool parse_sense_body(std::string_view text, SenseBody& s, std::string* error, int v) {
  Reader r(text, "sense_body");
  s = SenseBody{};
  r.expect("(sense_body ");
  s.time = r.integer();
  r.expect(" (view_mode ");
  read_view(r, s.view_high, s.view_width);
  r.expect(") (stamina ");
  s.stamina = r.number();
  r.expect(" ");
  s.effort = r.number();
  if (v >= 13) {
    r.expect(" ");
    s.capacity = r.number();
  }
  r.expect(") (speed ");
  s.speed = r.number();
  if (v >= 6) {
    r.expect(" ");
    s.speed_dir = r.integer();
  }
  r.expect(")");
  if (v >= 5) s.head_angle = read_group(r, "head_angle");
  s.count.kick = read_group(r, "kick");
  s.count.dash = read_group(r, "dash");
  s.count.turn = read_group(r, "turn");
  s.count.say = read_group(r, "say");
  if (v >= 5) s.count.turn_neck = read_group(r, "turn_neck");
  if (v >= 7) {
    s.count.catch_ = read_group(r, "catch");
    s.count.move = read_group(r, "move");
    s.count.change_view = read_group(r, "change_view");
  }
  if (v >= 18) s.count.change_focus = read_group(r, "change_focus");
  if (v >= 8) {
    read_arm(r, s.arm_movable, s.arm_expires, s.arm_target_dist, s.arm_target_dir, s.count.pointto);
    r.expect(" (focus (target ");
    if (!r.accept("none")) {
      s.focus_side = read_side(r);
      r.expect(" ");
      s.focus_unum = r.integer();
    }
    r.expect(") (count ");
    s.count.attentionto = r.integer();
    r.expect(")) (tackle (expires ");
    s.tackle_expires = r.integer();
    r.expect(") (count ");
    s.count.tackle = r.integer();
    r.expect("))");
  }
  if (v >= 12) {
    r.expect(" (collision");
    if (!r.accept(" none")) {
      s.collision_ball = r.accept(" (ball)");
      s.collision_player = r.accept(" (player)");
      s.collision_post = r.accept(" (post)");
      if (!s.collision_ball && !s.collision_player && !s.collision_post) r.fail("none, (ball), (player) or (post)");
    }
    r.expect(")");
  }
  if (v >= 14) {
    r.expect(" (foul (charged ");
    s.foul_charged = r.integer();
    r.expect(") (card ");
    const std::string card = r.word();
    if (card == "red") s.card = SenseBody::Card::Red;
    else if (card == "yellow") s.card = SenseBody::Card::Yellow;
    else if (card != "none" && r.ok()) r.fail("none, yellow or red");
    r.expect("))");
  }
  if (v >= 18) {
    r.expect(" (focus_point ");
    s.focus_dist = r.number();
    r.expect(" ");
    s.focus_dir = r.number();
    r.expect(")");
  }
  r.end();
  return finish(r, error);
}

bool parse_hear(std::string_view text, Hear& h, std::string* error) {
  Reader r(text, "hear");
  h = Hear{};
  r.expect("(hear ");
  h.time = r.integer();
  r.expect(" ");
  auto message_or_clang = [&r]() {
    r.expect(" ");
    return r.peek("\"") ? r.quoted() : r.rest_before_final_paren();
  };
  if (r.accept("referee ")) {
    h.source = Hear::Source::Referee;
    h.message = r.rest_before_final_paren();
  } else if (r.accept("self ")) {
    h.source = Hear::Source::Self;
    h.message = r.quoted();
  } else if (r.accept("coach")) {
    h.source = Hear::Source::Coach;
    h.message = message_or_clang();
  } else if (r.accept("online_coach_left")) {
    h.source = Hear::Source::OnlineCoachLeft;
    h.message = message_or_clang();
  } else if (r.accept("online_coach_right")) {
    h.source = Hear::Source::OnlineCoachRight;
    h.message = message_or_clang();
  } else if (r.accept("our ")) {
    h.source = Hear::Source::Teammate;
    h.partial = true;
    h.unum = r.integer();
  } else if (r.accept("opp")) {
    h.source = Hear::Source::Opponent;
    h.partial = true;
  } else {
    h.dir = r.integer();
    if (r.accept(" our ")) {
      h.source = Hear::Source::Teammate;
      h.unum = r.integer();
      r.expect(" ");
      h.message = r.quoted();
    } else if (r.accept(" opp ")) {
      h.source = Hear::Source::Opponent;
      h.message = r.quoted();
    } else {
      r.fail("' our UNUM \"MSG\"' or ' opp \"MSG\"'");
    }
  }
  r.end();
  return finish(r, error);
}

bool parse_fullstate(std::string_view text, FullState& f, std::string* error, int v) {
  Reader r(text, "fullstate");
  f = FullState{};
  r.expect("(fullstate ");
  f.time = r.integer();
  r.expect(" (pmode ");
  f.mode = r.word();
  r.expect(") (vmode ");
  read_view(r, f.view_high, f.view_width);
  r.expect(") (count ");
  Counters& c = f.count;
  for (int* n : {&c.kick, &c.dash, &c.turn, &c.catch_, &c.move, &c.turn_neck, &c.change_view}) {
    *n = r.integer();
    r.expect(" ");
  }
  c.say = r.integer();
  if (v >= 18) {
    r.expect(" ");
    c.change_focus = r.integer();
  }
  r.expect(")");
  read_arm(r, f.arm_movable, f.arm_expires, f.arm_target_dist, f.arm_target_dir, c.pointto);
  r.expect(" (score ");
  f.score_own = r.integer();
  r.expect(" ");
  f.score_opp = r.integer();
  r.expect(") ((b) ");
  for (double* x : {&f.ball_x, &f.ball_y, &f.ball_vx}) {
    *x = r.number();
    r.expect(" ");
  }
  f.ball_vy = r.number();
  r.expect(")");
  while (r.ok() && r.accept(" ((p ")) {
    FullStatePlayer p;
    p.side = read_side(r);
    r.expect(" ");
    p.unum = r.integer();
    if (r.accept(" g")) p.goalie = true;
    if (v >= 14 || !p.goalie) {
      r.expect(" ");
      p.type = r.integer();
    }
    r.expect(")");
    for (double* x : {&p.x, &p.y, &p.vx, &p.vy, &p.body, &p.neck}) {
      r.expect(" ");
      *x = r.number();
    }
    if (!r.peek(" (")) {
      p.pointing = true;
      r.expect(" ");
      p.arm_dist = r.number();
      r.expect(" ");
      p.arm_dir = r.number();
    }
    if (v >= 18) {
      r.expect(" (focus_point ");
      p.focus_dist = r.number();
      r.expect(" ");
      p.focus_dir = r.number();
      r.expect(")");
    }
    r.expect(" (stamina ");
    p.stamina = r.number();
    r.expect(" ");
    p.effort = r.number();
    r.expect(" ");
    p.recovery = r.number();
    if (v >= 13) {
      r.expect(" ");
      p.capacity = r.number();
    }
    r.expect(")");
    if (v >= 13) {
      for (char a : {'t', 'k', 'f'})
        if (p.action == 0 && r.accept(std::string(" ") + a)) p.action = a;
    }
    if (v >= 14) {
      for (char a : {'y', 'r'})
        if (p.card == 0 && r.accept(std::string(" ") + a)) p.card = a;
    }
    r.expect(")");
    f.players.push_back(p);
  }
  r.end();
  return finish(r, error);
}

}  // namespace sim
