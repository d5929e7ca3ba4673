#include "agents/maxq/maxq_options.hpp"

#include <charconv>
#include <stdexcept>

namespace agents::maxq {
namespace {

int parse_int(std::string_view key, std::string_view value, int lo, int hi) {
  int v = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc{} || end != value.data() + value.size() || v < lo || v > hi)
    throw std::invalid_argument("option " + std::string(key) + "='" + std::string(value) + "': an integer in " +
                                std::to_string(lo) + ".." + std::to_string(hi) + " is expected");
  return v;
}

}  // namespace

MaxqOptions parse_maxq_options(std::string_view text) {
  MaxqOptions o;
  while (!text.empty()) {
    const std::size_t comma = text.find(',');
    const std::string_view item = text.substr(0, comma);
    text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    if (comma != std::string_view::npos && text.empty())
      throw std::invalid_argument("an option is missing after the last ','");
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0)
      throw std::invalid_argument("option '" + std::string(item) + "': key=value is expected");
    const std::string_view key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "depth") {
      o.depth = parse_int(key, value, 1, 4);
    } else if (key == "nodes") {
      o.nodes = parse_int(key, value, 1, 100000);
    } else if (key == "search") {
      if (value == "best-first") o.search = Search::BestFirst;
      else if (value == "maxq-op") o.search = Search::MaxqOp;
      else throw std::invalid_argument("option search='" + std::string(value) + "': best-first or maxq-op is expected");
    } else {
      throw std::invalid_argument("unknown option '" + std::string(key) + "' (the options: depth, nodes, search)");
    }
  }
  return o;
}

std::string to_string(const MaxqOptions& o) {
  return "depth=" + std::to_string(o.depth) + ",nodes=" + std::to_string(o.nodes) +
         ",search=" + (o.search == Search::BestFirst ? "best-first" : "maxq-op");
}

}  // namespace agents::maxq
