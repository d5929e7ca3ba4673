// The parameter name table: every server:: and player:: parameter by its rcss name,
// with its kind and a way to reach its field. Generated from the X-macro lists in
// params_list.hpp, so it always matches the Params structs.
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "sim/params.hpp"

namespace sim {

/// Which parameter file (and name prefix) a parameter belongs to.
enum class ParamSection { Server, Player };

/// The value type of a parameter as it is written in a conf file.
enum class ParamKind { Int, Double, Bool, String };

/// A writable reference to one field of a Params.
using ParamRef = std::variant<int*, double*, bool*, std::string*>;
/// A read-only reference to one field of a Params.
using ParamConstRef = std::variant<const int*, const double*, const bool*, const std::string*>;

/// One row of the name table.
struct ParamInfo {
  ParamSection section;
  std::string_view name;  ///< rcss name without prefix, e.g. "ball_decay"
  ParamKind kind;
  ParamRef (*ref)(Params&);               ///< the field in a Params
  ParamConstRef (*cref)(const Params&);   ///< the same field, read-only

  /// "server::ball_decay" / "player::pt_max".
  std::string key() const;
};

/// "server" or "player".
std::string_view section_name(ParamSection section);

/// "an integer", "a number", "a boolean", "a string" (for messages).
std::string_view kind_description(ParamKind kind);

/// Every parameter: the server:: rows then the player:: rows, each in params_list.hpp order.
std::span<const ParamInfo> param_table();

/// The row for section::name, or nullptr when there is no such parameter.
const ParamInfo* find_param(ParamSection section, std::string_view name);

/// The row for a full key "server::name" / "player::name", or nullptr.
const ParamInfo* find_param(std::string_view key);

/// The value as a double: ints and bools converted, strings give 0 (for range checks).
double param_as_double(const Params& params, const ParamInfo& info);

/// The value in conf-file syntax: 0.94, 3, true, 'text'.
std::string format_param_value(const Params& params, const ParamInfo& info);

/// True when both Params hold the same value for this parameter (doubles compared exactly).
bool param_equal(const Params& a, const Params& b, const ParamInfo& info);

}  // namespace sim
