/* Every compiled pair-loop variant (one per geometry and term mask of csph_terms_compiled, terms.h;
 * for r-z csph_terms_compiled_rz), in every instruction-set clone this CPU runs (isa.c), gives the
 * rates of the reference: the generic loop (the mask as a run-time value) of the first clone, the
 * x86-64 baseline of a dispatching build.
 *
 * Scene: a random-state periodic box (jittered lattice, random rho, p, v) of two materials, a
 * gas and a solid with a random deviatoric stress, so that every term has work to do: the MUSCL
 * reconstruction (and its first-order rule across the interface), TKC, the strength tractions,
 * the yielded pairs (half the solid with eps_p > 0) and their limiter.
 * The simulation's own scheme is TKC + MUSCL, so the pre-pass fields (kgc, grad_v, grad_p) exist
 * and are filled; one step is taken, then csph_rhs refreshes the whole state (EOS, ghosts,
 * pre-pass) and the two loops run on it in turn. Outputs: deps, dv, dE, vsig, and the contact
 * velocity gradient with strength.
 *
 * Bitwise holds where the compiler cannot fuse a*b+c: the generic clone (no FMA in the x86-64
 * baseline, contraction off). The v3 and v4 clones and a -Dnative=true build fuse products into
 * FMA (one rounding instead of two), so there the values must agree to 64 ulps of the largest
 * output instead: each output sums some 50-100 pair terms of at most its size, each term a few
 * roundings apart, which is far below 64 ulps of the largest output (worst seen printed below),
 * and far above it for any change of the formula. */
#include <float.h>
#include <stdlib.h>

#include "flux_common.h"
#include "pressure_range.h"
#include "scenes.h"

typedef struct {
  int field;
  int ncomp;
} output;

