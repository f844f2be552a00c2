/* eos.h - equations of state, inlined into the particle passes (METHOD section 11). */
#ifndef CSPH_EOS_H
#define CSPH_EOS_H

#include <math.h>
#include <stdint.h>

#include "csph.h"

/* Mie-Grueneisen reference curve: compression eta = 1 - rho0/rho, clipped so s eta < 0.9
 * (METHOD 11.3); returns P_H and e_H and their eta-derivatives (zero for eta < 0, where
 * the reference curve is the linear P = rho0 c0^2 eta with e_H = 0). */
static inline void csph_mg_hugoniot(const csph_material *m, double eta, double *ph, double *eh, double *dph, double *deh) {
  const double k0 = m->rho0 * m->c0 * m->c0;
  if (eta < 0.0) {
    *ph = k0 * eta;
    *dph = k0;
    *eh = *deh = 0.0;
    return;
  }
  double se = m->s * eta;
  se = se < 0.9 ? se : 0.9;
  const double den = 1.0 - se;
  *ph = k0 * eta / (den * den);
  *dph = k0 * (1.0 + se) / (den * den * den);
  *eh = *ph * eta / (2.0 * m->rho0);
  *deh = (*ph + eta * *dph) / (2.0 * m->rho0);
}

/* Pressure P(rho, e) before the floor. */
static inline double csph_eos_p_raw(const csph_material *m, double rho, double e) {
  switch (m->eos) {
    case CSPH_EOS_MIE_GRUNEISEN: {
      double ph, eh, dph, deh;
      csph_mg_hugoniot(m, 1.0 - m->rho0 / rho, &ph, &eh, &dph, &deh);
      return ph + m->gamma0 * m->rho0 * (e - eh);
    }
    case CSPH_EOS_LINEAR: return m->rho0 * m->c0 * m->c0 * (rho / m->rho0 - 1.0);
    default: return (m->gamma - 1.0) * rho * e - m->gamma * m->p_inf;
  }
}

/* Pressure clamped to the material's floor p_min. */
static inline double csph_eos_p(const csph_material *m, double rho, double e) {
  double p = csph_eos_p_raw(m, rho, e);
  return p > m->p_min ? p : m->p_min;
}

/* Bulk sound speed c^2 = dP/drho|_e + P/rho^2 dP/de|_rho at pressure p, clipped to cs_floor. */
static inline double csph_eos_cs(const csph_material *m, double rho, double p) {
  double c2;
  switch (m->eos) {
    case CSPH_EOS_MIE_GRUNEISEN: {
      double ph, eh, dph, deh;
      csph_mg_hugoniot(m, 1.0 - m->rho0 / rho, &ph, &eh, &dph, &deh);
      const double dpde = m->gamma0 * m->rho0;
      c2 = m->rho0 / (rho * rho) * (dph - dpde * deh) + p / (rho * rho) * dpde;
      break;
    }
    case CSPH_EOS_LINEAR: c2 = m->c0 * m->c0; break;
    default: c2 = m->gamma * (p + m->p_inf) / rho;
  }
  double f2 = m->cs_floor * m->cs_floor;
  return sqrt(c2 > f2 ? c2 : f2);
}

/* Inverse: e from rho and P (every EOS here is linear in e; the linear EOS has no e, so e = 0). */
static inline double csph_eos_e(const csph_material *m, double rho, double p) {
  switch (m->eos) {
    case CSPH_EOS_MIE_GRUNEISEN: {
      double ph, eh, dph, deh;
      csph_mg_hugoniot(m, 1.0 - m->rho0 / rho, &ph, &eh, &dph, &deh);
      return eh + (p - ph) / (m->gamma0 * m->rho0);
    }
    case CSPH_EOS_LINEAR: return 0.0;
    default: return (p + m->gamma * m->p_inf) / ((m->gamma - 1.0) * rho);
  }
}

/* The Hugoniot coefficients of the two-shock impedance rho (alpha w + sqrt(beta^2 w^2 + c^2)) of a
 * state compressed by the velocity jump w (pair/contact.h, csph_shock_impedance): the ideal and
 * stiffened gas' exact shock speed (Toro 2009, sec. 4.2: alpha = beta = (gamma + 1)/4), the linear
 * U_s-u_p Hugoniot of Mie-Grueneisen (METHOD 11.3: alpha = s, beta = 0), none for the linear EOS
 * (alpha = beta = 0: the acoustic impedance). */
static inline void csph_eos_shock_slopes(const csph_material *m, double *alpha, double *beta) {
  switch (m->eos) {
    case CSPH_EOS_MIE_GRUNEISEN: *alpha = m->s, *beta = 0.0; break;
    case CSPH_EOS_LINEAR: *alpha = *beta = 0.0; break;
    default: *alpha = *beta = 0.25 * (m->gamma + 1.0);
  }
}

/* Lowest pressure the EOS represents (below it the state is unphysical, not just cut off). */
static inline double csph_eos_p_lowest(const csph_material *m) {
  return (m->eos == CSPH_EOS_IDEAL || m->eos == CSPH_EOS_STIFFENED) ? -m->p_inf : -INFINITY;
}

