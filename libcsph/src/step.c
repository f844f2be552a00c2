/* step.c - one right-hand-side evaluation, the schedule of METHOD Appendix A in plain C:
 * a pass whose term is off never runs. */
#include <math.h>

#include "impl.h"

/* First real particle with a non-finite rate, or -1. */
static int64_t first_bad_rate(const csph_sim *sim, const char **what) {
  const int64_t n = sim->n, st = sim->stride;
  const double *deps = CSPH_R(sim, DEPS), *dv = CSPH_R(sim, DV), *dE = CSPH_R(sim, DE);
  int64_t bad = n;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n)) reduction(min : bad)
  for (int64_t i = 0; i < n; ++i) {
    double s = deps[i] + dE[i];
    for (int k = 0; k < sim->dim; ++k) s += dv[k * st + i];
    if (!isfinite(s)) bad = i < bad ? i : bad;
  }
  if (bad == n) return -1;
  *what = !isfinite(deps[bad]) ? "strain rate deps/dt" : (!isfinite(dE[bad]) ? "energy rate dE/dt" : "acceleration dv/dt");
  return bad;
}

int csph_guard_error(csph_sim *sim, int64_t i, const char *what, const char *where) {
  const double *x = CSPH_R(sim, X);
  const int64_t st = sim->stride;
  double pos[3] = {0, 0, 0};
  for (int k = 0; k < sim->dim; ++k) pos[k] = x[k * st + i];
  return csph_error(sim->ctx, CSPH_ERR_PHYSICS,
                    "step %lld, t = %.9g: particle %lld at (%.9g, %.9g, %.9g) has a non-finite %s (%s)",
                    (long long)sim->step, sim->t, (long long)CSPH_I64(sim, ID)[i], pos[0], pos[1], pos[2], what, where);
}

int csph_rhs(csph_sim *sim) {
  csph_halo_update(sim, CSPH_HALO_STATE); /* the EOS outputs are derived with the state (integrate.c) */
  if (sim->terms & CSPH_T_ARTSTRESS) csph_artificial_stress(sim);
  if (csph_terms_gradient(sim->terms)) {
    csph_gradient_loop(sim->cfg.geometry, sim->terms, NULL)(sim, sim->terms);
    csph_halo_update(sim, CSPH_HALO_GRADIENTS);
  }
  csph_flux_loop(sim->cfg.geometry, sim->terms, NULL)(sim, sim->terms);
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
  const char *what = "";
  int64_t bad = first_bad_rate(sim, &what);
  if (bad >= 0) return csph_guard_error(sim, bad, what, "pair loop");
  return CSPH_OK;
}