static csph_sim *two_material_box(csph_ctx *ctx, int dim, int wendland, int n, uint64_t seed) {
  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, dim));
  cfg.kernel = wendland ? CSPH_KERNEL_WENDLAND_C2 : CSPH_KERNEL_CUBIC;
  cfg.reconstruction = CSPH_RECON_MUSCL;
  cfg.correction = CSPH_CORR_TKC;
  cfg.artificial_stress = 0.3; /* the field R_art exists for the ARTSTRESS variants */
  for (int k = 0; k < dim; ++k) {
    cfg.bc_lo[k] = cfg.bc_hi[k] = CSPH_BC_PERIODIC;
    cfg.box_hi[k] = 1.0;
  }
  csph_sim *sim;
  OK(ctx, csph_sim_create(ctx, &cfg, &sim));
  csph_material gas, solid;
  csph_material_default(&gas);
  csph_material_default(&solid);
  solid.eos = CSPH_EOS_STIFFENED;
  solid.gamma = 2.0;
  solid.p_inf = 1.0;
  solid.p_min = -INFINITY;
  solid.shear_modulus = 0.5;
  int id;
  OK(ctx, csph_sim_add_material(sim, &gas, &id));
  OK(ctx, csph_sim_add_material(sim, &solid, &id)); /* before resize: the stress fields exist */
  int64_t total = 1, st;
  for (int k = 0; k < dim; ++k) total *= n;
  OK(ctx, csph_sim_resize(sim, total));
  /* the fields the VISC and VISCCTL variants read (wall_n, support; the library has them only in
   * viscous scenes, which exclude strength) and the two-shock MUSCL ones' pressure range */
  sim->need |= CSPH_NEED_VISC | CSPH_NEED_VISCCTL | CSPH_NEED_TWOSHOCK_MUSCL;
  OK(ctx, csph_parts_reset(sim, total));
  /* the coefficient the CONDUCT variants read (set after resize: the library refuses it in a scene
   * with strength) */
  sim->cfg.conduction = 0.3;
  sim->cfg.continuity_blend = 0.3; /* read by the CBLEND variants; below the Mach number 0.5 some pairs */
  sim->cfg.continuity_blend_mach = 0.5; /* take a share of it, the faster ones all of it */
  /* and the viscosities the VISC variants read (the library refuses them with strength too) */
  sim->viscosity[0] = 0.3;
  sim->viscosity[1] = 0.2;
  double *x = test_field(ctx, sim, "x", &st), *v = test_field(ctx, sim, "v", NULL);
  double *m = test_field(ctx, sim, "m", NULL), *rho = test_field(ctx, sim, "rho", NULL);
  double *p = test_field(ctx, sim, "p", NULL);
  int32_t *mat = test_field(ctx, sim, "mat", NULL);
  const double dx = 1.0 / n;
  for (int64_t i = 0; i < total; ++i) {
    int64_t c = i;
    for (int k = 0; k < dim; ++k, c /= n) {
      x[k * st + i] = ((double)(c % n) + 0.5 + 0.4 * (test_rand(&seed) - 0.5)) * dx;
      v[k * st + i] = 0.6 * (test_rand(&seed) - 0.5);
    }
    mat[i] = x[i] < 0.5 ? 1 : 0;
    rho[i] = 0.8 + 0.4 * test_rand(&seed);
    p[i] = 0.5 + test_rand(&seed);
    m[i] = rho[i] * pow(dx, dim);
  }
  OK(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE));
  OK(ctx, csph_sim_advance(sim, 1e30, 1, 0.0));
  /* a random deviatoric stress (|S| < 2) in the solid, in tension where it exceeds p */
  double *S = test_field(ctx, sim, "S", &st);
  mat = test_field(ctx, sim, "mat", NULL);
  for (int64_t i = 0; i < total; ++i)
    if (mat[i] == 1) {
      double s[6];
      for (int k = 0; k < 6; ++k) s[k] = 4.0 * (test_rand(&seed) - 0.5);
      double tr = (s[0] + s[1] + s[2]) / 3.0;
      for (int k = 0; k < 3; ++k) s[k] -= tr;
      for (int k = 0; k < 6; ++k) S[k * st + i] = s[k];
    }
  /* half the solid yielded (eps_p > 0: the yielded pairs' contact), and the limiter of yielded pairs
   * the PLASTIC variants read: superbee in all components (MC in the tangential ones in 2D) */
  double *eps_p = test_field(ctx, sim, "eps_p", NULL);
  for (int64_t i = 0; i < total; ++i) eps_p[i] = mat[i] == 1 && test_rand(&seed) < 0.5 ? 0.1 * test_rand(&seed) : 0.0;
  sim->cfg.plastic_limiter = dim == 2 ? CSPH_PLIM_MC : CSPH_PLIM_SUPERBEE;
  sim->cfg.plastic_limiter_parts = dim == 2 ? CSPH_PPARTS_TANGENTIAL : CSPH_PPARTS_ALL;
  /* the viscosity control's bit: the pre-pass fills support (the jittered lattice's Shepard sums
   * put pairs on both sides of its threshold) and the view gets the control's coefficients */
  sim->terms |= CSPH_T_VISCCTL;
  OK(ctx, csph_rhs(sim));
  test_pressure_range(sim, &seed);
  return sim;
}

/* The r-z counterpart: the random-state box of the conservation test in r-z (the axis mirror,
 * a symmetry plane at r = 1, periodic z, ring masses), an elastoplastic solid (the fields of the
 * strength variants exist; the gas variants read its pressure), under TKC + MUSCL, five steps
 * taken (a deviatoric stress with a hoop component S_tt). The viscous variants read a viscosity
 * and the control's Shepard sum, which the library has only in viscous scenes (they exclude
 * strength): set here, with the fields reallocated for them. */
static csph_sim *rz_box(csph_ctx *ctx, int n, uint64_t seed) {
  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, CSPH_GEOM_RZ));
  cfg.reconstruction = CSPH_RECON_MUSCL;
  cfg.correction = CSPH_CORR_TKC;
  const csph_material solid = test_plastic_solid();
  csph_sim *sim = test_random_box_of(ctx, &cfg, n, 0.4, seed, &solid);
  OK(ctx, csph_sim_advance(sim, 1e30, 5, 0.0));
  /* the limiter of yielded pairs the PLASTIC variants read (the solids' default) */
  sim->cfg.plastic_limiter = CSPH_PLIM_SUPERBEE;
  sim->cfg.plastic_limiter_parts = CSPH_PPARTS_TANGENTIAL;
  sim->need |= CSPH_NEED_VISC | CSPH_NEED_VISCCTL | CSPH_NEED_VISC_RZ | CSPH_NEED_TWOSHOCK_MUSCL;
  OK(ctx, csph_fields_reserve(sim, sim->cap + 1, sim->n));
  sim->viscosity[0] = 0.05;
  sim->terms |= CSPH_T_VISCCTL;
  OK(ctx, csph_rhs(sim));
  test_pressure_range(sim, &seed);
  return sim;
}

