// silclip — splitmix64, the library's one pseudo-random generator.
//
// What: Steele, Lea and Flood's SplitMix64 (OOPSLA 2014, "Fast splittable pseudorandom number
// generators"), as in Vigna's reference: the state advances by the golden-ratio constant and
// each output is that state through two xor-shift-multiply rounds and a final xor-shift.
// Guarantees: the same 64-bit sequence for the same seed on every platform and compiler (only
// integer arithmetic modulo 2^64), which the deterministic shuffles (geom/linear_program3) and
// sample positions (hull/nesting_check) depend on. Not for cryptography.
#pragma once
#include <cstdint>

namespace silclip {

// Advances `state` and returns the next 64-bit output.
inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// A double uniform in [0, 1) from the top 53 bits of the next output (every value a multiple
// of 2^-53).
inline double splitmix64_uniform01(std::uint64_t& state) {
  return static_cast<double>(splitmix64(state) >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace silclip
