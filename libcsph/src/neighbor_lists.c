/* neighbor_lists.c - Verlet lists (CSR over real particles) from a cell grid (METHOD 13).
 * For each cell the candidates of the cells it can reach are gathered once into a contiguous
 * buffer, and every real particle of the cell filters them with a branch-free distance test:
 * b is a neighbour of a when r_ab < (kappa + skin) h_ab at the reference positions x_ref.
 * Cells are a fraction of the largest reach (kappa + skin) h_max, and a cell pair is visited only
 * when its closest distance is below the reach of the largest h in either cell: where h varies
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

/* cells per largest reach along an axis: finer cells follow h more closely but cost more
 * cell visits, (2 R + 1)^dim per cell; in 3D the plain 27-cell stencil is kept */
static const int CELLS_PER_REACH[4] = {1, 8, 2, 1};

#define CSPH_MAX_REACH 16 /* R <= CELLS_PER_REACH + 1 */

typedef struct search_grid {
  csph_grid g;
  int reach;                            /* R: cells per axis a pair can span */
  double half_kh;                       /* (kappa + skin) / 2, with a margin against rounding */
  const double *hcell;                  /* largest reference h per cell (0 in empty cells) */
  double gap2[2 * CSPH_MAX_REACH + 1];  /* ((|dc| - 1) cell)^2 for dc = -R .. R, centred at R */
} search_grid;

typedef struct cand_buf {
  double *x[3], *h;
  int32_t *idx;
} cand_buf;

/* Candidates that the members of cell c can reach, into buf (NULL: only count); returns their
 * number. Cell c2 is skipped when no point of it can lie within (kappa + skin) h_ab of a point
 * of c: their distance is at least sqrt(sum_k gap2[dc_k]) and h_ab is at most the mean of the
 * two cells' largest h. */
static int64_t gather(const csph_sim *sim, const search_grid *s, const int c[3], const cand_buf *buf) {
  const int dim = sim->dim, R = s->reach;
  const int64_t st = sim->stride;
  const csph_grid *g = &s->g;
  const double *x = CSPH_R(sim, X_REF), *h = CSPH_R(sim, H_REF), *gap2 = s->gap2 + R;
  const double hc = s->hcell[csph_grid_index(g, c)];
  int lo[3], hi[3], cc[3];
  for (int k = 0; k < 3; ++k) {
    const int r = k < dim ? R : 0;
    lo[k] = c[k] - r > 0 ? c[k] - r : 0;
    hi[k] = c[k] + r < g->nc[k] ? c[k] + r : (int)g->nc[k] - 1;
  }
  int64_t m = 0;
  for (cc[2] = lo[2]; cc[2] <= hi[2]; ++cc[2]) {
    const double g2 = gap2[cc[2] - c[2]];
    for (cc[1] = lo[1]; cc[1] <= hi[1]; ++cc[1]) {
      const double g1 = g2 + gap2[cc[1] - c[1]];
      for (cc[0] = lo[0]; cc[0] <= hi[0]; ++cc[0]) {
        const int64_t cell = csph_grid_index(g, cc);
        const double reach = s->half_kh * (hc + s->hcell[cell]);
        if (g1 + gap2[cc[0] - c[0]] >= reach * reach) continue;
        const int64_t j0 = sim->cell_start[cell], j1 = sim->cell_start[cell + 1];
        if (!buf) {
          m += j1 - j0;
          continue;
        }
        for (int64_t j = j0; j < j1; ++j, ++m) {
          const int32_t b = sim->cell_item[j];
          for (int k = 0; k < dim; ++k) buf->x[k][m] = x[k * st + b];
          buf->h[m] = h[b];
          buf->idx[m] = b;
        }
      }
    }
  }
  return m;
}

