/* sim.c - simulation handle: settings, materials, particle storage and field access. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "impl.h"

int csph_config_default(csph_config *cfg, int dim) {
  if (!cfg || dim < 1 || dim > 3) return CSPH_ERR_ARG;
  memset(cfg, 0, sizeof(*cfg));
  cfg->geometry = dim;
  cfg->kernel = CSPH_KERNEL_CUBIC;
  cfg->integrator = CSPH_INT_RK2;
  cfg->reconstruction = CSPH_RECON_NONE;
  cfg->limiter = CSPH_LIM_VANLEER;
  cfg->correction = CSPH_CORR_NONE;
  cfg->h_mode = CSPH_H_EVOLVE;
  cfg->interfaces = CSPH_INTERFACE_OPEN;
  cfg->k_h = 0.0;
  cfg->cfl = 0.0;
  cfg->dt_growth = 1.1;
  cfg->dt_min = 0.0;
  /* 1D lists are short (about 6 entries at k_h 1.45, one block of CSPH_LANES): a wide skin adds
   * no work to the pair loops there and saves rebuilds (docs/performance.md) */
  cfg->skin = dim == 1 ? 1.0 : 0.25;
  cfg->artificial_stress = 0.0;
  return CSPH_OK;
}

static int config_check(csph_ctx *ctx, const csph_config *c) {
  if (c->geometry < CSPH_GEOM_1D || c->geometry > CSPH_GEOM_3D)
    return csph_error(ctx, CSPH_ERR_UNSUPPORTED, "geometry %d: only 1 (1D), 2 (2D plane) and 3 (3D) exist", c->geometry);
  if (c->kernel != CSPH_KERNEL_CUBIC && c->kernel != CSPH_KERNEL_WENDLAND_C2)
    return csph_error(ctx, CSPH_ERR_ARG, "kernel %d is unknown", c->kernel);
  if (c->integrator != CSPH_INT_EULER && c->integrator != CSPH_INT_RK2)
    return csph_error(ctx, CSPH_ERR_ARG, "integrator %d is unknown", c->integrator);
  if (c->reconstruction != CSPH_RECON_NONE && c->reconstruction != CSPH_RECON_MUSCL)
    return csph_error(ctx, CSPH_ERR_ARG, "reconstruction %d is unknown", c->reconstruction);
  if (c->limiter != CSPH_LIM_MINMOD && c->limiter != CSPH_LIM_VANLEER && c->limiter != CSPH_LIM_VANLEER_SHOCK)
    return csph_error(ctx, CSPH_ERR_ARG, "limiter %d is unknown", c->limiter);
  if (c->correction != CSPH_CORR_NONE && c->correction != CSPH_CORR_TKC)
    return csph_error(ctx, CSPH_ERR_ARG, "correction %d is unknown", c->correction);
  if (c->interfaces != CSPH_INTERFACE_BONDED && c->interfaces != CSPH_INTERFACE_OPEN)
    return csph_error(ctx, CSPH_ERR_ARG, "interfaces %d is unknown", c->interfaces);
  if (c->h_mode != CSPH_H_EVOLVE && c->h_mode != CSPH_H_CONSTANT)
    return csph_error(ctx, CSPH_ERR_ARG, "h_mode %d is unknown", c->h_mode);
  if (c->k_h != 0.0 && !(c->k_h >= 0.8 && c->k_h <= 3.0))
    return csph_error(ctx, CSPH_ERR_ARG, "k_h = %g outside the usable range [0.8, 3]", c->k_h);
  if (!(c->cfl >= 0.0 && c->cfl <= 1.0)) return csph_error(ctx, CSPH_ERR_ARG, "cfl = %g outside [0, 1]", c->cfl);
  if (!(c->dt_growth >= 1.0 && isfinite(c->dt_growth)))
    return csph_error(ctx, CSPH_ERR_ARG, "dt_growth = %g must be >= 1", c->dt_growth);
  if (!(c->dt_min >= 0.0) || !isfinite(c->dt_min))
    return csph_error(ctx, CSPH_ERR_ARG, "dt_min = %g must be finite and >= 0", c->dt_min);
  if (!(c->skin > 0.0 && c->skin <= 2.0)) return csph_error(ctx, CSPH_ERR_ARG, "skin = %g outside (0, 2]", c->skin);
  if (!(c->artificial_stress >= 0.0 && c->artificial_stress <= 5.0))
    return csph_error(ctx, CSPH_ERR_ARG, "artificial_stress = %g outside [0, 5]", c->artificial_stress);
  if (!(c->conduction >= 0.0 && c->conduction <= 2.0))
    return csph_error(ctx, CSPH_ERR_ARG, "conduction = %g outside [0, 2]", c->conduction);
  for (int k = 0; k < 3; ++k) {
    if (!isfinite(c->gravity[k])) return csph_error(ctx, CSPH_ERR_ARG, "gravity[%d] = %g is not finite", k, c->gravity[k]);
    int lo = c->bc_lo[k], hi = c->bc_hi[k];
    if (lo < CSPH_BC_FREE || lo > CSPH_BC_PERIODIC || hi < CSPH_BC_FREE || hi > CSPH_BC_PERIODIC)
      return csph_error(ctx, CSPH_ERR_ARG, "axis %d: unknown boundary kind (%d, %d)", k, lo, hi);
    if (k >= c->geometry) {
      if (lo != CSPH_BC_FREE || hi != CSPH_BC_FREE)
        return csph_error(ctx, CSPH_ERR_ARG, "axis %d: boundary set on an axis the %dD geometry does not have", k,
                          c->geometry);
      continue;
    }
    if ((lo == CSPH_BC_PERIODIC) != (hi == CSPH_BC_PERIODIC))
      return csph_error(ctx, CSPH_ERR_ARG, "axis %d: periodic must be set at both ends", k);
    if ((lo != CSPH_BC_FREE || hi != CSPH_BC_FREE) && !(c->box_hi[k] > c->box_lo[k] && isfinite(c->box_lo[k]) &&
                                                       isfinite(c->box_hi[k])))
      return csph_error(ctx, CSPH_ERR_ARG, "axis %d: box [%g, %g] must be finite with lo < hi for walls/periodic", k,
                        c->box_lo[k], c->box_hi[k]);
  }
  return CSPH_OK;
}

