// Server and player parameters with rcss names and rcssserver 19.0.0 defaults.
#pragma once
#include <string>

#include "sim/params_list.hpp"

namespace sim {

/// server:: parameters (server.conf). Field names are the rcss names.
struct ServerParams {
#define PITCH_FIELD(type, name, value) type name = value;
  PITCH_SERVER_PARAMS(PITCH_FIELD)
#undef PITCH_FIELD

  /// Half length in cycles: (int)(half_time*1000/(simulator_step/slow_down_factor) + 0.5).
  int half_time_cycles() const;
  /// Extra half length in cycles, same conversion.
  int extra_half_time_cycles() const;
};

/// player:: parameters (player.conf).
struct PlayerParams {
#define PITCH_FIELD(type, name, value) type name = value;
  PITCH_PLAYER_PARAMS(PITCH_FIELD)
#undef PITCH_FIELD
};

/// Both parameter sets, as one rcssserver instance holds them.
struct Params {
  ServerParams server;
  PlayerParams player;
};

}  // namespace sim
