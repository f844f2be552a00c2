/* A program embedding the installed libcsph through pkg-config (docs/install.md, .ci/run):
 * the 1D Sod tube at 100 particles, run to t = 0.1. It prints the build and the final
 * state, and fails unless the mass is conserved to round-off and the run reached t = 0.1. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include <csph.h>

#define N 100

static int field(csph_sim *sim, const char *name, double **data, int64_t *stride) {
  int f;
  void *p;
  int rc = csph_field_lookup(sim, name, &f);
  if (rc == CSPH_OK) rc = csph_sim_field(sim, f, &p, stride);
  if (rc == CSPH_OK) *data = p;
  return rc;
}

int main(void) {
  csph_ctx *ctx = NULL;
  csph_sim *sim = NULL;
  csph_config cfg;
  csph_material gas;
  csph_stats st;
  double *x, *m, *rho, *p;
  int64_t stride;
  int mat, rc, i;

  if (csph_ctx_create(&ctx) != CSPH_OK) return 1;
  csph_config_default(&cfg, 1);
  cfg.bc_lo[0] = cfg.bc_hi[0] = CSPH_BC_WALL;
  cfg.box_lo[0] = -0.5;
  cfg.box_hi[0] = 0.5;
  cfg.reconstruction = CSPH_RECON_MUSCL;
  cfg.correction = CSPH_CORR_TKC;
  csph_material_default(&gas);
  rc = csph_sim_create(ctx, &cfg, &sim);
  if (rc == CSPH_OK) rc = csph_sim_add_material(sim, &gas, &mat);
  if (rc == CSPH_OK) rc = csph_sim_resize(sim, N);
  if (rc == CSPH_OK) rc = field(sim, "x", &x, &stride);
  if (rc == CSPH_OK) rc = field(sim, "m", &m, &stride);
  if (rc == CSPH_OK) rc = field(sim, "rho", &rho, &stride);
  if (rc == CSPH_OK) rc = field(sim, "p", &p, &stride);
  if (rc == CSPH_OK) {
    for (i = 0; i < N; i++) { /* equal spacing 1/N; velocity and material id stay 0 */
      int left = i < N / 2;
      x[i] = -0.5 + (i + 0.5) / N;
      rho[i] = left ? 1.0 : 0.125;
      p[i] = left ? 1.0 : 0.1;
      m[i] = rho[i] / N;
    }
    rc = csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE);
  }
  if (rc == CSPH_OK) rc = csph_sim_advance(sim, 0.1, 0, 0.0);
  if (rc == CSPH_OK) rc = csph_sim_stats(sim, &st);
  if (rc != CSPH_OK) {
    fprintf(stderr, "hello: %s: %s\n", csph_status_name(rc), csph_ctx_last_error(ctx));
  } else {
    /* the initial mass 0.5 * 1 + 0.5 * 0.125, summed over N particles: round-off below
       N * 2^-52 = 2.2e-14 */
    double mass_error = fabs(st.mass - 0.5625) / 0.5625;
    printf("libcsph %s\n", csph_build_info());
    printf("sod: t = %g after %lld steps, mass error %.1e, energy %.15g\n", st.t,
           (long long)st.step, mass_error, st.energy);
    if (st.t != 0.1 || mass_error > 1e-13) rc = 1;
  }
  csph_sim_destroy(&sim);
  csph_ctx_destroy(&ctx);
  return rc == CSPH_OK ? 0 : 1;
}
