#include "agents/registry.hpp"

#include <algorithm>
#include <functional>
#include <utility>

#include "agents/chaser/chaser_team.hpp"
#include "agents/rules/rules_team.hpp"

namespace agents {
namespace {

using Factory = std::function<std::unique_ptr<Team>()>;

// One row per team. A vector, not a map, keeps the listing order fixed and obvious.
const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> rows = {
      {"chaser", [] { return std::make_unique<chaser::ChaserTeam>(); }},
      {"rules", [] { return std::make_unique<rules::RulesTeam>(); }},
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

std::unique_ptr<Team> make_team(std::string_view name) {
  for (const auto& row : registry())
    if (row.first == name) return row.second();
  std::string known;
  for (const auto& n : team_names()) known += (known.empty() ? "" : ", ") + n;
  throw UnknownTeam("unknown team '" + std::string(name) + "' (known teams: " + known + ")");
}

}  // namespace agents
