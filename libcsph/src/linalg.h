/* linalg.h - small dense symmetric matrices (d <= 3) for the kernel-gradient correction. */
#ifndef CSPH_LINALG_H
#define CSPH_LINALG_H

#include <math.h>

/* Smallest eigenvalue of the symmetric d x d matrix a (row-major), closed form. */
static inline double csph_sym_eigmin(int d, const double *a) {
  if (d == 1) return a[0];
  if (d == 2) {
    double m = 0.5 * (a[0] + a[3]), h = 0.5 * (a[0] - a[3]);
    return m - sqrt(h * h + a[1] * a[1]);
  }
  /* trigonometric solution of the characteristic cubic */
  double p1 = a[1] * a[1] + a[2] * a[2] + a[5] * a[5];
  double q = (a[0] + a[4] + a[8]) / 3.0;
  double b0 = a[0] - q, b4 = a[4] - q, b8 = a[8] - q;
  double p2 = b0 * b0 + b4 * b4 + b8 * b8 + 2.0 * p1;
  double p = sqrt(p2 / 6.0);
  if (p == 0.0) return q;
  double det = b0 * (b4 * b8 - a[5] * a[7]) - a[1] * (a[3] * b8 - a[5] * a[6]) + a[2] * (a[3] * a[7] - b4 * a[6]);
  double r = det / (2.0 * p * p * p);
  r = r < -1.0 ? -1.0 : (r > 1.0 ? 1.0 : r);
  double phi = acos(r) / 3.0;
  return q + 2.0 * p * cos(phi + 2.0943951023931954923); /* + 2 pi / 3 */
}

/* Inverse of the symmetric d x d matrix a into inv; returns the determinant. */
static inline double csph_sym_inverse(int d, const double *a, double *inv) {
  if (d == 1) {
    inv[0] = 1.0 / a[0];
    return a[0];
  }
  if (d == 2) {
    double det = a[0] * a[3] - a[1] * a[2];
    double r = 1.0 / det;
    inv[0] = a[3] * r;
    inv[1] = -a[1] * r;
    inv[2] = -a[2] * r;
    inv[3] = a[0] * r;
    return det;
  }
  double c0 = a[4] * a[8] - a[5] * a[7], c1 = a[5] * a[6] - a[3] * a[8], c2 = a[3] * a[7] - a[4] * a[6];
  double det = a[0] * c0 + a[1] * c1 + a[2] * c2;
  double r = 1.0 / det;
  inv[0] = c0 * r;
  inv[1] = (a[2] * a[7] - a[1] * a[8]) * r;
  inv[2] = (a[1] * a[5] - a[2] * a[4]) * r;
  inv[3] = c1 * r;
  inv[4] = (a[0] * a[8] - a[2] * a[6]) * r;
  inv[5] = (a[2] * a[3] - a[0] * a[5]) * r;
  inv[6] = c2 * r;
  inv[7] = (a[1] * a[6] - a[0] * a[7]) * r;
  inv[8] = (a[0] * a[4] - a[1] * a[3]) * r;
  return det;
}

/* Tensile part sum_i max(lambda_i, 0) e_i e_i^T of the symmetric d x d matrix a (row-major) into
 * out, from the eigenpairs of cyclic Jacobi rotations (Golub & Van Loan, sec. 8.5). */
static inline void csph_sym_tensile_part(int d, const double *a, double *out) {
  double m[9], e[9];
  for (int k = 0; k < d * d; ++k) {
    m[k] = a[k];
    e[k] = k % (d + 1) == 0 ? 1.0 : 0.0;
  }
  for (int sweep = 0; sweep < 12; ++sweep) {
    double off = 0.0, diag = 0.0;
    for (int i = 0; i < d; ++i)
      for (int k = 0; k < d; ++k) {
        const double sq = m[i * d + k] * m[i * d + k];
        if (i == k) diag += sq;
        else off += sq;
      }
    if (!(off > 1e-30 * diag)) break;
    for (int p = 0; p < d; ++p)
      for (int q = p + 1; q < d; ++q) {
        const double apq = m[p * d + q];
        if (apq == 0.0) continue;
        /* rotation in the (p, q) plane that zeroes m_pq */
        const double theta = (m[q * d + q] - m[p * d + p]) / (2.0 * apq);
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
        const double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < d; ++k) { /* columns p, q of m and e */
          const double mp = m[k * d + p], mq = m[k * d + q], ep = e[k * d + p], eq = e[k * d + q];
          m[k * d + p] = c * mp - s * mq;
          m[k * d + q] = s * mp + c * mq;
          e[k * d + p] = c * ep - s * eq;
          e[k * d + q] = s * ep + c * eq;
        }
        for (int k = 0; k < d; ++k) { /* rows p, q of m */
          const double mp = m[p * d + k], mq = m[q * d + k];
          m[p * d + k] = c * mp - s * mq;
          m[q * d + k] = s * mp + c * mq;
        }
      }
  }
  for (int i = 0; i < d; ++i)
    for (int k = 0; k < d; ++k) {
      double sum = 0.0;
      for (int l = 0; l < d; ++l) sum += (m[l * d + l] > 0.0 ? m[l * d + l] : 0.0) * e[i * d + l] * e[k * d + l];
      out[i * d + k] = sum;
    }
}

/* Component of a symmetric 3x3 tensor stored as (xx, yy, zz, xy, xz, yz). */
static inline int csph_sym_index(int i, int k) {
  static const int idx[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
  return idx[i][k];
}

#endif /* CSPH_LINALG_H */
