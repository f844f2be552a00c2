/* eos.c - material parameters, their checks and the per-particle EOS pass (METHOD 11). */
#include <math.h>

#include "eos.h"
#include "impl.h"

int csph_material_default(csph_material *mat) {
  if (!mat) return CSPH_ERR_ARG;
  mat->eos = CSPH_EOS_IDEAL;
  mat->gamma = 1.4;
  mat->p_inf = 0.0;
  mat->rho0 = 0.0;
  mat->c0 = 0.0;
  mat->s = 0.0;
  mat->gamma0 = 0.0;
  mat->p_min = 0.0;
  mat->cs_floor = 0.0;
  mat->shear_modulus = 0.0;
  mat->yield_stress = INFINITY;
  mat->hardening = 0.0;
  return CSPH_OK;
}

#define BAD(cond, ...) \
  do {                 \
    if (cond) return csph_error(ctx, CSPH_ERR_ARG, __VA_ARGS__); \
  } while (0)

int csph_material_check(csph_ctx *ctx, const csph_material *m, int id) {
  BAD(m->eos < CSPH_EOS_IDEAL || m->eos > CSPH_EOS_LINEAR, "material %d: unknown eos %d", id, m->eos);
  if (m->eos == CSPH_EOS_IDEAL || m->eos == CSPH_EOS_STIFFENED) {
    BAD(!(m->gamma > 1.0) || !isfinite(m->gamma), "material %d: gamma = %g must be finite and > 1", id, m->gamma);
    BAD(!(m->p_inf >= 0.0) || !isfinite(m->p_inf), "material %d: p_inf = %g must be finite and >= 0", id, m->p_inf);
    BAD(m->eos == CSPH_EOS_IDEAL && m->p_inf != 0.0,
        "material %d: an ideal gas has p_inf = 0 (got %g); use the stiffened-gas eos", id, m->p_inf);
  } else {
    BAD(!(m->rho0 > 0.0) || !isfinite(m->rho0), "material %d: rho0 = %g must be finite and > 0", id, m->rho0);
    BAD(!(m->c0 > 0.0) || !isfinite(m->c0), "material %d: c0 = %g must be finite and > 0", id, m->c0);
  }
  if (m->eos == CSPH_EOS_MIE_GRUNEISEN) {
    BAD(!(m->s >= 0.0) || !isfinite(m->s), "material %d: Hugoniot slope s = %g must be finite and >= 0", id, m->s);
    BAD(!(m->gamma0 > 0.0) || !isfinite(m->gamma0), "material %d: gamma0 = %g must be finite and > 0", id, m->gamma0);
  }
  BAD(isnan(m->p_min) || m->p_min == INFINITY, "material %d: p_min = %g must be a number below +inf", id, m->p_min);
  BAD(!(m->cs_floor >= 0.0) || !isfinite(m->cs_floor), "material %d: cs_floor = %g must be finite and >= 0", id,
      m->cs_floor);
  BAD(!(m->shear_modulus >= 0.0) || !isfinite(m->shear_modulus),
      "material %d: shear_modulus = %g must be finite and >= 0", id, m->shear_modulus);
  BAD(!(m->yield_stress >= 0.0), "material %d: yield_stress = %g must be >= 0 (inf: elastic)", id, m->yield_stress);
  BAD(!(m->hardening >= 0.0) || !isfinite(m->hardening), "material %d: hardening = %g must be finite and >= 0", id,
      m->hardening);
  return CSPH_OK;
}
#undef BAD

int csph_material_pressure(const csph_material *mat, double rho, double e, double *p) {
  if (!mat || !p || csph_material_check(NULL, mat, 0) || !(rho > 0.0) || !isfinite(e)) return CSPH_ERR_ARG;
  *p = csph_eos_p(mat, rho, e);
  return CSPH_OK;
}

int csph_material_energy(const csph_material *mat, double rho, double p, double *e) {
  if (!mat || !e || csph_material_check(NULL, mat, 0) || !(rho > 0.0) || !isfinite(p)) return CSPH_ERR_ARG;
  *e = csph_eos_e(mat, rho, p);
  return CSPH_OK;
}

int csph_material_sound_speed(const csph_material *mat, double rho, double e, double *cs) {
  if (!mat || !cs || csph_material_check(NULL, mat, 0) || !(rho > 0.0) || !isfinite(e)) return CSPH_ERR_ARG;
  *cs = csph_eos_cs(mat, rho, csph_eos_p(mat, rho, e));
  return CSPH_OK;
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

int64_t csph_eos_update(csph_sim *sim) {
  const int64_t n = sim->n;
  const double *rho = CSPH_R(sim, RHO), *e = CSPH_R(sim, E_INT);
  double *p = CSPH_R(sim, P), *cs = CSPH_R(sim, CS), *cl = CSPH_R(sim, CL), *ct = CSPH_R(sim, CT);
  const int32_t *mat = CSPH_I32(sim, MAT);
  const csph_material *mats = sim->mats;
  int64_t bad = n;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n)) reduction(min : bad)
  for (int64_t i = 0; i < n; ++i)
    if (!csph_eos_store(&mats[mat[i]], rho[i], e[i], i, p, cs, cl, ct)) bad = i < bad ? i : bad;
  return bad < n ? bad : -1;
}
