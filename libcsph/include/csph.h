/*
 * csph.h - the public C API of libcsph, a contact SPH (CSPH) library.
 *
 * This is the only header an embedding code includes. Conventions:
 *  - every function returns an int status: CSPH_OK (0) or a negative CSPH_ERR_* code;
 *    the human-readable message of the last failure is kept in the context
 *    (csph_ctx_last_error) and names the particle, field and value where it can;
 *  - objects are opaque handles created with csph_<object>_create(&h) and released with
 *    csph_<object>_destroy(&h), which sets the handle to NULL;
 *  - the library never calls exit/abort and never prints;
 *  - all quantities are SI (or any consistent unit system); stress is positive in tension,
 *    pressure positive in compression (METHOD section 0.2).
 *  - "METHOD x.y" in comments refers to section x.y of docs/theory/method.md.
 */
#ifndef CSPH_H
#define CSPH_H

#include <stddef.h>
#include <stdint.h>

#include "csph_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- status codes */
enum {
  CSPH_OK = 0,
  CSPH_ERR_ARG = -1,         /* invalid argument: NULL handle, bad size, out-of-range parameter */
  CSPH_ERR_NOMEM = -2,       /* allocation failed */
  CSPH_ERR_STATE = -3,       /* call not allowed in the current state (e.g. step before init) */
  CSPH_ERR_INPUT = -4,       /* bad particle data (NaN, non-positive mass, overlap, ...) */
  CSPH_ERR_PHYSICS = -5,     /* run-time guard tripped (NaN, density/pressure out of range, dt floor) */
  CSPH_ERR_NOTFOUND = -6,    /* unknown field or material name/id */
  CSPH_ERR_UNSUPPORTED = -7  /* option not available in this build or geometry */
};

/* ---------------------------------------------------------------- context */
typedef struct csph_ctx csph_ctx;

/** Create a context (error state, thread count). */
CSPH_API int csph_ctx_create(csph_ctx **ctx);
/** Destroy a context created by csph_ctx_create; sets *ctx to NULL. NULL is accepted. */
CSPH_API int csph_ctx_destroy(csph_ctx **ctx);
/** Message of the last failed call on this context ("" if none). Never NULL. */
CSPH_API const char *csph_ctx_last_error(const csph_ctx *ctx);
/** Number of OpenMP threads used by loops of simulations in this context (0 = runtime default). */
CSPH_API int csph_ctx_set_threads(csph_ctx *ctx, int nthreads);
/** Threads that loops will actually use. */
CSPH_API int csph_ctx_get_threads(const csph_ctx *ctx, int *nthreads);
/** Create a context whose simulations are split over the ranks of an MPI communicator, given by
 *  its Fortran handle (MPI_Fint: MPI_Comm_c2f(comm) in C, comm.py2f() in mpi4py), so that this
 *  header needs no mpi.h. The communicator is duplicated (csph_ctx_destroy frees the copy). Every
 *  rank owns the particles of its region: csph_sim_resize and the field views are the rank's own,
 *  and every call on a simulation of the context is collective (all ranks make it, in the same
 *  order; docs/parallel.md). CSPH_ERR_UNSUPPORTED in a build without MPI. */
CSPH_API int csph_ctx_create_mpi(csph_ctx **ctx, int comm);
/** This rank and the number of ranks of the context (0 and 1 for a context without a communicator). */
CSPH_API int csph_ctx_ranks(const csph_ctx *ctx, int *rank, int *size);
/** What this rank of a split run spent on communication (docs/parallel.md), zeros without a
 *  communicator or on one rank, and the work it owns. Not collective. */
typedef struct csph_comm_stats {
  double seconds;     /**< wall time in the exchanges and reductions of the context since its creation
                           (packing and waiting for the slowest rank included) */
  int64_t bytes_sent; /**< bytes this rank sent to the others (halo and migration) since then */
  int64_t imports;    /**< other ranks' particles in this simulation's halo, from its last neighbour build */
  int64_t pairs;      /**< entries of this rank's neighbour lists (its particles' pairs) from the last build,
                           with or without a communicator; 0 before the first build and after an add or remove */
} csph_comm_stats;
/** Instruction-set clone of the pair loops of simulations in this context: "auto" (the default:
 * the CSPH_ISA environment variable if it is set, else the widest clone this CPU runs), or a
 * clone of this build: "generic" (x86-64 baseline, no FMA: the reference arithmetic), "v3"
 * (AVX2 + FMA), "v4" (AVX-512 + FMA), or "native" in a -Dnative build. FMA rounds a*b+c once, so
 * clones with and without it agree to rounding, not bit for bit; a given clone gives the same bits
 * on any thread count (docs/architecture.md, "Instruction-set clones"). CSPH_ERR_UNSUPPORTED for a
 * name that is not a clone of this build or a clone this CPU cannot run. */
CSPH_API int csph_ctx_set_isa(csph_ctx *ctx, const char *name);
/** Name of the clone the pair loops of ctx run (static string), resolving "auto" as above. */
CSPH_API int csph_ctx_get_isa(csph_ctx *ctx, const char **name);
/** Space-separated names of the clones of this build that this CPU runs, e.g. "generic v3 v4". */
CSPH_API int csph_isa_clones(char *buf, size_t len);
/** Build description: version, OpenMP, MPI, precision, optimisation level, sanitizers,
 *  dispatch, compiler flags. Static string. */
