// The rcssserver text form of the sense_body, hear and fullstate percepts (spec §8.1, §8.8,
// §8.9), and parsers that read such text back into the structs. Numbers are written as a
// default C++ stream writes them (6 significant digits, no trailing zeros, "-0" for a negative
// zero). Formatting is for debugging, protocol work and the conformance replay: the simulator
// itself passes the structs around and never builds these strings.
#pragma once
#include <string>
#include <string_view>

#include "sim/percept.hpp"

namespace sim {

/// Appends a number as a default std::ostream writes a double: printf "%g" with precision 6.
void append_number(std::string& out, double v);
/// The number as a default std::ostream writes it.
std::string format_number(double v);

/// (sense_body T ...) in the layout of protocol `version` (v19 by default; older versions
/// drop fields as spec §8.1 lists, e.g. v14–17 have no change_focus and no focus_point).
std::string format_sense_body(const SenseBody& s, int version = 19);

/// One (hear ...) message in the v8+ forms: (hear T referee MSG), (hear T self "MSG"),
/// (hear T DIR our UNUM "MSG"), (hear T DIR opp "MSG"), the partial forms (hear T our UNUM)
/// and (hear T opp), (hear T coach "MSG") and (hear T online_coach_left|right "MSG"); a coach
/// message that starts with '(' is a CLang message and is written without quotes.
std::string format_hear(const Hear& h);

/// (change_player_type UNUM TYPE) for a teammate, (change_player_type UNUM) for an opponent.
std::string format_player_type_change(const PlayerTypeChange& c);

/// (fullstate T ...) in the layout of protocol `version` (v8 and later; spec §8.8).
std::string format_fullstate(const FullState& f, int version = 19);

/// Parse a message written by the formatter above (or received from rcssserver) back into the
/// struct. The layout must be exactly the one of `version`. On failure they return false and
/// set `error` to what was expected, the character offset and the text found there, e.g.
/// "sense_body: at offset 177: expected 'change_focus', found 'arm (movable...'".
bool parse_sense_body(std::string_view text, SenseBody& out, std::string* error = nullptr, int version = 19);
bool parse_hear(std::string_view text, Hear& out, std::string* error = nullptr);
bool parse_fullstate(std::string_view text, FullState& out, std::string* error = nullptr, int version = 19);

}  // namespace sim
