/* Pair antisymmetry of every compiled pair-loop variant and of the generic loop (METHOD 3.7): for
 * two particles in random states, the mass-weighted momentum and energy that one receives from the
 * pair are the negatives of what the other receives, to the round-off of the products that weight
 * them (the continuity and velocity-gradient terms carry C_a and are not antisymmetric).
 *
 * Scene: two particles within each other's support, free boundaries, a scheme whose fields cover
 * every term (TKC, MUSCL, strength, artificial stress). After init the pre-pass results and the
 * stresses are overwritten with random values (symmetric positive corrections C, random gradients,
 * deviators and artificial stresses), so every term of every variant has work to do; half the
 * draws put the particles in two materials (first order, open interface), half in one; each particle
 * has yielded or not (eps_p), and the draws go through the plastic_limiter's kinds and parts. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "flux_common.h"
#include "pair/conduction.h"
#include "pressure_range.h"
#include "scenes.h"

static void randomise(csph_sim *sim, uint64_t *seed) {
  const int dim = sim->dim;
  const int64_t st = sim->stride;
  for (int64_t i = 0; i < 2; ++i) {
    double *kgc = CSPH_R(sim, KGC), *gv = CSPH_R(sim, GRAD_V), *gp = CSPH_R(sim, GRAD_P), *gS = CSPH_R(sim, GRAD_S);
    double *S = CSPH_R(sim, S), *R = CSPH_R(sim, R_ART), *v = CSPH_R(sim, V);
    for (int a = 0; a < dim; ++a)
      for (int b = a; b < dim; ++b) {
        const double c = (a == b ? 1.0 : 0.0) + 0.3 * (test_rand(seed) - 0.5);
        kgc[(a * dim + b) * st + i] = kgc[(b * dim + a) * st + i] = c;
      }
    for (int k = 0; k < dim * dim; ++k) gv[k * st + i] = test_rand(seed) - 0.5;
    for (int k = 0; k < dim; ++k) {
      gp[k * st + i] = test_rand(seed) - 0.5;
      v[k * st + i] = test_rand(seed) - 0.5;
    }
    for (int k = 0; k < 6 * dim; ++k) gS[k * st + i] = test_rand(seed) - 0.5;
    double s[6], tr = 0.0;
    for (int k = 0; k < 6; ++k) s[k] = test_rand(seed) - 0.5;
    for (int k = 0; k < 3; ++k) tr += s[k] / 3.0;
    for (int k = 0; k < 6; ++k) S[k * st + i] = s[k] - (k < 3 ? tr : 0.0);
    for (int k = 0; k < 6; ++k) R[k * st + i] = 0.2 * (test_rand(seed) - 0.5);
    /* Shepard sums on both sides of the viscosity control's free-surface threshold 0.98 */
    CSPH_R(sim, SUPPORT)[i] = 0.9 + 0.2 * test_rand(seed);
    /* yielded or not: the yielded pairs' contact and their plastic_limiter */
    CSPH_R(sim, EPS_P)[i] = test_rand(seed) < 0.5 ? 0.0 : 0.2 * test_rand(seed);
  }
  test_pressure_range(sim, seed);
}

/* F_ab of the two particles of sim (index 0 and 1), as the pair loop computes it (METHOD 2.2). */
static double pair_F(const csph_sim *sim, int mask) {
  const double *x = CSPH_R(sim, X), *h = CSPH_R(sim, H);
  const int wendland = (mask & CSPH_T_WENDLAND) != 0;
  double r2 = 0.0;
  for (int k = 0; k < sim->dim; ++k) r2 += (x[k * sim->stride + 1] - x[k * sim->stride]) * (x[k * sim->stride + 1] - x[k * sim->stride]);
  const double hab = 0.5 * (h[0] + h[1]);
  return -csph_kernel_sigma(wendland, sim->dim) / pow(hab, sim->dim + 1) * csph_kernel_dw(wendland, sim->dim, sqrt(r2) / hab);
}

/* |x + y| within tol of the scale */
static int opposite(double x, double y, double tol, double scale) { return fabs(x + y) <= tol * scale; }