CSPH_API const char *csph_build_info(void);
/** Text for a status code. Static string. */
CSPH_API const char *csph_status_name(int status);

/* ---------------------------------------------------------------- scheme and scene settings */
/* CSPH_GEOM_RZ: axisymmetric (r, z), two coordinates (METHOD 7, docs/theory/axisymmetric.md): each
 * particle is a ring and its mass m the full ring's, 2 pi r rho A with A its area in the (r, z)
 * plane; the field vol holds A. Axis 0 is r, starting at the axis r = 0 (bc_lo[0] symmetry,
 * box_lo[0] = 0: mirror ghosts); gas, stiffened gas and strength (the hoop deviator S_tt is the
 * zz component of S, METHOD 7.4), heat conduction; physical viscosity is refused with
 * CSPH_ERR_UNSUPPORTED. */
enum csph_geometry { CSPH_GEOM_1D = 1, CSPH_GEOM_2D = 2, CSPH_GEOM_3D = 3, CSPH_GEOM_RZ = 4 };
enum csph_kernel { CSPH_KERNEL_CUBIC = 0, CSPH_KERNEL_WENDLAND_C2 = 1 };
enum csph_integrator { CSPH_INT_EULER = 0, CSPH_INT_RK2 = 1 };
/* Domain boundaries (docs/boundaries.md). CSPH_BC_SYMMETRY: a symmetry plane, mirror ghosts that carry
 * tension (free slip); CSPH_BC_RIGID: a rigid free-slip wall that pushes but never pulls, so a body
 * can rebound from it (mirror ghosts whose tensile pairs exchange nothing, in scenes with strength;
 * in fluid scenes it is the symmetry plane). CSPH_BC_WALL: the old name of CSPH_BC_SYMMETRY (the
 * choice name "wall" is accepted for "symmetry"). */
enum csph_boundary { CSPH_BC_FREE = 0, CSPH_BC_SYMMETRY = 1, CSPH_BC_PERIODIC = 2, CSPH_BC_RIGID = 3,
                     CSPH_BC_WALL = CSPH_BC_SYMMETRY };
enum csph_reconstruction { CSPH_RECON_NONE = 0, CSPH_RECON_MUSCL = 1 };
/* CSPH_LIM_VANLEER_SHOCK: van Leer, but minmod for the normal velocity of approaching pairs (u_a.n > u_b.n,
 * the compressive side of a shock), fluid scenes only (docs/theory/sod-oscillation.md) */
enum csph_limiter { CSPH_LIM_MINMOD = 0, CSPH_LIM_VANLEER = 1, CSPH_LIM_VANLEER_SHOCK = 2 };
/* The limiter of the pairs of a scene with strength in which a particle has yielded (eps_p > 0):
 * the limiter setting's (CSPH_PLIM_SAME), or minmod, van Leer, MC or superbee there
 * (docs/theory/bending.md, "The limiter of yielded pairs"). */
enum csph_plastic_limiter { CSPH_PLIM_SAME = 0, CSPH_PLIM_MINMOD = 1, CSPH_PLIM_VANLEER = 2, CSPH_PLIM_MC = 3,
                            CSPH_PLIM_SUPERBEE = 4 };
/* The components of a yielded pair that take the plastic_limiter: all, or only the tangential ones
 * (the shear traction and the tangential velocity; the normal velocity, pressure and normal traction
 * keep the limiter's). */
enum csph_plastic_parts { CSPH_PPARTS_ALL = 0, CSPH_PPARTS_TANGENTIAL = 1 };
enum csph_correction { CSPH_CORR_NONE = 0, CSPH_CORR_TKC = 1 };
enum csph_hmode { CSPH_H_EVOLVE = 0, CSPH_H_CONSTANT = 1 };
/* Pairs of particles of different materials in a scene with strength: bonded carries tension
 * across the interface; open (default) lets the interface open: a pair whose contact solution
 * is tensile exchanges nothing, as across a free surface (docs/theory/contact.md). */
enum csph_interfaces { CSPH_INTERFACE_BONDED = 0, CSPH_INTERFACE_OPEN = 1 };
/* The contact solver of the pairs: the thesis' acoustic one (impedances rho c, METHOD 3.3) or the
 * two-shock one (the impedances of the shocks the pair drives into its sides, Dukowicz 1985),
 * fluid scenes only (docs/theory/strong-shocks.md). */
enum csph_solver { CSPH_SOLVER_ACOUSTIC = 0, CSPH_SOLVER_TWO_SHOCK = 1 };
/* The pair weight F(q) near r -> 0: the kernel's (it goes to 0 with r), or held at its maximum
 * inside the q of that maximum (2/3 for the cubic spline), so that particles that come close keep
 * pushing each other apart (docs/theory/strong-shocks.md). */
enum csph_kernel_core { CSPH_CORE_NONE = 0, CSPH_CORE_PEAK = 1 };
/* CSPH_COND_APPROACHING: the heat conduction acts only in pairs that do not separate
 * (u_a.n >= u_b.n): in shocks and in the gas at rest of the first step, not in rarefactions nor
 * across a moving contact (docs/theory/strong-shocks.md). */
