/* fields.c - the field registry (fields.def): shapes, allocation, reordering (DESIGN section 4). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "impl.h"

enum { SHAPE_S, SHAPE_V, SHAPE_M, SHAPE_T, SHAPE_G };

typedef struct field_desc {
  const char *name, *units, *doc;
  int shape, type, access, need;
} field_desc;

static const field_desc registry[CSPH_NFIELDS] = {
#define CSPH_FIELD(id, nm, shape, type, access, need, units, doc) \
  {nm, units, doc, SHAPE_##shape, CSPH_TYPE_##type, CSPH_FIELD_##access, CSPH_NEED_##need},
#include "fields.def"
#undef CSPH_FIELD
};

int csph_field_count(void) { return CSPH_NFIELDS; }

int csph_fields_ncomp(const csph_sim *sim, int field) {
  switch (registry[field].shape) {
    case SHAPE_V: return sim->dim;
    case SHAPE_M: return sim->dim * sim->dim;
    case SHAPE_T: return 6;
    case SHAPE_G: return 6 * sim->dim;
    default: return 1;
  }
}

int csph_fields_type(int field) { return registry[field].type; }
int csph_fields_access(int field) { return registry[field].access; }

int csph_fields_allocated(const csph_sim *sim, int field) {
  return (registry[field].need & sim->need) != 0;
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
  info->type = d->type;
  info->access = d->access;
  info->allocated = csph_fields_allocated(sim, field);
  return CSPH_OK;
}

/* Row length: padded so that component rows and fields start at different offsets within a
 * 4 KiB page (PERFORMANCE.md: 4 KiB aliasing of same-offset SoA rows costs up to 2.2x). */
static int64_t row_stride(int64_t cap) { return ((cap + 7) / 8) * 8 + 40; }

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
    size_t bytes = (size_t)nc * (size_t)stride * es;
    nblock[f] = calloc(1, bytes + 64 + 32 * 128);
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
  CSPH_CALL(csph_grow(sim->ctx, &sim->scratch, &sim->scratch_cap, n, sizeof(double), "reorder scratch"));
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
