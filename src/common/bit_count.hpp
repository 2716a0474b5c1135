#pragma once
// Bit counts without libgcc: the portable build (no -mpopcnt) compiles std::popcount to a call
// of the generic __popcountdi2, which per-cell loops over tens of millions of masks pay for.
#include <cstdint>

namespace isocurate {

/// std::popcount(x), inline: the SWAR sum of bits in pairs, nibbles, then bytes.
constexpr int bitCount(std::uint32_t x) {
  x -= (x >> 1) & 0x55555555u;
  x = (x & 0x33333333u) + ((x >> 2) & 0x33333333u);
  x = (x + (x >> 4)) & 0x0f0f0f0fu;
  return int((x * 0x01010101u) >> 24);
}

}  // namespace isocurate
