/* The value-only pieces of the pair loop against hand-computed states: the acoustic contact
 * solver (METHOD 3.3), the two-shock impedances against exact Riemann states, the slope limiters and the reconstruction (METHOD 4.3), the kernel
 * correction's blend and normals (METHOD 5.2, 5.4). */
#include <float.h>
#include <math.h>

#include "check.h"
#include "pair/contact.h"
#include "pair/correction.h"
#include "pair/reconstruct.h"
#include "scenes.h"

static int close_to(double got, double want) { return fabs(got - want) <= 4.0 * DBL_EPSILON * fmax(1.0, fabs(want)); }

static void normal_part(void) {
  /* fluids at rest, p_L = 2, p_R = 1, Z_L = 1, Z_R = 3: the contact moves toward R at
   * (p_L - p_R)/(Z_L + Z_R) = 1/4, and P* = (Z_R p_L + Z_L p_R)/(Z_L + Z_R) = 7/4 */
  const double inv = 1.0 / 4.0, tl = -2.0, tr = -1.0;
  CHECK(close_to(csph_contact_velocity(1.0, 3.0, 0.0, 0.0, tr - tl, inv), 0.25));
  CHECK(close_to(csph_contact_traction(1.0, 3.0, tl, tr, 1.0 * 3.0 * 0.0, inv), -1.75));
  /* symmetric impact u_L = 1, u_R = -1, Z = 2, no stress: u* = 0, t* = -Z v = -2 (compressive) */
  CHECK(close_to(csph_contact_velocity(2.0, 2.0, 1.0, -1.0, 0.0, 0.25), 0.0));
  CHECK(close_to(csph_contact_traction(2.0, 2.0, 0.0, 0.0, 2.0 * 2.0 * (-1.0 - 1.0), 0.25), -2.0));
  /* receding halves under tension: u_L = -1, u_R = 1, Z = 2: t* = +2 (tensile) */
  CHECK(close_to(csph_contact_traction(2.0, 2.0, 0.0, 0.0, 2.0 * 2.0 * (1.0 + 1.0), 0.25), 2.0));
  /* a pressure reservoir on the right (Z_R = 0, METHOD 8.2): t* = t_R, u* = u_L + (t_R - t_L)/Z_L */
  CHECK(close_to(csph_contact_traction(5.0, 0.0, -3.0, -1.0, 0.0, 0.2), -1.0));
  CHECK(close_to(csph_contact_velocity(5.0, 0.0, 0.5, 9.0, -1.0 - (-3.0), 0.2), 0.5 + 2.0 / 5.0));
}

static void tangential_part(void) {
  /* solid (Z^t_L = 3) against a fluid (Z^t_R = 0), coupled: free slip, t*^tau = t_R^tau = 0, and the
   * solid's side relaxes to u_L + (t_R - t_L)/Z^t_L */
  const double tl = 1.5, tr = 0.0, vl = 0.2, vr = 7.0, inv = 1.0 / 3.0;
  CHECK(close_to(csph_contact_traction(3.0, 0.0, tl, tr, 1.0 * 3.0 * 0.0 * (vr - vl), inv), 0.0));
  CHECK(close_to(csph_contact_velocity(3.0, 0.0, vl, vr, tr - tl, inv), vl - 0.5));
  /* two fluids (the fluid rule, no coupling): Z^l-weighted means, (1 * 0.2 + 3 * 7)/4 */
  CHECK(close_to(csph_contact_velocity(1.0, 3.0, vl, vr, 0.0, 0.25), (0.2 + 21.0) / 4.0));
  CHECK(close_to(csph_contact_traction(1.0, 3.0, 4.0, 8.0, 0.0, 0.25), (3.0 * 4.0 + 8.0) / 4.0));
}

/* Reversing the pair (L <-> R, n -> -n: normal velocities change sign, normal tractions do not)
 * gives the opposite contact velocity and the same traction, bit for bit, for random states. */
