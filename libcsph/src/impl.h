/* impl.h - private structures and internal prototypes of libcsph. */
#ifndef CSPH_IMPL_H
#define CSPH_IMPL_H

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include "csph.h"

/* Field ids, generated from the registry. */
enum csph_field_id {
#define CSPH_FIELD(id, name, shape, type, access, need, units, doc) CSPH_F_##id,
#include "fields.def"
#undef CSPH_FIELD
  CSPH_NFIELDS
};

/* Scheme features that decide which fields exist (the "need" column of fields.def). */
enum {
  CSPH_NEED_ALWAYS = 1,
  CSPH_NEED_RK2 = 2,
  CSPH_NEED_TKC = 4,
  CSPH_NEED_MUSCL = 8,
  CSPH_NEED_STRENGTH = 16,
  CSPH_NEED_STRENGTH_RK2 = 32,  /* strength together with RK2 (stage copy of S) */
  CSPH_NEED_STRENGTH_MUSCL = 64, /* strength together with MUSCL (gradient of S) */
  CSPH_NEED_ARTSTRESS = 128      /* strength with the artificial stress on (its tensor R) */
};

/* Compile-time term mask of the pair loops (DESIGN section 5). */
enum {
  CSPH_T_MUSCL = 1,    /* limited linear reconstruction to the contact point (METHOD 4) */
  CSPH_T_VANLEER = 2,  /* van Leer limiter instead of minmod (only with MUSCL) */
  CSPH_T_TKC = 4,      /* total kernel correction, C in continuity, C2 in tractions (METHOD 5) */
  CSPH_T_WENDLAND = 8, /* Wendland C2 kernel instead of the cubic spline (METHOD 2.1) */
  CSPH_T_STRENGTH = 16, /* deviatoric stress, shear impedances, velocity gradient (METHOD 3.2-3.6) */
  CSPH_T_CONTACT = 32,  /* open interfaces between materials (only with STRENGTH, docs/theory/contact.md) */
  CSPH_T_ARTSTRESS = 64, /* Monaghan's artificial stress (only with STRENGTH, docs/theory/artificial-stress.md) */
  CSPH_T_SHOCKLIM = 128, /* minmod for the normal velocity of approaching pairs (only with VANLEER, without
                            STRENGTH; docs/theory/sod-oscillation.md) */
  CSPH_T_CONDUCT = 256,  /* artificial heat conduction (Price 2008; only without STRENGTH) */
  CSPH_T_ALL = 511
};

#define CSPH_KAPPA 2.0 /* kernel support radius in units of h */

struct csph_ctx {
  char msg[1024];
  int nthreads; /* 0: OpenMP runtime default */
};

/* One ghost particle: a copy of real particle src transformed per axis. */
enum { CSPH_GOP_NONE = 0, CSPH_GOP_SHIFT_UP = 1, CSPH_GOP_SHIFT_DOWN = 2,
       CSPH_GOP_MIRROR_LO = 3, CSPH_GOP_MIRROR_HI = 4 };
typedef struct csph_ghost {
  int32_t src;
  int8_t op[3];
} csph_ghost;

struct csph_sim {
  csph_ctx *ctx;
  csph_config cfg;
  int dim;
  int terms;  /* CSPH_T_* mask of this scheme */
  int need;   /* CSPH_NEED_* mask of this scheme */

  csph_material *mats;
  int nmat;

  int64_t n;       /* real particles */
  int64_t ng;      /* ghost particles, stored at indices n .. n+ng-1 */
  int64_t cap;     /* capacity of every field row (real + ghost) */
  int64_t stride;  /* distance between component rows, >= cap */
  void *field[CSPH_NFIELDS];
  void *block[CSPH_NFIELDS]; /* allocation behind field[] */
  uint64_t generation;
  int initialized;

  csph_ghost *ghost;
  int64_t ghost_cap;

  /* neighbour lists (CSR over real particles; entries index real or ghost particles) */
  int64_t *nb_start;
  int64_t nb_start_cap;
  int32_t *nb_list;
  int64_t nb_cap;
  /* scratch of the cell list and of the reordering */
  int64_t *cell_start;
  int64_t ncell_cap;
  int32_t *cell_item;
  int64_t *cell_of;
  int64_t item_cap, cell_of_cap;
  double *cell_hmax; /* largest reference h per cell of the neighbour search */
  int64_t cell_hmax_cap;
  double *cand;      /* per-thread candidate buffers of the neighbour search */
  int64_t cand_cap;
  void *scratch;
  int64_t scratch_cap;

  /* clock */
  double t;
  int64_t step;
  double dt_prev; /* last step before shortening to an end time (growth limit reference) */
  double dt_last; /* last step actually taken */
  int64_t rebuilds;
  int dt_limit;
  int64_t dt_pid;
};

