// Conformance replay of recorded rcssserver traces: the trace's trainer and player
// commands are replayed through sim::Simulator and every recorded state is compared with
// the simulated one, and the percepts built after each step (sim::Perception) are written as
// rcss text and compared with the sense_body and hear messages the clients received, and every
// recorded see message is compared with ours (tools/conform/conform_see.hpp). One
// result row per segment; noise-on traces are compared per field with a two-sample
// Kolmogorov–Smirnov test over their repetitions.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "tools/conform/conform_see.hpp"
#include "tools/conform/conform_trace.hpp"
#include "tools/conform/ks_test.hpp"

namespace pitch::conform {

struct Options {
  double tolerance = 1e-9;     ///< positions, velocities, angles (deg) and stamina terms
  double alpha = 0.01;         ///< KS significance level for noise-on traces
  /// Noise-on traces: the physics stream is reseeded at the start of repetition k with
  /// seed noise_seed + k, so every run gives the same samples.
  std::uint64_t noise_seed = 0x7069746368ull;  // "pitch"
  /// The traces were recorded by a server that had read its own server.conf (every start
  /// after the first one that wrote it): the header's parameters are replayed as rcssserver's
  /// conf reader holds them (sim::as_read_from_conf: 0.94 -> 0.9400000000000001), type 0
  /// derived from those. tests/data/rcss/collisions.jsonl is such a trace.
  bool params_from_conf = false;
};

/// The largest or first error of a segment, for the report.
struct FieldError {
  std::string field;    ///< "ball.vx", "l1.stamina", "l1.state", "playmode", ...
  int round = -1;       ///< the recorded row compared
  std::string sim;      ///< simulated value, as text
  std::string rec;      ///< recorded value, as text
  double error = 0.0;   ///< |sim - rec| (0 for discrete fields)
  bool set() const { return round >= 0; }
};

/// One deterministic segment (noise-off traces).
struct SegmentResult {
  std::string segment;
  int cycles = 0;               ///< recorded rows compared
  double pos = 0, vel = 0, angle = 0, stamina = 0, effort = 0, recovery = 0, capacity = 0;
  int mode_mismatches = 0;      ///< rows whose playmode, score or time differ
  int state_mismatches = 0;     ///< (row, player) pairs whose state bits, counters, view, focus or type differ
  int messages = 0;             ///< sense_body and hear messages compared with the recorded `received`
  int message_mismatches = 0;   ///< of those, the ones whose text differs (or that only one side has)
  FieldError first_message;     ///< the first differing message: "l1.sense_body", "l2.hear"
  int sense_body_messages = 0, sense_body_mismatches = 0;  ///< the split of messages by kind
  int hear_messages = 0, hear_mismatches = 0;
  SeeTally see;                 ///< see messages compared (traces with recorded.see)
  FieldError first_see;         ///< the first wrong see: field "l1.see: distance (entry 3)"
  FieldError worst;             ///< largest continuous error over tolerance (else empty)
  FieldError first;             ///< first field over tolerance or mismatching, in replay order
  std::string note;
  bool pass = true;
};

/// One KS-tested field of a noise-on trace (e.g. l1.x at the end of each repetition).
struct NoiseFieldResult {
  std::string field;            ///< "l1.x@final", "ball.vx@+1"
  std::vector<double> recorded, simulated;
  KsResult ks;
  bool pass = true;
};

/// Everything about one trace file.
struct FileResult {
  std::string path;
  std::string scenario;
  bool noise = false;
  std::vector<std::string> warnings;
  std::vector<SegmentResult> segments;      ///< noise-off traces
  std::vector<NoiseFieldResult> noise_fields;  ///< noise-on traces
  /// Noise-on traces: the deterministic parts still compared exactly over every rep
  /// (stamina terms, state bits, counters, play mode).
  SegmentResult noise_deterministic;
  std::string note;
  bool pass() const;
};

/// Replays one trace and compares it (see the .cpp for the rules).
FileResult replay_trace(const Trace& trace, const Options& options);

/// The .jsonl files under `path` (sorted by name), or `path` itself when it is a file.
/// Throws TraceError when the path does not exist or holds no .jsonl file.
std::vector<std::string> trace_files(const std::string& path);

/// The aligned text report (all rows, or only failing ones).
void print_table(std::ostream& out, const std::vector<FileResult>& results, bool failures_only);
/// The machine-readable report.
nlohmann::json results_json(const std::vector<FileResult>& results);

/// The whole command: reads every trace under `paths`, replays the readable ones, prints
/// the table (or JSON) to `out` and errors to `err`. Returns kExitOk, kExitFail when a row
/// fails, or kExitBadInput when a path or trace could not be read (that wins).
int run_conform(const std::vector<std::string>& paths, const Options& options, bool json, bool failures_only,
                std::ostream& out, std::ostream& err);

}  // namespace pitch::conform
