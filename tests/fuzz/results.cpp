// The batch results reader (tools/batch/batch_row) that `pitch merge`, `pitch report` and
// `pitch batch --resume` use: a run header line, then one JSON row per match. A bad file must
// give a ResultFileError naming file and line; nothing else may escape. The first byte says
// whether a cut-off last line is allowed (--resume) or an error (merge, report).
#include <string>

#include "tests/fuzz/fuzz_common.hpp"
#include "tools/batch/batch_row.hpp"

using pitch::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [choice, text] = pitch::fuzz::select(data, size);
  try {
    const pitch::ResultsFile file = pitch::parse_results(std::string(text), "fuzz.jsonl", (choice & 1) != 0);
    require(file.complete_bytes <= text.size(), "complete bytes lie inside the file");
    require(file.rows.size() == file.row_lines.size(), "every row has its line");
  } catch (const pitch::ResultFileError& e) {
    require(std::string_view(e.what()).starts_with("fuzz.jsonl:"), "a results error names the file");
  }
  return 0;
}