/* ---- the admissible energy (docs/materials.md, "Admissible states"): a gas's checked after every state
 * update, a solid's after every state update of a scene with strength (integrate.c) and after written
 * fields (writes.c) */

/* Lowest internal energy of an ideal or stiffened gas at density rho: p = (gamma - 1) rho e - gamma p_inf
 * is at or above the bottom -p_inf of its range (csph_eos_p_lowest) where rho e >= p_inf; e = 0 for an
 * ideal gas. Below it csph_eos_store clamps p, and the state is not one of the EOS. None (-inf) where a
 * floor p_min > -p_inf (a liquid's cavitation cut-off) is the model of those states: the clamped p keeps
 * c^2 = gamma (p + p_inf) / rho > 0, as Mie-Grueneisen's spall floor does (csph_solid_e_lowest). Other
 * EOS: none. */
static inline double csph_gas_e_lowest(const csph_material *m, double rho) {
  const int gas = m->eos == CSPH_EOS_IDEAL || m->eos == CSPH_EOS_STIFFENED;
  return gas && !(m->p_min > -m->p_inf) ? m->p_inf / rho : -INFINITY;
}

/* Stored elastic (deviatoric) energy per unit mass S:S/(4 G rho) of particle i (METHOD 1.3: the
 * work of dS = 2 G dD' per unit volume is d(S:S)/(4 G)); 0 for G = 0. S in fields.def order. */
static inline double csph_elastic_energy(const csph_material *m, double rho, const double *S, int64_t st, int64_t i) {
  if (!(m->shear_modulus > 0.0)) return 0.0;
  const double *s = S + i;
  const double ss = s[0] * s[0] + s[st] * s[st] + s[2 * st] * s[2 * st] +
                    2.0 * (s[3 * st] * s[3 * st] + s[4 * st] * s[4 * st] + s[5 * st] * s[5 * st]);
  return ss / (4.0 * m->shear_modulus * rho);
}

/* Cold-compression energy of the linear EOS from rho0: the integral of p/rho^2 drho, c0^2 (ln(rho/rho0)
 * + rho0/rho - 1) >= 0 (log1p keeps it accurate near rho0). */
static inline double csph_linear_e_cold(const csph_material *m, double rho) {
  const double x = rho / m->rho0 - 1.0;
  return m->c0 * m->c0 * (log1p(x) - x / (1.0 + x));
}

/* Lowest internal energy of an admissible state of a solid at density rho that stores the elastic
 * energy e_el: the energy left after e_el must be a state of its EOS. Mie-Grueneisen: the squared
 * sound speed of csph_eos_cs before its floor, rho0/rho^2 (P_H' - Gamma0 rho0 e_H') + P Gamma0 rho0/rho^2,
 * is >= 0, i.e. P >= P_c = -(P_H' - Gamma0 rho0 e_H')/Gamma0 (-rho0 c0^2/Gamma0 in expansion), and the
 * energy of P_c is e_H + (P_c - P_H)/(Gamma0 rho0); none (-inf) if the floor p_min >= P_c keeps c^2 >= 0.
 * Linear: p does not depend on e, so the EOS fixes no zero of e; the thermal energy e - e_cold - e_el must
 * stay at or above the particle's floor e_floor (its initial one less a tolerance, csph_energy_floors).
 * Other EOS: the gas's (csph_gas_e_lowest). */
static inline double csph_solid_e_lowest(const csph_material *m, double rho, double e_el, double e_floor) {
  switch (m->eos) {
    case CSPH_EOS_MIE_GRUNEISEN: {
      double ph, eh, dph, deh;
      csph_mg_hugoniot(m, 1.0 - m->rho0 / rho, &ph, &eh, &dph, &deh);
      const double dpde = m->gamma0 * m->rho0, pc = -(dph - dpde * deh) / m->gamma0;
      return m->p_min >= pc ? -INFINITY : e_el + eh + (pc - ph) / dpde;
    }
    case CSPH_EOS_LINEAR: return e_floor + csph_linear_e_cold(m, rho) + e_el;
    default: return csph_gas_e_lowest(m, rho);
  }
}

/* ---- compiled functions of eos.c */
/* What is wrong with (rho, x) as the initial state of a particle of material m, x being its e or p
 * (energy_from, csph_init_energy): NULL if nothing, else the rule it breaks ("is not finite"), the
 * field at fault ("rho", "e", "p") in *field. */
const char *csph_eos_state_problem(const csph_material *m, int energy_from, double rho, double x, const char **field);
#if defined(__GNUC__)
#define CSPH_NOINLINE __attribute__((noinline))
#else
#define CSPH_NOINLINE
#endif
/* The EOS outputs of particle i from its rho and e: p, c_s and, where the arrays exist (strength),
 * C^l = sqrt(c_b^2 + 4G/(3 rho)) and C^t = sqrt(G/rho) (METHOD 1.6); 0 when p, c_s or e is not
 * finite (the floors would hide a NaN). */
int csph_eos_store(const csph_material *m, double rho, double e, int64_t i, double *p, double *cs, double *cl,
                   double *ct);

#endif /* CSPH_EOS_H */
