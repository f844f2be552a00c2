/*
 * flux_loop.inc - the CSPH pair loop (METHOD 3.9), written once and instantiated per geometry
 * (flux_1d.c, flux_2d.c, flux_3d.c define CSPH_DIM before including it) and per compile-time
 * term mask T (terms.def): every `if (T & CSPH_T_...)` below is resolved by the compiler, so a
 * scene pays only for the terms it uses.
 *
 * Gather form: each real particle a sums over its neighbour list and writes only itself. Each
 * pair's Riemann problem is solved in its canonical orientation (lower global id is the left
 * state, METHOD 3.7), so the two visits of a pair produce exactly opposite tractions and the
 * same contact velocity: momentum and total energy are conserved to round-off. The plain fluid
 * solve (no reconstruction, acoustic impedances) gets the same from sums and differences of the two
 * sides instead, without the ids (normal_contact).
 *
 * The physics is in value-only pieces (the headers in pair/): the contact solver, the reconstruction, the
 * kernel correction and one function per optional term. This file gathers the values they need
 * from the particle arrays and adds up what they return; per pair:
 *   pair_geometry   d_ab, r_ab, n_ab, F_ab and the weight w = 2 V_b F_ab (METHOD 2.2, 3.5), in r-z
 *                   w = 2 omega_ab F_ab with the harmonic-mean omega_ab = A_b r_c / r_a (METHOD 7.2)
 *   normal_states   the normal velocities and pressures fed to the solver, MUSCL-limited (4.3);
 *                   with the two-shock solver face_in_range holds the face pressure of the first
 *                   light or cold particle beside a jump at the pair's first-order p*
 *   contact         normal_contact (plain fluid), c2_pressure_contact (fluid with TKC) or
 *                   elastic_contact (strength): U*, T* by the acoustic solver (3.3, 5.2-5.3),
 *                   for fluids optionally with the two-shock impedances (pair/contact.h); a
 *                   fluid's through fluid_contact, which bounds the MUSCL face pressure of an
 *                   expanding side to its EOS range (4.3, csph_bound_face)
 *   optional terms  open interfaces, artificial stress, physical viscosity, heat conduction
 *   accumulate      continuity, momentum, energy, contact velocity gradient (3.5, 3.6, 5.3); in r-z
 *                   the hoop sources of continuity and radial momentum (7.2, hoop_sources); with
 *                   a background pressure p_ref the momentum equation's traction is T* + p_ref n~
 *                   (n~ the traction normal: n, or the C2 normal with TKC) and its hoop force
 *                   -(sigma_tt + p_ref) k_a / rho: a constant added to the stress, exact in the
 *                   continuum, that removes a uniform p = p_ref's force on any arrangement of the
 *                   particles (its lattice stiffness, docs/theory/axisymmetric.md "Round-off
 *                   growth"); the pair term stays odd in a, b (n~_ba = -n~_ab), so momentum and
 *                   energy are kept; continuity, U* and the power T*.U* keep p
 *   signal speed    for the time step (10.3)
 */
#ifndef CSPH_RZ
#define CSPH_RZ 0 /* 1: the axisymmetric (r-z) geometry (flux_rz.c) */
#endif
#if CSPH_RZ
#define G rz /* the geometry's name in the exported tables; r-z reuses the 2D gradient pre-pass */
#define CSPH_LOOP_VARIANTS CSPH_FLUX_VARIANTS_RZ
#else
#define G CSPH_DIM
#define CSPH_LOOP_VARIANTS CSPH_FLUX_VARIANTS
#include "gradient_loop.inc"
#endif
#include "pair/artificial_stress.h"
#include "pair/conduction.h"
#include "pair/contact.h"
#include "pair/correction.h"
#include "pair/reconstruct.h"
#include "pair/traction_jump.h"
#include "pair/viscosity.h"

#define D CSPH_DIM
#define PART CSPH_CAT(flux_part_, D)
#define PAIR CSPH_CAT(flux_pair_, D)

/* Particle a as the pair body reads it: loaded once, used for each of its neighbours. */
typedef struct {
  double x[D], v[D], C[D * D], gv[D * D], gp[D], S[D * D], gS[6 * D], R[D * D];
  double rho, inv_rho, p, e, c, Z, Zt, h;
  double eps_p; /* strength: the equivalent plastic strain (elastic_contact) */
  double alpha, beta; /* Hugoniot coefficients of a's material (two-shock solver) */
  double p_min, p_max; /* the range of p over a and its neighbours (two-shock solver with MUSCL) */
  double inv_r; /* r-z: 1/r_a with the floor of csph_rz_area (METHOD 7.5), else 0 */
  int64_t id;
  int32_t mat;
} PART;

/* One pair (a, b) in a's frame: the normal n points from a to b. */
typedef struct {
  double d[D], n[D], q, F, w;   /* d = x_b - x_a, q = r/h_ab, F = F_ab, w = 2 V_b F_ab */
  double w_geo;                 /* r-z: w - 2 A_b F_ab, the part of w from r_c / r_a (hoop_sources) */
  double Z_b, ua, ub;           /* ua, ub: particle velocities along n */
  double uar, ubr, par, pbr;    /* the normal velocities and pressures fed to the solver */
  double half, dva[D], dvb[D], du_a, du_b, dp_a, dp_b; /* MUSCL: 1/2 or 0, increments over d */
  double va[D], vb[D];          /* FREESLIP: the velocities of a and b in the contact (slip_velocities) */
  int slip;                     /* FREESLIP: 1 if a, 2 if b is a frictionless prescribed particle facing a free one */
  int swap;                     /* b has the lower global id: it is the solver's left side (set
                                   just before the contact: a shorter live range vectorises better) */
} PAIR;

/* Strength: a particle of the pair has yielded (eps_p > 0), the same test from either side (| not ||:
 * no conditional load). */
static inline CSPH_ALWAYS_INLINE int CSPH_CAT(yielded_pair_, D)(const csph_flux_view *fv, const PART *A, int32_t b) {
  return (A->eps_p > 0.0) | (fv->eps_p[b] > 0.0);
}

/* With the term PLASTIC (a solid that can yield and a plastic_limiter of its own), the limiter of
 * a pair's components as a member of csph_limit_family: the plastic_limiter's where yielded (a
 * particle of the pair has yielded, and the components take it), else the limiter's, whose bits
 * the family gives (pair/reconstruct.h). */
static inline CSPH_ALWAYS_INLINE csph_limiter_family CSPH_CAT(pair_limiter_, D)(const csph_flux_view *fv, const int T,
                                                                              int yielded) {
  const csph_limiter_family own = csph_limiter_family_of((T & CSPH_T_VANLEER) ? CSPH_LIMIT_VANLEER : CSPH_LIMIT_MINMOD);
  return csph_limiter_pick(yielded, fv->plastic, own);
}

/* MUSCL of one component of the pair (pair/reconstruct.h): the limiter's, or with the term PLASTIC
 * the pair's member f of the family (pair_limiter). */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(reconstruct_, D)(const int T, int vanleer, const csph_limiter_family *f,
                                                              double half, double qa, double qb, double dqa,
                                                              double dqb, double *ql, double *qr) {
  if (T & CSPH_T_PLASTIC) csph_reconstruct_family(f, half, qa, qb, dqa, dqb, ql, qr);
  else csph_reconstruct(vanleer, half, qa, qb, dqa, dqb, ql, qr);
}

/* The wave speed of the solver: longitudinal C^l for strength scenes, else the bulk sound speed. */
static inline const double *CSPH_CAT(wave_speed_, D)(const csph_flux_view *fv, const int T) {
  return (T & CSPH_T_STRENGTH) ? fv->cl : fv->cs;
}

