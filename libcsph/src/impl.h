/* impl.h - private structures and internal prototypes of libcsph. */
#ifndef CSPH_IMPL_H
#define CSPH_IMPL_H

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include "cbrt.h"
#include "csph.h"
#include "errors.h"

/* The rate column of fields.def: NONE, RATE(F) for a field evolved by dq/dt = F, or AVERAGED for
 * a field a stage changes by increments of its own (the plastic strain of the radial return): no
 * rate, but Heun's average q = (q0 + q1)/2 like the rest of the state. An evolved or averaged
 * field has an RK2 stage copy, generated after the listed fields with CSPH_IF_EVOLVED. */
#define CSPH_RATE_OF_NONE (-1)
#define CSPH_RATE_OF_AVERAGED (-2)
#define CSPH_RATE_OF_RATE(f) CSPH_F_##f
#define CSPH_IF_EVOLVED_NONE(...)
#define CSPH_IF_EVOLVED_AVERAGED(...) __VA_ARGS__
#define CSPH_IF_EVOLVED_RATE(f) CSPH_EXPAND
#define CSPH_EXPAND(...) __VA_ARGS__

/* Field ids, generated from the registry: the listed fields, then the stage copies. */
enum csph_field_id {
#define CSPH_FIELD(id, name, shape, type, access, need, rate, halo, check, units, doc) CSPH_F_##id,
#include "fields.def"
#undef CSPH_FIELD
#define CSPH_FIELD(id, name, shape, type, access, need, rate, halo, check, units, doc) \
  CSPH_IF_EVOLVED_##rate(CSPH_F_##id##0, )
#include "fields.def"
#undef CSPH_FIELD
  CSPH_NFIELDS
};

/* Scheme features that decide which fields exist (the "need" column of fields.def). */
enum {
  CSPH_NEED_ALWAYS = 1,
  CSPH_NEED_RK2 = 2, /* the RK2 integrator (stage copies) */
  CSPH_NEED_TKC = 4,
  CSPH_NEED_MUSCL = 8,
  CSPH_NEED_STRENGTH = 16,
  CSPH_NEED_STRENGTH_MUSCL = 32, /* strength together with MUSCL (gradient of S) */
  CSPH_NEED_ARTSTRESS = 64,      /* strength with the artificial stress on (its tensor R) */
  CSPH_NEED_STRENGTH_RZ = 128,   /* strength in the axisymmetric geometry (the hoop strain rate) */
  CSPH_NEED_VISC = 256,          /* the physical viscosity (the velocity gradient, METHOD 6.1) */
  CSPH_NEED_VISCCTL = 512,       /* its control (the Shepard sum of the free-surface test, METHOD 6.3) */
  CSPH_NEED_VISC_WALLS = 1024,   /* prescribed particles with the viscosity or a frictionless body (wall_n) */
  CSPH_NEED_VISC_RZ = 2048,      /* the viscosity in the axisymmetric geometry (the hoop rate U^r / r) */
  CSPH_NEED_TWOSHOCK_MUSCL = 4096 /* the two-shock solver with MUSCL (the neighbours' pressure range) */
};

/* When a field is checked for finiteness (the "check" column of fields.def). */
enum { CSPH_CHECK_NONE = 0, CSPH_CHECK_STATE = 1, CSPH_CHECK_RATE = 2 };

#include "terms.h" /* the term masks of the pair loops (CSPH_T_*) */

#define CSPH_KAPPA 2.0 /* kernel support radius in units of h */

struct csph_comm; /* the communicator of a context (comm_mpi.c); NULL: one rank, no MPI */
struct csph_exchange; /* a simulation's halo and migration plan with other ranks (comm_mpi.c) */

struct csph_ctx {
  char msg[1024];
  int nthreads; /* 0: OpenMP runtime default */
  struct csph_comm *comm;
  int isa;      /* instruction-set clone of the pair loops (isa.c); -1: auto, not yet resolved */
};

struct csph_ghost; /* one ghost: its owner and transform (boundaries.h) */

struct csph_sim {
  csph_ctx *ctx;
  csph_config cfg;
  int dim;
  int terms;  /* CSPH_T_* mask of this scheme */
  int need;   /* CSPH_NEED_* mask of this scheme */

  csph_material *mats;
  double *shock_slopes; /* alpha, beta of csph_eos_shock_slopes per material, for the two-shock solver */
  double *viscosity;    /* the dynamic viscosity of each material (METHOD 6.1), for the pair loops */
  double *p_lowest;     /* csph_eos_p_lowest per material, for the MUSCL face pressures' bound */
  int32_t *prescribed;  /* 1 for each material with prescribed motion, else 0, for the pair loops */
  int nmat;

