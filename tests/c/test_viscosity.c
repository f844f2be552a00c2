/* The value-only pieces of the viscous term (pair/viscosity.h, docs/theory/viscosity.md): the wall's
 * extrapolation factor, the switches of the numerical viscosity control (METHOD 6.3), the share of the
 * first-order dissipation a pair keeps, the control's traction and the r-z hoop terms. */
#include <float.h>
#include <math.h>

#include "check.h"
#include "pair/viscosity.h"

static int close_to(double got, double want, double tol) { return fabs(got - want) <= tol * fmax(1.0, fabs(want)); }

static void wall_beta(void) {
  /* a flat wall y = 0, normal +y: the free particle at y = 0.5 (wn = e_y / 0.5), prescribed ones at
   * y = -0.5 and -1.5: beta = 1 + d_w / d_f = 2 and 4, whatever the offset along x */
  const double wn[2] = {0.0, 2.0}, first[2] = {0.7, 1.0}, second[2] = {-1.0, 2.0};
  CHECK(close_to(csph_wall_beta(2, wn, first), 2.0, DBL_EPSILON));
  CHECK(close_to(csph_wall_beta(2, wn, second), 4.0, DBL_EPSILON));
  /* a prescribed particle in front of the surface, or no wall seen: the plain difference */
  const double none[2] = {0.0, 0.0}, ahead[2] = {0.0, 0.2};
  CHECK(csph_wall_beta(2, wn, ahead) == 1.0);
  CHECK(csph_wall_beta(2, none, first) == 1.0);
}

static void control_switches(void) {
  CHECK(csph_viscosity_control_on(1, 0.0, 1.0, 1.0, 1.0));
  CHECK(csph_viscosity_control_on(1, -5.0, 1.0, 1.0, 1.0));  /* receding: on */
  CHECK(csph_viscosity_control_on(1, 0.33, 1.0, 1.0, 1.0));  /* 3 x 0.33 < 1 */
  CHECK(!csph_viscosity_control_on(1, 0.34, 1.0, 1.0, 1.0)); /* a shock */
  CHECK(!csph_viscosity_control_on(0, 0.0, 1.0, 1.0, 1.0));  /* two materials */
  CHECK(!csph_viscosity_control_on(1, 0.0, 1.0, 0.97, 1.0)); /* a free surface */
  CHECK(!csph_viscosity_control_on(1, 0.0, 1.0, 1.0, 0.97));
}

static void dissipation_share(void) {
  CHECK(csph_dissipation_share(0.5, 2.0) == 0.25);
  CHECK(csph_dissipation_share(-0.5, -2.0) == 0.25); /* the same from the other side */
  CHECK(csph_dissipation_share(3.0, 2.0) == 1.0);    /* at most first order */
  CHECK(csph_dissipation_share(-0.5, 2.0) == 0.0);   /* overshooting reconstruction */
  CHECK(csph_dissipation_share(0.1, 0.0) == 0.0);    /* no jump */
}

static void control_traction(void) {
  /* simple shear u_x = s y, s = 2, the pair at 45 degrees: n . D n = s / 2 = 1, no trace; the
   * solver's first-order dissipation Zbar/2 (u_b - u_a) n with u_b - u_a = r n . G n = r: the control
   * removes exactly it, -k r n with k = kappa share Zbar/2 (and r / beta at a wall) */
  const double g[4] = {0.0, 2.0, 0.0, 0.0}, n[2] = {sqrt(0.5), sqrt(0.5)}, m[2] = {-sqrt(0.5), -sqrt(0.5)};
  double t[2], u[2];
  csph_viscosity_control_traction(2, 3.0, 0.5, g, 0.0, n, t);
  CHECK(close_to(t[0], -1.5 * n[0], 4.0 * DBL_EPSILON) && close_to(t[1], -1.5 * n[1], 4.0 * DBL_EPSILON));
  csph_viscosity_control_traction(2, 3.0, 0.5, g, 0.0, m, u); /* the other visit: odd */
  CHECK(u[0] == -t[0] && u[1] == -t[1]);
  /* a pure dilatation has no shear part: nothing removed (the bulk dissipation stays for shocks) */
  const double dil[9] = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}, n3[3] = {0.6, 0.0, 0.8};
  double t3[3];
  csph_viscosity_control_traction(3, 3.0, 0.5, dil, 0.0, n3, t3);
  CHECK(fabs(t3[0]) + fabs(t3[1]) + fabs(t3[2]) < 4.0 * DBL_EPSILON);
  /* r-z: an isotropic compression u_r = -r, u_z = -z (in-plane G = -I, hoop rate -1) is all bulk:
   * nothing removed; without the hoop rate in the trace its in-plane part would read as shear */
  const double comp[4] = {-1.0, 0.0, 0.0, -1.0};
  double trz[2];
  csph_viscosity_control_traction(2, 3.0, 0.5, comp, -1.0, n, trz);
  CHECK(fabs(trz[0]) + fabs(trz[1]) < 4.0 * DBL_EPSILON);
  csph_viscosity_control_traction(2, 3.0, 0.5, comp, 0.0, n, trz);
  CHECK(fabs(trz[0]) > 0.1);
}

/* r-z (METHOD 1.5, 7.4): the contact stress and the particle's hoop stress of the incompressible
 * radial flow u_r = a r, u_z = -2 a z (G = diag(a, -2a), u_r / r = a, div = 0): tau_rr = tau_tt =
 * 2 eta a, tau_zz = -4 eta a; and of a uniform expansion u_r = a r, u_z = 0 (div = 2a): tau_rr =
 * tau_tt = 2 eta a / 3, tau_zz = -4 eta a / 3. */
static void hoop_stress(void) {
  const double a = 0.7, eta = 3.0, g[4] = {a, 0.0, 0.0, -2.0 * a}, er[2] = {1.0, 0.0}, ez[2] = {0.0, 1.0};
  double t[2];
  csph_viscous_traction(2, eta, g, a, er, t);
  CHECK(close_to(t[0], 2.0 * eta * a, 4.0 * DBL_EPSILON) && t[1] == 0.0);
  csph_viscous_traction(2, eta, g, a, ez, t);
  CHECK(close_to(t[1], -4.0 * eta * a, 4.0 * DBL_EPSILON) && t[0] == 0.0);
  CHECK(close_to(csph_viscous_hoop_stress(eta, g, a), 2.0 * eta * a, 4.0 * DBL_EPSILON));
  const double e[4] = {a, 0.0, 0.0, 0.0};
  csph_viscous_traction(2, eta, e, a, er, t);
  CHECK(close_to(t[0], 2.0 * eta * a / 3.0, 4.0 * DBL_EPSILON));
  csph_viscous_traction(2, eta, e, a, ez, t);
  CHECK(close_to(t[1], -4.0 * eta * a / 3.0, 4.0 * DBL_EPSILON));
  CHECK(close_to(csph_viscous_hoop_stress(eta, e, a), 2.0 * eta * a / 3.0, 4.0 * DBL_EPSILON));
}

int main(void) {
  wall_beta();
  control_switches();
  dissipation_share();
  control_traction();
  hoop_stress();
  CHECK_DONE();
}
