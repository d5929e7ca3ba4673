// The exit codes every pitch command and the libraries behind them share.
#pragma once

namespace pitch {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFail = 1;       ///< the command ran and found a failure (e.g. a FAIL row)
inline constexpr int kExitBadInput = 2;   ///< bad config, argument, log or result file

}  // namespace pitch