  int64_t n;       /* real particles */
  int64_t ng;      /* ghost particles, stored at indices n .. n+ng-1 */
  int64_t cap;     /* capacity of every field row (real + ghost) */
  int64_t stride;  /* distance between component rows, >= cap */
  void *field[CSPH_NFIELDS];
  void *block[CSPH_NFIELDS]; /* allocation behind field[] */
  uint64_t generation;
  int initialized;
  int written; /* a writable field was handed out since the last advance (csph_apply_writes) */
  int64_t next_id; /* global id of the next added particle; 0: not yet known (parts.c) */
  int64_t index_base; /* the global index of this rank's particle 0 (init: its id to be) */

  struct csph_ghost *ghost;
  int64_t ghost_cap;
  int64_t nimport; /* the first ghosts: copies of other ranks' particles, before the boundary images */
  struct csph_exchange *exchange;

  /* neighbour lists (CSR over real particles; entries index real or ghost particles) */
  int lists_stale; /* particles were added or removed since the lists were built */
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
  double *cand;      /* x_ref and h_ref in the cell order of the neighbour search */
  int64_t cand_cap;
  void *scratch;       /* shared by uses of different element types: */
  int64_t scratch_cap; /* its capacity in bytes (csph_grow with elem 1) */

  /* clock */
  /* t, step, dt_prev (the last step before shortening to an end time: the growth limit's
   * reference), rebuilds, and the last step actually taken: dt_last, what limited it, the particle */
  csph_clock clock;
};

/* ---- threads (ctx.c) */
int csph_threads(const csph_ctx *ctx);
int csph_thread_id(void); /* 0 .. threads-1 inside a parallel region */
int csph_thread_count(void); /* threads of the enclosing parallel region (1 outside) */
int csph_team(const csph_ctx *ctx, int64_t work); /* threads for a loop over work items */

/* ---- fields (fields.c) */
/* The features of the simulation's scheme (CSPH_NEED_*), from its terms and integrator. */
int csph_fields_need(const csph_sim *sim);
int csph_fields_ncomp(const csph_sim *sim, int field);
int csph_fields_type(int field);
int csph_fields_access(int field);
int csph_fields_allocated(const csph_sim *sim, int field);
/* 1 if a caller may write the field now (csph_field_info.writable). */
int csph_fields_writable(const csph_sim *sim, int field);
size_t csph_fields_elem_size(int field);
/* The field holding dq/dt of an evolved field q, and its RK2 stage copy; -1 if not evolved. */
int csph_fields_rate(int field);
int csph_fields_stage(int field);
/* The CSPH_HALO_* group that copies the field into the ghosts (0: none). */
int csph_fields_halo(int field);
/* How a wall mirror transforms component comp: bit k set if a reflection of axis k flips its
 * sign (a product of R factors, METHOD 9.2), or CSPH_MIRROR_POINT for a position. */
#define CSPH_MIRROR_POINT 8
unsigned csph_fields_mirror(const csph_sim *sim, int field, int comp);
/* The first real particle with a non-finite value in a field checked at `check` (CSPH_CHECK_*),
 * or -1; *field and *comp are the first such field (registry order) and component there. */
int64_t csph_fields_first_bad(const csph_sim *sim, int check, int *field, int *comp);
/* Bytes that csph_fields_reserve allocates for cap particles of sim's scheme (sim->need). */
int64_t csph_fields_bytes(const csph_sim *sim, int64_t cap);
/* (Re)allocate every needed field to hold cap particles, keeping the first keep ones. */
int csph_fields_reserve(csph_sim *sim, int64_t cap, int64_t keep);
void csph_fields_free(csph_sim *sim);
/* Reorder real particles: new index i holds old index perm[i] (i < n, the new count). */
int csph_fields_permute(csph_sim *sim, const int64_t *perm);

/* ---- adding and removing particles (parts.c) */
/* Drop every particle and allocate the fields of the current scheme for n zeroed ones. */
int csph_parts_reset(csph_sim *sim, int64_t n);
/* Append count particles with every field zero at indices *first .. *first + count - 1; once the
 * simulation is initialised they get fresh global ids. */
int csph_parts_add(csph_sim *sim, int64_t count, int64_t *first);
/* Keep the particles i with keep[i] != 0, in their order. */
int csph_parts_remove(csph_sim *sim, const uint8_t *keep);

#define CSPH_R(sim, id) ((double *)(sim)->field[CSPH_F_##id])
#define CSPH_I32(sim, id) ((int32_t *)(sim)->field[CSPH_F_##id])
#define CSPH_I64(sim, id) ((int64_t *)(sim)->field[CSPH_F_##id])

