// The see text of rcssserver's player serializers (src/serializerplayerstdv*.cpp): one
// " (NAME numbers [t|k])" per object, numbers through operator<< of a default ostream.
#include "sim/text/see_text.hpp"

#include <charconv>
#include <vector>

#include "sim/landmarks.hpp"
#include "sim/simulator.hpp"

namespace sim {
namespace {

/// A double as `std::ostream << v` prints it with default settings: %g with 6 digits, "-0".
void append_double(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  out.append(buf, r.ptr);
}

void append_int(std::string& out, int v) {
  char buf[16];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_name(std::string& out, const SeenObject& e, const SeeTextStyle& style) {
  const bool short_names = style.version >= 6;
  out += '(';
  switch (e.kind) {
    case SeenKind::Flag:
    case SeenKind::Goal:
      if (e.close) {
        out += e.kind == SeenKind::Goal ? (short_names ? "G" : "Goal") : (short_names ? "F" : "Flag");
      } else if (e.id >= 0 && e.id < kNumLandmarks) {
        const Landmark& lm = landmarks()[static_cast<std::size_t>(e.id)];
        out += short_names ? lm.short_name : lm.long_name;
      } else {
        out += "?";
      }
      break;
    case SeenKind::Ball: out += e.close ? (short_names ? "B" : "Ball") : (short_names ? "b" : "ball"); break;
    case SeenKind::Line:
      if (e.id >= 0 && e.id < kNumFieldLines) {
        const FieldLine& line = field_lines()[static_cast<std::size_t>(e.id)];
        out += short_names ? line.short_name : line.long_name;
      } else {
        out += "?";
      }
      break;
    case SeenKind::Player:
      if (e.close) {
        out += short_names ? "P" : "Player";
        break;
      }
      out += short_names ? "p" : "player";
      if (e.team_known) {
        out += " \"";
        out += style.team_names[static_cast<std::size_t>(side_index(e.team))];
        out += '"';
        if (e.unum > 0) {
          out += ' ';
          append_int(out, e.unum);
          if (e.goalie) out += " goalie";
        }
      }
      break;
  }
  out += ')';
}

void append_object(std::string& out, const SeenObject& e, const SeeTextStyle& style) {
  out += '(';
  append_name(out, e, style);
  if (e.has_dist) {
    out += ' ';
    append_double(out, e.dist);
  }
  out += ' ';
  append_int(out, e.dir);
  if (e.has_change) {
    out += ' ';
    append_double(out, e.dist_change);
    out += ' ';
    append_double(out, e.dir_change);
  }
  if (e.has_body_head && style.version >= 4) {
    out += ' ';
    append_int(out, e.body_dir);
    if (style.version >= 5) {
      out += ' ';
      append_int(out, e.head_dir);
    }
  }
  if (e.pointing) {
    out += ' ';
    append_int(out, e.point_dir);
  }
  if (e.action != 0) {
    out += ' ';
    out += e.action;
  }
  out += ')';
}

// --- parsing -----------------------------------------------------------------------

/// A cursor over the text that reports errors with the byte offset.
class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  /// The offset of the next token (after any spaces).
  std::size_t next() {
    skip_space();
    return pos_;
  }
  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' ||
                                   text_[pos_] == '\r' || text_[pos_] == '\0'))
      ++pos_;
  }
  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  char peek() {
    skip_space();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'" + found());
    ++pos_;
  }
  /// A bare word: everything up to a space or parenthesis.
  std::string_view word() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != ' ' && text_[pos_] != '(' && text_[pos_] != ')' &&
           text_[pos_] != '"' && text_[pos_] != '\t' && text_[pos_] != '\n' && text_[pos_] != '\r')
      ++pos_;
    if (pos_ == start) fail("expected a word" + found());
    return text_.substr(start, pos_ - start);
  }
  /// A "quoted" string (no escapes: team names are plain).
  std::string_view quoted() {
    expect('"');
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '"') ++pos_;
    if (pos_ >= text_.size()) fail_at(start - 1, "unterminated string");
    const std::string_view s = text_.substr(start, pos_ - start);
    ++pos_;
    return s;
  }
  [[noreturn]] void fail(const std::string& detail) const { fail_at(pos_, detail); }
  [[noreturn]] static void fail_at(std::size_t at, const std::string& detail) { throw SeeParseError(at, detail); }
  std::string found() const {
    if (pos_ >= text_.size()) return ", found the end of the text";
    return std::string(", found '") + text_[pos_] + "'";
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

int to_int(std::string_view s, std::size_t at) {
  int v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size())
    Reader::fail_at(at, "expected an integer, found '" + std::string(s) + "'");
  return v;
}

