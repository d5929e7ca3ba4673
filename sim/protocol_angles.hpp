// The integer angles of rcss messages (spec §0): Rad2IDeg truncates toward zero, Rad2IDegRound
// rounds to nearest with ties to even (C rint), both from radians to degrees.
#pragma once
#include <cmath>

#include "sim/vec2.hpp"

namespace sim {

/// rcss Rad2IDeg: (int)(a * 180/pi).
inline int rad2ideg(double a) { return static_cast<int>(rad2deg(a)); }
/// rcss Rad2IDegRound: (int)rint(a * 180/pi).
inline int rad2ideg_round(double a) { return static_cast<int>(std::rint(rad2deg(a))); }

}  // namespace sim
