/* neighbor_lists.c - Verlet lists (CSR over real particles) from a cell grid (METHOD 13).
 * The binned points' x_ref and h_ref are copied once into the cell order, where the cells of a
 * row along axis 0 are consecutive: the candidates of a cell are a few contiguous index ranges
 * (rows), and every real particle of the cell filters them with a branch-free distance test:
 * b is a neighbour of a when r_ab < (kappa + skin) h_ab at the reference positions x_ref.
 * Cells are a fraction of the largest reach (kappa + skin) h_max (a finer one where h_max is well
 * above the mean h: a blast's hot core), and a row is trimmed to the
 * cells whose closest distance is below the reach of the largest h in either cell: where h varies
 * strongly (an 8x density contrast in 1D gives 8x in h) the candidates follow the local h, not
 * the global largest one. The order of each list (cells in fixed order, members by index) does
 * not depend on the thread count, so the lists, and everything summed over them, are
 * reproducible. With a communicator the lists are then sorted by global id and image
 * (csph_boundary_key), so that they do not depend on the split of the particles among ranks
 * either (docs/parallel.md). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "boundaries.h"
#include "grid.h"
#include "comm.h"
#include "impl.h"
#include "lanes.h"

/* cells per largest reach along an axis: finer cells follow h more closely and hold fewer
 * candidates (the (2 R + 1)^dim cells around a cell cover (2 R + 1)^dim / R^dim reach^dim: 27 in
 * 3D at R = 1, 15.6 at R = 2), but cost more cell visits */
static const int CELLS_PER_REACH[4] = {1, 8, 2, 2};
/* where the largest h is well above the mean (the hot core of a point blast: 16 times the
 * lattice's h in 2D), cells of the largest reach over CELLS_PER_REACH would hold hundreds of
 * candidates for each of the many small particles: the cells per largest reach are then raised
 * to CELLS_PER_REACH h_max / h_mean, up to these (the (2 R + 1)^dim cells a cell visits) */
static const int MOST_CELLS_PER_REACH[4] = {1, 15, 15, 4};

#define CSPH_MAX_REACH 16 /* R <= MOST_CELLS_PER_REACH + 1 (rounding of the cell) */
#define CSPH_MAX_ROWS ((2 * CSPH_MAX_REACH + 1) * (2 * CSPH_MAX_REACH + 1))

typedef struct search_grid {
  csph_grid g;
  int reach;                            /* R: cells per axis a pair can span */
  double half_kh;                       /* (kappa + skin) / 2, with a margin against rounding */
  const double *hcell;                  /* largest reference h per cell (0 in empty cells) */
  double gap2[2 * CSPH_MAX_REACH + 1];  /* ((|dc| - 1) cell)^2 for dc = -R .. R, centred at R */
  const double *x[3], *h;               /* x_ref and h_ref of the binned points, in cell order */
} search_grid;

/* The candidates of the members of cell c: index ranges [lo, hi) of the cell order, one per row
 * of cells along axis 0 (a row's cells are consecutive in the cell order), trimmed to the cells
 * that the members can reach: cell c2 is out of reach when no point of it can lie within
 * (kappa + skin) h_ab of a point of c (their distance is at least sqrt(sum_k gap2[dc_k]) and h_ab
 * is at most the mean of the two cells' largest h). Returns the number of rows. */
