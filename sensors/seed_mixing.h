#pragma once

#include <cstdint>

// Every random number of a trial (its scenario draws, the study's trial seeds, each Kinect
// pixel's noise) comes from here, so that one generator, written once, decides them all.

namespace corridor::sensors {

/// splitmix64's increment: 2^64 divided by the golden ratio, made odd. Successive states of a
/// splitmix64 generator differ by it.
inline constexpr std::uint64_t kSplitmix64Gamma = 0x9e3779b97f4a7c15ULL;

/// One step of splitmix64 from `state`: adds the increment, then applies the "Mix13" finaliser
/// (Steele, Lea and Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014; the
/// constants are Vigna's splitmix64.c and Java's SplittableRandom). A bijection of 64-bit words in
/// which every output bit depends on every input bit, so that it serves both as the generator and
/// as a hash that scatters nearby keys (seed 1 and seed 2, pixel i and pixel i + 1).
constexpr std::uint64_t splitmix64(std::uint64_t state) {
  state += kSplitmix64Gamma;
  state = (state ^ (state >> 30)) * 0xbf58476d1ce4e5b9ULL;
  state = (state ^ (state >> 27)) * 0x94d049bb133111ebULL;
  return state ^ (state >> 31);
}

/// Draw `counter` of the random stream `key`: output counter + 1 of a splitmix64 generator seeded
/// with `key`, computed directly (its state after n steps is key + n * gamma) instead of by
/// stepping. Being counter-based, a draw is a pure function of (key, counter): a pixel's noise
/// does not depend on how a frame's rows are split over threads, nor a trial's seed on which
/// trials ran before it, nor a scenario draw on anything but its place in the order.
constexpr std::uint64_t streamBits(std::uint64_t key, std::uint64_t counter) {
  return splitmix64(key + counter * kSplitmix64Gamma);
}

/// The key of sub-stream `id` of the stream `key` (a frame of the Kinect's stream, a named stream
/// of a seed). `id` is mixed before it meets the key, so that keys of neighbouring ids share no
/// bit pattern with each other or with the draws of the parent stream.
constexpr std::uint64_t subStreamKey(std::uint64_t key, std::uint64_t id) {
  return splitmix64(key ^ splitmix64(id));
}

/// The key of the random stream named `name` (e.g. "kinect", "scenario") of a seed: the sub-stream
/// whose id is the FNV-1a hash of the name, so that each consumer of a seed draws its own numbers
/// and adding a consumer changes no other's.
constexpr std::uint64_t deriveStreamKey(std::uint64_t seed, const char* name) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a offset basis and prime
  for (const char* c = name; *c != '\0'; ++c)
    hash = (hash ^ static_cast<unsigned char>(*c)) * 0x100000001b3ULL;
  return subStreamKey(seed, hash);
}

}  // namespace corridor::sensors
