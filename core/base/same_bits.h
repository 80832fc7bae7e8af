// Bit-for-bit equality of numbers, the test for reusing a computed result.
#pragma once

#include <cstring>

namespace gdch {

/// Whether two numbers are the same bits (not ==, which equates 0 and -0): a computation
/// fed the same bits gives the same bits, so its result may be copied instead.
inline bool SameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

}  // namespace gdch
