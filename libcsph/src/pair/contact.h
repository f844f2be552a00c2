/* contact.h - the contact (Riemann) solver of CSPH: the acoustic one (METHOD 3.3, abstract (9)-(10))
 * and the two-shock impedances that replace its Z^l at strong shocks (METHOD 3.3, "optional
 * strong-shock improvement"; Dukowicz 1985; docs/theory/strong-shocks.md).
 *
 * One pair of formulas, applied to the normal component with the longitudinal impedances Z^l and
 * to each tangential component with the shear impedances Z^t (or, between two fluids, with Z^l and
 * without the coupling terms: the impedance-weighted means of METHOD 3.3). L and R are the two
 * sides in the pair's canonical frame (L the particle with the lower global id, the normal from L
 * to R, METHOD 3.7); tractions are positive in tension (a fluid's normal traction is -p).
 * Values only: nothing here knows particles, arrays or the simulation. */
#ifndef CSPH_PAIR_CONTACT_H
#define CSPH_PAIR_CONTACT_H

/* Contact velocity u* = (z_L u_L + z_R u_R + coupling) / (z_L + z_R); coupling is the traction
 * jump t_R - t_L (0 for the fluid-fluid tangential rule), inv_z = 1 / (z_L + z_R). */
static inline double csph_contact_velocity(double zl, double zr, double ul, double ur, double coupling, double inv_z) {
  return (zl * ul + zr * ur + coupling) * inv_z;
}

/* Contact traction t* = (z_R t_L + z_L t_R + coupling) / (z_L + z_R); coupling is the
 * dissipative term z_L z_R (u_R - u_L) (0 for the fluid-fluid tangential rule). */
static inline double csph_contact_traction(double zl, double zr, double tl, double tr, double coupling, double inv_z) {
  return (zr * tl + zl * tr + coupling) * inv_z;
}

/* The fluid-fluid rule of METHOD 3.3 for tangential components: the weighted mean
 * (w_L q_L + w_R q_R) / (w_L + w_R) of the velocities (w = Z^l) or of the tractions (w_L = Z^l_R,
 * w_R = Z^l_L): the two formulas above without their coupling terms. */
static inline double csph_contact_mean(double wl, double wr, double ql, double qr, double inv_w) {
  return (wl * ql + wr * qr) * inv_w;
}

/* The shock impedance of a side with acoustic impedance z = rho c, compressed by the velocity jump
 * w >= 0 across its shock: rho U_s = alpha rho w + sqrt((beta rho w)^2 + z^2), U_s the shock speed
 * relative to the gas ahead (an ideal or stiffened gas: alpha = beta = (gamma + 1)/4, exact, Toro
 * 2009 sec. 4.2; a linear U_s-u_p Hugoniot: alpha = s, beta = 0; alpha = beta = 0: the acoustic z). */
static inline double csph_shock_impedance(double z, double rho, double alpha, double beta, double w) {
  const double bw = beta * rho * w;
  return alpha * rho * w + sqrt(bw * bw + z * z);
}

/* The pressure rise p*_K - p_K of a side pushed by the velocity jump w (w > 0 compresses it) in
 * the two-shock solver: the shock's w W(w) (csph_shock_impedance), or z w for w <= 0 (the
 * linearised rarefaction, as in the acoustic solver); *slope its derivative in w, continuous at
 * w = 0 (both z there) and increasing, so the root in u* below is unique. */
static inline double csph_shock_rise(double z, double rho, double alpha, double beta, double w, double *slope) {
  if (w <= 0.0) {
    *slope = z;
    return z * w;
  }
  const double aw = alpha * rho * w, bw = beta * rho * w, root = sqrt(bw * bw + z * z);
  *slope = 2.0 * aw + root + bw * bw / root;
  return w * (aw + root);
}

/* Newton steps of the two-shock solve (docs/theory/strong-shocks.md measures 1 to 4). */
#define CSPH_TWO_SHOCK_PASSES 2

/* The two-shock impedances (Dukowicz 1985) of a pair in canonical order: *wl and *wr replace
 * z_L and z_R in the two formulas above. The contact velocity u* solves
 * p_L + rise_L(u_L - u*) = p_R + rise_R(u* - u_R) (csph_shock_rise; coupling = t_R - t_L = p_L - p_R
 * as csph_contact_velocity takes it): Newton from the acoustic u*, CSPH_TWO_SHOCK_PASSES steps;
 * then each side's impedance is that of the shock u* drives into it (its acoustic z where the
 * side moves away from the contact), W = rise / w. For two cold gases colliding at +-u0 this is
 * exact from the first step (p* = rho0 U_s u0). Both visits of a pair pass the same canonical
 * states (METHOD 3.7), so they get the same impedances bit for bit. */
static inline void csph_two_shock_impedances(double zl, double zr, double rhol, double rhor, double al, double bl,
                                             double ar, double br, double ul, double ur, double coupling,
                                             double *wl, double *wr) {
  double us = csph_contact_velocity(zl, zr, ul, ur, coupling, 1.0 / (zl + zr));
  for (int k = 0; k < CSPH_TWO_SHOCK_PASSES; ++k) {
    double sl, sr;
    const double rl = csph_shock_rise(zl, rhol, al, bl, ul - us, &sl);
    const double rr = csph_shock_rise(zr, rhor, ar, br, us - ur, &sr);
    us += (coupling + rl - rr) / (sl + sr);
  }
  *wl = csph_shock_impedance(zl, rhol, al, bl, ul - us > 0.0 ? ul - us : 0.0);
  *wr = csph_shock_impedance(zr, rhor, ar, br, us - ur > 0.0 ? us - ur : 0.0);
}

/* The two sides in canonical order: L is a's side unless swap (b has the lower global id). */
static inline double csph_left(int swap, double of_a, double of_b) { return swap ? of_b : of_a; }
static inline double csph_right(int swap, double of_a, double of_b) { return swap ? of_a : of_b; }

#endif /* CSPH_PAIR_CONTACT_H */
