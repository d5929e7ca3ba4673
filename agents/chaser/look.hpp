// Where the chaser points its head and how wide it looks: at the ball, so that the see
// keeps showing it (spec §8.3: only what lies inside the view cone is seen), narrow and
// often when the ball is near. The neck turns and the view changes alongside the body
// command (spec §4.0).
#pragma once
#include <optional>

#include "agents/chaser/views.hpp"
#include "sim/command.hpp"

namespace agents::chaser {

/// The turn_neck that points the head at where the ball will be next cycle, given the
/// body command `body` sent this cycle (a turn changes where the neck is measured from),
/// within the neck's range; a sweep from one end of the range to the other while the
/// ball is lost. Nothing when the head already points within a degree.
std::optional<sim::Command> look_at_ball(const OwnFrame& f, const std::optional<sim::Command>& body);

/// Within this distance of the ball the view is narrow: a see every cycle (synch-see,
/// spec §8.2) keeps up with the ball and the players at it; farther away the normal view.
inline constexpr double kNarrowViewDistance = 20.0;

/// The change_view the player needs, if any: narrow near a ball it knows where to find,
/// normal otherwise.
std::optional<sim::Command> choose_view(const OwnFrame& f);

}  // namespace agents::chaser
