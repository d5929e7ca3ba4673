// rcssserver's reading of decimal numbers in conf files and on the command line.
#include "sim/conf_number.hpp"

#include <cmath>
#include <cstdio>
#include <type_traits>
#include <variant>

#include "sim/param_table.hpp"

namespace sim {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

std::optional<double> rcss_conf_real(std::string_view text) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  // The integer part, accumulated digit by digit.
  double n = 0.0;
  std::size_t int_digits = 0;
  while (i < text.size() && is_digit(text[i])) {
    n = n * 10.0 + static_cast<double>(text[i++] - '0');
    ++int_digits;
  }
  if (negative) n = -n;
  bool point = false;
  std::size_t frac_digits = 0;
  if (i < text.size() && text[i] == '.') {
    point = true;
    ++i;
    double f = 0.0;
    while (i < text.size() && is_digit(text[i])) {
      f = f * 10.0 + static_cast<double>(text[i++] - '0');
      ++frac_digits;
    }
    if (frac_digits > 0) {
      // The fraction is scaled by a power of ten, not divided: 3 * 0.1 for "0.3".
      f = f * std::pow(10.0, -static_cast<double>(frac_digits));
      n = negative ? n - f : n + f;
    }
  }
  if (int_digits == 0 && frac_digits == 0) return std::nullopt;
  bool exponent = false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) exp_negative = text[i++] == '-';
    if (i >= text.size() || !is_digit(text[i])) return std::nullopt;
    int e = 0;
    while (i < text.size() && is_digit(text[i])) {
      if (e < 100000) e = e * 10 + (text[i] - '0');
      ++i;
    }
    n *= std::pow(10.0, static_cast<double>(exp_negative ? -e : e));
    exponent = true;
  }
  if (i != text.size() || (!point && !exponent)) return std::nullopt;
  return n;
}

Params as_read_from_conf(const Params& params) {
  Params out = params;
  for (const ParamInfo& info : param_table()) {
    std::visit(
        [](auto* field) {
          using T = std::remove_pointer_t<decltype(field)>;
          if constexpr (std::is_same_v<T, double>) {
            // The server writes its conf file with the stream's default format (6 significant
            // digits, as %g); an integral value prints without a point and is read exactly.
            char buf[64];
            std::snprintf(buf, sizeof buf, "%g", *field);
            if (const std::optional<double> v = rcss_conf_real(buf)) *field = *v;
          }
        },
        info.ref(out));
  }
  return out;
}

}  // namespace sim
