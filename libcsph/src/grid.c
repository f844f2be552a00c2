/* grid.c - uniform cell grids: extent, cell coordinates and counting-sort binning. */
#include <math.h>
#include <string.h>

#include "grid.h"
#include "impl.h"

/* A grid of cubic cells of edge >= cell over the points [0, count) of the rows x; its bounds are
 * those of these points only (a rank's cell list, comm.h). */
void csph_grid_make(const csph_ctx *ctx, csph_grid *g, const double *x, int64_t st, int dim, int64_t count, double cell) {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int k = 0; k < dim; ++k) {
    double l = INFINITY, h = -INFINITY;
    const double *xk = x + k * st;
#pragma omp parallel for schedule(static) num_threads(csph_team(ctx, count)) reduction(min : l) reduction(max : h)
    for (int64_t i = 0; i < count; ++i) {
      l = xk[i] < l ? xk[i] : l;
      h = xk[i] > h ? xk[i] : h;
    }
    lo[k] = l;
    hi[k] = h;
  }
  /* keep the number of cells below about 2 per point, whatever the extent; counted in doubles,
   * which hold the counts of any extent that csph_neighbors_check_resolution admits (int64 overflowed) */
  for (;;) {
    double cells = 1.0;
    for (int k = 0; k < dim; ++k) cells *= floor((hi[k] - lo[k]) / cell) + 1.0;
    if (cells <= (double)(2 * count + 8)) break;
    cell *= 1.5;
  }
  g->ncell = 1;
  for (int k = 0; k < 3; ++k) {
    g->lo[k] = lo[k];
    g->nc[k] = k < dim ? (int64_t)((hi[k] - lo[k]) / cell) + 1 : 1;
    g->ncell *= g->nc[k];
  }
  g->cell = cell;
}

void csph_grid_coords(const csph_grid *g, const double *x, int64_t st, int dim, int64_t i, int c[3]) {
  for (int k = 0; k < 3; ++k) {
    int64_t ck = k < dim ? (int64_t)((x[k * st + i] - g->lo[k]) / g->cell) : 0;
    ck = ck < 0 ? 0 : (ck >= g->nc[k] ? g->nc[k] - 1 : ck);
    c[k] = (int)ck;
  }
}

/* Counting sort of points [0, count) into cells: cell_start (ncell+1) and cell_item. */
int csph_grid_bin(csph_sim *sim, const csph_grid *g, const double *x, int64_t count) {
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->cell_start, &sim->ncell_cap, g->ncell + 1, sizeof(int64_t), "cells"));
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->cell_item, &sim->item_cap, count, sizeof(int32_t), "cell items"));
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->cell_of, &sim->cell_of_cap, count, sizeof(int64_t), "cell index"));
  int64_t *start = sim->cell_start, *cof = sim->cell_of;
  memset(start, 0, (size_t)(g->ncell + 1) * sizeof(int64_t));
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, count))
  for (int64_t i = 0; i < count; ++i) {
    int c[3];
    csph_grid_coords(g, x, sim->stride, sim->dim, i, c);
    cof[i] = csph_grid_index(g, c);
  }
  for (int64_t i = 0; i < count; ++i) start[cof[i] + 1]++;
  for (int64_t c = 0; c < g->ncell; ++c) start[c + 1] += start[c];
  for (int64_t i = 0; i < count; ++i) sim->cell_item[start[cof[i]]++] = (int32_t)i;
  for (int64_t c = g->ncell; c > 0; --c) start[c] = start[c - 1];
  start[0] = 0;
  return CSPH_OK;
}

