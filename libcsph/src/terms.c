/* terms.c - the term mask of a simulation from its settings and materials (terms.def). */
#include "impl.h"

/* The lowest bit of a non-zero mask. */
static int lowest_bit(int mask) { return mask & -mask; }

int csph_terms_of(csph_ctx *ctx, const csph_config *cfg, const csph_material *mats, int nmat, int *terms) {
  const int muscl = cfg->reconstruction == CSPH_RECON_MUSCL;
  /* strength is on when any material is a solid (METHOD 1.3): only then do the stress fields exist */
  int strength = 0;
  for (int k = 0; k < nmat; ++k) strength |= mats[k].shear_modulus > 0.0;
  /* a solid that can yield: its pairs with a yielded particle may take a limiter of their own (PLASTIC;
   * a 1D pair has no tangential component for plastic_limiter_parts "tangential") */
  int yielding = 0;
  for (int k = 0; k < nmat; ++k) yielding |= mats[k].shear_modulus > 0.0 && mats[k].yield_stress < INFINITY;
  int viscous = 0; /* the physical viscous stress (METHOD 6.1): grad_v and the viscous pair term */
  for (int k = 0; k < nmat; ++k) viscous |= mats[k].viscosity > 0.0;
  int rigid = 0; /* a rigid wall: its images are open interfaces (boundaries.h) */
  for (int k = 0; k < 3; ++k) rigid |= cfg->bc_lo[k] == CSPH_BC_RIGID || cfg->bc_hi[k] == CSPH_BC_RIGID;
  int slip = 0; /* a prescribed body without strength: frictionless (FREESLIP, flux_loop.inc slip_velocities) */
  for (int k = 0; k < nmat; ++k) slip |= mats[k].motion == CSPH_MOTION_PRESCRIBED && !(mats[k].shear_modulus > 0.0);
  int t = 0;
#define CSPH_TERM(name, bit, requires, excludes, on, label) \
  if (on) t |= CSPH_T_##name;
#include "terms.def"
#undef CSPH_TERM
  const int bad = csph_terms_conflict(t);
  if (bad) {
    const int excluded = t & csph_term_excludes(bad), missing = csph_term_requires(bad) & ~t;
    return excluded ? csph_error(ctx, CSPH_ERR_UNSUPPORTED, "%s cannot be combined with %s", csph_term_label(bad),
                                 csph_term_label(lowest_bit(excluded)))
                    : csph_error(ctx, CSPH_ERR_UNSUPPORTED, "%s needs %s", csph_term_label(bad),
                                 csph_term_label(lowest_bit(missing)));
  }
  *terms = t;
  return CSPH_OK;
}
