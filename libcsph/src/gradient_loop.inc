/*
 * gradient_loop.inc - the gradient pre-pass (METHOD Appendix A step 3), instantiated per
 * geometry like flux_loop.inc: the renormalisation matrix L_a and its blended inverse C_a
 * (METHOD 5.1, 5.4) when TKC is on, and the particle gradients of velocity and pressure
 * (METHOD 4.2), corrected by C_a, when MUSCL is on; the velocity gradient alone with the physical
 * viscosity (METHOD 6.1), with the wall of the prescribed particles (wall_normal; also the face of a
 * frictionless prescribed body, FREESLIP), and the Shepard
 * sum of the viscosity control (METHOD 6.3); with MUSCL and the two-shock solver the range of
 * pressure over a and its neighbours (p_min, p_max: csph_bound_range, pair/reconstruct.h).
 */
#include "pair/correction.h"
#include "pair/viscosity.h"

#define D CSPH_DIM

/* The particle spacing V^(1/d) of a volume. */
static inline double CSPH_CAT(spacing_, D)(double vol) { return D == 1 ? vol : D == 2 ? sqrt(vol) : cbrt(vol); }

/* The wall of the viscous gradient seen by a free particle a (docs/theory/viscosity.md, "Walls"):
 * the normal m = the unit vector of sum_w V_w F_aw (x_a - x_w) / r_aw over its prescribed
 * neighbours w (from the wall into the fluid; exact at a flat wall by symmetry), the distance to
 * the wall's surface d_a = min_w (x_a - x_w) . m - s_w / 2 (the surface half a spacing s_w in front
 * of the outer row of prescribed particles, the lattice convention of Scene.add_block), at least
 * half a's own spacing; wn = m / d_a, 0 without prescribed neighbours (csph_wall_beta). */
static inline void CSPH_CAT(wall_normal_, D)(const csph_flux_view *fv, int64_t a, int wendland, const double *xa,
                                             double *wn) {
  const int64_t st = fv->st, j_end = fv->start[a + 1];
  double m[D] = {0}, m2 = 0.0;
  for (int k = 0; k < D; ++k) wn[k] = 0.0;
  for (int64_t j = fv->start[a]; j < j_end; ++j) {
    const int32_t b = fv->list[j];
    if (!fv->prescribed[fv->mat[b] & fv->body_bits]) continue; /* (an image in a rigid wall: its owner's) */
    double d[D], r2 = 0.0;
    for (int k = 0; k < D; ++k) {
      d[k] = xa[k] - fv->x[k * st + b];
      r2 += d[k] * d[k];
    }
    const double hab = 0.5 * (fv->h[a] + fv->h[b]), q = sqrt(r2) / hab;
    if (r2 <= 0.0 || q >= CSPH_KAPPA) continue;
    double inv_hd1 = 1.0 / (hab * hab);
    for (int k = 1; k < D; ++k) inv_hd1 /= hab;
    const double VF = -fv->vol[b] * inv_hd1 * csph_kernel_dw(wendland, D, q) / sqrt(r2);
    for (int k = 0; k < D; ++k) m[k] += VF * d[k];
  }
  for (int k = 0; k < D; ++k) m2 += m[k] * m[k];
  if (!(m2 > 0.0)) return;
  const double inv_m = 1.0 / sqrt(m2);
  double dist = INFINITY;
  for (int64_t j = fv->start[a]; j < j_end; ++j) {
    const int32_t b = fv->list[j];
    if (!fv->prescribed[fv->mat[b] & fv->body_bits]) continue;
    double s = -0.5 * CSPH_CAT(spacing_, D)(fv->vol[b]);
    for (int k = 0; k < D; ++k) s += (xa[k] - fv->x[k * st + b]) * m[k] * inv_m;
    dist = s < dist ? s : dist;
  }
  const double floor = 0.5 * CSPH_CAT(spacing_, D)(fv->vol[a]);
  dist = dist > floor ? dist : floor;
  for (int k = 0; k < D; ++k) wn[k] = m[k] * inv_m / dist;
}