enum csph_conduction_pairs { CSPH_COND_ALL = 0, CSPH_COND_APPROACHING = 1 };
enum csph_viscosity_control { CSPH_VCTL_OFF = 0, CSPH_VCTL_ON = 1 };

/*
 * The scheme and scene settings, one row a member of csph_config in the struct's order:
 *   CHOICE(member, ncomp, default, eos, doc, names of the values 0, 1, ... in order)
 *   REAL(member, ncomp, lo, hi, flags, default, eos, doc)
 * ncomp 3: one value per axis; default CSPH_ALL(v) or CSPH_BY_DIM(1D, 2D, 3D); flags
 * CSPH_PARAM_LO_OPEN and _HI_OPEN (that end is outside the range) and _AUTO (0 is accepted: the
 * library derives the value, the doc says how); eos is for material tables (0 here). The struct
 * below, csph_config_default, the checks and the access by name (csph_config_set,
 * csph_param_describe) all come from this table: a new setting is a new row (docs/architecture.md).
 */
#define CSPH_CONFIG_SETTINGS(CHOICE, REAL) \
  CHOICE(kernel, 1, CSPH_ALL(CSPH_KERNEL_CUBIC), 0, "smoothing kernel, support 2h (METHOD 2.1)", "cubic", "wendland") \
  CHOICE(integrator, 1, CSPH_ALL(CSPH_INT_RK2), 0, "time integrator: symplectic Euler or SSP-RK2 (METHOD 10.2)", \
              "euler", "rk2") \
  CHOICE(reconstruction, 1, CSPH_ALL(CSPH_RECON_NONE), 0, \
              "states at the contact point: first-order CSPH or limited linear reconstruction (METHOD 4)", "none", \
              "muscl") \
  CHOICE(limiter, 1, CSPH_ALL(CSPH_LIM_VANLEER), 0, \
              "slope limiter of MUSCL; vanleer-shock: minmod for the normal velocity of approaching pairs, fluid " \
              "scenes only (docs/theory/sod-oscillation.md)", \
              "minmod", "vanleer", "vanleer-shock") \
  CHOICE(plastic_limiter, 1, CSPH_ALL(CSPH_PLIM_SAME), 0, \
              "slope limiter of MUSCL in the pairs of a scene with strength where a particle has yielded " \
              "(eps_p > 0): the limiter's (same), or its own (docs/theory/bending.md)", \
              "same", "minmod", "vanleer", "mc", "superbee") \
  CHOICE(plastic_limiter_parts, 1, CSPH_ALL(CSPH_PPARTS_ALL), 0, \
              "the components of a yielded pair that take the plastic_limiter: all, or the tangential ones " \
              "(shear traction and tangential velocity)", \
              "all", "tangential") \
  CHOICE(correction, 1, CSPH_ALL(CSPH_CORR_NONE), 0, "total kernel-gradient correction (METHOD 5)", "none", "tkc") \
  CHOICE(h_mode, 1, CSPH_ALL(CSPH_H_EVOLVE), 0, \
              "smoothing length: h = k_h (m/rho)^(1/d) each step, or fixed at its initial value", "evolve", "constant") \
  CHOICE(interfaces, 1, CSPH_ALL(CSPH_INTERFACE_OPEN), 0, \
              "pairs of two materials in a scene with strength: bonded carries tension, open lets the interface " \
              "open (docs/theory/contact.md)", \
              "bonded", "open") \
  REAL(k_h, 1, 0.8, 3.0, CSPH_PARAM_AUTO, CSPH_ALL(0.0), 0, \
            "smoothing length factor, h = k_h (m/rho)^(1/d) (METHOD 2.3); 0: 1.45 (1D), 1.55 (2D), 1.3 (3D), where the " \
            "lattice first-moment sum is closest to 1 (docs/theory/smoothing-length.md)") \
  REAL(cfl, 1, 0.0, 1.0, CSPH_PARAM_LO_OPEN | CSPH_PARAM_AUTO, CSPH_ALL(0.0), 0, \
            "Courant number (METHOD 10.3); 0: the integrator's, 0.3 (Euler) or 0.5 (RK2)") \
  REAL(dt_growth, 1, 1.0, INFINITY, CSPH_PARAM_HI_OPEN, CSPH_ALL(1.1), 0, \
            "largest ratio dt^{n+1} / dt^n of consecutive time steps") \
  REAL(dt_min, 1, 0.0, INFINITY, CSPH_PARAM_HI_OPEN, CSPH_ALL(0.0), 0, \
            "run-time guard (s): the run stops with CSPH_ERR_PHYSICS when dt falls below it; 0: off") \
  /* 1D lists are short (about 6 entries at k_h 1.45, one block of CSPH_LANES): a wide skin adds no work \
   * to the pair loops there and saves rebuilds; 3D: 0.15, cheaper than 0.1 and 0.25 on the lattice and \
   * on a disordered flow, 2D: 0.25, 0.15 only gains in the flow (docs/performance.md, "Neighbour lists") */ \
  REAL(skin, 1, 0.0, 2.0, CSPH_PARAM_LO_OPEN, CSPH_BY_DIM(1.0, 0.25, 0.15), 0, \
            "neighbour-list skin in units of the pair's h_ab: lists hold the pairs closer than (2 + skin) h_ab") \
  REAL(artificial_stress, 1, 0.0, 5.0, 0, CSPH_ALL(0.0), 0, \
            "Monaghan's artificial stress factor eps in scenes with strength (docs/theory/artificial-stress.md); 0: off") \
  REAL(conduction, 1, 0.0, 2.0, 0, CSPH_ALL(0.0), 0, \
            "artificial heat conduction alpha_u between particles of one material (Price 2008), fluid scenes only; " \
            "0: off") \
  CHOICE(conduction_pairs, 1, CSPH_ALL(CSPH_COND_ALL), 0, \
              "pairs the heat conduction acts in: all, or only those that do not separate (u_a.n >= u_b.n: shocks " \
              "and gas at rest, not rarefactions or moving contacts; docs/theory/strong-shocks.md)", \
              "all", "approaching") \
  CHOICE(solver, 1, CSPH_ALL(CSPH_SOLVER_ACOUSTIC), 0, \
              "contact solver: the acoustic one (impedance rho c, METHOD 3.3) or two-shock (Hugoniot impedances, " \
              "fluid scenes only, docs/theory/strong-shocks.md)", \
              "acoustic", "two-shock") \
  REAL(continuity_blend, 1, 0.0, 1.0, 0, CSPH_ALL(0.0), 0, \
            "share theta of the step from the pair's contact velocity u* to the mean of its face velocities (with " \
            "u*'s pressure term) that the continuity equation takes, at shocks (continuity_blend_mach); needs the " \
            "two-shock solver (docs/theory/strong-shocks.md, the plateau deficit); 0: off") \
  REAL(continuity_blend_mach, 1, 0.0, INFINITY, CSPH_PARAM_HI_OPEN, CSPH_ALL(0.0), 0, \
            "approach Mach number (u_a - u_b).n / ((c_a + c_b)/2) of a pair at which the continuity blend reaches " \
            "continuity_blend; it falls linearly to 0 below (0 in expanding pairs); 0: the blend in every pair") \
  CHOICE(kernel_core, 1, CSPH_ALL(CSPH_CORE_NONE), 0, \
              "pair weight near r -> 0: the kernel's F(q), or F at its maximum inside the q of the maximum (2/3 " \
              "for the cubic spline), so close particles repel (docs/theory/strong-shocks.md)", \
              "none", "peak") \
  CHOICE(viscosity_control, 1, CSPH_ALL(CSPH_VCTL_OFF), 0, \
              "numerical viscosity control (METHOD 6.3): each viscous pair's traction loses the shear part of its " \
              "own solver dissipation, estimated from the smooth particle gradients, so that the effective " \
              "viscosity is the physical one; not in pairs that approach fast, of two materials or near a free " \
              "surface; viscous fluid scenes only (docs/theory/viscosity.md)", \
              "off", "on") \
  REAL(viscosity_control_kappa, 1, 0.0, 2.0, 0, CSPH_ALL(1.0), 0, \
            "kappa_c of METHOD 6.3: the share of the pairs' estimated shear dissipation that the control removes " \
            "(1: all of it; the shear wave then decays at the physical viscosity, docs/theory/viscosity.md)") \
  REAL(background_pressure, 1, 0.0, INFINITY, CSPH_PARAM_HI_OPEN, CSPH_ALL(0.0), 0, \
            "background pressure p_ref that the momentum equation's pair tractions and hoop force take as zero " \
            "(T* + p_ref n~, METHOD 3.5 and 7.2; continuity and energy keep p): a uniform p = p_ref is then at " \
            "rest for any particle arrangement, and the lattice's round-off growth falls with p - p_ref; at most " \
            "the lowest pressure of the flow (below it the pair force is tensile and the lattice unstable; " \
            "docs/theory/axisymmetric.md, 'Round-off growth'); 0: off") \
  CHOICE(bc_lo, 3, CSPH_ALL(CSPH_BC_FREE), 0, "boundary at the lower end of each axis", "free", "symmetry", \
              "periodic", "rigid") \
  CHOICE(bc_hi, 3, CSPH_ALL(CSPH_BC_FREE), 0, "boundary at the upper end of each axis", "free", "symmetry", \
              "periodic", "rigid") \
  REAL(box_lo, 3, -INFINITY, INFINITY, 0, CSPH_ALL(0.0), 0, \
            "lower bound of the domain on each axis (m), used by walls and periodic axes") \
  REAL(box_hi, 3, -INFINITY, INFINITY, 0, CSPH_ALL(0.0), 0, \
            "upper bound of the domain on each axis (m), used by walls and periodic axes") \
  REAL(gravity, 3, -INFINITY, INFINITY, CSPH_PARAM_LO_OPEN | CSPH_PARAM_HI_OPEN, CSPH_ALL(0.0), 0, \
            "body acceleration g (m/s^2, METHOD 1.1)")

