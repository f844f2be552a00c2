/* contact.h - the acoustic contact (Riemann) solver of CSPH (METHOD 3.3, abstract (9)-(10)).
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

/* The two sides in canonical order: L is a's side unless swap (b has the lower global id). */
static inline double csph_left(int swap, double of_a, double of_b) { return swap ? of_b : of_a; }
static inline double csph_right(int swap, double of_a, double of_b) { return swap ? of_a : of_b; }

#endif /* CSPH_PAIR_CONTACT_H */
