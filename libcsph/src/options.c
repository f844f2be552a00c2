/* options.c - the scheme and scene settings (csph_config): defaults, access by name and the check,
 * all driven by the table CSPH_CONFIG_SETTINGS (csph.h) except the geometry and the relations between axes. */
#include <math.h>
#include <string.h>

#include "impl.h"
#include "params.h"

int csph_config_default(csph_config *cfg, int dim) {
  if (!cfg || dim < CSPH_GEOM_1D || dim > CSPH_GEOM_RZ) return CSPH_ERR_ARG;
  memset(cfg, 0, sizeof(*cfg));
  cfg->geometry = dim;
  csph_param_defaults(&csph_config_params, cfg, dim);
  if (dim == CSPH_GEOM_RZ) cfg->bc_lo[0] = CSPH_BC_SYMMETRY; /* the axis r = 0 (check_axis_rz) */
  return CSPH_OK;
}

/* The axis of the axisymmetric geometry: the lower end of axis 0 (r) is r = 0 with mirror ghosts,
 * a symmetry boundary (METHOD 7.5); its upper end is any boundary, free without a box end. */
static int check_axis_rz(csph_ctx *ctx, const csph_config *c) {
  if (c->bc_lo[0] != CSPH_BC_SYMMETRY || c->box_lo[0] != 0.0)
    return csph_error(ctx, CSPH_ERR_ARG,
                      "axis 0 (r) of the axisymmetric geometry starts at the axis: bc_lo[0] must be symmetry and "
                      "box_lo[0] = 0 (got bc_lo[0] = %d, box_lo[0] = %g)",
                      c->bc_lo[0], c->box_lo[0]);
  if (c->bc_hi[0] == CSPH_BC_PERIODIC) return csph_error(ctx, CSPH_ERR_ARG, "axis 0 (r): r cannot be periodic");
  if (c->bc_hi[0] != CSPH_BC_FREE && !(c->box_hi[0] > 0.0 && isfinite(c->box_hi[0])))
    return csph_error(ctx, CSPH_ERR_ARG, "axis 0 (r): box_hi[0] = %g must be finite and > 0 for a wall", c->box_hi[0]);
  return CSPH_OK;
}

/* Walls and periodic axes: only on the axes of the geometry, periodic at both ends, inside a box. */
static int check_axes(csph_ctx *ctx, const csph_config *c) {
  const int dim = csph_geometry_dim(c->geometry);
  if (c->geometry == CSPH_GEOM_RZ) CSPH_CALL(check_axis_rz(ctx, c));
  for (int k = c->geometry == CSPH_GEOM_RZ ? 1 : 0; k < 3; ++k) {
    const int lo = c->bc_lo[k], hi = c->bc_hi[k];
    if (k >= dim) {
      if (lo != CSPH_BC_FREE || hi != CSPH_BC_FREE)
        return csph_error(ctx, CSPH_ERR_ARG, "axis %d: boundary set on an axis the %dD geometry does not have", k,
                          dim);
      continue;
    }
    if ((lo == CSPH_BC_PERIODIC) != (hi == CSPH_BC_PERIODIC))
      return csph_error(ctx, CSPH_ERR_ARG, "axis %d: periodic must be set at both ends", k);
    if ((lo != CSPH_BC_FREE || hi != CSPH_BC_FREE) &&
        !(c->box_hi[k] > c->box_lo[k] && isfinite(c->box_lo[k]) && isfinite(c->box_hi[k])))
      return csph_error(ctx, CSPH_ERR_ARG, "axis %d: box [%g, %g] must be finite with lo < hi for walls/periodic", k,
                        c->box_lo[k], c->box_hi[k]);
  }
  return CSPH_OK;
}

int csph_config_check(csph_ctx *ctx, const csph_config *cfg, int *param) {
  if (param) *param = -1;
  if (!cfg) return csph_error(ctx, CSPH_ERR_ARG, "csph_config_check: NULL config");
  if (cfg->geometry < CSPH_GEOM_1D || cfg->geometry > CSPH_GEOM_RZ)
    return csph_error(ctx, CSPH_ERR_UNSUPPORTED,
                      "geometry %d: only 1 (1D), 2 (2D plane), 3 (3D) and 4 (axisymmetric r-z) exist", cfg->geometry);
  CSPH_CALL(csph_param_check(ctx, &csph_config_params, cfg, -1, param));
  return check_axes(ctx, cfg);
}