/* 1 if the artificial stress R_art of some particle is non-zero (the ARTSTRESS variants have work). */
static int has_artificial_stress(const csph_sim *sim) {
  const double *R = sim->field[CSPH_F_R_ART];
  for (int c = 0; c < 6; ++c)
    for (int64_t i = 0; i < sim->n; ++i)
      if (R[c * sim->stride + i] != 0.0) return 1;
  return 0;
}

/* 1 if some particles have yielded and some not (the PLASTIC variants take both limiters). */
static int has_yielded_and_elastic(const csph_sim *sim) {
  const double *eps_p = sim->field[CSPH_F_EPS_P];
  int64_t yielded = 0;
  for (int64_t i = 0; i < sim->n; ++i) yielded += eps_p[i] > 0.0;
  return yielded > 0 && yielded < sim->n;
}

/* Copy the outputs of the real particles into buf, then poison them so that the next loop
 * has to write every value itself. */
static void take_outputs(csph_sim *sim, const output *out, int nout, double *buf) {
  size_t off = 0;
  for (int f = 0; f < nout; ++f)
    for (int k = 0; k < out[f].ncomp; ++k) {
      double *row = (double *)sim->field[out[f].field] + k * sim->stride;
      memcpy(buf + off, row, (size_t)sim->n * sizeof(double));
      memset(row, 0xff, (size_t)sim->n * sizeof(double)); /* a NaN pattern */
      off += (size_t)sim->n;
    }
}

/* Run fn and the reference loop on sim and compare the outputs: bitwise, or to 64 ulps of the
 * largest output; the worst difference in units of that is kept in *ulps. */
static int agree(csph_sim *sim, csph_pair_loop fn, csph_pair_loop ref, int mask, const output *out, int nout,
                 int bitwise, double *ulps, const char *label) {
  size_t len = 0;
  for (int f = 0; f < nout; ++f) len += (size_t)sim->n * (size_t)out[f].ncomp;
  double *a = malloc(len * sizeof(double)), *b = malloc(len * sizeof(double));
  if (!a || !b) exit(1);
  fn(sim, mask);
  take_outputs(sim, out, nout, a);
  ref(sim, mask);
  take_outputs(sim, out, nout, b);
  int finite = 1;
  double largest = 0.0, worst = 0.0;
  for (size_t i = 0; i < len; ++i) {
    finite &= isfinite(a[i]) != 0;
    largest = fmax(largest, fabs(a[i]));
    worst = fmax(worst, fabs(a[i] - b[i]));
  }
  const int same = bitwise ? memcmp(a, b, len * sizeof(double)) == 0 : worst <= 64.0 * DBL_EPSILON * largest;
  if (largest > 0.0) *ulps = fmax(*ulps, worst / (DBL_EPSILON * largest));
  if (!same) {
    size_t i = 0;
    while (memcmp(a + i, b + i, sizeof(double)) == 0) ++i;
    fprintf(stderr, "%s mask %2d: variant and reference differ first at value %zu of %zu: %.17g vs %.17g\n", label,
            mask, i, len, a[i], b[i]);
  }
  CHECK(finite);
  CHECK(largest > 0.0);
  free(a);
  free(b);
  return same;
}

/* the reference: the generic loop of the first clone */
static void reference(csph_sim *sim, int mask) { csph_flux_generic(0, sim, mask); }

