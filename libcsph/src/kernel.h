/* kernel.h - smoothing kernels W(r,h) = sigma_d / h^d w(q), q = r/h, support 2h (METHOD 2.1). */
#ifndef CSPH_KERNEL_H
#define CSPH_KERNEL_H

#define CSPH_PI 3.14159265358979323846

/* Normalisation sigma_d of the cubic B-spline (M4) and Wendland C2 kernels. */
static inline double csph_kernel_sigma(int wendland, int dim) {
  if (wendland) return dim == 1 ? 5.0 / 8.0 : (dim == 2 ? 7.0 / (4.0 * CSPH_PI) : 21.0 / (16.0 * CSPH_PI));
  return dim == 1 ? 2.0 / 3.0 : (dim == 2 ? 10.0 / (7.0 * CSPH_PI) : 1.0 / CSPH_PI);
}

/* w(q): M4 1 - 3/2 q^2 + 3/4 q^3 (q<1), (2-q)^3/4 (q<2); Wendland C2 (1-q/2)^4 (2q+1) in 2D/3D,
 * (1-q/2)^3 (1.5q+1) in 1D. Zero for q >= 2. */
static inline double csph_kernel_w(int wendland, int dim, double q) {
  double a = 2.0 - q;
  if (q >= 2.0) return 0.0;
  if (wendland) {
    double b = 0.5 * a; /* 1 - q/2 */
    return dim == 1 ? b * b * b * (1.5 * q + 1.0) : b * b * b * b * (2.0 * q + 1.0);
  }
  return q < 1.0 ? 1.0 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * a * a * a;
}

/* Where |dw/dq| is largest: q = 2/3 for the cubic spline and for Wendland C2 in 1D, 1/2 for Wendland
 * C2 in 2D and 3D (the kernel_core setting holds F there for smaller q). */
static inline double csph_kernel_peak_q(int wendland, int dim) { return wendland && dim > 1 ? 0.5 : 2.0 / 3.0; }

/* dw/dq (<= 0): M4 -3q + 9/4 q^2 (q<1), -3/4 (2-q)^2 (q<2); Wendland -5q(1-q/2)^3 (2D/3D),
 * -3q(1-q/2)^2 (1D). Written branch-light so pair loops vectorise. */
static inline double csph_kernel_dw(int wendland, int dim, double q) {
  double a = 2.0 - q;
  a = a > 0.0 ? a : 0.0;
  if (wendland) {
    double b = 0.5 * a;
    return dim == 1 ? -3.0 * q * b * b : -5.0 * q * b * b * b;
  }
  double inner = q * (-3.0 + 2.25 * q);
  double outer = -0.75 * a * a;
  return q < 1.0 ? inner : outer;
}

#endif /* CSPH_KERNEL_H */
