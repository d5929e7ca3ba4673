#include "tools/match/overrides.hpp"

namespace pitch {
namespace {

bool is_param_key(const std::string& s) { return s.rfind("server::", 0) == 0 || s.rfind("player::", 0) == 0; }

// An argument as an error shows it: a long one by its start and length.
std::string shown(const std::string& s) {
  if (s.size() <= 60) return s;
  return s.substr(0, 60) + "... (" + std::to_string(s.size()) + " characters)";
}

}  // namespace

std::vector<std::string> parameter_overrides(const std::vector<std::string>& extras) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < extras.size(); ++i) {
    std::string arg = extras[i];
    std::size_t dashes = 0;
    while (dashes < arg.size() && dashes < 2 && arg[dashes] == '-') ++dashes;
    arg.erase(0, dashes);
    if (!is_param_key(arg))
      throw std::invalid_argument("unexpected argument '" + shown(extras[i]) +
                                  "' (expected server::name=value or player::name=value)");
    if (arg.find('=') == std::string::npos) {
      if (i + 1 >= extras.size()) throw std::invalid_argument("parameter '" + shown(extras[i]) + "' has no value");
      arg += "=" + extras[++i];
    }
    out.push_back(arg);
  }
  return out;
}

}  // namespace pitch
