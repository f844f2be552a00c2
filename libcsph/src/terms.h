/* terms.h - the term masks of the pair loops and the one rule that says which are valid and
 * which have a compiled variant (terms.def). Used by the variant generator (gen_variants.c), the
 * dispatch, the simulation setup and the tests; plain C99 with no other dependency. */
#ifndef CSPH_TERMS_H
#define CSPH_TERMS_H

enum { /* masks */
#define CSPH_TERM(name, bit, requires, excludes, on, label) CSPH_T_##name = 1 << (bit),
#include "terms.def"
#undef CSPH_TERM
};
enum { /* the number of terms (their bits are 0 .. count - 1) and the mask of them all */
#define CSPH_TERM(name, bit, requires, excludes, on, label) +1
  CSPH_TERM_COUNT = 0
#include "terms.def"
#undef CSPH_TERM
  , CSPH_T_ALL = (1 << CSPH_TERM_COUNT) - 1
};

/* What one term bit requires and excludes, and its label ("" for another value). */
static inline int csph_term_requires(int bit) {
#define CSPH_TERM(name, b, requires, excludes, on, label) \
  if (bit == CSPH_T_##name) return requires;
#include "terms.def"
#undef CSPH_TERM
  return 0;
}
static inline int csph_term_excludes(int bit) {
#define CSPH_TERM(name, b, requires, excludes, on, label) \
  if (bit == CSPH_T_##name) return excludes;
#include "terms.def"
#undef CSPH_TERM
  return 0;
}
static inline const char *csph_term_label(int bit) {
#define CSPH_TERM(name, b, requires, excludes, on, label) \
  if (bit == CSPH_T_##name) return label;
#include "terms.def"
#undef CSPH_TERM
  return "";
}

/* The rule: the first term of mask that lacks what it requires or has what it excludes (its bit),
 * or 0 if mask is valid. */
static inline int csph_terms_conflict(int mask) {
  for (int k = 0; k < CSPH_TERM_COUNT; ++k) {
    const int bit = 1 << k, req = csph_term_requires(bit);
    if ((mask & bit) && ((mask & req) != req || (mask & csph_term_excludes(bit)))) return bit;
  }
  return 0;
}

static inline int csph_terms_valid(int mask) { return mask >= 0 && mask <= CSPH_T_ALL && !csph_terms_conflict(mask); }

/* The terms that only add physics to a scheme (not the reconstruction, the correction, the kernel
 * or strength): compiled variants carry them with the cubic spline only (csph_terms_compiled). */
#define CSPH_T_OPTIONAL \
  (CSPH_T_CONTACT | CSPH_T_ARTSTRESS | CSPH_T_SHOCKLIM | CSPH_T_CONDUCT | CSPH_T_TWOSHOCK | CSPH_T_VISC | CSPH_T_VISCCTL)

/* Research options that run in the generic loop only (no compiled variant: the build stays as it
 * is, and a scene without them pays nothing): the kernel floor, the background pressure, the
 * continuity blend (no preset uses it: docs/theory/strong-shocks.md, "The continuity blend"). */
#define CSPH_T_GENERIC_ONLY (CSPH_T_CORE | CSPH_T_BGPRESS | CSPH_T_CBLEND)

/* Masks with a compiled pair loop: every valid mask with the cubic spline (the default kernel);
 * with the Wendland kernel those without optional terms; none with a generic-only term; the
 * physical viscosity (with or without its control) only without the other optional terms (12 masks
 * more); the limiter of yielded pairs only with the solids' default scheme it comes with
 * (TKC-MUSCL with minmod and the cubic spline; with or without open interfaces and artificial stress:
 * 4 masks more). The others run the generic loop, which the simulation reports
 * (csph_sim_pair_loop): a slowdown is never silent. This keeps the build at 84 variants per
 * geometry (docs/architecture.md). The frictionless prescribed bodies (FREESLIP) have compiled loops
 * in r-z only (csph_terms_compiled_rz). */
static inline int csph_terms_compiled(int mask) {
  return csph_terms_valid(mask) && !(mask & CSPH_T_GENERIC_ONLY) &&
         (!(mask & CSPH_T_WENDLAND) || !(mask & CSPH_T_OPTIONAL)) &&
         (!(mask & CSPH_T_VISC) || !(mask & CSPH_T_OPTIONAL & ~(CSPH_T_VISC | CSPH_T_VISCCTL))) &&
         (!(mask & CSPH_T_PLASTIC) || (mask & (CSPH_T_TKC | CSPH_T_VANLEER | CSPH_T_WENDLAND)) == CSPH_T_TKC) &&
         !(mask & CSPH_T_FREESLIP);
}

/* The masks with a compiled pair loop of the axisymmetric (r-z) geometry, few to keep the build
 * short: first-order and TKC-MUSCL gas and strength (minmod, the solids' default; with or without
 * the open interfaces of a rigid wall or a second body; TKC-MUSCL strength with or without the
 * limiter of yielded pairs), TKC-MUSCL gas with van Leer, the fluid
 * shock scheme (tkc-muscl-shock: vanleer-shock and heat conduction) and the viscous fluid
 * (TKC-MUSCL with van Leer, with and without the viscosity control), with the cubic spline; and
 * TKC-MUSCL strength against a frictionless prescribed body (FREESLIP, with open interfaces, with and
 * without the limiter of yielded pairs: the rod on an anvil). The others run the generic loop
 * (reported). */
static inline int csph_terms_compiled_rz(int mask) {
  const int solid = mask & (CSPH_T_STRENGTH | CSPH_T_CONTACT | CSPH_T_PLASTIC | CSPH_T_FREESLIP), rest = mask & ~solid;
  const int muscl_vanleer = CSPH_T_TKC | CSPH_T_MUSCL | CSPH_T_VANLEER;
  return csph_terms_valid(mask) &&
         (!(mask & CSPH_T_FREESLIP) || (rest == (CSPH_T_TKC | CSPH_T_MUSCL) && (mask & CSPH_T_CONTACT))) &&
         (rest == 0 || rest == (CSPH_T_TKC | CSPH_T_MUSCL) ||
          (!solid && (rest == muscl_vanleer || rest == (muscl_vanleer | CSPH_T_SHOCKLIM | CSPH_T_CONDUCT) ||
                      rest == (muscl_vanleer | CSPH_T_VISC) || rest == (muscl_vanleer | CSPH_T_VISC | CSPH_T_VISCCTL))));
}

/* The terms the gradient pre-pass depends on (0: it does not run): L_a with TKC, the particle
 * gradients with MUSCL, the velocity gradient with the physical viscosity (METHOD 6.1), the
 * Shepard sum of the viscosity control (its free-surface test), the face normal of the free particles
 * beside a frictionless prescribed body (wall_n, FREESLIP), the
 * gradient of S with MUSCL and strength, the kernel and its floor. */
static inline int csph_terms_gradient(int mask) {
  if (!(mask & (CSPH_T_TKC | CSPH_T_MUSCL | CSPH_T_VISC | CSPH_T_FREESLIP))) return 0;
  return mask & (CSPH_T_TKC | CSPH_T_MUSCL | CSPH_T_VISC | CSPH_T_VISCCTL | CSPH_T_WENDLAND | CSPH_T_CORE | CSPH_T_FREESLIP |
                 ((mask & CSPH_T_MUSCL) ? CSPH_T_STRENGTH | CSPH_T_TWOSHOCK : 0));
}

#endif /* CSPH_TERMS_H */
