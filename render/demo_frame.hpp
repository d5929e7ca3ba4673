// A fixed, deterministic match picture (a 4-4-2 against a 4-3-3 at kick-off, with a few
// state marks set) for golden-image tests, benchmarks and trying the renderer out.
#pragma once
#include "render/frame.hpp"

namespace render {

/// The kick-off picture: both teams on their halves, ball on the centre spot, left to kick.
Frame kickoff_frame();

}  // namespace render
