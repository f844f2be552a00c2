/* writes.c - fields written by the caller after init (csph_sim_field, csph_field_info.writable):
 * checked and taken before the next step, in one pass made only when such a field was handed out. */
#include <math.h>

#include "impl.h"

/* Deviatoric stress components must be finite (the radial return bounds them at the next step). */
static int check_stress(csph_sim *sim) {
  if (!sim->field[CSPH_F_S]) return CSPH_OK;
  const int64_t st = sim->stride;
  const double *S = CSPH_R(sim, S);
  const int64_t *id = CSPH_I64(sim, ID);
  for (int64_t i = 0; i < sim->n; ++i)
    for (int c = 0; c < 6; ++c)
      if (!isfinite(S[c * st + i]))
        return csph_error(sim->ctx, CSPH_ERR_INPUT, "particle %lld: field 'S'[%d] = %.17g is not finite",
                          (long long)id[i], c, S[c * st + i]);
  return CSPH_OK;
}

/* The written internal energy e is the caller's: E = e + v^2/2 where e differs from E - v^2/2 by
 * more than the rounding of that difference (4 ulp of |E| + v^2/2, so that an unchanged particle
 * keeps its E bit for bit), i.e. where e or v was written. */
static void take_energy(csph_sim *sim) {
  const int64_t n = sim->n, st = sim->stride;
  const int dim = sim->dim;
  const double *v = CSPH_R(sim, V), *e = CSPH_R(sim, E_INT);
  double *E = CSPH_R(sim, E_TOT);
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, n))
  for (int64_t i = 0; i < n; ++i) {
    double v2 = 0.0;
    for (int k = 0; k < dim; ++k) v2 += v[k * st + i] * v[k * st + i];
    const double kinetic = 0.5 * v2;
    if (fabs(e[i] - (E[i] - kinetic)) > 4.0 * 2.220446049250313e-16 * (fabs(E[i]) + kinetic)) E[i] = e[i] + kinetic;
  }
}

int csph_apply_writes(csph_sim *sim) {
  CSPH_CALL(csph_validate_inputs(sim, CSPH_INIT_FROM_ENERGY, 1)); /* resuming: since the last wrap */
  CSPH_CALL(check_stress(sim));
  if (sim->cfg.h_mode == CSPH_H_CONSTANT) CSPH_CALL(csph_check_periodic_extent(sim));
  take_energy(sim);
  /* the outputs of m, rho, e and mat, as init derives them (the state itself is not re-derived: that
   * would round e = E - v^2/2 anew and change an untouched run; h follows m at the step's end) */
  const int64_t bad = csph_state_outputs(sim);
  if (bad < 0) return CSPH_OK;
  return csph_error(sim->ctx, CSPH_ERR_INPUT, "particle %lld: the EOS gives a non-finite pressure or sound speed "
                    "from the fields written before this step", (long long)CSPH_I64(sim, ID)[bad]);
}