static int candidate_rows(const csph_sim *sim, const search_grid *s, const int c[3], int64_t (*rows)[2]) {
  const int dim = sim->dim, R = s->reach;
  const csph_grid *g = &s->g;
  const double *gap2 = s->gap2 + R;
  const double hc = s->hcell[csph_grid_index(g, c)];
  int lo[3], hi[3], cc[3];
  for (int k = 0; k < 3; ++k) {
    const int r = k < dim ? R : 0;
    lo[k] = c[k] - r > 0 ? c[k] - r : 0;
    hi[k] = c[k] + r < g->nc[k] ? c[k] + r : (int)g->nc[k] - 1;
  }
  int nrow = 0;
  for (cc[2] = lo[2]; cc[2] <= hi[2]; ++cc[2]) {
    const double g2 = gap2[cc[2] - c[2]];
    for (cc[1] = lo[1]; cc[1] <= hi[1]; ++cc[1]) {
      const double g1 = g2 + gap2[cc[1] - c[1]];
      int first = -1, last = -1;
      for (cc[0] = lo[0]; cc[0] <= hi[0]; ++cc[0]) {
        const double reach = s->half_kh * (hc + s->hcell[csph_grid_index(g, cc)]);
        if (g1 + gap2[cc[0] - c[0]] >= reach * reach) continue;
        first = first < 0 ? cc[0] : first;
        last = cc[0];
      }
      if (first < 0) continue;
      cc[0] = first;
      const int64_t j0 = sim->cell_start[csph_grid_index(g, cc)];
      cc[0] = last;
      const int64_t j1 = sim->cell_start[csph_grid_index(g, cc) + 1];
      if (j1 > j0) {
        rows[nrow][0] = j0;
        rows[nrow][1] = j1;
        ++nrow;
      }
    }
  }
  return nrow;
}

#if defined(__GNUC__)
#define FILTER_INLINE static inline __attribute__((always_inline))
#else
#define FILTER_INLINE static inline
#endif

/* Neighbours of real particle a among the candidate rows, in their order, for a dimension and a
 * fill pointer known where it is inlined: the count (fill = NULL) vectorises; the filling store
 * is unconditional (fill needs one entry of slack past the count), so the test is no branch. */
FILTER_INLINE int64_t filter_dim(const int dim, const search_grid *s, const double xa[3], double base, double half_kh,
                                 int32_t a, const int64_t (*rows)[2], int nrow, const int32_t *idx, int32_t *fill) {
  const double *x0 = s->x[0], *x1 = s->x[1], *x2 = s->x[2], *hb = s->h;
  int64_t cnt = 0;
  for (int r = 0; r < nrow; ++r) {
    int64_t part = 0;
    for (int64_t k = rows[r][0]; k < rows[r][1]; ++k) {
      double d = x0[k] - xa[0], r2 = d * d;
      if (dim > 1) {
        d = x1[k] - xa[1];
        r2 += d * d;
      }
      if (dim > 2) {
        d = x2[k] - xa[2];
        r2 += d * d;
      }
      const double reach = base + half_kh * hb[k];
      const int take = (r2 < reach * reach) & (idx[k] != a);
      if (fill) fill[cnt + part] = idx[k];
      part += take;
    }
    cnt += part;
  }
  return cnt;
}

static int64_t filter(const csph_sim *sim, const search_grid *s, int32_t a, const int64_t (*rows)[2], int nrow,
                      int32_t *fill) {
  const int64_t st = sim->stride;
  const double *x = CSPH_R(sim, X_REF), *h = CSPH_R(sim, H_REF);
  const double xa[3] = {x[a], sim->dim > 1 ? x[st + a] : 0.0, sim->dim > 2 ? x[2 * st + a] : 0.0};
  const double half_kh = 0.5 * (CSPH_KAPPA + sim->cfg.skin), base = half_kh * h[a];
  const int32_t *idx = sim->cell_item;
  switch (sim->dim) {
    case 1:
      return fill ? filter_dim(1, s, xa, base, half_kh, a, rows, nrow, idx, fill)
                  : filter_dim(1, s, xa, base, half_kh, a, rows, nrow, idx, NULL);
    case 2:
      return fill ? filter_dim(2, s, xa, base, half_kh, a, rows, nrow, idx, fill)
                  : filter_dim(2, s, xa, base, half_kh, a, rows, nrow, idx, NULL);
    default:
      return fill ? filter_dim(3, s, xa, base, half_kh, a, rows, nrow, idx, fill)
                  : filter_dim(3, s, xa, base, half_kh, a, rows, nrow, idx, NULL);
  }
}

static void cell_coords(const csph_grid *g, int64_t cell, int c[3]) {
  c[0] = (int)(cell % g->nc[0]);
  c[1] = (int)((cell / g->nc[0]) % g->nc[1]);
  c[2] = (int)(cell / (g->nc[0] * g->nc[1]));
}

