/* viscosity_control.c - the coefficients of the numerical viscosity control (METHOD 6.3,
 * docs/theory/viscosity.md): the pair loop removes eta_num,ab = c Zbar_ab h_ab from the physical
 * viscosity of a pair, c the first-order estimate of METHOD 6.2 for the kernel, dimension and
 * k_h, or its share measured for MUSCL (viscosity_control_muscl) in reconstructed pairs. */
#include <math.h>

#include "impl.h"
#include "kernel.h"

/* The residual of MUSCL (van Leer) as a share of the first-order estimate: the decaying shear wave
 * (32 particles a wavelength, eta_num / eta = 1 and 10) reads 1.4 % of it, METHOD 6.4. */
#define CSPH_VCTL_MUSCL_SHARE 0.014

/* c_d = eta_num / (Zbar h) of first-order CSPH for a shear flow along an axis of the square (cubic)
 * lattice with h = k_h dx: (1 / 2h) dx^d sum_b F(r_b) r_b^2 n_x^2 n_y^2 (METHOD Appendix B with the
 * lattice's fourth moment of n); in 1D the continuum I / (6h), I = int F(s) s^2 ds. The same sums as
 * pycsph.viscosity.lattice_coefficient. */
double csph_viscosity_lattice_coefficient(int dim, double k_h, int wendland) {
  const double sigma = csph_kernel_sigma(wendland, dim);
  if (dim == 1) { /* 2 int_0^2 F q^2 dq / 6 at h = 1, trapezoids */
    const int n = 20000;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double q = 2.0 * i / n, f = -sigma * csph_kernel_dw(wendland, 1, q) * q * q;
      sum += (i == 0 || i == n) ? 0.5 * f : f;
    }
    return sum * (2.0 / n) * 2.0 / 6.0;
  }
  const int reach = (int)ceil(2.0 * k_h);
  double sum = 0.0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = dim == 3 ? -reach : 0; k <= (dim == 3 ? reach : 0); ++k) {
        const double s = sqrt((double)(i * i + j * j + k * k));
        if (s == 0.0) continue;
        const double r = s / k_h, nx = i / s, ny = j / s;
        sum += -sigma * csph_kernel_dw(wendland, dim, r) * r * r * nx * nx * ny * ny;
      }
  return sum / pow(k_h, dim) / 2.0;
}

void csph_viscosity_control_coefficients(const csph_sim *sim, double *first, double *muscl) {
  *first = *muscl = 0.0;
  if (!(sim->terms & CSPH_T_VISCCTL)) return;
  *first = csph_viscosity_lattice_coefficient(sim->dim, sim->cfg.k_h, sim->cfg.kernel == CSPH_KERNEL_WENDLAND_C2);
  *muscl = *first * (sim->cfg.viscosity_control_muscl > 0.0 ? sim->cfg.viscosity_control_muscl : CSPH_VCTL_MUSCL_SHARE);
}
