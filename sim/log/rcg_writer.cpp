#include "sim/log/rcg_writer.hpp"

#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "sim/field.hpp"
#include "sim/output_file.hpp"
#include "sim/params_list.hpp"

namespace sim {
namespace {

// rcss src/utility.h: Rad2Deg(a) = a * RAD2DEG with RAD2DEG = 180/M_PI computed once.
// (sim::rad2deg computes a*180/pi, which can differ in the last bit.)
constexpr double kRad2Deg = 180.0 / kPi;
inline double rcss_rad2deg(double a) { return a * kRad2Deg; }

// rcss Quantize without the EPS guard (every step used here is far above EPS).
inline double q(double v, double step) { return std::rint(v / step) * step; }

constexpr double kPrec = 0.0001;   // positions, velocities, arm target, focus
constexpr double kDPrec = 0.001;   // angles

inline void put(std::string& out, char c) { out.push_back(c); }
inline void put(std::string& out, std::string_view s) { out.append(s.data(), s.size()); }
inline void num(std::string& out, double v) {
  put(out, ' ');
  rcg_append_double(out, v);
}
inline void inum(std::string& out, long long v) {
  put(out, ' ');
  rcg_append_int(out, v);
}

// Header values as rcss's parameter printer writes them.
void append_value(std::string& out, double v) { rcg_append_double(out, v); }
void append_value(std::string& out, int v) { rcg_append_int(out, v); }
void append_value(std::string& out, bool v) { put(out, v ? '1' : '0'); }
void append_value(std::string& out, const std::string& v) {
  put(out, '"');
  put(out, v);
  put(out, '"');
}

template <class T>
void append_param(std::string& out, std::string_view name, const T& v) {
  put(out, '(');
  put(out, name);
  put(out, ' ');
  append_value(out, v);
  put(out, ')');
}

// Hex with std::showbase semantics: "0" for zero, "0x1f" otherwise.
void append_state(std::string& out, std::uint32_t state) {
  if (state == 0) {
    put(out, '0');
    return;
  }
  char buf[16];
  const auto res = std::to_chars(buf, buf + sizeof buf, state, 16);
  put(out, "0x");
  out.append(buf, res.ptr);
}

// View angle in degrees (spec §4.9): classic V/2, V, 2V; synch-see 2V/3, 4V/3, 2V.
double view_angle_deg(const Player& p, double visible_angle) {
  switch (p.view_width) {
    case ViewWidth::Narrow: return p.synch_see ? visible_angle * 2.0 / 3.0 : visible_angle * 0.5;
    case ViewWidth::Normal: return p.synch_see ? visible_angle * 4.0 / 3.0 : visible_angle;
    case ViewWidth::Wide: return visible_angle * 2.0;
  }
  return visible_angle;
}

void append_counts(std::string& out, const Counters& c, int version) {
  put(out, " (c");
  inum(out, c.kick);
  inum(out, c.dash);
  inum(out, c.turn);
  inum(out, c.catch_);
  inum(out, c.move);
  inum(out, c.turn_neck);
  inum(out, c.change_view);
  inum(out, c.say);
  inum(out, c.tackle);
  inum(out, c.pointto);
  inum(out, c.attentionto);
  if (version >= 6) inum(out, c.change_focus);
  put(out, ')');
}

void append_player_head(std::string& out, const Player& p, int type, std::uint32_t state) {
  put(out, " ((");
  put(out, side_char(p.side));
  inum(out, p.unum);
  put(out, ')');
  inum(out, type);
  put(out, ' ');
  append_state(out, state);
}

// A slot that never connected: rcss writes the Player object as constructed, parked in a row
// 3 m outside the top touch line (spec §11.1).
void append_disconnected(std::string& out, const Player& p, const Params& params, int version) {
  append_player_head(out, p, 0, 0);
  const double x = (p.side == Side::Right ? 3.0 : -3.0) * p.unum;
  num(out, q(x, kPrec));
  num(out, q(-field::kPitchHalfWidth - 3.0, kPrec));
  put(out, " 0 0 0 0 (v h");
  num(out, q(params.server.visible_angle, kDPrec));
  put(out, ')');
  if (version >= 6) put(out, " (fp 0 0)");
  put(out, " (s");
  num(out, params.server.stamina_max);
  put(out, " 1 1");
  num(out, params.server.stamina_capacity);
  put(out, ')');
  append_counts(out, Counters{}, version);
  put(out, ')');
}

void check_version(int version) {
  if (version != 5 && version != 6)
    throw std::invalid_argument("rcg version must be 5 or 6, got " + std::to_string(version));
}

std::string temp_path_for(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / ("incomplete-" + p.filename().string())).string();
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

RcgWriteError::RcgWriteError(const std::string& path, const std::string& what)
    : std::runtime_error(path + ": " + what), path_(path) {}

// --- number text ---------------------------------------------------------------------------

void rcg_append_double(std::string& out, double v) {
  // std::to_chars(general, precision) is specified as printf("%.*g"), which is exactly what
  // libstdc++'s num_put uses for a double with default flags; it avoids the locale and stream
  // machinery, which matters for ~7000 show lines of ~300 numbers each.
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  out.append(buf, res.ptr);
}

void rcg_append_int(std::string& out, long long v) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

// --- match result and file name ---------------------------------------------------------

RcgTeamState RcgTeamState::of(const World& world) {
  RcgTeamState t;
  t.names = world.team_names;
  t.score = world.score;
  t.pen_score = world.pen_score;
  t.pen_miss = world.pen_miss;
  t.pen_taken = world.pen_taken;
  return t;
}

std::array<RcgTeamResult, 2> rcg_team_results(const RcgTeamState& team,
                                               const std::array<std::string, 2>& coach_names,
                                               std::optional<Side> penalty_winner) {
  std::array<RcgTeamResult, 2> r;
  for (int i = 0; i < 2; ++i) {
    r[i].name = team.names[i];
    r[i].coach = coach_names[i];
    r[i].score = team.score[i];
    r[i].pen_taken = team.taken(i);
    r[i].pen_score = team.pen_score[i];
  }
  if (penalty_winner) {
    r[0].pen_won = *penalty_winner == Side::Left;
    r[1].pen_won = *penalty_winner == Side::Right;
  } else {
    r[0].pen_won = team.pen_score[0] > team.pen_score[1];
    r[1].pen_won = team.pen_score[1] > team.pen_score[0];
  }
  return r;
}

std::string rcg_name_score(const RcgTeamResult& left, const RcgTeamResult& right) {
  // rcss adds the shoot-out only for a level score where both teams took kicks.
  const bool add_pen = left.score == right.score && left.pen_taken > 0 && right.pen_taken > 0;
  std::string s;
  auto team = [&](const RcgTeamResult& t) {
    if (t.name.empty()) {
      s += "null";
      return;
    }
    s += t.name;
    s += '_';
    if (!t.coach.empty()) {
      s += t.coach;
      s += '_';
    }
    rcg_append_int(s, t.score);
    if (add_pen) {
      s += '_';
      rcg_append_int(s, t.pen_score);
      if (t.pen_won) s += 'w';
    }
  };
  team(left);
  s += "-vs-";
  team(right);
  return s;
}

namespace {
std::string format_date(const std::tm& date, std::string_view format) {
  const std::string fmt(format);
  char buf[256];
  const std::size_t n = std::strftime(buf, sizeof buf, fmt.c_str(), &date);
  return std::string(buf, n);
}
}  // namespace

std::string rcg_result_message(const std::tm& date, const RcgTeamResult& left, const RcgTeamResult& right) {
  return "(result " + format_date(date, "%Y%m%d%H%M") + ' ' + rcg_name_score(left, right) + ')';
}

std::string rcg_file_name(const std::tm& date, const RcgTeamResult& left, const RcgTeamResult& right,
                          std::string_view date_format) {
  return format_date(date, date_format) + rcg_name_score(left, right) + ".rcg";
}

std::string rcg_file_name(const std::tm& date, const std::string& left_name, int left_score,
                          const std::string& right_name, int right_score) {
  RcgTeamResult l, r;
  l.name = left_name;
  l.score = left_score;
  r.name = right_name;
  r.score = right_score;
  return rcg_file_name(date, l, r);
}

// --- line text ------------------------------------------------------------------------------

void rcg_append_server_params(std::string& out, const ServerParams& sp) {
  // params_list.hpp is alphabetical, as rcss's parameter map prints them.
  put(out, "(server_param ");
#define PITCH_RCG_PARAM(type, name, value) append_param(out, #name, sp.name);
  PITCH_SERVER_PARAMS(PITCH_RCG_PARAM)
#undef PITCH_RCG_PARAM
  put(out, ')');
}

void rcg_append_player_params(std::string& out, const PlayerParams& pp) {
  put(out, "(player_param ");
#define PITCH_RCG_PARAM(type, name, value) append_param(out, #name, pp.name);
  PITCH_PLAYER_PARAMS(PITCH_RCG_PARAM)
#undef PITCH_RCG_PARAM
  put(out, ')');
}

void rcg_append_player_type(std::string& out, const PlayerType& t) {
  put(out, "(player_type ");
  append_param(out, "id", t.id);
  append_param(out, "player_speed_max", t.player_speed_max);
  append_param(out, "stamina_inc_max", t.stamina_inc_max);
  append_param(out, "player_decay", t.player_decay);
  append_param(out, "inertia_moment", t.inertia_moment);
  append_param(out, "dash_power_rate", t.dash_power_rate);
  append_param(out, "player_size", t.player_size);
  append_param(out, "kickable_margin", t.kickable_margin);
  append_param(out, "kick_rand", t.kick_rand);
  append_param(out, "extra_stamina", t.extra_stamina);
  append_param(out, "effort_max", t.effort_max);
  append_param(out, "effort_min", t.effort_min);
  append_param(out, "kick_power_rate", t.kick_power_rate);
  append_param(out, "foul_detect_probability", t.foul_detect_probability);
  append_param(out, "catchable_area_l_stretch", t.catchable_area_l_stretch);
  append_param(out, "unum_far_length", t.unum_far_length);
  append_param(out, "unum_too_far_length", t.unum_too_far_length);
  append_param(out, "team_far_length", t.team_far_length);
  append_param(out, "team_too_far_length", t.team_too_far_length);
  append_param(out, "player_max_observation_length", t.player_max_observation_length);
  append_param(out, "ball_vel_far_length", t.ball_vel_far_length);
  append_param(out, "ball_vel_too_far_length", t.ball_vel_too_far_length);
  append_param(out, "ball_max_observation_length", t.ball_max_observation_length);
  append_param(out, "flag_chg_far_length", t.flag_chg_far_length);
  append_param(out, "flag_chg_too_far_length", t.flag_chg_too_far_length);
  append_param(out, "flag_max_observation_length", t.flag_max_observation_length);
  append_param(out, "dist_noise_rate", t.dist_noise_rate);
  append_param(out, "focus_dist_noise_rate", t.focus_dist_noise_rate);
  append_param(out, "land_dist_noise_rate", t.land_dist_noise_rate);
  append_param(out, "land_focus_dist_noise_rate", t.land_focus_dist_noise_rate);
  put(out, ')');
}

void rcg_append_playmode(std::string& out, int time, PlayMode mode) {
  put(out, "(playmode ");
  rcg_append_int(out, time);
  put(out, ' ');
  put(out, playmode_name(mode));
  put(out, ')');
}

void rcg_append_team(std::string& out, int time, const RcgTeamState& team) {
  put(out, "(team ");
  rcg_append_int(out, time);
  for (int i = 0; i < 2; ++i) {
    put(out, ' ');
    put(out, team.names[i].empty() ? std::string_view("null") : std::string_view(team.names[i]));
  }
  inum(out, team.score[0]);
  inum(out, team.score[1]);
  if (team.shows_penalties()) {
    inum(out, team.pen_score[0]);
    inum(out, team.pen_miss[0]);
    inum(out, team.pen_score[1]);
    inum(out, team.pen_miss[1]);
  }
  put(out, ')');
}

void rcg_append_player(std::string& out, const Player& p, const Params& params, int version) {
  if (!p.enabled && !p.red_card) {
    append_disconnected(out, p, params, version);
    return;
  }
  append_player_head(out, p, p.type, p.state);
  num(out, q(p.pos.x, kPrec));
  num(out, q(p.pos.y, kPrec));
  num(out, q(p.vel.x, kPrec));
  num(out, q(p.vel.y, kPrec));
  num(out, q(rcss_rad2deg(p.body), kDPrec));
  num(out, q(rcss_rad2deg(p.neck), kDPrec));
  if (p.arm_timer < params.server.point_to_duration) {  // Arm::isPointing
    num(out, q(p.arm_target.x, kPrec));
    num(out, q(p.arm_target.y, kPrec));
  }
  put(out, p.view_high ? " (v h" : " (v l");
  num(out, q(view_angle_deg(p, params.server.visible_angle), kDPrec));
  put(out, ')');
  if (version >= 6) {
    put(out, " (fp");
    num(out, q(p.focus_dist, kPrec));
    num(out, q(rcss_rad2deg(p.focus_dir), kPrec));
    put(out, ')');
  }
  put(out, " (s");
  num(out, p.stamina);
  num(out, p.effort);
  num(out, p.recovery);
  num(out, p.capacity);
  put(out, ')');
  if (p.enabled && p.attention_side != Side::Neutral && p.attention_unum > 0) {
    put(out, " (f ");
    put(out, side_char(p.attention_side));
    inum(out, p.attention_unum);
    put(out, ')');
  }
  append_counts(out, p.count, version);
  put(out, ')');
}

void rcg_append_show(std::string& out, const World& world, const Params& params, int version) {
  put(out, "(show ");
  rcg_append_int(out, world.time);
  put(out, " ((b)");
  num(out, q(world.ball.pos.x, kPrec));
  num(out, q(world.ball.pos.y, kPrec));
  num(out, q(world.ball.vel.x, kPrec));
  num(out, q(world.ball.vel.y, kPrec));
  put(out, ')');
  for (const Player& p : world.players) rcg_append_player(out, p, params, version);
  put(out, ')');
}

void rcg_append_msg(std::string& out, int time, int board, std::string_view text) {
  put(out, "(msg ");
  rcg_append_int(out, time);
  inum(out, board);
  put(out, " \"");
  const std::size_t start = out.size();
  put(out, text);
  for (std::size_t i = start; i < out.size(); ++i)
    if (out[i] == '\n') out[i] = ' ';
  put(out, "\")");
}

// --- the writer -----------------------------------------------------------------------------

RcgWriter::RcgWriter(std::string path, int version, int gz_level)
    : path_(std::move(path)), temp_path_(temp_path_for(path_)), version_(version) {
  check_version(version);
  if (gz_level < 1 || gz_level > 9)
    throw std::invalid_argument("gzip level must be 1..9, got " + std::to_string(gz_level));
  if (const std::string why = replace_refusal(path_); !why.empty()) throw RcgWriteError(path_, why);
  if (ends_with(path_, ".gz")) {
    const std::string mode = "wb" + std::to_string(gz_level);
    gzFile gz = gzopen(temp_path_.c_str(), mode.c_str());
    if (!gz) throw RcgWriteError(temp_path_, "cannot open for writing: " + errno_text());
    gz_ = gz;
  } else {
    file_ = std::fopen(temp_path_.c_str(), "wb");
    if (!file_) throw RcgWriteError(temp_path_, "cannot open for writing: " + errno_text());
  }
  buf_.reserve(1 << 16);
}

RcgWriter::~RcgWriter() { close_file(); }

void RcgWriter::close_file() {
  if (file_) std::fclose(file_);
  if (gz_) gzclose(static_cast<gzFile>(gz_));
  file_ = nullptr;
  gz_ = nullptr;
}

void RcgWriter::require_open(const char* what) const {
  if (!is_open()) throw RcgWriteError(temp_path_, std::string(what) + " after close");
}

void RcgWriter::fail_removing(const std::string& what) {
  close_file();
  std::remove(temp_path_.c_str());  // a partial log (a full disk) is not left behind
  throw RcgWriteError(temp_path_, what + " (the partial file was removed)");
}

void RcgWriter::emit() {
  if (buf_.empty()) return;
  if (file_) {
    if (std::fwrite(buf_.data(), 1, buf_.size(), file_) != buf_.size()) fail_removing("write failed: " + errno_text());
  } else {
    const int n = gzwrite(static_cast<gzFile>(gz_), buf_.data(), static_cast<unsigned>(buf_.size()));
    if (n <= 0 || static_cast<std::size_t>(n) != buf_.size()) {
      int err = 0;
      const char* msg = gzerror(static_cast<gzFile>(gz_), &err);
      fail_removing(std::string("write failed: ") + (msg ? msg : "zlib error"));
    }
  }
  buf_.clear();
}

void RcgWriter::write_header(const Params& params, const std::vector<PlayerType>& types) {
  require_open("write_header");
  if (header_written_) throw RcgWriteError(temp_path_, "header written twice");
  buf_ += version_ == 5 ? "ULG5\n" : "ULG6\n";
  rcg_append_server_params(buf_, params.server);
  buf_ += '\n';
  rcg_append_player_params(buf_, params.player);
  buf_ += '\n';
  for (const PlayerType& t : types) {
    rcg_append_player_type(buf_, t);
    buf_ += '\n';
  }
  header_written_ = true;
  emit();
}

void RcgWriter::write_cycle(const World& world, const Params& params) {
  require_open("write_cycle");
  if (!header_written_) throw RcgWriteError(temp_path_, "write_cycle before write_header");
  last_time_ = world.time;
  current_team_ = RcgTeamState::of(world);
  // Logger::writeGameLog: nothing in before_kick_off, and time_over only at its first step.
  if (world.mode == PlayMode::BeforeKickOff) return;
  if (world.mode == PlayMode::TimeOver) {
    if (wrote_time_over_) return;
    wrote_time_over_ = true;
  }
  if (!mode_written_ || world.mode != last_mode_) {
    rcg_append_playmode(buf_, world.time, world.mode);
    buf_ += '\n';
    last_mode_ = world.mode;
    mode_written_ = true;
  }
  if (!(current_team_ == last_team_)) {
    rcg_append_team(buf_, world.time, current_team_);
    buf_ += '\n';
    last_team_ = current_team_;
  }
  rcg_append_show(buf_, world, params, version_);
  buf_ += '\n';
  ++shows_;
  emit();
}

void RcgWriter::write_message(int time, int board, std::string_view text) {
  require_open("write_message");
  if (!header_written_) throw RcgWriteError(temp_path_, "write_message before write_header");
  rcg_append_msg(buf_, time, board, text);
  buf_ += '\n';
  emit();
}

std::string RcgWriter::close(const RcgCloseInfo& info) {
  require_open("close");
  if (!header_written_) throw RcgWriteError(temp_path_, "close before write_header");
  const auto teams = rcg_team_results(current_team_, info.coach_names, info.penalty_winner);
  rcg_append_msg(buf_, last_time_, kRcgMessageBoard, rcg_result_message(info.date, teams[0], teams[1]));
  buf_ += '\n';
  rcg_append_team(buf_, last_time_, current_team_);
  buf_ += '\n';
  emit();

  // Flush, fsync and close, reporting every failure (a full disk shows up here, not in
  // fwrite); on any of them the partial file is removed.
  if (file_) {
    std::FILE* f = file_;
    file_ = nullptr;
    const bool flush_ok = std::fflush(f) == 0;
    const std::string flush_err = flush_ok ? "" : errno_text();
    const bool sync_ok = flush_ok && ::fsync(::fileno(f)) == 0;
    const std::string sync_err = flush_ok && !sync_ok ? errno_text() : "";
    const bool close_ok = std::fclose(f) == 0;
    if (!flush_ok) fail_removing("flush failed: " + flush_err);
    if (!sync_ok) fail_removing("fsync failed: " + sync_err);
    if (!close_ok) fail_removing("close failed: " + errno_text());
  } else {
    gzFile gz = static_cast<gzFile>(gz_);
    gz_ = nullptr;
    const int rc = gzclose(gz);
    if (rc != Z_OK) fail_removing("close failed: zlib error " + std::to_string(rc));
    if (const std::string err = fsync_path(temp_path_); !err.empty()) fail_removing(err);
  }

  const std::string target = info.final_path.empty() ? path_ : info.final_path;
  // The log is whole now: when it cannot take its name it is kept under the temporary one.
  if (const std::string why = replace_refusal(target); !why.empty())
    throw RcgWriteError(temp_path_, target + ": " + why + " (the log is kept under this name)");
  std::error_code ec;
  std::filesystem::rename(temp_path_, target, ec);
  if (ec) throw RcgWriteError(temp_path_, "cannot rename to " + target + ": " + ec.message() + " (the log is kept under this name)");
  return target;
}

}  // namespace sim