int csph_sim_create(csph_ctx *ctx, const csph_config *cfg, csph_sim **out) {
  CSPH_CHECK_HANDLE(ctx);
  if (!cfg || !out) return csph_error(ctx, CSPH_ERR_ARG, "csph_sim_create: NULL argument");
  *out = NULL;
  CSPH_CALL(config_check(ctx, cfg));
  int terms; /* before any material: strength and what depends on it come at csph_sim_resize */
  CSPH_CALL(csph_terms_of(ctx, cfg, NULL, 0, &terms));
  csph_sim *sim = calloc(1, sizeof(*sim));
  if (!sim) return csph_error(ctx, CSPH_ERR_NOMEM, "out of memory for the simulation");
  sim->ctx = ctx;
  sim->cfg = *cfg;
  if (sim->cfg.cfl == 0.0) sim->cfg.cfl = cfg->integrator == CSPH_INT_EULER ? 0.3 : 0.5;
  if (sim->cfg.k_h == 0.0) sim->cfg.k_h = cfg->geometry == 1 ? 1.45 : (cfg->geometry == 2 ? 1.55 : 1.3);
  sim->dim = cfg->geometry;
  sim->terms = terms;
  sim->need = csph_fields_need(sim);
  sim->dt_pid = -1;
  *out = sim;
  return CSPH_OK;
}

int csph_sim_destroy(csph_sim **sim) {
  if (!sim) return CSPH_ERR_ARG;
  csph_sim *s = *sim;
  if (s) {
    csph_fields_free(s);
    free(s->mats);
    free(s->ghost);
    free(s->nb_start);
    free(s->nb_list);
    free(s->cell_start);
    free(s->cell_item);
    free(s->cell_of);
    free(s->cell_hmax);
    free(s->cand);
    free(s->scratch);
    free(s);
  }
  *sim = NULL;
  return CSPH_OK;
}

int csph_sim_get_config(const csph_sim *sim, csph_config *cfg) {
  CSPH_CHECK_HANDLE(sim);
  if (!cfg) return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_get_config: NULL config");
  *cfg = sim->cfg;
  return CSPH_OK;
}

