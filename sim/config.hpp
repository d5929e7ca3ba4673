// Reading parameters: rcss-syntax conf files (server.conf, player.conf),
// command-line overrides (--server::name=value), and the range checks that keep
// a bad value from breaking the simulation. Every failure is a ConfigError that
// names the file, line and key.
//
// Conf syntax, one assignment per line:
//   server::ball_decay = 0.94        (':' is accepted in place of '=')
//   player::random_seed = -1
//   server::game_log_dir = './'      (strings in '...' or "..."; bare words too)
//   server::use_offside = true       (true/false, on/off, 1/0)
//   # comment, // comment, blank lines; a comment may also follow a value
// In a file named server.conf or player.conf the prefix may be left out.
// `server::version` / `player::version` are accepted and ignored (rcss writes them).
#pragma once
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/params.hpp"

namespace sim {

/// The source name used for command-line overrides.
inline constexpr std::string_view kCommandLineSource = "command line";

/// A bad configuration: what() is one line, "file:line: key: detail"
/// (line left out when 0, key left out when empty).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string key, std::string detail);

  const std::string& file() const { return file_; }    ///< path, "command line", or empty
  int line() const { return line_; }                    ///< 1-based; 0 when not from a file line
  const std::string& key() const { return key_; }      ///< "server::ball_decay", or empty
  const std::string& detail() const { return detail_; }  ///< the message after the key

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string detail_;
};

/// Where a value came from: a file and line, or the command line (line 0).
struct ParamOrigin {
  std::string file;
  int line = 0;
  int order = 0;  ///< increases with every assignment, so the latest one is known
};

/// The origin of each value that was set, by key ("server::ball_decay").
/// A key that is absent still holds its compiled-in default.
class ParamOrigins {
 public:
  void record(const std::string& key, std::string file, int line);
  /// nullptr when the key was never set.
  const ParamOrigin* find(std::string_view key) const;
  std::size_t size() const { return by_key_.size(); }

 private:
  std::map<std::string, ParamOrigin, std::less<>> by_key_;
  int next_order_ = 0;
};

/// Applies every assignment of a conf file to `params`. Throws ConfigError on an
/// unreadable file, a malformed line, an unknown key, a value of the wrong type or
/// a value out of its range. Pair checks (minpower <= maxpower, ...) are left to validate().
void load_conf_file(Params& params, const std::string& path, ParamOrigins* origins = nullptr);

/// The same for conf text held in memory; `path` names it in errors and, when it ends in
/// server.conf or player.conf, implies the section of unprefixed keys (as for a file).
void parse_conf_text(Params& params, std::string_view text, const std::string& path,
                     ParamOrigins* origins = nullptr);

/// Applies one override "server::name=value" or "--server::name=value" (also player::).
/// Errors are ConfigErrors from the source "command line", line 0.
void apply_override(Params& params, std::string_view arg, ParamOrigins* origins = nullptr);

/// Defaults, then config_dir/server.conf and config_dir/player.conf when they exist,
/// then the overrides in order, then validate(). An empty config_dir reads no files;
/// a config_dir that does not exist, or a file that exists but cannot be read, is an error.
/// When `origins_out` is given it receives where every non-default value came from.
Params load_params(const std::string& config_dir, const std::vector<std::string>& overrides,
                   ParamOrigins* origins_out = nullptr);

/// Range checks on every value whose bad value would break the simulation (sizes > 0,
/// decays and probabilities in [0,1], simulator_step > 0, player_types >= 1, min <= max
/// pairs, ...). The error names the key and, when `origins` knows it, the file and line
/// the value came from. Throws ConfigError.
void validate(const Params& params, const ParamOrigins* origins = nullptr);

}  // namespace sim
