/* Total momentum and energy of a closed (periodic) random-state box are conserved to round-off
 * over 200 steps, for every dimension and scheme variant, gas and elastoplastic solid, with the
 * threads available (METHOD 3.7; the requirement is a relative drift below 1e-12); in r-z the
 * axial momentum and the energy of a gas and an elastoplastic box (METHOD 7.3). */
#include "scenes.h"

static double abs_momentum(csph_ctx *ctx, csph_sim *sim, int dim) {
  int64_t st, n;
  csph_sim_count(sim, &n);
  double *v = test_field(ctx, sim, "v", &st), *m = test_field(ctx, sim, "m", NULL), s = 0.0;
  for (int64_t i = 0; i < n; ++i) {
    double v2 = 0.0;
    for (int k = 0; k < dim; ++k) v2 += v[k * st + i] * v[k * st + i];
    s += m[i] * sqrt(v2);
  }
  return s;
}

int main(void) {
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create(&ctx));
  const int side[4] = {0, 48, 12, 7};
  const struct { int recon, corr; const char *name; } schemes[] = {
      {CSPH_RECON_NONE, CSPH_CORR_NONE, "CSPH"},
      {CSPH_RECON_MUSCL, CSPH_CORR_NONE, "MUSCL"},
      {CSPH_RECON_NONE, CSPH_CORR_TKC, "TKC"},
      {CSPH_RECON_MUSCL, CSPH_CORR_TKC, "TKC-MUSCL"}};
  const csph_material solid = test_plastic_solid();
  for (int dim = 1; dim <= 3; ++dim)
    for (int s = 0; s < 8; ++s) {
      csph_config cfg;
      OK(ctx, csph_config_default(&cfg, dim));
      cfg.reconstruction = schemes[s % 4].recon;
      cfg.correction = schemes[s % 4].corr;
      const int is_solid = s >= 4;
      csph_sim *sim = test_random_box_of(ctx, &cfg, side[dim], 0.4, 1234u + (uint64_t)dim, is_solid ? &solid : NULL);
      csph_stats a, b;
      OK(ctx, csph_sim_stats(sim, &a));
      double pscale = abs_momentum(ctx, sim, dim);
      OK(ctx, csph_sim_advance(sim, 1e30, 200, 0.0));
      OK(ctx, csph_sim_stats(sim, &b));
      double dp = 0.0;
      for (int k = 0; k < dim; ++k) dp = fmax(dp, fabs(b.momentum[k] - a.momentum[k]) / pscale);
      double de = fabs(b.energy - a.energy) / a.energy;
      printf("%dD %-5s %-9s steps %lld  t %.4f  momentum drift %.2e  energy drift %.2e  rebuilds %lld\n", dim,
             is_solid ? "solid" : "gas", schemes[s % 4].name, (long long)b.step, b.t, dp, de, (long long)b.rebuilds);
      CHECK(b.step == 200);
      CHECK(dp < 1e-12);
      CHECK(de < 1e-12);
      CHECK(fabs(b.mass - a.mass) <= 1e-14 * a.mass); /* summation order changes with reordering */
      if (is_solid) { /* the solid case must exercise the plastic return, not only elasticity */
        int64_t n;
        csph_sim_count(sim, &n);
        const double *ep = test_field(ctx, sim, "eps_p", NULL);
        double epmax = 0.0;
        for (int64_t i = 0; i < n; ++i) epmax = fmax(epmax, ep[i]);
        CHECK(epmax > 0.0);
      }
      csph_sim_destroy(&sim);
    }
  /* r-z gas and solid (METHOD 7.3): axial momentum and total energy; the radial momentum has the
   * hoop source and is not conserved */
  for (int s = 0; s < 8; ++s) {
    csph_config cfg;
    OK(ctx, csph_config_default(&cfg, CSPH_GEOM_RZ));
    cfg.reconstruction = schemes[s % 4].recon;
    cfg.correction = schemes[s % 4].corr;
    const int is_solid = s >= 4;
    csph_sim *sim = test_random_box_of(ctx, &cfg, side[2], 0.4, 4321u, is_solid ? &solid : NULL);
    csph_stats a, b;
    OK(ctx, csph_sim_stats(sim, &a));
    const double pscale = abs_momentum(ctx, sim, 2);
    OK(ctx, csph_sim_advance(sim, 1e30, 200, 0.0));
    OK(ctx, csph_sim_stats(sim, &b));
    const double dp = fabs(b.momentum[1] - a.momentum[1]) / pscale, de = fabs(b.energy - a.energy) / a.energy;
    printf("r-z %-5s %-9s steps %lld  t %.4f  axial momentum drift %.2e  energy drift %.2e\n",
           is_solid ? "solid" : "gas", schemes[s % 4].name, (long long)b.step, b.t, dp, de);
    CHECK(b.step == 200);
    CHECK(dp < 1e-12);
    CHECK(de < 1e-12);
    CHECK(fabs(b.momentum[0] - a.momentum[0]) > 1e-6 * pscale); /* the hoop source moves it */
    if (is_solid) { /* plastic, with a hoop deviator */
      int64_t n, st;
      csph_sim_count(sim, &n);
      const double *ep = test_field(ctx, sim, "eps_p", NULL), *S = test_field(ctx, sim, "S", &st);
      double epmax = 0.0, stt = 0.0;
      for (int64_t i = 0; i < n; ++i) {
        epmax = fmax(epmax, ep[i]);
        stt = fmax(stt, fabs(S[2 * st + i]));
      }
      CHECK(epmax > 0.0);
      CHECK(stt > 0.0);
    }
    csph_sim_destroy(&sim);
  }
  csph_ctx_destroy(&ctx);
  CHECK_DONE();
}
