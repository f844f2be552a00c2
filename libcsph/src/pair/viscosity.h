/* viscosity.h - the physical viscous stress of a Newtonian fluid at the contact (METHOD 1.5, 6.1;
 * docs/theory/viscosity.md). Values only. */
#ifndef CSPH_PAIR_VISCOSITY_H
#define CSPH_PAIR_VISCOSITY_H

/* The velocity gradient at the contact of a pair: the mean of the particle gradients (METHOD 6.1
 * step 2) with its derivative along the pair replaced by the pair's difference quotient,
 * g = (ga + gb)/2 + (dv / r - (ga + gb)/2 n) n^T, dv = v_b - v_a (the corrected face gradient of
 * finite volumes, Jasak 1996, ch. 3): exact for a linear field like the mean, and it couples
 * the pair directly, as the two-point viscous term of Morris, Fox & Zhu (1997) does, which the
 * mean alone does not (a plate of prescribed particles slips three times less,
 * docs/theory/viscosity.md). The same number from either side of the pair: dv and n change
 * sign together. Row-major d x d, g_ij = dv_i/dx_j. */
static inline void csph_pair_velocity_gradient(int d, const double *ga, const double *gb, const double *dv,
                                               double inv_r, const double *n, double *g) {
  for (int i = 0; i < d; ++i) {
    double gn = 0.0;
    for (int k = 0; k < d; ++k) gn += 0.5 * (ga[i * d + k] + gb[i * d + k]) * n[k];
    const double c = dv[i] * inv_r - gn;
    for (int j = 0; j < d; ++j) g[i * d + j] = 0.5 * (ga[i * d + j] + gb[i * d + j]) + c * n[j];
  }
}

/* The viscous contact traction tau* . nt with tau* = eta (g + g^T - 2/3 div I) = 2 eta D'
 * (METHOD 1.5) of the contact gradient g, the in-plane block (tau_zz of plane strain and the hoop
 * tau_tt of r-z are not needed by a traction in the plane). div = tr(g) + hoop: hoop is the
 * contact's hoop rate U^r / r in r-z (METHOD 7.4, div = du_r/dr + du_z/dz + u_r/r), 0 in the
 * plane (plane strain: the trace is the in-plane one). eta is the pair's mean viscosity and nt
 * the traction normal (n, or the C2 normal with TKC): nt changes sign between the two visits of
 * the pair and nothing else does, so the traction is odd in a, b and momentum and energy stay
 * exact; its power T* . U* is the viscous heating (METHOD 6.1 step 3). */
static inline void csph_viscous_traction(int d, double eta, const double *g, double hoop, const double *nt,
                                         double *t) {
  double div = hoop;
  for (int k = 0; k < d; ++k) div += g[k * d + k];
  for (int i = 0; i < d; ++i) {
    double s = 0.0;
    for (int j = 0; j < d; ++j) s += (g[i * d + j] + g[j * d + i] - (i == j ? (2.0 / 3.0) * div : 0.0)) * nt[j];
    t[i] = eta * s;
  }
}

/* The hoop stress of a particle in r-z, tau_tt = 2 eta (D_tt - div / 3) with div = G_rr + G_zz +
 * D_tt (METHOD 1.5, 7.4): eta the particle's viscosity, G its in-plane velocity gradient (row-major
 * 2 x 2), d_tt its hoop strain rate (U^r k_a, the discrete U^r / r of the hoop sources). It enters the hoop force -sigma_tt / (rho r) e_r of the
 * radial momentum with the pressure and S_tt (flux_loop.inc, hoop_sources). */
static inline double csph_viscous_hoop_stress(double eta, const double *g, double d_tt) {
  return 2.0 * eta * (d_tt - (g[0] + g[3] + d_tt) / 3.0);
}