static inline CSPH_ALWAYS_INLINE void CSPH_CAT(load_particle_, D)(const csph_flux_view *fv, int64_t a, const int T,
                                                                PART *A) {
  const int64_t st = fv->st;
  for (int k = 0; k < D; ++k) {
    A->x[k] = fv->x[k * st + a];
    A->v[k] = fv->v[k * st + a];
  }
  for (int k = 0; k < D * D; ++k) A->C[k] = (T & CSPH_T_TKC) ? fv->kgc[k * st + a] : 0.0;
  for (int k = 0; k < D * D; ++k) A->gv[k] = (T & (CSPH_T_MUSCL | CSPH_T_VISC)) ? fv->gv[k * st + a] : 0.0;
  for (int k = 0; k < D; ++k) A->gp[k] = (T & CSPH_T_MUSCL) ? fv->gp[k * st + a] : 0.0;
  for (int i = 0; i < D; ++i)
    for (int k = 0; k < D; ++k) {
      const int c = csph_sym_index(i, k);
      A->S[i * D + k] = (T & CSPH_T_STRENGTH) ? fv->S[c * st + a] : 0.0;
      A->R[i * D + k] = (T & CSPH_T_ARTSTRESS) ? fv->Rart[c * st + a] : 0.0;
    }
  for (int k = 0; k < 6 * D; ++k) A->gS[k] = ((T & CSPH_T_STRENGTH) && (T & CSPH_T_MUSCL)) ? fv->gS[k * st + a] : 0.0;
  A->rho = fv->rho[a];
  A->inv_rho = 1.0 / A->rho;
  A->p = fv->p[a];
  A->e = (T & CSPH_T_CONDUCT) ? fv->e[a] : 0.0;
  A->c = CSPH_CAT(wave_speed_, D)(fv, T)[a];
  A->Z = fv->Z[a];
  A->Zt = (T & CSPH_T_STRENGTH) ? fv->Zt[a] : 0.0;
  A->eps_p = (T & CSPH_T_STRENGTH) ? fv->eps_p[a] : 0.0;
  A->h = fv->h[a];
  /* r-z: 1/r_a = 2 pi rho_a A_a / m_a, the radius the area was computed with (csph_rz_area), so
   * that m_a omega_ab / rho_a = 2 pi A_a A_b r_c is symmetric (METHOD 7.3) */
  A->inv_r = CSPH_RZ ? CSPH_TWO_PI * A->rho * fv->vol[a] / fv->m[a] : 0.0;
  A->id = fv->id[a];
  A->mat = fv->mat[a];
  A->alpha = (T & CSPH_T_TWOSHOCK) ? fv->shock_slopes[2 * A->mat] : 0.0;
  A->beta = (T & CSPH_T_TWOSHOCK) ? fv->shock_slopes[2 * A->mat + 1] : 0.0;
  A->p_min = (T & CSPH_T_TWOSHOCK) && (T & CSPH_T_MUSCL) ? fv->p_min[a] : 0.0;
  A->p_max = (T & CSPH_T_TWOSHOCK) && (T & CSPH_T_MUSCL) ? fv->p_max[a] : 0.0;
}

/* FREESLIP: a rigid frictionless body of prescribed particles (a prescribed material without
 * strength) takes no tangential part in its pairs with a free particle f: the prescribed particle w
 * enters the contact with its own velocity along the face normal m and f's along the face,
 * v_w + (I - m m)(v_f - v_w), m the unit normal of f's prescribed neighbours (wall_n, the gradient
 * pre-pass; wall_normal in gradient_loop.inc). The face a free particle slides along then resists
 * only its motion into it: with w's own velocity every oblique pair of f with the body at rest sees
 * f's sliding as an approach along n, and their sum is a drag against it (a friction of the particle
 * lattice: a rod's foot on an anvil of particles 12 % short of the rigid wall's,
 * cases/copper_rod_rz/README.md). Such a pair is reconstructed on f's side as a pair of one body
 * (normal_states), w's side at first order. The same numbers from either visit (m is f's), so the
 * pair stays conservative and the body's work on w is counted (prescribed.c). */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(slip_velocities_, D)(const csph_flux_view *fv, int64_t a, const PART *A,
                                                                  int32_t b, PAIR *P) {
  const int64_t st = fv->st;
  const int32_t mb = fv->mat[b] & fv->body_bits;
  const int pa = fv->prescribed[A->mat] != 0, pb = fv->prescribed[mb] != 0;
  const int slip_a = pa && !pb && A->Zt == 0.0, slip_b = pb && !pa && fv->Zt[b] == 0.0;
  P->slip = slip_a ? 1 : slip_b ? 2 : 0;
  for (int k = 0; k < D; ++k) {
    P->va[k] = A->v[k];
    P->vb[k] = fv->v[k * st + b];
  }
  if (!P->slip) return;
  const int64_t f = slip_b ? a : b; /* the free particle */
  double m[D], m2 = 0.0, dm = 0.0;
  for (int k = 0; k < D; ++k) {
    m[k] = fv->wall_n[k * st + f];
    m2 += m[k] * m[k];
  }
  const double *vf = slip_b ? P->va : P->vb;
  double *vw = slip_b ? P->vb : P->va;
  for (int k = 0; k < D; ++k) dm += (vw[k] - vf[k]) * m[k];
  const double s = m2 > 0.0 ? dm / m2 : 0.0; /* (v_w - v_f).m / |m|^2: wall_n is m over a distance */
  for (int k = 0; k < D; ++k) vw[k] = m2 > 0.0 ? vf[k] + s * m[k] : vw[k];
}

/* Separation, kernel gradient magnitude F_ab = -dW/dr(r_ab, h_ab) with h_ab = (h_a + h_b)/2
 * (METHOD 2.2; with kernel_core taken at max(q, q_core), the same in the gradient pre-pass), the pair weight 2 V_b F_ab (METHOD 3.5) and the normal velocities; V_b and the
 * impedances are per-particle fields (integrate.c, store_outputs). */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(pair_geometry_, D)(const csph_flux_view *fv, const PART *A, int32_t b,
                                                                const int T, PAIR *P) {
  const int64_t st = fv->st;
  const int wendland = (T & CSPH_T_WENDLAND) != 0;
  double r2 = 0.0;
  for (int k = 0; k < D; ++k) {
    P->d[k] = fv->x[k * st + b] - A->x[k];
    r2 += P->d[k] * P->d[k];
  }
  const double hab = 0.5 * (A->h + fv->h[b]), inv_h = 1.0 / hab;
  const double r = sqrt(r2);
  P->q = r * inv_h;
  double inv_hd1 = inv_h * inv_h;
  for (int k = 1; k < D; ++k) inv_hd1 *= inv_h;
  const double q_weight = (T & CSPH_T_CORE) && P->q < fv->q_core ? fv->q_core : P->q; /* kernel_core: F held near r -> 0 */
  P->F = -csph_kernel_sigma(wendland, D) * inv_hd1 * csph_kernel_dw(wendland, D, q_weight);
  const double inv_r = r2 > 0.0 ? 1.0 / r : 0.0;
  P->ua = P->ub = 0.0;
  for (int k = 0; k < D; ++k) {
    P->n[k] = P->d[k] * inv_r;
    P->ua += ((T & CSPH_T_FREESLIP) ? P->va[k] : A->v[k]) * P->n[k];
    P->ub += ((T & CSPH_T_FREESLIP) ? P->vb[k] : fv->v[k * st + b]) * P->n[k];
  }
  P->Z_b = fv->Z[b];
  P->w = 2.0 * fv->vol[b] * P->F;
  P->w_geo = 0.0;
  if (CSPH_RZ) {
    /* 2 omega_ab F = (A_b + A_b r_b / r_a) F (METHOD 7.2), r_b = m_b / (2 pi rho_b A_b) the ring
     * radius of b's area: a ghost's is its owner's (|r| at the axis, METHOD 7.5; the owner's radius,
     * not 2 R - r, at a symmetry plane r = R), so m_a omega_ab / rho_a = (m_a A_b / rho_a +
     * m_b A_a / rho_b) / 2 is symmetric for ghost pairs too and axial momentum is kept (METHOD 7.3) */
    const double w_rz = P->F * (fv->vol[b] + fv->m[b] / (CSPH_TWO_PI * fv->rho[b]) * A->inv_r);
    P->w_geo = w_rz - P->w;
    P->w = w_rz;
  }
}

