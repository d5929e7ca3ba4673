// Values of command-line options parsed by pitch itself: --cycles A:B[:STEP], --size WxH,
// --at 1500,3000, --shard K/N, --left-types/--right-types. The first byte picks the parser.
// Each value parses or is refused with its documented error; nothing else may escape.
#include <stdexcept>
#include <string>

#include "tests/fuzz/fuzz_common.hpp"
#include "tools/batch/batch_row.hpp"
#include "tools/match/match.hpp"
#include "tools/render_jobs/render_args.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [choice, view] = pitch::fuzz::select(data, size);
  const std::string text(view);
  try {
    switch (choice % 5) {
      case 0: (void)pitch::parse_cycles(text); break;
      case 1: (void)pitch::parse_size(text); break;
      case 2: (void)pitch::parse_cycle_list(text, "--at"); break;
      case 3:
        try {
          (void)pitch::parse_shard(text);
        } catch (const std::invalid_argument&) {
        }
        break;
      default: (void)pitch::parse_team_types(text, "--left-types"); break;
    }
  } catch (const pitch::RenderInputError&) {
  } catch (const pitch::MatchInputError&) {
  }
  return 0;
}
