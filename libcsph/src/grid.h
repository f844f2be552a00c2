/* grid.h - uniform cell grids over particle positions (METHOD 13): binning for the spatial sort
 * and for the neighbour search. */
#ifndef CSPH_GRID_H
#define CSPH_GRID_H

#include <stdint.h>

struct csph_sim;
struct csph_ctx;

typedef struct csph_grid {
  double lo[3], cell;
  int64_t nc[3], ncell;
} csph_grid;

/* Cells of edge >= cell over the points [0, count) of the component rows x (stride st); ctx sets
 * the threads. */
void csph_grid_make(const struct csph_ctx *ctx, csph_grid *g, const double *x, int64_t st, int dim, int64_t count, double cell);
/* Cell coordinates of point i (clamped into the grid). */
void csph_grid_coords(const csph_grid *g, const double *x, int64_t st, int dim, int64_t i, int c[3]);
/* Counting sort of the points into cells: sim->cell_start (ncell + 1) and sim->cell_item; members of
 * a cell appear in increasing index order. */
int csph_grid_bin(struct csph_sim *sim, const csph_grid *g, const double *x, int64_t count);

static inline int64_t csph_grid_index(const csph_grid *g, const int c[3]) {
  return c[0] + g->nc[0] * (c[1] + g->nc[1] * (int64_t)c[2]);
}

#endif /* CSPH_GRID_H */
