// Teams by name: the names `pitch match --left/--right` accept.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "agents/team.hpp"

namespace agents {

/// Thrown for a team name that no factory is registered under (what() lists the known names),
/// or for options the team does not take.
class UnknownTeam : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The registered team names, sorted.
std::vector<std::string> team_names();

/// Makes the team `spec` names: a registered name, optionally followed by ':' and the team's
/// options (`maxq:depth=3,nodes=64`). Throws UnknownTeam for an unknown name and for options
/// the team does not take (the message names the team and the option).
std::unique_ptr<Team> make_team(std::string_view spec);

}  // namespace agents