/* ---- smoothing length (METHOD 2.3) */
/* h = k_h (m/rho)^(1/d): the d-th root by sqrt and csph_cbrt (cbrt.h: a quarter of libm's cbrt's
 * instructions, to within one ulp as it), several times cheaper than pow */
static inline double csph_smoothing_length(double k_h, double volume, int dim) {
  return k_h * (dim == 1 ? volume : (dim == 2 ? sqrt(volume) : csph_cbrt(volume)));
}

/* ---- geometry */
/* The number of coordinates of a geometry: 1, 2, 3, and 2 for the axisymmetric (r, z) one. */
static inline int csph_geometry_dim(int geometry) { return geometry == CSPH_GEOM_RZ ? 2 : geometry; }

/* The axisymmetric measure of a particle (METHOD 7.1, 7.5): its meridional area
 * A = m / (2 pi r rho), m the full ring mass, with r floored at CSPH_RZ_R_MIN h so that a particle
 * on the axis has a finite area (METHOD 7.5 item 2; h is h_ref, integrate.c). The pair loop takes 1/r of a particle back
 * from A (flux_loop.inc), so the floor is the same number in the area and in the weights. */
#define CSPH_RZ_R_MIN 0.25
#define CSPH_TWO_PI 6.283185307179586
static inline double csph_rz_area(double m, double rho, double r, double h) {
  const double r_abs = fabs(r), r_min = CSPH_RZ_R_MIN * h;
  return m / (CSPH_TWO_PI * rho * (r_abs > r_min ? r_abs : r_min));
}

/* ---- memory (memory.c) */
int csph_grow(csph_ctx *ctx, void **p, int64_t *cap, int64_t need, size_t elem, const char *what);
void csph_copy_parallel(const csph_ctx *ctx, void *dst, const void *src, size_t bytes);

/* ---- the derived state (integrate.c) */
/* The per-particle outputs of the state that the pair loops read, for particles [0, n): the EOS
 * outputs, the volume m/rho and the impedances (integrate.c); at init and resume (every step derives
 * them with the state). Returns the first particle where they are not finite, or -1. */
int64_t csph_state_outputs(csph_sim *sim);

/* ---- validation of particle data (init.c) and of fields written after init (writes.c) */
/* CSPH_ERR_INPUT "particle <id>: field 'name'[comp] = value rule" (comp < 0: a scalar); the id is
 * the global one once the simulation is initialised, the index before. */
int csph_bad_real(csph_sim *sim, int64_t i, const char *field, int comp, double value, const char *rule);
/* Magnitudes of the particle data where a product or quotient of two stays finite (scales.c): m,
 * rho, h and h^(d+1) within [2^-511, 2^511], p, e and v below 2^511 (checked before the sound floors
 * are resolved); the EOS outputs finite, cs and the impedance Z below 2^511 (once the particles are
 * sorted). CSPH_ERR_INPUT naming the particle and the field (of p and e the given one first). */
int csph_check_input_scales(csph_sim *sim, int energy_from);
int csph_check_output_scales(csph_sim *sim);
/* Periodic images must not wrap around twice: CSPH_ERR_INPUT if a box is shorter than twice the reach. */
int csph_check_periodic_extent(csph_sim *sim);
/* Before a step after a writable field was handed out: validate the fields a caller may write,
 * take a written e (E = e + v^2/2 where e or v changed) and derive the EOS outputs from them. */
int csph_apply_writes(csph_sim *sim);

/* ---- the admissible energy of solids (admissible.c, eos.h csph_solid_e_lowest), in scenes with strength */
/* The floors e_floor of the linear-EOS particles from their initial state (init; -inf for other EOS). */
int csph_energy_floors(csph_sim *sim);
/* Particle i's lowest admissible internal energy (without strength only a gas's, csph_gas_e_lowest), the first particle below its
 * own or -1, and the error naming particle i, its material, e and that bound: status CSPH_ERR_INPUT for
 * written fields, CSPH_ERR_PHYSICS in a step (its number, time and `where`). */
double csph_energy_lowest(const csph_sim *sim, int64_t i);
int64_t csph_first_inadmissible(const csph_sim *sim);
int csph_energy_error(csph_sim *sim, int64_t i, int status, const char *where);

/* ---- walls (boundaries.c) */
/* Reflect real particles that crossed a wall (position and normal velocity). */
void csph_boundary_reflect(csph_sim *sim);

