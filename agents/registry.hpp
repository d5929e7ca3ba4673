// Teams by name: the names `pitch match --left/--right` accept.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "agents/team.hpp"

namespace agents {

/// Thrown for a team name that no factory is registered under; what() lists the known names.
class UnknownTeam : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The registered team names, sorted.
std::vector<std::string> team_names();

/// Makes the team registered under `name`; throws UnknownTeam otherwise.
std::unique_ptr<Team> make_team(std::string_view name);

}  // namespace agents
