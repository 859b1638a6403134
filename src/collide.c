/* collide.c - minimum margin over non-adjacent bench pairs; first collision instant. */
#include "dragon/collide.h"
#include "dragon/spiral.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Per-bench data for the broad phase: the rectangle as an oriented box. */
typedef struct bench_info {
    dragon_rect_t r;
    double cx, cy;   /* centre */
    double ux, uy;   /* unit axis (front to rear) */
    double hl, hw;   /* half length, half width */
    double R;        /* circumradius */
} bench_info;

static void fill_bench(const dragon_model_t *m, const dragon_state_t *st, int k, bench_info *bi)
{
    dragon_bench_rect(m, st, k, &bi->r);
    double d = dragon_model_spacing(m, k), e = m->handle_inset, w = 0.5 * m->width;
    double dx = st->x[k + 1] - st->x[k], dy = st->y[k + 1] - st->y[k];
    double L = hypot(dx, dy);
    bi->cx = 0.5 * (st->x[k] + st->x[k + 1]);
    bi->cy = 0.5 * (st->y[k] + st->y[k + 1]);
    bi->ux = dx / L;
    bi->uy = dy / L;
    bi->hl = 0.5 * d + e;
    bi->hw = w;
    bi->R = hypot(bi->hl, w);
}

/* Separating-axis lower bound on the distance between two oriented boxes:
   along each of the four box axes a, |(c_j - c_i).a| - r_i(a) - r_j(a) is at
   most the distance between the boxes (and negative when they overlap). */
static double obb_lower_bound(const bench_info *a, const bench_info *b)
{
    double dx = b->cx - a->cx, dy = b->cy - a->cy;
    double axes[4][2] = {{a->ux, a->uy}, {-a->uy, a->ux}, {b->ux, b->uy}, {-b->uy, b->ux}};
    double best = -INFINITY;
    for (int i = 0; i < 4; ++i) {
        double ax = axes[i][0], ay = axes[i][1];
        double ra = a->hl * fabs(a->ux * ax + a->uy * ay) + a->hw * fabs(-a->uy * ax + a->ux * ay);
        double rb = b->hl * fabs(b->ux * ax + b->uy * ay) + b->hw * fabs(-b->uy * ax + b->ux * ay);
        double s = fabs(dx * ax + dy * ay) - ra - rb;
        if (s > best) best = s;
    }
    return best;
}

static void consider(const bench_info *bi, int i, int j, double cutoff, dragon_pair_margin_t *best)
{
    if (j < i) { int t = i; i = j; j = t; }
    if (j - i < 2) return;
    double dx = bi[i].cx - bi[j].cx, dy = bi[i].cy - bi[j].cy;
    double bound = best->margin < cutoff ? best->margin : cutoff;
    double lim = bi[i].R + bi[j].R + bound;
    /* |c_i - c_j| - R_i - R_j and the separating-axis bound are lower bounds on
       the margin: skipping a pair whose bound exceeds the best margin so far (or
       the cutoff) never loses the minimum. */
    if (dx * dx + dy * dy > lim * lim) return;
    if (obb_lower_bound(&bi[i], &bi[j]) > bound) return;
    dragon_contact_t c;
    double mg = dragon_rect_margin(&bi[i].r, &bi[j].r, &c);
    best->pairs_tested++;
    if (mg < best->margin || (mg == best->margin && (i < best->k || (i == best->k && j < best->m)))) {
        best->margin = mg;
        best->k = i;
        best->m = j;
        best->contact = c;
    }
}

/* Pairs among benches 1..N-1 whose centres are farther apart than the grid
   cell are never visited; their margin is > GRID_GAP, so when the minimum found
   exceeds GRID_GAP every pair is visited again. Bench 0 (longer) is tested
   against every bench. */
#define GRID_GAP 0.5

