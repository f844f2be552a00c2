/* viscosity.h - the physical viscous stress of a Newtonian fluid at the contact (METHOD 1.5, 6.1;
 * docs/theory/viscosity.md). Values only. */
#ifndef CSPH_PAIR_VISCOSITY_H
#define CSPH_PAIR_VISCOSITY_H

/* tau = eta (G + G^T - 2/3 tr(G) I) = 2 eta D' (METHOD 1.5), the in-plane d x d block (row-major) of
 * the 3 x 3 deviator, from the velocity gradient G_ij = dv_i/dx_j (METHOD 0.2): in 2D plane strain
 * the trace is that of the in-plane block and tau_zz = -2/3 eta tr(G) is not needed by a traction
 * in the plane. */
static inline void csph_viscous_stress(int d, double eta, const double *gv, double *tau) {
  double div = 0.0;
  for (int k = 0; k < d; ++k) div += gv[k * d + k];
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < d; ++j) tau[i * d + j] = eta * (gv[i * d + j] + gv[j * d + i] - (i == j ? (2.0 / 3.0) * div : 0.0));
}

/* The viscous contact traction tau*_ab . nt with tau*_ab = (tau_a + tau_b) / 2 (METHOD 6.1 step 2-3),
 * added to the elastic one: tau* is the same number from either side of the pair and nt (n, or
 * the C2 normal with TKC) changes sign, so the traction is odd in a, b and momentum and energy stay
 * exact; its power T* . U* is the viscous heating. */
static inline void csph_viscous_traction(int d, const double *tau_a, const double *tau_b, const double *nt, double *t) {
  for (int i = 0; i < d; ++i) {
    double s = 0.0;
    for (int j = 0; j < d; ++j) s += 0.5 * (tau_a[i * d + j] + tau_b[i * d + j]) * nt[j];
    t[i] = s;
  }
}

#endif /* CSPH_PAIR_VISCOSITY_H */