/* The normal velocities and pressures fed to the solver: the particle values or, with MUSCL,
 * reconstructed to the contact point (METHOD 4.3), first order across material interfaces (an
 * image in a rigid wall is its owner's material here: the wall mirrors the body, so a profile
 * that runs linearly into the wall gives no jump at it, docs/boundaries.md). With
 * the vanleer-shock limiter the normal velocity of an approaching pair (u_a > u_b, the same test
 * from either side) is limited by minmod (docs/theory/sod-oscillation.md). With the limiter of
 * yielded pairs (term PLASTIC) and plastic_limiter_parts "all", a pair with a yielded particle takes
 * the plastic_limiter here too (docs/theory/bending.md, "The limiter of yielded pairs"). */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(normal_states_, D)(const csph_flux_view *fv, const PART *A, int32_t b,
                                                                const int T, PAIR *P) {
  const int64_t st = fv->st;
  const int vanleer = (T & CSPH_T_VANLEER) != 0;
  const double p_b = fv->p[b];
  P->uar = P->ua;
  P->ubr = P->ub;
  P->par = A->p;
  P->pbr = p_b;
  P->half = 0.0;
  P->du_a = P->du_b = P->dp_a = P->dp_b = 0.0;
  for (int i = 0; i < D; ++i) P->dva[i] = P->dvb[i] = 0.0;
  if (!(T & CSPH_T_MUSCL)) return;
  P->half = (fv->mat[b] & fv->body_bits) == A->mat || ((T & CSPH_T_FREESLIP) && P->slip) ? 0.5 : 0.0;
  for (int i = 0; i < D; ++i) {
    double ga = 0.0, gb = 0.0;
    for (int k = 0; k < D; ++k) {
      ga += A->gv[i * D + k] * P->d[k];
      gb += fv->gv[(i * D + k) * st + b] * P->d[k];
    }
    P->dva[i] = ga; /* velocity increments over d, for the tangential part */
    P->dvb[i] = gb;
    P->du_a += P->n[i] * ga;
    P->du_b += P->n[i] * gb;
    P->dp_a += A->gp[i] * P->d[i];
    P->dp_b += fv->gp[i * st + b] * P->d[i];
  }
  if (T & CSPH_T_FREESLIP) { /* the frictionless prescribed side stays first order (slip_velocities) */
    const double ka = P->slip == 1 ? 0.0 : 1.0, kb = P->slip == 2 ? 0.0 : 1.0;
    for (int i = 0; i < D; ++i) {
      P->dva[i] *= ka;
      P->dvb[i] *= kb;
    }
    P->du_a *= ka;
    P->dp_a *= ka;
    P->du_b *= kb;
    P->dp_b *= kb;
  }
  const int vanleer_u = (T & CSPH_T_SHOCKLIM) ? P->ua <= P->ub : vanleer;
  const int yn = (T & CSPH_T_PLASTIC) ? CSPH_CAT(yielded_pair_, D)(fv, A, b) & fv->plastic_normal : 0;
  const csph_limiter_family fn = CSPH_CAT(pair_limiter_, D)(fv, T, yn); /* the vanleer-shock limiter has no PLASTIC */
  CSPH_CAT(reconstruct_, D)(T, vanleer_u, &fn, P->half, P->ua, P->ub, P->du_a, P->du_b, &P->uar, &P->ubr);
  CSPH_CAT(reconstruct_, D)(T, vanleer, &fn, P->half, A->p, p_b, P->dp_a, P->dp_b, &P->par, &P->pbr);
}

/* The two-shock impedances of a fluid pair (pair/contact.h, csph_two_shock_impedances): *ZL and *ZR
 * come in as the acoustic Z^l of both sides in canonical order (METHOD 3.3) and leave as those of
 * the shocks the pair drives into them; uL, uR and coupling as the solver's contact velocity takes
 * them. Called only in two-shock variants: in the others the acoustic impedances stay (computing
 * them here through the pointers had cost the plain 1D gas loop 2.6 % more instructions). */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(two_shock_impedances_, D)(const csph_flux_view *fv, const PART *A,
                                                                       int32_t b, const PAIR *P, double uL,
                                                                       double uR, double coupling, double *ZL,
                                                                       double *ZR) {
  const int s = P->swap;
  const int32_t mb = fv->mat[b];
  const double rho_b = fv->rho[b], alpha_b = fv->shock_slopes[2 * mb], beta_b = fv->shock_slopes[2 * mb + 1];
  csph_two_shock_impedances(*ZL, *ZR, csph_left(s, A->rho, rho_b), csph_right(s, A->rho, rho_b),
                            csph_left(s, A->alpha, alpha_b), csph_left(s, A->beta, beta_b),
                            csph_right(s, A->alpha, alpha_b), csph_right(s, A->beta, beta_b), uL, uR, coupling, ZL,
                            ZR);
}

/* Two-shock with MUSCL: each side's face pressure where it leaves the neighbours' range
 * (csph_bound_range: the first light or cold particle beside a jump) is held between the bounded
 * value and the pair's first-order contact pressure p*_1 (the two-shock solve of the particle
 * values), the median of the three: a face pressure is then a state the pair's own Riemann problem
 * reaches. The cold gas ahead of a shock keeps a face pressure near the hot side's (p*_1 is
 * near it), the light gas beside a dense one expanding into it does not borrow the dense side's
 * pressure (p*_1 is 1e-3 of it on LeBlanc's tube; docs/theory/strong-shocks.md). Inside the range
 * (smooth flow) the MUSCL faces are untouched. Canonical states, so both visits agree. */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(face_in_range_, D)(const csph_flux_view *fv, const PART *A, int32_t b,
                                                                PAIR *P) {
  const int s = P->swap;
  const double p_b = fv->p[b];
  const double tL = csph_left(s, -A->p, -p_b), tR = csph_right(s, -A->p, -p_b);
  const double uL = csph_left(s, P->ua, -P->ub), uR = csph_right(s, -P->ua, P->ub);
  double ZL = csph_left(s, A->Z, P->Z_b), ZR = csph_right(s, A->Z, P->Z_b);
  CSPH_CAT(two_shock_impedances_, D)(fv, A, b, P, uL, uR, tR - tL, &ZL, &ZR);
  const double p1 = -csph_contact_traction(ZL, ZR, tL, tR, ZL * ZR * (P->ub - P->ua), 1.0 / (ZL + ZR));
  const double room_a = A->p - fv->p_lowest[A->mat], room_b = p_b - fv->p_lowest[fv->mat[b]];
  const double fa = csph_bound_range(A->p, A->p_min, A->p_max, room_a, P->par);
  const double fb = csph_bound_range(p_b, fv->p_min[b], fv->p_max[b], room_b, P->pbr);
  P->par = csph_median(fa, P->par, p1);
  P->pbr = csph_median(fb, P->pbr, p1);
}

/* The step from a pair's contact velocity u* to the mean of its face velocities with u*'s pressure
 * term, (u_L + u_R)/2 + (t_R - t_L)/(Z_L + Z_R) (METHOD 3.3): (Z_R - Z_L)(u_L - u_R) / (2 (Z_L + Z_R)),
 * the same number in a's frame (Z_b - Z_a)(u_a - u_b) / (2 (Z_a + Z_b)) from either visit. The
 * continuity blend takes a share of it (CBLEND, flux_particle). */