static void reversal(void) {
  uint64_t seed = 99;
  for (int k = 0; k < 1000; ++k) {
    const double zl = 0.1 + test_rand(&seed), zr = 0.1 + 10.0 * test_rand(&seed);
    const double ul = test_rand(&seed) - 0.5, ur = test_rand(&seed) - 0.5;
    const double tl = 3.0 * (test_rand(&seed) - 0.5), tr = 3.0 * (test_rand(&seed) - 0.5);
    const double inv = 1.0 / (zl + zr), inv_rev = 1.0 / (zr + zl);
    const double u = csph_contact_velocity(zl, zr, ul, ur, tr - tl, inv);
    const double u_rev = csph_contact_velocity(zr, zl, -ur, -ul, tl - tr, inv_rev);
    const double t = csph_contact_traction(zl, zr, tl, tr, zl * zr * (ur - ul), inv);
    const double t_rev = csph_contact_traction(zr, zl, tr, tl, zr * zl * (-ul - (-ur)), inv_rev);
    CHECK(u_rev == -u);
    CHECK(t_rev == t);
  }
}

/* p* and u* of the two-shock solver for gas states (rho, u, p) of one gamma (canonical order). */
static void two_shock_star(double gamma, const double l[3], const double r[3], double *us, double *ps) {
  const double a = 0.25 * (gamma + 1.0), zl = sqrt(gamma * l[2] * l[0]), zr = sqrt(gamma * r[2] * r[0]);
  double wl, wr;
  /* coupling t_R - t_L = p_L - p_R */
  csph_two_shock_impedances(zl, zr, l[0], r[0], a, a, a, a, l[1], r[1], l[2] - r[2], &wl, &wr);
  const double inv = 1.0 / (wl + wr), tl = -l[2], tr = -r[2];
  *us = csph_contact_velocity(wl, wr, l[1], r[1], tr - tl, inv);
  *ps = -csph_contact_traction(wl, wr, tl, tr, wl * wr * (r[1] - l[1]), inv);
}

static void two_shock(void) {
  /* cold gas (gamma 5/3, rho 1, p 1e-6) colliding at +-1, the planar Noh problem: u* = 0 and p*
   * on the exact shock Hugoniot, (p* - p) sqrt(A / (p* + B)) = 1 with A = 2 / ((gamma + 1) rho),
   * B = (gamma - 1) / (gamma + 1) p (Toro 2009, eq. 4.21), from the first step; the acoustic
   * solver gives p* = rho c = 1.3e-3 instead of 4/3 */
  const double g = 5.0 / 3.0, noh_l[3] = {1.0, 1.0, 1e-6}, noh_r[3] = {1.0, -1.0, 1e-6};
  double us, ps;
  two_shock_star(g, noh_l, noh_r, &us, &ps);
  const double A = 2.0 / (g + 1.0), B = (g - 1.0) / (g + 1.0) * 1e-6;
  CHECK(us == 0.0);
  CHECK(fabs((ps - 1e-6) * sqrt(A / (ps + B)) - 1.0) < 1e-14);
  CHECK(fabs(ps - 4.0 / 3.0) < 1e-5);
  /* Toro's test 5, two shocks (table 4.2: p* = 1691.64, u* = 8.68975, 6 digits): two Newton steps
   * from the acoustic u* (p* = 531) come within 2e-5 of the exact root */
  const double t5_l[3] = {5.99924, 19.5975, 460.894}, t5_r[3] = {5.99242, -6.19633, 46.0950};
  two_shock_star(1.4, t5_l, t5_r, &us, &ps);
  CHECK(fabs(ps / 1691.64 - 1.0) < 2e-5);
  CHECK(fabs(us / 8.68975 - 1.0) < 1e-4);
  /* a side moving away from the contact keeps its acoustic impedance: receding halves */
  double wl, wr;
  csph_two_shock_impedances(2.0, 3.0, 1.0, 1.5, 0.6, 0.6, 0.6, 0.6, -1.0, 1.0, 0.0, &wl, &wr);
  CHECK(wl == 2.0 && wr == 3.0);
  /* alpha = beta = 0 (the linear EOS): the acoustic solver */
  csph_two_shock_impedances(2.0, 3.0, 1.0, 1.5, 0.0, 0.0, 0.0, 0.0, 1.0, -1.0, 0.5, &wl, &wr);
  CHECK(wl == 2.0 && wr == 3.0);
  /* a linear U_s-u_p Hugoniot (alpha = s, beta = 0; copper, METHOD 11.3): two copper halves
   * colliding at +-u0 each shock to p = rho0 (c0 + s u0) u0, W = rho0 (c0 + s u0) exactly */
  const double rho0 = 8930.0, c0 = 3940.0, s = 1.49, u0 = 100.0;
  csph_two_shock_impedances(rho0 * c0, rho0 * c0, rho0, rho0, s, 0.0, s, 0.0, u0, -u0, 0.0, &wl, &wr);
  CHECK(close_to(wl, rho0 * (c0 + s * u0)) && close_to(wr, rho0 * (c0 + s * u0)));
}

