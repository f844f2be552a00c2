# Cython declarations of libcsph's public API: a line-for-line mirror of
# libcsph/include/csph.h (same order, same names). Keep the two in step.

from libc.stdint cimport int64_t, uint64_t

cdef extern from "csph_config.h":
    ctypedef double csph_real

cdef extern from "csph.h" nogil:

    # ------------------------------------------------------------ status codes
    enum:
        CSPH_OK
        CSPH_ERR_ARG
        CSPH_ERR_NOMEM
        CSPH_ERR_STATE
        CSPH_ERR_INPUT
        CSPH_ERR_PHYSICS
        CSPH_ERR_NOTFOUND
        CSPH_ERR_UNSUPPORTED

    # ------------------------------------------------------------ context
    ctypedef struct csph_ctx:
        pass

    int csph_ctx_create(csph_ctx **ctx)
    int csph_ctx_create_mpi(csph_ctx **ctx, int comm)
    int csph_ctx_ranks(const csph_ctx *ctx, int *rank, int *size)
    int csph_ctx_destroy(csph_ctx **ctx)
    const char *csph_ctx_last_error(const csph_ctx *ctx)
    int csph_ctx_set_threads(csph_ctx *ctx, int nthreads)
    int csph_ctx_get_threads(const csph_ctx *ctx, int *nthreads)
    int csph_ctx_set_isa(csph_ctx *ctx, const char *name)
    int csph_ctx_get_isa(csph_ctx *ctx, const char **name)
    int csph_isa_clones(char *buf, size_t len)
    const char *csph_build_info()
    const char *csph_status_name(int status)

    # ------------------------------------------------------------ scheme and scene settings
    enum csph_geometry:
        CSPH_GEOM_1D
        CSPH_GEOM_2D
        CSPH_GEOM_3D
        CSPH_GEOM_RZ
    enum csph_kernel:
        CSPH_KERNEL_CUBIC
        CSPH_KERNEL_WENDLAND_C2
    enum csph_integrator:
        CSPH_INT_EULER
        CSPH_INT_RK2
    enum csph_boundary:
        CSPH_BC_FREE
        CSPH_BC_SYMMETRY
        CSPH_BC_RIGID
        CSPH_BC_WALL
        CSPH_BC_PERIODIC
    enum csph_reconstruction:
        CSPH_RECON_NONE
        CSPH_RECON_MUSCL
    enum csph_limiter:
        CSPH_LIM_MINMOD
        CSPH_LIM_VANLEER
        CSPH_LIM_VANLEER_SHOCK
    enum csph_correction:
        CSPH_CORR_NONE
        CSPH_CORR_TKC
    enum csph_hmode:
        CSPH_H_EVOLVE
        CSPH_H_CONSTANT
    enum csph_interfaces:
        CSPH_INTERFACE_BONDED
        CSPH_INTERFACE_OPEN

    ctypedef struct csph_config:
        int geometry
        int kernel
        int integrator
        int reconstruction
        int limiter
        int correction
        int h_mode
        int interfaces
        double k_h
        double cfl
        double dt_growth
        double dt_min
        double skin
        double artificial_stress
        double conduction
        int bc_lo[3]
        int bc_hi[3]
        double box_lo[3]
        double box_hi[3]
        double gravity[3]

    int csph_config_default(csph_config *cfg, int dim)
    int csph_config_check(csph_ctx *ctx, const csph_config *cfg, int *param)

    # ------------------------------------------------------------ materials
    enum csph_eos:
        CSPH_EOS_IDEAL
        CSPH_EOS_STIFFENED
        CSPH_EOS_MIE_GRUNEISEN
        CSPH_EOS_LINEAR

    ctypedef struct csph_material:
        int eos
        double gamma
        double p_inf
        double rho0
        double c0
        double s
        double gamma0
        double p_min
        double cs_floor
        double shear_modulus
        double yield_stress
        double hardening
        double viscosity
        int motion

    int csph_material_default(csph_material *mat)
    int csph_material_check(csph_ctx *ctx, const csph_material *mat, int *param)

    enum csph_eval_quantity:
        CSPH_EVAL_PRESSURE
        CSPH_EVAL_ENERGY
        CSPH_EVAL_SOUND_SPEED
    int csph_material_eval(csph_ctx *ctx, const csph_material *mat, int quantity, int64_t n,
                           const double *rho, const double *x, double *out, int64_t *bad)
    int csph_material_pressure(const csph_material *mat, double rho, double e, double *p)
    int csph_material_energy(const csph_material *mat, double rho, double p, double *e)
    int csph_material_sound_speed(const csph_material *mat, double rho, double e, double *cs)

    # ------------------------------------------------------------ settings and parameters by name
    enum csph_param_table:
        CSPH_PARAMS_CONFIG
        CSPH_PARAMS_MATERIAL
    enum csph_param_kind:
        CSPH_PARAM_CHOICE
        CSPH_PARAM_REAL

    ctypedef struct csph_param_info:
        const char *name
        const char *doc
        int kind
        int ncomp
        int nchoices
        int automatic
        double lo
        double hi
        char rule[128]
        unsigned eos_mask

    int csph_param_count(int table)
    int csph_param_describe(int table, int param, csph_param_info *info)
    const char *csph_param_choice(int table, int param, int value)
    int csph_config_set(csph_ctx *ctx, csph_config *cfg, const char *name, double value)
    int csph_config_set_choice(csph_ctx *ctx, csph_config *cfg, const char *name, const char *choice)
    int csph_config_get(csph_ctx *ctx, const csph_config *cfg, const char *name, double *value)
    int csph_material_set(csph_ctx *ctx, csph_material *mat, const char *name, double value)
    int csph_material_set_choice(csph_ctx *ctx, csph_material *mat, const char *name, const char *choice)
    int csph_material_get(csph_ctx *ctx, const csph_material *mat, const char *name, double *value)

    # ------------------------------------------------------------ simulation
    ctypedef struct csph_sim:
        pass

    int csph_sim_create(csph_ctx *ctx, const csph_config *cfg, csph_sim **sim)
    int csph_sim_destroy(csph_sim **sim)
    int csph_sim_get_config(const csph_sim *sim, csph_config *cfg)
    int csph_sim_add_material(csph_sim *sim, const csph_material *mat, int *id)
    int csph_sim_material_count(const csph_sim *sim, int *count)
    int csph_sim_get_material(const csph_sim *sim, int id, csph_material *mat)

    int csph_sim_resize(csph_sim *sim, int64_t n)
    int csph_sim_memory_estimate(const csph_sim *sim, int64_t n, int64_t *bytes)
    int csph_sim_count(const csph_sim *sim, int64_t *n)

    enum csph_field_type:
        CSPH_TYPE_REAL
        CSPH_TYPE_INT32
        CSPH_TYPE_INT64
    enum csph_field_access:
        CSPH_FIELD_INPUT
        CSPH_FIELD_STATE
        CSPH_FIELD_DERIVED
        CSPH_FIELD_INTERNAL
    enum csph_field_shape:
        CSPH_SHAPE_SCALAR
        CSPH_SHAPE_VECTOR
        CSPH_SHAPE_MATRIX
        CSPH_SHAPE_TENSOR
        CSPH_SHAPE_TENSOR_GRADIENT

    ctypedef struct csph_field_info:
        const char *name
        const char *units
        const char *doc
        int ncomp
        int shape
        int type
        int access
        int allocated
        int writable

    int csph_field_count()
    int csph_field_lookup(const csph_sim *sim, const char *name, int *field)
    int csph_sim_field_info(const csph_sim *sim, int field, csph_field_info *info)
    int csph_sim_field(csph_sim *sim, int field, void **data, int64_t *stride)
    int csph_sim_generation(const csph_sim *sim, uint64_t *gen)

    # pair loops
    int csph_sim_pair_loop(const csph_sim *sim, int *terms, int *compiled)
    int csph_terms_name(int terms, char *buf, size_t len)
    int csph_pair_variants(int geometry, int *count)

    enum csph_init_energy:
        CSPH_INIT_FROM_ENERGY
        CSPH_INIT_FROM_PRESSURE
    int csph_sim_init(csph_sim *sim, int energy_from)

    enum csph_dt_limit:
        CSPH_DT_CFL
        CSPH_DT_ACCEL
        CSPH_DT_GROWTH
        CSPH_DT_END
        CSPH_DT_USER
        CSPH_DT_VISC

    ctypedef struct csph_stats:
        double t
        int64_t step
        double dt
        int dt_limit
        int64_t dt_particle
        int64_t rebuilds
        int64_t pairs
        int64_t ghosts
        double mass
        double momentum[3]
        double energy
        double kinetic
        double potential
        double work

    int csph_sim_advance(csph_sim *sim, double t_end, int64_t max_steps, double dt_max)
    int csph_sim_stats(csph_sim *sim, csph_stats *stats)
    ctypedef struct csph_comm_stats:
        double seconds
        int64_t bytes_sent
        int64_t imports
        int64_t pairs
    int csph_sim_comm_stats(const csph_sim *sim, csph_comm_stats *stats)
    int csph_sim_set_velocity(csph_sim *sim, int material, const double *v)

    # ------------------------------------------------------------ restart
    ctypedef struct csph_clock:
        double t
        int64_t step
        double dt_prev
        int64_t rebuilds
        double dt_last
        int dt_limit
        int64_t dt_particle
        double work
    int csph_sim_get_clock(const csph_sim *sim, csph_clock *clock)
    int csph_sim_resume(csph_sim *sim, const csph_clock *clock)
