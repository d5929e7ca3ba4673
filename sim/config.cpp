#include "sim/config.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "sim/param_ranges.hpp"
#include "sim/param_table.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;

std::string build_message(const std::string& file, int line, const std::string& key,
                          const std::string& detail) {
  std::string msg;
  if (!file.empty()) {
    msg.append(file);
    if (line > 0) msg.append(":").append(std::to_string(line));
    msg.append(": ");
  }
  if (!key.empty()) msg.append(key).append(": ");
  msg.append(detail);
  return msg;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }
bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

bool starts_comment(std::string_view s) { return s.starts_with('#') || s.starts_with("//"); }

std::string quoted_for_message(std::string_view text) {
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "'" + std::string.
  // A value of a megabyte is shown by its start only.
  constexpr std::size_t kShown = 60;
  std::string out;
  out.reserve(std::min(text.size(), kShown) + 32);
  out.append(1, '\'').append(text.substr(0, kShown)).append(1, '\'');
  if (text.size() > kShown) out.append("... (").append(std::to_string(text.size())).append(" characters)");
  return out;
}

// --- values -----------------------------------------------------------------

// Every parse returns the error detail, or nullopt when the field was set.
using ParseResult = std::optional<std::string>;

ParseResult parse_double(std::string_view text, double& out) {
  std::string_view t = text;
  if (t.starts_with('+')) t.remove_prefix(1);  // from_chars rejects a leading '+'
  double v = 0.0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || res.ec == std::errc::invalid_argument || res.ptr != t.data() + t.size()) {
    return "value " + quoted_for_message(text) + " is not a number";
  }
  if (res.ec == std::errc::result_out_of_range || !std::isfinite(v)) {
    return "value " + quoted_for_message(text) + " is not a finite number";
  }
  out = v;
  return std::nullopt;
}

ParseResult parse_int(std::string_view text, int& out) {
  std::string_view t = text;
  if (t.starts_with('+')) t.remove_prefix(1);
  int v = 0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
  if (res.ec == std::errc::result_out_of_range) {
    return "value " + quoted_for_message(text) + " is out of range for an integer";
  }
  if (t.empty() || res.ec != std::errc() || res.ptr != t.data() + t.size()) {
    return "value " + quoted_for_message(text) + " is not an integer";
  }
  out = v;
  return std::nullopt;
}

ParseResult parse_bool(std::string_view text, bool& out) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; });
  if (lower == "true" || lower == "on" || lower == "1") {
    out = true;
    return std::nullopt;
  }
  if (lower == "false" || lower == "off" || lower == "0") {
    out = false;
    return std::nullopt;
  }
  return "value " + quoted_for_message(text) + " is not a boolean (true/false, on/off, 1/0)";
}

// Sets the field from its text. A quoted value is only a string: rcss does not
// read '0.9' as a number either.
ParseResult assign_value(Params& params, const ParamInfo& info, std::string_view text, bool quoted) {
  if (quoted && info.kind != ParamKind::String) {
    return "value " + quoted_for_message(text) + " is a quoted string, but the parameter takes " +
           std::string(kind_description(info.kind));
  }
  if (text.empty() && info.kind != ParamKind::String) return std::string("missing value");
  return std::visit(
      [&](auto* field) -> ParseResult {
        using T = std::remove_cvref_t<decltype(*field)>;
        if constexpr (std::is_same_v<T, int>) return parse_int(text, *field);
        else if constexpr (std::is_same_v<T, double>) return parse_double(text, *field);
        else if constexpr (std::is_same_v<T, bool>) return parse_bool(text, *field);
        else {
          *field = std::string(text);
          return std::nullopt;
        }
      },
      info.ref(params));
}

// --- keys ---------------------------------------------------------------------

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diag = up;
    }
  }
  return row[b.size()];
}

// " (did you mean server::ball_decay?)" for a near miss, else "".
std::string suggestion(std::string_view name) {
  const ParamInfo* best = nullptr;
  std::size_t best_distance = 3;  // suggest only within two edits
  for (const ParamInfo& info : param_table()) {
    const std::size_t d = edit_distance(name, info.name);
    if (d < best_distance) {
      best = &info;
      best_distance = d;
    }
  }
  return best ? " (did you mean " + best->key() + "?)" : std::string();
}