static void limiters(void) {
  CHECK(csph_limit(0, 1.0, 2.0) == 1.0);  /* minmod: the smaller slope */
  CHECK(csph_limit(0, -3.0, -2.0) == -2.0);
  CHECK(csph_limit(0, -1.0, 2.0) == 0.0); /* slopes of opposite sign: first order */
  CHECK(csph_limit(1, 1.0, 3.0) == 1.5);  /* van Leer: 2 * 1 * 3 / (1 + 3) */
  CHECK(csph_limit(1, 1.0, -3.0) == 0.0);
  CHECK(csph_limit(1, 0.0, 0.0) == 0.0);  /* flat: no NaN from 0/0 */
  /* the family of the limiters of yielded pairs (csph_limit_family): MC minmod(2 dl, 2 dd, (dl + dd) / 2),
   * superbee maxmod(minmod(2 dl, dd), minmod(dl, 2 dd)) */
  csph_limiter_family fam[4];
  for (int v = CSPH_LIMIT_MINMOD; v <= CSPH_LIMIT_SUPERBEE; ++v) fam[v] = csph_limiter_family_of(v);
  CHECK(csph_limit_family(&fam[CSPH_LIMIT_MC], 1.0, 3.0) == 2.0);  /* min(2, 6, 2) */
  CHECK(csph_limit_family(&fam[CSPH_LIMIT_MC], 1.0, 1.5) == 1.25); /* the central slope */
  CHECK(csph_limit_family(&fam[CSPH_LIMIT_MC], -1.0, -3.0) == -2.0);
  CHECK(csph_limit_family(&fam[CSPH_LIMIT_SUPERBEE], 1.0, 3.0) == 2.0); /* max(min(2, 3), min(1, 6)) */
  CHECK(csph_limit_family(&fam[CSPH_LIMIT_SUPERBEE], 1.0, 1.5) == 1.5); /* max(min(2, 1.5), min(1, 3)) */
  CHECK(csph_limit_family(&fam[CSPH_LIMIT_SUPERBEE], 3.0, -1.0) == 0.0);
  CHECK(csph_limit_family(&fam[CSPH_LIMIT_VANLEER], 1.0, 3.0) == 1.5);
  CHECK(csph_limit_family(&fam[CSPH_LIMIT_MINMOD], -3.0, -2.0) == -2.0);
  for (int v = CSPH_LIMIT_MINMOD; v <= CSPH_LIMIT_SUPERBEE; ++v) {
    CHECK(csph_limit_family(&fam[v], 0.0, 0.0) == 0.0);
    CHECK(csph_limit_family(&fam[v], 0.0, 1.0) == 0.0);
  }
  /* a pair's pick: the first family where pick is set, the second elsewhere */
  const csph_limiter_family picked = csph_limiter_pick(1, fam[CSPH_LIMIT_SUPERBEE], fam[CSPH_LIMIT_MINMOD]);
  const csph_limiter_family kept = csph_limiter_pick(0, fam[CSPH_LIMIT_SUPERBEE], fam[CSPH_LIMIT_MINMOD]);
  CHECK(csph_limit_family(&picked, 1.0, 3.0) == 2.0 && csph_limit_family(&kept, 1.0, 3.0) == 1.0);
  uint64_t seed = 5;
  for (int k = 0; k < 1000; ++k) {
    /* slopes of many scales, both signs; an exact zero now and then */
    const double a = (test_rand(&seed) - 0.5) * pow(10.0, 6.0 * (test_rand(&seed) - 0.5));
    const double b = k % 50 == 0 ? 0.0 : (test_rand(&seed) - 0.5) * pow(10.0, 6.0 * (test_rand(&seed) - 0.5));
    /* odd in both arguments: the pair stays symmetric */
    for (int v = 0; v < 2; ++v) CHECK(csph_limit(v, -a, -b) == -csph_limit(v, a, b));
    for (int v = CSPH_LIMIT_MINMOD; v <= CSPH_LIMIT_SUPERBEE; ++v)
      CHECK(csph_limit_family(&fam[v], -a, -b) == -csph_limit_family(&fam[v], a, b));
    /* the family's minmod and van Leer are csph_limit's, bit for bit: a pair that has not yielded
     * keeps the limiter's arithmetic in a loop with the limiter of yielded pairs */
    CHECK(csph_limit_family(&fam[CSPH_LIMIT_MINMOD], a, b) == csph_limit(0, a, b));
    CHECK(csph_limit_family(&fam[CSPH_LIMIT_VANLEER], a, b) == csph_limit(1, a, b));
    /* MC and superbee by their definitions, each between minmod and twice it (the TVD region): the
     * face stays between the pair's values */
    const double mm = csph_limit(0, a, b), mm2 = csph_limit(0, 2.0 * a, 2.0 * b);
    const double mc = csph_limit(0, mm2, 0.5 * (a + b));
    const double sb1 = csph_limit(0, 2.0 * a, b), sb2 = csph_limit(0, a, 2.0 * b);
    CHECK(csph_limit_family(&fam[CSPH_LIMIT_MC], a, b) == mc);
    CHECK(csph_limit_family(&fam[CSPH_LIMIT_SUPERBEE], a, b) == (fabs(sb1) > fabs(sb2) ? sb1 : sb2));
    for (int v = CSPH_LIMIT_VANLEER; v <= CSPH_LIMIT_SUPERBEE; ++v) {
      const double phi = csph_limit_family(&fam[v], a, b);
      CHECK(fabs(phi) >= fabs(mm) * (1.0 - 1e-15) && fabs(phi) <= 2.0 * fabs(b) * (1.0 + 1e-15));
    }
  }
  /* q_a = 0, q_b = 1, slopes 0.4 over the pair: minmod moves each side 0.2 toward the other */
  double ql, qr;
  csph_reconstruct(0, 0.5, 0.0, 1.0, 0.4, 0.4, &ql, &qr);
  CHECK(close_to(ql, 0.2) && close_to(qr, 0.8));
  csph_reconstruct(0, 0.0, 0.0, 1.0, 0.4, 0.4, &ql, &qr); /* first order across an interface */
  CHECK(ql == 0.0 && qr == 1.0);
}

