// The see messages of a recorded trace (header recorded.see) against ours. The trace's trainer
// and player commands drive a Simulator as the conformance replay does, and every recorded see
// is compared with the one built at the same moment:
//  * the schedule: which rounds carry a see, and (classic mode) whether it came before the
//    cycle's commands or after them. A player's counter phase (and, classic, the phase of the
//    cycle in the 37.5 ms grid) depends on warm-up cycles before round 0; it is derived from the
//    first recorded sees and then has to reproduce every later one;
//  * every entry: exactly the same text, or, where the server draws at random (change terms,
//    team name, number), one of the other allowed forms with identical deterministic fields.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "tools/conform/conform_trace.hpp"

namespace pitch::conform {

/// Counts over a set of compared see messages.
struct SeeTally {
  int messages = 0, messages_exact = 0, messages_random_only = 0, messages_bad = 0;
  int entries = 0, entries_exact = 0, entries_random = 0, entries_bad = 0;
  int entries_deterministic = 0, entries_deterministic_exact = 0;  ///< entries without any random part
  /// The allowed random forms seen (entries that differ from ours only there): change terms,
  /// team name, or player number present on one side and absent on the other.
  int form_change = 0, form_team = 0, form_unum = 0;
  /// Of those, the ones where the recorded entry is the one without the part (else ours is).
  int form_change_rcss_dropped = 0, form_team_rcss_dropped = 0, form_unum_rcss_dropped = 0;
  /// The random choices (an entry part kept with probability 1 - P, 0 < P < 1): how many were
  /// expected to be kept, their variance, and how many rcss and we kept.
  double kept_expected = 0.0, kept_variance = 0.0;
  int kept_rcss = 0, kept_ours = 0, random_choices = 0;

  void add(const SeeTally& o);
};

/// One compared see message (or one schedule slot where ours and the recording disagree).
struct SeeMessageResult {
  int round = 0;        ///< the row whose `received` holds it
  std::size_t player = 0;  ///< TracePlayer index
  SeeTally tally;       ///< this message's counts (messages == 1)
  std::string why;      ///< wrong: the first difference ("distance", "see schedule", ...)
  std::string ours, rec;  ///< wrong: the first differing entry (or the whole message)
};

/// One player's schedule: how many sees the recording holds, the phase we derived.
struct SeePlayerInfo {
  int sees = 0;
  int phase_counter = 0, phase_grid = 0;
  int phase_from = 0;   ///< recorded sees used to derive the phase
  bool schedule_ok = true;
};

struct SeeReport {
  std::vector<SeeMessageResult> messages;  ///< in player, then replay order
  std::vector<SeePlayerInfo> players;      ///< by TracePlayer index
  SeeTally total;
  int schedule_sees = 0;                   ///< recorded see messages in all
  bool schedule_ok = true;
};

/// Replays `trace` and compares every recorded see. `see_seed` seeds our random choices (they
/// only decide between allowed forms). Throws TraceError for an unreadable trace file.
SeeReport compare_sees(const Trace& trace, std::uint64_t see_seed = 20240101);

}  // namespace pitch::conform
