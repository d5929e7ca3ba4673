// `pitch render LOG.rcg`: frames, a contact sheet and a video of a game log.
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "render/image.hpp"
#include "tools/cli/commands.hpp"
#include "tools/render_jobs/render_log.hpp"

namespace pitch {
namespace {

struct RenderArgs {
  std::string log;
  std::string cycles;
  std::string size = "1280x832";
  std::string out;
  std::string sheet;
  std::string mp4;
  int fps = 10;
};

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Draw an rcg game log (v5/v6, plain or gzip; pitch's or rcssserver's) to PNG frames,\n"
                "a contact sheet of its kick-offs, goals and half ends, and (with ffmpeg) an mp4 video.");
  cmd->add_option("log", args->log, "the game log (.rcg or .rcg.gz)")->required();
  cmd->add_option("--cycles", args->cycles, "the cycles to draw, A:B or A:B:STEP (default: every show line)");
  cmd->add_option("--out", args->out, "write the frames here as frame-CYCLE-STOPPAGE.png");
  cmd->add_option("--size", args->size, "frame size WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd->add_option("--sheet", args->sheet, "write a contact sheet of the moments that matter to this PNG file");
  cmd->add_option("--mp4", args->mp4, "pipe the frames to ffmpeg and write this video");
  cmd->add_option("--fps", args->fps, "video frames per second (10 is real time)")->capture_default_str();
  cmd->callback([args] {
    RenderLogOptions o;
    o.log_path = args->log;
    o.out_dir = args->out;
    o.sheet_path = args->sheet;
    o.mp4_path = args->mp4;
    o.fps = args->fps;
    try {
      if (o.out_dir.empty() && o.sheet_path.empty() && o.mp4_path.empty())
        throw RenderInputError("nothing to write: give --out DIR, --sheet FILE.png and/or --mp4 FILE.mp4");
      if (o.fps < 1 || o.fps > 240)
        throw RenderInputError("--fps " + std::to_string(o.fps) + ": expected 1..240 frames per second");
      if (!args->cycles.empty()) {
        o.cycles = parse_cycles(args->cycles);
        o.cycles_given = true;
      }
      o.size = parse_size(args->size);
    } catch (const RenderInputError& e) {
      std::cerr << "pitch render: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    }
    RenderLogReport report;
    try {
      report = render_log(o, std::cerr);
    } catch (const RenderInputError& e) {
      std::cerr << "pitch render: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    } catch (const sim::RcgError& e) {
      std::cerr << "pitch render: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitBadInput);
    } catch (const std::exception& e) {
      std::cerr << "pitch render: failed: " << e.what() << "\n";
      throw CLI::RuntimeError(kExitFail);
    }
    std::cout << format_render_report(o, report) << std::flush;
    if (report.log_error) {
      // The frames before the bad line were drawn; the log itself is still bad input.
      std::cerr << "pitch render: " << report.log_error->what() << " (" << report.frame_files.size()
                << " frames before it were written)\n";
      throw CLI::RuntimeError(kExitBadInput);
    }
    if (!report.video_problem.empty()) throw CLI::RuntimeError(report.video_bad_input ? kExitBadInput : kExitFail);
  });
}

}  // namespace pitch
