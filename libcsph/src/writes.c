/* writes.c - fields written by the caller after init (csph_sim_field, csph_field_info.writable):
 * checked and taken before the next step, in one pass made only when such a field was handed out.
 * The checks accept every state a run itself reaches (a particle on a wall, outside a periodic box
 * since the last wrap, an internal energy below the EOS range where p is clamped): only what a caller
 * wrote can fail them. */
#include <math.h>

#include "boundaries.h"
#include "eos.h"
#include "impl.h"

/* x and v finite; x within the walls, and within one box length of a periodic box (the wrap at a
 * rebuild moves a particle by one length). */
static int check_motion(csph_sim *sim, int64_t i) {
  const csph_config *cfg = &sim->cfg;
  const int64_t st = sim->stride;
  const double *x = CSPH_R(sim, X), *v = CSPH_R(sim, V);
  for (int k = 0; k < sim->dim; ++k) {
    const double xk = x[k * st + i], lo = cfg->box_lo[k], hi = cfg->box_hi[k];
    if (!isfinite(xk)) return csph_bad_real(sim, i, "x", k, xk, "is not finite");
    if (!isfinite(v[k * st + i])) return csph_bad_real(sim, i, "v", k, v[k * st + i], "is not finite");
    if (cfg->bc_lo[k] == CSPH_BC_PERIODIC && !(xk >= lo - (hi - lo) && xk < hi + (hi - lo)))
      return csph_bad_real(sim, i, "x", k, xk, "lies more than a box length outside the periodic box");
    if (csph_boundary_mirrors(cfg->bc_lo[k]) && !(xk >= lo))
      return csph_bad_real(sim, i, "x", k, xk, "is below the lower wall");
    if (csph_boundary_mirrors(cfg->bc_hi[k]) && !(xk <= hi))
      return csph_bad_real(sim, i, "x", k, xk, "is above the upper wall");
  }
  return CSPH_OK;
}

/* m, mat, h (given: h_mode constant) and S of particle i. */
static int check_particle(csph_sim *sim, int64_t i) {
  const double *m = CSPH_R(sim, M), *h = CSPH_R(sim, H);
  const int32_t *mat = CSPH_I32(sim, MAT);
  if (!(m[i] > 0.0) || !isfinite(m[i])) return csph_bad_real(sim, i, "m", -1, m[i], "must be positive and finite");
  if (mat[i] < 0 || mat[i] >= sim->nmat)
    return csph_error(sim->ctx, CSPH_ERR_INPUT, "particle %lld: field 'mat' = %d is not a registered material (%d exist)",
                      (long long)CSPH_I64(sim, ID)[i], mat[i], sim->nmat);
  if (!(h[i] > 0.0) || !isfinite(h[i])) return csph_bad_real(sim, i, "h", -1, h[i], "must be positive and finite");
  if (sim->field[CSPH_F_S]) {
    const double *S = CSPH_R(sim, S);
    for (int c = 0; c < 6; ++c) {
      const double s = S[c * sim->stride + i];
      if (!isfinite(s)) return csph_bad_real(sim, i, "S", c, s, "is not finite");
    }
  }
  return CSPH_OK;
}

/* 1 if e or v of particle i was written: e differs from E - v^2/2 by more than the rounding of that
 * difference (4 ulp of |E| + v^2/2; a NaN differs), so that an untouched particle counts as unchanged. */
static int energy_written(const csph_sim *sim, int64_t i, double *kinetic) {
  const int64_t st = sim->stride;
  const double *v = CSPH_R(sim, V), *e = CSPH_R(sim, E_INT), *E = CSPH_R(sim, E_TOT);
  double v2 = 0.0;
  for (int k = 0; k < sim->dim; ++k) v2 += v[k * st + i] * v[k * st + i];
  *kinetic = 0.5 * v2;
  return !(fabs(e[i] - (E[i] - *kinetic)) <= 4.0 * 2.220446049250313e-16 * (fabs(E[i]) + *kinetic));
}

int csph_apply_writes(csph_sim *sim) {
  const double *rho = CSPH_R(sim, RHO), *e = CSPH_R(sim, E_INT);
  const int32_t *mat = CSPH_I32(sim, MAT);
  double *E = CSPH_R(sim, E_TOT);
  for (int64_t i = 0; i < sim->n; ++i) {
    CSPH_CALL(check_motion(sim, i));
    CSPH_CALL(check_particle(sim, i));
  }
  for (int64_t i = 0; i < sim->n; ++i) { /* after the material ids are known to be valid */
    double kinetic;
    if (!energy_written(sim, i, &kinetic)) continue;
    const char *field, *rule = csph_eos_state_problem(&sim->mats[mat[i]], CSPH_INIT_FROM_ENERGY, rho[i], e[i], &field);
    if (rule) return csph_bad_real(sim, i, field, -1, e[i], rule);
    E[i] = e[i] + kinetic; /* the written e is kept, and with a written v the kinetic energy */
  }
  /* the magnitudes init allows (scales.c: a written v = 1e200 would overflow the pair loops' products)
   * and positions that doubles resolve at the particle's h (a written x = 1e30 in a free scene) */
  CSPH_CALL(csph_check_input_scales(sim, CSPH_INIT_FROM_ENERGY));
  CSPH_CALL(csph_neighbors_check_resolution(sim, CSPH_ERR_INPUT));
  /* the EOS outputs of m, rho, e and mat as init derives them; the state is not re-derived (that
   * would round e = E - v^2/2 anew and change an untouched run; h follows m at the step's end) */
  const int64_t bad = csph_state_outputs(sim);
  if (bad < 0) {
    const int64_t low = csph_first_inadmissible(sim); /* a written e or S (scenes with strength) */
    return low < 0 ? CSPH_OK : csph_energy_error(sim, low, CSPH_ERR_INPUT, NULL);
  }
  return csph_error(sim->ctx, CSPH_ERR_INPUT,
                    "particle %lld: the EOS gives a non-finite pressure or sound speed from the fields written "
                    "before this step",
                    (long long)CSPH_I64(sim, ID)[bad]);
}
