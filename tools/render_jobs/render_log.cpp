#include "tools/render_jobs/render_log.hpp"

#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <sstream>

#include "render/match_renderer.hpp"
#include "tools/render_jobs/ordered_worker.hpp"
#include "tools/render_jobs/render_frames.hpp"
#include "tools/render_jobs/render_sheet.hpp"
#include "tools/render_jobs/render_video.hpp"

namespace pitch {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// As much of the file as zlib can give (plain or gzip), stopping quietly where a
// compressed stream is damaged or cut: the reader has already said where.
std::string readable_text(const std::string& path) {
  std::string data;
  gzFile gz = gzopen(path.c_str(), "rb");
  if (!gz) return data;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(gz, buf, sizeof buf)) > 0) data.append(buf, static_cast<std::size_t>(n));
  gzclose(gz);
  return data;
}

// The text of lines 1 .. line-1.
std::string lines_before(const std::string& text, int line) {
  std::size_t end = 0;
  for (int n = 1; n < line; ++n) {
    const std::size_t nl = text.find('\n', end);
    if (nl == std::string::npos) break;  // the error line is past the readable text
    end = nl + 1;
  }
  return text.substr(0, end);
}

std::string sheet_title(const sim::RcgLog& log, const std::vector<std::size_t>& span) {
  const sim::RcgFrame& last = log.frames[span.back()];
  const auto name = [&](int i) { return last.team_names[i].empty() ? std::string(i ? "right" : "left") : last.team_names[i]; };
  std::string t = name(0) + " " + std::to_string(last.score[0]) + " - " + std::to_string(last.score[1]) + " " + name(1);
  if (last.has_penalties)
    t += " (pen " + std::to_string(last.pen_score[0]) + "-" + std::to_string(last.pen_score[1]) + ")";
  t += "  \u00b7  " + fs::path(log.path).filename().string() + "  \u00b7  cycles " +
       std::to_string(log.frames[span.front()].time) + "-" + std::to_string(last.time);
  return t;
}

}  // namespace

LoadedLog load_log(const std::string& path) {
  try {
    return LoadedLog{sim::read_rcg(path), std::nullopt};
  } catch (const sim::RcgError& e) {
    if (e.line() <= 1) throw;  // nothing readable before it
    // The lines before the bad one are a sound (shorter) log: read them again alone.
    try {
      return LoadedLog{sim::parse_rcg(lines_before(readable_text(path), e.line()), path), e};
    } catch (const sim::RcgError&) {
      throw e;
    }
  }
}

std::vector<std::size_t> select_frames(const sim::RcgLog& log, const CycleRange& range) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < log.frames.size(); ++i)
    if (range.contains(log.frames[i].time)) out.push_back(i);
  return out;
}