#define CSPH_CONFIG_MEMBER_CHOICE(member, ncomp, ...) int member CSPH_CONFIG_AXES_##ncomp;
#define CSPH_CONFIG_MEMBER_REAL(member, ncomp, ...) double member CSPH_CONFIG_AXES_##ncomp;
#define CSPH_CONFIG_AXES_1
#define CSPH_CONFIG_AXES_3 [3]
/** Scheme and scene settings (the rows of CSPH_CONFIG_SETTINGS). Initialise with
 * csph_config_default, then change fields. */
typedef struct csph_config {
  int geometry; /* csph_geometry: 1, 2 or 3 (dimension), CSPH_GEOM_RZ (axisymmetric, 2 coordinates) */
  CSPH_CONFIG_SETTINGS(CSPH_CONFIG_MEMBER_CHOICE, CSPH_CONFIG_MEMBER_REAL)
} csph_config;

/** Fill *cfg with the documented defaults of a geometry (1, 2, 3, or CSPH_GEOM_RZ with those of 2 and
 * bc_lo[0] = CSPH_BC_SYMMETRY, the axis). */
CSPH_API int csph_config_default(csph_config *cfg, int dim);
/**
 * Check every setting against its rule (csph_param_describe) and the boundaries against the
 * geometry; CSPH_ERR_ARG (CSPH_ERR_UNSUPPORTED for the geometry) with a message naming the setting,
 * e.g. "k_h = 10 must be in [0.8, 3]". *param (if not NULL) gets the table index of the setting at
 * fault, -1 for the geometry and the boundaries. csph_sim_create makes the same check.
 */