/* Whether cell holds a real particle (members are sorted: ghosts come last). */
static int has_real(const csph_sim *sim, int64_t cell) {
  const int64_t j0 = sim->cell_start[cell];
  return j0 < sim->cell_start[cell + 1] && sim->cell_item[j0] < sim->n;
}

/* One pass over the cells: count (fill = 0: the lengths into nb_start[a + 1]) or fill the lists,
 * through a per-thread buffer of maxlen + 1 entries (scratch). Cells are independent. */
static void scan_cells(csph_sim *sim, const search_grid *s, int fill, int32_t *scratch, int64_t maxlen) {
  int64_t *start = sim->nb_start;
  const int64_t n = sim->n;
#pragma omp parallel num_threads(csph_team(sim->ctx, sim->n))
  {
    int64_t rows[CSPH_MAX_ROWS][2];
    int32_t *buf = fill ? scratch + (int64_t)csph_thread_id() * (maxlen + 1) : NULL;
#pragma omp for schedule(dynamic, 8)
    for (int64_t cell = 0; cell < s->g.ncell; ++cell) {
      if (!has_real(sim, cell)) continue;
      int c[3];
      cell_coords(&s->g, cell, c);
      const int nrow = candidate_rows(sim, s, c, rows);
      for (int64_t j = sim->cell_start[cell]; j < sim->cell_start[cell + 1] && sim->cell_item[j] < n; ++j) {
        const int32_t a = sim->cell_item[j];
        const int64_t len = filter(sim, s, a, (const int64_t(*)[2])rows, nrow, buf);
        if (fill) memcpy(sim->nb_list + start[a], buf, (size_t)len * sizeof(int32_t));
        else start[a + 1] = len;
      }
    }
  }
}

/* The search grid over real and ghost particles: cells, their largest h, the reach R, and copies
 * of x_ref and h_ref in the cell order (sim->cand), which the candidate rows index. */
static int make_search_grid(csph_sim *sim, search_grid *s) {
  const int64_t all = sim->n + sim->ng, st = sim->stride;
  const int dim = sim->dim;
  const double *hr = CSPH_R(sim, H_REF), *xr = CSPH_R(sim, X_REF);
  double hmax = 0.0, hsum = 0.0; /* local: the grid holds this rank's particles and its halo */
  for (int64_t i = 0; i < all; ++i) {
    hmax = hr[i] > hmax ? hr[i] : hmax;
    hsum += hr[i];
  }
  const double reach = (CSPH_KAPPA + sim->cfg.skin) * hmax;
  /* cells per reach: CELLS_PER_REACH unless h_max / h_mean reaches (CELLS_PER_REACH + 1) /
   * CELLS_PER_REACH (nearly uniform h keeps the grid, and so the lists' order, it always had) */
  const double spread = all > 0 && hsum > 0.0 ? hmax * (double)all / hsum : 1.0;
  int per_reach = (int)fmin(floor(CELLS_PER_REACH[dim] * spread), MOST_CELLS_PER_REACH[dim]);
  per_reach = per_reach > CELLS_PER_REACH[dim] ? per_reach : CELLS_PER_REACH[dim];
  csph_grid_make(sim->ctx, &s->g, xr, st, dim, all, reach / per_reach);
  CSPH_CALL(csph_grid_bin(sim, &s->g, xr, all));
  s->reach = (int)ceil(reach / s->g.cell);
  s->reach = s->reach < 1 ? 1 : s->reach;
  s->half_kh = 0.5 * (CSPH_KAPPA + sim->cfg.skin) * (1.0 + 1e-12);
  for (int dc = -s->reach; dc <= s->reach; ++dc) {
    const double gap = abs(dc) > 1 ? (abs(dc) - 1) * s->g.cell : 0.0;
    s->gap2[dc + s->reach] = gap * gap;
  }
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->cell_hmax, &sim->cell_hmax_cap, s->g.ncell, sizeof(double), "cell h"));
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->cand, &sim->cand_cap, 4 * all, sizeof(double), "neighbour candidates"));
  double *hc = sim->cell_hmax, *sx = sim->cand, *sh = sim->cand + 3 * all;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, s->g.ncell))
  for (int64_t cell = 0; cell < s->g.ncell; ++cell) {
    hc[cell] = 0.0;
    for (int64_t j = sim->cell_start[cell]; j < sim->cell_start[cell + 1]; ++j) {
      const int32_t b = sim->cell_item[j];
      for (int k = 0; k < dim; ++k) sx[k * all + j] = xr[k * st + b];
      sh[j] = hr[b];
      hc[cell] = hr[b] > hc[cell] ? hr[b] : hc[cell];
    }
  }
  for (int k = 0; k < 3; ++k) s->x[k] = sx + (k < dim ? k : 0) * all;
  s->h = sh;
  s->hcell = hc;
  return CSPH_OK;
}

