#include "sim/param_table.hpp"

#include <array>
#include <charconv>
#include <type_traits>

namespace sim {
namespace {

template <class T>
constexpr ParamKind kind_of() {
  if constexpr (std::is_same_v<T, int>) return ParamKind::Int;
  else if constexpr (std::is_same_v<T, double>) return ParamKind::Double;
  else if constexpr (std::is_same_v<T, bool>) return ParamKind::Bool;
  else {
    static_assert(std::is_same_v<T, std::string>, "a parameter must be int, double, bool or std::string");
    return ParamKind::String;
  }
}

// One row per X-macro entry; the lambdas take the field's address so the table
// needs no per-type member-pointer plumbing.
#define PITCH_SERVER_ROW(type, name, value)                                  \
  ParamInfo{ParamSection::Server, #name, kind_of<type>(),                    \
            [](Params& p) -> ParamRef { return &p.server.name; },            \
            [](const Params& p) -> ParamConstRef { return &p.server.name; }},
#define PITCH_PLAYER_ROW(type, name, value)                                  \
  ParamInfo{ParamSection::Player, #name, kind_of<type>(),                    \
            [](Params& p) -> ParamRef { return &p.player.name; },            \
            [](const Params& p) -> ParamConstRef { return &p.player.name; }},

const auto kTable = std::to_array<ParamInfo>({
    PITCH_SERVER_PARAMS(PITCH_SERVER_ROW) PITCH_PLAYER_PARAMS(PITCH_PLAYER_ROW)});

#undef PITCH_SERVER_ROW
#undef PITCH_PLAYER_ROW

std::string format_double(double v) {
  // Shortest text that reads back to the same double, independent of the locale;
  // plain decimals (0.0008, not 8e-04) unless that gets long.
  char buf[512];
  const auto fixed = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  if (fixed.ec == std::errc() && fixed.ptr - buf <= 24) return std::string(buf, fixed.ptr);
  const auto shortest = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, shortest.ptr);
}

std::string quote(const std::string& s) {
  // rcss writes strings in single quotes; fall back to double quotes when the
  // text itself holds a single quote (there is no escape syntax).
  const char q = s.find('\'') == std::string::npos ? '\'' : '"';
  return std::string(1, q) + s + std::string(1, q);
}

}  // namespace

std::string ParamInfo::key() const {
  std::string k(section_name(section));
  k += "::";
  k += name;
  return k;
}

std::string_view section_name(ParamSection section) {
  return section == ParamSection::Server ? "server" : "player";
}

std::string_view kind_description(ParamKind kind) {
  switch (kind) {
    case ParamKind::Int: return "an integer";
    case ParamKind::Double: return "a number";
    case ParamKind::Bool: return "a boolean";
    case ParamKind::String: return "a string";
  }
  return "a value";
}

std::span<const ParamInfo> param_table() { return kTable; }

const ParamInfo* find_param(ParamSection section, std::string_view name) {
  for (const ParamInfo& info : kTable) {
    if (info.section == section && info.name == name) return &info;
  }
  return nullptr;
}

const ParamInfo* find_param(std::string_view key) {
  const auto sep = key.find("::");
  if (sep == std::string_view::npos) return nullptr;
  const std::string_view section = key.substr(0, sep);
  const std::string_view name = key.substr(sep + 2);
  if (section == "server") return find_param(ParamSection::Server, name);
  if (section == "player") return find_param(ParamSection::Player, name);
  return nullptr;
}

double param_as_double(const Params& params, const ParamInfo& info) {
  return std::visit(
      [](auto* field) -> double {
        using T = std::remove_cvref_t<decltype(*field)>;
        if constexpr (std::is_same_v<T, std::string>) return 0.0;
        else return static_cast<double>(*field);
      },
      info.cref(params));
}

std::string format_param_value(const Params& params, const ParamInfo& info) {
  return std::visit(
      [](auto* field) -> std::string {
        using T = std::remove_cvref_t<decltype(*field)>;
        if constexpr (std::is_same_v<T, int>) return std::to_string(*field);
        else if constexpr (std::is_same_v<T, double>) return format_double(*field);
        else if constexpr (std::is_same_v<T, bool>) return *field ? "true" : "false";
        else return quote(*field);
      },
      info.cref(params));
}

bool param_equal(const Params& a, const Params& b, const ParamInfo& info) {
  const ParamConstRef ref_b = info.cref(b);
  return std::visit([&](auto* field_a) { return *field_a == *std::get<decltype(field_a)>(ref_b); },
                    info.cref(a));
}

}  // namespace sim