CSPH_API int csph_config_check(csph_ctx *ctx, const csph_config *cfg, int *param);

/* ---------------------------------------------------------------- materials */
enum csph_eos {
  CSPH_EOS_IDEAL = 0,          /* P = (gamma-1) rho e (METHOD 11.1) */
  CSPH_EOS_STIFFENED = 1,      /* P = (gamma-1) rho e - gamma P_inf (METHOD 11.2) */
  CSPH_EOS_MIE_GRUNEISEN = 2,  /* linear Us-up Hugoniot reference (METHOD 11.3) */
  CSPH_EOS_LINEAR = 3          /* P = rho0 c0^2 (rho/rho0 - 1), no energy dependence (elastic wave tests) */
};

/** Material parameters. Initialise with csph_material_default, then set what the EOS uses. */
typedef struct csph_material {
  int eos;            /* csph_eos */
  int motion;         /* csph_motion: CSPH_MOTION_PRESCRIBED makes the particles boundary particles */
  double gamma;       /* ratio of specific heats, > 1 (ideal and stiffened gas) */
  double p_inf;       /* stiffened-gas constant P_inf >= 0 (0 = ideal gas) */
  double rho0;        /* reference density (Mie-Grueneisen, linear), kg/m^3 */
  double c0;          /* bulk sound speed at rho0 (Mie-Grueneisen Hugoniot intercept, linear), m/s */
  double s;           /* Hugoniot slope dUs/dup (Mie-Grueneisen) */
  double gamma0;      /* Grueneisen coefficient Gamma0 (Mie-Grueneisen) */
  double p_min;       /* pressure floor (cavitation or spall cut-off); -inf = none. Default 0 for ideal gas */
  double cs_floor;    /* floor of the bulk sound speed, >= 0; 0 = 1e-3 of the initial maximum (METHOD 11) */
  double shear_modulus;  /* G >= 0; G > 0 makes the material a solid with deviatoric stress (METHOD 1.3) */
  double yield_stress;   /* von Mises yield stress Y0 (METHOD 1.4); +inf = purely elastic */
  double hardening;      /* linear hardening modulus: Y = Y0 + hardening * plastic strain, >= 0 */
  double viscosity;      /* dynamic viscosity eta >= 0 of a Newtonian fluid (METHOD 1.5, 6.1); 0 = inviscid */
} csph_material;

/* How the particles of a material move (docs/boundaries.md). Prescribed particles keep the velocity
 * they were given (x advances with it; v, E, eps and S are not integrated: their own rates are
 * discarded) and take part in the pairs as any particle, so their state enters the contact solver:
 * a piston, a clamp, a rigid anvil or a moving wall. The power of their pairs on the other
 * particles is integrated into csph_stats.work, and the sums of csph_stats leave them out. */
enum csph_motion { CSPH_MOTION_FREE = 0, CSPH_MOTION_PRESCRIBED = 1 };

/** Fill *mat with the defaults of an ideal gas with gamma = 1.4 and no strength. */
CSPH_API int csph_material_default(csph_material *mat);
/**
 * Check the parameters the material's eos uses against their rules (csph_param_describe);
 * CSPH_ERR_ARG with a message naming the parameter, e.g. "gamma = 1 must be finite and > 1".
 * *param (if not NULL) gets the table index of the parameter at fault, -1 for a fault between
 * parameters (an ideal gas with p_inf != 0). csph_sim_add_material makes the same check.
 */
CSPH_API int csph_material_check(csph_ctx *ctx, const csph_material *mat, int *param);

/** What csph_material_eval computes, from density and the second input. */
enum csph_eval_quantity {
  CSPH_EVAL_PRESSURE = 0,    /* p(rho, e), clamped at p_min */
  CSPH_EVAL_ENERGY = 1,      /* e(rho, p), the inverse of the EOS */
  CSPH_EVAL_SOUND_SPEED = 2  /* bulk c_s(rho, e), clamped at cs_floor (0 here: no floor) */
};
/**
 * The EOS at n states: out[i] = quantity(rho[i], x[i]), x being e or p as the quantity says.
 * The material is checked (CSPH_ERR_ARG), and every state as csph_sim_init checks a particle's:
 * CSPH_ERR_INPUT at the first bad one, its index to *bad (if not NULL; -1 when none), the
 * message naming the field, value and rule ("field 'p' = -1 is below the range of its material's
 * EOS ..."). out before that index is computed. p and c_s are bit for bit those of the library's
 * per-step EOS, e those of csph_sim_init. A single loop, no threads.
 */