/* The wall treatment of the viscous gradient (Morris, Fox & Zhu 1997 eq. (30); Takeda et al. 1994):
 * for a pair of a free particle f and a prescribed one w, the prescribed particle's velocity in the
 * viscous gradient is the continuation of the fluid's profile through the wall's velocity at the
 * surface, v_w' = v_w - (d_w / d_f) (v_f - v_w), so the pair's difference is beta (v_w - v_f) with
 * beta = 1 + d_w / d_f = ((x_f - x_w) . m) / d_f, m the wall normal and d_f, d_w the distances of
 * the two particles to the surface: exact for a linear profile at a flat wall. wn = m / d_f is the
 * free particle's field wall_n (the gradient pre-pass), xfw = x_f - x_w. At least 1: a prescribed
 * particle in front of the surface keeps its own velocity. */
static inline double csph_wall_beta(int d, const double *wn, const double *xfw) {
  double beta = 0.0;
  for (int k = 0; k < d; ++k) beta += wn[k] * xfw[k];
  return beta > 1.0 ? beta : 1.0;
}

/* The Shepard sum below which a particle counts as near a free surface for the control. */
#define CSPH_VCTL_SUPPORT 0.98

/* Whether the numerical viscosity control (METHOD 6.3) acts in a pair: not in a pair of two
 * materials (a velocity gradient that may jump; a free and a prescribed particle, a wall, count as
 * one: same_material), nor in a pair that approaches faster than a third of the slower sound speed
 * (a shock: 3 (u_a - u_b) > min c, u along n from a to b, the same number from either side), nor
 * near a free surface (either Shepard sum below CSPH_VCTL_SUPPORT). Symmetric in the pair. */
static inline int csph_viscosity_control_on(int same_material, double approach, double c_min, double support_a,
                                            double support_b) {
  return same_material && 3.0 * approach <= c_min && support_a >= CSPH_VCTL_SUPPORT &&
         support_b >= CSPH_VCTL_SUPPORT;
}

/* The share of the first-order dissipation that a pair's solver keeps: its dissipative traction is
 * Zbar/2 (u_R - u_L) n on the normal velocities fed to the solver, (u_R - u_L) = jump_fed, against
 * the particles' own jump_raw = u_b - u_a in first order. MUSCL's reconstruction makes the share
 * small where the profile is linear and near 1 where the limiter clips (an extremum of the
 * velocity, a kink): the scheme's residual viscosity depends on the flow, and this follows it pair
 * by pair. In [0, 1]; 0 without a jump. The same number from either side of the pair. */
static inline double csph_dissipation_share(double jump_fed, double jump_raw) {
  if (jump_raw == 0.0) return 0.0;
  const double s = jump_fed / jump_raw;
  return s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
}

/* The control's traction of a pair (METHOD 6.3, docs/theory/viscosity.md): minus kappa times the
 * shear part of the solver's dissipative traction Zbar/2 share (u_b - u_a) n, with the particles'
 * jump u_b - u_a replaced by its smooth estimate r n . D'(gm) n / beta from the mean particle
 * gradient gm (D' its symmetric part less a third of its trace, as in the physical stress, with the
 * mean hoop rate hoop in the trace in r-z, 0 in the plane: an isotropic compression, u_r / r =
 * du_r/dr = du_z/dz, is all bulk and keeps its dissipation; beta the wall extrapolation, 1 off
 * walls). First-order CSPH's shear viscosity (METHOD 6.2) is the lattice
 * sum of exactly these tractions, so the control removes it for any lattice, kernel and flow
 * direction; the bulk part (the trace) stays for shocks. It is built from kernel-smoothed
 * gradients, so at the particle scale, where the solver acts on the pair's own jump, the
 * dissipation stays (METHOD 6.3). zbar_half = Z_a Z_b / (Z_a + Z_b). Odd in the pair: n changes
 * sign, nothing else does. */
static inline void csph_viscosity_control_traction(int d, double kappa_share_zbar_half, double r_over_beta,
                                                   const double *gm, double hoop, const double *n, double *t) {
  double div = hoop, nDn = 0.0;
  for (int k = 0; k < d; ++k) div += gm[k * d + k];
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < d; ++j) nDn += n[i] * gm[i * d + j] * n[j];
  const double f = -kappa_share_zbar_half * r_over_beta * (nDn - div / 3.0);
  for (int k = 0; k < d; ++k) t[k] = f * n[k];
}

#endif /* CSPH_PAIR_VISCOSITY_H */
