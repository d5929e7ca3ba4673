// The pictures' input from a game log: one render::Frame per show line, with the ball's
// trail carried across the show lines before it.
#pragma once
#include <cstddef>
#include <vector>

#include "render/frame.hpp"
#include "sim/params.hpp"
#include "sim/player_type.hpp"
#include "sim/log/rcg_reader.hpp"

namespace pitch {

/// Frames of one log, asked for in any order (cheapest in play order): the ball trail of
/// frame i is what a viewer playing the log would have seen, made by feeding a
/// render::BallTrail every show line before i, not only the ones drawn. Keeps a reference to
/// `log`. Throws sim::RcgError for a header value that does not parse.
class LogFrames {
 public:
  LogFrames(const sim::RcgLog& log, std::size_t trail_length);

  render::Frame frame(std::size_t index);
  const sim::Params& params() const { return params_; }

 private:
  // The first show line to feed so that frame `index` gets a full trail.
  std::size_t run_up(std::size_t index) const;

  const sim::RcgLog& log_;
  sim::Params params_;
  std::vector<sim::PlayerType> types_;
  std::size_t trail_length_;
  render::BallTrail trail_;
  std::size_t next_ = 0;  ///< the show line the trail has not seen yet
};

}  // namespace pitch