CSPH_API int csph_material_eval(csph_ctx *ctx, const csph_material *mat, int quantity, int64_t n, const double *rho,
                                const double *x, double *out, int64_t *bad);
/** Pressure from density and specific internal energy (csph_material_eval of one state; CSPH_ERR_ARG if bad). */
CSPH_API int csph_material_pressure(const csph_material *mat, double rho, double e, double *p);
/** Specific internal energy from density and pressure (inverse of the EOS; one state as above). */
CSPH_API int csph_material_energy(const csph_material *mat, double rho, double p, double *e);
/** Bulk sound speed from density and specific internal energy (one state as above). */
CSPH_API int csph_material_sound_speed(const csph_material *mat, double rho, double e, double *cs);

/* ---------------------------------------------------------------- settings and parameters by name */
/*
 * The members of csph_config (but geometry) and of csph_material are rows of two tables in the
 * library (CSPH_CONFIG_SETTINGS above, libcsph/src/materials.def): name, kind, rule, default and a one-line doc.
 * The tables make the defaults and the checks above, and let a binding set, get and list the
 * members by name without a copy of them. A per-axis setting is named per component, "gravity[1]".
 * Setting stores without checking the rule (csph_config_check and csph_material_check do), but a
 * choice must be one of its names or a whole number; the choice of value k is name k.
 */
enum csph_param_table { CSPH_PARAMS_CONFIG = 0, CSPH_PARAMS_MATERIAL = 1 };
enum csph_param_kind {
  CSPH_PARAM_CHOICE = 0, /* an enum member (int): values 0 .. nchoices-1, each with a name */
  CSPH_PARAM_REAL = 1    /* a double member with a range */
};

typedef struct csph_param_info {
  const char *name;   /* the member: "k_h", "bc_lo", "gamma", "eos" */
  const char *doc;    /* one-line description (units, what 0 selects where it does) */
  int kind;           /* csph_param_kind */
  int ncomp;          /* 1, or 3 for a setting per axis */
  int nchoices;       /* choice: number of values (names from csph_param_choice) */
  int automatic;      /* real: 1 if 0 is accepted, and selects a value the library derives (see doc) */
  double lo, hi;      /* real: ends of the range */
  char rule[128];     /* the rule as messages state it: "must be in [0.8, 3]", "must be one of 'euler', 'rk2'" */
  unsigned eos_mask;  /* material parameters: bit e set if eos e uses it (only then is it checked); settings 0 */
} csph_param_info;

/** Number of rows of a table (csph_param_table), or CSPH_ERR_ARG. */
CSPH_API int csph_param_count(int table);
/** Description of row param of a table. */
CSPH_API int csph_param_describe(int table, int param, csph_param_info *info);
/** Name of value `value` of a choice row; NULL for a real row or a value out of range. Static string. */
CSPH_API const char *csph_param_choice(int table, int param, int value);

/** Set a setting by name ("k_h", "gravity[1]"); a choice by its value. CSPH_ERR_NOTFOUND: unknown name. */
CSPH_API int csph_config_set(csph_ctx *ctx, csph_config *cfg, const char *name, double value);
/** Set a choice setting by the name of the choice: csph_config_set_choice(ctx, &cfg, "bc_lo[0]", "rigid"). */
CSPH_API int csph_config_set_choice(csph_ctx *ctx, csph_config *cfg, const char *name, const char *choice);
/** A setting by name; a choice as its value. */
CSPH_API int csph_config_get(csph_ctx *ctx, const csph_config *cfg, const char *name, double *value);
/** The same for the parameters of a material ("gamma"; "eos" is the choice). */
CSPH_API int csph_material_set(csph_ctx *ctx, csph_material *mat, const char *name, double value);
CSPH_API int csph_material_set_choice(csph_ctx *ctx, csph_material *mat, const char *name, const char *choice);
CSPH_API int csph_material_get(csph_ctx *ctx, const csph_material *mat, const char *name, double *value);

/* ---------------------------------------------------------------- simulation */
typedef struct csph_sim csph_sim;

/** Create an empty simulation with the given settings (copied). */
CSPH_API int csph_sim_create(csph_ctx *ctx, const csph_config *cfg, csph_sim **sim);
/** Destroy a simulation; sets *sim to NULL. NULL is accepted. */
CSPH_API int csph_sim_destroy(csph_sim **sim);
/** Copy of the settings in use. */
CSPH_API int csph_sim_get_config(const csph_sim *sim, csph_config *cfg);
/** Register a material; its id (0, 1, ...) goes to *id. Only before csph_sim_init. */
CSPH_API int csph_sim_add_material(csph_sim *sim, const csph_material *mat, int *id);
/** Number of registered materials. */
CSPH_API int csph_sim_material_count(const csph_sim *sim, int *count);
/** Copy of material id. */
CSPH_API int csph_sim_get_material(const csph_sim *sim, int id, csph_material *mat);

