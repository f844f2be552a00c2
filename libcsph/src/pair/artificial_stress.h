/* artificial_stress.h - Monaghan's artificial stress against the tensile instability (Monaghan
 * 2000; Gray, Monaghan & Swift 2001, sec. 4; docs/theory/artificial-stress.md). Values only. */
#ifndef CSPH_PAIR_ARTIFICIAL_STRESS_H
#define CSPH_PAIR_ARTIFICIAL_STRESS_H

/* Traction f^4 (R_a + R_b)/2 n~ of the pair, added to T*: a repulsion between close particles in
 * tension, odd in n like T*. f = W(r_ab)/W(dp) (the caller's kernel ratio), R the particles'
 * artificial stress tensors (d x d, symmetric), nt the traction normal. */
static inline void csph_artificial_stress_traction(int d, double f, const double *Ra, const double *Rb, const double *nt,
                                                   double *t) {
  const double f4 = (f * f) * (f * f);
  for (int i = 0; i < d; ++i) {
    t[i] = 0.0;
    for (int k = 0; k < d; ++k) t[i] += 0.5 * f4 * (Ra[i * d + k] + Rb[i * d + k]) * nt[k];
  }
}

#endif /* CSPH_PAIR_ARTIFICIAL_STRESS_H */