static dragon_status evaluate(const dragon_model_t *m, const dragon_state_t *st, double cutoff, int hk, int hm,
                              dragon_pair_margin_t *out)
{
    int N = m->benches;
    bench_info *bi = malloc(sizeof *bi * (size_t)N);
    int *cell = malloc(sizeof(int) * (size_t)(2 * N + 2));
    if (!bi || !cell) { free(bi); free(cell); return DRAGON_E_NOMEM; }
    double xmin = INFINITY, ymin = INFINITY, xmax = -INFINITY, ymax = -INFINITY, Rb = 0;
    for (int k = 0; k < N; ++k) {
        fill_bench(m, st, k, &bi[k]);
        if (k > 0) {
            xmin = fmin(xmin, bi[k].cx); xmax = fmax(xmax, bi[k].cx);
            ymin = fmin(ymin, bi[k].cy); ymax = fmax(ymax, bi[k].cy);
            Rb = fmax(Rb, bi[k].R);
        }
    }
    dragon_pair_margin_t best = {INFINITY, -1, -1, {0, 0, 0}, 0};
    if (hk >= 0 && hm >= hk + 2 && hm < N) consider(bi, hk, hm, cutoff, &best);
    for (int j = 2; j < N; ++j) consider(bi, 0, j, cutoff, &best);
    double cs = 2.0 * Rb + GRID_GAP;
    int nx = N > 1 ? (int)((xmax - xmin) / cs) + 1 : 1, ny = N > 1 ? (int)((ymax - ymin) / cs) + 1 : 1;
    long ncell = (long)nx * ny;
    int grid_ok = N > 3 && ncell <= 4L * N && isfinite(cs);
    if (grid_ok) {
        /* counting sort of benches 1..N-1 into cells */
        int *start = calloc((size_t)ncell + 1, sizeof(int));
        int *items = cell; /* N entries */
        int *cid = cell + N;
        if (!start) { free(bi); free(cell); return DRAGON_E_NOMEM; }
        for (int k = 1; k < N; ++k) {
            int gx = (int)((bi[k].cx - xmin) / cs), gy = (int)((bi[k].cy - ymin) / cs);
            if (gx >= nx) gx = nx - 1;
            if (gy >= ny) gy = ny - 1;
            cid[k] = gy * nx + gx;
            start[cid[k] + 1]++;
        }
        for (long c = 0; c < ncell; ++c) start[c + 1] += start[c];
        int *fillp = malloc(sizeof(int) * (size_t)ncell);
        if (!fillp) { free(start); free(bi); free(cell); return DRAGON_E_NOMEM; }
        for (long c = 0; c < ncell; ++c) fillp[c] = start[c];
        for (int k = 1; k < N; ++k) items[fillp[cid[k]]++] = k;
        free(fillp);
        for (int k = 1; k < N; ++k) {
            int gx = cid[k] % nx, gy = cid[k] / nx;
            for (int yy = gy - 1; yy <= gy + 1; ++yy) {
                if (yy < 0 || yy >= ny) continue;
                for (int xx = gx - 1; xx <= gx + 1; ++xx) {
                    if (xx < 0 || xx >= nx) continue;
                    int c = yy * nx + xx;
                    for (int q = start[c]; q < start[c + 1]; ++q)
                        if (items[q] > k) consider(bi, k, items[q], cutoff, &best);
                }
            }
        }
        free(start);
        if (best.margin > GRID_GAP && cutoff > GRID_GAP) grid_ok = 0; /* the rest could be smaller */
    }
    if (!grid_ok)
        for (int i = 1; i < N; ++i)
            for (int j = i + 2; j < N; ++j) consider(bi, i, j, cutoff, &best);
    free(bi);
    free(cell);
    *out = best;
    return DRAGON_OK;
}

dragon_status dragon_state_min_margin(const dragon_model_t *m, const dragon_state_t *st, double cutoff,
                                      dragon_pair_margin_t *out)
{
    if (!m || !st || !out || isnan(cutoff)) return DRAGON_E_INVAL;
    return evaluate(m, st, cutoff, -1, -1, out);
}

typedef struct tracker {
    const dragon_model_t *m;
    dragon_state_t *st;
    dragon_pair_margin_t last;
    int count;
} tracker;

static dragon_status eval_at(tracker *tr, double t)
{
    dragon_status s = dragon_state_at_time(tr->m, t, tr->st);
    if (s != DRAGON_OK) return s;
    tr->count++;
    return evaluate(tr->m, tr->st, INFINITY, tr->last.k, tr->last.m, &tr->last);
}

#define STEP_MIN 1e-4
#define STEP_MAX 1.0

dragon_status dragon_collide_first(const dragon_model_t *m, double t_from, double t_to, double tol,
                                   dragon_collision_t *out)
{
    if (!m || !out || !isfinite(t_from) || !isfinite(t_to) || !(t_to >= t_from) || !(tol >= 1e-12))
        return DRAGON_E_INVAL;
    memset(out, 0, sizeof *out);
    tracker tr = {m, dragon_state_alloc(m->benches), {INFINITY, -1, -1, {0, 0, 0}, 0}, 0};
    if (!tr.st) return DRAGON_E_NOMEM;
    dragon_status s = eval_at(&tr, t_from);
    double lo = t_from, hi = t_from;
    double glo = tr.last.margin, smallest = glo;
    if (s != DRAGON_OK) goto done;
    if (glo > 0) {
        /* Event location on g(t) = min margin: the step is the smallest of
           STEP_MAX, twice the last step, and half the time to reach zero at the
           rate g fell over the last step (at least STEP_MIN). */
        double h = STEP_MIN * 16, rate = 0.0;
        for (;;) {
            double hn = fmin(STEP_MAX, 2.0 * h);
            if (rate < 0) hn = fmin(hn, 0.5 * glo / -rate);
            h = fmax(hn, STEP_MIN);
            double tn = fmin(lo + h, t_to);
            s = eval_at(&tr, tn);
            if (s != DRAGON_OK) goto done;
            double g = tr.last.margin;
            if (g < smallest) smallest = g;
            if (g <= 0) { hi = tn; break; }
            rate = (g - glo) / (tn - lo);
            lo = tn;
            glo = g;
            if (tn >= t_to) {
                out->t_lo = t_to;
                out->margin_lo = smallest;
                out->evaluations = tr.count;
                s = DRAGON_E_NOTFOUND;
                goto done;
            }
        }
        while (hi - lo > tol) { /* bisection on the sign of g */
            double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi) break;
            s = eval_at(&tr, mid);
            if (s != DRAGON_OK) goto done;
            if (tr.last.margin <= 0) hi = mid;
            else { lo = mid; glo = tr.last.margin; }
        }
    }
    s = eval_at(&tr, hi);
    if (s != DRAGON_OK) goto done;
    out->t_lo = lo;
    out->t_hi = hi;
    out->margin_lo = glo;
    out->margin_hi = tr.last.margin;
    out->k = tr.last.k;
    out->m = tr.last.m;
    out->contact = tr.last.contact;
    out->head_x = tr.st->x[0];
    out->head_y = tr.st->y[0];
    out->head_theta = tr.st->theta[0];
    out->evaluations = tr.count;
done:
    dragon_state_free(tr.st);
    return s;
}