/* Neighbours of real particle a among the m candidates; fill = NULL only counts. */
static int64_t filter(const csph_sim *sim, int64_t a, const cand_buf *buf, int64_t m, int32_t *fill) {
  const int dim = sim->dim;
  const int64_t st = sim->stride;
  const double *x = CSPH_R(sim, X_REF), *h = CSPH_R(sim, H_REF);
  const double xa0 = x[a], xa1 = dim > 1 ? x[st + a] : 0.0, xa2 = dim > 2 ? x[2 * st + a] : 0.0;
  const double half_kh = 0.5 * (CSPH_KAPPA + sim->cfg.skin), base = half_kh * h[a];
  const double *x0 = buf->x[0], *x1 = buf->x[1], *x2 = buf->x[2], *hb = buf->h;
  int64_t cnt = 0;
  for (int64_t k = 0; k < m; ++k) {
    double d = x0[k] - xa0, r2 = d * d;
    if (dim > 1) {
      d = x1[k] - xa1;
      r2 += d * d;
    }
    if (dim > 2) {
      d = x2[k] - xa2;
      r2 += d * d;
    }
    const double reach = base + half_kh * hb[k];
    const int take = r2 < reach * reach && buf->idx[k] != a;
    if (fill && take) fill[cnt] = buf->idx[k];
    cnt += take;
  }
  return cnt;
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

/* Largest candidate count of any cell holding a real particle (sizes this rank's buffers). */
static int64_t max_candidates(const csph_sim *sim, const search_grid *s) {
  int64_t best = 0;
#pragma omp parallel for schedule(dynamic, 64) num_threads(csph_team(sim->ctx, sim->n)) reduction(max : best)
  for (int64_t cell = 0; cell < s->g.ncell; ++cell) {
    if (!has_real(sim, cell)) continue;
    int c[3];
    cell_coords(&s->g, cell, c);
    const int64_t m = gather(sim, s, c, NULL);
    best = m > best ? m : best;
  }
  return best;
}

static cand_buf thread_buffer(const csph_sim *sim, int64_t mcap) {
  cand_buf buf;
  double *base = sim->cand + (int64_t)csph_thread_id() * mcap * 5;
  for (int k = 0; k < 3; ++k) buf.x[k] = base + k * mcap;
  buf.h = base + 3 * mcap;
  buf.idx = (int32_t *)(base + 4 * mcap);
  return buf;
}

/* One pass over the cells: count (fill = 0) or fill the lists. Cells are independent. */
static void scan_cells(csph_sim *sim, const search_grid *s, int64_t mcap, int fill) {
  int64_t *start = sim->nb_start;
  const int64_t n = sim->n;
#pragma omp parallel for schedule(dynamic, 8) num_threads(csph_team(sim->ctx, sim->n))
  for (int64_t cell = 0; cell < s->g.ncell; ++cell) {
    if (!has_real(sim, cell)) continue;
    const cand_buf buf = thread_buffer(sim, mcap);
    int c[3];
    cell_coords(&s->g, cell, c);
    const int64_t m = gather(sim, s, c, &buf);
    for (int64_t j = sim->cell_start[cell]; j < sim->cell_start[cell + 1] && sim->cell_item[j] < n; ++j) {
      const int32_t a = sim->cell_item[j];
      if (fill) filter(sim, a, &buf, m, sim->nb_list + start[a]);
      else start[a + 1] = filter(sim, a, &buf, m, NULL);
    }
  }
}

/* The search grid over real and ghost particles: cells, their largest h, the reach R. */
static int make_search_grid(csph_sim *sim, search_grid *s) {
  const int64_t all = sim->n + sim->ng;
  const double *hr = CSPH_R(sim, H_REF);
  double hmax = 0.0; /* local: the grid holds this rank's particles and its halo */
  for (int64_t i = 0; i < all; ++i) hmax = hr[i] > hmax ? hr[i] : hmax;
  const double reach = (CSPH_KAPPA + sim->cfg.skin) * hmax;
  csph_grid_make(sim->ctx, &s->g, CSPH_R(sim, X_REF), sim->stride, sim->dim, all, reach / CELLS_PER_REACH[sim->dim]);
  CSPH_CALL(csph_grid_bin(sim, &s->g, CSPH_R(sim, X_REF), all));
  s->reach = (int)ceil(reach / s->g.cell);
  s->reach = s->reach < 1 ? 1 : s->reach;
  s->half_kh = 0.5 * (CSPH_KAPPA + sim->cfg.skin) * (1.0 + 1e-12);
  for (int dc = -s->reach; dc <= s->reach; ++dc) {
    const double gap = abs(dc) > 1 ? (abs(dc) - 1) * s->g.cell : 0.0;
    s->gap2[dc + s->reach] = gap * gap;
  }
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->cell_hmax, &sim->cell_hmax_cap, s->g.ncell, sizeof(double), "cell h"));
  double *hc = sim->cell_hmax;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, s->g.ncell))
  for (int64_t cell = 0; cell < s->g.ncell; ++cell) {
    hc[cell] = 0.0;
    for (int64_t j = sim->cell_start[cell]; j < sim->cell_start[cell + 1]; ++j) {
      const double hb = hr[sim->cell_item[j]];
      hc[cell] = hb > hc[cell] ? hb : hc[cell];
    }
  }
  s->hcell = hc;
  return CSPH_OK;
}

/* Every list in the order of csph_boundary_key (insertion sort: lists are short and come in the
 * order of the cells, mostly sorted already along rows). */
static int canonical_order(csph_sim *sim) {
  const int64_t n = sim->n, all = n + sim->ng;
  CSPH_CALL(csph_grow(sim->ctx, &sim->scratch, &sim->scratch_cap, all, sizeof(int64_t), "list order keys"));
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
  const int64_t mcap = max_candidates(sim, &s) + 8;
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->cand, &sim->cand_cap, (int64_t)csph_threads(sim->ctx) * mcap * 5,
                      sizeof(double), "neighbour candidates"));
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->nb_start, &sim->nb_start_cap, n + 1, sizeof(int64_t), "neighbour offsets"));
  sim->nb_start[0] = 0;
  scan_cells(sim, &s, mcap, 0);
  for (int64_t a = 0; a < n; ++a) sim->nb_start[a + 1] += sim->nb_start[a];
  /* slack: the lane loops read up to CSPH_LANES - 1 entries past the last list (lanes.h) */
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->nb_list, &sim->nb_cap, sim->nb_start[n] + CSPH_LANES, sizeof(int32_t),
                      "neighbour lists"));
  memset(sim->nb_list + sim->nb_start[n], 0, CSPH_LANES * sizeof(int32_t));
  scan_cells(sim, &s, mcap, 1);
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
