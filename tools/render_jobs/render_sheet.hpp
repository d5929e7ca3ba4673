// The contact sheet of a game log: the moments that matter (every kick-off, every goal,
// the end of each half) chosen from the frames' play modes and scores, drawn as labelled
// thumbnails in a grid on one picture.
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "render/image.hpp"
#include "sim/log/rcg_reader.hpp"
#include "tools/render_jobs/render_args.hpp"

namespace pitch {

enum class MomentKind {
  KickOff,  ///< the first frame of a kick-off play mode
  Goal,     ///< the first frame of a goal_l / goal_r play mode (the ball in the net)
  HalfEnd,  ///< the last frame of a half: before the break or time_over
  LogEnd,   ///< the last frame of a log that stops without time_over (truncated, cut short)
};

/// One moment of the sheet.
struct Moment {
  std::size_t frame = 0;  ///< index into the log's frames
  MomentKind kind = MomentKind::KickOff;
  sim::Side side = sim::Side::Neutral;  ///< the kicking-off or scoring team
  int half = 1;                         ///< 1-based half (extra halves count on: 3, 4, ...)
  friend bool operator==(const Moment&, const Moment&) = default;
};

/// The cycles at which the referee's clock ends a half (spec §7.2): half_time·k for the
/// nr_normal_halfs halves, then normal + extra_half_time·k for the extra halves; none when
/// half_time is not positive (no time limit).
std::vector<int> half_boundaries(const sim::ServerParams& sp);

/// The moments of `frames` (a log's frames in order), in play order. A half ends at its
/// last frame at or before a boundary cycle that the log goes past (no show line is
/// logged in the half-time break, and the play mode may run on across it, e.g. a
/// kick-off still waiting), or at the frame before a time_over / before_kick_off /
/// first_half_over one. A kick-off moment is the first frame of a kick-off mode, or the
/// first frame of a half in one. A log without goals still gives its kick-offs and half ends.
std::vector<Moment> sheet_moments(const std::vector<sim::RcgFrame>& frames, const std::vector<int>& boundaries);

/// "cycle 301 · kick-off HELIOS_R · 0-0": when, what, and the score after it
/// (with the shoot-out score when one was played).
std::string moment_label(const Moment& moment, const sim::RcgFrame& frame);

struct SheetOptions {
  FrameSize thumbnail{480, 312};  ///< each moment's picture
  int columns = 4;                ///< at most this many thumbnails per row
  std::string title;              ///< the heading line (e.g. the teams, the result and the file)
};

/// The sheet: the title, then the moments' thumbnails row by row, each with its label
/// under it. Throws RenderInputError when there is no moment, render::RenderError when
/// drawing fails.
render::Image contact_sheet(const sim::RcgLog& log, const std::vector<Moment>& moments, const SheetOptions& options);

}  // namespace pitch