/* ---- prescribed particles (prescribed.c) */
int csph_prescribed_any(const csph_sim *sim);         /* a material has prescribed motion */
int csph_prescribed(const csph_sim *sim, int64_t i);  /* particle i is prescribed */
double csph_prescribed_rates(csph_sim *sim);          /* their pairs' power on the others; their rates zeroed */

/* ---- neighbours (neighbors.c) */
/* Rebuild lists if particles moved (or, within lookahead seconds, may move) more than the skin
 * allows; allow_sort: reorder along cells when rebuilding. */
int csph_neighbors_refresh(csph_sim *sim, int allow_sort, double lookahead);
int csph_neighbors_build(csph_sim *sim, int sort);
/* Lists (and ghosts) from the stored reference positions x_ref, h_ref, without reordering. */
int csph_neighbors_rebuild_lists(csph_sim *sim);
/* Positions must resolve the smoothing length: |x_k| < 2^32 h keeps the spacing of doubles there
 * below 2^-20 h (1e-6 h). Beyond it a particle's steps round away, and the cell grid of the
 * neighbour search cannot cover the scene (a particle at x = 1e18, or one flying off at 1e150 m/s,
 * made the cell count overflow). status (CSPH_ERR_INPUT at init, CSPH_ERR_PHYSICS in a step, whose
 * number and time the message then gives) names the first particle beyond, its axis and h. */
#define CSPH_POSITION_RANGE 4294967296.0 /* 2^32 */
int csph_neighbors_check_resolution(csph_sim *sim, int status);
/* CSPH_ERR_INPUT if two particles (or a particle and its mirror) coincide. */
int csph_neighbors_check_overlap(csph_sim *sim);
/* First real particle of part t of `parts` contiguous parts with about equal pair-loop work,
 * a particle's work being its list length plus CSPH_PARTICLE_WORK (its own loads, stores and
 * lane sums, in list entries); 0 for t = 0, n for t = parts. */
#define CSPH_PARTICLE_WORK 4
int64_t csph_pair_split(const csph_sim *sim, int t, int parts);
/* Whether the lists are those of the current real particles (none since an add or remove). */
static inline int csph_lists_current(const csph_sim *sim) { return !sim->lists_stale && sim->nb_start != NULL; }

/* ---- right-hand side (step.c), pair loops and pre-pass (flux_*.c, flux_dispatch.c) */
int csph_rhs(csph_sim *sim);
/* CSPH_ERR_PHYSICS naming particle i (index), its position, the quantity and the pass; of
 * component comp of a field, by the field's description, name and value. */
int csph_guard_error(csph_sim *sim, int64_t i, const char *what, const char *where);
int csph_guard_field(csph_sim *sim, int64_t i, int field, int comp, const char *where);
/* The term mask of a scheme and its materials; CSPH_ERR_UNSUPPORTED naming the terms that cannot be
 * combined (terms.c). */
int csph_terms_of(csph_ctx *ctx, const csph_config *cfg, const csph_material *mats, int nmat, int *terms);
/* A pair loop or gradient pre-pass; a compiled variant ignores terms, the generic loop reads it. */
typedef void (*csph_pair_loop)(csph_sim *sim, int terms);
typedef struct { int terms; csph_pair_loop fn; } csph_loop_entry; /* a compiled variant and its mask */
/* The loop of an instruction-set clone (isa.c: 0 the first, csph_isa_count), geometry and term
 * mask: the compiled variant (*compiled = 1), else the generic loop (*compiled = 0); NULL for a
 * clone or geometry without loops (flux_dispatch.c). compiled may be NULL. */
csph_pair_loop csph_flux_loop(int isa, int geometry, int terms, int *compiled);
csph_pair_loop csph_gradient_loop(int isa, int geometry, int terms, int *compiled);
/* The generic pair loop of a clone and sim's geometry with the given mask (the reference of the
 * variant test). */
void csph_flux_generic(int isa, csph_sim *sim, int terms);
/* Instruction-set clones (isa.c): how many this build has, the name of clone i, whether this CPU
 * runs it, and the clone of ctx, resolved ("auto": CSPH_ISA, else the widest the CPU runs);
 * CSPH_ERR_UNSUPPORTED for an unknown clone or one the CPU lacks. */
int csph_isa_count(void);
const char *csph_isa_name(int isa);
int csph_isa_runs(int isa);
int csph_isa_resolve(csph_ctx *ctx);
/* strength (pass_strength.c): Jaumann rate of S, and the radial return after a stage */
void csph_strength_rates(csph_sim *sim);
void csph_strength_return(csph_sim *sim);
/* artificial stress tensor R of every real and ghost particle from its p and S (after the halo) */
void csph_artificial_stress(csph_sim *sim);


#endif /* CSPH_IMPL_H */
