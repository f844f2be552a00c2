/* fields.c - the field registry (fields.def): shapes, allocation, reordering, and what the
 * integrator, the halo and the guards do with each field (DESIGN section 4). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "comm.h"
#include "impl.h"

/* The shape column: the public shape, and whether the field is a position (a point). */
enum { SHAPE_S = CSPH_SHAPE_SCALAR, SHAPE_P = CSPH_SHAPE_VECTOR, SHAPE_V = CSPH_SHAPE_VECTOR,
       SHAPE_M = CSPH_SHAPE_MATRIX, SHAPE_T = CSPH_SHAPE_TENSOR, SHAPE_G = CSPH_SHAPE_TENSOR_GRADIENT };
enum { POINT_S = 0, POINT_P = 1, POINT_V = 0, POINT_M = 0, POINT_T = 0, POINT_G = 0 };

typedef struct field_desc {
  const char *name, *units, *doc;
  int shape, point, type, access, need;
  int rate, stage_of; /* field ids, -1: none */
  int halo, check;
} field_desc;

/* The need column is an OR of these feature names. */
#define ALWAYS CSPH_NEED_ALWAYS
#define TKC CSPH_NEED_TKC
#define MUSCL CSPH_NEED_MUSCL
#define STRENGTH CSPH_NEED_STRENGTH
#define STRENGTH_MUSCL CSPH_NEED_STRENGTH_MUSCL
#define ARTSTRESS CSPH_NEED_ARTSTRESS
#define STRENGTH_RZ CSPH_NEED_STRENGTH_RZ
#define VISC CSPH_NEED_VISC
#define VISCCTL CSPH_NEED_VISCCTL
#define VISC_WALLS CSPH_NEED_VISC_WALLS
#define VISC_RZ CSPH_NEED_VISC_RZ
#define TWOSHOCK_MUSCL CSPH_NEED_TWOSHOCK_MUSCL
static const field_desc registry[CSPH_NFIELDS] = {
#define CSPH_FIELD(id, nm, shape, type, access, need, rate, halo, check, units, doc)                                 \
  {nm, units, doc, SHAPE_##shape, POINT_##shape, CSPH_TYPE_##type, CSPH_FIELD_##access, need, CSPH_RATE_OF_##rate, \
   -1, CSPH_HALO_##halo, CSPH_CHECK_##check},
#include "fields.def"
#undef CSPH_FIELD
/* the RK2 stage copies of the evolved fields: integrator scratch, present with their field */
#define CSPH_FIELD(id, nm, shape, type, access, need, rate, halo, check, units, doc)                           \
  CSPH_IF_EVOLVED_##rate({nm "0", units, "RK2 stage copy of " nm, SHAPE_##shape, POINT_##shape, CSPH_TYPE_##type, \
                          CSPH_FIELD_INTERNAL, need, -1, CSPH_F_##id, CSPH_HALO_NONE, CSPH_CHECK_NONE}, )
#include "fields.def"
#undef CSPH_FIELD
};
#undef ALWAYS
#undef TKC
#undef MUSCL
#undef STRENGTH
#undef STRENGTH_MUSCL
#undef ARTSTRESS
#undef STRENGTH_RZ
#undef VISC
#undef VISCCTL
#undef VISC_WALLS
#undef VISC_RZ
#undef TWOSHOCK_MUSCL

int csph_field_count(void) { return CSPH_NFIELDS; }

int csph_fields_need(const csph_sim *sim) {
  const int t = sim->terms, strength = (t & CSPH_T_STRENGTH) != 0;
  return CSPH_NEED_ALWAYS | (sim->cfg.integrator == CSPH_INT_RK2 ? CSPH_NEED_RK2 : 0) |
         (t & CSPH_T_TKC ? CSPH_NEED_TKC : 0) | (t & CSPH_T_MUSCL ? CSPH_NEED_MUSCL : 0) |
         (strength ? CSPH_NEED_STRENGTH : 0) | (strength && (t & CSPH_T_MUSCL) ? CSPH_NEED_STRENGTH_MUSCL : 0) |
         (t & CSPH_T_ARTSTRESS ? CSPH_NEED_ARTSTRESS : 0) | (t & CSPH_T_VISC ? CSPH_NEED_VISC : 0) |
         (t & CSPH_T_VISCCTL ? CSPH_NEED_VISCCTL : 0) |
         ((t & (CSPH_T_VISC | CSPH_T_FREESLIP)) && csph_prescribed_any(sim) ? CSPH_NEED_VISC_WALLS : 0) |
         (strength && sim->cfg.geometry == CSPH_GEOM_RZ ? CSPH_NEED_STRENGTH_RZ : 0) |
         ((t & CSPH_T_VISC) && sim->cfg.geometry == CSPH_GEOM_RZ ? CSPH_NEED_VISC_RZ : 0) |
         ((t & CSPH_T_TWOSHOCK) && (t & CSPH_T_MUSCL) ? CSPH_NEED_TWOSHOCK_MUSCL : 0);
}

int csph_fields_ncomp(const csph_sim *sim, int field) {
  switch (registry[field].shape) {
    case CSPH_SHAPE_VECTOR: return sim->dim;
    case CSPH_SHAPE_MATRIX: return sim->dim * sim->dim;
    case CSPH_SHAPE_TENSOR: return 6;
    case CSPH_SHAPE_TENSOR_GRADIENT: return 6 * sim->dim;
    default: return 1;
  }
}

int csph_fields_type(int field) { return registry[field].type; }
int csph_fields_access(int field) { return registry[field].access; }
int csph_fields_rate(int field) { return registry[field].rate; }
int csph_fields_halo(int field) { return registry[field].halo; }

int csph_fields_stage(int field) {
  for (int f = 0; f < CSPH_NFIELDS; ++f)
    if (registry[f].stage_of == field) return f;
  return -1;
}

unsigned csph_fields_mirror(const csph_sim *sim, int field, int comp) {
  /* the axes of the tensor components xx yy zz xy xz yz that appear once: R_ii R_jj = -1 */
  static const unsigned tensor[6] = {0, 0, 0, 3, 5, 6};
  const int dim = sim->dim;
  if (registry[field].point) return CSPH_MIRROR_POINT;
  switch (registry[field].shape) {
    case CSPH_SHAPE_VECTOR: return 1u << comp;
    case CSPH_SHAPE_MATRIX: return (1u << (comp / dim)) ^ (1u << (comp % dim));
    case CSPH_SHAPE_TENSOR: return tensor[comp];
    case CSPH_SHAPE_TENSOR_GRADIENT: return tensor[comp / dim] ^ (1u << (comp % dim));
    default: return 0;
  }
}

int64_t csph_fields_first_bad(const csph_sim *sim, int check, int *field, int *comp) {
  const int64_t n = sim->n, st = sim->stride;
  int64_t bad = n;
  /* each thread its block of every row (the checked fields are real), first in integer
   * arithmetic, which vectorises and which no floating-point flag may rewrite: the exponent bits
   * plus their lowest one carry into bit 63 only when they are all set (inf or NaN); the block
   * is searched only then */
  const uint64_t exponent = 0x7ff0000000000000u, carry = 0x0010000000000000u;
#pragma omp parallel num_threads(csph_team(sim->ctx, n)) reduction(min : bad)
  {
    const int t = csph_thread_id(), team = csph_thread_count();
    const int64_t lo = n * t / team, hi = n * (t + 1) / team;
    for (int f = 0; f < CSPH_NFIELDS; ++f) {
      if (registry[f].check != check || !sim->field[f]) continue;
      for (int c = 0; c < csph_fields_ncomp(sim, f); ++c) {
        const double *q = (const double *)sim->field[f] + c * st;
        uint64_t any = 0;
        for (int64_t i = lo; i < hi; ++i) {
          uint64_t bits;
          memcpy(&bits, q + i, sizeof(bits));
          any |= (bits & exponent) + carry;
        }
        if (!(any >> 63)) continue;
        for (int64_t i = lo; i < hi && i < bad; ++i)
          if (!isfinite(q[i])) bad = i;
      }
    }
  }
  if (bad == n) return -1;
  for (int f = 0; f < CSPH_NFIELDS; ++f) {
    if (registry[f].check != check || !sim->field[f]) continue;
    for (int c = 0; c < csph_fields_ncomp(sim, f); ++c)
      if (!isfinite(((const double *)sim->field[f])[c * st + bad])) {
        *field = f;
        *comp = c;
        return bad;
      }
  }
  return bad;
}

int csph_fields_allocated(const csph_sim *sim, int field) {
  const field_desc *d = &registry[field];
  return (d->need & sim->need) != 0 && (d->stage_of < 0 || (sim->need & CSPH_NEED_RK2));
}

int csph_fields_writable(const csph_sim *sim, int field) {
  const int access = registry[field].access;
  if (!sim->initialized) return access == CSPH_FIELD_INPUT || access == CSPH_FIELD_STATE;
  switch (field) { /* what csph_apply_writes checks and takes; the rest is derived or identity */
    case CSPH_F_X: case CSPH_F_V: case CSPH_F_M: case CSPH_F_E_INT: case CSPH_F_MAT: case CSPH_F_S: return 1;
    case CSPH_F_H: return sim->cfg.h_mode == CSPH_H_CONSTANT;
    default: return 0;
  }
}

size_t csph_fields_elem_size(int field) {
  switch (registry[field].type) {
    case CSPH_TYPE_INT32: return sizeof(int32_t);
    case CSPH_TYPE_INT64: return sizeof(int64_t);
    default: return sizeof(double);
  }
}

int csph_field_lookup(const csph_sim *sim, const char *name, int *field) {
  if (!name || !field) return sim ? csph_error(sim->ctx, CSPH_ERR_ARG, "field lookup: NULL argument") : CSPH_ERR_ARG;
  for (int f = 0; f < CSPH_NFIELDS; ++f)
    if (strcmp(registry[f].name, name) == 0) {
      *field = f;
      return CSPH_OK;
    }
  return sim ? csph_error(sim->ctx, CSPH_ERR_NOTFOUND, "unknown field '%s'", name) : CSPH_ERR_NOTFOUND;
}

int csph_sim_field_info(const csph_sim *sim, int field, csph_field_info *info) {
  CSPH_CHECK_HANDLE(sim);
  if (!info) return csph_error(sim->ctx, CSPH_ERR_ARG, "field info: NULL info");
  if (field < 0 || field >= CSPH_NFIELDS)
    return csph_error(sim->ctx, CSPH_ERR_ARG, "field info: field id %d out of range [0, %d)", field, CSPH_NFIELDS);
  const field_desc *d = &registry[field];
  info->name = d->name;
  info->units = d->units;
  info->doc = d->doc;
  info->ncomp = csph_fields_ncomp(sim, field);
  info->shape = d->shape;
  info->type = d->type;
  info->access = d->access;
  info->allocated = csph_fields_allocated(sim, field);
  info->writable = csph_fields_writable(sim, field);
  return CSPH_OK;
}

/* Row length: padded so that component rows and fields start at different offsets within a
 * 4 KiB page (PERFORMANCE.md: 4 KiB aliasing of same-offset SoA rows costs up to 2.2x). */
static int64_t row_stride(int64_t cap) { return ((cap + 7) / 8) * 8 + 40; }

/* The allocation of field f for rows of length stride: the rows and the room to align them. */
static size_t block_bytes(const csph_sim *sim, int f, int64_t stride) {
  return (size_t)csph_fields_ncomp(sim, f) * (size_t)stride * csph_fields_elem_size(f) + 64 + 32 * 128;
}

int64_t csph_fields_bytes(const csph_sim *sim, int64_t cap) {
  int64_t total = 0;
  for (int f = 0; f < CSPH_NFIELDS; ++f)
    if (csph_fields_allocated(sim, f)) total += (int64_t)block_bytes(sim, f, row_stride(cap < 1 ? 1 : cap));
  return total;
}

static void *align_block(void *block, int field) {
  uintptr_t p = ((uintptr_t)block + 63u) & ~(uintptr_t)63u;
  return (void *)(p + (uintptr_t)((field * 7) % 32) * 128u);
}

int csph_fields_reserve(csph_sim *sim, int64_t cap, int64_t keep) {
  if (cap <= sim->cap && sim->field[CSPH_F_X]) return CSPH_OK;
  if (cap < 1) cap = 1;
  int64_t stride = row_stride(cap);
  void *nfield[CSPH_NFIELDS] = {0}, *nblock[CSPH_NFIELDS] = {0};
  for (int f = 0; f < CSPH_NFIELDS; ++f) {
    if (!csph_fields_allocated(sim, f)) continue;
    size_t es = csph_fields_elem_size(f);
    int nc = csph_fields_ncomp(sim, f);
    nblock[f] = calloc(1, block_bytes(sim, f, stride));
    if (!nblock[f]) {
      for (int g = 0; g < f; ++g) free(nblock[g]);
      return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for %lld particles (field '%s')",
                        (long long)cap, registry[f].name);
    }
    nfield[f] = align_block(nblock[f], f);
    if (sim->field[f] && keep > 0)
      for (int k = 0; k < nc; ++k)
        memcpy((char *)nfield[f] + (size_t)k * stride * es, (char *)sim->field[f] + (size_t)k * sim->stride * es,
               (size_t)keep * es);
  }
  csph_fields_free(sim);
  memcpy(sim->field, nfield, sizeof(nfield));
  memcpy(sim->block, nblock, sizeof(nblock));
  sim->cap = cap;
  sim->stride = stride;
  sim->generation++;
  return CSPH_OK;
}

