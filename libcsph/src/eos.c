/* eos.c - materials: their parameters by name (materials.def), their check, the EOS on arrays of
 * states, and the per-particle EOS pass (METHOD 11). */
#include <math.h>
#include <string.h>

#include "eos.h"
#include "params.h"

int csph_material_default(csph_material *mat) {
  if (!mat) return CSPH_ERR_ARG;
  memset(mat, 0, sizeof(*mat));
  csph_param_defaults(&csph_material_params, mat, 1);
  return CSPH_OK;
}

int csph_material_check(csph_ctx *ctx, const csph_material *mat, int *param) {
  if (param) *param = -1;
  if (!mat) return csph_error(ctx, CSPH_ERR_ARG, "csph_material_check: NULL material");
  const int eos = mat->eos;
  if (eos < CSPH_EOS_IDEAL || eos > CSPH_EOS_LINEAR) /* the eos row alone: it selects the other rows */
    return csph_param_check(ctx, &csph_material_params, mat, -1, param);
  CSPH_CALL(csph_param_check(ctx, &csph_material_params, mat, eos, param));
  if (eos == CSPH_EOS_IDEAL && mat->p_inf != 0.0)
    return csph_error(ctx, CSPH_ERR_ARG, "an ideal gas has p_inf = 0 (got %g); use the stiffened-gas eos", mat->p_inf);
  return CSPH_OK;
}

const char *csph_eos_state_problem(const csph_material *m, int energy_from, double rho, double x, const char **field) {
  *field = "rho";
  if (!(rho > 0.0) || !isfinite(rho)) return "must be positive and finite";
  const double lowest = fmax(csph_eos_p_lowest(m), m->p_min);
  if (energy_from == CSPH_INIT_FROM_PRESSURE) {
    *field = "p";
    if (!isfinite(x)) return "is not finite";
    return x >= lowest ? NULL : "is below the range of its material's EOS (p >= max(-p_inf, p_min))";
  }
  *field = "e";
  if (!isfinite(x)) return "is not finite";
  return csph_eos_p_raw(m, rho, x) >= lowest ? NULL : "gives a pressure below the range of its material's EOS";
}

int csph_material_eval(csph_ctx *ctx, const csph_material *mat, int quantity, int64_t n, const double *rho,
                       const double *x, double *out, int64_t *bad) {
  if (bad) *bad = -1;
  if (!mat || n < 0 || (n > 0 && (!rho || !x || !out)))
    return csph_error(ctx, CSPH_ERR_ARG, "csph_material_eval: NULL argument or n = %lld < 0", (long long)n);
  if (quantity < CSPH_EVAL_PRESSURE || quantity > CSPH_EVAL_SOUND_SPEED)
    return csph_error(ctx, CSPH_ERR_ARG,
                      "csph_material_eval: quantity %d is none of pressure (0), energy (1), sound speed (2)", quantity);
  CSPH_CALL(csph_material_check(ctx, mat, NULL));
  const int given = quantity == CSPH_EVAL_ENERGY ? CSPH_INIT_FROM_PRESSURE : CSPH_INIT_FROM_ENERGY;
  for (int64_t i = 0; i < n; ++i) {
    const char *field, *rule = csph_eos_state_problem(mat, given, rho[i], x[i], &field);
    if (rule) {
      if (bad) *bad = i;
      const double value = strcmp(field, "rho") ? x[i] : rho[i];
      return csph_error(ctx, CSPH_ERR_INPUT, "field '%s' = %.17g %s", field, value, rule);
    }
    if (quantity == CSPH_EVAL_ENERGY) {
      out[i] = csph_eos_e(mat, rho[i], x[i]); /* as csph_sim_init derives e */
      continue;
    }
    double pi, ci; /* the per-step EOS of the library, bit for bit */
    csph_eos_store(mat, rho[i], x[i], 0, &pi, &ci, NULL, NULL);
    out[i] = quantity == CSPH_EVAL_PRESSURE ? pi : ci;
  }
  return CSPH_OK;
}

/* One state: CSPH_ERR_ARG for an invalid material or state, as these functions always reported. */
static int eval_one(const csph_material *mat, int quantity, double rho, double x, double *out) {
  if (!out) return CSPH_ERR_ARG;
  return csph_material_eval(NULL, mat, quantity, 1, &rho, &x, out, NULL) == CSPH_OK ? CSPH_OK : CSPH_ERR_ARG;
}

int csph_material_pressure(const csph_material *mat, double rho, double e, double *p) {
  return eval_one(mat, CSPH_EVAL_PRESSURE, rho, e, p);
}

int csph_material_energy(const csph_material *mat, double rho, double p, double *e) {
  return eval_one(mat, CSPH_EVAL_ENERGY, rho, p, e);
}

int csph_material_sound_speed(const csph_material *mat, double rho, double e, double *cs) {
  return eval_one(mat, CSPH_EVAL_SOUND_SPEED, rho, e, cs);
}

/* One compiled copy (never inlined), used by the EOS pass here and by the per-step state pass
 * (integrate.c), so that a restart recomputes the outputs bit for bit: the library is built with
 * reassociation allowed, under which two inlined copies may round differently. */
CSPH_NOINLINE int csph_eos_store(const csph_material *m, double rho, double e, int64_t i, double *p, double *cs,
                                 double *cl, double *ct) {
  double pi = csph_eos_p(m, rho, e);
  double ci = csph_eos_cs(m, rho, pi);
  p[i] = pi;
  cs[i] = ci;
  if (cl) {
    double g_rho = m->shear_modulus / rho;
    cl[i] = sqrt(ci * ci + 4.0 / 3.0 * g_rho);
    ct[i] = sqrt(g_rho);
  }
  return isfinite(pi) && isfinite(ci) && isfinite(e);
}
