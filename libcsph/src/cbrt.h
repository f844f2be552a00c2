/* cbrt.h - the cube root of the 3D smoothing length (METHOD 2.3), without libm's cbrt.
 *
 * glibc's cbrt costs about 130 instructions a call (with its frexp and ldexp), a sixth of the passes
 * around a plain 3D pair loop (docs/performance.md). csph_cbrt is the same root to within one ulp of the
 * exact value (as glibc's: the two may differ in the last bit, tests/c/test_kernel.c) in about 30
 * instructions: a first guess from the exponent (the bit pattern divided by 3, within 4 %), two
 * Halley steps y <- y (y^3 + 2x) / (2 y^3 + x), which triple the correct digits (4e-2, 1e-4, 1e-12), and a
 * Newton step in correction form, y + (x / y^2 - y) / 3, whose rounding leaves the last bit. For
 * positive normal x (a particle's volume); 0, a negative, a subnormal, an infinite or a NaN x gives
 * a finite or NaN value that is not the root (the state check names such a particle, integrate.c). */
#ifndef CSPH_CBRT_H
#define CSPH_CBRT_H

#include <stdint.h>
#include <string.h>

static inline double csph_cbrt(double x) {
  uint64_t bits;
  memcpy(&bits, &x, sizeof(bits));
  bits = bits / 3 + ((uint64_t)715094163 << 32); /* fdlibm's B1: the biased exponent over 3 */
  double y;
  memcpy(&y, &bits, sizeof(y));
  for (int k = 0; k < 2; ++k) {
    const double y3 = y * y * y;
    y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
  }
  return y + (x / (y * y) - y) * (1.0 / 3.0);
}

#endif /* CSPH_CBRT_H */
