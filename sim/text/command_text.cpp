// The rcss text form of player commands: a small hand-written scanner and
// recursive-descent parser (parse_commands), and the inverse (format_command).
//
// The accepted syntax follows rcssserver's player command lexer/grammar:
// * tokens are '(' , ')', whitespace (space, tab, newline) is skipped between them;
// * numbers are INT [+-]?[0-9]+, REAL [+-]?[0-9]*.[0-9]+, or either followed by
//   [eE][+-]?[0-9]+ (so "1e-5", "-0.5", ".5", "100" are numbers; "1.", "1e", "inf" are not);
// * an unsigned team name / keyword is [-_a-zA-Z0-9]+;
// * say text is [0-9A-Za-z().+-*/?<>_ ]+, quoted or not. rcss lexes the unquoted form
//   "(say TEXT)" as one longest-match token, so the message runs to the LAST ')' of the
//   longest run of allowed characters: "(say hi)(turn 30)" is one say "hi)(turn 30".
//   We keep that quirk: it is what a client sending unquoted text gets from the server.
// Parsing never allocates except for say text and attentionto team names (std::string,
// usually within the small-string buffer) and the caller's output vector.
#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <cstring>

#include "sim/command.hpp"

namespace sim {
namespace {

constexpr bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n'; }
constexpr bool is_digit(char c) { return c >= '0' && c <= '9'; }
/// A character that ends an atom (a keyword, number or name).
constexpr bool is_delimiter(char c) { return is_space(c) || c == '(' || c == ')' || c == '"'; }
/// [-_a-zA-Z0-9]: the characters of an rcss STR token.
constexpr bool is_name_char(char c) {
  return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '-' || c == '_';
}
/// [0-9A-Za-z().+-*/?<>_ ]: the characters rcss allows in a say message.
constexpr bool is_say_char(char c) {
  return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '(' || c == ')' ||
         c == '.' || c == '+' || c == '-' || c == '*' || c == '/' || c == '?' || c == '<' || c == '>' ||
         c == '_' || c == ' ';
}

/// Length of a run of digits starting at `i`.
std::size_t digits_at(std::string_view s, std::size_t i) {
  std::size_t n = 0;
  while (i + n < s.size() && is_digit(s[i + n])) ++n;
  return n;
}

/// True when `s` is an rcss INT, REAL or EXP token in full.
bool is_number_token(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t int_digits = digits_at(s, i);
  i += int_digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    const std::size_t frac = digits_at(s, i);
    if (frac == 0) return false;  // "1." is not a REAL
    i += frac;
  } else if (int_digits == 0) {
    return false;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t exp_digits = digits_at(s, i);
    if (exp_digits == 0) return false;
    i += exp_digits;
  }
  return i == s.size();
}

/// The cursor over one command string. Each parse_* member returns false and sets
/// `why` on the first error; `pos` then points at the offending character.
struct Scanner {
  std::string_view text;
  std::size_t pos = 0;
  const char* why = nullptr;

