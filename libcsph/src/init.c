/* init.c - input validation, initial derived state, and resuming from a checkpoint. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "boundaries.h"
#include "eos.h"
#include "comm.h"
#include "impl.h"

int csph_bad_real(csph_sim *sim, int64_t i, const char *field, int comp, double value, const char *rule) {
  const int64_t *id = CSPH_I64(sim, ID);
  /* ids are assigned by init: before, the global index (the id to be) */
  long long pid = sim->initialized ? (long long)id[i] : (long long)(sim->index_base + i);
  if (comp >= 0)
    return csph_error(sim->ctx, CSPH_ERR_INPUT, "particle %lld: field '%s'[%d] = %.17g %s", pid, field, comp, value, rule);
  return csph_error(sim->ctx, CSPH_ERR_INPUT, "particle %lld: field '%s' = %.17g %s", pid, field, value, rule);
}

/* 1 if any particle of any rank has a smoothing length given (then every one must have). */
static int h_given(const csph_sim *sim) {
  const double *h = CSPH_R(sim, H);
  int64_t given = 0;
  for (int64_t i = 0; i < sim->n; ++i) given |= h[i] != 0.0;
  csph_comm_reduce_i64(sim, &given, 1, CSPH_COMM_MAX);
  return given != 0;
}

/* Checks of the input fields; energy_from tells whether 'e' or 'p' carries the energy. */
static int validate_inputs(csph_sim *sim, int energy_from, int resuming) {
  const int64_t n = sim->n, st = sim->stride;
  const int dim = sim->dim;
  const csph_config *cfg = &sim->cfg;
  const double *x = CSPH_R(sim, X), *v = CSPH_R(sim, V), *m = CSPH_R(sim, M), *rho = CSPH_R(sim, RHO);
  const double *e = CSPH_R(sim, E_INT), *p = CSPH_R(sim, P), *h = CSPH_R(sim, H);
  const int32_t *mat = CSPH_I32(sim, MAT);
  const int with_h = h_given(sim);
  for (int64_t i = 0; i < n; ++i) {
    for (int k = 0; k < dim; ++k) {
      double xk = x[k * st + i];
      if (!isfinite(xk)) return csph_bad_real(sim, i, "x", k, xk, "is not finite");
      if (!isfinite(v[k * st + i])) return csph_bad_real(sim, i, "v", k, v[k * st + i], "is not finite");
      int lo = cfg->bc_lo[k], hi = cfg->bc_hi[k];
      /* resuming: particles may have left a periodic box since the last wrap (at rebuilds), which
       * brings them back by one box length */
      const double len = cfg->box_hi[k] - cfg->box_lo[k];
      if (lo == CSPH_BC_PERIODIC && !resuming && !(xk >= cfg->box_lo[k] && xk < cfg->box_hi[k]))
        return csph_bad_real(sim, i, "x", k, xk, "lies outside the periodic box");
      if (lo == CSPH_BC_PERIODIC && resuming && !(xk >= cfg->box_lo[k] - len && xk < cfg->box_hi[k] + len))
        return csph_bad_real(sim, i, "x", k, xk, "lies more than a box length outside the periodic box");
      if (csph_boundary_mirrors(lo) && !(xk > cfg->box_lo[k]))
        return csph_bad_real(sim, i, "x", k, xk,
                             cfg->geometry == CSPH_GEOM_RZ && k == 0 ? "is not off the axis (r must be > 0 in r-z)"
                                                                     : "is not inside the lower wall");
      if (csph_boundary_mirrors(hi) && !(xk < cfg->box_hi[k]))
        return csph_bad_real(sim, i, "x", k, xk, "is not inside the upper wall");
    }
    if (!(m[i] > 0.0) || !isfinite(m[i])) return csph_bad_real(sim, i, "m", -1, m[i], "must be positive and finite");
    if (mat[i] < 0 || mat[i] >= sim->nmat) {
      const int64_t *id = CSPH_I64(sim, ID);
      return csph_error(sim->ctx, CSPH_ERR_INPUT, "particle %lld: field 'mat' = %d is not a registered material (%d exist)",
                        (long long)(sim->initialized ? id[i] : sim->index_base + i), mat[i], sim->nmat);
    }
    if (with_h && (!(h[i] > 0.0) || !isfinite(h[i])))
      return csph_bad_real(sim, i, "h", -1, h[i], "must be positive and finite (or leave every h at 0 to derive it)");
    const double given = energy_from == CSPH_INIT_FROM_PRESSURE ? p[i] : e[i];
    const char *field, *rule = csph_eos_state_problem(&sim->mats[mat[i]], energy_from, rho[i], given, &field);
    if (rule) return csph_bad_real(sim, i, field, -1, strcmp(field, "rho") ? given : rho[i], rule);
  }
  return CSPH_OK;
}

