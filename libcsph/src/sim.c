/* sim.c - simulation handle: creation from checked settings, materials, particle storage and field access. */
#include <stdlib.h>
#include <string.h>

#include "comm.h"
#include "eos.h"
#include "impl.h"

int csph_sim_create(csph_ctx *ctx, const csph_config *cfg, csph_sim **out) {
  CSPH_CHECK_HANDLE(ctx);
  if (!cfg || !out) return csph_error(ctx, CSPH_ERR_ARG, "csph_sim_create: NULL argument");
  *out = NULL;
  CSPH_CALL(csph_config_check(ctx, cfg, NULL));
  CSPH_CALL(csph_isa_resolve(ctx));
  int terms; /* before any material: strength and what depends on it come at csph_sim_resize */
  CSPH_CALL(csph_terms_of(ctx, cfg, NULL, 0, &terms));
  csph_sim *sim = calloc(1, sizeof(*sim));
  if (!sim) return csph_error(ctx, CSPH_ERR_NOMEM, "out of memory for the simulation");
  sim->ctx = ctx;
  sim->cfg = *cfg;
  if (sim->cfg.cfl == 0.0) sim->cfg.cfl = cfg->integrator == CSPH_INT_EULER ? 0.3 : 0.5;
  sim->dim = csph_geometry_dim(cfg->geometry);
  if (sim->cfg.k_h == 0.0) sim->cfg.k_h = sim->dim == 1 ? 1.45 : (sim->dim == 2 ? 1.55 : 1.3);
  sim->terms = terms;
  sim->need = csph_fields_need(sim);
  sim->clock.dt_particle = -1;
  *out = sim;
  return CSPH_OK;
}

int csph_sim_destroy(csph_sim **sim) {
  if (!sim) return CSPH_ERR_ARG;
  csph_sim *s = *sim;
  if (s) {
    csph_fields_free(s);
    free(s->mats);
    free(s->shock_slopes);
    free(s->viscosity);
    free(s->p_lowest);
    free(s->prescribed);
    free(s->ghost);
    csph_comm_release(s);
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
  if (sim->n > 0 && mat->viscosity > 0.0 && !(sim->need & CSPH_NEED_VISC))
    return csph_error(sim->ctx, CSPH_ERR_STATE,
                      "material %d has viscosity: add viscous materials before csph_sim_resize (velocity gradient)",
                      sim->nmat);
  if (sim->n > 0 && mat->motion == CSPH_MOTION_PRESCRIBED && (sim->need & CSPH_NEED_VISC) &&
      !(sim->need & CSPH_NEED_VISC_WALLS))
    return csph_error(sim->ctx, CSPH_ERR_STATE,
                      "material %d is prescribed in a viscous scene: add it before csph_sim_resize (wall_n)", sim->nmat);
  if (sim->n > 0 && mat->motion == CSPH_MOTION_PRESCRIBED && !(mat->shear_modulus > 0.0) &&
      (sim->need & CSPH_NEED_STRENGTH) && sim->cfg.geometry != CSPH_GEOM_1D && !(sim->need & CSPH_NEED_VISC_WALLS))
    return csph_error(sim->ctx, CSPH_ERR_STATE,
                      "material %d is a frictionless prescribed body in a scene with strength: add it before "
                      "csph_sim_resize (wall_n)", sim->nmat);
  if (csph_material_check(sim->ctx, mat, NULL) != CSPH_OK) {
    char why[sizeof(sim->ctx->msg)];
    strcpy(why, sim->ctx->msg);
    return csph_error(sim->ctx, CSPH_ERR_ARG, "material %d: %s", sim->nmat, why);
  }
  csph_material *m = realloc(sim->mats, (size_t)(sim->nmat + 1) * sizeof(*m));
  if (!m) return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for materials");
  sim->mats = m;
  sim->mats[sim->nmat] = *mat;
  double *slopes = realloc(sim->shock_slopes, (size_t)(sim->nmat + 1) * 2 * sizeof(*slopes));
  if (!slopes) return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for materials");
  sim->shock_slopes = slopes;
  csph_eos_shock_slopes(mat, &slopes[2 * sim->nmat], &slopes[2 * sim->nmat + 1]);
  double *eta = realloc(sim->viscosity, (size_t)(sim->nmat + 1) * sizeof(*eta));
  if (!eta) return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for materials");
  sim->viscosity = eta;
  eta[sim->nmat] = mat->viscosity;
  double *lowest = realloc(sim->p_lowest, (size_t)(sim->nmat + 1) * sizeof(*lowest));
  if (!lowest) return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for materials");
  sim->p_lowest = lowest;
  lowest[sim->nmat] = csph_eos_p_lowest(mat);
  int32_t *walls = realloc(sim->prescribed, (size_t)(sim->nmat + 1) * sizeof(*walls));
  if (!walls) return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for materials");
  sim->prescribed = walls;
  walls[sim->nmat] = mat->motion == CSPH_MOTION_PRESCRIBED;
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
  if (sim->initialized && csph_fields_writable(sim, field)) sim->written = 1;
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
  *clock = sim->clock;
  return CSPH_OK;
}
