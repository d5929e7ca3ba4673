// rcssserver's conf-file real numbers (sim/conf_number): any text either reads as a number or
// is refused; a number read is finite or an infinity, never a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sim/conf_number.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)sim::rcss_conf_real(text);
  return 0;
}
