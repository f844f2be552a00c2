/* flux_common.h - what the per-geometry loop files (flux_1d.c, flux_2d.c, flux_3d.c, flux_rz.c) share. */
#ifndef CSPH_FLUX_COMMON_H
#define CSPH_FLUX_COMMON_H

#include <math.h>

#include "csph_variants.h"
#include "impl.h"
#include "kernel.h"
#include "lanes.h"
#include "linalg.h"
#include "pair/reconstruct.h"
#include "terms.h"

#define CSPH_CAT_(a, b) a##b
#define CSPH_CAT(a, b) CSPH_CAT_(a, b)

/* The parallel loop over the real particles of sim: range(&fv, lo, hi, arg) for each part
 * [lo, hi), fv the flux view of sim. The range functions hold the particle loops with a literal
 * term mask (OpenMP outlines a parallel region before constants propagate, so a mask passed into
 * the region would leave run-time branches); the file holding them is compiled once per
 * instruction-set clone (CSPH_ISA_CLONES). The split: by default each thread takes one contiguous range of particles with
 * about equal neighbour-list work (csph_pair_split), which keeps a thread on its own part of the
 * domain, as a static schedule does, and balances scenes with dense regions. A build with
 * -DCSPH_PAIR_SCHEDULE=static|guided|dynamic uses an OpenMP loop over blocks of CSPH_BLOCK
 * particles with that schedule instead (benchmarks/schedule/run.sh, docs/performance.md
 * "Threads"). Results do not depend on the split: each particle's sums have a fixed order. */
#define CSPH_BLOCK 128
#define CSPH_PRAGMA_(text) _Pragma(#text)
#define CSPH_PRAGMA(text) CSPH_PRAGMA_(text)
#ifdef CSPH_PAIR_SCHEDULE
#define CSPH_BLOCK_LOOP(range, arg)                                                      \
  {                                                                                      \
    csph_flux_view fv;                                                                   \
    csph_flux_view_init(sim, &fv);                                                       \
    const int64_t n_ = sim->n, blocks_ = (n_ + CSPH_BLOCK - 1) / CSPH_BLOCK;             \
    CSPH_PRAGMA(omp parallel for schedule(CSPH_PAIR_SCHEDULE) num_threads(csph_team(sim->ctx, sim->n))) \
    for (int64_t c = 0; c < blocks_; ++c)                                                \
      range(&fv, c * CSPH_BLOCK, (c + 1) * CSPH_BLOCK < n_ ? (c + 1) * CSPH_BLOCK : n_, arg); \
  }
#else
#define CSPH_BLOCK_LOOP(range, arg)                                                      \
  {                                                                                      \
    csph_flux_view fv;                                                                   \
    csph_flux_view_init(sim, &fv);                                                       \
    CSPH_PRAGMA(omp parallel num_threads(csph_team(sim->ctx, sim->n)))                   \
    {                                                                                    \
      const int parts_ = csph_thread_count(), t_ = csph_thread_id();                    \
      range(&fv, csph_pair_split(sim, t_, parts_), csph_pair_split(sim, t_ + 1, parts_), arg); \
    }                                                                                    \
  }
#endif

#if defined(__GNUC__)
#define CSPH_ALWAYS_INLINE __attribute__((always_inline))
#else
#define CSPH_ALWAYS_INLINE
#endif

/* The fields the pair loops read and those they write: (member of the flux view, field id of
 * fields.def), in the order of the struct. */
#define CSPH_FLUX_INPUTS(F)                                                                        \
  F(x, X) F(v, V) F(m, M) F(rho, RHO) F(p, P) F(e, E_INT) F(cs, CS) F(cl, CL) F(vol, VOL) F(Z, Z) \
  F(Zt, ZT) F(h, H) F(kgc, KGC) F(gv, GRAD_V) F(gp, GRAD_P) F(gS, GRAD_S) F(S, S) F(Rart, R_ART) \
  F(wall_n, WALL_N) F(support, SUPPORT) F(eps_p, EPS_P) F(hoop_v, HOOP_V) \
  F(p_min, P_MIN) F(p_max, P_MAX)
#define CSPH_FLUX_OUTPUTS(F)                                                                          \
  F(deps, DEPS) F(dv, DV) F(dE, DE) F(vsig, VSIG) F(vgrad, VGRAD) F(kgc_out, KGC) F(gv_out, GRAD_V) \
  F(gp_out, GRAD_P) F(gS_out, GRAD_S) F(hoop, HOOP) F(wall_n_out, WALL_N) \
  F(support_out, SUPPORT) F(p_min_out, P_MIN) F(p_max_out, P_MAX)

