// Player command text (sim/text/command_text): "(dash 100 0)(turn_neck 30)". Anything parses
// or is refused with a message; every command parsed is written back as text that parses to
// one command written the same way.
#include <string>

#include "sim/command.hpp"
#include "tests/fuzz/fuzz_common.hpp"

using pitch::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sim::Commands commands;
  std::string error;
  const bool ok = sim::parse_commands(pitch::fuzz::text_of(data, size), commands, &error);
  require(ok || !error.empty(), "a refused command says why");
  for (const sim::Command& c : commands) {
    const std::string text = sim::format_command(c);
    sim::Commands again;
    std::string again_error;
    require(sim::parse_commands(text, again, &again_error), "a written command parses");
    require(again.size() == 1, "a written command parses as one command");
    require(sim::format_command(again[0]) == text, "a written command reads back the same");
  }
  return 0;
}
