// The fixed objects a player sees (spec §1.3): the 55 landmarks (53 flags and 2 goals) in the
// order rcssserver sends them in see messages, and the 4 field lines.
#pragma once
#include <array>
#include <string_view>

#include "sim/vec2.hpp"

namespace sim {

inline constexpr int kNumLandmarks = 55;
inline constexpr int kNumFieldLines = 4;

/// One flag or goal.
struct Landmark {
  std::string_view short_name;  ///< protocol v6+, without parentheses: "f c", "g r", "f t r 10"
  std::string_view long_name;   ///< before v6: "flag c", "goal r", "flag t r 10"
  Vec2 pos;                     ///< global position (m)
  bool goal = false;            ///< a goal: close name (G)/(Goal) instead of (F)/(Flag)
  int min_version = 3;          ///< sent only to clients of this protocol version or later
};

/// The 55 landmarks in see order (rcss LandmarkReader::loadDefaults).
const std::array<Landmark, kNumLandmarks>& landmarks();

/// Index into landmarks() of a short or long name ("f c t", "flag c t"), or -1.
int landmark_index(std::string_view name);

/// One field line: x = coord for l/r (vertical), y = coord for t/b (horizontal).
struct FieldLine {
  std::string_view short_name;  ///< "l l", "l r", "l t", "l b"
  std::string_view long_name;   ///< "line l", ...
  bool vertical = true;         ///< l and r
  double coord = 0.0;           ///< -52.5, 52.5, -34, 34
};

/// The lines in the order they are checked: l, r, t, b (ids 0..3).
const std::array<FieldLine, kNumFieldLines>& field_lines();

/// Index into field_lines() of a short or long line name, or -1.
int field_line_index(std::string_view name);

}  // namespace sim