struct KeyLookup {
  const ParamInfo* info = nullptr;  ///< nullptr with an empty error: the key is ignored
  std::string key;                  ///< the key as it is reported
  std::string error;                ///< non-empty when the key is not valid
};

// No parameter name is near this long: a longer key is neither searched for a near miss
// (the edit distance costs its length times every name's) nor echoed whole.
constexpr std::size_t kLongestKey = 100;

KeyLookup lookup_key(std::string_view written, std::optional<ParamSection> implied_section) {
  KeyLookup out;
  if (written.size() > kLongestKey) {
    out.key = std::string(written.substr(0, 60)) + "...";
    out.error = "unknown parameter (a name of " + std::to_string(written.size()) + " characters; none is longer than " +
                std::to_string(kLongestKey) + ")";
    return out;
  }
  std::string_view section;
  std::string_view name;
  const auto sep = written.find("::");
  if (sep == std::string_view::npos) {
    if (!implied_section) {
      out.key = std::string(written);
      out.error = "a parameter name needs its prefix, server:: or player::" + suggestion(written);
      return out;
    }
    section = section_name(*implied_section);
    name = written;
  } else {
    section = written.substr(0, sep);
    name = written.substr(sep + 2);
  }
  out.key = std::string(section) + "::" + std::string(name);
  if (section != "server" && section != "player") {
    out.error = "unknown section '" + std::string(section) + "' (expected server:: or player::)";
    return out;
  }
  if (name == "version") return out;  // rcss conf files carry their version; nothing to set
  out.info = find_param(out.key);
  if (!out.info) out.error = "unknown parameter" + suggestion(name);
  return out;
}

std::optional<ParamSection> section_implied_by(const std::string& path) {
  const std::string file = fs::path(path).filename().string();
  if (file == "server.conf") return ParamSection::Server;
  if (file == "player.conf") return ParamSection::Player;
  return std::nullopt;
}

// --- one line of a conf file -----------------------------------------------

struct Assignment {
  std::string key;  ///< as written (may lack the prefix)
  std::string value;
  bool quoted = false;
};

// Parses one line. Returns nullopt for blank and comment lines; throws ConfigError
// for a malformed one.
std::optional<Assignment> parse_line(std::string_view line, const std::string& file, int line_no) {
  std::string_view s = trim(line);
  if (s.empty() || starts_comment(s)) return std::nullopt;

  Assignment a;
  auto fail = [&](const std::string& detail) -> void { throw ConfigError(file, line_no, a.key, detail); };

  std::size_t i = 0;
  auto read_name = [&] {
    const std::size_t start = i;
    while (i < s.size() && is_name_char(s[i])) ++i;
    return s.substr(start, i - start);
  };
  const std::string_view first = read_name();
  if (first.empty()) {
    fail("expected 'server::name = value', found " + quoted_for_message(s));
  }
  a.key = std::string(first);
  if (s.substr(i).starts_with("::")) {
    i += 2;
    const std::string_view second = read_name();
    a.key += "::" + std::string(second);
    if (second.empty()) fail("a parameter name is missing after '::'");
    if (s.substr(i).starts_with("::")) fail("malformed parameter name");
  }
  while (i < s.size() && is_space(s[i])) ++i;
  if (i >= s.size() || (s[i] != '=' && s[i] != ':')) {
    fail("expected '=' after the parameter name, found " +
         (i >= s.size() ? std::string("the end of the line") : quoted_for_message(s.substr(i))));
  }
  ++i;
  while (i < s.size() && is_space(s[i])) ++i;

  std::string_view rest = s.substr(i);
  if (!rest.empty() && (rest.front() == '\'' || rest.front() == '"')) {
    const char q = rest.front();
    const auto close = rest.find(q, 1);
    if (close == std::string_view::npos) fail("unterminated string " + std::string(rest));
    a.value = std::string(rest.substr(1, close - 1));
    a.quoted = true;
    rest.remove_prefix(close + 1);
  } else if (!rest.empty() && !starts_comment(rest)) {
    std::size_t end = 0;
    while (end < rest.size() && !is_space(rest[end])) ++end;
    a.value = std::string(rest.substr(0, end));
    rest.remove_prefix(end);
  }
  rest = trim(rest);
  if (!rest.empty() && !starts_comment(rest)) {
    fail("unexpected text " + quoted_for_message(rest) + " after the value");
  }
  if (!a.quoted && a.value.empty()) fail("missing value");
  return a;
}