int csph_check_periodic_extent(csph_sim *sim) {
  const double *h = CSPH_R(sim, H);
  double hmax = 0.0;
  for (int64_t i = 0; i < sim->n; ++i) hmax = h[i] > hmax ? h[i] : hmax;
  csph_comm_reduce(sim, &hmax, 1, CSPH_COMM_MAX);
  double reach = (CSPH_KAPPA + sim->cfg.skin) * hmax;
  for (int k = 0; k < sim->dim; ++k)
    if (sim->cfg.bc_lo[k] == CSPH_BC_PERIODIC && sim->cfg.box_hi[k] - sim->cfg.box_lo[k] < 2.0 * reach)
      return csph_error(sim->ctx, CSPH_ERR_INPUT,
                        "axis %d: periodic box length %g is shorter than twice the interaction reach %g (h_max = %g)", k,
                        sim->cfg.box_hi[k] - sim->cfg.box_lo[k], reach, hmax);
  return CSPH_OK;
}

/* cs_floor = 0 means automatic: 1e-3 of the material's largest initial sound speed (over all ranks). */
static int resolve_sound_floors(csph_sim *sim) {
  const double *rho = CSPH_R(sim, RHO), *p = CSPH_R(sim, P);
  const int32_t *mat = CSPH_I32(sim, MAT);
  double *cmax = calloc((size_t)sim->nmat, sizeof(double)); /* -1: the material has no particle */
  if (!cmax) return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for the sound-speed floors");
  for (int k = 0; k < sim->nmat; ++k) cmax[k] = -1.0;
  for (int64_t i = 0; i < sim->n; ++i) cmax[mat[i]] = fmax(cmax[mat[i]], csph_eos_cs(&sim->mats[mat[i]], rho[i], p[i]));
  csph_comm_reduce(sim, cmax, sim->nmat, CSPH_COMM_MAX);
  int rc = CSPH_OK;
  for (int k = 0; k < sim->nmat && rc == CSPH_OK; ++k) {
    csph_material *mt = &sim->mats[k];
    if (mt->cs_floor > 0.0 || cmax[k] < 0.0) continue;
    if (!(cmax[k] > 0.0))
      rc = csph_error(sim->ctx, CSPH_ERR_INPUT, "material %d: the sound speed is zero in every particle; set cs_floor > 0",
                      k);
    else
      mt->cs_floor = 1e-3 * cmax[k];
  }
  free(cmax);
  return rc;
}

static int finish_setup(csph_sim *sim, int sort) {
  CSPH_CALL(csph_check_periodic_extent(sim));
  sim->initialized = 1;
  int rc = csph_comm_agree(sim, csph_neighbors_check_resolution(sim, CSPH_ERR_INPUT));
  if (rc == CSPH_OK) rc = sort ? csph_neighbors_build(sim, 1) : csph_neighbors_rebuild_lists(sim);
  if (rc == CSPH_OK) rc = csph_neighbors_check_overlap(sim);
  if (rc == CSPH_OK) rc = csph_check_output_scales(sim);
  rc = csph_comm_agree(sim, rc);
  if (rc != CSPH_OK) sim->initialized = 0;
  sim->written = 0;
  return rc;
}

