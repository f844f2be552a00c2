/* scenes.h - small scenes shared by the C tests. */
#ifndef CSPH_TEST_SCENES_H
#define CSPH_TEST_SCENES_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "check.h"

/* Not every test uses every helper. */
#if defined(__GNUC__)
#define TEST_MAYBE_UNUSED __attribute__((unused))
#else
#define TEST_MAYBE_UNUSED
#endif

/* Deterministic uniform numbers in [0, 1) (64-bit LCG, top bits). */
TEST_MAYBE_UNUSED static double test_rand(uint64_t *s) {
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

TEST_MAYBE_UNUSED static void *test_field(csph_ctx *ctx, csph_sim *sim, const char *name, int64_t *stride) {
  int f;
  void *p;
  int64_t st;
  OK(ctx, csph_field_lookup(sim, name, &f));
  OK(ctx, csph_sim_field(sim, f, &p, &st));
  if (stride) *stride = st;
  return p;
}

/* A simulation of cfg with one material (NULL: ideal gas, gamma 1.4) and no particles yet. */
TEST_MAYBE_UNUSED static csph_sim *test_sim_of(csph_ctx *ctx, const csph_config *cfg, const csph_material *material) {
  csph_sim *sim;
  OK(ctx, csph_sim_create(ctx, cfg, &sim));
  csph_material gas;
  csph_material_default(&gas);
  int id;
  OK(ctx, csph_sim_add_material(sim, material ? material : &gas, &id));
  return sim;
}

/* A solid of unit scale whose random state (|v| ~ 0.3 c) drives it plastic: G comparable to the
 * bulk modulus rho c0^2 = 1, yield stress below the stresses the motion produces. */
TEST_MAYBE_UNUSED static csph_material test_plastic_solid(void) {
  csph_material solid;
  csph_material_default(&solid);
  solid.eos = CSPH_EOS_MIE_GRUNEISEN;
  solid.rho0 = 1.0;
  solid.c0 = 1.0;
  solid.s = 1.5;
  solid.gamma0 = 2.0;
  solid.p_min = -INFINITY;
  solid.shear_modulus = 0.5;
  solid.yield_stress = 0.05;
  return solid;
}

/*
 * A periodic box of side 1 with n^dim particles on a jittered lattice and a random state
 * (rho in [0.8, 1.2], p in [0.5, 1.5], |v_k| < 0.3): the "random-state periodic box" of the
 * conservation tests, of the given material (NULL: ideal gas, gamma 1.4). cfg must already carry
 * the scheme options; the boundaries are set here. In r-z (CSPH_GEOM_RZ) the box is closed in r by
 * the axis and a symmetry plane at r = 1, periodic in z, with ring masses 2 pi r rho dx^2.
 */
TEST_MAYBE_UNUSED static csph_sim *test_random_box_of(csph_ctx *ctx, csph_config *cfg, int n, double jitter,
                                                     uint64_t seed, const csph_material *material) {
  const int rz = cfg->geometry == CSPH_GEOM_RZ, dim = rz ? 2 : cfg->geometry;
  for (int k = 0; k < dim; ++k) {
    cfg->bc_lo[k] = cfg->bc_hi[k] = CSPH_BC_PERIODIC;
    cfg->box_lo[k] = 0.0;
    cfg->box_hi[k] = 1.0;
  }
  if (rz) /* r-z: the axis at r = 0 and a symmetry plane at r = 1 close the box in r */
    cfg->bc_lo[0] = cfg->bc_hi[0] = CSPH_BC_SYMMETRY;
  csph_sim *sim = test_sim_of(ctx, cfg, material);
  int64_t total = 1;
  for (int k = 0; k < dim; ++k) total *= n;
  OK(ctx, csph_sim_resize(sim, total));
  int64_t st;
  double *x = test_field(ctx, sim, "x", &st), *v = test_field(ctx, sim, "v", NULL);
  double *m = test_field(ctx, sim, "m", NULL), *rho = test_field(ctx, sim, "rho", NULL);
  double *p = test_field(ctx, sim, "p", NULL);
  const double dx = 1.0 / n;
  for (int64_t i = 0; i < total; ++i) {
    int64_t c = i;
    for (int k = 0; k < dim; ++k) {
      double xi = ((double)(c % n) + 0.5 + jitter * (test_rand(&seed) - 0.5)) * dx;
      x[k * st + i] = xi;
      v[k * st + i] = 0.6 * (test_rand(&seed) - 0.5);
      c /= n;
    }
    rho[i] = 0.8 + 0.4 * test_rand(&seed);
    p[i] = 0.5 + test_rand(&seed);
    m[i] = rho[i] * pow(dx, dim) * (rz ? 6.283185307179586 * x[i] : 1.0); /* r-z: ring masses */
  }
  OK(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE));
  return sim;
}

TEST_MAYBE_UNUSED static csph_sim *test_random_box(csph_ctx *ctx, csph_config *cfg, int n, double jitter, uint64_t seed) {
  return test_random_box_of(ctx, cfg, n, jitter, seed, NULL);
}

#endif
