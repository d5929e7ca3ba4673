// The arguments of the rendering commands (`pitch render`, `pitch match --frames`): the
// cycle range, the picture size, the snapshot list, and the frame file names that sort.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace pitch {

/// A bad rendering argument or option combination: the message names the option, the text
/// and what was expected; the command exits with kExitBadInput.
class RenderInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The cycles `--cycles A:B[:STEP]` selects: A, A+STEP, ... up to B (both ends included).
struct CycleRange {
  int first = 0;
  int last = 1 << 30;  ///< no upper bound by default
  int step = 1;
  bool contains(int time) const { return time >= first && time <= last && (time - first) % step == 0; }
  friend bool operator==(const CycleRange&, const CycleRange&) = default;
};

/// Parses "A:B" or "A:B:STEP" (A <= B, non-negative, STEP >= 1). Throws RenderInputError.
CycleRange parse_cycles(const std::string& text);

/// The picture size of `--size WxH`.
struct FrameSize {
  int width = 1280;
  int height = 832;
  friend bool operator==(const FrameSize&, const FrameSize&) = default;
};
inline constexpr int kMinFrameSide = 64;    ///< smaller pictures cannot show the pitch's lines
inline constexpr int kMaxFrameSide = 8192;  ///< the largest viewport software GL is sure to give

/// Parses "WxH" (each side in [kMinFrameSide, kMaxFrameSide]); `option` names the option
/// in messages. Throws RenderInputError.
FrameSize parse_size(const std::string& text, const std::string& option = "--size");

/// Parses a comma-separated list of cycles ("1500,3000"), sorted and without repeats;
/// `option` names the option in messages. Throws RenderInputError.
std::vector<int> parse_cycle_list(const std::string& text, const std::string& option);

/// "frame-000100-00.png": cycle and stoppage index (the n-th repeated show line of a cycle),
/// zero-padded to fixed widths so that names sort in play order under any collation
/// (byte order and the locale order `ls` and shell globs use). `stoppage_digits` is the
/// width of the stoppage field (2 unless a log repeats a cycle 100 times or more).
std::string frame_file_name(int time, int stoppage, int stoppage_digits = 2);

/// Digits needed to write `n` (at least `minimum`).
int digits_for(int n, int minimum);

}  // namespace pitch
