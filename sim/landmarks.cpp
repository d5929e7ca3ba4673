// The landmark table of rcss LandmarkReader::loadDefaults and the field lines of src/field.cpp.
#include "sim/landmarks.hpp"

#include "sim/field.hpp"

namespace sim {
namespace {

// Shorthands for the table (sim/field.hpp): the goal and touch lines' |x| and |y|, the goal-mouth
// flags' |y|, the penalty area's front line and sides, the outer flags' |x| and |y|.
constexpr double kHalfL = field::kPitchHalfLength, kHalfW = field::kPitchHalfWidth, kGoalY = field::kGoalFlagY;
constexpr double kPenX = field::kPenaltyAreaFrontX, kPenY = field::kPenaltyAreaHalfWidth;
constexpr double kOutX = field::kOuterFlagX, kOutY = field::kOuterFlagY;

// Q10: the goal-mouth flags sit at +-7.01 (kGoalY) whatever server::goal_width is. Pitch and
// goal flags exist since protocol 3, the outer flags (5 m outside the pitch lines) since
// protocol 4.
constexpr std::array<Landmark, kNumLandmarks> kLandmarks{{
      {"f c", "flag c", {0.0, 0.0}, false, 3},
      {"f c t", "flag c t", {0.0, -kHalfW}, false, 3},
      {"f c b", "flag c b", {0.0, kHalfW}, false, 3},
      {"f r t", "flag r t", {kHalfL, -kHalfW}, false, 3},
      {"f r b", "flag r b", {kHalfL, kHalfW}, false, 3},
      {"f l t", "flag l t", {-kHalfL, -kHalfW}, false, 3},
      {"f l b", "flag l b", {-kHalfL, kHalfW}, false, 3},
      {"f g r b", "flag g r b", {kHalfL, kGoalY}, false, 3},
      {"g r", "goal r", {kHalfL, 0.0}, true, 3},
      {"f g r t", "flag g r t", {kHalfL, -kGoalY}, false, 3},
      {"f g l b", "flag g l b", {-kHalfL, kGoalY}, false, 3},
      {"g l", "goal l", {-kHalfL, 0.0}, true, 3},
      {"f g l t", "flag g l t", {-kHalfL, -kGoalY}, false, 3},
      {"f p r b", "flag p r b", {kPenX, kPenY}, false, 3},
      {"f p r c", "flag p r c", {kPenX, 0.0}, false, 3},
      {"f p r t", "flag p r t", {kPenX, -kPenY}, false, 3},
      {"f p l b", "flag p l b", {-kPenX, kPenY}, false, 3},
      {"f p l c", "flag p l c", {-kPenX, 0.0}, false, 3},
      {"f p l t", "flag p l t", {-kPenX, -kPenY}, false, 3},
      {"f t 0", "flag t 0", {0.0, -kOutY}, false, 4},
      {"f t r 10", "flag t r 10", {10.0, -kOutY}, false, 4},
      {"f t r 20", "flag t r 20", {20.0, -kOutY}, false, 4},
      {"f t r 30", "flag t r 30", {30.0, -kOutY}, false, 4},
      {"f t r 40", "flag t r 40", {40.0, -kOutY}, false, 4},
      {"f t r 50", "flag t r 50", {50.0, -kOutY}, false, 4},
      {"f t l 10", "flag t l 10", {-10.0, -kOutY}, false, 4},
      {"f t l 20", "flag t l 20", {-20.0, -kOutY}, false, 4},
      {"f t l 30", "flag t l 30", {-30.0, -kOutY}, false, 4},
      {"f t l 40", "flag t l 40", {-40.0, -kOutY}, false, 4},
      {"f t l 50", "flag t l 50", {-50.0, -kOutY}, false, 4},
      {"f b 0", "flag b 0", {0.0, kOutY}, false, 4},
      {"f b r 10", "flag b r 10", {10.0, kOutY}, false, 4},
      {"f b r 20", "flag b r 20", {20.0, kOutY}, false, 4},
      {"f b r 30", "flag b r 30", {30.0, kOutY}, false, 4},
      {"f b r 40", "flag b r 40", {40.0, kOutY}, false, 4},
      {"f b r 50", "flag b r 50", {50.0, kOutY}, false, 4},
      {"f b l 10", "flag b l 10", {-10.0, kOutY}, false, 4},
      {"f b l 20", "flag b l 20", {-20.0, kOutY}, false, 4},
      {"f b l 30", "flag b l 30", {-30.0, kOutY}, false, 4},
      {"f b l 40", "flag b l 40", {-40.0, kOutY}, false, 4},
      {"f b l 50", "flag b l 50", {-50.0, kOutY}, false, 4},
      {"f r 0", "flag r 0", {kOutX, 0.0}, false, 4},
      {"f r t 10", "flag r t 10", {kOutX, -10.0}, false, 4},
      {"f r t 20", "flag r t 20", {kOutX, -20.0}, false, 4},
      {"f r t 30", "flag r t 30", {kOutX, -30.0}, false, 4},
      {"f r b 10", "flag r b 10", {kOutX, 10.0}, false, 4},
      {"f r b 20", "flag r b 20", {kOutX, 20.0}, false, 4},
      {"f r b 30", "flag r b 30", {kOutX, 30.0}, false, 4},
      {"f l 0", "flag l 0", {-kOutX, 0.0}, false, 4},
      {"f l t 10", "flag l t 10", {-kOutX, -10.0}, false, 4},
      {"f l t 20", "flag l t 20", {-kOutX, -20.0}, false, 4},
      {"f l t 30", "flag l t 30", {-kOutX, -30.0}, false, 4},
      {"f l b 10", "flag l b 10", {-kOutX, 10.0}, false, 4},
      {"f l b 20", "flag l b 20", {-kOutX, 20.0}, false, 4},
      {"f l b 30", "flag l b 30", {-kOutX, 30.0}, false, 4},
}};

constexpr std::array<FieldLine, kNumFieldLines> kLines{{
    {"l l", "line l", true, -kHalfL},
    {"l r", "line r", true, kHalfL},
    {"l t", "line t", false, -kHalfW},
    {"l b", "line b", false, kHalfW},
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
