// Percept text (sim/text/percept_text, sim/text/see_text): sense_body and fullstate in the
// layout of a protocol version, hear, and see. The first byte picks the parser and version.
// Every message parses or is refused with a reason; nothing else may escape.
#include <string>

#include "sim/text/percept_text.hpp"
#include "sim/text/see_text.hpp"
#include "tests/fuzz/fuzz_common.hpp"

using pitch::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [choice, text] = pitch::fuzz::select(data, size);
  const int version = static_cast<int>(choice / 4 % 19) + 1;  // protocol versions 1..19
  std::string error;
  switch (choice % 4) {
    case 0: {
      sim::SenseBody s;
      if (!sim::parse_sense_body(text, s, &error, version)) require(!error.empty(), "sense_body refusal says why");
      break;
    }
    case 1: {
      sim::Hear h;
      if (!sim::parse_hear(text, h, &error)) require(!error.empty(), "hear refusal says why");
      break;
    }
    case 2: {
      sim::FullState f;
      if (!sim::parse_fullstate(text, f, &error, version)) require(!error.empty(), "fullstate refusal says why");
      break;
    }
    default: {
      sim::SeeTextStyle style;
      style.version = version;
      try {
        (void)sim::parse_see(text, style);
      } catch (const sim::SeeParseError& e) {
        require(e.position() <= text.size(), "a see error's offset lies inside the text");
      }
      break;
    }
  }
  return 0;
}