  bool fail(const char* reason) {
    if (why == nullptr) why = reason;
    return false;
  }
  void skip_space() {
    while (pos < text.size() && is_space(text[pos])) ++pos;
  }
  bool at_end() {
    skip_space();
    return pos >= text.size();
  }
  bool peek(char c) {
    skip_space();
    return pos < text.size() && text[pos] == c;
  }
  bool expect(char c, const char* reason) {
    if (!peek(c)) return fail(reason);
    ++pos;
    return true;
  }
  /// The next atom (maximal run of non-delimiters); empty when none.
  std::string_view atom() {
    skip_space();
    const std::size_t start = pos;
    while (pos < text.size() && !is_delimiter(text[pos])) ++pos;
    return text.substr(start, pos - start);
  }
  /// An atom, without consuming it.
  std::string_view peek_atom() {
    const std::size_t saved = pos;
    const std::string_view a = atom();
    pos = saved;
    return a;
  }
  bool number(double& out) {
    const std::size_t start = (skip_space(), pos);
    std::string_view a = atom();
    if (a.empty() || !is_number_token(a)) {
      pos = start;
      return fail("expected a number");
    }
    if (a.front() == '+') a.remove_prefix(1);  // from_chars takes no '+'
    const auto res = std::from_chars(a.data(), a.data() + a.size(), out);
    if (res.ec != std::errc() || res.ptr != a.data() + a.size()) {
      pos = start;
      return fail("number out of range");
    }
    return true;
  }
  bool integer(int& out) {
    const std::size_t start = (skip_space(), pos);
    std::string_view a = atom();
    std::size_t i = (!a.empty() && (a[0] == '+' || a[0] == '-')) ? 1 : 0;
    if (a.size() == i || digits_at(a, i) != a.size() - i) {
      pos = start;
      return fail("expected an integer");
    }
    if (a.front() == '+') a.remove_prefix(1);
    const auto res = std::from_chars(a.data(), a.data() + a.size(), out);
    if (res.ec != std::errc()) {
      pos = start;
      return fail("integer out of range");
    }
    return true;
  }
  bool close() { return expect(')', "expected ')'"); }

