/* reconstruct.h - MUSCL reconstruction of the pair's states to the contact point (METHOD 4.3).
 * Values only. */
#ifndef CSPH_PAIR_RECONSTRUCT_H
#define CSPH_PAIR_RECONSTRUCT_H

#include <math.h>

/* The limiters of csph_limit, by kind: minmod, van Leer's harmonic mean, the monotonized central
 * (MC) and superbee limiters, in the order of csph_plastic_limiter from CSPH_PLIM_MINMOD (csph.h). */
enum { CSPH_LIMIT_MINMOD = 0, CSPH_LIMIT_VANLEER = 1, CSPH_LIMIT_MC = 2, CSPH_LIMIT_SUPERBEE = 3 };

/* Slope limiter phi(delta, Delta) of METHOD 4.3 of the kind above: minmod(dl, dd); van Leer 2 dl dd /
 * (dl + dd); MC minmod(2 dl, 2 dd, (dl + dd) / 2); superbee maxmod(minmod(2 dl, dd), minmod(dl, 2 dd));
 * 0 where the two slopes disagree in sign. Odd: phi(-x, -y) = -phi(x, y), so the pair stays
 * symmetric. */
static inline double csph_limit(int kind, double dl, double dd) {
  double prod = dl * dd;
  double mm = fabs(dl) < fabs(dd) ? dl : dd;
  double vl = 2.0 * prod / (dl + dd);
  const double a = fabs(dl), b = fabs(dd), small = a < b ? a : b, big = a < b ? b : a;
  const double central = 0.5 * (a + b), mc = 2.0 * small < central ? 2.0 * small : central;
  const double sb = 2.0 * small < big ? 2.0 * small : big; /* max(min(2a, b), min(a, 2b)) */
  double phi = kind == CSPH_LIMIT_MINMOD ? mm
               : kind == CSPH_LIMIT_VANLEER ? vl
                                            : copysign(kind == CSPH_LIMIT_MC ? mc : sb, dd);
  return prod > 0.0 ? phi : 0.0;
}

/* One scalar component q of the pair: q_L = q_a + half phi(dq_a, q_b - q_a) and
 * q_R = q_b - half phi(dq_b, q_b - q_a), where dq is the particle's increment over the pair
 * distance d_ab, half is 1/2 (0 for first order, e.g. across a material interface) and kind the
 * limiter's (csph_limit). */
static inline void csph_reconstruct(int kind, double half, double qa, double qb, double dqa, double dqb, double *ql,
                                    double *qr) {
  const double jump = qb - qa;
  *ql = qa + half * csph_limit(kind, dqa, jump);
  *qr = qb - half * csph_limit(kind, dqb, jump);
}

/* The positivity bound of a reconstructed pressure (docs/theory/strong-shocks.md, "Positivity of
 * e"): the half increment q_f - q_a of side a is at most q_a - lowest in size, lowest the bottom of
 * a's EOS range (csph_eos_p_lowest), so that the linear profile through a stays in that range at
 * its opposite face too (q_a - (q_f - q_a) >= lowest). Without it the face value of a particle much
 * colder than its neighbour (a free gas end, the gas ahead of a shock) can reach the neighbour's
 * value, and the pair's work q_f (u* - u_a) drains the particle's e below 0. Per side, from the
 * side's own values: both visits of a pair get the same face values. */
static inline double csph_bound_face(double qa, double lowest, double qf) {
  const double room = qa - lowest, dq = qf - qa;
  return qa + (dq > room ? room : (dq < -room ? -room : dq));
}

/* The neighbourhood bound of a reconstructed value (two-shock solver with MUSCL;
 * docs/theory/strong-shocks.md, "LeBlanc: the face pressure of the first light particle"): the half
 * increment q_f - q_a of side a is such that the linear profile through a stays, at its opposite
 * face q_a - (q_f - q_a), in [lo - room, hi + room]: the range of q over a and its neighbours,
 * widened by a's own room in its EOS range (q_a - lowest, as csph_bound_face). The particle-method
 * form of a TVD limiter's second slope, acting only where a's value is small against the jump
 * beside it: the first light or cold particle beside a jump, whose neighbours beyond it are as
 * light as itself, gets at most twice its own value at the face toward the jump. Per side, from
 * the side's own values: both visits of a pair get the same face values. */
static inline double csph_bound_range(double qa, double lo, double hi, double room, double qf) {
  const double dq = qf - qa, up = qa - lo + room, down = qa - hi - room; /* down <= 0 <= up */
  return qa + (dq > up ? up : (dq < down ? down : dq));
}

/* The median of three values (face_in_range in flux_loop.inc: q clamped to the interval of the
 * other two). */
static inline double csph_median(double x, double y, double z) {
  const double lo = x < y ? x : y, hi = x < y ? y : x;
  return z < lo ? lo : (z > hi ? hi : z);
}

#endif /* CSPH_PAIR_RECONSTRUCT_H */
