// The landmark table of rcss LandmarkReader::loadDefaults and the field lines of src/field.cpp.
#include "sim/landmarks.hpp"

namespace sim {
namespace {

// Q10: the goal-mouth flags sit at +-7.01 whatever server::goal_width is. Pitch and goal flags
// exist since protocol 3, the outer flags (5 m outside the pitch lines) since protocol 4.
constexpr std::array<Landmark, kNumLandmarks> kLandmarks{{
      {"f c", "flag c", {0.0, 0.0}, false, 3},
      {"f c t", "flag c t", {0.0, -34.0}, false, 3},
      {"f c b", "flag c b", {0.0, 34.0}, false, 3},
      {"f r t", "flag r t", {52.5, -34.0}, false, 3},
      {"f r b", "flag r b", {52.5, 34.0}, false, 3},
      {"f l t", "flag l t", {-52.5, -34.0}, false, 3},
      {"f l b", "flag l b", {-52.5, 34.0}, false, 3},
      {"f g r b", "flag g r b", {52.5, 7.01}, false, 3},
      {"g r", "goal r", {52.5, 0.0}, true, 3},
      {"f g r t", "flag g r t", {52.5, -7.01}, false, 3},
      {"f g l b", "flag g l b", {-52.5, 7.01}, false, 3},
      {"g l", "goal l", {-52.5, 0.0}, true, 3},
      {"f g l t", "flag g l t", {-52.5, -7.01}, false, 3},
      {"f p r b", "flag p r b", {36.0, 20.16}, false, 3},
      {"f p r c", "flag p r c", {36.0, 0.0}, false, 3},
      {"f p r t", "flag p r t", {36.0, -20.16}, false, 3},
      {"f p l b", "flag p l b", {-36.0, 20.16}, false, 3},
      {"f p l c", "flag p l c", {-36.0, 0.0}, false, 3},
      {"f p l t", "flag p l t", {-36.0, -20.16}, false, 3},
      {"f t 0", "flag t 0", {0.0, -39.0}, false, 4},
      {"f t r 10", "flag t r 10", {10.0, -39.0}, false, 4},
      {"f t r 20", "flag t r 20", {20.0, -39.0}, false, 4},
      {"f t r 30", "flag t r 30", {30.0, -39.0}, false, 4},
      {"f t r 40", "flag t r 40", {40.0, -39.0}, false, 4},
      {"f t r 50", "flag t r 50", {50.0, -39.0}, false, 4},
      {"f t l 10", "flag t l 10", {-10.0, -39.0}, false, 4},
      {"f t l 20", "flag t l 20", {-20.0, -39.0}, false, 4},
      {"f t l 30", "flag t l 30", {-30.0, -39.0}, false, 4},
      {"f t l 40", "flag t l 40", {-40.0, -39.0}, false, 4},
      {"f t l 50", "flag t l 50", {-50.0, -39.0}, false, 4},
      {"f b 0", "flag b 0", {0.0, 39.0}, false, 4},
      {"f b r 10", "flag b r 10", {10.0, 39.0}, false, 4},
      {"f b r 20", "flag b r 20", {20.0, 39.0}, false, 4},
      {"f b r 30", "flag b r 30", {30.0, 39.0}, false, 4},
      {"f b r 40", "flag b r 40", {40.0, 39.0}, false, 4},
      {"f b r 50", "flag b r 50", {50.0, 39.0}, false, 4},
      {"f b l 10", "flag b l 10", {-10.0, 39.0}, false, 4},
      {"f b l 20", "flag b l 20", {-20.0, 39.0}, false, 4},
      {"f b l 30", "flag b l 30", {-30.0, 39.0}, false, 4},
      {"f b l 40", "flag b l 40", {-40.0, 39.0}, false, 4},
      {"f b l 50", "flag b l 50", {-50.0, 39.0}, false, 4},
      {"f r 0", "flag r 0", {57.5, 0.0}, false, 4},
      {"f r t 10", "flag r t 10", {57.5, -10.0}, false, 4},
      {"f r t 20", "flag r t 20", {57.5, -20.0}, false, 4},
      {"f r t 30", "flag r t 30", {57.5, -30.0}, false, 4},
      {"f r b 10", "flag r b 10", {57.5, 10.0}, false, 4},
      {"f r b 20", "flag r b 20", {57.5, 20.0}, false, 4},
      {"f r b 30", "flag r b 30", {57.5, 30.0}, false, 4},
      {"f l 0", "flag l 0", {-57.5, 0.0}, false, 4},
      {"f l t 10", "flag l t 10", {-57.5, -10.0}, false, 4},
      {"f l t 20", "flag l t 20", {-57.5, -20.0}, false, 4},
      {"f l t 30", "flag l t 30", {-57.5, -30.0}, false, 4},
      {"f l b 10", "flag l b 10", {-57.5, 10.0}, false, 4},
      {"f l b 20", "flag l b 20", {-57.5, 20.0}, false, 4},
      {"f l b 30", "flag l b 30", {-57.5, 30.0}, false, 4},
}};

constexpr std::array<FieldLine, kNumFieldLines> kLines{{
    {"l l", "line l", true, -52.5},
    {"l r", "line r", true, 52.5},
    {"l t", "line t", false, -34.0},
    {"l b", "line b", false, 34.0},
}};

}  // namespace

const std::array<Landmark, kNumLandmarks>& landmarks() { return kLandmarks; }

int landmark_index(std::string_view name) {
  for (int i = 0; i < kNumLandmarks; ++i) {
    const Landmark& l = kLandmarks[static_cast<std::size_t>(i)];
    if (l.short_name == name || l.long_name == name) return i;
  }
  return -1;
}

const std::array<FieldLine, kNumFieldLines>& field_lines() { return kLines; }

int field_line_index(std::string_view name) {
  for (int i = 0; i < kNumFieldLines; ++i) {
    const FieldLine& l = kLines[static_cast<std::size_t>(i)];
    if (l.short_name == name || l.long_name == name) return i;
  }
  return -1;
}

}  // namespace sim
