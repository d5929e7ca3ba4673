#include "agents/world_model/say_codec.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace agents::world_model {
namespace {

// The alphabet: every character rcss allows in a say except '(', ')' and ' '.
constexpr std::string_view kAlphabet = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz.+-*/?<>_";
constexpr std::uint64_t kBase = kAlphabet.size();
static_assert(kBase == 71);

// Spread classes: class k holds sigmas up to kPosSigma0·2^k (position), kVelSigma0·3^k (velocity).
constexpr int kPosSigmaClasses = 8;
constexpr double kPosSigma0 = 0.05;
constexpr int kVelSigmaClasses = 4;
constexpr double kVelSigma0 = 0.02;
// The age slot that says "no ball told".
constexpr int kNoBallAge = kMaxSayBallAge + 1;

// One quantized field: `count` values for [-half, half] at `step`.
struct Grid {
  double half, step;
  std::uint64_t count() const { return static_cast<std::uint64_t>(std::lround(2.0 * half / step)) + 1; }
  std::uint64_t index(double v) const {
    const long i = std::lround((std::clamp(v, -half, half) + half) / step);
    return static_cast<std::uint64_t>(std::clamp(i, 0L, static_cast<long>(count()) - 1));
  }
  double value(std::uint64_t i) const { return static_cast<double>(i) * step - half; }
};

constexpr Grid kBallX{kSayHalfLength, kSayBallPosStep}, kBallY{kSayHalfWidth, kSayBallPosStep};
constexpr Grid kBallV{kSayMaxBallSpeed, kSayBallVelStep};
constexpr Grid kSenderX{55.0, kSaySenderStep}, kSenderY{37.0, kSaySenderStep};

// The fields in packing order with their radices.
enum Field { SenderX, SenderY, Age, BallX, BallY, BallVx, BallVy, PosSigma, VelSigma, kFields };

std::array<std::uint64_t, kFields> radices() {
  return {kSenderX.count(), kSenderY.count(), static_cast<std::uint64_t>(kNoBallAge + 1), kBallX.count(),
          kBallY.count(),   kBallV.count(),   kBallV.count(),
          static_cast<std::uint64_t>(kPosSigmaClasses), static_cast<std::uint64_t>(kVelSigmaClasses)};
}

std::uint64_t product(const std::array<std::uint64_t, kFields>& r) {
  std::uint64_t p = 1;
  for (std::uint64_t x : r) p *= x;
  return p;
}

std::uint64_t all_codes() {
  std::uint64_t n = 1;
  for (int i = 0; i < kSayLength; ++i) n *= kBase;
  return n;
}

// How many check values fit beside the fields (117 with the steps above).
std::uint64_t check_range() { return all_codes() / product(radices()); }

// A check value of the packed fields: a 64-bit mix (splitmix64's finalizer) reduced.
std::uint64_t check_of(std::uint64_t packed) {
  std::uint64_t z = packed + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return z % check_range();
}

int pos_sigma_class(double sigma) {
  int k = 0;
  while (k + 1 < kPosSigmaClasses && sigma > kPosSigma0 * std::ldexp(1.0, k)) ++k;
  return k;
}
int vel_sigma_class(double sigma) {
  int k = 0;
  while (k + 1 < kVelSigmaClasses && sigma > kVelSigma0 * std::pow(3.0, k)) ++k;
  return k;
}

}  // namespace

std::string encode_say(const SayMessage& m) {
  const bool ball = m.has_ball && m.ball_age >= 0 && m.ball_age <= kMaxSayBallAge && m.ball_pos_sigma <= kSayMaxBallSigma;
  std::array<std::uint64_t, kFields> f{};
  f[SenderX] = kSenderX.index(m.sender.x);
  f[SenderY] = kSenderY.index(m.sender.y);
  f[Age] = static_cast<std::uint64_t>(ball ? m.ball_age : kNoBallAge);
  if (ball) {
    f[BallX] = kBallX.index(m.ball_pos.x);
    f[BallY] = kBallY.index(m.ball_pos.y);
    f[BallVx] = kBallV.index(m.ball_vel.x);
    f[BallVy] = kBallV.index(m.ball_vel.y);
    f[PosSigma] = static_cast<std::uint64_t>(pos_sigma_class(m.ball_pos_sigma));
    f[VelSigma] = static_cast<std::uint64_t>(vel_sigma_class(m.ball_vel_sigma));
  }
  const std::array<std::uint64_t, kFields> r = radices();
  std::uint64_t packed = 0;
  for (int i = 0; i < kFields; ++i) packed = packed * r[static_cast<std::size_t>(i)] + f[static_cast<std::size_t>(i)];
  std::uint64_t code = packed * check_range() + check_of(packed);
  std::string text(static_cast<std::size_t>(kSayLength), kAlphabet[0]);
  for (int i = kSayLength - 1; i >= 0; --i) {
    text[static_cast<std::size_t>(i)] = kAlphabet[static_cast<std::size_t>(code % kBase)];
    code /= kBase;
  }
  return text;
}

std::optional<SayMessage> decode_say(std::string_view text) {
  if (text.size() != static_cast<std::size_t>(kSayLength)) return std::nullopt;
  std::uint64_t code = 0;
  for (char c : text) {
    const std::size_t d = kAlphabet.find(c);
    if (d == std::string_view::npos) return std::nullopt;
    code = code * kBase + d;
  }
  const std::uint64_t packed = code / check_range();
  if (code % check_range() != check_of(packed)) return std::nullopt;
  const std::array<std::uint64_t, kFields> r = radices();
  if (packed >= product(r)) return std::nullopt;
  std::array<std::uint64_t, kFields> f{};
  std::uint64_t rest = packed;
  for (int i = kFields - 1; i >= 0; --i) {
    f[static_cast<std::size_t>(i)] = rest % r[static_cast<std::size_t>(i)];
    rest /= r[static_cast<std::size_t>(i)];
  }
  SayMessage m;
  m.sender = {kSenderX.value(f[SenderX]), kSenderY.value(f[SenderY])};
  const int age = static_cast<int>(f[Age]);
  if (age == kNoBallAge) {
    // The encoder writes zeros in the ball fields of a message without the ball.
    for (int i = BallX; i < kFields; ++i)
      if (f[static_cast<std::size_t>(i)] != 0) return std::nullopt;
    return m;
  }
  m.has_ball = true;
  m.ball_age = age;
  m.ball_pos = {kBallX.value(f[BallX]), kBallY.value(f[BallY])};
  m.ball_vel = {kBallV.value(f[BallVx]), kBallV.value(f[BallVy])};
  m.ball_pos_sigma = kPosSigma0 * std::ldexp(1.0, static_cast<int>(f[PosSigma]));
  m.ball_vel_sigma = kVelSigma0 * std::pow(3.0, static_cast<double>(f[VelSigma]));
  return m;
}

}  // namespace agents::world_model
