/* pressure_range.h - the neighbours' pressure range (p_min, p_max) that the two-shock MUSCL
 * variants read (csph_bound_range, pair/reconstruct.h), for the C tests that run every variant on
 * a scene whose own scheme does not fill it. Include after flux_common.h. */
#ifndef CSPH_TEST_PRESSURE_RANGE_H
#define CSPH_TEST_PRESSURE_RANGE_H

#include "scenes.h"

/* p_min, p_max of every particle and ghost a random bracket of its own p, up to 0.5 wide on each
 * side: so that the face-pressure bound acts on some faces and not on others. The simulation
 * must have the fields (CSPH_NEED_TWOSHOCK_MUSCL in sim->need before its fields were made). */
TEST_MAYBE_UNUSED static void test_pressure_range(csph_sim *sim, uint64_t *seed) {
  const double *p = CSPH_R(sim, P);
  double *lo = CSPH_R(sim, P_MIN), *hi = CSPH_R(sim, P_MAX);
  for (int64_t i = 0; i < sim->n + sim->ng; ++i) {
    lo[i] = p[i] - 0.5 * test_rand(seed);
    hi[i] = p[i] + 0.5 * test_rand(seed);
  }
}

#endif