/* Gradient sums of one real particle a, T a compile-time constant in every variant. */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(gradient_particle_, D)(const csph_flux_view *fv, const int64_t a,
                                                                    const int T) {
  const int64_t st = fv->st;
  const double *x = fv->x, *v = fv->v, *vol = fv->vol, *p = fv->p, *h = fv->h;
  double *kgc = fv->kgc_out, *gv = fv->gv_out, *gp = fv->gp_out, *gS = fv->gS_out;
  const double *S = fv->S;
  const int64_t *start = fv->start;
  const int32_t *list = fv->list;
  const int wendland = (T & CSPH_T_WENDLAND) != 0;
  const double sigma = csph_kernel_sigma(wendland, D);
  {
    double xa[D], va[D], lL[D * D][CSPH_LANES] = {{0}}, lv[D * D][CSPH_LANES] = {{0}}, lp[D][CSPH_LANES] = {{0}};
    double lS[6 * D][CSPH_LANES] = {{0}}, Sa[6] = {0}, lW[CSPH_LANES] = {0};
    double lpmin[CSPH_LANES], lpmax[CSPH_LANES];
    if ((T & CSPH_T_STRENGTH) && (T & CSPH_T_MUSCL))
      for (int c = 0; c < 6; ++c) Sa[c] = S[c * st + a];
    for (int k = 0; k < D; ++k) {
      xa[k] = x[k * st + a];
      va[k] = v[k * st + a];
    }
    const double h_a = h[a], p_a = p[a];
    for (int ln = 0; ln < CSPH_LANES; ++ln) lpmin[ln] = lpmax[ln] = p_a;
    /* the wall of the viscous gradient (wall_normal): a free particle's pairs with prescribed ones
     * take beta (v_w - v_a) (csph_wall_beta) */
    const int wall_pairs = (T & CSPH_T_VISC) && fv->walls && !fv->prescribed[fv->mat[a]];
    /* with FREESLIP the same normal is the face of a frictionless prescribed body (flux_loop.inc,
     * slip_velocities) */
    const int face = (T & CSPH_T_FREESLIP) && !fv->prescribed[fv->mat[a]];
    double wn[D] = {0};
    if (wall_pairs || face) CSPH_CAT(wall_normal_, D)(fv, a, wendland, xa, wn);
    if (((T & CSPH_T_VISC) && fv->walls) || (T & CSPH_T_FREESLIP)) /* wall_n exists only then (CSPH_NEED_VISC_WALLS) */
      for (int k = 0; k < D; ++k) fv->wall_n_out[k * st + a] = wn[k];
    int64_t count = 0;
    const int64_t j_end = start[a + 1];
    for (int64_t j0 = start[a]; j0 < j_end; j0 += CSPH_LANES)
    for (int ln = 0; ln < CSPH_LANES; ++ln) {
      const int32_t b = csph_lane_neighbor(list, j0 + ln, j_end, a);
      double d[D], r2 = 0.0;
      for (int k = 0; k < D; ++k) {
        d[k] = x[k * st + b] - xa[k];
        r2 += d[k] * d[k];
      }
      const double hab = 0.5 * (h_a + h[b]), inv_h = 1.0 / hab;
      const double r = sqrt(r2), q = r * inv_h;
      double inv_hd1 = inv_h * inv_h;
      for (int k = 1; k < D; ++k) inv_hd1 *= inv_h;
      const double q_weight = (T & CSPH_T_CORE) && q < fv->q_core ? fv->q_core : q; /* kernel_core, as in the pair loop */
      const double F = -sigma * inv_hd1 * csph_kernel_dw(wendland, D, q_weight);
      const double inv_r = r2 > 0.0 ? 1.0 / r : 0.0;
      const double VF = vol[b] * F * inv_r; /* V_b F_ab / r_ab: multiplies d = r n */
      count += q < CSPH_KAPPA && b != a;
      if (T & CSPH_T_VISCCTL) lW[ln] += b != a ? vol[b] * sigma * inv_hd1 * hab * csph_kernel_w(wendland, D, q) : 0.0;
      if (T & CSPH_T_TKC)
        for (int i = 0; i < D; ++i)
          for (int k = 0; k < D; ++k) lL[i * D + k][ln] += VF * d[i] * d[k]; /* METHOD 5.1 */
      double beta = 1.0;
      if (wall_pairs && fv->prescribed[fv->mat[b]]) {
        double xfw[D];
        for (int k = 0; k < D; ++k) xfw[k] = -d[k];
        beta = csph_wall_beta(D, wn, xfw);
      }
      if (T & (CSPH_T_MUSCL | CSPH_T_VISC))
        for (int i = 0; i < D; ++i) {
          const double dvi = beta * (v[i * st + b] - va[i]);
          for (int k = 0; k < D; ++k) lv[i * D + k][ln] += VF * dvi * d[k];
        }
      if (T & CSPH_T_MUSCL) {
        const double dp = p[b] - p_a;
        for (int i = 0; i < D; ++i) lp[i][ln] += VF * dp * d[i];
        if (T & CSPH_T_TWOSHOCK) { /* the range over the support (padding lanes are a itself) */
          const double pb = q < CSPH_KAPPA ? p[b] : p_a;
          lpmin[ln] = pb < lpmin[ln] ? pb : lpmin[ln];
          lpmax[ln] = pb > lpmax[ln] ? pb : lpmax[ln];
        }
        if (T & CSPH_T_STRENGTH)
          for (int c = 0; c < 6; ++c) {
            const double dS = S[c * st + b] - Sa[c];
            for (int k = 0; k < D; ++k) lS[c * D + k][ln] += VF * dS * d[k];
          }
      }
    }
    double L[D * D], rv[D * D], rp[D];
    for (int k = 0; k < D * D; ++k) {
      L[k] = csph_lane_sum(lL[k]);
      rv[k] = csph_lane_sum(lv[k]);
    }
    for (int k = 0; k < D; ++k) rp[k] = csph_lane_sum(lp[k]);

    if (T & CSPH_T_VISCCTL) { /* the Shepard sum with a's own term, the control's free-surface test */
      double inv_hd = 1.0;
      for (int k = 0; k < D; ++k) inv_hd /= h_a;
      fv->support_out[a] = csph_lane_sum(lW) + vol[a] * sigma * inv_hd * csph_kernel_w(wendland, D, 0.0);
    }
    double C[D * D];
    if (T & CSPH_T_TKC) {
      csph_correction_blend(D, L, count, C);
      for (int k = 0; k < D * D; ++k) kgc[k * st + a] = C[k];
    } else {
      for (int i = 0; i < D; ++i)
        for (int k = 0; k < D; ++k) C[i * D + k] = i == k ? 1.0 : 0.0;
    }
    if ((T & CSPH_T_STRENGTH) && (T & CSPH_T_MUSCL))
      for (int c = 0; c < 6; ++c) {
        double raw[D];
        for (int k = 0; k < D; ++k) raw[k] = csph_lane_sum(lS[c * D + k]);
        for (int l = 0; l < D; ++l) {
          double g = 0.0;
          for (int k = 0; k < D; ++k) g += raw[k] * C[k * D + l];
          gS[(c * D + l) * st + a] = g;
        }
      }
    if ((T & CSPH_T_MUSCL) && (T & CSPH_T_TWOSHOCK)) {
      fv->p_min_out[a] = csph_lane_min(lpmin);
      fv->p_max_out[a] = csph_lane_max(lpmax);
    }
    /* (grad q)_a = C_a sum_b V_b (q_b - q_a) F_ab n_ab (METHOD 4.2) */
    if (T & CSPH_T_MUSCL)
      for (int i = 0; i < D; ++i) {
        double g = 0.0;
        for (int k = 0; k < D; ++k) g += C[i * D + k] * rp[k];
        gp[i * st + a] = g;
      }
    if (T & (CSPH_T_MUSCL | CSPH_T_VISC)) {
      for (int i = 0; i < D; ++i) {
        for (int l = 0; l < D; ++l) {
          double s = 0.0;
          for (int k = 0; k < D; ++k) s += rv[i * D + k] * C[k * D + l];
          gv[(i * D + l) * st + a] = s;
        }
      }
    }
  }
}