int main(void) {
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create(&ctx));
  OK(ctx, csph_ctx_set_threads(ctx, 1));
  /* each side is a product of about five rounded factors (w, 1/rho, m, T*, U*): 8 eps bounds the
   * difference of the two roundings. A clone with FMA (v3, v4, native) rounds a fused a*b+c once,
   * and the two sides fuse different products where the roles of a and b swap (a's term is the
   * addend on one side, b's on the other), so a factor that is a sum with cancellation carries a
   * rounding of its terms, not of itself: 64 eps there (worst seen 43 eps, a 3D draw). */
  const double tol_generic = 8.0 * DBL_EPSILON, tol_fused = 64.0 * DBL_EPSILON;
  int checked = 0, exchanged = 0;
  uint64_t seed = 2024;
  for (int dim = 1; dim <= 3; ++dim)
    for (int draw = 0; draw < 8; ++draw) {
      csph_config cfg;
      OK(ctx, csph_config_default(&cfg, dim));
      cfg.reconstruction = CSPH_RECON_MUSCL;
      cfg.correction = CSPH_CORR_TKC;
      cfg.artificial_stress = 0.5;
      cfg.interfaces = CSPH_INTERFACE_OPEN;
      csph_material gas, solid;
      csph_material_default(&gas);
      csph_material_default(&solid);
      solid.eos = CSPH_EOS_STIFFENED;
      solid.gamma = 2.0;
      solid.p_inf = 1.0;
      solid.p_min = -INFINITY;
      solid.shear_modulus = 0.5;
      csph_sim *sim;
      int id;
      OK(ctx, csph_sim_create(ctx, &cfg, &sim));
      OK(ctx, csph_sim_add_material(sim, &solid, &id));
      OK(ctx, csph_sim_add_material(sim, &gas, &id));
      OK(ctx, csph_sim_resize(sim, 2));
      /* the fields the VISC and VISCCTL variants read (grad_v, support: the library has them only
       * in viscous scenes, which exclude strength; wall_n is read only with prescribed particles) */
      sim->need |= CSPH_NEED_VISC | CSPH_NEED_VISCCTL | CSPH_NEED_TWOSHOCK_MUSCL; /* and the two-shock MUSCL pressure range */
      OK(ctx, csph_parts_reset(sim, 2));
      sim->cfg.conduction = 0.7; /* read by the CONDUCT variants (refused with strength at resize) */
      sim->cfg.conduction_pairs = draw % 3 == 0 ? CSPH_COND_APPROACHING : CSPH_COND_ALL; /* its pair test is odd too */
      sim->cfg.continuity_blend = 0.3; /* read by the CBLEND variants (continuity only: dv and dE keep u*) */
      sim->cfg.continuity_blend_mach = draw % 2 ? 0.0 : 0.5;
      sim->cfg.background_pressure = 0.4; /* read by the BGPRESS variants: T* + p_ref n~ must stay odd */
      sim->cfg.plastic_limiter = draw % 5; /* CSPH_PLIM_SAME, _MINMOD, ..., _SUPERBEE */
      sim->cfg.plastic_limiter_parts = (draw >> 2) & 1 ? CSPH_PPARTS_TANGENTIAL : CSPH_PPARTS_ALL;
      int64_t st;
      double *x = test_field(ctx, sim, "x", &st), *m = test_field(ctx, sim, "m", NULL);
      double *rho = test_field(ctx, sim, "rho", NULL), *p = test_field(ctx, sim, "p", NULL);
      double *h = test_field(ctx, sim, "h", NULL);
      int32_t *mat = test_field(ctx, sim, "mat", NULL);
      double r = 0.0;
      for (int k = 0; k < dim; ++k) {
        x[k * st + 1] = test_rand(&seed) - 0.5;
        r += x[k * st + 1] * x[k * st + 1];
      }
      for (int k = 0; k < dim; ++k) x[k * st + 1] *= (0.6 + 1.2 * test_rand(&seed)) / sqrt(r); /* 0.6 h .. 1.8 h */
      for (int i = 0; i < 2; ++i) {
        m[i] = 0.5 + test_rand(&seed);
        rho[i] = 0.8 + 0.4 * test_rand(&seed);
        p[i] = 0.5 + test_rand(&seed);
        h[i] = 1.0;
        mat[i] = draw % 2 ? i : 0;
      }
      OK(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE));
      CHECK(sim->nb_start[1] - sim->nb_start[0] == 1 && sim->nb_start[2] - sim->nb_start[1] == 1);
      randomise(sim, &seed);
      const double *dv = CSPH_R(sim, DV), *dE = CSPH_R(sim, DE), *e = CSPH_R(sim, E_INT);
      m = CSPH_R(sim, M);
      rho = CSPH_R(sim, RHO);
      p = CSPH_R(sim, P);
      mat = CSPH_I32(sim, MAT);
      for (int mask = 0; mask <= CSPH_T_ALL; ++mask) {
        if (!csph_terms_valid(mask)) continue;
        for (int isa = 0; isa < csph_isa_count(); ++isa)
        for (int generic = 0; generic < 2; ++generic) {
          if (!csph_isa_runs(isa)) continue;
          const double tol = strcmp(csph_isa_name(isa), "generic") == 0 ? tol_generic : tol_fused;
          int compiled;
          csph_pair_loop fn = csph_flux_loop(isa, dim, mask, &compiled);
          if (generic) csph_flux_generic(isa, sim, mask);
          else if (compiled) fn(sim, mask);
          else continue;
          /* the energy sums the work T*.U* and the conduction, which may partly cancel: the scale
           * is the larger of the sum and the conduction alone */
          const double cond = (mask & CSPH_T_CONDUCT) ? m[0] * csph_conduction_rate(sim->cfg.conduction, mat[0] == mat[1],
                                                                                   m[1], rho[0], rho[1], p[0], p[1], e[0],
                                                                                   e[1], pair_F(sim, mask))
                                                      : 0.0;
          int ok = opposite(m[0] * dE[0], m[1] * dE[1], tol, fmax(fmax(fabs(m[0] * dE[0]), fabs(m[1] * dE[1])), fabs(cond)));
          for (int k = 0; k < dim; ++k)
            ok &= opposite(m[0] * dv[k * st], m[1] * dv[k * st + 1], tol, fmax(fabs(m[0] * dv[k * st]), fabs(m[1] * dv[k * st + 1])));
          /* the pair exchanges momentum, except across an open interface in tension */
          const int parted = (mask & CSPH_T_CONTACT) && mat[0] != mat[1] && dv[0] == 0.0;
          ok &= fabs(dv[0]) > 0.0 || parted;
          exchanged += !parted;
          if (!ok)
            fprintf(stderr, "%s %dD mask %d (%s loop, draw %d): m dv = %.17g / %.17g, m dE = %.17g / %.17g\n", csph_isa_name(isa), dim, mask,
                    generic ? "generic" : "compiled", draw, m[0] * dv[0], m[1] * dv[1], m[0] * dE[0], m[1] * dE[1]);
          CHECK(ok);
          checked++;
        }
      }
      csph_sim_destroy(&sim);
    }
  CHECK(exchanged > checked / 2);
  printf("%d pair evaluations (%d exchanging momentum) antisymmetric to %g relative (%g with FMA)\n", checked, exchanged,
         tol_generic, tol_fused);
  csph_ctx_destroy(&ctx);
  CHECK_DONE();
}