double to_double(std::string_view s, std::size_t at) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size())
    Reader::fail_at(at, "expected a number, found '" + std::string(s) + "'");
  return v;
}

/// Joins the words of a name up to ')' with single spaces, e.g. "f t r 10".
std::string name_words(Reader& r, std::string_view first) {
  std::string name(first);
  while (r.peek() != ')') {
    if (r.at_end()) r.fail("unterminated object name");
    name += ' ';
    name += r.word();
  }
  return name;
}

void parse_name(Reader& r, SeenObject& e, const SeeTextStyle& style) {
  r.expect('(');
  const std::size_t at = r.next();
  const std::string_view head = r.word();
  if (head == "f" || head == "flag" || head == "g" || head == "goal") {
    const std::string name = name_words(r, head);
    e.id = landmark_index(name);
    if (e.id < 0) Reader::fail_at(at, "unknown landmark '" + name + "'");
    e.kind = landmarks()[static_cast<std::size_t>(e.id)].goal ? SeenKind::Goal : SeenKind::Flag;
  } else if (head == "l" || head == "line") {
    const std::string name = name_words(r, head);
    e.kind = SeenKind::Line;
    e.id = field_line_index(name);
    if (e.id < 0) Reader::fail_at(at, "unknown line '" + name + "'");
  } else if (head == "F" || head == "Flag" || head == "G" || head == "Goal") {
    e.kind = head == "G" || head == "Goal" ? SeenKind::Goal : SeenKind::Flag;
    e.close = true;
  } else if (head == "b" || head == "ball" || head == "B" || head == "Ball") {
    e.kind = SeenKind::Ball;
    e.close = head == "B" || head == "Ball";
  } else if (head == "P" || head == "Player") {
    e.kind = SeenKind::Player;
    e.close = true;
  } else if (head == "p" || head == "player") {
    e.kind = SeenKind::Player;
    if (r.peek() == '"') {
      const std::size_t team_at = r.next();
      const std::string_view team = r.quoted();
      if (team == style.team_names[0]) {
        e.team = Side::Left;
      } else if (team == style.team_names[1]) {
        e.team = Side::Right;
      } else {
        Reader::fail_at(team_at, "unknown team name \"" + std::string(team) + "\"");
      }
      e.team_known = true;
      if (r.peek() != ')') {
        const std::size_t unum_at = r.next();
        e.unum = to_int(r.word(), unum_at);
        if (e.unum < 1 || e.unum > kTeamSize) Reader::fail_at(unum_at, "player number out of range");
        if (r.peek() != ')') {
          const std::size_t g_at = r.next();
          if (r.word() != "goalie") Reader::fail_at(g_at, "expected 'goalie' or ')'");
          e.goalie = true;
        }
      }
    }
  } else {
    Reader::fail_at(at, "unknown object '" + std::string(head) + "'");
  }
  r.expect(')');
}

