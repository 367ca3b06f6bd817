#include "sensors/seed_mixing.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace corridor::sensors {
namespace {

TEST(SeedMixing, StreamBitsAreSplitmix64sOutputs) {
  // The first outputs of splitmix64 seeded with 1234567, as Vigna's splitmix64.c gives them (and
  // Rosetta Code's SplitMix64 task lists): draw n of a stream is output n + 1.
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL,
                                    9817491932198370423ULL, 4593380528125082431ULL,
                                    16408922859458223821ULL};
  for (std::uint64_t n = 0; n < 5; ++n) EXPECT_EQ(streamBits(1234567, n), expected[n]) << n;
}

TEST(SeedMixing, StreamBitsStepThroughTheGeneratorsStates) {
  // Counter-based and stepped give the same numbers, for any key and counter (mod 2^64).
  const std::uint64_t key = 0xfedcba9876543210ULL;
  std::uint64_t state = key;
  for (std::uint64_t n = 0; n < 1000; ++n) {
    EXPECT_EQ(streamBits(key, n), splitmix64(state)) << n;
    state += kSplitmix64Gamma;
  }
}

TEST(SeedMixing, NamedStreamsHashTheirNameWithFnv1a) {
  // FNV-1a of "a" is 0xaf63dc4c8601ec8c; of "" the offset basis.
  EXPECT_EQ(deriveStreamKey(5, "a"), subStreamKey(5, 0xaf63dc4c8601ec8cULL));
  EXPECT_EQ(deriveStreamKey(5, ""), subStreamKey(5, 0xcbf29ce484222325ULL));
  EXPECT_NE(deriveStreamKey(5, "kinect"), deriveStreamKey(5, "scenario"));
  EXPECT_NE(deriveStreamKey(5, "kinect"), deriveStreamKey(6, "kinect"));
}

}  // namespace
}  // namespace corridor::sensors
