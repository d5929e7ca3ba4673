// Match state files (sim/state_file, `pitch match --from-state FILE`): one `key value` line per
// member. A bad file must give a StateFileError naming file, line and key; nothing else may escape.
#include <string>

#include "sim/state_file.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)sim::parse_match_state(std::string(pitch::fuzz::text_of(data, size)), "fuzz.state");
  } catch (const sim::StateFileError&) {
  }
  return 0;
}