SeenObject parse_object(Reader& r, const SeeTextStyle& style) {
  SeenObject e;
  const std::size_t start = r.next();
  r.expect('(');
  parse_name(r, e, style);
  // The numbers, then an optional t|k.
  std::vector<std::pair<std::string_view, std::size_t>> fields;
  while (r.peek() != ')') {
    if (r.at_end()) r.fail("unterminated object");
    if (r.peek() == '(') r.fail("unexpected '('");
    const std::size_t at = r.next();
    const std::string_view w = r.word();
    if (w == "t" || w == "k") {
      if (e.kind != SeenKind::Player || e.close) Reader::fail_at(at, "an action flag on a non-player");
      e.action = w[0];
      if (r.peek() != ')') r.fail("expected ')' after the action flag");
      break;
    }
    fields.emplace_back(w, at);
  }
  r.expect(')');
  const std::size_t n = fields.size();
  auto dbl = [&](std::size_t i) { return to_double(fields[i].first, fields[i].second); };
  auto integer = [&](std::size_t i) { return to_int(fields[i].first, fields[i].second); };
  if (n == 0) Reader::fail_at(start, "an object without a direction");
  if (n == 1) {  // low quality
    e.has_dist = false;
    e.dir = integer(0);
    return e;
  }
  e.dist = dbl(0);
  e.dir = integer(1);
  const bool player = e.kind == SeenKind::Player && !e.close;
  if (n == 2) return e;
  if (player && n == 3) {
    e.pointing = true;
    e.point_dir = integer(2);
    return e;
  }
  if (n < 4 || e.close || e.kind == SeenKind::Line) Reader::fail_at(start, "wrong number of values");
  e.has_change = true;
  e.dist_change = dbl(2);
  e.dir_change = dbl(3);
  if (!player) {
    if (n != 4) Reader::fail_at(start, "wrong number of values");
    return e;
  }
  const std::size_t body_head = style.version >= 5 ? 2 : style.version == 4 ? 1 : 0;
  if (n != 4 + body_head && n != 5 + body_head) Reader::fail_at(start, "wrong number of values");
  if (body_head > 0) {
    e.has_body_head = true;
    e.body_dir = integer(4);
    if (body_head == 2) e.head_dir = integer(5);
  }
  if (n == 5 + body_head) {
    e.pointing = true;
    e.point_dir = integer(4 + body_head);
  }
  return e;
}

}  // namespace

SeeTextStyle see_text_style(const Simulator& sim, int slot) {
  const Player& self = sim.world().at(slot);
  SeeTextStyle style;
  style.version = self.version;
  const std::string* fixed[2] = {&sim.sp().fixed_teamname_l, &sim.sp().fixed_teamname_r};
  for (int i = 0; i < 2; ++i) {
    const Side side = i == 0 ? Side::Left : Side::Right;
    const std::string& real = sim.world().team_names[static_cast<std::size_t>(i)];
    style.team_names[static_cast<std::size_t>(i)] = side != self.side && !fixed[i]->empty() ? *fixed[i] : real;
  }
  return style;
}

void append_see(std::string& out, const See& see, const SeeTextStyle& style) {
  out += "(see ";
  append_int(out, see.time);
  for (const SeenObject& e : see.objects) {
    out += ' ';
    append_object(out, e, style);
  }
  out += ')';
}

std::string format_see(const See& see, const SeeTextStyle& style) {
  std::string out;
  out.reserve(32 + 24 * see.objects.size());
  append_see(out, see, style);
  return out;
}

std::string format_see_object(const SeenObject& object, const SeeTextStyle& style) {
  std::string out;
  append_object(out, object, style);
  return out;
}

SeeParseError::SeeParseError(std::size_t position, const std::string& detail)
    : std::runtime_error("see text: at " + std::to_string(position) + ": " + detail), position_(position) {}

See parse_see(std::string_view text, const SeeTextStyle& style) {
  Reader r(text);
  See see;
  r.expect('(');
  const std::size_t kw_at = r.next();
  if (r.word() != "see") Reader::fail_at(kw_at, "expected 'see'");
  const std::size_t time_at = r.next();
  see.time = to_int(r.word(), time_at);
  while (r.peek() != ')') {
    if (r.at_end()) r.fail("unterminated see message");
    see.objects.push_back(parse_object(r, style));
  }
  r.expect(')');
  if (!r.at_end()) r.fail("text after the see message");
  return see;
}

}  // namespace sim
