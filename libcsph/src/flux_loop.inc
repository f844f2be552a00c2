/*
 * flux_loop.inc - the CSPH pair loop (METHOD 3.9), written once and instantiated per
 * dimension (flux_1d.c, flux_2d.c, flux_3d.c define CSPH_DIM before including it) and per
 * compile-time term mask T (DESIGN section 5): every `if (T & CSPH_T_...)` below is resolved
 * by the compiler, so a scene pays only for the terms it uses.
 *
 * Gather form: each real particle a sums over its neighbour list and writes only itself. Each
 * pair's Riemann problem is solved in its canonical orientation (lower global id is the left
 * state, METHOD 3.7), so the two visits of a pair produce exactly opposite tractions and the
 * same contact velocity: momentum and total energy are conserved to round-off.
 */
#include "gradient_loop.inc"

#define D CSPH_DIM

/* slope limiters phi(delta, Delta) of METHOD 4.3; both are odd: phi(-x,-y) = -phi(x,y) */
static inline double CSPH_CAT(limit_, D)(int vanleer, double dl, double dd) {
  double prod = dl * dd;
  double mm = fabs(dl) < fabs(dd) ? dl : dd;
  double vl = 2.0 * prod / (dl + dd);
  double phi = vanleer ? vl : mm;
  return prod > 0.0 ? phi : 0.0;
}