static inline CSPH_ALWAYS_INLINE double csph_step_to_mean(double ZL, double ZR, double uL, double uR, double inv_z) {
  return 0.5 * (ZR - ZL) * (uL - uR) * inv_z;
}

/* Plain fluid: tractions -p n, so only the normal part of the solver (METHOD 3.3) matters: the
 * contact velocity along n in a's frame (*us), the normal traction -P* (*tsn) and, for the
 * continuity blend, *to_mean (csph_step_to_mean, along n in a's frame). */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(normal_contact_, D)(const csph_flux_view *fv, const PART *A, int32_t b,
                                                                 const PAIR *P, const int T, double *us,
                                                                 double *tsn, double *to_mean) {
  if (!(T & (CSPH_T_MUSCL | CSPH_T_TWOSHOCK))) {
    /* The particle states (no reconstruction, acoustic impedances): the same solve without the
     * canonical orientation. Written in sums and differences of the two sides, each exactly even or
     * exactly odd under the exchange of a and b (which turns n into -n, u_a into -u_b and u_b into
     * -u_a), so that u* comes out exactly odd and P* exactly even, fused multiply-adds included
     * (every product of two such factors is again even or odd): Z_a u_a + Z_b u_b =
     * ((Z_a + Z_b)(u_a + u_b) + (Z_a - Z_b)(u_a - u_b))/2 and Z_b p_a + Z_a p_b =
     * ((Z_a + Z_b)(p_a + p_b) - (Z_a - Z_b)(p_a - p_b))/2 (METHOD 3.3). */
    const double zs = A->Z + P->Z_b, zd = A->Z - P->Z_b, inv_z = 1.0 / zs;
    const double dp = P->par - P->pbr;
    const double zu = 0.5 * (zs * (P->uar + P->ubr) + zd * (P->uar - P->ubr));
    const double zp = 0.5 * (zs * (P->par + P->pbr) - zd * dp);
    *us = (zu + dp) * inv_z;
    *tsn = (A->Z * P->Z_b * (P->ubr - P->uar) - zp) * inv_z;
    *to_mean = 0.0; /* the blend needs the two-shock solver */
    return;
  }
  const int s = P->swap;
  const double tL = csph_left(s, -P->par, -P->pbr), tR = csph_right(s, -P->par, -P->pbr);
  const double uL = csph_left(s, P->uar, -P->ubr), uR = csph_right(s, -P->uar, P->ubr);
  double ZL = csph_left(s, A->Z, P->Z_b), ZR = csph_right(s, A->Z, P->Z_b);
  if (T & CSPH_T_TWOSHOCK) CSPH_CAT(two_shock_impedances_, D)(fv, A, b, P, uL, uR, tR - tL, &ZL, &ZR);
  const double inv_z = 1.0 / (ZL + ZR);
  const double jump = P->ubr - P->uar; /* u_R - u_L in either orientation */
  *us = (s ? -1.0 : 1.0) * csph_contact_velocity(ZL, ZR, uL, uR, tR - tL, inv_z);
  *tsn = csph_contact_traction(ZL, ZR, tL, tR, ZL * ZR * jump, inv_z);
  *to_mean = (s ? -1.0 : 1.0) * csph_step_to_mean(ZL, ZR, uL, uR, inv_z);
}

/* Fluid with TKC, or with the physical viscosity (whose traction has a tangential part, so that
 * the power needs the whole U*): both tractions lie along the C2 normal n~ (METHOD 5.2-5.3), or
 * along n without TKC, s n~ with s = -p.
 * The solver is linear in the tractions, so T* = s* n~ + Z_L Z_R (u_R - u_L)/(Z_L + Z_R) n, with s*
 * the contact traction of the amplitudes: the dissipative term is not corrected (abstract (15)).
 * The tangential contact velocity is the fluid-fluid rule (METHOD 3.3), as is s*, the mean of the
 * amplitudes. U* and T* in a's frame, *un the normal contact velocity, *to_mean as in normal_contact. */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(c2_pressure_contact_, D)(const csph_flux_view *fv, const PART *A,
                                                                      int32_t b, const PAIR *P, const int T,
                                                                      double *Ustar, double *Tstar, double *nt,
                                                                      double *un, double *to_mean) {
  const int64_t st = fv->st;
  const int s = P->swap;
  double Cb[D * D], mu = (T & CSPH_T_TKC) ? 0.0 : 1.0;
  for (int k = 0; k < D * D; ++k) Cb[k] = (T & CSPH_T_TKC) ? fv->kgc[k * st + b] : 0.0;
  if (T & CSPH_T_TKC) {
    csph_c2_normal(D, A->C, Cb, P->n, nt);
    for (int i = 0; i < D; ++i) mu += nt[i] * P->n[i];
  } else {
    for (int i = 0; i < D; ++i) nt[i] = P->n[i];
  }
  const double sL = csph_left(s, -P->par, -P->pbr), sR = csph_right(s, -P->par, -P->pbr);
  const double uL = csph_left(s, P->uar, -P->ubr), uR = csph_right(s, -P->uar, P->ubr);
  double ZL = csph_left(s, A->Z, P->Z_b), ZR = csph_right(s, A->Z, P->Z_b);
  if (T & CSPH_T_TWOSHOCK) CSPH_CAT(two_shock_impedances_, D)(fv, A, b, P, uL, uR, mu * (sR - sL), &ZL, &ZR);
  const double inv_z = 1.0 / (ZL + ZR);
  const double jump = P->ubr - P->uar;
  const double us = (s ? -1.0 : 1.0) * csph_contact_velocity(ZL, ZR, uL, uR, mu * (sR - sL), inv_z);
  *un = us;
  *to_mean = (s ? -1.0 : 1.0) * csph_step_to_mean(ZL, ZR, uL, uR, inv_z);
  const double sstar = csph_contact_mean(ZR, ZL, sL, sR, inv_z);
  const double diss = ZL * ZR * jump * inv_z;
  for (int k = 0; k < D; ++k) {
    const double vta = A->v[k] - P->ua * P->n[k], vtb = fv->v[k * st + b] - P->ub * P->n[k];
    const double ut = csph_contact_mean(ZL, ZR, s ? vtb : vta, s ? vta : vtb, inv_z);
    Ustar[k] = us * P->n[k] + ut;
    Tstar[k] = sstar * nt[k] + diss * P->n[k];
  }
}

/* One solve of a fluid pair's contact: c2_pressure_contact with TKC (or viscosity), else
 * normal_contact. */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(fluid_solve_, D)(const csph_flux_view *fv, const PART *A, int32_t b,
                                                              const PAIR *P, const int T, double *Ustar,
                                                              double *Tstar, double *nt, double *us, double *tsn,
                                                              double *to_mean) {
  if (T & (CSPH_T_TKC | CSPH_T_VISC)) CSPH_CAT(c2_pressure_contact_, D)(fv, A, b, P, T, Ustar, Tstar, nt, us, to_mean);
  else {
    CSPH_CAT(normal_contact_, D)(fv, A, b, P, T, us, tsn, to_mean);
    for (int k = 0; k < D; ++k) Tstar[k] = *tsn * P->n[k];
  }
}