// Sets one parameter from a key and value text; throws ConfigError naming the origin.
void set_param(Params& params, std::string_view written_key, std::string_view value, bool quoted,
               std::optional<ParamSection> implied_section, const std::string& file, int line,
               ParamOrigins* origins) {
  const KeyLookup k = lookup_key(written_key, implied_section);
  if (!k.error.empty()) throw ConfigError(file, line, k.key, k.error);
  if (!k.info) return;  // version
  if (auto err = assign_value(params, *k.info, value, quoted)) throw ConfigError(file, line, k.key, *err);
  if (k.info->kind != ParamKind::String) {
    const std::string why = range_violation(*k.info, param_as_double(params, *k.info));
    if (!why.empty()) {
      throw ConfigError(file, line, k.key, "value " + quoted_for_message(value) + " is out of range: " + why);
    }
  }
  if (origins) origins->record(k.key, file, line);
}

[[noreturn]] void fail_for(const ParamOrigins* origins, const std::string& key, const std::string& detail) {
  const ParamOrigin* o = origins ? origins->find(key) : nullptr;
  if (o) throw ConfigError(o->file, o->line, key, detail);
  throw ConfigError("", 0, key, detail);
}

std::string fmt_halves(const ServerParams& sp) {
  return "half_time " + std::to_string(sp.half_time) + " s, extra_half_time " + std::to_string(sp.extra_half_time) +
         " s, nr_normal_halfs " + std::to_string(sp.nr_normal_halfs) + ", nr_extra_halfs " +
         std::to_string(sp.nr_extra_halfs) + ", simulator_step " + std::to_string(sp.simulator_step) +
         " ms, slow_down_factor " + std::to_string(sp.slow_down_factor);
}

// The halves in cycles, from values each in range: a half must last a cycle at least, and
// the whole match (normal and extra halves) at most kMaxMatchCycles. The blame goes to the
// key of these that was set last (half_time when none was set).
void validate_match_length(const Params& params, const ParamOrigins* origins) {
  const ServerParams& sp = params.server;
  const double per_second = 1000.0 / (sp.simulator_step / static_cast<double>(sp.slow_down_factor));
  const double half = std::floor(sp.half_time * per_second + 0.5);
  const double extra = std::floor(sp.extra_half_time * per_second + 0.5);
  const double total = half * sp.nr_normal_halfs + extra * sp.nr_extra_halfs;
  const char* keys[] = {"server::half_time",    "server::simulator_step",  "server::slow_down_factor",
                        "server::nr_normal_halfs", "server::extra_half_time", "server::nr_extra_halfs"};
  std::string blamed = keys[0];
  int latest = -1;
  for (const char* k : keys) {
    const ParamOrigin* o = origins ? origins->find(k) : nullptr;
    if (o && o->order > latest) {
      latest = o->order;
      blamed = k;
    }
  }
  const ParamInfo* info = find_param(blamed);
  const std::string value = info ? "value " + format_param_value(params, *info) + ": " : std::string();
  const std::string given = fmt_halves(sp);
  if (half < 1.0)
    fail_for(origins, blamed, value + given + " give halves of 0 cycles (a match without end); a half needs 1 cycle or more");
  if (!(total <= kMaxMatchCycles))
    fail_for(origins, blamed,
             value + given + " give a match of " + std::to_string(static_cast<long long>(total)) +
                 " cycles; at most " + std::to_string(static_cast<long long>(kMaxMatchCycles)) + " are played");
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string key, std::string detail)
    : std::runtime_error(build_message(file, line, key, detail)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      detail_(std::move(detail)) {}

void ParamOrigins::record(const std::string& key, std::string file, int line) {
  by_key_[key] = ParamOrigin{std::move(file), line, next_order_++};
}

const ParamOrigin* ParamOrigins::find(std::string_view key) const {
  const auto it = by_key_.find(key);
  return it == by_key_.end() ? nullptr : &it->second;
}

void load_conf_file(Params& params, const std::string& path, ParamOrigins* origins) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ConfigError(path, 0, "", "file does not exist");
  if (fs::is_directory(path, ec)) throw ConfigError(path, 0, "", "is a directory, not a conf file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, "", "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path, 0, "", "read error");
  parse_conf_text(params, text.str(), path, origins);
}