/* Raw pointers of everything the pair loops read and write (DESIGN section 4: kernels see
 * only SoA arrays). Fields a scheme does not use are NULL. */
typedef struct csph_flux_view {
  int64_t st;
#define CSPH_VIEW_INPUT(member, id) const double *member;
  CSPH_FLUX_INPUTS(CSPH_VIEW_INPUT)
#undef CSPH_VIEW_INPUT
  double inv_w_dp;   /* 1 / w(dp/h), dp = h/k_h the particle spacing: scale of the artificial stress's f_ab */
  const csph_config *cfg; /* the settings: the coefficients of the optional terms */
  const double *shock_slopes; /* alpha, beta per material (csph_eos_shock_slopes), two-shock solver */
  const double *viscosity;    /* dynamic viscosity per material, the viscous stress (METHOD 6.1) */
  const double *p_lowest;     /* the bottom of each material's EOS range (csph_eos_p_lowest), MUSCL */
  const int32_t *prescribed;  /* 1 for a material with prescribed motion (a wall of the viscous gradient), else 0 */
  int walls;                  /* a material has prescribed motion */
  csph_limiter_family plastic; /* the limiter of the pairs with a yielded particle (term PLASTIC, plastic_limiter) */
  int plastic_normal; /* 1: their normal components take it too (plastic_limiter_parts all), 0: the tangential ones only */
  double ctl_kappa;  /* the share of the pairs' shear dissipation the viscosity control removes (METHOD 6.3) */
  double q_core;     /* the pair weights take F(max(q, q_core)): 0, or the kernel's peak (kernel_core) */
  const int64_t *id, *start;
  const int32_t *mat, *list;
  int32_t open_bits; /* open interfaces: a pair whose material ids differ in these bits is open */
  int32_t body_bits; /* the bits of a material id that name the material (not the rigid-image mark) */
#define CSPH_VIEW_OUTPUT(member, id) double *member;
  CSPH_FLUX_OUTPUTS(CSPH_VIEW_OUTPUT)
#undef CSPH_VIEW_OUTPUT
} csph_flux_view;
void csph_flux_view_init(csph_sim *sim, csph_flux_view *fv);

/* The instruction-set clones of this build (libcsph/meson.build), in the order of their index
 * (isa.c): the loop files are compiled once per clone with -DCSPH_ISA=<name>, and every symbol
 * they export carries the clone's name as a suffix (CSPH_ISA_SYM). */
#ifdef CSPH_DISPATCH
#define CSPH_ISA_CLONES(X) X(generic) X(v3) X(v4)
#else
#define CSPH_ISA_CLONES(X) X(CSPH_ISA_ONLY)
#endif
#ifdef CSPH_ISA
#define CSPH_ISA_SYM(name) CSPH_CAT(name, CSPH_CAT(_, CSPH_ISA))
#endif

/* The loops of each geometry and clone (flux_loop.inc, gradient_loop.inc): lists of the compiled
 * variants, each with its term mask, in increasing mask order and ended by mask -1 (a list, not a
 * table indexed by mask: with 17 term bits that would be 2^17 mostly empty entries per loop and
 * clone), and the generic loops with the mask as a
 * run-time value; the axisymmetric geometry has its own pair loops and the 2D gradient pre-pass
 * (flux_rz.c). */
#define CSPH_GEOMETRY_LOOPS(g, isa)                                              \
  extern const csph_loop_entry csph_flux_table_##g##_##isa[];                    \
  void csph_flux_generic_##g##_##isa(csph_sim *sim, int terms);
#define CSPH_GRADIENT_LOOPS(g, isa)                                              \
  extern const csph_loop_entry csph_gradient_table_##g##_##isa[];                \
  void csph_gradient_generic_##g##_##isa(csph_sim *sim, int terms);
#define CSPH_CLONE_LOOPS_(isa)                                                                          \
  CSPH_GEOMETRY_LOOPS(1, isa) CSPH_GEOMETRY_LOOPS(2, isa) CSPH_GEOMETRY_LOOPS(3, isa) CSPH_GEOMETRY_LOOPS(rz, isa) \
  CSPH_GRADIENT_LOOPS(1, isa) CSPH_GRADIENT_LOOPS(2, isa) CSPH_GRADIENT_LOOPS(3, isa)
#define CSPH_CLONE_LOOPS(isa) CSPH_CLONE_LOOPS_(isa)
CSPH_ISA_CLONES(CSPH_CLONE_LOOPS)
#undef CSPH_CLONE_LOOPS
#undef CSPH_CLONE_LOOPS_
#undef CSPH_GRADIENT_LOOPS
#undef CSPH_GEOMETRY_LOOPS

#endif /* CSPH_FLUX_COMMON_H */
