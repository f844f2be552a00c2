/* The smoothing kernels (METHOD 2.1) and the lattice identities of METHOD 5.1 / 14:
 *  1. int W dV = 1 for both kernels in 1D, 2D, 3D (Gauss-Legendre quadrature);
 *  2. dw/dq equals a central finite difference of w;
 *  3. compact support: w = dw/dq = 0 for q >= 2, w > 0 and decreasing below;
 *  4. on a periodic lattice, through the library's neighbour lists and periodic ghosts:
 *     sum_b V_b grad W_ab = 0, L_a = sum_b V_b F_ab r_ab n n equals the direct infinite-lattice
 *     sum (so no neighbour is missing), which equals I up to the lattice-sum error measured here,
 *     and the pre-pass correction C_a is L_a^-1;
 *  5. the cube root of the 3D smoothing length (cbrt.h) within one ulp of the exact root. */
#include <math.h>
#include <stdio.h>

#include "flux_common.h"
#include "scenes.h"

static const char *kname[2] = {"cubic", "wendland"};

/* ---------------------------------------------------------------- 1. normalisation */
/* 5-point Gauss-Legendre nodes and weights on [-1, 1]. */
static const double gl_x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
static const double gl_w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                               0.2369268850561891};

/* int W dV over R^d with h = 1: the radial integral of sigma w(q) times the measure of the
 * sphere of radius q (2, 2 pi q, 4 pi q^2). */
static double kernel_integral(int wendland, int dim, int panels) {
  double sum = 0.0;
  for (int i = 0; i < panels; ++i) {
    double a = 2.0 * i / panels, b = 2.0 * (i + 1) / panels, mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (int k = 0; k < 5; ++k) {
      double q = mid + half * gl_x[k];
      double shell = dim == 1 ? 2.0 : (dim == 2 ? 2.0 * CSPH_PI * q : 4.0 * CSPH_PI * q * q);
      sum += half * gl_w[k] * shell * csph_kernel_w(wendland, dim, q);
    }
  }
  return csph_kernel_sigma(wendland, dim) * sum;
}

static void check_normalisation(void) {
  for (int w = 0; w < 2; ++w)
    for (int dim = 1; dim <= 3; ++dim) {
      /* With an even number of panels q = 1 (the M4 break point) is a panel edge, so the
       * integrand is a polynomial of degree <= 7 on every panel and the 5-point rule (exact to
       * degree 9) is exact: what remains is round-off, ~1e-15. 1e-12 leaves room for it; the
       * requirement of METHOD 2.1 is 1e-6. */
      double i64 = kernel_integral(w, dim, 64), i7 = kernel_integral(w, dim, 2);
      printf("int W dV  %-8s %dD = 1 %+.2e\n", kname[w], dim, i64 - 1.0);
      CHECK(fabs(i64 - 1.0) < 1e-12);
      CHECK(fabs(i7 - 1.0) < 1e-12);
    }
}

/* ---------------------------------------------------------------- 2, 3. derivative and support */
static void check_derivative_and_support(void) {
  const double dq = 1e-6;
  for (int w = 0; w < 2; ++w)
    for (int dim = 1; dim <= 3; ++dim) {
      double worst = 0.0;
      for (int i = 1; i < 2000; ++i) {
        double q = i * 1e-3;
        double fd = (csph_kernel_w(w, dim, q + dq) - csph_kernel_w(w, dim, q - dq)) / (2.0 * dq);
        /* central difference: truncation dq^2/6 max|w'''| < 1e-12 (|w'''| <= 10 for both
         * kernels, w is C2 so the jump of w''' at q = 1 adds only O(dq^2)); round-off
         * eps |w| / dq < 3e-10. */
        worst = fmax(worst, fabs(fd - csph_kernel_dw(w, dim, q)));
        CHECK(csph_kernel_w(w, dim, q) > 0.0);
        CHECK(csph_kernel_dw(w, dim, q) < 0.0);
        CHECK(csph_kernel_w(w, dim, q) < csph_kernel_w(w, dim, q - 1e-3));
      }
      printf("dw/dq - finite difference  %-8s %dD  max %.2e\n", kname[w], dim, worst);
      CHECK(worst < 1e-8);
      CHECK(csph_kernel_dw(w, dim, 0.0) == 0.0);
      const double outside[] = {2.0, 2.0 + 1e-15, 2.5, 3.0, 17.0, 1e6};
      for (size_t k = 0; k < sizeof(outside) / sizeof(outside[0]); ++k) {
        CHECK(csph_kernel_w(w, dim, outside[k]) == 0.0);
        CHECK(csph_kernel_dw(w, dim, outside[k]) == 0.0);
      }
      /* continuity at the edge of the support: w, w' -> 0 as q -> 2 */
      CHECK(csph_kernel_w(w, dim, 2.0 - 1e-6) < 1e-15);
      CHECK(fabs(csph_kernel_dw(w, dim, 2.0 - 1e-6)) < 1e-10);
    }
}

