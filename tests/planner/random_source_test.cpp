#include "planner/random_source.hpp"

#include <gtest/gtest.h>

namespace {

TEST(SplitMix64Source, MatchesTheReferenceSequence) {
  // Reference outputs of SplitMix64 seeded with 0 (Vigna's splitmix64.c).
  planner::SplitMix64Source s(0);
  EXPECT_EQ(s.next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(s.next(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(s.next(), 0x06C45D188009454Full);
}

TEST(RandomSource, Uniform01UsesTheTop53Bits) {
  struct Fixed final : planner::RandomSource {
    std::uint64_t word;
    std::uint64_t next() override { return word; }
  } f;
  f.word = ~0ull;
  EXPECT_EQ(f.uniform01(), 1.0 - 0x1.0p-53);
  f.word = 1ull << 11;
  EXPECT_EQ(f.uniform01(), 0x1.0p-53);
  f.word = (1ull << 11) - 1;  // only the discarded low bits set
  EXPECT_EQ(f.uniform01(), 0.0);
}

}  // namespace