/* The pair sums of one real particle a (METHOD 3.9), T a compile-time constant in every variant. */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(flux_particle_, D)(const csph_flux_view *fv, const int64_t a, const int T) {
  const int64_t st = fv->st;
  const double *x = fv->x, *v = fv->v, *m = fv->m, *rho = fv->rho, *p = fv->p, *e = fv->e, *h = fv->h;
  const double *kgc = fv->kgc, *gv = fv->gv, *gp = fv->gp, *gS = fv->gS, *S = fv->S, *ct = fv->ct, *Rart = fv->Rart;
  /* wave speed of the solver: longitudinal C^l for strength scenes, else the bulk sound speed */
  const double *cw = (T & CSPH_T_STRENGTH) ? fv->cl : fv->cs;
  const int64_t *id = fv->id, *start = fv->start;
  const int32_t *mat = fv->mat, *list = fv->list;
  const int wendland = (T & CSPH_T_WENDLAND) != 0, vanleer = (T & CSPH_T_VANLEER) != 0;
  const double sigma = csph_kernel_sigma(wendland, D);
  {
    double xa[D], va[D], Ca[D * D] = {0}, gva[D * D] = {0}, gpa[D] = {0}, Sa[D * D] = {0}, gSa[6 * D] = {0};
    double Ra[D * D] = {0};
    for (int k = 0; k < D; ++k) {
      xa[k] = x[k * st + a];
      va[k] = v[k * st + a];
    }
    if (T & CSPH_T_TKC)
      for (int k = 0; k < D * D; ++k) Ca[k] = kgc[k * st + a];
    if (T & CSPH_T_MUSCL) {
      for (int k = 0; k < D * D; ++k) gva[k] = gv[k * st + a];
      for (int k = 0; k < D; ++k) gpa[k] = gp[k * st + a];
    }
    if (T & CSPH_T_STRENGTH)
      for (int i = 0; i < D; ++i)
        for (int k = 0; k < D; ++k) Sa[i * D + k] = S[csph_sym_index(i, k) * st + a];
    if ((T & CSPH_T_STRENGTH) && (T & CSPH_T_MUSCL))
      for (int k = 0; k < 6 * D; ++k) gSa[k] = gS[k * st + a];
    if (T & CSPH_T_ARTSTRESS)
      for (int i = 0; i < D; ++i)
        for (int k = 0; k < D; ++k) Ra[i * D + k] = Rart[csph_sym_index(i, k) * st + a];
    const double rho_a = rho[a], p_a = p[a], cs_a = cw[a], Z_a = rho_a * cs_a, h_a = h[a];
    const double Zt_a = (T & CSPH_T_STRENGTH) ? rho_a * ct[a] : 0.0;
    const double inv_rho_a = 1.0 / rho_a;
    const double e_a = (T & CSPH_T_CONDUCT) ? e[a] : 0.0;
    const int64_t id_a = id[a];
    const int32_t mat_a = mat[a];
    /* lane sums: neighbour j of the list adds into lane j mod CSPH_LANES (csph_lanes.h) */
    double acc_eps[CSPH_LANES] = {0}, acc_E[CSPH_LANES] = {0}, acc_v[D][CSPH_LANES] = {{0}};
    double Ga[D * D][CSPH_LANES] = {{0}}, vmax[CSPH_LANES];
    for (int l = 0; l < CSPH_LANES; ++l) vmax[l] = cs_a;
    const int64_t j_end = start[a + 1];
    for (int64_t j0 = start[a]; j0 < j_end; j0 += CSPH_LANES)
    for (int l = 0; l < CSPH_LANES; ++l) {
      const int32_t b = csph_lane_neighbor(list, j0 + l, j_end, a);
      double d[D], nv[D], r2 = 0.0;
      for (int k = 0; k < D; ++k) {
        d[k] = x[k * st + b] - xa[k];
        r2 += d[k] * d[k];
      }
      /* kernel gradient magnitude F_ab = -dW/dr(r_ab, h_ab), h_ab = (h_a + h_b)/2 (METHOD 2.2) */
      const double hab = 0.5 * (h_a + h[b]), inv_h = 1.0 / hab;
      const double r = sqrt(r2), q = r * inv_h;
      double inv_hd1 = inv_h * inv_h;
      for (int k = 1; k < D; ++k) inv_hd1 *= inv_h;
      const double F = -sigma * inv_hd1 * csph_kernel_dw(wendland, D, q);
      const double inv_r = r2 > 0.0 ? 1.0 / r : 0.0;
      double ua = 0.0, ub = 0.0;
      for (int k = 0; k < D; ++k) {
        nv[k] = d[k] * inv_r;
        ua += va[k] * nv[k];
        ub += v[k * st + b] * nv[k];
      }
      const double rho_b = rho[b], Z_b = rho_b * cw[b];
      const double wa = 2.0 * m[b] / rho_b * F; /* 2 V_b F_ab (METHOD 3.5) */
      double wp = wa; /* weight of this pair's contributions (0 for an open interface) */

      /* states fed to the solver: particle values, or MUSCL reconstruction (METHOD 4.3) */
      double uar = ua, ubr = ub, par = p_a, pbr = p[b];
      double half = 0.0, dva[D] = {0}, dvb[D] = {0}, du_a = 0.0, du_b = 0.0, dp_a = 0.0, dp_b = 0.0;
      if (T & CSPH_T_MUSCL) {
        half = mat[b] == mat_a ? 0.5 : 0.0; /* first order across interfaces */
        for (int i = 0; i < D; ++i) {
          double ga = 0.0, gb = 0.0;
          for (int k = 0; k < D; ++k) {
            ga += gva[i * D + k] * d[k];
            gb += gv[(i * D + k) * st + b] * d[k];
          }
          dva[i] = ga; /* velocity increments over d, for the tangential part */
          dvb[i] = gb;
          du_a += nv[i] * ga;
          du_b += nv[i] * gb;
          dp_a += gpa[i] * d[i];
          dp_b += gp[i * st + b] * d[i];
        }
        const double jump_u = ub - ua, jump_p = p[b] - p_a;
        /* vanleer-shock: minmod for the normal velocity where the pair approaches, ua > ub (the
         * same test from either side; docs/theory/sod-oscillation.md) */
        const int vanleer_u = (T & CSPH_T_SHOCKLIM) ? ua <= ub : vanleer;
        uar = ua + half * CSPH_CAT(limit_, D)(vanleer_u, du_a, jump_u);
        ubr = ub - half * CSPH_CAT(limit_, D)(vanleer_u, du_b, jump_u);
        par = p_a + half * CSPH_CAT(limit_, D)(vanleer, dp_a, jump_p);
        pbr = p[b] - half * CSPH_CAT(limit_, D)(vanleer, dp_b, jump_p);
      }

      /* canonical orientation: L is the particle with the lower global id, n_c from L to R */
      const int swap = id[b] < id_a;
      const double sgn = swap ? -1.0 : 1.0;
      const double ZL = swap ? Z_b : Z_a, ZR = swap ? Z_a : Z_b;
      const double pL = swap ? pbr : par, pR = swap ? par : pbr;
      const double uL = swap ? -ubr : uar, uR = swap ? -uar : ubr;
      const double jump = ubr - uar; /* u_R - u_L in either orientation */
      const double inv_Zs = 1.0 / (ZL + ZR);

      double Ustar[D], Tstar[D];
      if (T & CSPH_T_STRENGTH) {
        /* elastic tractions t = (-P I + S) n~ of both sides, n~ = n or the C2 normal (METHOD 3.2, 5.2) */
        double nt[D], ta[D], tb[D], ca[D];
        for (int i = 0; i < D; ++i) {
          nt[i] = nv[i];
          if (T & CSPH_T_TKC) {
            nt[i] = 0.0;
            for (int k = 0; k < D; ++k) nt[i] += 0.5 * (Ca[i * D + k] + kgc[(i * D + k) * st + b]) * nv[k];
          }
        }
        double tan_ = 0.0, tbn = 0.0, vat[D], vbt[D];
        const double pta = (T & CSPH_T_MUSCL) ? p_a : par, ptb = (T & CSPH_T_MUSCL) ? p[b] : pbr;
        for (int i = 0; i < D; ++i) {
          ta[i] = -pta * nt[i];
          tb[i] = -ptb * nt[i];
          for (int k = 0; k < D; ++k) {
            ta[i] += Sa[i * D + k] * nt[k];
            tb[i] += S[csph_sym_index(i, k) * st + b] * nt[k];
          }
          tan_ += ta[i] * nv[i];
          tbn += tb[i] * nv[i];
          vat[i] = va[i] - ua * nv[i];
          vbt[i] = v[i * st + b] - ub * nv[i];
        }
        if (T & CSPH_T_MUSCL) {
          /* reconstruct the whole elastic traction and the tangential velocity (METHOD 4.1, 4.3):
           * increments dt = [(d.grad) sigma] n~ with sigma = -p I + S, limited per component of
           * the normal/tangential split (per Cartesian component of the tangential part) */
          double dta[D], dtb[D], dtan = 0.0, dtbn = 0.0;
          for (int i = 0; i < D; ++i) {
            dta[i] = -dp_a * nt[i];
            dtb[i] = -dp_b * nt[i];
            for (int j = 0; j < D; ++j) {
              const int c = csph_sym_index(i, j);
              double sa_ = 0.0, sb_ = 0.0;
              for (int k = 0; k < D; ++k) {
                sa_ += gSa[c * D + k] * d[k];
                sb_ += gS[(c * D + k) * st + b] * d[k];
              }
              dta[i] += sa_ * nt[j];
              dtb[i] += sb_ * nt[j];
            }
            dtan += dta[i] * nv[i];
            dtbn += dtb[i] * nv[i];
          }
          const double jn = tbn - tan_;
          const double ran = tan_ + half * CSPH_CAT(limit_, D)(vanleer, dtan, jn);
          const double rbn = tbn - half * CSPH_CAT(limit_, D)(vanleer, dtbn, jn);
          for (int i = 0; i < D; ++i) {
            const double tat0 = ta[i] - tan_ * nv[i], tbt0 = tb[i] - tbn * nv[i], jt = tbt0 - tat0;
            const double tat1 = tat0 + half * CSPH_CAT(limit_, D)(vanleer, dta[i] - dtan * nv[i], jt);
            const double tbt1 = tbt0 - half * CSPH_CAT(limit_, D)(vanleer, dtb[i] - dtbn * nv[i], jt);
            ta[i] = ran * nv[i] + tat1;
            tb[i] = rbn * nv[i] + tbt1;
            const double jv = vbt[i] - vat[i];
            const double vat1 = vat[i] + half * CSPH_CAT(limit_, D)(vanleer, dva[i] - du_a * nv[i], jv);
            vbt[i] -= half * CSPH_CAT(limit_, D)(vanleer, dvb[i] - du_b * nv[i], jv);
            vat[i] = vat1;
          }
          tan_ = ran;
          tbn = rbn;
        }
        /* acoustic solver in the canonical frame (METHOD 3.3): normal part */
        const double tLn = swap ? tbn : tan_, tRn = swap ? tan_ : tbn;
        const double us = sgn * (ZL * uL + ZR * uR + (tRn - tLn)) * inv_Zs;  /* U*.n in a's frame */
        const double tsn = (ZR * tLn + ZL * tRn + ZL * ZR * jump) * inv_Zs; /* T*.n in a's frame */
        /* open interface: a tensile contact between two materials exchanges nothing, as across a
         * free surface; tsn is the same number on both visits, so the pair stays conservative */
        if ((T & CSPH_T_CONTACT) && mat[b] != mat_a && tsn > 0.0) wp = 0.0;
        /* tangential part: shear impedances, or the impedance-weighted fluid rule when both are fluids */
        const double Zt_b = rho_b * ct[b], ZtL = swap ? Zt_b : Zt_a, ZtR = swap ? Zt_a : Zt_b;
        const int solid = ZtL + ZtR > 0.0;
        const double wL = solid ? ZtL : ZL, wR = solid ? ZtR : ZR, jf = solid ? 1.0 : 0.0;
        const double inv_w = 1.0 / (wL + wR);
        /* artificial stress traction f_ab^4 (R_a + R_b)/2 n~, f_ab = W(r_ab)/W(dp) (Gray, Monaghan &
         * Swift 2001, sec. 4): a repulsion between close particles in tension, odd in n like T* */
        double tas[D] = {0};
        if (T & CSPH_T_ARTSTRESS) {
          const double f = csph_kernel_w(wendland, D, q) * fv->inv_w_dp, f4 = (f * f) * (f * f);
          for (int i = 0; i < D; ++i)
            for (int k = 0; k < D; ++k) tas[i] += 0.5 * f4 * (Ra[i * D + k] + Rart[csph_sym_index(i, k) * st + b]) * nt[k];
        }
        double power = 0.0, dot_c = 0.0;
        for (int i = 0; i < D; ++i) {
          const double tat = sgn * (ta[i] - tan_ * nv[i]), tbt = sgn * (tb[i] - tbn * nv[i]); /* canonical frame */
          const double vLt = swap ? vbt[i] : vat[i], vRt = swap ? vat[i] : vbt[i];
          const double tLt = swap ? tbt : tat, tRt = swap ? tat : tbt;
          const double ust = (wL * vLt + wR * vRt + jf * (tRt - tLt)) * inv_w;
          const double tst = (wR * tLt + wL * tRt + jf * wL * wR * (vRt - vLt)) * inv_w;
          Ustar[i] = us * nv[i] + ust;
          Tstar[i] = tsn * nv[i] + sgn * tst;
          if (T & CSPH_T_ARTSTRESS) Tstar[i] += tas[i]; /* T*.U* below: the work of R too (energy) */
          power += Tstar[i] * Ustar[i];
        }
        /* continuity and contact velocity gradient with C_a n (METHOD 3.6, 5.3) */
        for (int i = 0; i < D; ++i) {
          ca[i] = nv[i];
          if (T & CSPH_T_TKC) {
            ca[i] = 0.0;
            for (int k = 0; k < D; ++k) ca[i] += Ca[i * D + k] * nv[k];
          }
        }
        for (int i = 0; i < D; ++i) {
          const double du = wp * (Ustar[i] - va[i]);
          dot_c += du * ca[i];
          for (int k = 0; k < D; ++k) Ga[i * D + k][l] += du * ca[k];
        }
        acc_eps[l] += dot_c;
        acc_E[l] += wp * inv_rho_a * power;
      } else if (T & CSPH_T_TKC) {
        /* C2 traction normal n~ = (C_a + C_b)/2 n (METHOD 5.2); fluid tractions -p n~ */
        double nt[D], mu = 0.0;
        for (int i = 0; i < D; ++i) {
          nt[i] = 0.0;
          for (int k = 0; k < D; ++k) nt[i] += 0.5 * (Ca[i * D + k] + kgc[(i * D + k) * st + b]) * nv[k];
          mu += nt[i] * nv[i];
        }
        /* acoustic solver, normal part and fluid-fluid tangential rule (METHOD 3.3) */
        const double pbar = (ZR * pL + ZL * pR) * inv_Zs;
        const double pn = mu * pbar - ZL * ZR * jump * inv_Zs;
        const double us = sgn * (ZL * uL + ZR * uR + mu * (pL - pR)) * inv_Zs;
        double vL[D], vR[D];
        for (int k = 0; k < D; ++k) {
          vL[k] = swap ? v[k * st + b] - ub * nv[k] : va[k] - ua * nv[k];
          vR[k] = swap ? va[k] - ua * nv[k] : v[k * st + b] - ub * nv[k];
        }
        double dot_c = 0.0, power = 0.0;
        for (int k = 0; k < D; ++k) {
          Ustar[k] = us * nv[k] + (ZL * vL[k] + ZR * vR[k]) * inv_Zs;
          Tstar[k] = -(pn * nv[k] + pbar * (nt[k] - mu * nv[k]));
          power += Tstar[k] * Ustar[k];
        }
        /* continuity with the particle correction C_a n (METHOD 5.3, abstract (14)) */
        for (int i = 0; i < D; ++i) {
          double ca = 0.0;
          for (int k = 0; k < D; ++k) ca += Ca[i * D + k] * nv[k];
          dot_c += (Ustar[i] - va[i]) * ca;
        }
        acc_eps[l] += wa * dot_c;
        acc_E[l] += wa * inv_rho_a * power;
      } else {
        /* acoustic solver, normal part only: T* = -P* n (METHOD 3.3, fluids) */
        const double pstar = (ZR * pL + ZL * pR - ZL * ZR * jump) * inv_Zs;
        const double us = sgn * (ZL * uL + ZR * uR + (pL - pR)) * inv_Zs;
        for (int k = 0; k < D; ++k) Tstar[k] = -pstar * nv[k];
        acc_eps[l] += wa * (us - ua);                /* abstract (6) */
        acc_E[l] += wa * inv_rho_a * (-pstar * us); /* abstract (8) */
        (void)Ustar;
      }
      for (int k = 0; k < D; ++k) acc_v[k][l] += wp * inv_rho_a * Tstar[k]; /* abstract (7) */
      if (T & CSPH_T_CONDUCT) {
        /* artificial heat conduction between particles of one material (Price 2008, J. Comput.
         * Phys. 227, with the signal speed from the pressure jump): alpha (m_b / rho-bar) v_sig
         * (e_b - e_a) F_ab, odd in a, b with the masses, so total energy stays exact; it removes
         * the start-up entropy error at contacts (docs/theory/sod-oscillation.md) */
        const double rho_bar = 0.5 * (rho_a + rho_b), dp = p[b] - p_a;
        const double vsig_e = sqrt(fabs(dp) / rho_bar), same = mat[b] == mat_a ? 1.0 : 0.0;
        acc_E[l] += same * fv->conduction * m[b] / rho_bar * vsig_e * (e[b] - e_a) * F;
      }

      /* signal speed for the time step (METHOD 10.3), only pairs inside the support */
      const double approach = ua - ub > 0.0 ? ua - ub : 0.0;
      const double vs = q < CSPH_KAPPA ? 0.5 * (cs_a + cw[b]) + approach : 0.0;
      vmax[l] = vs > vmax[l] ? vs : vmax[l];
    }
    if (T & CSPH_T_STRENGTH)
      for (int k = 0; k < D * D; ++k) fv->vgrad[k * st + a] = csph_lane_sum(Ga[k]);
    fv->deps[a] = csph_lane_sum(acc_eps);
    fv->dE[a] = csph_lane_sum(acc_E);
    fv->vsig[a] = csph_lane_max(vmax);
    for (int k = 0; k < D; ++k) fv->dv[k * st + a] = csph_lane_sum(acc_v[k]);
  }
}

