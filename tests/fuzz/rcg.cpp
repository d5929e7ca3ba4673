// The rcg reader (sim/log/rcg_reader): a v5/v6 text game log, then the conversions the tools
// apply to what it read (parameters, player types, the world of each frame). A bad log must
// give an RcgError naming the file and line; nothing else may escape.
#include <algorithm>
#include <string>

#include "sim/log/rcg_reader.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(pitch::fuzz::text_of(data, size));
  try {
    const sim::RcgLog log = sim::parse_rcg(text, "fuzz.rcg");
    const sim::Params params = sim::params_from_log(log);
    (void)sim::player_types_from_log(log);
    const std::size_t frames = std::min<std::size_t>(log.frames.size(), 4);
    for (std::size_t i = 0; i < frames; ++i) (void)sim::world_from_frame(log.frames[i], params);
  } catch (const sim::RcgError& e) {
    pitch::fuzz::require(e.file() == "fuzz.rcg", "an rcg error names the log");
  }
  return 0;
}
