/* scales.c - the magnitudes of the particle data that the pair loops can multiply without overflow
 * or underflow, checked at init and resume so that a tiny or huge value is named at its particle
 * (a smoothing length of 1e-300 or a pressure of 1e300 made a neighbour's rates NaN, which the
 * guard then blamed on the neighbour). */
#include <math.h>
#include <stdio.h>

#include "impl.h"

/* The pair loops multiply two particle quantities at a time (the contact solver Z_a p_b, METHOD
 * 3.3; the kernel gradient V_b / h^(d+1)), so each one must be below 2^511 ~ 6.7e153, the square root
 * of the largest double: then a product of two is finite. The lengths and densities that are divided
 * by (h, h^(d+1), rho, and m that sets V = m/rho and h) must also be at least 2^-511, so that their
 * reciprocals are; p, e and v may be smaller (a product of them underflows to a harmless 0). */
#define SCALE_LO 1.4916681462400413e-154 /* 2^-511 */
#define SCALE_HI 6.7039039649712985e+153 /* 2^511 */

static int outside(double value) { return !(fabs(value) >= SCALE_LO && fabs(value) <= SCALE_HI); }
static int too_large(double value) { return !(fabs(value) <= SCALE_HI); }

static int out_of_range(csph_sim *sim, int64_t i, const char *field, int comp, double value, const char *what) {
  char rule[200];
  snprintf(rule, sizeof(rule),
           "%sis outside [%.3g, %.3g], the range in which the pair loops' products and quotients of two particle "
           "quantities stay finite",
           what, SCALE_LO, SCALE_HI);
  return csph_bad_real(sim, i, field, comp, value, rule);
}

static int above_range(csph_sim *sim, int64_t i, const char *field, int comp, double value, const char *what) {
  char rule[200];
  snprintf(rule, sizeof(rule),
           "%sis above %.3g, beyond which the pair loops' product of two particle quantities overflows", what, SCALE_HI);
  return csph_bad_real(sim, i, field, comp, value, rule);
}

int csph_check_input_scales(csph_sim *sim, int energy_from) {
  const int64_t st = sim->stride;
  const int dim = sim->dim;
  const double *m = CSPH_R(sim, M), *rho = CSPH_R(sim, RHO), *h = CSPH_R(sim, H), *p = CSPH_R(sim, P);
  const double *e = CSPH_R(sim, E_INT), *v = CSPH_R(sim, V);
  for (int64_t i = 0; i < sim->n; ++i) {
    if (outside(m[i])) return out_of_range(sim, i, "m", -1, m[i], "");
    if (outside(rho[i])) return out_of_range(sim, i, "rho", -1, rho[i], "");
    if (outside(h[i])) return out_of_range(sim, i, "h", -1, h[i], "");
    const double hd = pow(h[i], dim + 1); /* the kernel gradient scales as 1/h^(d+1) */
    if (outside(hd)) {
      char what[64];
      snprintf(what, sizeof(what), "(h^%d = %.3g) ", dim + 1, hd);
      return out_of_range(sim, i, "h", -1, h[i], what);
    }
    const int from_p = energy_from == CSPH_INIT_FROM_PRESSURE; /* the given one first */
    const double given = from_p ? p[i] : e[i], derived = from_p ? e[i] : p[i];
    if (too_large(given)) return above_range(sim, i, from_p ? "p" : "e", -1, given, "");
    if (too_large(derived)) return above_range(sim, i, from_p ? "e" : "p", -1, derived, "");
    for (int k = 0; k < dim; ++k)
      if (too_large(v[k * st + i])) return above_range(sim, i, "v", k, v[k * st + i], "");
  }
  return CSPH_OK;
}

int csph_check_output_scales(csph_sim *sim) {
  const int64_t bad = csph_state_outputs(sim);
  const double *rho = CSPH_R(sim, RHO), *e = CSPH_R(sim, E_INT), *cs = CSPH_R(sim, CS), *z = CSPH_R(sim, Z);
  if (bad >= 0)
    return csph_error(sim->ctx, CSPH_ERR_INPUT,
                      "particle %lld: the EOS gives a non-finite pressure or sound speed (rho = %.17g, e = %.17g)",
                      (long long)CSPH_I64(sim, ID)[bad], rho[bad], e[bad]);
  for (int64_t i = 0; i < sim->n; ++i) {
    if (too_large(cs[i])) return above_range(sim, i, "cs", -1, cs[i], "(the EOS's sound speed) ");
    if (too_large(z[i])) return above_range(sim, i, "Z", -1, z[i], "(the impedance rho c) ");
  }
  return CSPH_OK;
}
