#include "tools/render_jobs/match_frames.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "render/frame.hpp"

namespace pitch {

namespace fs = std::filesystem;

LiveFrameWriter::LiveFrameWriter(const LiveFrameOptions& options)
    : options_(options), snapshot_done_(options.snapshots.size(), false) {
  if (options_.every < 0) throw RenderInputError("--every " + std::to_string(options_.every) + ": expected cycles >= 1");
  std::error_code ec;
  fs::create_directories(options_.dir, ec);
  if (ec || !fs::is_directory(options_.dir))
    throw RenderInputError("--frames " + options_.dir + ": cannot create the directory" +
                           (ec ? ": " + ec.message() : std::string(" (a file is in the way)")));
  render::MatchRenderOptions ro;
  ro.canvas.width = options_.size.width;
  ro.canvas.height = options_.size.height;
  renderer_ = std::make_unique<render::MatchRenderer>(ro);
}

LiveFrameWriter::~LiveFrameWriter() = default;

bool LiveFrameWriter::wanted(int time) const {
  if (options_.every > 0 && time % options_.every == 0) return true;
  return std::binary_search(options_.snapshots.begin(), options_.snapshots.end(), time);
}

int LiveFrameWriter::next_wanted(int time) const {
  int next = std::numeric_limits<int>::max();
  if (options_.every > 0) next = (time + options_.every - 1) / options_.every * options_.every;
  const auto s = std::lower_bound(options_.snapshots.begin(), options_.snapshots.end(), time);
  if (s != options_.snapshots.end()) next = std::min(next, *s);
  return next;
}

void LiveFrameWriter::observe(const sim::Simulator& simulator) {
  const sim::World& world = simulator.world();
  // The steps of the last cycles before a wanted one feed the trail, drawn or not, so a
  // frame's trail is the ball's last cycles; steps further away only cost time (a frame
  // copy each), and the trail forgets them anyway.
  if (next_wanted(world.time) - world.time > static_cast<int>(trail_.length()) + 2) {
    trail_.clear();
    last_time_ = world.time;
    return;
  }
  render::Frame frame = render::make_frame(world, simulator.params(), simulator.types());
  trail_.apply(frame);
  if (world.time == last_time_) return;  // a stoppage repeat of a cycle already seen
  last_time_ = world.time;
  if (!wanted(world.time)) return;
  const std::string file = (fs::path(options_.dir) / frame_file_name(world.time, 0)).string();
  std::vector<std::unique_ptr<render::Overlay>> layers;
  if (overlays_) layers = overlays_(world.time);
  std::vector<const render::Overlay*> drawn;
  for (const auto& l : layers) drawn.push_back(l.get());
  render::write_png(file, renderer_->draw(frame, drawn));
  written_.push_back(file);
  for (std::size_t k = 0; k < options_.snapshots.size(); ++k)
    if (options_.snapshots[k] == world.time) snapshot_done_[k] = true;
}

std::vector<int> LiveFrameWriter::missed_snapshots() const {
  std::vector<int> out;
  for (std::size_t k = 0; k < options_.snapshots.size(); ++k)
    if (!snapshot_done_[k]) out.push_back(options_.snapshots[k]);
  return out;
}

}  // namespace pitch