int csph_sim_init(csph_sim *sim, int energy_from) {
  CSPH_CHECK_HANDLE(sim);
  csph_clear_error(sim->ctx);
  if (sim->initialized) return csph_error(sim->ctx, CSPH_ERR_STATE, "the simulation is already initialised");
  CSPH_CALL(csph_comm_agree(sim, sim->n >= 1 ? CSPH_OK : csph_error(sim->ctx, CSPH_ERR_STATE,
      "no particles: call csph_sim_resize first (with several ranks: on every rank)")));
  if (sim->nmat < 1) return csph_error(sim->ctx, CSPH_ERR_STATE, "no materials: call csph_sim_add_material first");
  if (energy_from != CSPH_INIT_FROM_ENERGY && energy_from != CSPH_INIT_FROM_PRESSURE)
    return csph_error(sim->ctx, CSPH_ERR_ARG, "energy_from = %d is neither energy nor pressure", energy_from);
  sim->index_base = csph_comm_first_index(sim); /* ids: the input order over the ranks */
  CSPH_CALL(csph_comm_agree(sim, validate_inputs(sim, energy_from, 0)));
  const int64_t n = sim->n, st = sim->stride;
  const int dim = sim->dim;
  double *v = CSPH_R(sim, V), *m = CSPH_R(sim, M), *rho = CSPH_R(sim, RHO);
  const double *x = CSPH_R(sim, X); /* row 0: r in the axisymmetric geometry */
  double *e = CSPH_R(sim, E_INT), *p = CSPH_R(sim, P), *h = CSPH_R(sim, H);
  double *rho0 = CSPH_R(sim, RHO0), *eps = CSPH_R(sim, EPS), *E = CSPH_R(sim, E_TOT);
  int64_t *id = CSPH_I64(sim, ID);
  const int32_t *mat = CSPH_I32(sim, MAT);
  const int with_h = h_given(sim);
  for (int64_t i = 0; i < n; ++i) {
    const csph_material *mt = &sim->mats[mat[i]];
    id[i] = sim->index_base + i;
    if (energy_from == CSPH_INIT_FROM_PRESSURE) e[i] = csph_eos_e(mt, rho[i], p[i]);
    else p[i] = csph_eos_p(mt, rho[i], e[i]);
    rho0[i] = rho[i];
    eps[i] = 0.0;
    double v2 = 0.0;
    for (int k = 0; k < dim; ++k) v2 += v[k * st + i] * v[k * st + i];
    E[i] = e[i] + 0.5 * v2;
    if (!with_h) { /* METHOD 2.3; in r-z from the area m/(2 pi r rho) (METHOD 7.1), r > 0 at init */
      const double measure = sim->cfg.geometry == CSPH_GEOM_RZ ? csph_rz_area(m[i], rho[i], x[i], 0.0) : m[i] / rho[i];
      h[i] = csph_smoothing_length(sim->cfg.k_h, measure, dim);
    }
  }
  CSPH_CALL(csph_comm_agree(sim, csph_check_input_scales(sim, energy_from)));
  CSPH_CALL(resolve_sound_floors(sim));
  CSPH_CALL(csph_energy_floors(sim)); /* after cs_floor, which scales them */
  CSPH_CALL(finish_setup(sim, 1));
  /* t, step, dt_prev, rebuilds (the first build), no step yet, no work of prescribed particles */
  const csph_clock start = {0.0, 0, 0.0, 1, 0.0, CSPH_DT_CFL, -1, 0.0};
  sim->clock = start;
  return CSPH_OK;
}

/* Checks of the stored fields a resume takes besides the inputs: the references of the neighbour
 * lists and the energy floors. */
static int validate_stored(csph_sim *sim) {
  const double *xr = CSPH_R(sim, X_REF), *hr = CSPH_R(sim, H_REF);
  for (int64_t i = 0; i < sim->n; ++i) {
    for (int k = 0; k < sim->dim; ++k)
      if (!isfinite(xr[k * sim->stride + i])) return csph_bad_real(sim, i, "x_ref", k, xr[k * sim->stride + i], "is not finite");
    if (!(hr[i] > 0.0) || !isfinite(hr[i])) return csph_bad_real(sim, i, "h_ref", -1, hr[i], "must be positive and finite");
    if (sim->field[CSPH_F_E_FLOOR] && isnan(CSPH_R(sim, E_FLOOR)[i]))
      return csph_bad_real(sim, i, "e_floor", -1, CSPH_R(sim, E_FLOOR)[i], "is not a number");
  }
  return CSPH_OK;
}

int csph_sim_resume(csph_sim *sim, const csph_clock *clock) {
  CSPH_CHECK_HANDLE(sim);
  csph_clear_error(sim->ctx);
  if (!clock) return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_resume: NULL clock");
  if (sim->initialized) return csph_error(sim->ctx, CSPH_ERR_STATE, "the simulation is already initialised");
  if (sim->nmat < 1) return csph_error(sim->ctx, CSPH_ERR_STATE, "resume needs particles and materials");
  CSPH_CALL(csph_comm_agree(sim, sim->n >= 1 ? CSPH_OK : csph_error(sim->ctx, CSPH_ERR_STATE,
      "resume needs particles and materials (with several ranks: particles on every rank)")));
  if (!(clock->t >= 0.0) || !isfinite(clock->t) || clock->step < 0 || !(clock->dt_prev >= 0.0) || clock->rebuilds < 0 ||
      !(clock->dt_last >= 0.0) || !isfinite(clock->dt_last) || clock->dt_limit < CSPH_DT_CFL ||
      clock->dt_limit > CSPH_DT_USER || clock->dt_particle < -1 || !isfinite(clock->work))
    return csph_error(sim->ctx, CSPH_ERR_INPUT,
                      "resume: invalid clock (t = %g, step = %lld, dt_prev = %g, dt_last = %g, dt_limit = %d, "
                      "dt_particle = %lld, work = %g)",
                      clock->t, (long long)clock->step, clock->dt_prev, clock->dt_last, clock->dt_limit,
                      (long long)clock->dt_particle, clock->work);
  sim->initialized = 1; /* validation reports stored global ids */
  int rc = validate_inputs(sim, CSPH_INIT_FROM_ENERGY, 1);
  if (rc == CSPH_OK) rc = validate_stored(sim);
  sim->initialized = 0;
  CSPH_CALL(csph_comm_agree(sim, rc));
  CSPH_CALL(finish_setup(sim, 0));
  sim->clock = *clock;
  sim->written = 1; /* a checkpoint of fields written after the last step: taken where the run would */
  return CSPH_OK;
}
