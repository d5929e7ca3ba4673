// The team's say message: every field comes back within its quantization, the message is
// one rcss say of the default size, and anything the encoder did not write is refused.
#include "agents/world_model/say_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace {

using agents::world_model::decode_say;
using agents::world_model::encode_say;
using agents::world_model::SayMessage;
namespace wm = agents::world_model;

// The characters rcss accepts in a say (spec §4.10).
bool rcss_say_char(char c) {
  return std::string_view("0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz().+-*/?<>_ ").find(c) !=
         std::string_view::npos;
}

SayMessage random_message(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(-wm::kSayHalfLength, wm::kSayHalfLength), y(-wm::kSayHalfWidth, wm::kSayHalfWidth);
  std::uniform_real_distribution<double> v(-wm::kSayMaxBallSpeed, wm::kSayMaxBallSpeed), sigma(0.0, 6.4), vsigma(0.0, 0.5);
  SayMessage m;
  m.sender = {std::clamp(x(rng), -55.0, 55.0), std::clamp(y(rng), -37.0, 37.0)};
  m.has_ball = rng() % 4 != 0;
  if (m.has_ball) {
    m.ball_pos = {x(rng), y(rng)};
    m.ball_vel = {v(rng), v(rng)};
    m.ball_age = static_cast<int>(rng() % (wm::kMaxSayBallAge + 1));
    m.ball_pos_sigma = sigma(rng);
    m.ball_vel_sigma = vsigma(rng);
  }
  return m;
}

TEST(SayCodec, RoundTripWithinTheQuantization) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 20000; ++i) {
    const SayMessage m = random_message(rng);
    const std::string text = encode_say(m);
    ASSERT_EQ(text.size(), static_cast<std::size_t>(wm::kSayLength));
    for (char c : text) ASSERT_TRUE(rcss_say_char(c)) << text;
    const auto d = decode_say(text);
    ASSERT_TRUE(d.has_value()) << text;
    EXPECT_LE(std::fabs(d->sender.x - m.sender.x), 0.5 * wm::kSaySenderStep + 1e-9);
    EXPECT_LE(std::fabs(d->sender.y - m.sender.y), 0.5 * wm::kSaySenderStep + 1e-9);
    ASSERT_EQ(d->has_ball, m.has_ball);
    if (!m.has_ball) continue;
    EXPECT_EQ(d->ball_age, m.ball_age);
    EXPECT_LE(std::fabs(d->ball_pos.x - m.ball_pos.x), 0.5 * wm::kSayBallPosStep + 1e-9);
    EXPECT_LE(std::fabs(d->ball_pos.y - m.ball_pos.y), 0.5 * wm::kSayBallPosStep + 1e-9);
    EXPECT_LE(std::fabs(d->ball_vel.x - m.ball_vel.x), 0.5 * wm::kSayBallVelStep + 1e-9);
    EXPECT_LE(std::fabs(d->ball_vel.y - m.ball_vel.y), 0.5 * wm::kSayBallVelStep + 1e-9);
    // A spread comes back as its class's upper bound: never less, at most twice (three
    // times for the velocity) above the smallest class.
    EXPECT_GE(d->ball_pos_sigma, m.ball_pos_sigma - 1e-12);
    EXPECT_LE(d->ball_pos_sigma, std::max(2.0 * m.ball_pos_sigma, 0.05) + 1e-12);
    EXPECT_LE(d->ball_vel_sigma, std::max(3.0 * m.ball_vel_sigma, 0.02) + 1e-12);
    EXPECT_GE(d->ball_vel_sigma, m.ball_vel_sigma - 1e-12);
  }
}

TEST(SayCodec, ValuesBeyondTheRangesAreClampedAndAVagueBallIsNotTold) {
  SayMessage m;
  m.sender = {80.0, -50.0};
  m.has_ball = true;
  m.ball_pos = {-70.0, 45.0};
  m.ball_vel = {5.0, -4.0};
  m.ball_pos_sigma = 1.0;
  auto d = decode_say(encode_say(m));
  ASSERT_TRUE(d);
  EXPECT_DOUBLE_EQ(d->sender.x, 55.0);
  EXPECT_DOUBLE_EQ(d->sender.y, -37.0);
  EXPECT_NEAR(d->ball_pos.x, -wm::kSayHalfLength, 1e-9);
  EXPECT_NEAR(d->ball_pos.y, wm::kSayHalfWidth, 1e-9);
  EXPECT_NEAR(d->ball_vel.x, 3.0, 1e-9);
  EXPECT_NEAR(d->ball_vel.y, -3.0, 1e-9);
  m.ball_pos_sigma = 10.0;  // beyond kSayMaxBallSigma
  d = decode_say(encode_say(m));
  ASSERT_TRUE(d);
  EXPECT_FALSE(d->has_ball);
  m.ball_pos_sigma = 1.0;
  m.ball_age = wm::kMaxSayBallAge + 1;  // too old
  EXPECT_FALSE(decode_say(encode_say(m))->has_ball);
}

TEST(SayCodec, RefusesWhatItDidNotWrite) {
  SayMessage m;
  m.sender = {10.0, -3.0};
  m.has_ball = true;
  m.ball_pos = {12.5, -1.25};
  m.ball_vel = {0.8, 0.1};
  m.ball_pos_sigma = 0.3;
  const std::string good = encode_say(m);
  ASSERT_TRUE(decode_say(good));
  EXPECT_FALSE(decode_say(""));
  EXPECT_FALSE(decode_say(good.substr(0, 9)));
  EXPECT_FALSE(decode_say(good + "0"));
  EXPECT_FALSE(decode_say("hello(you)"));    // rcss allows it, the alphabet does not
  EXPECT_FALSE(decode_say("pass to 10"));
  EXPECT_FALSE(decode_say(std::string("abc\0defghi", 10)));
  // Every single-character change is caught or decodes to a message of its own (never a crash).
  int caught = 0, changes = 0;
  const std::string_view alphabet = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz.+-*/?<>_";
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (char c : alphabet) {
      if (c == good[i]) continue;
      std::string t = good;
      t[i] = c;
      ++changes;
      if (!decode_say(t)) ++caught;
    }
  }
  EXPECT_GT(caught, changes * 95 / 100);
  // Random strings of the alphabet (another team's code, noise): nearly all refused.
  std::mt19937_64 rng(5);
  int accepted = 0;
  constexpr int kTries = 20000;
  for (int i = 0; i < kTries; ++i) {
    std::string t(10, '0');
    for (char& c : t) c = alphabet[rng() % alphabet.size()];
    if (decode_say(t)) ++accepted;
  }
  EXPECT_LT(accepted, kTries / 50);
  // Random bytes of any length: refused, no crash.
  for (int i = 0; i < 2000; ++i) {
    std::string t(rng() % 14, '\0');
    for (char& c : t) c = static_cast<char>(rng() % 256);
    if (t.size() != 10) EXPECT_FALSE(decode_say(t));
    else (void)decode_say(t);
  }
}

}  // namespace
