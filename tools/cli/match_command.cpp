// `pitch match`: plays one match and prints one result line.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tools/cli/commands.hpp"
#include "tools/cli/seed_option.hpp"
#include "tools/match/match.hpp"
#include "tools/render_jobs/match_frames.hpp"
#include "tools/render_jobs/plan_overlay.hpp"
#include "agents/team.hpp"
#include "sim/match.hpp"
#include "tools/match/overrides.hpp"

namespace pitch {
namespace {

// `--frames DIR --every N --snapshot T1,T2 --frame-size WxH` as frame-writer options.
struct FrameArgs {
  std::string dir;
  std::optional<int> every;  ///< absent: not given
  std::string snapshots;
  std::string size = "1280x832";
  std::string overlay;         ///< "plan" or empty
  std::string overlay_player;  ///< left:N / right:N, empty: the ball holder

  bool wanted() const {
    return !dir.empty() || every.has_value() || !snapshots.empty() || !overlay.empty() || !overlay_player.empty();
  }
  // Throws RenderInputError.
  LiveFrameOptions options() const {
    if (dir.empty() && (!overlay.empty() || !overlay_player.empty()))
      throw RenderInputError("--overlay needs --frames DIR (the frames it is drawn on)");
    if (dir.empty()) throw RenderInputError("--every and --snapshot need --frames DIR (where the frames go)");
    if (!overlay.empty() && overlay != "plan")
      throw RenderInputError("--overlay '" + overlay + "': the overlays are: plan");
    if (!overlay_player.empty() && overlay.empty()) throw RenderInputError("--overlay-player needs --overlay plan");
    if (every && *every < 1)
      throw RenderInputError("--every " + std::to_string(*every) + ": expected a number of cycles >= 1");
    LiveFrameOptions o;
    o.dir = dir;
    if (!snapshots.empty()) o.snapshots = parse_cycle_list(snapshots, "--snapshot");
    // --frames alone: a frame every cycle.
    o.every = every ? *every : (o.snapshots.empty() ? 1 : 0);
    o.size = parse_size(size, "--frame-size");
    return o;
  }
};

}  // namespace

void add_match_command(CLI::App& app) {
  auto config = std::make_shared<MatchConfig>();
  auto frames = std::make_shared<FrameArgs>();
  CLI::App* cmd = app.add_subcommand(
      "match", "Play one match in process and write its rcg game log.\n"
               "Parameters are overridden as rcssserver allows: server::half_time=30 or --server::half_time=30.");
  cmd->add_option("--left", config->left_team, "left team")->capture_default_str();
  cmd->add_option("--right", config->right_team, "right team")->capture_default_str();
  cmd->add_option("--seed", config->seed, "match seed (physics noise, player types, referee draws)")
      ->check(seed_text())
      ->capture_default_str();
  cmd->add_option("--log", config->log_path,
                  "write the game log to this file (default: rcssserver's dated name in server::game_log_dir)");
  cmd->add_option("--config-dir", config->config_dir,
                  "directory holding server.conf and player.conf (default: configs/ of the repository)");
  cmd->add_option("--left-types", config->left_types,
                  "left player types: auto (rcssserver's assignment at kick-off), one id for all, or 11 ids a,b,...")
      ->capture_default_str();
  cmd->add_option("--right-types", config->right_types, "right player types, as --left-types")
      ->capture_default_str();
  CLI::Option* from_state =
      cmd->add_option("--from-state", config->from_state,
                      "play on from a saved match state (its parameters, types, seed and state; "
                      "the agents start afresh)")
          ->check(CLI::ExistingFile);
  from_state->excludes(cmd->get_option("--seed"))
      ->excludes(cmd->get_option("--config-dir"))
      ->excludes(cmd->get_option("--left-types"))
      ->excludes(cmd->get_option("--right-types"));
  CLI::Option* save_state = cmd->add_option(
      "--save-state", config->save_state, "write the match state to this file at the cycle --save-at (see --from-state)");
  cmd->add_option("--save-at", config->save_at, "the game cycle at which --save-state saves (after its first step)")
      ->needs(save_state)
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  cmd->add_option("--frames", frames->dir, "write PNG frames of the match to this directory while it plays");
  cmd->add_option("--every", frames->every, "a frame every N cycles (default with --frames alone: 1)");
  cmd->add_option("--snapshot", frames->snapshots, "frames at these cycles, e.g. 1500,3000");
  cmd->add_option("--frame-size", frames->size, "frame size WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd->add_option("--overlay", frames->overlay,
                  "draw over the frames: plan (a planning team's last decision: its best options and their values)");
  cmd->add_option("--overlay-player", frames->overlay_player,
                  "whose plan --overlay plan draws: left:N or right:N (default: the ball holder's)");
  cmd->allow_extras();
  cmd->callback([cmd, config, frames] {
    try {
      config->overrides = parameter_overrides(cmd->remaining());
      if (!config->from_state.empty() && !config->overrides.empty())
        throw std::invalid_argument("--from-state: the parameters come from the state file; '" +
                                    config->overrides.front() + "' cannot change them");
    } catch (const std::invalid_argument& e) {
      std::cerr << "pitch match: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    }
    std::unique_ptr<LiveFrameWriter> writer;
    std::unique_ptr<PlanTracker> plans;
    try {
      if (frames->wanted()) writer = std::make_unique<LiveFrameWriter>(frames->options());
      if (!frames->overlay.empty()) {
        PlanSubject subject;
        if (!frames->overlay_player.empty()) subject = parse_plan_subject(frames->overlay_player);
        plans = std::make_unique<PlanTracker>(subject);
        writer->set_overlay_source([&plans](int time) { return plans->overlays(time); });
      }
    } catch (const std::invalid_argument& e) {
      std::cerr << "pitch match: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    } catch (const RenderInputError& e) {
      std::cerr << "pitch match: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    } catch (const std::exception& e) {
      std::cerr << "pitch match: failed: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitFail);
    }
    try {
      StepObserver observer;
      if (writer) observer = [&writer](const sim::Simulator& s) { writer->observe(s); };
      DecideObserver decided;
      if (plans)
        decided = [&plans](const sim::Match& m, int slot, const agents::Agent& a, sim::Commands&) {
          plans->decided(m.world().time, slot, a.plan_view());
        };
      const MatchResult result = run_match(*config, observer, decided);
      std::cout << format_result_line(result) << std::endl;
      if (writer) {
        std::cout << "frames: " << writer->written().size() << " PNG files in " << frames->dir << std::endl;
        const std::vector<int> missed = writer->missed_snapshots();
        if (!missed.empty()) {
          std::string list;
          for (int t : missed) list += (list.empty() ? "" : ",") + std::to_string(t);
          std::cerr << "pitch match: --snapshot " << list << ": the match ended at cycle " << result.cycles
                    << " without reaching " << (missed.size() == 1 ? "it" : "them") << "\n";
          throw CLI::RuntimeError(kExitBadInput);
        }
      }
    } catch (const CLI::RuntimeError&) {
      throw;
    } catch (const MatchInputError& e) {
      std::cerr << "pitch match: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    } catch (const std::exception& e) {
      std::cerr << "pitch match: failed: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitFail);
    }
  });
}

}  // namespace pitch