/* ---- errors (ctx.c) */
int csph_error(csph_ctx *ctx, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
void csph_clear_error(csph_ctx *ctx);
int csph_threads(const csph_ctx *ctx);
int csph_thread_id(void); /* 0 .. threads-1 inside a parallel region */
int csph_thread_count(void); /* threads of the enclosing parallel region (1 outside) */
int csph_team(const csph_ctx *ctx, int64_t work); /* threads for a loop over work items */

#define CSPH_CHECK_HANDLE(h)                                                   \
  do {                                                                         \
    if (!(h)) return CSPH_ERR_ARG;                                             \
  } while (0)
#define CSPH_CALL(expr)                                                        \
  do {                                                                         \
    int csph_rc_ = (expr);                                                     \
    if (csph_rc_ != CSPH_OK) return csph_rc_;                                  \
  } while (0)

/* ---- fields (fields.c) */
int csph_fields_ncomp(const csph_sim *sim, int field);
int csph_fields_type(int field);
int csph_fields_access(int field);
int csph_fields_allocated(const csph_sim *sim, int field);
size_t csph_fields_elem_size(int field);
/* (Re)allocate every needed field to hold cap particles, keeping the first keep ones. */
int csph_fields_reserve(csph_sim *sim, int64_t cap, int64_t keep);
void csph_fields_free(csph_sim *sim);
/* Reorder real particles: new index i holds old index perm[i]. */
int csph_fields_permute(csph_sim *sim, const int64_t *perm);

#define CSPH_R(sim, id) ((double *)(sim)->field[CSPH_F_##id])
#define CSPH_I32(sim, id) ((int32_t *)(sim)->field[CSPH_F_##id])
#define CSPH_I64(sim, id) ((int64_t *)(sim)->field[CSPH_F_##id])

/* ---- smoothing length (METHOD 2.3) */
/* h = k_h (m/rho)^(1/d): the d-th root by sqrt and cbrt, several times cheaper than pow */
static inline double csph_smoothing_length(double k_h, double volume, int dim) {
  return k_h * (dim == 1 ? volume : (dim == 2 ? sqrt(volume) : cbrt(volume)));
}

/* ---- memory (memory.c) */
int csph_grow(csph_ctx *ctx, void **p, int64_t *cap, int64_t need, size_t elem, const char *what);
void csph_copy_parallel(const csph_ctx *ctx, void *dst, const void *src, size_t bytes);

/* ---- equation of state (eos.c) */
/* What is wrong with (rho, x) as the initial state of a particle of material m, x being its e or p
 * (energy_from, csph_init_energy): NULL if nothing, else the rule it breaks ("is not finite"), the
 * field at fault ("rho", "e", "p") in *field. */
const char *csph_eos_state_problem(const csph_material *m, int energy_from, double rho, double x, const char **field);
#if defined(__GNUC__)
#define CSPH_NOINLINE __attribute__((noinline))
#else
#define CSPH_NOINLINE
#endif
/* The EOS outputs of particle i from its rho and e: p, c_s and, where the arrays exist (strength),
 * C^l = sqrt(c_b^2 + 4G/(3 rho)) and C^t = sqrt(G/rho) (METHOD 1.6); 0 when p, c_s or e is not
 * finite (the floors would hide a NaN). */
int csph_eos_store(const csph_material *m, double rho, double e, int64_t i, double *p, double *cs, double *cl,
                   double *ct);
/* The EOS outputs (p, c_s, C^l, C^t) of particles [0, n) from rho and e, at init and resume (every
 * step derives them with the state); returns the first particle where they are not finite, or -1 */
int64_t csph_eos_update(csph_sim *sim);

/* ---- ghosts and halos (comm.h / ghosts.c) */
#include "comm.h"

/* ---- neighbours (neighbors.c) */
/* Rebuild lists if particles moved (or, within lookahead seconds, may move) more than the skin
 * allows; allow_sort: reorder along cells when rebuilding. */
int csph_neighbors_refresh(csph_sim *sim, int allow_sort, double lookahead);
int csph_neighbors_build(csph_sim *sim, int sort);
/* Lists (and ghosts) from the stored reference positions x_ref, h_ref, without reordering. */
int csph_neighbors_rebuild_lists(csph_sim *sim);
/* CSPH_ERR_INPUT if two particles (or a particle and its mirror) coincide. */
int csph_neighbors_check_overlap(csph_sim *sim);
/* First real particle of part t of `parts` contiguous parts with about equal pair-loop work,
 * a particle's work being its list length plus CSPH_PARTICLE_WORK (its own loads, stores and
 * lane sums, in list entries); 0 for t = 0, n for t = parts. */
#define CSPH_PARTICLE_WORK 4
int64_t csph_pair_split(const csph_sim *sim, int t, int parts);

/* ---- right-hand side (step.c), pair loops (flux_*.c), pre-pass (pass_gradient.c) */
int csph_rhs(csph_sim *sim);
/* CSPH_ERR_PHYSICS naming particle i (index), its position, the quantity and the pass. */
int csph_guard_error(csph_sim *sim, int64_t i, const char *what, const char *where);
typedef void (*csph_flux_fn)(csph_sim *sim);
csph_flux_fn csph_flux_select(int dim, int terms);
void csph_flux_generic(csph_sim *sim, int terms);
void csph_gradient_pass(csph_sim *sim);
/* strength (pass_strength.c): Jaumann rate of S, and the radial return after a stage */
void csph_strength_rates(csph_sim *sim);
void csph_strength_return(csph_sim *sim, int final);
/* artificial stress tensor R of every real and ghost particle from its p and S (after the halo) */
void csph_artificial_stress(csph_sim *sim);


#endif /* CSPH_IMPL_H */
