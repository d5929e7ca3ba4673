#include "tools/render_jobs/render_args.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace pitch {
namespace {

// A non-negative decimal integer filling the whole text, or -1 (-2: digits only, but above
// 2147483647, the largest cycle or pixel count an int holds).
long long whole_number(const std::string& s) {
  if (s.empty()) return -1;
  if (s.find_first_not_of("0123456789") != std::string::npos) return -1;
  const std::size_t first = std::min(s.find_first_not_of('0'), s.size());
  if (s.size() - first > 10) return -2;
  long long v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size() || v < 0) return -1;
  return v > 2147483647LL ? -2 : v;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = text.find(sep, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

}  // namespace

CycleRange parse_cycles(const std::string& text) {
  const std::string what = "--cycles '" + text + "': ";
  const std::vector<std::string> parts = split(text, ':');
  if (parts.size() < 2 || parts.size() > 3)
    throw RenderInputError(what + "expected A:B or A:B:STEP (first cycle, last cycle, step), e.g. 100:400:10");
  const char* names[] = {"first cycle", "last cycle", "step"};
  long long v[3] = {0, 0, 1};
  for (std::size_t i = 0; i < parts.size(); ++i) {
    v[i] = whole_number(parts[i]);
    if (v[i] == -2)
      throw RenderInputError(what + "the " + names[i] + " '" + parts[i] + "' is above 2147483647");
    if (v[i] < 0)
      throw RenderInputError(what + "the " + names[i] + " '" + parts[i] +
                             "' is not a non-negative whole number (expected A:B[:STEP], e.g. 100:400:10)");
  }
  if (v[0] > v[1])
    throw RenderInputError(what + "the first cycle " + std::to_string(v[0]) + " is after the last cycle " +
                           std::to_string(v[1]));
  if (v[2] < 1) throw RenderInputError(what + "the step must be at least 1");
  return CycleRange{static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2])};
}

FrameSize parse_size(const std::string& text, const std::string& option) {
  const std::string what = option + " '" + text + "': ";
  const std::size_t x = text.find('x');
  if (x == std::string::npos || text.find('x', x + 1) != std::string::npos)
    throw RenderInputError(what + "expected WIDTHxHEIGHT in pixels, e.g. 1280x832");
  const long long w = whole_number(text.substr(0, x));
  const long long h = whole_number(text.substr(x + 1));
  if (w < 0 || h < 0) throw RenderInputError(what + "expected WIDTHxHEIGHT in pixels, e.g. 1280x832");
  const auto check = [&](long long v, const char* side) {
    if (v < kMinFrameSide || v > kMaxFrameSide)
      throw RenderInputError(what + "the " + side + " " + std::to_string(v) + " is outside " +
                             std::to_string(kMinFrameSide) + ".." + std::to_string(kMaxFrameSide) + " pixels");
  };
  check(w, "width");
  check(h, "height");
  return FrameSize{static_cast<int>(w), static_cast<int>(h)};
}

std::vector<int> parse_cycle_list(const std::string& text, const std::string& option) {
  std::vector<int> out;
  for (const std::string& part : split(text, ',')) {
    const long long v = whole_number(part);
    if (v == -2) throw RenderInputError(option + " '" + text + "': '" + part + "' is above 2147483647");
    if (v < 0)
      throw RenderInputError(option + " '" + text + "': '" + part +
                             "' is not a cycle (expected non-negative whole numbers separated by commas, e.g. 1500,3000)");
    out.push_back(static_cast<int>(v));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

int digits_for(int n, int minimum) {
  int d = 1;
  for (int v = n; v >= 10; v /= 10) ++d;
  return std::max(d, minimum);
}

std::string frame_file_name(int time, int stoppage, int stoppage_digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frame-%06d-%0*d.png", time, stoppage_digits, stoppage);
  return buf;
}

}  // namespace pitch
