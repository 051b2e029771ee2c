#pragma once
// Each sensor model draws from its own generator, seeded from the scenario's seed so that one
// number repeats a run, yet the sensors' draws are unrelated: seed_k = splitmix64(seed ^ tag_k),
// with the tag the sensor's name in ASCII. splitmix64 (Steele, Lea and Flood 2014, the seeding
// function of xoshiro) scatters neighbouring seeds over the whole 64-bit range.

#include <cstdint>

namespace lrodom::sim {

enum class SeedStream : std::uint64_t {
  kLidar = 0x4C49'4441'52ull,  // "LIDAR"
  kRadar = 0x5241'4441'52ull,  // "RADAR"
  kImu = 0x49'4D55ull,         // "IMU"
};

constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9E37'79B9'7F4A'7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58'476D'1CE4'E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D0'49BB'1331'11EBull;
  return x ^ (x >> 31);
}

constexpr std::uint64_t derive_seed(std::uint64_t scenario_seed, SeedStream stream) noexcept {
  return splitmix64(scenario_seed ^ static_cast<std::uint64_t>(stream));
}

}  // namespace lrodom::sim
