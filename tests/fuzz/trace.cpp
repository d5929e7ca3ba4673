// Conformance traces (tools/conform/conform_trace): recorded rcssserver runs as JSON Lines,
// checked field by field, including the player and trainer commands they hold. A bad trace
// must give a TraceError naming file and line; nothing else may escape.
#include <string>

#include "tests/fuzz/fuzz_common.hpp"
#include "tools/conform/conform_trace.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)pitch::conform::parse_trace(std::string(pitch::fuzz::text_of(data, size)), "fuzz.jsonl");
  } catch (const pitch::conform::TraceError& e) {
    pitch::fuzz::require(e.file() == "fuzz.jsonl", "a trace error names the trace");
  }
  return 0;
}