/* One compiled loop per valid term mask, run by CSPH_BLOCK_LOOP (flux_common.h):
 * VANLEER only with MUSCL, CONTACT and ARTSTRESS only with STRENGTH, SHOCKLIM only with VANLEER
 * and CONDUCT only without STRENGTH; csph_flux_select gives NULL for the other masks. The first
 * 32 are the fluid masks, the last 48 those with strength. */
#define CSPH_VARIANTS(X) \
  X(0) X(1) X(3) X(4) X(5) X(7) X(8) X(9) X(11) X(12) X(13) X(15) \
  X(131) X(135) X(139) X(143) X(256) X(257) X(259) X(260) X(261) X(263) X(264) X(265) \
  X(267) X(268) X(269) X(271) X(387) X(391) X(395) X(399) \
  X(16) X(17) X(19) X(20) X(21) X(23) X(24) X(25) X(27) X(28) X(29) X(31) \
  X(48) X(49) X(51) X(52) X(53) X(55) X(56) X(57) X(59) X(60) X(61) X(63) \
  X(80) X(81) X(83) X(84) X(85) X(87) X(88) X(89) X(91) X(92) X(93) X(95) \
  X(112) X(113) X(115) X(116) X(117) X(119) X(120) X(121) X(123) X(124) X(125) X(127)
