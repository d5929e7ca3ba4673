// Command-line parameter overrides: the arguments CLI11 leaves over (tools/match/overrides),
// then each `server::name=value` applied (sim/config apply_override) and the whole checked.
// One argument per input line.
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/config.hpp"
#include "tests/fuzz/fuzz_common.hpp"
#include "tools/match/overrides.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = pitch::fuzz::text_of(data, size);
  std::vector<std::string> args;
  for (std::size_t pos = 0; pos <= text.size();) {
    const std::size_t nl = text.find('\n', pos);
    const std::size_t end = nl == std::string_view::npos ? text.size() : nl;
    args.emplace_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  std::vector<std::string> overrides;
  try {
    overrides = pitch::parameter_overrides(args);
  } catch (const std::invalid_argument&) {
    overrides = args;  // apply_override must refuse what the collector refused, with its own message
  }
  sim::Params params;
  sim::ParamOrigins origins;
  try {
    for (const std::string& arg : overrides) sim::apply_override(params, arg, &origins);
    sim::validate(params, &origins);
  } catch (const sim::ConfigError&) {
  }
  return 0;
}
