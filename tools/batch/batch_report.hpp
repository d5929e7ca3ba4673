// The picture of a batch summary (`pitch report`): the goal-difference histogram of team A,
// the win rate, points rate and left-side win share with their 95 % intervals on a 0..1
// scale, and the histogram of goals per match, drawn through render::Canvas.
#pragma once
#include <string>

#include "render/image.hpp"
#include "tools/batch/batch_stats.hpp"

namespace pitch {

struct ReportOptions {
  int width = 1200;
  int height = 800;
};

/// Draws the summary. Throws render::RenderError when the canvas cannot start.
render::Image draw_report(const BatchSummary& summary, const ReportOptions& options = {});

/// Where the report places things, in pixels (y down): exposed so that tests can look at
/// the right pixels.
struct ReportLayout {
  double margin, title_h;
  double hist_x0, hist_y0, hist_x1, hist_y1;    ///< goal-difference plot area
  double rate_x0, rate_y0, rate_x1, rate_y1;    ///< the interval rows' scale area
  double goals_x0, goals_y0, goals_x1, goals_y1;  ///< goals-per-match plot area
};
ReportLayout report_layout(const ReportOptions& options);

/// The x pixel of a rate in [0, 1] on the interval rows' scale.
double rate_x(const ReportLayout& layout, double rate);

}  // namespace pitch