/* A fluid pair's contact (c2_pressure_contact with TKC, else normal_contact): U* and T* in a's
 * frame, *us the normal contact velocity, *tsn the normal traction (without TKC), *to_mean the step
 * of the continuity blend (normal_contact). With MUSCL the
 * face pressure of a side that is expanding (its velocity divergence, the trace of its MUSCL
 * gradient, > 0) and that the pair expands (u* - u_a > 0 along n for a, u* - u_b < 0 for b) is
 * bounded to its EOS range (csph_bound_face) and the contact solved again: the work P* (u* - u_a)
 * on such a side then vanishes with its own pressure, so that e stays positive at a free gas
 * surface (docs/theory/strong-shocks.md, "Positivity of e"). A compressed side keeps its face
 * pressure: the shock into cold gas needs it. The tests and the bound use only each side's own
 * values and the canonical u*, the same on both visits of a pair, so it stays conservative. */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(fluid_contact_, D)(const csph_flux_view *fv, const PART *A, int32_t b,
                                                                PAIR *P, const int T, double *Ustar, double *Tstar,
                                                                double *nt, double *us, double *tsn, double *to_mean) {
  CSPH_CAT(fluid_solve_, D)(fv, A, b, P, T, Ustar, Tstar, nt, us, tsn, to_mean);
  if (!(T & CSPH_T_MUSCL)) return;
  double div_a = 0.0, div_b = 0.0;
  for (int k = 0; k < D; ++k) {
    div_a += A->gv[k * D + k];
    div_b += fv->gv[(k * D + k) * fv->st + b];
  }
  const int bound_a = *us > P->ua && div_a > 0.0, bound_b = *us < P->ub && div_b > 0.0;
  const double fa = csph_bound_face(A->p, fv->p_lowest[A->mat], P->par);
  const double fb = csph_bound_face(fv->p[b], fv->p_lowest[fv->mat[b]], P->pbr);
  P->par = bound_a ? fa : P->par;
  P->pbr = bound_b ? fb : P->pbr;
  /* solved again whether or not a bound applied: the same inputs give the same bits, and a lane
   * loop without a data-dependent branch vectorises */
  CSPH_CAT(fluid_solve_, D)(fv, A, b, P, T, Ustar, Tstar, nt, us, tsn, to_mean);
}

/* Strength: elastic tractions t = (-p I + S) n~ of both sides, n~ = n or the C2 normal (METHOD 3.2,
 * 5.2); with MUSCL the whole traction and the tangential velocity are reconstructed (METHOD 4.1,
 * 4.3), per component of the normal/tangential split. The solver's normal part with Z^l, its
 * tangential part with Z^t (or, between two fluids, the fluid rule). With TKC each side's traction
 * is taken with its own corrected normal, and between two solids U* takes a filtered normal
 * traction jump and no tangential one (below). U*, T* in a's frame; nt and *tsn (the normal contact traction) are returned for the optional terms. */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(elastic_contact_, D)(const csph_flux_view *fv, const PART *A, int32_t b,
                                                                  const PAIR *P, const int T, double *Ustar,
                                                                  double *Tstar, double *nt, double *tsn) {
  const int64_t st = fv->st;
  const int vanleer = (T & CSPH_T_VANLEER) != 0, s = P->swap;
  /* a pair with a particle that has yielded: METHOD 3.3's contact whole (below) and, with the term
   * PLASTIC, the plastic_limiter in its tangential components (and in its normal ones with
   * plastic_limiter_parts "all") */
  const int yt = (T & CSPH_T_PLASTIC) ? CSPH_CAT(yielded_pair_, D)(fv, A, b) : 0;
  const csph_limiter_family ft = CSPH_CAT(pair_limiter_, D)(fv, T, yt);
  const csph_limiter_family fn = CSPH_CAT(pair_limiter_, D)(fv, T, yt & fv->plastic_normal);
  const double *n = P->n;
  double Cb[D * D];
  for (int k = 0; k < D * D; ++k) Cb[k] = (T & CSPH_T_TKC) ? fv->kgc[k * st + b] : 0.0;
  if (T & CSPH_T_TKC) csph_c2_normal(D, A->C, Cb, n, nt);
  else
    for (int i = 0; i < D; ++i) nt[i] = n[i];
  double ta[D], tb[D], tan_ = 0.0, tbn = 0.0, vat[D], vbt[D], vat0[D], vbt0[D], jun = 0.0, gsum = 0.0;
  const double pta = (T & CSPH_T_MUSCL) ? A->p : P->par, ptb = (T & CSPH_T_MUSCL) ? fv->p[b] : P->pbr;
  for (int i = 0; i < D; ++i) {
    ta[i] = -pta * nt[i];
    tb[i] = -ptb * nt[i];
    for (int k = 0; k < D; ++k) {
      ta[i] += A->S[i * D + k] * nt[k];
      tb[i] += fv->S[csph_sym_index(i, k) * st + b] * nt[k];
    }
    tan_ += ta[i] * n[i];
    tbn += tb[i] * n[i];
    const double va_i = (T & CSPH_T_FREESLIP) ? P->va[i] : A->v[i], vb_i = (T & CSPH_T_FREESLIP) ? P->vb[i] : fv->v[i * st + b];
    vat[i] = vat0[i] = va_i - P->ua * n[i]; /* vat0, vbt0: the particles' own, for the shear filter */
    vbt[i] = vbt0[i] = vb_i - P->ub * n[i];
  }
  if (T & CSPH_T_MUSCL) {
    /* increments dt = [(d.grad) sigma] n~ with sigma = -p I + S */
    double dta[D], dtb[D], dtan = 0.0, dtbn = 0.0;
    for (int i = 0; i < D; ++i) {
      dta[i] = -P->dp_a * nt[i];
      dtb[i] = -P->dp_b * nt[i];
      for (int j = 0; j < D; ++j) {
        const int c = csph_sym_index(i, j);
        double sa_ = 0.0, sb_ = 0.0;
        for (int k = 0; k < D; ++k) {
          sa_ += A->gS[c * D + k] * P->d[k];
          sb_ += fv->gS[(c * D + k) * st + b] * P->d[k];
        }
        dta[i] += sa_ * nt[j];
        dtb[i] += sb_ * nt[j];
      }
      if (T & CSPH_T_FREESLIP) { /* the frictionless prescribed side stays first order */
        dta[i] = P->slip == 1 ? 0.0 : dta[i];
        dtb[i] = P->slip == 2 ? 0.0 : dtb[i];
      }
      dtan += dta[i] * n[i];
      dtbn += dtb[i] * n[i];
    }
    jun = (tbn - P->half * dtbn) - (tan_ + P->half * dtan); /* unlimited reconstructed jump along n */
    gsum = P->half * (dtan + dtbn);
    double ran, rbn;
    CSPH_CAT(reconstruct_, D)(T, vanleer, &fn, P->half, tan_, tbn, dtan, dtbn, &ran, &rbn);
    /* two loops, each with few enough branches that gcc unrolls it completely in 3D too (with the
     * family's limiters, pair/reconstruct.h) */
    for (int i = 0; i < D; ++i) {
      double tat1, tbt1;
      CSPH_CAT(reconstruct_, D)(T, vanleer, &ft, P->half, ta[i] - tan_ * n[i], tb[i] - tbn * n[i],
                               dta[i] - dtan * n[i], dtb[i] - dtbn * n[i], &tat1, &tbt1);
      ta[i] = ran * n[i] + tat1;
      tb[i] = rbn * n[i] + tbt1;
    }
    for (int i = 0; i < D; ++i) {
      double vat1, vbt1;
      CSPH_CAT(reconstruct_, D)(T, vanleer, &ft, P->half, vat[i], vbt[i], P->dva[i] - P->du_a * n[i],
                               P->dvb[i] - P->du_b * n[i], &vat1, &vbt1);
      vat[i] = vat1;
      vbt[i] = vbt1;
    }
    tan_ = ran;
    tbn = rbn;
  }
  const int yielded = CSPH_CAT(yielded_pair_, D)(fv, A, b);
  if (T & CSPH_T_TKC) {
    /* each side's traction with its own corrected normal: sigma_a C_a n = sigma_a n~ + sigma_a (C_a -
     * C_b) n / 2, and b's likewise, so that the pair force is the adjoint of the strain rate G
     * (METHOD 3.6, C_a n): the stress power and the work T*.U* then differ by the solver's
     * dissipation alone (docs/theory/bending.md, "The default") */
    double dn[D];
    for (int i = 0; i < D; ++i) {
      dn[i] = 0.0;
      for (int k = 0; k < D; ++k) dn[i] += 0.5 * (A->C[i * D + k] - Cb[i * D + k]) * n[k];
    }
    for (int i = 0; i < D; ++i) {
      double da = -pta * dn[i], db = -ptb * dn[i];
      for (int k = 0; k < D; ++k) {
        da += A->S[i * D + k] * dn[k];
        db += fv->S[csph_sym_index(i, k) * st + b] * dn[k];
      }
      /* not for a yielded pair: computed and not taken, so that the lane loop has no branch */
      ta[i] = yielded ? ta[i] : ta[i] + da;
      tb[i] = yielded ? tb[i] : tb[i] - db;
      tan_ = yielded ? tan_ : tan_ + da * n[i];
      tbn = yielded ? tbn : tbn - db * n[i];
    }
  }
  /* with TKC, between two solids neither of which has yielded, the contact velocity (METHOD 3.3)
   * takes as its normal traction jump csph_filtered_jump (pair/traction_jump.h): the unlimited
   * reconstructed jump jun weighted by its share of the particles' jump (jun + gsum, gsum the part
   * the two gradients explain), so that the stress's odd-even mode is damped and a smooth (bending)
   * stress is not relaxed; the tangential traction jump is dropped. Pairs with a fluid or with a
   * particle that has yielded (eps_p > 0) keep the whole jumps of METHOD 3.3, which keep a plastic
   * shock's stress path monotone. The contact traction keeps its normal dissipative term; its
   * tangential one, Z^t_L Z^t_R (v_R - v_L) / (Z^t_L + Z^t_R), takes the same filter of the tangential
   * velocity jump between such solids, so that a smooth shear (bending) is not damped and the
   * velocity's odd-even mode still is (docs/theory/bending.md, "The default"). */
  const double Zt_b = fv->Zt[b];
  const double ZtL = csph_left(s, A->Zt, Zt_b), ZtR = csph_right(s, A->Zt, Zt_b);
  const double coupled = (T & CSPH_T_TKC) && ZtL > 0.0 && ZtR > 0.0 && !yielded ? 0.0 : 1.0; /* the traction jump in U* */
  /* normal part, canonical frame */
  const double ZL = csph_left(s, A->Z, P->Z_b), ZR = csph_right(s, A->Z, P->Z_b), inv_z = 1.0 / (ZL + ZR);
  const double uL = csph_left(s, P->uar, -P->ubr), uR = csph_right(s, -P->uar, P->ubr);
  const double jump = P->ubr - P->uar;
  const double tLn = csph_left(s, tan_, tbn), tRn = csph_right(s, tan_, tbn);
  const double jn = coupled > 0.0 ? tRn - tLn : csph_filtered_jump(tRn - tLn, s ? -jun : jun, gsum);
  const double us = (s ? -1.0 : 1.0) * csph_contact_velocity(ZL, ZR, uL, uR, jn, inv_z);
  *tsn = csph_contact_traction(ZL, ZR, tLn, tRn, ZL * ZR * jump, inv_z);
  /* tangential part: shear impedances, or the fluid rule when both sides are fluids */
  const int solid = ZtL + ZtR > 0.0;
  const double wL = solid ? ZtL : ZL, wR = solid ? ZtR : ZR, jf = solid ? coupled : 0.0, jd = solid ? 1.0 : 0.0;
  const double inv_w = 1.0 / (wL + wR), sgn = s ? -1.0 : 1.0;
  for (int i = 0; i < D; ++i) {
    const double tat = sgn * (ta[i] - tan_ * n[i]), tbt = sgn * (tb[i] - tbn * n[i]); /* canonical frame */
    const double vLt = csph_left(s, vat[i], vbt[i]), vRt = csph_right(s, vat[i], vbt[i]);
    const double tLt = csph_left(s, tat, tbt), tRt = csph_right(s, tat, tbt);
    const double ust = csph_contact_velocity(wL, wR, vLt, vRt, jf * (tRt - tLt), inv_w);
    /* the unlimited reconstructed tangential velocity jump and the part the gradients explain,
     * canonical frame (without MUSCL half = 0: the filter returns vRt - vLt) */
    const double dva_t = P->dva[i] - P->du_a * n[i], dvb_t = P->dvb[i] - P->du_b * n[i];
    const double jvt = sgn * ((vbt0[i] - P->half * dvb_t) - (vat0[i] + P->half * dva_t));
    const double dvt = coupled > 0.0 ? vRt - vLt : csph_filtered_jump(vRt - vLt, jvt, sgn * P->half * (dva_t + dvb_t));
    const double tst = csph_contact_traction(wL, wR, tLt, tRt, jd * wL * wR * dvt, inv_w);
    Ustar[i] = us * n[i] + ust;
    Tstar[i] = *tsn * n[i] + sgn * tst;
  }
}

