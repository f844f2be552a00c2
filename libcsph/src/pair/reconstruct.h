/* reconstruct.h - MUSCL reconstruction of the pair's states to the contact point (METHOD 4.3).
 * Values only. */
#ifndef CSPH_PAIR_RECONSTRUCT_H
#define CSPH_PAIR_RECONSTRUCT_H

#include <math.h>

/* Slope limiter phi(delta, Delta) of METHOD 4.3: minmod, or van Leer's harmonic mean; 0 where the
 * two slopes disagree in sign. Odd: phi(-x, -y) = -phi(x, y), so the pair stays symmetric. */
static inline double csph_limit(int vanleer, double dl, double dd) {
  double prod = dl * dd;
  double mm = fabs(dl) < fabs(dd) ? dl : dd;
  double vl = 2.0 * prod / (dl + dd);
  double phi = vanleer ? vl : mm;
  return prod > 0.0 ? phi : 0.0;
}

/* One scalar component q of the pair: q_L = q_a + half phi(dq_a, q_b - q_a) and
 * q_R = q_b - half phi(dq_b, q_b - q_a), where dq is the particle's increment over the pair
 * distance d_ab and half is 1/2 (0 for first order, e.g. across a material interface). */
static inline void csph_reconstruct(int vanleer, double half, double qa, double qb, double dqa, double dqb, double *ql,
                                    double *qr) {
  const double jump = qb - qa;
  *ql = qa + half * csph_limit(vanleer, dqa, jump);
  *qr = qb - half * csph_limit(vanleer, dqb, jump);
}

/* The limiters of the pairs with a yielded particle (the plastic_limiter setting, csph.h): minmod,
 * van Leer, the monotonized central (MC) and superbee, in the order of csph_plastic_limiter from
 * CSPH_PLIM_MINMOD. */
enum { CSPH_LIMIT_MINMOD = 0, CSPH_LIMIT_VANLEER = 1, CSPH_LIMIT_MC = 2, CSPH_LIMIT_SUPERBEE = 3 };

/* Those four limiters as one family with coefficients: a pair picks its coefficients once
 * (csph_limiter_pick), and its component loops hold no selection of a kind. The lane loop is
 * vectorised only if gcc unrolls those loops completely, which it does below 32 branches on the
 * unrolled path (--param max-peel-branches; every ?: counts until the vectoriser's if-conversion):
 * a limiter chosen per component by a kind read at run time exceeded it in 20 2D strength variants.
 * This one has three. With s = min(|dl|, |dd|),
 * g = max(|dl|, |dd|) and van Leer's harmonic mean v = 2 s g / (s + g), where dl dd > 0:
 *   phi = sign(dd) min(theta s, w_g g + w_s s + w_v v), else 0;
 *   minmod   (1, 1, 0, 0):     s
 *   van Leer (inf, 0, 0, 1):   v
 *   MC       (2, 1/2, 1/2, 0): min(2 s, (s + g)/2) = minmod(2 dl, 2 dd, (dl + dd)/2)
 *   superbee (2, 1, 0, 0):     min(2 s, g) = maxmod(minmod(2 dl, dd), minmod(dl, 2 dd))
 * Minmod and van Leer are csph_limit's bit for bit, fused multiply-adds or not; every kind is odd,
 * as csph_limit. */
typedef struct {
  double theta, w_g, w_s, w_v;
} csph_limiter_family;

/* The coefficients of a kind (CSPH_LIMIT_*). */
static inline csph_limiter_family csph_limiter_family_of(int kind) {
  const csph_limiter_family kinds[4] = {
      {1.0, 1.0, 0.0, 0.0}, {INFINITY, 0.0, 0.0, 1.0}, {2.0, 0.5, 0.5, 0.0}, {2.0, 1.0, 0.0, 0.0}};
  return kinds[kind];
}

/* f's coefficients where pick is non-zero, else g's: a selection of values (by value: a pointer's
 * loads under the condition would be conditional loads, which keep a lane loop scalar). */
static inline csph_limiter_family csph_limiter_pick(int pick, const csph_limiter_family f,
                                                    const csph_limiter_family g) {
  csph_limiter_family out;
  out.theta = pick ? f.theta : g.theta;
  out.w_g = pick ? f.w_g : g.w_g;
  out.w_s = pick ? f.w_s : g.w_s;
  out.w_v = pick ? f.w_v : g.w_v;
  return out;
}

static inline double csph_limit_family(const csph_limiter_family *f, double dl, double dd) {
  const double prod = dl * dd, a = fabs(dl), b = fabs(dd);
  double s = b, g = a; /* one condition for both (the branch count above) */
  if (a < b) {
    s = a;
    g = b;
  }
  const double v = fabs(2.0 * prod / (dl + dd)); /* csph_limit's van Leer, in size */
  const double c1 = f->theta * s, c2 = f->w_g * g + f->w_s * s + f->w_v * v;
  /* c1 where c2 is not smaller, or NaN (0 v of an overflowed v: theta s then, as it should) */
  return prod > 0.0 ? copysign(c2 < c1 ? c2 : c1, dd) : 0.0;
}

/* csph_reconstruct with a limiter of the family. */
static inline void csph_reconstruct_family(const csph_limiter_family *f, double half, double qa, double qb,
                                           double dqa, double dqb, double *ql, double *qr) {
  const double jump = qb - qa;
  *ql = qa + half * csph_limit_family(f, dqa, jump);
  *qr = qb - half * csph_limit_family(f, dqb, jump);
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
