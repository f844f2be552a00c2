/* conduction.h - artificial heat conduction between particles of one material (Price 2008,
 * J. Comput. Phys. 227, 10040; docs/theory/sod-oscillation.md). Values only. */
#ifndef CSPH_PAIR_CONDUCTION_H
#define CSPH_PAIR_CONDUCTION_H

#include <math.h>

/* Rate of specific energy of a from the pair: alpha (m_b / rho-bar) v_sig (e_b - e_a) F_ab, with
 * rho-bar the mean density and v_sig = sqrt(|p_b - p_a| / rho-bar) the signal speed of the
 * pressure jump. m_a times it is odd in a, b, so total energy stays exact; same is 1 for particles
 * of one material, 0 across an interface, and 0 too where the conduction acts only in approaching
 * pairs and the pair separates (csph_conduction_pairs; the test u_a.n >= u_b.n reads the same from
 * either side, so the pair stays odd). */
static inline double csph_conduction_rate(double alpha, double same, double m_b, double rho_a, double rho_b,
                                          double p_a, double p_b, double e_a, double e_b, double F) {
  const double rho_bar = 0.5 * (rho_a + rho_b), dp = p_b - p_a;
  const double vsig_e = sqrt(fabs(dp) / rho_bar);
  return same * alpha * m_b / rho_bar * vsig_e * (e_b - e_a) * F;
}

#endif /* CSPH_PAIR_CONDUCTION_H */