/* r-z: the hoop sources of particle a (METHOD 7.2, abstract (11)-(12); 7.4 with strength):
 * d eps/dt += U^r_a k_a, the hoop strain rate D_tt = U^r / r, and dU^r/dt += -sigma_tt k_a / rho_a,
 * the hoop force -sigma_tt / (rho r) e_r with sigma_tt = -p_a + S_tt,a + tau_tt,a (S_tt: the
 * out-of-plane component zz of S; tau_tt the viscous hoop stress of csph_viscous_hoop_stress, of
 * the hoop strain rate D_tt below: its hoop force is then the adjoint of the rate, and the viscous
 * operator dissipates next to the axis; with U^r / r_a in tau_tt the pipe flow grew unstable on the
 * first column, docs/theory/viscosity.md), with 1/r_a discretised in both as k_a = sum_b (w_ab - 2 A_b F_ab) n~^r_ab,
 * the r_c / r_a part of the pair weights: a uniform pressure's pair sum and its hoop force
 * cancel to round-off at every particle, the axis included; a uniform stress's pair sum is
 * (sigma_rr e_r + sigma_rz e_z) k_a / rho, so the total is the discrete ((sigma_rr - sigma_tt) e_r +
 * sigma_rz e_z) / (rho r) of the cylindrical divergence. The same k_a in both equations keeps
 * the gradient the adjoint of the divergence, so the linear acoustics about a state at rest does
 * not create energy. k_a = L^rr_a / r_a in a full support away from the axis, 0.40 / r_a and
 * 0.90 / r_a on the first two lattice columns (docs/theory/axisymmetric.md). With strength the
 * hoop strain rate is stored for the Jaumann rate of S_tt (csph_strength_rates), the same number
 * as in continuity, so that tr D = d eps / dt. The energy equation has no hoop source (METHOD 7.2). */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(hoop_sources_, D)(const csph_flux_view *fv, int64_t a, const PART *A,
                                                               const int T, double k_a) {
  const double d_tt = A->v[0] * k_a;
  fv->deps[a] += d_tt;
  double minus_sigma_tt = (T & CSPH_T_STRENGTH) ? A->p - fv->S[2 * fv->st + a] : A->p;
  if (T & CSPH_T_BGPRESS) minus_sigma_tt -= fv->cfg->background_pressure; /* as the pair tractions (accumulate) */
  if (T & CSPH_T_VISC) /* the viscous hoop stress tau_tt (METHOD 7.4) of the hoop strain rate D_tt = U^r k_a */
    minus_sigma_tt -= csph_viscous_hoop_stress(fv->viscosity[A->mat], A->gv, d_tt);
  fv->dv[a] += minus_sigma_tt * k_a * A->inv_rho;
  if (T & CSPH_T_STRENGTH) fv->hoop[a] = d_tt;
}