static void correction(void) {
  /* full support, L = I: C = I; a flat free surface, L = I/2 (lambda 0.5 >= 0.25): C = L^-1 = 2 I;
   * lambda_min = 0.175, half way through the blend: C = 0.5 L^-1 + 0.5 I */
  const double id[4] = {1, 0, 0, 1}, half[4] = {0.5, 0, 0, 0.5}, weak[4] = {0.175, 0, 0, 1.0};
  double C[4];
  csph_correction_blend(2, id, 8, C);
  CHECK(close_to(C[0], 1.0) && C[1] == 0.0 && close_to(C[3], 1.0));
  csph_correction_blend(2, half, 8, C);
  CHECK(close_to(C[0], 2.0) && close_to(C[3], 2.0));
  csph_correction_blend(2, weak, 8, C);
  CHECK(close_to(C[0], 0.5 / 0.175 + 0.5) && close_to(C[3], 1.0));
  csph_correction_blend(2, half, 2, C); /* fewer than d + 1 neighbours: no correction */
  CHECK(C[0] == 1.0 && C[3] == 1.0);
  /* C2 normal: the mean of the two corrections applied to n, the same from both sides */
  const double Ca[4] = {2.0, 0.5, 0.5, 1.0}, Cb[4] = {1.0, -0.25, -0.25, 3.0}, n[2] = {0.6, 0.8};
  double nt[2], nt_rev[2], c[2];
  csph_c2_normal(2, Ca, Cb, n, nt);
  csph_c2_normal(2, Cb, Ca, n, nt_rev);
  CHECK(close_to(nt[0], 0.5 * (3.0 * 0.6 + 0.25 * 0.8)) && close_to(nt[1], 0.5 * (0.25 * 0.6 + 4.0 * 0.8)));
  CHECK(nt[0] == nt_rev[0] && nt[1] == nt_rev[1]);
  csph_correct_normal(2, Ca, n, c);
  CHECK(close_to(c[0], 2.0 * 0.6 + 0.5 * 0.8) && close_to(c[1], 0.5 * 0.6 + 0.8));
}

int main(void) {
  normal_part();
  tangential_part();
  reversal();
  two_shock();
  limiters();
  correction();
  CHECK_DONE();
}