  bool parse_dash(Command& c);
  bool parse_say(Command& c);
  bool parse_command(Command& c);
};

bool Scanner::parse_dash(Command& c) {
  c.type = CommandType::Dash;
  if (!peek('(')) {
    // Classic forms: (dash P) and (dash P D); both legs get the same arguments.
    double power = 0.0;
    double dir = 0.0;
    if (!number(power)) return false;
    if (!peek(')') && !number(dir)) return false;
    c.left = {true, power, dir};
    c.right = c.left;
    c.bipedal = false;
    return close();
  }
  // v19 bipedal form: one or two (l P D) / (r P D) groups, in either order.
  c.bipedal = true;
  c.left = {};
  c.right = {};
  int groups = 0;
  while (peek('(')) {
    if (groups == 2) return fail("a dash has at most two legs");
    ++pos;
    const std::string_view side = atom();
    DashArg* leg = side == "l" ? &c.left : (side == "r" ? &c.right : nullptr);
    if (leg == nullptr) return fail("expected leg 'l' or 'r'");
    if (leg->given) return fail("the same dash leg given twice");
    leg->given = true;
    if (!number(leg->power) || !number(leg->dir) || !close()) return false;
    ++groups;
  }
  return close();
}

bool Scanner::parse_say(Command& c) {
  c.type = CommandType::Say;
  skip_space();
  if (pos < text.size() && text[pos] == '"') {
    const std::size_t begin = ++pos;
    while (pos < text.size() && is_say_char(text[pos])) ++pos;
    if (pos >= text.size() || text[pos] != '"') return fail("bad character or missing '\"' in say message");
    if (pos == begin) return fail("empty say message");
    c.message.assign(text.substr(begin, pos - begin));
    ++pos;
    return close();
  }
  return fail("expected a say message");
}

/// Parses one "(name args...)" at `pos` into `c`.
bool Scanner::parse_command(Command& c) {
  skip_space();
  const std::size_t open = pos;
  // rcss lexes "(say " followed by allowed characters and a ')' as one token (longest match).
  if (text.compare(pos, 5, "(say ") == 0) {
    std::size_t end = pos + 5;
    std::size_t last_close = std::string_view::npos;
    while (end < text.size() && is_say_char(text[end])) {
      if (text[end] == ')') last_close = end;
      ++end;
    }
    if (last_close != std::string_view::npos && last_close > pos + 5) {
      c = Command{};
      c.type = CommandType::Say;
      c.message.assign(text.substr(pos + 5, last_close - (pos + 5)));
      pos = last_close + 1;
      return true;
    }
  }
  if (!expect('(', "expected '('")) return false;
  const std::string_view name = atom();
  c = Command{};
  if (name == "dash") return parse_dash(c);
  if (name == "turn") {
    c.type = CommandType::Turn;
    return number(c.a) && close();
  }
  if (name == "turn_neck") {
    c.type = CommandType::TurnNeck;
    return number(c.a) && close();
  }
  if (name == "kick") {
    c.type = CommandType::Kick;
    return number(c.a) && number(c.b) && close();
  }
  if (name == "tackle") {
    c.type = CommandType::Tackle;
    if (!number(c.a)) return false;
    if (!peek(')')) {
      const std::string_view flag = atom();
      if (flag == "on" || flag == "true") {
        c.foul = true;
      } else if (flag == "off" || flag == "false") {
        c.foul = false;
      } else {
        return fail("expected on|off|true|false");
      }
    }
    return close();
  }
  if (name == "catch") {
    c.type = CommandType::Catch;
    return number(c.a) && close();
  }
  if (name == "move") {
    c.type = CommandType::Move;
    return number(c.a) && number(c.b) && close();
  }
  if (name == "change_view") {
    c.type = CommandType::ChangeView;
    const std::string_view width = atom();
    if (width == "narrow") {
      c.width = ViewWidth::Narrow;
    } else if (width == "normal") {
      c.width = ViewWidth::Normal;
    } else if (width == "wide") {
      c.width = ViewWidth::Wide;
    } else {
      return fail("expected narrow|normal|wide");
    }
    if (!peek(')')) {
      const std::string_view quality = atom();
      if (quality == "high") {
        c.high_quality = true;
      } else if (quality == "low") {
        c.high_quality = false;
      } else {
        return fail("expected high|low");
      }
    }
    return close();
  }
  if (name == "say") return parse_say(c);
  if (name == "pointto") {
    if (peek_atom() == "off") {
      atom();
      c.type = CommandType::PointToOff;
      return close();
    }
    c.type = CommandType::PointTo;
    return number(c.a) && number(c.b) && close();
  }
  if (name == "attentionto") {
    const std::string_view team = atom();
    if (team == "off") {
      c.type = CommandType::AttentionToOff;
      return close();
    }
    c.type = CommandType::AttentionTo;
    if (team.empty() || is_number_token(team)) return fail("expected a team");
    for (const char ch : team) {
      if (!is_name_char(ch)) return fail("bad character in team name");
    }
    c.message.assign(team);
    return integer(c.unum) && close();
  }
  if (name == "ear") {
    // (ear (on|off [our|opp|l|r|left|right|TEAMNAME] [partial|p|complete|c]))
    c.type = CommandType::Ear;
    if (!expect('(', "expected '(' after ear")) return false;
    const std::string_view onoff = atom();
    if (onoff != "on" && onoff != "off") return fail("expected on or off");
    c.ear_on = onoff == "on";
    c.message.clear();
    c.ear_complete = c.ear_partial = true;
    std::string_view next = atom();
    const auto is_kind = [](std::string_view w) { return w == "partial" || w == "p" || w == "complete" || w == "c"; };
    if (!next.empty() && !is_kind(next)) {
      for (const char ch : next) {
        if (!is_name_char(ch)) return fail("bad character in team name");
      }
      c.message.assign(next);
      next = atom();
    }
    if (!next.empty()) {
      if (!is_kind(next)) return fail("expected partial or complete");
      c.ear_partial = next == "partial" || next == "p";
      c.ear_complete = !c.ear_partial;
    }
    return close() && close();
  }
  if (name == "change_focus") {
    c.type = CommandType::ChangeFocus;
    return number(c.a) && number(c.b) && close();
  }
  if (name == "synch_see") {
    c.type = CommandType::SynchSee;
    return close();
  }
  if (name == "gaussian_see") {
    c.type = CommandType::GaussianSee;
    return close();
  }
  pos = open + 1;
  return fail(name.empty() ? "expected a command name" : "unknown command");
}

/// Shortest text that reads back as the same double ("100", "-0.5", "1e-05").
void append_number(std::string& out, double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), res.ptr);
}

const char* width_name(ViewWidth w) {
  switch (w) {
    case ViewWidth::Narrow: return "narrow";
    case ViewWidth::Normal: return "normal";
    case ViewWidth::Wide: return "wide";
  }
  return "normal";
}

