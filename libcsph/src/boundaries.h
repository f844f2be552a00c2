/* boundaries.h - the ghosts of the domain boundaries, wall mirrors and periodic images
 * (METHOD 9.2-9.4), which the serial halo consists of (comm_serial.c). */
#ifndef CSPH_BOUNDARIES_H
#define CSPH_BOUNDARIES_H

#include <stdint.h>

#include "csph.h"

struct csph_sim;

/* One ghost: a copy of real particle src transformed per axis by op. */
enum { CSPH_GOP_NONE = 0, CSPH_GOP_SHIFT_UP = 1, CSPH_GOP_SHIFT_DOWN = 2,
       CSPH_GOP_MIRROR_LO = 3, CSPH_GOP_MIRROR_HI = 4 };
typedef struct csph_ghost {
  int32_t src;
  int8_t op[3];
  uint8_t flip;  /* bit k: axis k is mirrored */
  uint8_t rigid; /* 1: an image in a rigid wall (at least one of its mirrors) */
} csph_ghost;

/* The material id of an image in a rigid wall carries this bit in scenes with open interfaces:
 * the pair of a particle with it is an open interface (flux_loop.inc), never one of the same body. */
#define CSPH_MAT_RIGID_IMAGE ((int32_t)1 << 30)

/* Whether a boundary kind makes mirror ghosts: the symmetry plane and the rigid wall. */
static inline int csph_boundary_mirrors(int kind) { return kind == CSPH_BC_SYMMETRY || kind == CSPH_BC_RIGID; }

/* The ghosts of the real and imported particles (the first sim->nimport ghosts, copies of other
 * ranks' particles with src = their own index) near walls and periodic ends, from x_ref/h_ref,
 * after the imports: sets sim->ng (their storage is sized by the caller). */
int csph_boundary_ghosts(struct csph_sim *sim);
/* Copy the fields of the halo groups `what` (fields.def) from the owners into the boundary ghosts
 * (the imports must hold them already). */
void csph_boundary_fill(struct csph_sim *sim, int what);
/* The canonical order key of particle or ghost b: 128 times its global id plus the code of its
 * image (0 for the particle itself, real or imported). Ids and images are the same whichever rank
 * holds a particle, so lists sorted by it do not depend on the split (comm.h). */
int64_t csph_boundary_key(const struct csph_sim *sim, int64_t b);
/* Bring real particles that left a periodic box back into it. */
void csph_boundary_wrap(struct csph_sim *sim);

#endif /* CSPH_BOUNDARIES_H */
