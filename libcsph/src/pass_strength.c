/* pass_strength.c - deviatoric stress of solids: Jaumann-rate Hooke law (METHOD 1.3) and von
 * Mises radial return with linear hardening (METHOD 1.4). Runs only when a material has G > 0. */
#include <math.h>

#include "impl.h"
#include "linalg.h"

/* r-z: the hoop part of the Jaumann rate (METHOD 7.4), added to the in-plane rate of
 * csph_strength_rates: 2 G dev(D_tt e_t e_t), with D_tt = U^r / r the hoop strain rate of the pair
 * loop (the same number as in continuity, so tr D = d eps / dt) and S_tt the zz component of S;
 * dev is linear, so the sum is 2 G dev(D) with D = diag-block(G) + D_tt e_t e_t. No spin: Omega has
 * only its rz component, which does not rotate S_tt. */
static void hoop_rates(csph_sim *sim, const double *hoop) {
  const int64_t n = sim->n, st = sim->stride;
  double *dS = CSPH_R(sim, DS);
  const int32_t *mat = CSPH_I32(sim, MAT);
  const csph_material *mats = sim->mats;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
  for (int64_t a = 0; a < n; ++a) {
    const double G = mats[mat[a]].shear_modulus;
    if (!(G > 0.0)) continue;
    const double third = 2.0 * G * hoop[a] / 3.0;
    dS[a] -= third;                /* rr */
    dS[st + a] -= third;           /* zz */
    dS[2 * st + a] += 2.0 * third; /* tt */
  }
}

/* dS/dt = 2 G D' + Omega S - S Omega from the contact velocity gradient G_ij = dU_i/dx_j of the
 * pair loop (METHOD 3.6); tensors are 3x3, the in-plane block from the dim x dim gradient, D_zz = 0
 * (plane strain) or, in r-z, the hoop strain rate (hoop_rates). */
void csph_strength_rates(csph_sim *sim) {
  const int64_t n = sim->n, st = sim->stride;
  const int dim = sim->dim;
  const double *vg = CSPH_R(sim, VGRAD), *S = CSPH_R(sim, S);
  double *dS = CSPH_R(sim, DS);
  const int32_t *mat = CSPH_I32(sim, MAT);
  const csph_material *mats = sim->mats;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
  for (int64_t a = 0; a < n; ++a) {
    const double G = mats[mat[a]].shear_modulus;
    double g[3][3] = {{0}}, s[3][3], D[3][3], W[3][3];
    for (int i = 0; i < dim; ++i)
      for (int k = 0; k < dim; ++k) g[i][k] = vg[(i * dim + k) * st + a];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        s[i][k] = S[csph_sym_index(i, k) * st + a];
        D[i][k] = 0.5 * (g[i][k] + g[k][i]);
        W[i][k] = 0.5 * (g[i][k] - g[k][i]);
      }
    const double tr3 = (D[0][0] + D[1][1] + D[2][2]) / 3.0;
    for (int c = 0; c < 6; ++c) {
      static const int ax[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
      const int i = ax[c][0], k = ax[c][1];
      double spin = 0.0;
      for (int l = 0; l < 3; ++l) spin += W[i][l] * s[l][k] - s[i][l] * W[l][k];
      dS[c * st + a] = G > 0.0 ? 2.0 * G * (D[i][k] - (i == k ? tr3 : 0.0)) + spin : 0.0;
    }
  }
  const double *hoop = CSPH_R(sim, HOOP); /* r-z with strength, else NULL */
  if (hoop) hoop_rates(sim, hoop);
}

/* Radial return to the yield surface sigma_eq = sqrt(3 J2) <= Y0 + H eps_p (Wilkins 1964), after
 * each stage (METHOD 10.2), each adding its plastic strain increment (sigma_eq - Y)/(3G + H). With
 * RK2 eps_p is averaged like S (fields.def): half of the predictor's return survives in
 * S = (S0 + S1 + dt dS1)/2, so half of its increment counts, and the step's plastic strain is
 * dep1 / 2 + dep2 (dep2 alone is half the plastic strain of a steady flow, and gives half its
 * hardening: docs/theory/bending.md, "The plastic strain of the RK2 step"). */
void csph_strength_return(csph_sim *sim) {
  const int64_t n = sim->n, st = sim->stride;
  double *S = CSPH_R(sim, S), *eps_p = CSPH_R(sim, EPS_P);
  const int32_t *mat = CSPH_I32(sim, MAT);
  const csph_material *mats = sim->mats;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
  for (int64_t a = 0; a < n; ++a) {
    const csph_material *m = &mats[mat[a]];
    if (!(m->shear_modulus > 0.0) || m->yield_stress == INFINITY) continue;
    const double *c = S + a;
    const double j2 = 0.5 * (c[0] * c[0] + c[st] * c[st] + c[2 * st] * c[2 * st]) +
                      c[3 * st] * c[3 * st] + c[4 * st] * c[4 * st] + c[5 * st] * c[5 * st];
    const double seq = sqrt(3.0 * j2), Y = m->yield_stress + m->hardening * eps_p[a];
    if (seq <= Y) continue;
    const double dep = (seq - Y) / (3.0 * m->shear_modulus + m->hardening); /* linear hardening */
    const double f = (Y + m->hardening * dep) / seq;
    for (int k = 0; k < 6; ++k) S[k * st + a] *= f;
    eps_p[a] += dep;
  }
}

/* Artificial stress of Monaghan (2000) and Gray, Monaghan & Swift (2001, sec. 4), in stress units:
 * R = -eps sum_i max(sigma_i, 0) e_i e_i^T over the principal stresses sigma_i of the in-plane
 * (dim x dim) block of sigma = -p I + S; zero in compression. For real and ghost particles, from
 * the p and S the halo copied, so the pair loop reads R_b like any other state. */
void csph_artificial_stress(csph_sim *sim) {
  const int64_t n = sim->n + sim->ng, st = sim->stride;
  const int dim = sim->dim;
  const double eps = sim->cfg.artificial_stress;
  const double *p = CSPH_R(sim, P), *S = CSPH_R(sim, S);
  double *R = CSPH_R(sim, R_ART);
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, n))
  for (int64_t a = 0; a < n; ++a) {
    double sig[9], ten[9];
    for (int i = 0; i < dim; ++i)
      for (int k = 0; k < dim; ++k) sig[i * dim + k] = S[csph_sym_index(i, k) * st + a] - (i == k ? p[a] : 0.0);
    csph_sym_tensile_part(dim, sig, ten);
    for (int c = 0; c < 6; ++c) R[c * st + a] = 0.0;
    for (int i = 0; i < dim; ++i)
      for (int k = i; k < dim; ++k) R[csph_sym_index(i, k) * st + a] = -eps * ten[i * dim + k];
  }
}