void csph_fields_free(csph_sim *sim) {
  for (int f = 0; f < CSPH_NFIELDS; ++f) {
    free(sim->block[f]);
    sim->block[f] = NULL;
    sim->field[f] = NULL;
  }
}

int csph_fields_permute(csph_sim *sim, const int64_t *perm) {
  int64_t n = sim->n;
  CSPH_CALL(csph_grow(sim->ctx, &sim->scratch, &sim->scratch_cap, n * (int64_t)sizeof(double), 1, "reorder scratch"));
  for (int f = 0; f < CSPH_NFIELDS; ++f) {
    if (!sim->field[f] || registry[f].access == CSPH_FIELD_INTERNAL) continue;
    int nc = csph_fields_ncomp(sim, f);
    size_t es = csph_fields_elem_size(f);
    for (int k = 0; k < nc; ++k) {
      char *row = (char *)sim->field[f] + (size_t)k * sim->stride * es;
      char *tmp = (char *)sim->scratch;
      const int team = csph_team(sim->ctx, n);
      if (es == sizeof(uint64_t)) {
        const uint64_t *src = (const uint64_t *)row;
        uint64_t *dst = (uint64_t *)tmp;
#pragma omp parallel for schedule(static) num_threads(team)
        for (int64_t i = 0; i < n; ++i) dst[i] = src[perm[i]];
      } else if (es == sizeof(int32_t)) {
        const int32_t *src = (const int32_t *)row;
        int32_t *dst = (int32_t *)tmp;
#pragma omp parallel for schedule(static) num_threads(team)
        for (int64_t i = 0; i < n; ++i) dst[i] = src[perm[i]];
      }
      csph_copy_parallel(sim->ctx, row, tmp, (size_t)n * es);
    }
  }
  sim->generation++;
  return CSPH_OK;
}
