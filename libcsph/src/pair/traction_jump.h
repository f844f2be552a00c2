/* traction_jump.h - the filtered jumps of the contact between two elastic solids with TKC and MUSCL:
 * the normal traction jump of the contact velocity and the tangential velocity jump of the shear
 * traction's dissipative term (METHOD 3.3; docs/theory/bending.md, "The default").
 * Values only: nothing here knows particles, arrays or the simulation. */
#ifndef CSPH_PAIR_TRACTION_JUMP_H
#define CSPH_PAIR_TRACTION_JUMP_H

#include <math.h>

#include "reconstruct.h"

/* The coupling term of the normal contact velocity u* (csph_contact_velocity), in the pair's
 * canonical frame: jl = t_R - t_L, the jump of the limited states fed to the solver (METHOD 3.3's
 * whole traction jump); ju, the jump of the unlimited reconstructed tractions (each side's own
 * gradient); g = (dt_a + dt_b).n / 2, the part of the particles' jump that their gradients
 * explain. It is w minmod(ju, jl) with w = |ju| / (|ju| + |g|): the whole jump for the stress's
 * odd-even mode (no gradient: g = 0, w = 1, ju = jl), a small part of a small (O(dx^2)) jump for a
 * smooth stress, so that a bending stress is not relaxed. It lies between 0 and jl, so the
 * solver's heat (Z_L Z_R (u_R - u_L)^2 + coupling jl) / (Z_L + Z_R) stays >= 0.
 * The same filter of a tangential velocity jump (jl = v_R - v_L of the limited states, ju of the
 * unlimited ones, g the part of the particles' jump their gradients explain) is the jump the shear
 * traction's dissipative term Z^t_L Z^t_R (v_R - v_L) / (Z^t_L + Z^t_R) takes: between 0 and jl, so
 * that term's heat Z^t_L Z^t_R jl filtered / (Z^t_L + Z^t_R) stays >= 0 as well. */
static inline double csph_filtered_jump(double jl, double ju, double g) {
  const double w = fabs(ju) + fabs(g) > 0.0 ? fabs(ju) / (fabs(ju) + fabs(g)) : 0.0;
  return w * csph_limit(0, ju, jl);
}

#endif /* CSPH_PAIR_TRACTION_JUMP_H */
