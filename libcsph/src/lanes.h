/* lanes.h - fixed-order neighbour sums. Neighbour j of a list adds into lane j mod CSPH_LANES and
 * the lanes are combined in a fixed tree at the end. The inner loop over the lanes of a block is
 * an elementwise loop (no reduction), which the compiler vectorises without reassociating
 * anything, so the result is the same bit for bit in every compiled variant, the generic loop,
 * scalar and vector builds alike (DESIGN section 5: variants equal the generic loop). */
#ifndef CSPH_LANES_H
#define CSPH_LANES_H

#include <stdint.h>

#define CSPH_LANES 8


/* Entry j of the list, or a itself past the end: a pair of a particle with itself has r = 0,
 * hence F = 0, and adds exactly nothing (the neighbour lists are allocated with CSPH_LANES
 * entries of slack, so the load stays inside the array). */
static inline int32_t csph_lane_neighbor(const int32_t *list, int64_t j, int64_t end, int64_t a) {
  const int32_t b = list[j];
  return j < end ? b : (int32_t)a;
}

/* Entry j0 + l of the list, or a itself when l >= left (left = the entries from j0 to the list's end):
 * csph_lane_neighbor with a 32-bit test (one vector compare per block instead of 64-bit ones and
 * their packing). */
static inline int32_t csph_lane_entry(const int32_t *list, int64_t j0, int l, int32_t left, int64_t a) {
  const int32_t b = list[j0 + l];
  return l < left ? b : (int32_t)a;
}

static inline double csph_lane_sum(const double *v) {
  return ((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7]));
}

static inline double csph_lane_max(const double *v) {
  double m = v[0];
  for (int l = 1; l < CSPH_LANES; ++l) m = v[l] > m ? v[l] : m;
  return m;
}

static inline double csph_lane_min(const double *v) {
  double m = v[0];
  for (int l = 1; l < CSPH_LANES; ++l) m = v[l] < m ? v[l] : m;
  return m;
}

#endif /* CSPH_LANES_H */
