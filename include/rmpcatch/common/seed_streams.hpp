#pragma once
// The random sub-streams of one flight, all derived from the flight seed with
// deriveSeed(seed, stream). Named here, once: a new source of randomness gets
// the next free id, and an id is never reused for something else (that would
// change the results of every seed).
#include <cstdint>

namespace rmpcatch {

enum class SeedStream : std::uint64_t {
  kTargetStart = 1,  ///< the target's relative start (distance, image direction)
  kTargetPath = 2,   ///< the target's path (direction, random walk)
  // 3 was never used.
  kCameraNoise = 4,  ///< the Gauss–Markov detection noise
  kWind = 5,         ///< the Dryden turbulence
  kOdometry = 6,     ///< the carrier's odometry noise and bias walks
  kDropouts = 7,     ///< random detection dropouts
  kRandomize = 8,    ///< domain randomisation of the airframe and camera mounting
  kDecoys = 9,       ///< decoy starts and paths
  kDesignation = 10, ///< the error of the target's designation (decoys.designation_std_m)
  kCue = 11,         ///< the ground cue sensor: hand-over point, detections, noise, false targets, clutter
};

/// The seed of `stream` of the flight seeded with `flight_seed`.
std::uint64_t streamSeed(std::uint64_t flight_seed, SeedStream stream);

}  // namespace rmpcatch
