// `pitch render`'s work, apart from its command line: reads a game log as far as it is
// readable, draws the selected frames to PNG files and/or an ffmpeg video, and the
// contact sheet; times drawing and writing apart (they overlap: pictures are written on a
// second thread while the next one is drawn).
#pragma once
#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "sim/log/rcg_reader.hpp"
#include "tools/render_jobs/render_args.hpp"

namespace pitch {

/// A log read up to its first bad line.
struct LoadedLog {
  sim::RcgLog log;                     ///< every line before the first bad one
  std::optional<sim::RcgError> error;  ///< that line's error (file, line, problem); none for a sound log
};

/// Reads a v5/v6 log, plain or gzip. A truncated or malformed log gives the lines before
/// the bad one and its error; throws sim::RcgError when not even the header is readable.
LoadedLog load_log(const std::string& path);

/// The indices of the frames (show lines, stoppage repeats included) whose cycle `range`
/// selects, in log order.
std::vector<std::size_t> select_frames(const sim::RcgLog& log, const CycleRange& range);

struct RenderLogOptions {
  std::string log_path;
  CycleRange cycles;
  bool cycles_given = false;  ///< the sheet keeps to [first, last] only when a range was asked for
  FrameSize size;
  std::string out_dir;        ///< PNG frames; empty: none
  std::string sheet_path;     ///< contact sheet; empty: none
  std::string mp4_path;       ///< video; empty: none
  int fps = 10;               ///< video frames per second (10: rcss' real time)
};

struct RenderLogReport {
  int frames_selected = 0;
  std::vector<std::string> frame_files;     ///< written, in play order
  int video_frames = 0;
  std::string video_problem;                ///< why no video was made (ffmpeg missing or failed); empty: fine
  bool video_bad_input = false;             ///< the problem is the setup (no ffmpeg, odd size), not a failure
  int sheet_moments = 0;
  double draw_seconds = 0, write_seconds = 0, video_seconds = 0, total_seconds = 0;
  std::optional<sim::RcgError> log_error;   ///< the log's first bad line (frames before it were drawn)
};

/// Does all the rendering `options` asks for; `messages` gets problems as they are found
/// (a missing ffmpeg) so a long run says so at once. Throws RenderInputError for bad
/// arguments (no frame in the range, an out dir that cannot be made), sim::RcgError for an
/// unreadable log, render::RenderError when drawing or writing fails.
RenderLogReport render_log(const RenderLogOptions& options, std::ostream& messages);

/// The summary lines `pitch render` prints.
std::string format_render_report(const RenderLogOptions& options, const RenderLogReport& report);

}  // namespace pitch