int csph_sim_add_material(csph_sim *sim, const csph_material *mat, int *id) {
  CSPH_CHECK_HANDLE(sim);
  if (!mat || !id) return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_add_material: NULL argument");
  if (sim->initialized) return csph_error(sim->ctx, CSPH_ERR_STATE, "materials must be added before init");
  if (sim->n > 0 && mat->shear_modulus > 0.0 && !(sim->need & CSPH_NEED_STRENGTH))
    return csph_error(sim->ctx, CSPH_ERR_STATE,
                      "material %d has strength: add solid materials before csph_sim_resize (stress fields)", sim->nmat);
  CSPH_CALL(csph_material_check(sim->ctx, mat, sim->nmat));
  csph_material *m = realloc(sim->mats, (size_t)(sim->nmat + 1) * sizeof(*m));
  if (!m) return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for materials");
  sim->mats = m;
  sim->mats[sim->nmat] = *mat;
  *id = sim->nmat++;
  return CSPH_OK;
}

int csph_sim_material_count(const csph_sim *sim, int *count) {
  CSPH_CHECK_HANDLE(sim);
  if (!count) return csph_error(sim->ctx, CSPH_ERR_ARG, "NULL count");
  *count = sim->nmat;
  return CSPH_OK;
}

int csph_sim_get_material(const csph_sim *sim, int id, csph_material *mat) {
  CSPH_CHECK_HANDLE(sim);
  if (!mat) return csph_error(sim->ctx, CSPH_ERR_ARG, "NULL material");
  if (id < 0 || id >= sim->nmat)
    return csph_error(sim->ctx, CSPH_ERR_NOTFOUND, "material %d does not exist (%d registered)", id, sim->nmat);
  *mat = sim->mats[id];
  return CSPH_OK;
}

int csph_sim_resize(csph_sim *sim, int64_t n) {
  CSPH_CHECK_HANDLE(sim);
  if (sim->initialized) return csph_error(sim->ctx, CSPH_ERR_STATE, "particles can be resized only before init");
  if (n < 1 || n > INT32_MAX / 2)
    return csph_error(sim->ctx, CSPH_ERR_ARG, "particle count %lld outside [1, %d]", (long long)n, INT32_MAX / 2);
  CSPH_CALL(csph_terms_of(sim->ctx, &sim->cfg, sim->mats, sim->nmat, &sim->terms));
  sim->need = csph_fields_need(sim);
  return csph_parts_reset(sim, n);
}

int csph_sim_count(const csph_sim *sim, int64_t *n) {
  CSPH_CHECK_HANDLE(sim);
  if (!n) return csph_error(sim->ctx, CSPH_ERR_ARG, "NULL count");
  *n = sim->n;
  return CSPH_OK;
}

int csph_sim_field(csph_sim *sim, int field, void **data, int64_t *stride) {
  CSPH_CHECK_HANDLE(sim);
  if (!data || !stride) return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_field: NULL argument");
  if (field < 0 || field >= CSPH_NFIELDS)
    return csph_error(sim->ctx, CSPH_ERR_ARG, "field id %d out of range [0, %d)", field, CSPH_NFIELDS);
  if (!sim->field[field]) {
    csph_field_info info;
    csph_sim_field_info(sim, field, &info);
    return csph_error(sim->ctx, CSPH_ERR_STATE, "field '%s' is not allocated (%s)", info.name,
                      sim->n ? "this scheme does not use it" : "no particles yet: call resize first");
  }
  *data = sim->field[field];
  *stride = sim->stride;
  return CSPH_OK;
}

int csph_sim_generation(const csph_sim *sim, uint64_t *gen) {
  CSPH_CHECK_HANDLE(sim);
  if (!gen) return csph_error(sim->ctx, CSPH_ERR_ARG, "NULL generation");
  *gen = sim->generation;
  return CSPH_OK;
}

int csph_sim_get_clock(const csph_sim *sim, csph_clock *clock) {
  CSPH_CHECK_HANDLE(sim);
  if (!clock) return csph_error(sim->ctx, CSPH_ERR_ARG, "NULL clock");
  clock->t = sim->t;
  clock->step = sim->step;
  clock->dt_prev = sim->dt_prev;
  clock->rebuilds = sim->rebuilds;
  clock->dt_last = sim->dt_last;
  clock->dt_limit = sim->dt_limit;
  clock->dt_particle = sim->dt_pid;
  return CSPH_OK;
}