/** Set the number of particles (allocates the fields the scheme and the registered materials
 * need, contents zeroed: materials with strength must be added before). Only before init. */
CSPH_API int csph_sim_resize(csph_sim *sim, int64_t n);
/** Estimate of the bytes n particles will take once initialised, for a check before
 * csph_sim_resize (add the materials first: they decide the fields): the fields with their
 * headroom, the neighbour lists of a uniform lattice at the scheme's k_h and skin, the cell lists
 * and scratch. Compressed or disordered scenes have longer lists; measured within 30 % of the
 * resident size of uniform scenes (docs/robustness.md). CSPH_ERR_ARG for n outside the count
 * range of csph_sim_resize. */
CSPH_API int csph_sim_memory_estimate(const csph_sim *sim, int64_t n, int64_t *bytes);
/** Number of real (owned) particles. */
CSPH_API int csph_sim_count(const csph_sim *sim, int64_t *n);

/* Fields. Every per-particle array is one row per component, each row contiguous:
 * component k of particle i is data[k * stride + i]. Real fields are double (csph_real),
 * integer fields int32 (material id) or int64 (global id). */
enum csph_field_type { CSPH_TYPE_REAL = 0, CSPH_TYPE_INT32 = 1, CSPH_TYPE_INT64 = 2 };
enum csph_field_access {
  CSPH_FIELD_INPUT = 0,   /* set by the user before init; state afterwards (x, v, m, mat, ...) */
  CSPH_FIELD_STATE = 1,   /* evolved state, readable and writable */
  CSPH_FIELD_DERIVED = 2,  /* computed by the library (p, cs, rates); read-only by convention */
  CSPH_FIELD_INTERNAL = 3  /* integrator scratch (stage copies); not part of output or restart */
};
/* How the components of a field are laid out. */
enum csph_field_shape {
  CSPH_SHAPE_SCALAR = 0,         /* one component */
  CSPH_SHAPE_VECTOR = 1,         /* one per dimension (positions, velocities, gradients of scalars) */
  CSPH_SHAPE_MATRIX = 2,         /* dim x dim, row-major */
  CSPH_SHAPE_TENSOR = 3,         /* symmetric 3x3 in every dimension: xx, yy, zz, xy, xz, yz */
  CSPH_SHAPE_TENSOR_GRADIENT = 4 /* gradient of a tensor: 6 x dim, tensor component c and direction k
                                    at c * dim + k */
};

typedef struct csph_field_info {
  const char *name;   /* "x", "v", "rho", ... */
  const char *units;  /* "m", "m/s", ... */
  const char *doc;    /* one-line description */
  int ncomp;          /* components in this simulation (dimension-dependent fields) */
  int shape;          /* csph_field_shape */
  int type;           /* csph_field_type */
  int access;         /* csph_field_access */
  int allocated;      /* 1 if this simulation's scheme uses the field */
  int writable;       /* 1 if a caller may write it now: before init the input and state fields; after
                         init x, v, m, e, mat, S and (h_mode constant) h, checked at the next advance */
} csph_field_info;

/** Number of fields in the registry (allocated or not). */
CSPH_API int csph_field_count(void);
/** Field id from its name; CSPH_ERR_NOTFOUND for an unknown name. */
CSPH_API int csph_field_lookup(const csph_sim *sim, const char *name, int *field);
/** Description of field id for this simulation. */
CSPH_API int csph_sim_field_info(const csph_sim *sim, int field, csph_field_info *info);
/**
 * Pointer to the library-owned storage of a field: rows of length *stride (>= count).
 * Valid until the next call that changes the generation counter (resize, init, steps that
 * reorder particles); re-fetch when csph_sim_generation changes. CSPH_ERR_STATE if the field
 * is not allocated for this scheme.
 * After init, the fields that csph_field_info.writable marks may be written through the pointer of
 * this call (fetched after the last advance): the next csph_sim_advance validates them as init
 * validates its input (CSPH_ERR_INPUT naming the particle's id and the field), keeps the written
 * internal energy e (the total energy follows e and v) and re-derives the state. The other fields are
 * derived from the evolved state (rho, p, cs, ...) or identify particles (id): writes to them are
 * lost or corrupt the run. The check is one pass over the particles, made only after such a call.
 */
CSPH_API int csph_sim_field(csph_sim *sim, int field, void **data, int64_t *stride);
/** Counter that changes whenever field pointers or particle order may have changed. */
CSPH_API int csph_sim_generation(const csph_sim *sim, uint64_t *gen);

enum csph_init_energy {
  CSPH_INIT_FROM_ENERGY = 0,   /* specific internal energy field "e" is given */
  CSPH_INIT_FROM_PRESSURE = 1  /* pressure field "p" is given; e follows from the EOS */
};
/**
 * Validate the particle data and prepare the run: checks every input field (finite values,
 * positive mass, density and smoothing length, known material, particles inside the domain
 * and not overlapping) and fails with CSPH_ERR_INPUT naming the first bad particle; then
 * derives the reference density, strain, total energy, pressure, sound speed and (unless given
 * as positive values with h_mode constant) the smoothing length. Sets t = 0, step = 0.
 */
