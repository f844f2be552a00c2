/* correction.h - total kernel-gradient correction, TKC (METHOD 5): the blended correction matrix
 * C_a of a particle and the corrected normals of a pair. Matrices are d x d, row-major.
 * Values only. */
#ifndef CSPH_PAIR_CORRECTION_H
#define CSPH_PAIR_CORRECTION_H

#include "../linalg.h"

/* C_a = beta L_a^-1 + (1 - beta) I, beta = clamp((lambda_min(L_a) - 0.1) / 0.15, 0, 1), and beta = 0
 * with fewer than d + 1 neighbours in the support (METHOD 5.4). */
static inline void csph_correction_blend(int d, const double *L, long long count, double *C) {
  double beta = (csph_sym_eigmin(d, L) - 0.1) / 0.15;
  beta = beta < 0.0 ? 0.0 : (beta > 1.0 ? 1.0 : beta);
  if (count < d + 1) beta = 0.0;
  double inv[9] = {0};
  if (beta > 0.0) csph_sym_inverse(d, L, inv);
  for (int i = 0; i < d; ++i)
    for (int k = 0; k < d; ++k) C[i * d + k] = (i == k ? 1.0 - beta : 0.0) + (beta > 0.0 ? beta * inv[i * d + k] : 0.0);
}

/* Particle-corrected normal c = C_a n ("C", continuity and gradients, METHOD 5.2, abstract (14)). */
static inline void csph_correct_normal(int d, const double *C, const double *n, double *c) {
  for (int i = 0; i < d; ++i) {
    c[i] = 0.0;
    for (int k = 0; k < d; ++k) c[i] += C[i * d + k] * n[k];
  }
}

/* Pair-symmetric traction normal n~ = (C_a + C_b)/2 n ("C2", momentum and energy, METHOD 5.2):
 * the same for both visits of the pair, so the tractions stay antisymmetric. */
static inline void csph_c2_normal(int d, const double *Ca, const double *Cb, const double *n, double *nt) {
  for (int i = 0; i < d; ++i) {
    nt[i] = 0.0;
    for (int k = 0; k < d; ++k) nt[i] += 0.5 * (Ca[i * d + k] + Cb[i * d + k]) * n[k];
  }
}

#endif /* CSPH_PAIR_CORRECTION_H */