/* ---------------------------------------------------------------- 4. lattice identities */
/* L = sum over the infinite cubic lattice of spacing dx (origin excluded) of V F r n n, with
 * h = k_h dx: the reference the library's lists must reproduce. */
static void lattice_L(int wendland, int dim, double dx, double h, double *L) {
  const double sigma = csph_kernel_sigma(wendland, dim), V = pow(dx, dim);
  const int R = (int)ceil(2.0 * h / dx) + 1;
  for (int k = 0; k < dim * dim; ++k) L[k] = 0.0;
  for (int i = -R; i <= R; ++i)
    for (int j = dim > 1 ? -R : 0; j <= (dim > 1 ? R : 0); ++j)
      for (int l = dim > 2 ? -R : 0; l <= (dim > 2 ? R : 0); ++l) {
        double d[3] = {i * dx, j * dx, l * dx};
        double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (r == 0.0) continue;
        double F = -sigma / pow(h, dim + 1) * csph_kernel_dw(wendland, dim, r / h);
        for (int a = 0; a < dim; ++a)
          for (int b = 0; b < dim; ++b) L[a * dim + b] += V * F * d[a] * d[b] / r;
      }
}

static csph_sim *lattice_sim(csph_ctx *ctx, int dim, int wendland, double k_h, int n) {
  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, dim));
  cfg.kernel = wendland ? CSPH_KERNEL_WENDLAND_C2 : CSPH_KERNEL_CUBIC;
  cfg.correction = CSPH_CORR_TKC;
  cfg.k_h = k_h;
  for (int k = 0; k < dim; ++k) {
    cfg.bc_lo[k] = cfg.bc_hi[k] = CSPH_BC_PERIODIC;
    cfg.box_hi[k] = 1.0;
  }
  csph_sim *sim = test_sim_of(ctx, &cfg, NULL);
  int64_t total = 1, st;
  for (int k = 0; k < dim; ++k) total *= n;
  OK(ctx, csph_sim_resize(sim, total));
  double *x = test_field(ctx, sim, "x", &st), *m = test_field(ctx, sim, "m", NULL);
  double *rho = test_field(ctx, sim, "rho", NULL), *p = test_field(ctx, sim, "p", NULL);
  const double dx = 1.0 / n;
  for (int64_t i = 0; i < total; ++i) {
    int64_t c = i;
    for (int k = 0; k < dim; ++k, c /= n) x[k * st + i] = ((double)(c % n) + 0.5) * dx;
    m[i] = pow(dx, dim);
    rho[i] = p[i] = 1.0;
  }
  OK(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE));
  OK(ctx, csph_rhs(sim)); /* ghost state and the TKC pre-pass (C_a in field kgc) */
  return sim;
}

