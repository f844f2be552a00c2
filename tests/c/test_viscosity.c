/* The value-only pieces of the viscous term (pair/viscosity.h, docs/theory/viscosity.md): the wall's
 * extrapolation factor, the switches of the numerical viscosity control (METHOD 6.3), and the
 * control's coefficient against the lattice columns of METHOD 6.2's table. */
#include <float.h>
#include <math.h>

#include "check.h"
#include "impl.h"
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
  /* on: c Zbar h with Zbar = 2 Za Zb / (Za + Zb) = 3 for Za = 2, Zb = 6 */
  const double on = csph_viscosity_control(1, 0.0, 1.0, 1.0, 1.0, 0.1, 2.0, 6.0, 0.5);
  CHECK(close_to(on, 0.1 * 3.0 * 0.5, 4.0 * DBL_EPSILON));
  CHECK(csph_viscosity_control(1, -5.0, 1.0, 1.0, 1.0, 0.1, 2.0, 6.0, 0.5) == on); /* receding: on */
  CHECK(csph_viscosity_control(1, 0.33, 1.0, 1.0, 1.0, 0.1, 2.0, 6.0, 0.5) == on); /* 3 x 0.33 < 1 */
  CHECK(csph_viscosity_control(1, 0.34, 1.0, 1.0, 1.0, 0.1, 2.0, 6.0, 0.5) == 0.0); /* a shock */
  CHECK(csph_viscosity_control(0, 0.0, 1.0, 1.0, 1.0, 0.1, 2.0, 6.0, 0.5) == 0.0);  /* two materials */
  CHECK(csph_viscosity_control(1, 0.0, 1.0, 0.97, 1.0, 0.1, 2.0, 6.0, 0.5) == 0.0); /* a free surface */
  CHECK(csph_viscosity_control(1, 0.0, 1.0, 1.0, 0.97, 0.1, 2.0, 6.0, 0.5) == 0.0);
}

static void coefficient(void) {
  /* METHOD 6.2's table, square / cubic lattice columns (4 digits), and the 1D continuum c_d */
  CHECK(close_to(csph_viscosity_lattice_coefficient(2, 1.2, 0), 0.1208, 1e-3));
  CHECK(close_to(csph_viscosity_lattice_coefficient(2, 1.5, 0), 0.1339, 1e-3));
  CHECK(close_to(csph_viscosity_lattice_coefficient(3, 1.2, 0), 0.1101, 1e-3));
  CHECK(close_to(csph_viscosity_lattice_coefficient(3, 1.5, 0), 0.1178, 1e-3));
  CHECK(close_to(csph_viscosity_lattice_coefficient(2, 1.2, 1), 0.1122, 1e-3));
  CHECK(close_to(csph_viscosity_lattice_coefficient(3, 1.5, 1), 0.1090, 1e-3));
  CHECK(close_to(csph_viscosity_lattice_coefficient(1, 1.45, 0), 0.1556, 1e-3));
}

int main(void) {
  wall_beta();
  control_switches();
  coefficient();
  CHECK_DONE();
}
