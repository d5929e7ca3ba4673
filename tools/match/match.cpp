#include "tools/match/match.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "agents/registry.hpp"
#include "sim/config.hpp"
#include "agents/match_players.hpp"
#include "sim/match.hpp"
#include "sim/log/rcg_writer.hpp"
#include "sim/state_file.hpp"

namespace pitch {
namespace {

namespace fs = std::filesystem;

// Where the game log goes: nowhere, a fixed path, or rcssserver's dated name.
struct LogPlan {
  bool enabled = false;
  std::string open_path;   // path given to the writer (it writes incomplete-NAME beside it)
  bool dated = false;      // the final name is only known at the end (it carries the score)
  std::string dir;
  std::string date_format;
  bool gz = false;
};

LogPlan plan_log(const MatchConfig& config, const sim::ServerParams& sp) {
  LogPlan plan;
  if (!config.write_log) return plan;
  plan.enabled = true;
  if (!config.log_path.empty()) {
    plan.open_path = config.log_path;
    return plan;
  }
  if (!sp.game_logging) return LogPlan{};
  plan.gz = sp.game_log_compression > 0;
  const std::string ext = plan.gz ? ".rcg.gz" : ".rcg";
  plan.dir = sp.game_log_dir.empty() ? "." : sp.game_log_dir;
  if (sp.game_log_fixed) {
    plan.open_path = (fs::path(plan.dir) / (sp.game_log_fixed_name + ext)).string();
    return plan;
  }
  plan.dated = true;
  plan.date_format = sp.game_log_dated ? sp.log_date_format : "";
  plan.open_path = (fs::path(plan.dir) / ("match" + ext)).string();
  return plan;
}

std::tm local_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  return tm;
}

// The result stamp inside the log, (result YYYYMMDDhhmm ...). rcssserver writes the real
// date there; we write a fixed one (1970-01-01 00:00) so that the same match gives the
// same bytes. The real date goes into the file name only.
std::tm fixed_stamp_date() {
  std::tm tm{};
  tm.tm_year = 70;
  tm.tm_mon = 0;
  tm.tm_mday = 1;
  return tm;
}

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::string resolve_config_dir(const std::string& config_dir) {
  if (!config_dir.empty()) return config_dir;
  std::vector<fs::path> candidates = {fs::path("configs")};
  const fs::path exe_dir = executable_dir();
  if (!exe_dir.empty()) {
    // build/tools/pitch and build/tests/test_* sit two levels below the repository root.
    for (fs::path dir = exe_dir; !dir.empty(); dir = dir.parent_path()) {
      candidates.push_back(dir / "configs");
      if (dir == dir.parent_path() || candidates.size() > 6) break;
    }
  }
  std::string looked;
  for (const fs::path& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c / "server.conf", ec)) return c.string();
    looked += (looked.empty() ? "" : ", ") + c.string();
  }
  throw MatchInputError("cannot find a configs/ directory with server.conf (looked in " + looked +
                        "); pass --config-dir DIR");
}

sim::Params match_params(const MatchConfig& config) {
  try {
    const std::string dir = config.read_config_files ? resolve_config_dir(config.config_dir) : std::string();
    return sim::load_params(dir, config.overrides);
  } catch (const sim::ConfigError& e) {
    throw MatchInputError(e.what());
  }
}

std::optional<std::array<int, 11>> parse_team_types(const std::string& text, const std::string& what) {
  if (text == "auto") return std::nullopt;
  std::vector<int> ids;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    int value = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size())
      throw MatchInputError(what + " '" + text + "': '" + item +
                            "' is not a type id (expected auto, one id, or 11 comma-separated ids)");
    ids.push_back(value);
    start = comma + 1;
  }
  if (ids.size() != 1 && ids.size() != 11)
    throw MatchInputError(what + " '" + text + "': " + std::to_string(ids.size()) +
                          " ids given (expected auto, one id, or 11 comma-separated ids)");
  std::array<int, 11> out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = ids.size() == 1 ? ids[0] : ids[i];
  return out;
}