CSPH_API int csph_sim_init(csph_sim *sim, int energy_from);

/** Why the time step had the value it had. */
enum csph_dt_limit {
  CSPH_DT_CFL = 0,       /* Courant condition h / v_sig */
  CSPH_DT_ACCEL = 1,     /* acceleration condition sqrt(h / |a|) */
  CSPH_DT_GROWTH = 2,    /* growth limit dt_growth * previous dt */
  CSPH_DT_END = 3,       /* shortened to land on the requested end time */
  CSPH_DT_USER = 4,      /* user maximum */
  CSPH_DT_VISC = 5       /* viscous condition CSPH_DT_VISC_C rho h^2 / eta (METHOD 10.3) */
};

/** Run diagnostics after a call to csph_sim_advance or csph_sim_init. */
typedef struct csph_stats {
  double t;              /* simulation time */
  int64_t step;          /* steps taken since init */
  double dt;             /* last time step */
  int dt_limit;          /* csph_dt_limit of the last step */
  int64_t dt_particle;   /* global id of the particle that limited dt (-1 if none) */
  int64_t rebuilds;      /* neighbour-list rebuilds since init */
  int64_t pairs;         /* neighbour-list entries (ordered pairs) at the last build */
  int64_t ghosts;        /* ghost particles (walls, periodic images) */
  double mass;           /* sum m */
  double momentum[3];    /* sum m v */
  double energy;         /* sum m E (kinetic + internal) */
  double kinetic;        /* sum m |v|^2 / 2 */
  double potential;      /* sum -m g.x (gravity), so energy + potential is conserved */
  double work;           /* work done on the other particles by the prescribed ones since init
                            (csph_motion), so energy + potential - work is conserved */
} csph_stats;

/**
 * Advance until t >= t_end or max_steps steps were taken (max_steps <= 0: no limit), whichever
 * comes first; the last step is shortened to land exactly on t_end. dt_max > 0 caps dt.
 * A tripped run-time guard returns CSPH_ERR_PHYSICS with a message naming the particle, its
 * position, the field and the value; the state is left at the last good step.
 */
CSPH_API int csph_sim_advance(csph_sim *sim, double t_end, int64_t max_steps, double dt_max);
/**
 * Give every particle of a prescribed material (csph_motion) the velocity v (dim components) from
 * now on, keeping its internal energy: between steps, e.g. a piston that speeds up. CSPH_ERR_ARG
 * for an unknown material, one that is not prescribed or a non-finite v; CSPH_ERR_STATE before
 * csph_sim_init.
 */
CSPH_API int csph_sim_set_velocity(csph_sim *sim, int material, const double *v);
/** Current diagnostics (sums over the real particles that are not prescribed, csph_motion). */
CSPH_API int csph_sim_stats(csph_sim *sim, csph_stats *stats);
/** This rank's communication counters (csph_comm_stats). */
CSPH_API int csph_sim_comm_stats(const csph_sim *sim, csph_comm_stats *stats);

/* ---------------------------------------------------------------- pair loops */
/*
 * The pair loop (and gradient pre-pass) of a simulation is compiled for its term mask: the
 * scheme's reconstruction, limiter, correction and kernel, strength, and the optional terms it
 * uses. A mask without a compiled variant in this build runs the generic loop, which reads the
 * mask at run time and is slower (docs/architecture.md says which masks are compiled).
 */
/** The term mask of sim (valid after csph_sim_resize) and whether a compiled variant runs it (1)
 * or the generic loop (0). */
CSPH_API int csph_sim_pair_loop(const csph_sim *sim, int *terms, int *compiled);
/** Space-separated lower-case names of the terms of a mask, e.g. "muscl vanleer tkc", into buf
 * (CSPH_ERR_ARG if it does not fit or the mask is out of range). */
CSPH_API int csph_terms_name(int terms, char *buf, size_t len);
/** Number of compiled pair-loop variants in this build for a geometry (0 for one without loops). */
CSPH_API int csph_pair_variants(int geometry, int *count);

/* ---------------------------------------------------------------- restart */
/**
 * The integrator's private state besides the fields: time, step, previous dt, neighbour-list
 * bookkeeping. Saving it with every STATE/INPUT field (in the library's particle order) and the
 * reference positions "x_ref"/"h_ref" allows a bit-for-bit continuation.
 */
typedef struct csph_clock {
  double t;
  int64_t step;
  double dt_prev;
  int64_t rebuilds;
  double dt_last;      /* the last step as csph_sim_stats reports it: its dt (0 before the first), */
  int dt_limit;        /* what set it (csph_dt_limit) */
  int64_t dt_particle; /* and the global id of the particle that limited it (-1 if none) */
  double work;         /* work of the prescribed particles since init (csph_stats.work) */
} csph_clock;
CSPH_API int csph_sim_get_clock(const csph_sim *sim, csph_clock *clock);
/**
 * Resume: like csph_sim_init but takes every field as stored by a checkpoint (no derivation of
 * energy or h, no reordering), rebuilds the neighbour lists from "x_ref"/"h_ref" and sets the
 * clock. The data are validated as in csph_sim_init.
 */
CSPH_API int csph_sim_resume(csph_sim *sim, const csph_clock *clock);

#ifdef __cplusplus
}
#endif
#endif /* CSPH_H */
