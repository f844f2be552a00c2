/* step.c - one right-hand-side evaluation, the schedule of METHOD Appendix A in plain C:
 * a pass whose term is off never runs. */
#include <math.h>
#include <stdio.h>

#include "comm.h"
#include "impl.h"

int csph_guard_error(csph_sim *sim, int64_t i, const char *what, const char *where) {
  const double *x = CSPH_R(sim, X);
  const int64_t st = sim->stride;
  double pos[3] = {0, 0, 0};
  for (int k = 0; k < sim->dim; ++k) pos[k] = x[k * st + i];
  return csph_error(sim->ctx, CSPH_ERR_PHYSICS,
                    "step %lld, t = %.9g: particle %lld at (%.9g, %.9g, %.9g) has a non-finite %s (%s)",
                    (long long)sim->clock.step, sim->clock.t, (long long)CSPH_I64(sim, ID)[i], pos[0], pos[1], pos[2], what, where);
}

int csph_guard_field(csph_sim *sim, int64_t i, int field, int comp, const char *where) {
  csph_field_info info;
  csph_sim_field_info(sim, field, &info);
  char what[160], index[16] = "";
  if (info.ncomp > 1) snprintf(index, sizeof(index), "[%d]", comp);
  snprintf(what, sizeof(what), "%s, field '%s'%s = %g", info.doc, info.name, index,
           ((const double *)sim->field[field])[comp * sim->stride + i]);
  return csph_guard_error(sim, i, what, where);
}

/* r-z with viscosity: the hoop rate U^r / r of each real particle (METHOD 7.4), r = m / (2 pi rho A)
 * the radius of its area (floored as in csph_rz_area), for the viscous stress of the pair loop;
 * copied into the ghosts with the gradients, so that a mirror image carries its owner's (the
 * hoop rate is a scalar of the ring: the pairs with images stay conservative). */
static void viscous_hoop_rates(csph_sim *sim, double *hoop_v) {
  const double *v = CSPH_R(sim, V), *m = CSPH_R(sim, M), *rho = CSPH_R(sim, RHO), *vol = CSPH_R(sim, VOL);
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
  for (int64_t i = 0; i < sim->n; ++i) hoop_v[i] = v[i] * (CSPH_TWO_PI * rho[i] * vol[i] / m[i]); /* v[i]: U^r */
}

int csph_rhs(csph_sim *sim) {
  csph_halo_update(sim, CSPH_HALO_STATE); /* the EOS outputs are derived with the state (integrate.c) */
  if (sim->terms & CSPH_T_ARTSTRESS) csph_artificial_stress(sim);
  double *hoop_v = CSPH_R(sim, HOOP_V); /* r-z with viscosity, else NULL */
  if (hoop_v) viscous_hoop_rates(sim, hoop_v);
  if (csph_terms_gradient(sim->terms)) {
    csph_gradient_loop(sim->ctx->isa, sim->cfg.geometry, sim->terms, NULL)(sim, sim->terms);
    csph_halo_update(sim, CSPH_HALO_GRADIENTS);
  }
  csph_flux_loop(sim->ctx->isa, sim->cfg.geometry, sim->terms, NULL)(sim, sim->terms);
  if (sim->terms & CSPH_T_STRENGTH) csph_strength_rates(sim);
  const double *g = sim->cfg.gravity;
  if (g[0] != 0.0 || g[1] != 0.0 || g[2] != 0.0) {
    double *dv = CSPH_R(sim, DV), *dE = CSPH_R(sim, DE);
    const double *v = CSPH_R(sim, V);
    const int64_t n = sim->n, st = sim->stride;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
    for (int64_t i = 0; i < n; ++i)
      for (int k = 0; k < sim->dim; ++k) {
        dv[k * st + i] += g[k];
        dE[i] += g[k] * v[k * st + i]; /* METHOD 1.1: dE/dt gets g.U */
      }
  }
  int field = 0, comp = 0;
  const int64_t bad = csph_fields_first_bad(sim, CSPH_CHECK_RATE, &field, &comp);
  return bad >= 0 ? csph_guard_field(sim, bad, field, comp, "pair loop") : CSPH_OK;
}