/* One compiled pre-pass per mask of CSPH_GRADIENT_VARIANTS (csph_variants.h: the masks that
 * csph_terms_gradient gives for the compiled pair-loop masks), run by CSPH_BLOCK_LOOP. */
#define CSPH_GRADIENT_VARIANT(t)                                                                             \
  static void CSPH_CAT(gradient_range_##t##_, D)(const csph_flux_view *fv, int64_t lo, int64_t hi,  \
                                                             int unused) {                                   \
    (void)unused;                                                                                           \
    for (int64_t a = lo; a < hi; ++a) CSPH_CAT(gradient_particle_, D)(fv, a, t);                            \
  }                                                                                                         \
  static void CSPH_CAT(gradient_variant_##t##_, D)(csph_sim * sim, int unused) {                            \
    (void)unused;                                                                                           \
    CSPH_BLOCK_LOOP(CSPH_CAT(gradient_range_##t##_, D), 0)                                                  \
  }
CSPH_GRADIENT_VARIANTS(CSPH_GRADIENT_VARIANT)
#undef CSPH_GRADIENT_VARIANT

#define CSPH_V(t) {t, CSPH_CAT(gradient_variant_##t##_, D)},
const csph_loop_entry CSPH_ISA_SYM(CSPH_CAT(csph_gradient_table_, D))[] = {CSPH_GRADIENT_VARIANTS(CSPH_V){-1, NULL}};
#undef CSPH_V

/* The pre-pass with its mask as a run-time value (for masks without a compiled variant). */
static void CSPH_CAT(gradient_range_generic_, D)(const csph_flux_view *fv, int64_t lo, int64_t hi,
                                                             int terms) {
  for (int64_t a = lo; a < hi; ++a) CSPH_CAT(gradient_particle_, D)(fv, a, terms);
}
void CSPH_ISA_SYM(CSPH_CAT(csph_gradient_generic_, D))(csph_sim *sim, int terms)
    CSPH_BLOCK_LOOP(CSPH_CAT(gradient_range_generic_, D), terms)

#undef D
