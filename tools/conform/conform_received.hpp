// The `received` field of a trace's cycle rows (tests/data/rcss/README.md): the messages each
// client got before the round's (think), verbatim. read_trace leaves them out; this reads them
// from the same file once the trace itself has been read and checked.
#pragma once
#include <string>
#include <vector>

#include "tools/conform/conform_trace.hpp"

namespace pitch::conform {

/// One cycle row's messages.
struct ReceivedRow {
  bool recorded = false;                            ///< the row has a `received` object
  std::vector<std::vector<std::string>> by_player;  ///< by TracePlayer index, in arrival order
};

struct Received {
  bool sense_body_recorded = false;  ///< header recorded.sense_body: every row holds the sense_body
  std::vector<ReceivedRow> rows;     ///< by round (the same length as Trace::rounds)
};

/// Reads the `received` objects of `trace`'s file. The `trainer` entry is skipped; any other key
/// must be a player id of the header. Throws TraceError (file, line, key) for a malformed entry.
Received read_received(const Trace& trace);

}  // namespace pitch::conform
