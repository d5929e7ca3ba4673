// The rcss-style conf reader (sim/config: server.conf, player.conf, pitch's own .conf files,
// values through sim/conf_number) and the range checks after it. Bad text must give a
// ConfigError naming file, line and key; nothing else may escape.
#include <string>

#include "sim/config.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [choice, text] = pitch::fuzz::select(data, size);
  // The file name decides whether unprefixed keys are server:: or player:: ones.
  static const char* const kNames[] = {"server.conf", "player.conf", "configs/other.conf"};
  const std::string name = kNames[choice % 3];
  sim::Params params;
  sim::ParamOrigins origins;
  try {
    sim::parse_conf_text(params, text, name, &origins);
    sim::validate(params, &origins);
  } catch (const sim::ConfigError& e) {
    pitch::fuzz::require(e.file() == name, "a conf error names the file it was read from");
  }
  return 0;
}
