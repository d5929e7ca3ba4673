// The team's say message: what one player tells its teammates in one rcss `say` (spec §4.10,
// §8.9) — its own position and, when it knows it, the ball's position and velocity with the
// age and the spread of that knowledge. The fields are quantized (steps below), packed into one
// integer in mixed radix with a check value, and written in base 71 over the characters rcss
// allows in a say message ([0-9A-Za-z().+-*/?<>_ ] less '(', ')' and ' ', which a client
// parsing the unquoted hear text could split on): exactly kSayLength (10, the default
// say_msg_size) characters. Decoding refuses anything this encoder could not have written.
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "sim/vec2.hpp"

namespace agents::world_model {

/// What one message tells (global frame, at the cycle it was said).
struct SayMessage {
  sim::Vec2 sender;             ///< where the sender believed itself
  bool has_ball = false;        ///< the ball fields below are told
  sim::Vec2 ball_pos;           ///< the sender's ball belief
  sim::Vec2 ball_vel;           ///< as stored after the last step: the next step moves the ball by it
  int ball_age = 0;             ///< cycles since the ball was seen (by the sender or whoever told it), 0..kMaxSayBallAge
  double ball_pos_sigma = 0.0;  ///< standard deviation of each ball coordinate (m): decoded as its class's upper bound
  double ball_vel_sigma = 0.0;  ///< the same for the velocity (m/cycle)
};

/// Characters of one message (rcss default say_msg_size).
inline constexpr int kSayLength = 10;
/// The oldest ball news a message tells.
inline constexpr int kMaxSayBallAge = 6;
/// Quantization steps: ball position (m), ball velocity (m/cycle), sender position (m).
inline constexpr double kSayBallPosStep = 0.12;
inline constexpr double kSayBallVelStep = 0.04;
inline constexpr double kSaySenderStep = 1.0;
/// Ranges told (values beyond are clamped): |x| and |y| of positions, |vx| and |vy| of the ball.
inline constexpr double kSayHalfLength = 55.2;
inline constexpr double kSayHalfWidth = 37.2;
inline constexpr double kSayMaxBallSpeed = 3.0;
/// The largest ball position spread a message tells (m): a vaguer ball is not told.
inline constexpr double kSayMaxBallSigma = 6.4;

/// The message as kSayLength characters rcss accepts in a say.
std::string encode_say(const SayMessage& m);

/// The message `text` tells, or nothing when this encoder did not write it (wrong length,
/// a character outside its alphabet, a failed check, a field out of range).
std::optional<SayMessage> decode_say(std::string_view text);

}  // namespace agents::world_model