#define CSPH_VARIANT(t)                                                                                  \
  CSPH_CLONES static void CSPH_CAT(flux_range_##t##_, D)(const csph_flux_view *fv, int64_t lo, int64_t hi, \
                                                         int unused) {                                    \
    (void)unused;                                                                                        \
    for (int64_t a = lo; a < hi; ++a) CSPH_CAT(flux_particle_, D)(fv, a, t);                             \
  }                                                                                                      \
  static void CSPH_CAT(flux_variant_##t##_, D)(csph_sim * sim) CSPH_BLOCK_LOOP(CSPH_CAT(flux_range_##t##_, D), 0)
CSPH_VARIANTS(CSPH_VARIANT)
#undef CSPH_VARIANT

#define CSPH_V(t) [t] = CSPH_CAT(flux_variant_##t##_, D),
const csph_flux_fn CSPH_CAT(csph_flux_table_, D)[CSPH_T_ALL + 1] = {CSPH_VARIANTS(CSPH_V)};
#undef CSPH_V
#undef CSPH_VARIANTS

/* The same body with the mask as a run-time value: the reference every variant must match. */
CSPH_CLONES static void CSPH_CAT(flux_range_generic_, D)(const csph_flux_view *fv, int64_t lo, int64_t hi, int terms) {
  for (int64_t a = lo; a < hi; ++a) CSPH_CAT(flux_particle_, D)(fv, a, terms);
}
void CSPH_CAT(csph_flux_generic_, D)(csph_sim *sim, int terms) CSPH_BLOCK_LOOP(CSPH_CAT(flux_range_generic_, D), terms)

#undef D
