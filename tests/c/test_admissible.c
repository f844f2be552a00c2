/* test_admissible.c - the lowest admissible internal energy of solids and gases (eos.h, csph_solid_e_lowest;
 * docs/materials.md "Admissible states of solids"): where Mie-Grueneisen's squared sound speed
 * turns negative, none under a spall floor above that pressure, and the linear EOS's cold curve
 * plus the stored elastic energy above the particle's floor. */
#include <math.h>

#include "check.h"
#include "eos.h"

static csph_material copper(void) {
  csph_material m;
  csph_material_default(&m);
  m.eos = CSPH_EOS_MIE_GRUNEISEN;
  m.rho0 = 8930.0, m.c0 = 3940.0, m.s = 1.489, m.gamma0 = 2.02, m.p_min = -INFINITY, m.cs_floor = 0.0;
  return m;
}

/* At the bound the squared sound speed of csph_eos_cs (floor 0) changes sign: c > 0 just above it and
 * is clipped to 0 just below. */
static void mie_gruneisen_bound_is_where_c2_vanishes(double ratio) {
  const csph_material m = copper();
  const double rho = ratio * m.rho0, lowest = csph_solid_e_lowest(&m, rho, 0.0, 0.0);
  const double margin = 1e-9 * fabs(lowest);
  CHECK(isfinite(lowest) && lowest < 0.0);
  CHECK(csph_eos_cs(&m, rho, csph_eos_p(&m, rho, lowest + margin)) > 0.0);
  CHECK(csph_eos_cs(&m, rho, csph_eos_p(&m, rho, lowest - margin)) == 0.0);
  /* in expansion the reference curve is P = rho0 c0^2 eta, so P_c = -rho0 c0^2/Gamma0 */
  if (ratio < 1.0) {
    const double k0 = m.rho0 * m.c0 * m.c0, eta = 1.0 - 1.0 / ratio;
    CHECK(fabs(lowest - (-k0 / m.gamma0 - k0 * eta) / (m.gamma0 * m.rho0)) <= 1e-12 * fabs(lowest));
  }
  /* the stored elastic energy raises the bound by itself */
  CHECK(csph_solid_e_lowest(&m, rho, 250.0, 0.0) == lowest + 250.0);
}

static void spall_floor_above_the_tensile_end_removes_the_bound(void) {
  csph_material m = copper();
  m.p_min = -1e9; /* P_c is -rho0 c0^2/Gamma0 = -6.8e10 Pa at rho0 */
  CHECK(csph_solid_e_lowest(&m, m.rho0, 0.0, 0.0) == -INFINITY);
  m.p_min = -1e11;
  CHECK(isfinite(csph_solid_e_lowest(&m, m.rho0, 0.0, 0.0)));
}

static void linear_bound_is_the_floor_plus_cold_and_elastic_energy(void) {
  csph_material m;
  csph_material_default(&m);
  m.eos = CSPH_EOS_LINEAR;
  m.rho0 = 7850.0, m.c0 = 4608.0, m.shear_modulus = 76.9e9;
  CHECK(csph_linear_e_cold(&m, m.rho0) == 0.0);
  const double rho = 1.1 * m.rho0, cold = m.c0 * m.c0 * (log(rho / m.rho0) + m.rho0 / rho - 1.0);
  CHECK(fabs(csph_linear_e_cold(&m, rho) - cold) <= 1e-9 * cold);
  /* S = (xx yy zz xy xz yz), one particle: S:S = 1 + 4 + 9 + 2 (16 + 25 + 36) = 168 (MPa^2) */
  const double S[6] = {1e6, 2e6, 3e6, 4e6, 5e6, 6e6};
  const double e_el = csph_elastic_energy(&m, rho, S, 1, 0);
  CHECK(fabs(e_el - 168e12 / (4.0 * m.shear_modulus * rho)) <= 1e-15 * e_el);
  CHECK(csph_solid_e_lowest(&m, rho, e_el, -5.0) == -5.0 + csph_linear_e_cold(&m, rho) + e_el);
  m.shear_modulus = 0.0;
  CHECK(csph_elastic_energy(&m, rho, S, 1, 0) == 0.0);
}

/* A gas's bound is the bottom of its EOS range, p = -p_inf: rho e = p_inf (csph_gas_e_lowest), the
 * same in a scene with strength; an ideal gas's is e = 0 (its floor p_min = 0 is that bottom); a
 * cavitation floor above -p_inf removes it. */
static void gases_are_bounded_by_their_pressure_range(void) {
  csph_material m;
  csph_material_default(&m);
  CHECK(csph_solid_e_lowest(&m, 1.0, 0.0, 0.0) == 0.0 && csph_gas_e_lowest(&m, 2.0) == 0.0);
  m.eos = CSPH_EOS_STIFFENED, m.gamma = 4.4, m.p_inf = 6e8, m.p_min = -INFINITY;
  const double rho = 1000.0, e = csph_gas_e_lowest(&m, rho);
  CHECK(e == m.p_inf / rho && csph_solid_e_lowest(&m, rho, 0.0, 0.0) == e);
  CHECK(fabs((m.gamma - 1.0) * rho * e - m.gamma * m.p_inf - csph_eos_p_lowest(&m)) <= 1e-6 * m.p_inf);
  m.p_min = 0.0;
  CHECK(csph_gas_e_lowest(&m, rho) == -INFINITY);
  m.p_min = -m.p_inf;
  CHECK(csph_gas_e_lowest(&m, rho) == e);
  m.eos = CSPH_EOS_LINEAR, m.p_min = -INFINITY;
  CHECK(csph_gas_e_lowest(&m, rho) == -INFINITY);
}

int main(void) {
  mie_gruneisen_bound_is_where_c2_vanishes(0.9);
  mie_gruneisen_bound_is_where_c2_vanishes(1.0);
  mie_gruneisen_bound_is_where_c2_vanishes(1.3);
  spall_floor_above_the_tensile_end_removes_the_bound();
  linear_bound_is_the_floor_plus_cold_and_elastic_energy();
  gases_are_bounded_by_their_pressure_range();
  CHECK_DONE();
}