int main(void) {
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create(&ctx));
  OK(ctx, csph_ctx_set_threads(ctx, 2));
  const int side[4] = {0, 64, 14, 7};
  const int reference_fuses = strcmp(csph_isa_name(0), "generic") != 0; /* a -Dnative build */
  for (int isa = 0; isa < csph_isa_count(); ++isa) {
    if (!csph_isa_runs(isa)) continue;
    const int bitwise = !reference_fuses && strcmp(csph_isa_name(isa), "generic") == 0;
    int compared = 0, expected = 0;
    double ulps = 0.0;
    for (int dim = 1; dim <= 3; ++dim) {
      csph_sim *sims[2];
      for (int w = 0; w < 2; ++w) {
        sims[w] = two_material_box(ctx, dim, w, side[dim], 77u + 10u * (uint64_t)dim + w);
        CHECK(has_artificial_stress(sims[w]) && has_yielded_and_elastic(sims[w]));
      }
      for (int mask = 0; mask <= CSPH_T_ALL; ++mask) {
        /* every mask has a loop: its compiled variant where the rule of terms.h says so, else the
         * generic loop */
        int compiled = -1;
        csph_pair_loop fn = csph_flux_loop(isa, dim, mask, &compiled);
        CHECK(fn != NULL);
        CHECK(compiled == csph_terms_compiled(mask));
        CHECK(!compiled || csph_terms_valid(mask));
        if (!compiled) continue;
        expected++;
        csph_sim *sim = sims[(mask & CSPH_T_WENDLAND) ? 1 : 0];
        output out[5] = {{CSPH_F_DEPS, 1}, {CSPH_F_DV, dim}, {CSPH_F_DE, 1}, {CSPH_F_VSIG, 1}, {CSPH_F_VGRAD, dim * dim}};
        char label[32];
        snprintf(label, sizeof(label), "%s %dD", csph_isa_name(isa), dim);
        const int same = agree(sim, fn, reference, mask, out, (mask & CSPH_T_STRENGTH) ? 5 : 4, bitwise, &ulps, label);
        CHECK(same);
        compared += same;
      }
      for (int w = 0; w < 2; ++w) csph_sim_destroy(&sims[w]);
    }
    /* r-z: its compiled variants (csph_terms_compiled_rz), the others generic */
    csph_sim *rz = rz_box(ctx, 16, 991u);
    CHECK(has_yielded_and_elastic(rz));
    rz->cfg.conduction = 0.5; /* read by the masks with conduction only (a solid box refuses it at create) */
    for (int mask = 0; mask <= CSPH_T_ALL; ++mask) {
      int compiled = -1;
      csph_pair_loop fn = csph_flux_loop(isa, CSPH_GEOM_RZ, mask, &compiled);
      CHECK(fn != NULL);
      CHECK(compiled == csph_terms_compiled_rz(mask));
      if (!compiled) continue;
      expected++;
      output out[6] = {{CSPH_F_DEPS, 1}, {CSPH_F_DV, 2}, {CSPH_F_DE, 1}, {CSPH_F_VSIG, 1}, {CSPH_F_VGRAD, 4},
                       {CSPH_F_HOOP, 1}};
      char label[32];
      snprintf(label, sizeof(label), "%s r-z", csph_isa_name(isa));
      const int same = agree(rz, fn, reference, mask, out, (mask & CSPH_T_STRENGTH) ? 6 : 4, bitwise, &ulps, label);
      CHECK(same);
      compared += same;
    }
    CHECK(csph_gradient_loop(isa, CSPH_GEOM_RZ, CSPH_T_TKC, NULL) == csph_gradient_loop(isa, 2, CSPH_T_TKC, NULL));
    csph_sim_destroy(&rz);
    printf("clone %s: %d of %d compiled variants match the reference %s (worst %.1f ulps of the largest output)\n",
           csph_isa_name(isa), compared, expected, bitwise ? "bitwise" : "to 64 ulps", ulps);
  }
  /* no loops for an unknown geometry or clone */
  CHECK(csph_flux_loop(0, 0, 0, NULL) == NULL);
  CHECK(csph_flux_loop(0, 5, 0, NULL) == NULL);
  CHECK(csph_flux_loop(csph_isa_count(), 3, 0, NULL) == NULL);
  csph_ctx_destroy(&ctx);
  CHECK_DONE();
}
