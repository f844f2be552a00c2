/* prescribed.c - particles whose motion is prescribed (csph_motion, docs/boundaries.md): they keep
 * their velocity and state, and what their pairs give the other particles is counted as work. */
#include "impl.h"
#include "comm.h"

int csph_prescribed_any(const csph_sim *sim) {
  for (int k = 0; k < sim->nmat; ++k)
    if (sim->mats[k].motion == CSPH_MOTION_PRESCRIBED) return 1;
  return 0;
}

int csph_prescribed(const csph_sim *sim, int64_t i) {
  return sim->mats[CSPH_I32(sim, MAT)[i]].motion == CSPH_MOTION_PRESCRIBED;
}

/* After a right-hand side: the power the prescribed particles' pairs deliver to the others,
 * -sum m_i (dE_i - g.v_i) over the prescribed ones (the pair loop's energy exchange is exactly
 * antisymmetric, flux_loop.inc, so this is what the others gain), and their rates of every evolved
 * field but x (whose rate is v) set to zero: the integrator then keeps v, E, eps and S and moves x
 * with v. One ordered pass, so the sum has the same bits on any thread count. */
double csph_prescribed_rates(csph_sim *sim) {
  const int64_t n = sim->n, st = sim->stride;
  const double *m = CSPH_R(sim, M), *v = CSPH_R(sim, V), *dE = CSPH_R(sim, DE), *g = sim->cfg.gravity;
  double power = 0.0;
  for (int64_t i = 0; i < n; ++i) {
    if (!csph_prescribed(sim, i)) continue;
    double gv = 0.0; /* step.c adds g.v to dE: not a pair's */
    for (int k = 0; k < sim->dim; ++k) gv += g[k] * v[k * st + i];
    power -= m[i] * (dE[i] - gv);
    for (int f = 0; f < CSPH_NFIELDS; ++f) {
      const int rate = csph_fields_rate(f);
      if (rate < 0 || f == CSPH_F_X || !sim->field[f]) continue;
      for (int c = 0; c < csph_fields_ncomp(sim, f); ++c) ((double *)sim->field[rate])[c * st + i] = 0.0;
    }
  }
  csph_comm_reduce(sim, &power, 1, CSPH_COMM_SUM);
  return power;
}

int csph_sim_set_velocity(csph_sim *sim, int material, const double *v) {
  CSPH_CHECK_HANDLE(sim);
  csph_clear_error(sim->ctx);
  if (!sim->initialized) return csph_error(sim->ctx, CSPH_ERR_STATE, "csph_sim_set_velocity: call csph_sim_init first");
  if (!v) return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_set_velocity: NULL velocity");
  if (material < 0 || material >= sim->nmat)
    return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_set_velocity: no material %d (the simulation has %d)", material,
                      sim->nmat);
  if (sim->mats[material].motion != CSPH_MOTION_PRESCRIBED)
    return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_set_velocity: material %d is not prescribed (motion = free)",
                      material);
  for (int k = 0; k < sim->dim; ++k)
    if (!isfinite(v[k]))
      return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_set_velocity: v[%d] = %g is not finite", k, v[k]);
  const int64_t n = sim->n, st = sim->stride;
  const int32_t *mat = CSPH_I32(sim, MAT);
  const double *e = CSPH_R(sim, E_INT);
  double *vel = CSPH_R(sim, V), *E = CSPH_R(sim, E_TOT);
  double v2 = 0.0;
  for (int k = 0; k < sim->dim; ++k) v2 += v[k] * v[k];
  for (int64_t i = 0; i < n; ++i) {
    if (mat[i] != material) continue;
    for (int k = 0; k < sim->dim; ++k) vel[k * st + i] = v[k];
    E[i] = e[i] + 0.5 * v2; /* the evolved energy, so that e = E - v^2/2 stays */
  }
  return CSPH_OK;
}