void parse_conf_text(Params& params, std::string_view text, const std::string& path, ParamOrigins* origins) {
  const std::optional<ParamSection> implied = section_implied_by(path);
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {  // lines as std::getline splits them: a last line needs no newline
    ++line_no;
    const std::size_t nl = text.find('\n', pos);
    const std::size_t end = nl == std::string_view::npos ? text.size() : nl;
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    const std::optional<Assignment> a = parse_line(line, path, line_no);
    if (a) set_param(params, a->key, a->value, a->quoted, implied, path, line_no, origins);
  }
}

void apply_override(Params& params, std::string_view arg, ParamOrigins* origins) {
  const std::string source(kCommandLineSource);
  std::string_view s = arg;
  if (s.starts_with("--")) s.remove_prefix(2);
  const auto eq = s.find('=');
  if (eq == std::string_view::npos) {
    throw ConfigError(source, 0, std::string(trim(s)),
                      "expected server::name=value or player::name=value, got " + quoted_for_message(arg));
  }
  const std::string_view key = trim(s.substr(0, eq));
  std::string_view value = s.substr(eq + 1);
  const bool quoted = value.size() >= 2 && (value.front() == '\'' || value.front() == '"') &&
                      value.back() == value.front();
  if (quoted) value = value.substr(1, value.size() - 2);
  if (key.empty() || !std::all_of(key.begin(), key.end(), [](char c) { return is_name_char(c) || c == ':'; })) {
    throw ConfigError(source, 0, std::string(key),
                      "expected server::name=value or player::name=value, got " + quoted_for_message(arg));
  }
  set_param(params, key, value, quoted, std::nullopt, source, 0, origins);
}

Params load_params(const std::string& config_dir, const std::vector<std::string>& overrides,
                   ParamOrigins* origins_out) {
  Params params;
  ParamOrigins origins;
  if (!config_dir.empty()) {
    std::error_code ec;
    if (!fs::is_directory(config_dir, ec)) {
      throw ConfigError(config_dir, 0, "",
                        fs::exists(config_dir, ec) ? "is not a directory" : "config directory does not exist");
    }
    for (const char* name : {"server.conf", "player.conf"}) {
      const std::string path = (fs::path(config_dir) / name).string();
      // A missing file means defaults; anything else that exists must be readable.
      if (fs::exists(fs::symlink_status(path, ec)) || fs::exists(path, ec)) load_conf_file(params, path, &origins);
    }
  }
  for (const std::string& arg : overrides) apply_override(params, arg, &origins);
  validate(params, &origins);
  if (origins_out) *origins_out = std::move(origins);
  return params;
}

void validate(const Params& params, const ParamOrigins* origins) {
  for (const ParamRangeRule& rule : param_range_rules()) {
    const ParamInfo* info = find_param(rule.section, rule.name);
    if (!info) continue;  // params_test guards against a misspelt rule
    const double v = param_as_double(params, *info);
    const std::string why = range_violation(*info, v);
    if (!why.empty()) {
      fail_for(origins, info->key(), "value " + format_param_value(params, *info) + " is out of range: " + why);
    }
  }
  for (const ParamOrderRule& rule : param_order_rules()) {
    const ParamInfo* low = find_param(rule.section, rule.low);
    const ParamInfo* high = find_param(rule.section, rule.high);
    if (!low || !high) continue;
    if (param_as_double(params, *low) <= param_as_double(params, *high)) continue;
    // Blame the value that was set last: the other one is a default or was set earlier.
    const ParamOrigin* lo = origins ? origins->find(low->key()) : nullptr;
    const ParamOrigin* hi = origins ? origins->find(high->key()) : nullptr;
    const bool blame_high = hi && (!lo || hi->order > lo->order);
    if (blame_high) {
      fail_for(origins, high->key(),
               "value " + format_param_value(params, *high) + " is less than " + low->key() + " (" +
                   format_param_value(params, *low) + ")");
    }
    fail_for(origins, low->key(),
             "value " + format_param_value(params, *low) + " is greater than " + high->key() + " (" +
                 format_param_value(params, *high) + ")");
  }
  validate_match_length(params, origins);
}

}  // namespace sim