/* Every list in the order of csph_boundary_key (insertion sort: lists are short and come in the
 * order of the cells, mostly sorted already along rows). */
static int canonical_order(csph_sim *sim) {
  const int64_t n = sim->n, all = n + sim->ng;
  CSPH_CALL(csph_grow(sim->ctx, &sim->scratch, &sim->scratch_cap, all * (int64_t)sizeof(int64_t), 1, "list order keys"));
  int64_t *key = (int64_t *)sim->scratch;
#pragma omp parallel num_threads(csph_team(sim->ctx, n))
  {
#pragma omp for schedule(static)
    for (int64_t b = 0; b < all; ++b) key[b] = csph_boundary_key(sim, b);
#pragma omp for schedule(dynamic, 256)
    for (int64_t a = 0; a < n; ++a) {
      int32_t *list = sim->nb_list + sim->nb_start[a];
      const int64_t len = sim->nb_start[a + 1] - sim->nb_start[a];
      for (int64_t j = 1; j < len; ++j) {
        const int32_t b = list[j];
        int64_t i = j;
        for (; i > 0 && key[list[i - 1]] > key[b]; --i) list[i] = list[i - 1];
        list[i] = b;
      }
    }
  }
  return CSPH_OK;
}

int csph_neighbors_rebuild_lists(csph_sim *sim) {
  const int64_t n = sim->n;
  CSPH_CALL(csph_halo_build(sim));
  search_grid s;
  CSPH_CALL(make_search_grid(sim, &s));
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->nb_start, &sim->nb_start_cap, n + 1, sizeof(int64_t), "neighbour offsets"));
  sim->nb_start[0] = 0;
  scan_cells(sim, &s, 0, NULL, 0);
  int64_t maxlen = 0;
  for (int64_t a = 0; a < n; ++a) {
    maxlen = sim->nb_start[a + 1] > maxlen ? sim->nb_start[a + 1] : maxlen;
    sim->nb_start[a + 1] += sim->nb_start[a];
  }
  /* slack: the lane loops read up to CSPH_LANES - 1 entries past the last list (lanes.h) */
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->nb_list, &sim->nb_cap, sim->nb_start[n] + CSPH_LANES, sizeof(int32_t),
                      "neighbour lists"));
  memset(sim->nb_list + sim->nb_start[n], 0, CSPH_LANES * sizeof(int32_t));
  CSPH_CALL(csph_grow(sim->ctx, &sim->scratch, &sim->scratch_cap,
                      (int64_t)csph_threads(sim->ctx) * (maxlen + 1) * (int64_t)sizeof(int32_t), 1, "neighbour list buffers"));
  scan_cells(sim, &s, 1, (int32_t *)sim->scratch, maxlen);
  if (csph_comm_canonical(sim)) CSPH_CALL(canonical_order(sim));
  sim->clock.rebuilds++;
  sim->lists_stale = 0;
  return CSPH_OK;
}

int64_t csph_pair_split(const csph_sim *sim, int t, int parts) {
  const int64_t n = sim->n, *start = sim->nb_start;
  if (t <= 0) return 0;
  if (t >= parts) return n;
  /* smallest a with work(0 .. a-1) = start[a] + CSPH_PARTICLE_WORK a >= t / parts of the total */
  const double goal = (double)t / parts * (double)(start[n] + CSPH_PARTICLE_WORK * n);
  int64_t lo = 0, hi = n;
  while (lo < hi) {
    const int64_t mid = lo + (hi - lo) / 2;
    if ((double)(start[mid] + CSPH_PARTICLE_WORK * mid) >= goal)
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo;
}