namespace {

// The runner's part of each cycle: the agents decide (agents::MatchPlayers); after the step
// the game log, the drop-ball count, the state snapshot and the caller's observer.
class Runner final : public agents::MatchPlayers {
 public:
  Runner(agents::MatchPlayers players, const sim::Params& params, std::optional<sim::RcgWriter>& log,
         const MatchConfig& config, std::uint64_t seed, const StepObserver& observer,
         const DecideObserver& decided, MatchResult& result)
      : agents::MatchPlayers(std::move(players)), params_(params), log_(log), config_(config), seed_(seed),
        observer_(observer), decided_(decided), result_(result) {}

  void decide(const sim::Match& match, int slot, sim::Commands& out) override {
    agents::MatchPlayers::decide(match, slot, out);
    if (decided_) decided_(match, slot, agent(slot), out);
  }

  void after_step(sim::Match& match) override {
    const sim::World& world = match.world();
    // The announcements of this cycle, which every enabled player hears with its next percepts.
    for (const sim::RefereeMessage& m : match.sim().announcements()) {
      if (m.text == "drop_ball") ++result_.drop_balls;
      if (log_ && params_.server.record_messages)
        log_->write_message(m.time, sim::kRcgMessageBoard, "(referee " + m.text + ")");
    }
    if (log_) log_->write_cycle(world, params_);
    if (!config_.save_state.empty() && !saved_ && world.time >= config_.save_at) {
      try {
        sim::write_match_state(config_.save_state, match, seed_);
      } catch (const sim::StateFileError& e) {
        throw MatchInputError(e.what());
      }
      saved_ = true;
    }
    if (observer_) observer_(match.sim());
  }

 private:
  const sim::Params& params_;
  std::optional<sim::RcgWriter>& log_;
  const MatchConfig& config_;
  std::uint64_t seed_;
  const StepObserver& observer_;
  const DecideObserver& decided_;
  MatchResult& result_;
  bool saved_ = false;
};

// A new match as rcss auto mode starts one: 2×11 players connected (unum 1 the goalie),
// the teams named, their types fixed where the configuration says so.
sim::Match new_match(const MatchConfig& config, const sim::Params& params,
                     const std::array<const agents::Team*, 2>& teams) {
  sim::Simulator sim(params, config.seed);
  const sim::Side sides[2] = {sim::Side::Left, sim::Side::Right};
  for (int t = 0; t < 2; ++t) {
    sim.set_team_name(sides[t], teams[static_cast<std::size_t>(t)]->name());
    for (int unum = 1; unum <= sim::kTeamSize; ++unum) sim.connect(sides[t], unum, unum == 1);
    const std::string& types_text = t == 0 ? config.left_types : config.right_types;
    const auto types = parse_team_types(types_text, t == 0 ? "--left-types" : "--right-types");
    if (types) {
      try {
        sim.fix_team_types(sides[t], *types);
      } catch (const std::invalid_argument& e) {
        throw MatchInputError(std::string(t == 0 ? "--left-types" : "--right-types") + " '" + types_text +
                              "': " + e.what());
      }
    }
  }
  return sim::Match(std::move(sim), config.seed);
}

}  // namespace

