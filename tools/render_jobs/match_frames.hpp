// PNG frames of a match while it plays (`pitch match --frames DIR --every N --snapshot
// 1500,3000`): a run_match observer that draws the world at the chosen cycles.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/match_renderer.hpp"
#include "sim/simulator.hpp"
#include "tools/render_jobs/render_args.hpp"

namespace pitch {

struct LiveFrameOptions {
  std::string dir;             ///< where the PNG files go (created when missing)
  int every = 0;               ///< a frame at every cycle that is a multiple of this; 0: none
  std::vector<int> snapshots;  ///< and at these cycles
  FrameSize size;
};

/// Draws frames of a running match. A frame of cycle T is the world at the first step
/// that reaches world.time == T (whatever the play mode); the stoppage repeats of a cycle
/// give no further frame. Files are named frame-TTTTTT-00.png as `pitch render` names
/// them. The ball trail is carried across steps. Throws RenderInputError when the
/// directory cannot be made, render::RenderError when drawing or writing fails.
class LiveFrameWriter {
 public:
  explicit LiveFrameWriter(const LiveFrameOptions& options);
  ~LiveFrameWriter();

  /// Call after every step (a run_match StepObserver).
  void observe(const sim::Simulator& simulator);

  /// Layers drawn over each frame of cycle `time` (e.g. a plan, plan_overlay.hpp).
  using OverlaySource = std::function<std::vector<std::unique_ptr<render::Overlay>>(int time)>;
  void set_overlay_source(OverlaySource source) { overlays_ = std::move(source); }

  /// The files written so far, in play order.
  const std::vector<std::string>& written() const { return written_; }
  /// The snapshot cycles the match has not reached (yet).
  std::vector<int> missed_snapshots() const;

 private:
  bool wanted(int time) const;
  int next_wanted(int time) const;  ///< the first wanted cycle >= time (INT_MAX: none)

  LiveFrameOptions options_;
  std::unique_ptr<render::MatchRenderer> renderer_;
  int last_time_ = -1;
  render::BallTrail trail_;
  std::vector<std::string> written_;
  std::vector<bool> snapshot_done_;
  OverlaySource overlays_;
};

}  // namespace pitch
