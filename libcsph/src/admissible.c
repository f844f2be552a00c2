/* admissible.c - the admissible internal energy of solids and gases (docs/materials.md, "Admissible
 * states"): the floors of the linear EOS set at init, and the error that names a particle below its bound. */
#include <math.h>
#include <stdlib.h>

#include "comm.h"
#include "eos.h"
#include "impl.h"

/* The floor of particle i of a linear-EOS material: its initial thermal energy e - e_cold - e_el less
 * CSPH_ENERGY_SLACK times the material's energy scale, the largest initial v^2/2 + e_cold + e_el of its
 * particles or, if larger, cs_floor^2 (the energy of the slowest speed the material resolves; a body
 * at rest has no other). The scheme's account of e lags the state's elastic energy by a discretisation
 * error: in the bent free-free plate (cases/beam_2d, n = 6, steel: scale cs_floor^2 = 21 J/kg) by up to
 * 0.47 J/kg with minmod and 4.2 J/kg with artificial stress, runs that lose energy; with van Leer it
 * grows without bound (docs/materials.md). */
#define CSPH_ENERGY_SLACK 4.0

int csph_energy_floors(csph_sim *sim) {
  if (!sim->field[CSPH_F_E_FLOOR]) return CSPH_OK;
  const int64_t n = sim->n, st = sim->stride;
  const double *v = CSPH_R(sim, V), *rho = CSPH_R(sim, RHO), *e = CSPH_R(sim, E_INT), *S = CSPH_R(sim, S);
  const int32_t *mat = CSPH_I32(sim, MAT);
  double *floor = CSPH_R(sim, E_FLOOR);
  double *scale = calloc((size_t)sim->nmat, sizeof(double));
  if (!scale) return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for the energy floors");
  for (int64_t i = 0; i < n; ++i) {
    const csph_material *mt = &sim->mats[mat[i]];
    if (mt->eos != CSPH_EOS_LINEAR) continue;
    double v2 = 0.0;
    for (int k = 0; k < sim->dim; ++k) v2 += v[k * st + i] * v[k * st + i];
    const double stored = csph_linear_e_cold(mt, rho[i]) + csph_elastic_energy(mt, rho[i], S, st, i);
    floor[i] = e[i] - stored; /* the thermal energy; the slack is taken below */
    scale[mat[i]] = fmax(scale[mat[i]], 0.5 * v2 + stored);
  }
  csph_comm_reduce(sim, scale, sim->nmat, CSPH_COMM_MAX);
  for (int64_t i = 0; i < n; ++i) {
    const csph_material *mt = &sim->mats[mat[i]];
    if (mt->eos != CSPH_EOS_LINEAR) {
      floor[i] = -INFINITY;
      continue;
    }
    floor[i] -= CSPH_ENERGY_SLACK * fmax(scale[mat[i]], mt->cs_floor * mt->cs_floor);
  }
  free(scale);
  return CSPH_OK;
}

double csph_energy_lowest(const csph_sim *sim, int64_t i) {
  const csph_material *mt = &sim->mats[CSPH_I32(sim, MAT)[i]];
  const double rho = CSPH_R(sim, RHO)[i];
  if (!sim->field[CSPH_F_E_FLOOR]) return csph_gas_e_lowest(mt, rho);
  return csph_solid_e_lowest(mt, rho, csph_elastic_energy(mt, rho, CSPH_R(sim, S), sim->stride, i),
                             CSPH_R(sim, E_FLOOR)[i]);
}

int64_t csph_first_inadmissible(const csph_sim *sim) {
  if (!sim->field[CSPH_F_E_FLOOR]) return -1;
  const double *e = CSPH_R(sim, E_INT);
  for (int64_t i = 0; i < sim->n; ++i)
    if (!(e[i] >= csph_energy_lowest(sim, i))) return i;
  return -1;
}

int csph_energy_error(csph_sim *sim, int64_t i, int status, const char *where) {
  const int m = CSPH_I32(sim, MAT)[i];
  const double e = CSPH_R(sim, E_INT)[i], lowest = csph_energy_lowest(sim, i);
  const int eos = sim->mats[m].eos;
  const char *rule = eos == CSPH_EOS_MIE_GRUNEISEN ? "where its squared sound speed turns negative"
                     : eos == CSPH_EOS_LINEAR
                         ? "its initial thermal energy e - e_cold - S:S/(4 G rho) less the tolerance"
                         : "a gas: rho e = p_inf, where its pressure reaches the bottom -p_inf of its range; a "
                           "strong shock or expansion into cold gas is held by the two-shock solver with the shock "
                           "limiter and conduction, pycsph's scheme tkc-muscl-strong, docs/theory/strong-shocks.md";
  if (status == CSPH_ERR_INPUT)
    return csph_error(sim->ctx, status,
                      "particle %lld (material %d): field 'e' = %.9g is below the lowest internal energy its EOS "
                      "admits there, %.9g (%s; docs/materials.md)",
                      (long long)CSPH_I64(sim, ID)[i], m, e, lowest, rule);
  return csph_error(sim->ctx, status,
                    "step %lld, t = %.9g: particle %lld (material %d) has internal energy e = %.9g below the lowest "
                    "its EOS admits there, %.9g (%s; docs/materials.md) (%s)",
                    (long long)sim->clock.step, sim->clock.t, (long long)CSPH_I64(sim, ID)[i], m, e, lowest, rule,
                    where);
}
