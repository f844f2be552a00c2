/* terms.c - the term mask of a simulation from its settings and materials (terms.def). */
#include "impl.h"

/* The lowest bit of a non-zero mask. */
static int lowest_bit(int mask) { return mask & -mask; }

int csph_terms_of(csph_ctx *ctx, const csph_config *cfg, const csph_material *mats, int nmat, int *terms) {
  const int muscl = cfg->reconstruction == CSPH_RECON_MUSCL;
  /* strength is on when any material is a solid (METHOD 1.3): only then do the stress fields exist */
  int strength = 0;
  for (int k = 0; k < nmat; ++k) strength |= mats[k].shear_modulus > 0.0;
  int t = (muscl ? CSPH_T_MUSCL : 0) | (muscl && cfg->limiter != CSPH_LIM_MINMOD ? CSPH_T_VANLEER : 0) |
          (muscl && cfg->limiter == CSPH_LIM_VANLEER_SHOCK ? CSPH_T_SHOCKLIM : 0) |
          (cfg->correction == CSPH_CORR_TKC ? CSPH_T_TKC : 0) |
          (cfg->kernel == CSPH_KERNEL_WENDLAND_C2 ? CSPH_T_WENDLAND : 0) | (cfg->conduction > 0.0 ? CSPH_T_CONDUCT : 0) |
          (strength ? CSPH_T_STRENGTH : 0);
  /* open interfaces only where two materials can meet; the artificial stress acts on solids only */
  if (strength && nmat > 1 && cfg->interfaces == CSPH_INTERFACE_OPEN) t |= CSPH_T_CONTACT;
  if (strength && cfg->artificial_stress > 0.0) t |= CSPH_T_ARTSTRESS;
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
