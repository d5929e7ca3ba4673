// Decimal numbers as rcssserver's conf reader turns them into doubles. Its server.conf,
// player.conf and command-line values (`server::ball_decay=0.94`) go through one grammar,
// whose real-number rule builds the value from its parts instead of rounding the decimal:
//   integer digits -> n;  fraction digits "d1..dk" -> f = (d1..dk as an integer) * 10^-k;
//   value = n + f (n - f when negative);  an exponent e multiplies it by 10^e.
// So "0.94" becomes 94 * 0.01 = 0.9400000000000001 and "0.3" becomes 3 * 0.1 =
// 0.30000000000000004, one unit in the last place above the nearest double, while "0.006",
// "0.4" and integers come out as the nearest double. Evidence (tests/data/rcss/collisions.jsonl,
// recorded by a server that had read its server.conf): a ball moved with (move (ball) 4.3 0 0
// 1.5 0) had vx 1.4100000000000001 one cycle later, which is 1.5 * 0.9400000000000001
// (1.5 * 0.94 is 1.41), and two players set apart at an angle end (sa + sb)/2 + EPS from their
// midpoint only with player_size 0.30000000000000004 (spec §6.2).
#pragma once
#include <optional>
#include <string_view>

#include "sim/params.hpp"

namespace sim {

/// The value rcssserver's conf reader gives `text`, when `text` is a real number in its
/// grammar: [sign] digits [. digits] [(e|E) [sign] digits], with a point or an exponent
/// (digits may be empty on one side of the point, not both). nullopt otherwise (integers
/// included: those are read exactly, as from_chars reads them).
std::optional<double> rcss_conf_real(std::string_view text);

/// `params` as rcssserver holds them after reading back a conf file it wrote itself: each
/// double parameter printed as the server prints it (6 significant digits, %g), then read
/// with rcss_conf_real. (rcssserver writes server.conf when it finds none and then runs on its
/// compiled defaults; every later start reads the file.)
/// Used to replay traces recorded by a server that had read its server.conf.
Params as_read_from_conf(const Params& params);

}  // namespace sim
