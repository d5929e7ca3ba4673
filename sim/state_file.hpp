// A match state as a text file: `tools/pitch match --save-state FILE --save-at CYCLE` writes
// one, `--from-state FILE` plays on from it (scenario starts, bug reports).
//
// The file is one `key value` line per member, in the order sim/state_visit.hpp walks them:
// first the model (every server:: and player:: parameter, the player types, the simulator
// options), then the match options, then the match state itself. Numbers are written so that
// they read back bit for bit (doubles with 17 significant digits), strings in double quotes.
// A value may be edited; the keys and their order may not (vector sizes are keys too, and
// the elements follow them).
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sim/match.hpp"

namespace sim {

/// A state file that cannot be read or written; the message names the file, line and key.
class StateFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A match read back from a state file.
struct SavedMatch {
  std::uint64_t seed = 0;  ///< the match seed (the agents of a resumed match are seeded from it)
  Match match;
};

/// The whole file text of `match` (taken between a step and its sensing: !match.sensed()).
std::string format_match_state(const Match& match, std::uint64_t seed);

/// Parses a state file's text; `name` is used in messages. Throws StateFileError.
SavedMatch parse_match_state(const std::string& text, const std::string& name);

/// Writes the state to `path` (through a temporary file renamed over it, so an existing
/// file is never left half written; a path that exists and is not a regular file is refused).
void write_match_state(const std::string& path, const Match& match, std::uint64_t seed);

/// Reads a state file. Throws StateFileError.
SavedMatch read_match_state(const std::string& path);

}  // namespace sim