static void check_lattice(csph_ctx *ctx, int dim, int wendland, double k_h, int n, double bound) {
  csph_sim *sim = lattice_sim(ctx, dim, wendland, k_h, n);
  const int64_t st = sim->stride, np = sim->n;
  const double *x = CSPH_R(sim, X), *h = CSPH_R(sim, H), *m = CSPH_R(sim, M), *rho = CSPH_R(sim, RHO);
  const double *kgc = CSPH_R(sim, KGC);
  const double sigma = csph_kernel_sigma(wendland, dim), dx = 1.0 / n;
  double Lref[9], Lerr = 0.0, dev = 0.0, zeroth = 0.0, cinv = 0.0;
  lattice_L(wendland, dim, dx, k_h * dx, Lref);
  for (int a = 0; a < dim; ++a)
    for (int b = 0; b < dim; ++b) dev = fmax(dev, fabs(Lref[a * dim + b] - (a == b ? 1.0 : 0.0)));
  for (int64_t a = 0; a < np; ++a) {
    double G[3] = {0, 0, 0}, S = 0.0, L[9] = {0};
    for (int64_t j = sim->nb_start[a]; j < sim->nb_start[a + 1]; ++j) {
      const int32_t b = sim->nb_list[j];
      double d[3] = {0, 0, 0}, r2 = 0.0;
      for (int k = 0; k < dim; ++k) {
        d[k] = x[k * st + b] - x[k * st + a];
        r2 += d[k] * d[k];
      }
      const double hab = 0.5 * (h[a] + h[b]), r = sqrt(r2);
      const double F = -sigma / pow(hab, dim + 1) * csph_kernel_dw(wendland, dim, r / hab);
      const double V = m[b] / rho[b];
      S += V * F;
      for (int k = 0; k < dim; ++k) G[k] += V * F * d[k] / r;
      for (int i = 0; i < dim; ++i)
        for (int k = 0; k < dim; ++k) L[i * dim + k] += V * F * d[i] * d[k] / r;
    }
    /* Each term of G has a partner of opposite sign on the lattice: the sum cancels up to the
     * rounding of positions, h and the kernel, relative ~1e-15 per term; 1e-12 S allows sums of
     * up to ~1000 neighbours. */
    for (int k = 0; k < dim; ++k) zeroth = fmax(zeroth, fabs(G[k]) / S);
    for (int i = 0; i < dim; ++i)
      for (int k = 0; k < dim; ++k) {
        Lerr = fmax(Lerr, fabs(L[i * dim + k] - Lref[i * dim + k]));
        double ci = 0.0; /* (C_a L_a)_ik, C_a = L_a^-1 where lambda_min > 0.25 (METHOD 5.4) */
        for (int l = 0; l < dim; ++l) ci += kgc[(i * dim + l) * st + a] * L[l * dim + k];
        cinv = fmax(cinv, fabs(ci - (i == k ? 1.0 : 0.0)));
      }
  }
  printf("%dD %-8s k_h %.2f n %2d: |sum V gradW|/sum V F %.1e  |L - L_lattice| %.1e  "
         "|L - I| %.2e (bound %.1e)  |C L - I| %.1e\n",
         dim, kname[wendland], k_h, n, zeroth, Lerr, dev, bound, cinv);
  CHECK(zeroth < 1e-12);
  /* the library's L and the direct lattice sum differ only by rounding (terms of size ~1) */
  CHECK(Lerr < 1e-11);
  /* Off-diagonal terms of L vanish by the lattice's mirror symmetry; the diagonal deviates
   * from 1 by the lattice-sum (aliasing) error of the second moment, an oscillating function
   * of k_h measured here (and printed above); bound is its envelope for this k_h. */
  CHECK(dev < bound);
  for (int i = 0; i < dim; ++i)
    for (int k = 0; k < dim; ++k)
      if (i != k) CHECK(fabs(Lref[i * dim + k]) < 1e-14);
  CHECK(cinv < 1e-12);
  csph_sim_destroy(&sim);
}

/* ---------------------------------------------------------------- 5. cube root */
/* csph_cbrt against long double's cbrtl (64-bit mantissa: 2^-11 of a double's ulp) on 10^6 volumes
 * spread log-uniformly over 10^-30 .. 10^30, and at powers of 2 (exponents of each residue mod 3):
 * within one ulp of the double nearest the root (worst seen 0.73; glibc's cbrt, by the same
 * measure, 3.5). */
static void check_cbrt(void) {
  uint64_t seed = 12345;
  double worst = 0.0;
  for (int i = 0; i < 1000000 + 120; ++i) {
    const double x = i < 1000000 ? pow(10.0, 60.0 * test_rand(&seed) - 30.0) : ldexp(1.0, i - 1000000 - 60);
    const long double root = cbrtl((long double)x);
    const double near = (double)root, ulp = nextafter(near, INFINITY) - near;
    const double err = (double)fabsl((long double)csph_cbrt(x) - root) / ulp;
    worst = err > worst ? err : worst;
  }
  if (!(worst <= 1.0)) fprintf(stderr, "csph_cbrt: %.3f ulp from the root\n", worst);
  CHECK(worst <= 1.0);
}

int main(void) {
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create(&ctx));
  check_normalisation();
  check_derivative_and_support();
  check_cbrt();
  /* Lattice-sum error |L - I| measured for k_h in [1.2, 1.6] (steps of 0.05, both kernels, all
   * dimensions) stays below 3.7e-2; at the library's per-dimension defaults (1.45, 1.55, 1.3)
   * it is at most 2.1e-2 (Wendland 3D) and 6.5e-3 for the cubic spline; with k_h = 2.5 it has
   * fallen below 2.4e-3 everywhere: the sum converges to the continuum integral, which is I. */
  const double def_kh[4] = {0, 1.45, 1.55, 1.3};
  for (int w = 0; w < 2; ++w)
    for (int dim = 1; dim <= 3; ++dim) {
      check_lattice(ctx, dim, w, def_kh[dim], dim == 3 ? 10 : 16, w ? 2.5e-2 : 7e-3);
      check_lattice(ctx, dim, w, 2.5, dim == 3 ? 14 : 16, 2.5e-3);
    }
  check_lattice(ctx, 2, 1, 1.2, 16, 3.7e-2);
  csph_ctx_destroy(&ctx);
  CHECK_DONE();
}