MatchResult run_match(const MatchConfig& config, const StepObserver& observer, const DecideObserver& decided) {
  const auto started = std::chrono::steady_clock::now();

  // --- set-up: every bad input is found here, before the first step -----------------
  std::unique_ptr<agents::Team> teams[2];
  try {
    teams[0] = agents::make_team(config.left_team);
    teams[1] = agents::make_team(config.right_team);
  } catch (const agents::UnknownTeam& e) {
    throw MatchInputError(e.what());
  }
  std::optional<sim::Match> match;
  std::uint64_t seed = config.seed;
  if (!config.from_state.empty()) {
    try {
      sim::SavedMatch saved = sim::read_match_state(config.from_state);
      seed = saved.seed;
      match.emplace(std::move(saved.match));
    } catch (const sim::StateFileError& e) {
      throw MatchInputError(e.what());
    }
  } else {
    match.emplace(new_match(config, match_params(config), {teams[0].get(), teams[1].get()}));
  }
  const sim::Params& params = match->sim().params();
  const sim::ServerParams& sp = params.server;

  const LogPlan plan = plan_log(config, sp);
  std::optional<sim::RcgWriter> log;
  if (plan.enabled) {
    try {
      log.emplace(plan.open_path, sp.game_log_version == 5 ? 5 : 6);
      log->write_header(params, match->sim().types());
    } catch (const sim::RcgWriteError& e) {
      throw MatchInputError(std::string("cannot write the game log: ") + e.what());
    }
  }

  // --- the match ----------------------------------------------------------------------
  MatchResult result;
  result.seed = seed;
  Runner runner(agents::MatchPlayers(*teams[0], *teams[1], seed), params, log, config, seed, observer, decided,
                result);
  const sim::World& world = match->world();
  // A referee that never reaches time_over is a bug; stop instead of spinning forever.
  // The referee's waits count too: a kick-off wait before each half, the penalty phases per kick.
  const long waits = static_cast<long>(sp.nr_normal_halfs + sp.nr_extra_halfs + 1) * sp.kick_off_wait +
                     2L * (sp.pen_nr_kicks + sp.pen_max_extra_kicks + 1) *
                         (static_cast<long>(sp.pen_before_setup_wait) + sp.pen_setup_wait + sp.pen_ready_wait +
                          sp.pen_taken_wait);
  const long max_steps = 10L * (static_cast<long>(sp.half_time_cycles()) * sp.nr_normal_halfs +
                                static_cast<long>(sp.extra_half_time_cycles()) * sp.nr_extra_halfs + waits) +
                         100000L;
  const long first_step = match->steps();
  while (world.mode != sim::PlayMode::TimeOver) {
    match->play_cycle(runner);
    result.steps = match->steps() - first_step;
    if (result.steps > max_steps)
      throw std::runtime_error(fmt::format("match did not reach time_over after {} steps (time {}, mode {})",
                                           result.steps, world.time, sim::playmode_name(world.mode)));
  }
  if (!config.save_state.empty() && world.time < config.save_at)
    throw MatchInputError(fmt::format("--save-at {}: the match ended at cycle {}; no state was saved",
                                      config.save_at, world.time));

  if (log) {
    sim::RcgCloseInfo info;
    info.date = fixed_stamp_date();
    if (plan.dated) {
      const auto teams_now = sim::rcg_team_results(sim::RcgTeamState::of(world));
      std::string name = sim::rcg_file_name(local_now(), teams_now[0], teams_now[1], plan.date_format);
      if (plan.gz) name += ".gz";
      info.final_path = (fs::path(plan.dir) / name).string();
    }
    result.log_path = log->close(info);
  }

  result.teams = world.team_names;
  result.score = world.score;
  result.pen_score = world.pen_score;
  result.pen_miss = world.pen_miss;
  result.penalties = world.pen_taken || world.pen_score[0] + world.pen_miss[0] + world.pen_score[1] +
                                                world.pen_miss[1] > 0;
  result.cycles = world.time;
  for (int side = 0; side < 2; ++side) {
    std::vector<const agents::DecisionTimes*> times;
    for (int unum = 0; unum < sim::kTeamSize; ++unum) times.push_back(runner.agent(side * sim::kTeamSize + unum).decision_times());
    result.decisions[static_cast<std::size_t>(side)] = agents::summarize(times);
    result.decision_histograms[static_cast<std::size_t>(side)] = agents::histogram(times);
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

std::string format_result_line(const MatchResult& r) {
  std::string line = fmt::format("{} {} - {} {}", r.teams[0], r.score[0], r.score[1], r.teams[1]);
  if (r.penalties) line += fmt::format(" (penalties {} - {})", r.pen_score[0], r.pen_score[1]);
  line += fmt::format("  seed {}  cycles {}  wall {:.2f} s  log {}", r.seed, r.cycles, r.wall_seconds,
                      r.log_path.empty() ? "none" : r.log_path);
  for (int side = 0; side < 2; ++side) {
    const agents::DecisionSummary& d = r.decisions[static_cast<std::size_t>(side)];
    if (d.count > 0)
      line += fmt::format("\ndecisions {}: {}  mean {:.3f} ms  p99 {:.3f} ms  max {:.3f} ms", side == 0 ? "left" : "right",
                          d.count, d.mean_ms, d.p99_ms, d.max_ms);
  }
  return line;
}

}  // namespace pitch