void append_leg(std::string& out, char side, const DashArg& leg) {
  out += " (";
  out += side;
  out += ' ';
  append_number(out, leg.power);
  out += ' ';
  append_number(out, leg.dir);
  out += ')';
}

}  // namespace

bool parse_commands(std::string_view text, Commands& out, std::string* error) {
  Scanner s{text};
  Command c;
  bool any = false;
  while (!s.at_end()) {
    const std::size_t start = s.pos;
    if (!s.parse_command(c)) {
      if (error != nullptr) {
        char where[64];
        std::snprintf(where, sizeof where, " at offset %zu", s.pos);
        *error = "illegal_command_form: ";
        *error += s.why != nullptr ? s.why : "malformed command";
        *error += where;
        *error += " in \"";
        *error += text.substr(start, std::min<std::size_t>(text.size() - start, 80));
        *error += '"';
      }
      return false;
    }
    out.push_back(std::move(c));
    any = true;
  }
  if (!any) {
    if (error != nullptr) *error = "illegal_command_form: empty command";
    return false;
  }
  return true;
}

std::string format_command(const Command& c) {
  std::string out;
  out.reserve(32);
  switch (c.type) {
    case CommandType::Dash:
      if (c.bipedal) {
        out += "(dash";
        if (c.left.given) append_leg(out, 'l', c.left);
        if (c.right.given) append_leg(out, 'r', c.right);
        out += ')';
      } else {
        out += "(dash ";
        append_number(out, c.left.power);
        out += ' ';
        append_number(out, c.left.dir);
        out += ')';
      }
      break;
    case CommandType::Turn:
      out += "(turn ";
      append_number(out, c.a);
      out += ')';
      break;
    case CommandType::TurnNeck:
      out += "(turn_neck ";
      append_number(out, c.a);
      out += ')';
      break;
    case CommandType::Kick:
      out += "(kick ";
      append_number(out, c.a);
      out += ' ';
      append_number(out, c.b);
      out += ')';
      break;
    case CommandType::Tackle:
      out += "(tackle ";
      append_number(out, c.a);
      if (c.foul) out += " on";
      out += ')';
      break;
    case CommandType::Catch:
      out += "(catch ";
      append_number(out, c.a);
      out += ')';
      break;
    case CommandType::Move:
      out += "(move ";
      append_number(out, c.a);
      out += ' ';
      append_number(out, c.b);
      out += ')';
      break;
    case CommandType::ChangeView:
      out += "(change_view ";
      out += width_name(c.width);
      if (c.high_quality.has_value()) out += *c.high_quality ? " high" : " low";
      out += ')';
      break;
    case CommandType::Say:
      // Quoted, so that a message ending in ')' or followed by more commands reads back whole.
      out += "(say \"";
      out += c.message;
      out += "\")";
      break;
    case CommandType::PointTo:
      out += "(pointto ";
      append_number(out, c.a);
      out += ' ';
      append_number(out, c.b);
      out += ')';
      break;
    case CommandType::PointToOff: out += "(pointto off)"; break;
    case CommandType::AttentionTo:
      out += "(attentionto ";
      out += c.message;
      out += ' ';
      out += std::to_string(c.unum);
      out += ')';
      break;
    case CommandType::AttentionToOff: out += "(attentionto off)"; break;
    case CommandType::Ear:
      out += c.ear_on ? "(ear (on" : "(ear (off";
      if (!c.message.empty()) {
        out += ' ';
        out += c.message;
      }
      if (c.ear_complete != c.ear_partial) out += c.ear_partial ? " partial" : " complete";
      out += "))";
      break;
    case CommandType::ChangeFocus:
      out += "(change_focus ";
      append_number(out, c.a);
      out += ' ';
      append_number(out, c.b);
      out += ')';
      break;
    case CommandType::SynchSee: out += "(synch_see)"; break;
    case CommandType::GaussianSee: out += "(gaussian_see)"; break;
  }
  return out;
}

}  // namespace sim