/* The viscous traction tau*_ab . nt of a pair (METHOD 6.1; pair/viscosity.h): the contact gradient of
 * the two particle gradients and velocities, or, for a free and a prescribed particle, of the free
 * one's gradient and the wall's extrapolated velocity (csph_wall_beta); in r-z with the contact's
 * hoop rate, the mean of the two particles' U^r / r (the field hoop_v, a mirror image's its
 * owner's; the free particle's at a wall, as its gradient), in the deviator's trace (METHOD 7.4). With the control (METHOD
 * 6.3) less the shear part of the pair's own solver dissipation, estimated from the mean particle
 * gradient and the share of the first-order jump the solver is fed (csph_viscosity_control_traction;
 * 1 in first-order pairs, walls included). The same numbers from either side of the pair but n and
 * nt: odd in a, b. */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(viscous_traction_, D)(const csph_flux_view *fv, int64_t a,
                                                                   const PART *A, int32_t b, const PAIR *P,
                                                                   const int T, const double *cw, const double *nt,
                                                                   double *tv) {
  const int64_t st = fv->st;
  double Gb[D * D], dv[D], g[D * D];
  for (int k = 0; k < D * D; ++k) Gb[k] = fv->gv[k * st + b];
  for (int k = 0; k < D; ++k) dv[k] = fv->v[k * st + b] - A->v[k];
  const double hab = 0.5 * (A->h + fv->h[b]);
  const double inv_r = P->q > 0.0 ? 1.0 / (P->q * hab) : 0.0; /* 0 for padding lanes */
  const double *ga = A->gv, *gb = Gb;
  const int wall = fv->walls && fv->prescribed[A->mat] != fv->prescribed[fv->mat[b]];
  const double hoop_a = CSPH_RZ ? fv->hoop_v[a] : 0.0, hoop_b = CSPH_RZ ? fv->hoop_v[b] : 0.0;
  double beta = 1.0, hoop = CSPH_RZ ? 0.5 * (hoop_a + hoop_b) : 0.0;
  if (wall) {
    const int a_free = !fv->prescribed[A->mat];
    if (CSPH_RZ) hoop = a_free ? hoop_a : hoop_b;
    double wn[D], xfw[D];
    for (int k = 0; k < D; ++k) {
      wn[k] = fv->wall_n[k * st + (a_free ? a : b)];
      xfw[k] = a_free ? -P->d[k] : P->d[k];
    }
    beta = csph_wall_beta(D, wn, xfw);
    for (int k = 0; k < D; ++k) dv[k] *= beta;
    ga = gb = a_free ? A->gv : Gb;
  }
  csph_pair_velocity_gradient(D, ga, gb, dv, inv_r, P->n, g);
  const double eta = 0.5 * (fv->viscosity[A->mat] + fv->viscosity[fv->mat[b]]);
  csph_viscous_traction(D, eta, g, hoop, nt, tv);
  if ((T & CSPH_T_VISCCTL) &&
      csph_viscosity_control_on(fv->mat[b] == A->mat || wall, P->ua - P->ub, A->c < cw[b] ? A->c : cw[b],
                                fv->support[a], fv->support[b])) {
    const double share = (T & CSPH_T_MUSCL) && !wall ? csph_dissipation_share(P->ubr - P->uar, P->ub - P->ua) : 1.0;
    double gm[D * D], tc[D];
    for (int k = 0; k < D * D; ++k) gm[k] = 0.5 * (ga[k] + gb[k]);
    const double r = P->q * hab;
    csph_viscosity_control_traction(D, fv->ctl_kappa * share * A->Z * P->Z_b / (A->Z + P->Z_b), r / beta, gm, hoop,
                                    P->n, tc);
    for (int k = 0; k < D; ++k) tv[k] += tc[k];
  }
}