RenderLogReport render_log(const RenderLogOptions& o, std::ostream& messages) {
  const Clock::time_point start = Clock::now();
  RenderLogReport report;
  LoadedLog loaded = load_log(o.log_path);
  report.log_error = loaded.error;
  const sim::RcgLog& log = loaded.log;
  // The frame maker reads the header's parameters and player types first: a bad value
  // there is an error before any drawing.
  render::MatchRenderOptions ro;
  ro.canvas.width = o.size.width;
  ro.canvas.height = o.size.height;
  LogFrames frames(log, static_cast<std::size_t>(ro.ball_trail));

  const bool want_frames = !o.out_dir.empty() || !o.mp4_path.empty();
  const std::vector<std::size_t> selected = select_frames(log, o.cycles);
  report.frames_selected = static_cast<int>(selected.size());
  if (selected.empty() && (want_frames || !o.sheet_path.empty())) {
    if (loaded.error) throw *loaded.error;  // the damage is why there is nothing to draw
    std::string held = log.frames.empty() ? "no frame at all"
                                          : "cycles " + std::to_string(log.frames.front().time) + " to " +
                                                std::to_string(log.frames.back().time);
    throw RenderInputError("--cycles " + std::to_string(o.cycles.first) + ":" + std::to_string(o.cycles.last) + ":" +
                           std::to_string(o.cycles.step) + " selects no frame of " + o.log_path + " (it holds " +
                           held + ")");
  }

  if (!o.out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(o.out_dir, ec);
    if (ec || !fs::is_directory(o.out_dir))
      throw RenderInputError("--out " + o.out_dir + ": cannot create the directory" +
                             (ec ? ": " + ec.message() : std::string(" (a file is in the way)")));
  }

  std::unique_ptr<VideoPipe> video;
  if (!o.mp4_path.empty()) {
    try {
      video = std::make_unique<VideoPipe>(o.mp4_path, o.size.width, o.size.height, o.fps);
    } catch (const RenderInputError& e) {
      report.video_problem = e.what();
      report.video_bad_input = true;
      messages << "pitch render: " << e.what() << "\n" << std::flush;
    }
  }

  if (want_frames && (!o.out_dir.empty() || video)) {
    int max_stoppage = 0;
    for (std::size_t i : selected) max_stoppage = std::max(max_stoppage, log.frames[i].stoppage);
    const int stoppage_digits = digits_for(max_stoppage, 2);
    render::MatchRenderer renderer(ro);
    // This thread draws; the worker encodes and writes the previous picture meanwhile,
    // in play order. Until worker.finish() only the worker touches the files, the video
    // and their report fields.
    OrderedWorker worker(2);
    for (std::size_t i : selected) {
      const Clock::time_point t = Clock::now();
      render::Image image = renderer.draw(frames.frame(i));
      report.draw_seconds += seconds_since(t);
      const sim::RcgFrame& f = log.frames[i];
      std::string file;
      if (!o.out_dir.empty())
        file = (fs::path(o.out_dir) / frame_file_name(f.time, f.stoppage, stoppage_digits)).string();
      worker.post([&report, &video, &messages, file = std::move(file), image = std::move(image)] {
        if (!file.empty()) {
          const Clock::time_point write_start = Clock::now();
          render::write_png(file, image);
          report.frame_files.push_back(file);
          report.write_seconds += seconds_since(write_start);
        }
        if (video) {
          const Clock::time_point video_start = Clock::now();
          try {
            video->write(image);
          } catch (const render::RenderError& e) {
            report.video_problem = e.what();
            messages << "pitch render: " << e.what() << "\n" << std::flush;
            video.reset();
          }
          report.video_seconds += seconds_since(video_start);
        }
      });
    }
    worker.finish();
  }
  if (video) {
    const Clock::time_point t = Clock::now();
    try {
      report.video_frames = video->frames();
      video->finish();
    } catch (const render::RenderError& e) {
      report.video_problem = e.what();
      report.video_frames = 0;
      messages << "pitch render: " << e.what() << "\n" << std::flush;
    }
    report.video_seconds += seconds_since(t);
  }

  if (!o.sheet_path.empty()) {
    // The sheet covers the match, or the asked-for span of it (every frame in [first, last]).
    std::vector<std::size_t> span;
    for (std::size_t i = 0; i < log.frames.size(); ++i)
      if (!o.cycles_given || (log.frames[i].time >= o.cycles.first && log.frames[i].time <= o.cycles.last))
        span.push_back(i);
    std::vector<Moment> moments;
    for (const Moment& m : sheet_moments(log.frames, half_boundaries(frames.params().server)))
      if (std::binary_search(span.begin(), span.end(), m.frame)) moments.push_back(m);
    if (moments.empty())
      throw RenderInputError("--sheet: cycles " + std::to_string(log.frames[span.front()].time) + " to " +
                             std::to_string(log.frames[span.back()].time) + " of " + o.log_path +
                             " hold no kick-off, goal or half end");
    SheetOptions so;
    so.thumbnail = {480, std::max(kMinFrameSide, static_cast<int>(480.0 * o.size.height / o.size.width + 0.5))};
    so.title = sheet_title(log, span);
    render::write_png(o.sheet_path, contact_sheet(log, moments, so));
    report.sheet_moments = static_cast<int>(moments.size());
  }
  report.total_seconds = seconds_since(start);
  return report;
}

std::string format_render_report(const RenderLogOptions& o, const RenderLogReport& r) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  if (!o.out_dir.empty() || r.video_frames > 0) {
    const int drawn = std::max(static_cast<int>(r.frame_files.size()), r.video_frames);
    s << "rendered " << drawn << " frames of " << o.size.width << "x" << o.size.height;
    if (!o.out_dir.empty()) s << " to " << o.out_dir;
    if (drawn > 0) {
      s.precision(1);
      s << "  draw " << 1000.0 * r.draw_seconds / drawn << " ms";
      if (!r.frame_files.empty()) s << "  png " << 1000.0 * r.write_seconds / static_cast<double>(r.frame_files.size()) << " ms";
      if (r.video_frames > 0) s << "  video " << 1000.0 * r.video_seconds / r.video_frames << " ms";
      s << " per frame";
    }
    s << "\n";
  }
  if (r.video_frames > 0) s << "video " << o.mp4_path << ": " << r.video_frames << " frames at " << o.fps << " fps\n";
  if (!o.sheet_path.empty() && r.sheet_moments > 0) s << "sheet " << o.sheet_path << ": " << r.sheet_moments << " moments\n";
  s.precision(2);
  s << "total " << r.total_seconds << " s";
  const int drawn = std::max(static_cast<int>(r.frame_files.size()), r.video_frames);
  if (drawn > 0 && r.total_seconds > 0) {
    s.precision(1);
    s << " (" << drawn / r.total_seconds << " frames/s)";
  }
  s << "\n";
  return s.str();
}

}  // namespace pitch
