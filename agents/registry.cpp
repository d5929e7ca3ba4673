#include "agents/registry.hpp"

#include <algorithm>
#include <functional>
#include <utility>

#include "agents/chaser/chaser_team.hpp"
#include "agents/maxq/maxq_options.hpp"
#include "agents/maxq/maxq_team.hpp"
#include "agents/rules/rules_team.hpp"

namespace agents {
namespace {

/// Makes a team from the options after the ':' of its name (empty: none given); throws
/// std::invalid_argument for options it does not take.
using Factory = std::function<std::unique_ptr<Team>(std::string_view options)>;

template <class T>
Factory without_options() {
  return [](std::string_view options) -> std::unique_ptr<Team> {
    if (!options.empty()) throw std::invalid_argument("this team takes no options");
    return std::make_unique<T>();
  };
}

// One row per team. A vector, not a map, keeps the listing order fixed and obvious.
const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> rows = {
      {"chaser", without_options<chaser::ChaserTeam>()},
      {"maxq", [](std::string_view options) -> std::unique_ptr<Team> {
         return std::make_unique<maxq::MaxqTeam>(maxq::parse_maxq_options(options));
       }},
      {"rules", without_options<rules::RulesTeam>()},
  };
  return rows;
}

}  // namespace

std::vector<std::string> team_names() {
  std::vector<std::string> names;
  for (const auto& row : registry()) names.push_back(row.first);
  std::sort(names.begin(), names.end());
  return names;
}

std::unique_ptr<Team> make_team(std::string_view spec) {
  const std::size_t colon = spec.find(':');
  const std::string_view name = spec.substr(0, colon);
  const std::string_view options = colon == std::string_view::npos ? std::string_view{} : spec.substr(colon + 1);
  for (const auto& row : registry()) {
    if (row.first != name) continue;
    if (colon != std::string_view::npos && options.empty())
      throw UnknownTeam("team '" + std::string(spec) + "': no options after ':'");
    try {
      return row.second(options);
    } catch (const std::invalid_argument& e) {
      throw UnknownTeam("team '" + std::string(spec) + "': " + e.what());
    }
  }
  std::string known;
  for (const auto& n : team_names()) known += (known.empty() ? "" : ", ") + n;
  throw UnknownTeam("unknown team '" + std::string(name) + "' (known teams: " + known + ")");
}

}  // namespace agents