/* The pair sums of one real particle a (METHOD 3.9), T a compile-time constant in every variant. */
static inline CSPH_ALWAYS_INLINE void CSPH_CAT(flux_particle_, D)(const csph_flux_view *fv, const int64_t a, const int T) {
  PART A;
  CSPH_CAT(load_particle_, D)(fv, a, T, &A);
  const int vector_contact = (T & (CSPH_T_TKC | CSPH_T_STRENGTH | CSPH_T_VISC)) != 0; /* T* not along n */
  const double *cw = CSPH_CAT(wave_speed_, D)(fv, T);
  /* lane sums: neighbour j of the list adds into lane j mod CSPH_LANES (lanes.h) */
  double acc_eps[CSPH_LANES] = {0}, acc_E[CSPH_LANES] = {0}, acc_v[D][CSPH_LANES] = {{0}};
  double Ga[D * D][CSPH_LANES] = {{0}}, vmax[CSPH_LANES], acc_hoop[CSPH_LANES] = {0};
  for (int l = 0; l < CSPH_LANES; ++l) vmax[l] = A.c;
  const int64_t j_end = fv->start[a + 1];
  for (int64_t j0 = fv->start[a]; j0 < j_end; j0 += CSPH_LANES) {
    const int32_t left = (int32_t)(j_end - j0);
    for (int l = 0; l < CSPH_LANES; ++l) {
      const int32_t b = csph_lane_entry(fv->list, j0, l, left, a);
      PAIR P;
      if (T & CSPH_T_FREESLIP) CSPH_CAT(slip_velocities_, D)(fv, a, &A, b, &P);
      CSPH_CAT(pair_geometry_, D)(fv, &A, b, T, &P);
      CSPH_CAT(normal_states_, D)(fv, &A, b, T, &P);
      /* the canonical orientation, where a solve needs it (the plain fluid's does not, normal_contact) */
      P.swap = (T & (CSPH_T_STRENGTH | CSPH_T_TKC | CSPH_T_VISC | CSPH_T_MUSCL | CSPH_T_TWOSHOCK)) ? fv->id[b] < A.id : 0;
      if ((T & CSPH_T_TWOSHOCK) && (T & CSPH_T_MUSCL)) CSPH_CAT(face_in_range_, D)(fv, &A, b, &P);
      double Ustar[D] = {0}, Tstar[D], nt[D] = {0}, us = 0.0, tsn = 0.0, to_mean = 0.0;
      if (T & CSPH_T_STRENGTH) CSPH_CAT(elastic_contact_, D)(fv, &A, b, &P, T, Ustar, Tstar, nt, &tsn);
      else CSPH_CAT(fluid_contact_, D)(fv, &A, b, &P, T, Ustar, Tstar, nt, &us, &tsn, &to_mean);
      /* the continuity blend (CBLEND): the continuity equation's (METHOD 3.5, 5.3: abstract (6), (14))
       * normal contact velocity moves from u* by theta of the step to the mean of the face
       * velocities (csph_step_to_mean), theta = continuity_blend min(1, M / continuity_blend_mach),
       * M = (u_a - u_b).n / c-bar the pair's approach Mach number (0 in separating pairs; theta =
       * continuity_blend in every pair with continuity_blend_mach 0); the step itself vanishes in
       * smooth flow and at contacts. The momentum and energy equations keep u*, so conservation is
       * untouched (docs/theory/strong-shocks.md, "The continuity blend") */
      double blend_un = 0.0;
      if (T & CSPH_T_CBLEND) {
        const double closing = P.ua - P.ub > 0.0 ? P.ua - P.ub : 0.0;
        const double full = fv->cfg->continuity_blend_mach * 0.5 * (A.c + cw[b]);
        const double theta = closing < full ? fv->cfg->continuity_blend * closing / full : fv->cfg->continuity_blend;
        blend_un = theta * to_mean;
      }
      /* r-z: the radial direction of a unit pressure's traction (n, or the C2 normal with TKC),
       * weighted by the r_c / r_a part of the pair weight (hoop_sources) */
      if (CSPH_RZ) acc_hoop[l] += P.w_geo * ((T & CSPH_T_TKC) ? nt[0] : P.n[0]);
      /* open interface: a tensile contact between two materials, or with an image in a rigid
       * wall, exchanges nothing, as across a free surface; tsn is the same number on both visits,
       * so the pair stays conservative (docs/theory/contact.md, docs/boundaries.md) */
      const double w = (T & CSPH_T_CONTACT) && ((fv->mat[b] ^ A.mat) & fv->open_bits) && tsn > 0.0 ? 0.0 : P.w;
      if (T & CSPH_T_VISC) { /* METHOD 6.1: tau*_ab . nt, its work enters T*.U* below */
        double tv[D];
        CSPH_CAT(viscous_traction_, D)(fv, a, &A, b, &P, T, cw, nt, tv);
        for (int k = 0; k < D; ++k) Tstar[k] += tv[k];
      }
      if (T & CSPH_T_ARTSTRESS) {
        double Rb[D * D], tas[D];
        for (int i = 0; i < D; ++i)
          for (int k = 0; k < D; ++k) Rb[i * D + k] = fv->Rart[csph_sym_index(i, k) * fv->st + b];
        const double f = csph_kernel_w((T & CSPH_T_WENDLAND) != 0, D, P.q) * fv->inv_w_dp;
        csph_artificial_stress_traction(D, f, A.R, Rb, nt, tas);
        for (int k = 0; k < D; ++k) Tstar[k] += tas[k]; /* its work enters T*.U* below */
      }
      if (vector_contact) {
        /* continuity with C_a n, abstract (6), (14); energy, abstract (8), (16); the contact
         * velocity gradient G_a (METHOD 3.6) */
        double c[D], dot_c = 0.0, power = 0.0;
        if (T & CSPH_T_TKC) csph_correct_normal(D, A.C, P.n, c);
        else
          for (int k = 0; k < D; ++k) c[k] = P.n[k];
        for (int i = 0; i < D; ++i) {
          power += Tstar[i] * Ustar[i];
          if (T & CSPH_T_CBLEND) dot_c += blend_un * P.n[i] * c[i];
          if (T & CSPH_T_STRENGTH) { /* the weighted velocity jump serves G as well */
            const double du = w * (Ustar[i] - A.v[i]);
            dot_c += du * c[i];
            for (int k = 0; k < D; ++k) Ga[i * D + k][l] += du * c[k];
          } else {
            dot_c += (Ustar[i] - A.v[i]) * c[i];
          }
        }
        acc_eps[l] += (T & CSPH_T_STRENGTH) ? dot_c : w * dot_c;
        acc_E[l] += w * A.inv_rho * power;
      } else {
        acc_eps[l] += w * (((T & CSPH_T_CBLEND) ? us + blend_un : us) - P.ua); /* abstract (6) */
        acc_E[l] += w * A.inv_rho * (tsn * us);       /* abstract (8) */
      }
      /* with a background pressure the momentum equation's T* + p_ref n~ (the header), summed before
       * the weight: the canonical T* is odd bit for bit, so the sum is too */
      const double p_ref = (T & CSPH_T_BGPRESS) ? fv->cfg->background_pressure : 0.0;
      for (int k = 0; k < D; ++k) {
        const double t_mom = (T & CSPH_T_BGPRESS) ? Tstar[k] + p_ref * (vector_contact ? nt[k] : P.n[k]) : Tstar[k];
        acc_v[k][l] += w * A.inv_rho * t_mom; /* abstract (7) */
      }
      if (T & CSPH_T_CONDUCT) {
        /* r-z: m_b becomes rho_b A_b r_c / r_a, the ring weight's (METHOD 7.2), so that m_a times
         * the rate is pi rho_a rho_b A_a A_b (r_a + r_b) (...) and stays odd in a, b */
        const double m_b = CSPH_RZ ? 0.5 * (fv->rho[b] * fv->vol[b] + fv->m[b] * A.inv_r * (1.0 / CSPH_TWO_PI)) : fv->m[b];
        const int acts = (fv->mat[b] == A.mat) & ((fv->cfg->conduction_pairs == CSPH_COND_ALL) | (P.ua >= P.ub));
        acc_E[l] += csph_conduction_rate(fv->cfg->conduction, acts ? 1.0 : 0.0, m_b, A.rho, fv->rho[b], A.p, fv->p[b],
                                         A.e, fv->e[b], P.F);
      }
      /* signal speed for the time step (METHOD 10.3), only pairs inside the support; c_b is loaded
       * outside the condition (a conditional load would keep the lane loop from vectorising) */
      const double approach = P.ua - P.ub > 0.0 ? P.ua - P.ub : 0.0, c_b = cw[b];
      const double vs = P.q < CSPH_KAPPA ? 0.5 * (A.c + c_b) + approach : 0.0;
      vmax[l] = vs > vmax[l] ? vs : vmax[l];
    }
  }
  if (T & CSPH_T_STRENGTH)
    for (int k = 0; k < D * D; ++k) fv->vgrad[k * fv->st + a] = csph_lane_sum(Ga[k]);
  fv->deps[a] = csph_lane_sum(acc_eps);
  fv->dE[a] = csph_lane_sum(acc_E);
  fv->vsig[a] = csph_lane_max(vmax);
  for (int k = 0; k < D; ++k) fv->dv[k * fv->st + a] = csph_lane_sum(acc_v[k]);
  if (CSPH_RZ) CSPH_CAT(hoop_sources_, D)(fv, a, &A, T, csph_lane_sum(acc_hoop));
}

/* One compiled loop per term mask of CSPH_FLUX_VARIANTS (csph_variants.h, generated from the
 * rules of terms.h), run by CSPH_BLOCK_LOOP (flux_common.h). */
#define CSPH_VARIANT(t)                                                                                    \
  static void CSPH_CAT(flux_range_##t##_, D)(const csph_flux_view *fv, int64_t lo, int64_t hi,   \
                                                         int unused) {                                      \
    (void)unused;                                                                                          \
    for (int64_t a = lo; a < hi; ++a) CSPH_CAT(flux_particle_, D)(fv, a, t);                               \
  }                                                                                                        \
  static void CSPH_CAT(flux_variant_##t##_, D)(csph_sim * sim, int unused) {                               \
    (void)unused;                                                                                          \
    CSPH_BLOCK_LOOP(CSPH_CAT(flux_range_##t##_, D), 0)                                                     \
  }
CSPH_LOOP_VARIANTS(CSPH_VARIANT)
#undef CSPH_VARIANT

#define CSPH_V(t) {t, CSPH_CAT(flux_variant_##t##_, D)},
const csph_loop_entry CSPH_ISA_SYM(CSPH_CAT(csph_flux_table_, G))[] = {CSPH_LOOP_VARIANTS(CSPH_V){-1, NULL}};
#undef CSPH_V

/* The same body with the mask as a run-time value: the reference every variant must match, and
 * the loop of a mask without a compiled variant. */
static void CSPH_CAT(flux_range_generic_, D)(const csph_flux_view *fv, int64_t lo, int64_t hi, int terms) {
  for (int64_t a = lo; a < hi; ++a) CSPH_CAT(flux_particle_, D)(fv, a, terms);
}
void CSPH_ISA_SYM(CSPH_CAT(csph_flux_generic_, G))(csph_sim *sim, int terms) CSPH_BLOCK_LOOP(CSPH_CAT(flux_range_generic_, D), terms)

#undef PART
#undef PAIR
#undef CSPH_LOOP_VARIANTS
#undef G
#undef D
