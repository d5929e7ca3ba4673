#include "tools/render_jobs/render_frames.hpp"

namespace pitch {

LogFrames::LogFrames(const sim::RcgLog& log, std::size_t trail_length)
    : log_(log),
      params_(sim::params_from_log(log)),
      types_(sim::player_types_from_log(log)),
      trail_length_(trail_length),
      trail_(trail_length) {}

std::size_t LogFrames::run_up(std::size_t index) const {
  // Back over trail_length + 1 distinct cycles (stoppage repeats add no trail point).
  std::size_t start = index;
  std::size_t cycles = 0;
  while (start > 0 && cycles <= trail_length_) {
    --start;
    if (log_.frames[start].time != log_.frames[start + 1].time) ++cycles;
  }
  return start;
}

render::Frame LogFrames::frame(std::size_t index) {
  const std::size_t start = run_up(index);
  if (index < next_ || start > next_) {
    // Backwards, or far ahead: the show lines since the last call are not needed.
    trail_.clear();
    next_ = start;
  }
  for (; next_ < index; ++next_) {
    render::Frame earlier = render::make_frame(log_.frames[next_], params_, types_);
    trail_.apply(earlier);
  }
  render::Frame f = render::make_frame(log_.frames[index], params_, types_);
  trail_.apply(f);
  next_ = index + 1;
  return f;
}

}  // namespace pitch
