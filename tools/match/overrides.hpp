// The rcss-style parameter overrides of a command line: the arguments CLI11 did not
// recognise, shared by every command that plays matches.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace pitch {

/// Collects server::name=value, --server::name=value, -server::name=value (player:: too),
/// or the key and the value as two arguments, as "server::name=value". Throws
/// std::invalid_argument naming the offending argument for anything else.
std::vector<std::string> parameter_overrides(const std::vector<std::string>& extras);

}  // namespace pitch
