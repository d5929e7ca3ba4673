// A See as the exact rcssserver text `(see T ...)` and back (spec §8.2–§8.7). For debugging and
// protocol work only: the cycle loop passes the structs.
#pragma once
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sim/percept.hpp"

namespace sim {

class Simulator;

/// What the text needs beyond the See: the observer's protocol version (names, directions,
/// which fields exist) and the team names as this observer sees them.
struct SeeTextStyle {
  int version = 19;
  /// [left, right]. The observer's own team under its real name; the other team under
  /// fixed_teamname_l/r when that is set.
  std::array<std::string, 2> team_names{"Left", "Right"};
};

/// The style of player `slot`'s see messages in this simulator.
SeeTextStyle see_text_style(const Simulator& sim, int slot);

/// `(see T OBJ...)`. Numbers print as a default C++ stream does (6 significant digits, `-0`
/// for a negative zero).
std::string format_see(const See& see, const SeeTextStyle& style);
/// Appends the text of `see` to `out` (no allocation beyond growing `out`).
void append_see(std::string& out, const See& see, const SeeTextStyle& style);
/// One entry, e.g. `((p "Left" 2) 11 27 0 0 0 0)`.
std::string format_see_object(const SeenObject& object, const SeeTextStyle& style);

/// Malformed see text. what() is "see text: at N: detail"; position() is N, a byte offset.
class SeeParseError : public std::runtime_error {
 public:
  SeeParseError(std::size_t position, const std::string& detail);
  std::size_t position() const { return position_; }

 private:
  std::size_t position_;
};

/// Reads `(see T OBJ...)` back into a See. Close flags and goals ((F), (G)) get id -1: the text
/// does not say which landmark they are. Team names are matched against `style.team_names`.
See parse_see(std::string_view text, const SeeTextStyle& style);

}  // namespace sim
