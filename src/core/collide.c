/* collide.c - minimum margin over non-adjacent bench pairs; first collision instant. */
#include "dragon/collide.h"
#include "dragon/spiral.h"
#include <math.h>
#include <stdint.h>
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

/* The bench's fixed shape: half length, half width, circumradius. */
static void fill_shape(const dragon_model_t *m, int k, bench_info *bi)
{
    bi->hl = 0.5 * dragon_model_spacing(m, k) + m->handle_inset;
    bi->hw = 0.5 * dragon_model_bench_width(m, k);
    bi->R = hypot(bi->hl, bi->hw);
}

/* The bench's centre and axis at @p st (its rectangle not: fill_rect). */
static void fill_axis(const dragon_state_t *st, int k, bench_info *bi)
{
    double dx = st->x[k + 1] - st->x[k], dy = st->y[k + 1] - st->y[k];
    double L = hypot(dx, dy);
    bi->cx = 0.5 * (st->x[k] + st->x[k + 1]);
    bi->cy = 0.5 * (st->y[k] + st->y[k + 1]);
    bi->ux = dx / L;
    bi->uy = dy / L;
}

static void fill_rect(const dragon_model_t *m, const dragon_state_t *st, int k, bench_info *bi)
{
    dragon_bench_rect(m, st, k, &bi->r);
}

/* The bench's place at @p st; its shape (fill_shape) already in @p bi. */
static void fill_place(const dragon_model_t *m, const dragon_state_t *st, int k, bench_info *bi)
{
    fill_rect(m, st, k, bi);
    fill_axis(st, k, bi);
}

static void fill_bench(const dragon_model_t *m, const dragon_state_t *st, int k, bench_info *bi)
{
    fill_shape(m, k, bi);
    fill_place(m, st, k, bi);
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

/* @p given: the benches of @p st already filled (fill_bench), or NULL */
static dragon_status evaluate_with(const dragon_model_t *m, const dragon_state_t *st, const bench_info *given,
                                   double cutoff, int hk, int hm, dragon_pair_margin_t *out)
{
    int N = m->benches;
    bench_info *own = given ? NULL : malloc(sizeof *own * (size_t)N);
    int *cell = malloc(sizeof(int) * (size_t)(3 * N + 2));
    if ((!given && !own) || !cell) { free(own); free(cell); return DRAGON_E_NOMEM; }
    const bench_info *bi = given ? given : own;
    double xmin = INFINITY, ymin = INFINITY, xmax = -INFINITY, ymax = -INFINITY, Rb = 0;
    for (int k = 0; k < N; ++k) {
        if (own) fill_bench(m, st, k, &own[k]);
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
        if (!start) { free(own); free(cell); return DRAGON_E_NOMEM; }
        for (int k = 1; k < N; ++k) {
            int gx = (int)((bi[k].cx - xmin) / cs), gy = (int)((bi[k].cy - ymin) / cs);
            if (gx >= nx) gx = nx - 1;
            if (gy >= ny) gy = ny - 1;
            cid[k] = gy * nx + gx;
            start[cid[k] + 1]++;
        }
        for (long c = 0; c < ncell; ++c) start[c + 1] += start[c];
        int *fillp = malloc(sizeof(int) * (size_t)ncell);
        if (!fillp) { free(start); free(own); free(cell); return DRAGON_E_NOMEM; }
        for (long c = 0; c < ncell; ++c) fillp[c] = start[c];
        for (int k = 1; k < N; ++k) items[fillp[cid[k]]++] = k;
        free(fillp);
        int *cand = cell + 2 * N; /* N entries */
        for (int k = 1; k < N; ++k) {
            int gx = cid[k] % nx, gy = cid[k] / nx;
            /* the pairs in visiting order whose centres are within R_k + R_j + the
               bound as k starts, without branches; consider tests them again with
               the running bound, which only falls, so the result is the same */
            const double bound0 = best.margin < cutoff ? best.margin : cutoff;
            const double xk = bi[k].cx, yk = bi[k].cy, rk = bi[k].R;
            int nc = 0;
            for (int yy = gy - 1; yy <= gy + 1; ++yy) {
                if (yy < 0 || yy >= ny) continue;
                for (int xx = gx - 1; xx <= gx + 1; ++xx) {
                    if (xx < 0 || xx >= nx) continue;
                    int c = yy * nx + xx;
                    for (int q = start[c]; q < start[c + 1]; ++q) {
                        const int j = items[q];
                        double dx = xk - bi[j].cx, dy = yk - bi[j].cy, lim = rk + bi[j].R + bound0;
                        cand[nc] = j;
                        nc += (j > k + 1) & !(dx * dx + dy * dy > lim * lim);
                    }
                }
            }
            for (int c = 0; c < nc; ++c) consider(bi, k, cand[c], cutoff, &best);
        }
        free(start);
        if (best.margin > GRID_GAP && cutoff > GRID_GAP) grid_ok = 0; /* the rest could be smaller */
    }
    if (!grid_ok)
        for (int i = 1; i < N; ++i)
            for (int j = i + 2; j < N; ++j) consider(bi, i, j, cutoff, &best);
    free(own);
    free(cell);
    *out = best;
    return DRAGON_OK;
}

/* evaluate_with over the head's and bench 1's pairs only (front_only), the benches
   filled (fill_bench). */
static void evaluate_front(const bench_info *bi, int N, double cutoff, dragon_pair_margin_t *out)
{
    dragon_pair_margin_t best = {INFINITY, -1, -1, {0, 0, 0}, 0};
    for (int i = 0; i < 2 && i < N; ++i)
        for (int j = i + 2; j < N; ++j) consider(bi, i, j, cutoff, &best);
    *out = best;
}

static dragon_status evaluate(const dragon_model_t *m, const dragon_state_t *st, double cutoff, int hk, int hm,
                              dragon_pair_margin_t *out)
{
    return evaluate_with(m, st, NULL, cutoff, hk, hm, out);
}

dragon_status dragon_state_min_margin(const dragon_model_t *m, const dragon_state_t *st, double cutoff,
                                      dragon_pair_margin_t *out)
{
    if (!m || !st || !out || isnan(cutoff)) return DRAGON_E_INVAL;
    return evaluate(m, st, cutoff, -1, -1, out);
}

dragon_status dragon_state_contacts(const dragon_model_t *m, const dragon_state_t *st, double cutoff, double *min_margin,
                                    int (*pairs)[2], int max_pairs, int *n_pairs, int *order)
{
    if (!m || !st || !min_margin || !n_pairs || isnan(cutoff) || max_pairs < 0 || (max_pairs > 0 && !pairs)) return DRAGON_E_INVAL;
    int N = m->benches;
    bench_info *bi = malloc(sizeof *bi * (size_t)N);
    int *own = order ? NULL : malloc(sizeof(int) * (size_t)N), *ord = order ? order : own;
    if (!bi || !ord) { free(bi); free(own); return DRAGON_E_NOMEM; }
    if (own)
        for (int k = 0; k < N; ++k) own[k] = k;
    double Rmax = 0;
    for (int k = 0; k < N; ++k) {
        fill_bench(m, st, k, &bi[k]);
        Rmax = fmax(Rmax, bi[k].R);
    }
    for (int a = 1; a < N; ++a) { /* insertion sort by centre x: nearly sorted from the last state */
        int k = ord[a], b = a - 1;
        while (b >= 0 && bi[ord[b]].cx > bi[k].cx) { ord[b + 1] = ord[b]; --b; }
        ord[b + 1] = k;
    }
    double best = INFINITY;
    int np = 0;
    for (int a = 0; a < N; ++a) {
        const bench_info *p = &bi[ord[a]];
        for (int b = a + 1; b < N; ++b) {
            const bench_info *q = &bi[ord[b]];
            double dx = q->cx - p->cx;
            if (dx > p->R + Rmax + cutoff) break; /* and every later one in x */
            int i = ord[a], j = ord[b];
            if (abs(i - j) < 2) continue;
            /* a lower bound of the margin above max(0, min(best, cutoff)): it neither
               overlaps nor can be the smallest margin that is reported */
            double keep = fmax(0.0, fmin(best, cutoff));
            double dy = q->cy - p->cy, lim = p->R + q->R + keep;
            if (dx * dx + dy * dy > lim * lim) continue; /* |c_i - c_j| - R_i - R_j > keep */
            if (obb_lower_bound(p, q) > keep) continue;
            double g = dragon_rect_margin(&p->r, &q->r, NULL);
            if (g < best) best = g;
            if (g <= 0) {
                if (np < max_pairs) {
                    pairs[np][0] = i < j ? i : j;
                    pairs[np][1] = i < j ? j : i;
                }
                ++np;
            }
        }
    }
    *min_margin = best <= cutoff ? best : INFINITY;
    *n_pairs = np;
    free(bi);
    free(own);
    return DRAGON_OK;
}

typedef struct tracker {
    const dragon_model_t *m;
    dragon_state_t *st;
    dragon_pair_margin_t last;
    int count;
} tracker;

/* How fast a pair's margin can shrink. Any point p of bench k moves at
   v_k + omega_k x (p - x_k), with |p - x_k| <= reach_k (the rear corners, at
   the spacing plus the inset along the axis and half the width across). Two
   points p on bench i and q on bench j therefore approach at most at
   L_ij = |v_i - v_j| + |omega_i| reach_i + |omega_j| reach_j, and the distance
   between the benches shrinks no faster than that while the speeds hold. */
typedef struct bench_motion {
    double vx, vy;   /* front handle's velocity */
    double cvx, cvy; /* the centre's velocity (the mean of the handles') */
    double omega;    /* the bench's turn rate (rad/s) */
    double w;        /* |omega| x reach */
    double speed;    /* |v| of the front handle */
} bench_motion;

/* @p reach: each bench's reach from its front handle, hypot(d + e, w / 2) */
static void fill_motion(const dragon_model_t *m, const dragon_state_t *st, const double *reach, bench_motion *bm)
{
    for (int k = 0; k < m->benches; ++k) {
        double d = dragon_model_spacing(m, k);
        double ux = (st->x[k + 1] - st->x[k]) / d, uy = (st->y[k + 1] - st->y[k]) / d;
        bm[k].vx = st->vx[k];
        bm[k].vy = st->vy[k];
        bm[k].cvx = 0.5 * (st->vx[k] + st->vx[k + 1]);
        bm[k].cvy = 0.5 * (st->vy[k] + st->vy[k + 1]);
        bm[k].omega = (ux * (st->vy[k + 1] - st->vy[k]) - uy * (st->vx[k + 1] - st->vx[k])) / d;
        bm[k].w = fabs(bm[k].omega) * reach[k];
        bm[k].speed = st->speed[k];
    }
}

/* The separating-axis bound of obb_lower_bound (a lower bound on the
   distance, exact along the best axis) with its time derivative along that
   axis. On an axis a of bench P (a turns with P: a' = omega_P a_perp), with
   D = c_Q - c_P and sigma = sign(D.a), the separation is
     f = sigma D.a - r_P(a) - hl_Q |u_Q.a| - hw_Q |u_Q_perp.a|,
   r_P(a) constant (a is P's own axis), u_Q' = omega_Q u_Q_perp and
   u_Q_perp' = -omega_Q u_Q. */
static double sat_rate(const bench_info *bi, const bench_motion *bm, int i, int j, double *rate)
{
    /* the bound: the largest of the four axes' separations (the first of equals) */
    double best = -INFINITY;
    int bside = -1, bax = 0;
    for (int side = 0; side < 2; ++side) {
        const bench_info *p = &bi[side ? j : i], *q = &bi[side ? i : j];
        double Dx = q->cx - p->cx, Dy = q->cy - p->cy;
        for (int ax = 0; ax < 2; ++ax) {
            /* a = u_P (ax 0) or its perpendicular (-uy, ux) (ax 1) */
            double axx = ax ? -p->uy : p->ux, axy = ax ? p->ux : p->uy;
            double rp = ax ? p->hw : p->hl;
            double Da = Dx * axx + Dy * axy;
            double sg = Da < 0 ? -1.0 : 1.0;
            double ua = q->ux * axx + q->uy * axy;        /* u_Q.a */
            double upa = -q->uy * axx + q->ux * axy;      /* u_Q_perp.a */
            double f = sg * Da - rp - q->hl * fabs(ua) - q->hw * fabs(upa);
            if (f > best) { best = f; bside = side; bax = ax; }
        }
    }
    /* its rate, along the axis that gave it (the same numbers as above) */
    double brate = 0.0;
    if (bside >= 0) {
        int P = bside ? j : i, Q = bside ? i : j;
        const bench_info *p = &bi[P], *q = &bi[Q];
        double Dx = q->cx - p->cx, Dy = q->cy - p->cy;
        double Dvx = bm[Q].cvx - bm[P].cvx, Dvy = bm[Q].cvy - bm[P].cvy;
        double wp = bm[P].omega, wq = bm[Q].omega;
        double axx = bax ? -p->uy : p->ux, axy = bax ? p->ux : p->uy;
        double apx = -axy, apy = axx; /* a_perp: a' = wp a_perp */
        double Da = Dx * axx + Dy * axy;
        double sg = Da < 0 ? -1.0 : 1.0;
        double ua = q->ux * axx + q->uy * axy, upa = -q->uy * axx + q->ux * axy;
        double dDa = Dvx * axx + Dvy * axy + wp * (Dx * apx + Dy * apy);
        /* (u_Q.a)' = wq u_Q_perp.a + wp u_Q.a_perp; (u_Q_perp.a)' = -wq u_Q.a + wp u_Q_perp.a_perp */
        double ua_p = q->ux * apx + q->uy * apy, upa_p = -q->uy * apx + q->ux * apy;
        double dua = wq * upa + wp * ua_p, dupa = -wq * ua + wp * upa_p;
        brate = sg * dDa - q->hl * (ua < 0 ? -dua : dua) - q->hw * (upa < 0 ? -dupa : dupa);
    }
    *rate = brate;
    return best;
}

/* The largest float at most @p x: nextafterf(x rounded, -INFINITY) where the
   rounding went up, by the float's bits (one ulp toward -infinity). */
static float float_below(double x)
{
    float u = (float)x;
    if (!((double)u > x)) return u;
    uint32_t b;
    memcpy(&b, &u, sizeof b);
    if (u > 0) b -= 1;          /* +inf gives FLT_MAX */
    else if (u < 0) b += 1;
    else b = 0x80000001u;       /* from +-0: the negative least subnormal */
    memcpy(&u, &b, sizeof u);
    return u;
}

/* The step controller's memory: for each pair looked at, when it was last
   looked at, its separation's rate then, and the time up to which its own step
   bound held (pairs are remembered for troupes of up to STEP_MEMORY_MAX benches).
   The times "until" are read for every pair the distance tests let through, so
   they have an array of their own, n x n floats (199 kB for the contest's 223
   benches), a pair's two entries (i, j) and (j, i) kept equal so that a row of
   the sweep reads one row; "seen" and "rate", read only for the pairs left for
   the batch, are kept once per pair, at (min, max). (Split from one 12-byte
   record a pair: no faster by itself, measured, but the rows' first pass then
   reads 4 bytes a pair.) */
#define STEP_MEMORY_MAX 1000
/* A rate older than this (s) is not used to estimate how fast it changes. */
#define STEP_MEMORY_AGE 10.0
/* One pair's history; times in float, rounded so that they err to the short side. */
struct pair_memory {
    float seen;  /* when last looked at (-INFINITY: never) */
    float rate;  /* its separation's rate then */
};
/* batch_gather's arrays, one of n a quantity */
enum { BQ_CX, BQ_CY, BQ_UX, BQ_UY, BQ_HL, BQ_HW, BQ_CVX, BQ_CVY, BQ_OM, BQ_SP, BQ_DT, BQ_PR, BQ_COUNT };

/* The rows' first pass (row_candidates): its scratch, and the pairs a row
   leaves for the replay, with their numbers. */
typedef struct row_scratch {
    double *gap;   /* n: the pre-filter's verdict, per place in x order: through when <= 0 */
    int *through;  /* n: the places it lets through, in order */
    double *q;     /* n x BQ_COUNT: batch_gather's arrays */
    int *cb;       /* n: the pairs left: the other bench's place in x order */
    double *cd2, *cL, *clb; /* n each: squared distance of the centres, closing speed bound, distance bound */
    double *cg, *crate, *chp; /* n each: separation, its rate, the pair's own step bound */
    double *dbl;   /* the one block of the doubles above */
    int *ints;     /* the one block of through and cb */
} row_scratch;

typedef struct stepper {
    int n;
    double *soa;         /* the benches in x order, one array of n a quantity: centre x, y,
                            circumradius, front handle's vx, vy, |omega| reach, speed bound */
    int *idx;            /* the bench at each place in x order */
    bench_info *bi;
    bench_motion *bm;
    double *reach;  /* each bench's reach from its front handle (fill_motion) */
    int *order;     /* benches sorted by centre x, kept from step to step */
    float *until;            /* n x n: the end of the step its bound allowed then (-INFINITY:
                                never); NULL for larger troupes */
    struct pair_memory *mem; /* n x n, at (min, max); NULL with until */
    double t, Rmax, smax;    /* this step's time, largest circumradius and speed bound */
    row_scratch rows;     /* the rows' first pass */
} stepper;

static void scratch_free(row_scratch *ln)
{
    free(ln->dbl);
    free(ln->ints);
    memset(ln, 0, sizeof *ln);
}

static int stepper_init(const dragon_model_t *m, stepper *sp)
{
    int n = m->benches;
    memset(sp, 0, sizeof *sp);
    sp->n = n;
    sp->bi = malloc(sizeof *sp->bi * (size_t)n);
    sp->bm = malloc(sizeof *sp->bm * (size_t)n);
    sp->order = malloc(sizeof *sp->order * (size_t)n);
    sp->idx = malloc(sizeof *sp->idx * (size_t)n);
    sp->soa = malloc(sizeof *sp->soa * (size_t)n * 7);
    sp->reach = malloc(sizeof *sp->reach * (size_t)n);
    if (!sp->bi || !sp->bm || !sp->order || !sp->idx || !sp->soa || !sp->reach) return 0;
    row_scratch *ln = &sp->rows;
    ln->dbl = malloc(sizeof(double) * (size_t)n * (7 + BQ_COUNT));
    ln->ints = malloc(sizeof(int) * (size_t)n * 2);
    if (!ln->dbl || !ln->ints) return 0;
    double **slice[8] = {&ln->gap, &ln->cd2, &ln->cL, &ln->clb, &ln->cg, &ln->crate, &ln->chp, &ln->q};
    for (int k = 0; k < 8; ++k) *slice[k] = ln->dbl + (size_t)k * (size_t)n; /* q last: n x BQ_COUNT */
    ln->through = ln->ints;
    ln->cb = ln->ints + n;
    for (int k = 0; k < n; ++k) {
        sp->order[k] = k;
        fill_shape(m, k, &sp->bi[k]);
        sp->reach[k] = hypot(dragon_model_spacing(m, k) + m->handle_inset, 0.5 * dragon_model_bench_width(m, k));
    }
    if (n <= STEP_MEMORY_MAX) {
        size_t nn = (size_t)n * (size_t)n;
        sp->mem = malloc(sizeof *sp->mem * nn);
        sp->until = malloc(sizeof *sp->until * nn);
        if (sp->mem && sp->until)
            for (size_t q = 0; q < nn; ++q) {
                sp->mem[q] = (struct pair_memory){-INFINITY, 0.0f};
                sp->until[q] = -INFINITY;
            }
        else {
            free(sp->mem);
            free(sp->until);
            sp->mem = NULL;
            sp->until = NULL;
        }
    }
    return 1;
}

static void stepper_free(stepper *sp)
{
    free(sp->bi);
    free(sp->bm);
    free(sp->order);
    free(sp->idx);
    free(sp->soa);
    free(sp->reach);
    scratch_free(&sp->rows);
    free(sp->mem);
    free(sp->until);
    memset(sp, 0, sizeof *sp);
}

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
/* built twice, for AVX2 and for the baseline, picked when the program loads: the
   pre-filter's and the batch's vector loops run 4 doubles wide where the processor
   can. The same IEEE operations in the same order (no contraction to FMA:
   -ffp-contract=off), so the same steps either way: a build without the clones
   gave byte-identical `dragon collide --json` and `dragon pitch --json` on the 17
   runs of bench/solver_identity.sh, and the baseline clone of the batch the same
   steps as the plain loop (a reviewer's run on 894 models). */
#define SAFE_STEP_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SAFE_STEP_CLONES
#endif

/* The pairs left in a row, bench i against each j = idx[cb[c]]: the other
   bench's data side by side (one array a quantity, in q), and the pair's memory
   (its last rate and when; dt = NaN where there is none). */
static void batch_gather(const stepper *sp, double *restrict q, const int *restrict cb, int nk, int i)
{
    const int N = sp->n;
    const bench_info *bi = sp->bi;
    const bench_motion *bm = sp->bm;
    for (int c = 0; c < nk; ++c) {
        const int j = sp->idx[cb[c]];
        q[BQ_CX * N + c] = bi[j].cx;
        q[BQ_CY * N + c] = bi[j].cy;
        q[BQ_UX * N + c] = bi[j].ux;
        q[BQ_UY * N + c] = bi[j].uy;
        q[BQ_HL * N + c] = bi[j].hl;
        q[BQ_HW * N + c] = bi[j].hw;
        q[BQ_CVX * N + c] = bm[j].cvx;
        q[BQ_CVY * N + c] = bm[j].cvy;
        q[BQ_OM * N + c] = bm[j].omega;
        q[BQ_SP * N + c] = bm[j].speed;
        double dt = NAN, pr = 0.0;
        if (sp->mem) {
            const struct pair_memory *pm = &sp->mem[(size_t)(i < j ? i : j) * (size_t)N + (size_t)(i < j ? j : i)];
            dt = sp->t - pm->seen;
            pr = pm->rate;
        }
        q[BQ_DT * N + c] = dt;
        q[BQ_PR * N + c] = pr;
    }
}

/* sat_rate and the pair's own step bound (step_bound) for the pairs
   batch_gather laid out, without branches: the same operations in the same
   order as theirs (the first of equal axes, NaN never the best, +-0 kept
   apart where a sign is taken), one pair a vector lane, so that the compiler runs
   them side by side in vector registers (collide.c is built without
   -ftrapping-math for this: the operations are computed either way and
   selected, which the trapping rules forbid; the values are IEEE's all the
   same). The results are bit for bit theirs: tests/test_collide.cpp runs the
   search with the plain per-pair code too and compares every step. */
SAFE_STEP_CLONES
static void batch_bounds(int N, const bench_info *P, const bench_motion *PM, const double *restrict q, int nk,
                         const double *restrict cL, double *restrict cg, double *restrict crate, double *restrict chp)
{
    const double icx = P->cx, icy = P->cy, iux = P->ux, iuy = P->uy, ihl = P->hl, ihw = P->hw;
    const double icvx = PM->cvx, icvy = PM->cvy, iom = PM->omega, isp = PM->speed;
    for (int c = 0; c < nk; ++c) {
        const double jcx = q[BQ_CX * N + c], jcy = q[BQ_CY * N + c], jux = q[BQ_UX * N + c], juy = q[BQ_UY * N + c];
        const double jhl = q[BQ_HL * N + c], jhw = q[BQ_HW * N + c], jcvx = q[BQ_CVX * N + c], jcvy = q[BQ_CVY * N + c];
        const double jom = q[BQ_OM * N + c], jsp = q[BQ_SP * N + c];
        /* the four separations, in sat_rate's order: P = i then P = j, axis u then its perpendicular */
#define BATCH_SEP(pcx, pcy, pux, puy, phl, phw, qcx, qcy, qux, quy, qhl, qhw, ax, out)                          \
    do {                                                                                                          \
        const double Dx_ = (qcx) - (pcx), Dy_ = (qcy) - (pcy);                                                   \
        const double axx_ = (ax) ? -(puy) : (pux), axy_ = (ax) ? (pux) : (puy), rp_ = (ax) ? (phw) : (phl);    \
        const double Da_ = Dx_ * axx_ + Dy_ * axy_;                                                               \
        const double sg_ = Da_ < 0 ? -1.0 : 1.0;                                                                  \
        const double ua_ = (qux) * axx_ + (quy) * axy_, upa_ = -(quy) * axx_ + (qux) * axy_;                     \
        (out) = sg_ * Da_ - rp_ - (qhl) * fabs(ua_) - (qhw) * fabs(upa_);                                        \
    } while (0)
        double f00, f01, f10, f11;
        BATCH_SEP(icx, icy, iux, iuy, ihl, ihw, jcx, jcy, jux, juy, jhl, jhw, 0, f00);
        BATCH_SEP(icx, icy, iux, iuy, ihl, ihw, jcx, jcy, jux, juy, jhl, jhw, 1, f01);
        BATCH_SEP(jcx, jcy, jux, juy, jhl, jhw, icx, icy, iux, iuy, ihl, ihw, 0, f10);
        BATCH_SEP(jcx, jcy, jux, juy, jhl, jhw, icx, icy, iux, iuy, ihl, ihw, 1, f11);
#undef BATCH_SEP
        /* the first strictly larger wins, as in sat_rate (NaN never); bs: the side
           (-1: none), ba: the axis, as doubles so that every select is one width */
        double best = -INFINITY, bs = -1.0, ba = 0.0;
        if (f00 > best) { best = f00; bs = 0.0; ba = 0.0; }
        if (f01 > best) { best = f01; bs = 0.0; ba = 1.0; }
        if (f10 > best) { best = f10; bs = 1.0; ba = 0.0; }
        if (f11 > best) { best = f11; bs = 1.0; ba = 1.0; }
        /* the rate along the axis that gave it */
        const double pcx = (bs > 0.5) ? jcx : icx, pcy = (bs > 0.5) ? jcy : icy, pux = (bs > 0.5) ? jux : iux,
                     puy = (bs > 0.5) ? juy : iuy;
        const double qcx = (bs > 0.5) ? icx : jcx, qcy = (bs > 0.5) ? icy : jcy, qux = (bs > 0.5) ? iux : jux,
                     quy = (bs > 0.5) ? iuy : juy;
        const double qhl = (bs > 0.5) ? ihl : jhl, qhw = (bs > 0.5) ? ihw : jhw;
        const double pcvx = (bs > 0.5) ? jcvx : icvx, pcvy = (bs > 0.5) ? jcvy : icvy;
        const double qcvx = (bs > 0.5) ? icvx : jcvx, qcvy = (bs > 0.5) ? icvy : jcvy;
        const double wp = (bs > 0.5) ? jom : iom, wq = (bs > 0.5) ? iom : jom;
        double Dx = qcx - pcx, Dy = qcy - pcy;
        double Dvx = qcvx - pcvx, Dvy = qcvy - pcvy;
        double axx = (ba > 0.5) ? -puy : pux, axy = (ba > 0.5) ? pux : puy;
        double apx = -axy, apy = axx;
        double Da = Dx * axx + Dy * axy;
        double sg = Da < 0 ? -1.0 : 1.0;
        double ua = qux * axx + quy * axy, upa = -quy * axx + qux * axy;
        double dDa = Dvx * axx + Dvy * axy + wp * (Dx * apx + Dy * apy);
        double ua_p = qux * apx + quy * apy, upa_p = -quy * apx + qux * apy;
        double dua = wq * upa + wp * ua_p, dupa = -wq * ua + wp * upa_p;
        double rate = sg * dDa - qhl * (ua < 0 ? -dua : dua) - qhw * (upa < 0 ? -dupa : dupa);
        rate = bs >= 0.0 ? rate : 0.0;
        const double g = best, L = cL[c];
        /* step_bound's operations */
        const double hp0 = g / (2 * L);
        double hp = L > 0 ? hp0 : INFINITY;
        double A = (fabs(iom) + fabs(jom)) * (L + isp + jsp);
        const double dt = q[BQ_DT * N + c];
        double Am = 4.0 * fabs(rate - q[BQ_PR * N + c]) / dt, A16 = A / 16.0;
        double Af = (Am > A16 || A16 != A16) ? Am : A16; /* fmax(Am, A16) */
        A = (dt > 0 && dt <= STEP_MEMORY_AGE) ? Af : A;
        double hq1 = (rate + sqrt(rate * rate + A * g)) / A, hq2 = 0.5 * g / -rate;
        double hq = A > 0 ? hq1 : rate < 0 ? hq2 : INFINITY;
        hp = hq > hp ? hq : hp;
        cg[c] = g;
        crate[c] = rate;
        chp[c] = hp;
    }
}

/* A pair's own step bound (see safe_step): separation g, its rate, closing
   speed bound L, the two benches' motions, and the pair's memory where there is one. */
static double step_bound(const stepper *sp, const bench_motion *bm, int i, int j, double g, double rate, double L)
{
    double hp = L > 0 ? g / (2 * L) : INFINITY;
    double A = (fabs(bm[i].omega) + fabs(bm[j].omega)) * (L + bm[i].speed + bm[j].speed);
    if (sp->mem) {
        const struct pair_memory *pm = &sp->mem[(size_t)(i < j ? i : j) * (size_t)sp->n + (size_t)(i < j ? j : i)];
        double dt = sp->t - pm->seen;
        if (dt > 0 && dt <= STEP_MEMORY_AGE) A = fmax(4.0 * fabs(rate - (double)pm->rate) / dt, A / 16.0);
    }
    double hq = A > 0 ? (rate + sqrt(rate * rate + A * g)) / A : rate < 0 ? 0.5 * g / -rate : INFINITY;
    if (hq > hp) hp = hq;
    return hp;
}

/* A pair looked at: its memory now says so (the pair's two entries alike). */
static void step_remember(stepper *sp, int i, int j, double rate, double hp)
{
    if (!sp->mem) return;
    const size_t N = (size_t)sp->n;
    struct pair_memory *pm = &sp->mem[(size_t)(i < j ? i : j) * N + (size_t)(i < j ? j : i)];
    pm->rate = (float)rate;
    pm->seen = (float)sp->t;
    float u = float_below(sp->t + hp);
    sp->until[(size_t)i * N + (size_t)j] = u;
    sp->until[(size_t)j * N + (size_t)i] = u;
}

/* A pair looked at, its separation g, the rate and its own step bound hp
   known: 0 if it touches; else *gmin and the memory updated, *h lowered to hp. */
static int take_pair(stepper *sp, int i, int j, double g, double rate, double hp, double *h, double *gmin)
{
    if (!(g > 0)) return 0;
    if (g < *gmin) *gmin = g;
    step_remember(sp, i, j, rate, hp);
    if (hp < *h) *h = hp;
    return 1;
}

/* The row of place a in its plain form: each pair after it in x order
   through every test, one after the other, with the running step *h (the
   definition that row_candidates and replay_row follow). Returns 0 if a pair
   looked at has separation <= 0. */
static int plain_row(stepper *sp, int a, double *h, double *gmin)
{
    const int N = sp->n;
    const double *X = sp->soa, *Y = X + N, *Rr = Y + N, *VX = Rr + N, *VY = VX + N, *W = VY + N, *S = W + N;
    const int *idx = sp->idx;
    const double Rmax = sp->Rmax, smax = sp->smax, t = sp->t;
    const int i = idx[a];
    const double si = S[a], xa = X[a], ya = Y[a], ra = Rr[a], wa = W[a], vxa = VX[a], vya = VY[a];
    for (int b = a + 1; b < N; ++b) {
        double dx = X[b] - xa;
        if (dx > ra + Rmax + 2 * *h * (si + smax)) break;
        int j = idx[b];
        if (abs(i - j) < 2) continue;
        double dy = Y[b] - ya, d2 = dx * dx + dy * dy;
        double reach = ra + Rr[b] + 2 * *h * (si + smax);
        if (d2 > reach * reach) continue;
        if (sp->until && sp->until[(size_t)i * (size_t)N + (size_t)j] >= t + *h) continue;
        double ux = vxa - VX[b], uy = vya - VY[b];
        double L = sqrt(ux * ux + uy * uy) + wa + W[b];
        double lb = sqrt(d2) - ra - Rr[b];
        if (lb >= 2 * *h * L) continue;
        double rate, g = sat_rate(sp->bi, sp->bm, i, j, &rate);
        if (!take_pair(sp, i, j, g, rate, step_bound(sp, sp->bm, i, j, g, rate, L), h, gmin)) return 0;
    }
    return 1;
}

/* The first pass over the row of place a in x order, with a step h0 at least
   the h that the replay will test the row's pairs with: lists in ln
   every pair of the row that the replay's tests could let through with such an
   h, in the row's order, with the numbers the replay and the step bound need
   (none of which depends on h). Each test below lets fewer pairs through as h
   falls (the reach, t + h and 2 h L only fall with it), so a pair it stops with
   h0, the replay would stop too.
   - The end of the row in x (X is sorted).
   - A pre-filter for lb < 2 h0 L without square roots: with A = R_i + R_j +
     2 h0 (w_i + w_j) and u = |v_i - v_j|, lb < 2 h0 L says |c_i - c_j| < A + 2 h0 u,
     so d^2 < A^2 + 4 h0^2 u^2 + 4 h0 A u <= A^2 + 4 h0^2 u^2 + 2 h0 A (u^2 + 1)
     (u <= (u^2 + 1) / 2), with room for rounding; vectorised, then compacted
     without branches.
   - The replay's tests with h0, also without branches (most pairs they stop,
     a processor could not predict): the other bench not adjacent, the centres'
     distance within the reach, the memory's bound not covering [t, t + h0],
     the distance less the circumradii below 2 h0 L.
   - Each pair's separation, its rate and its own step bound, in a batch
     (batch_bounds). A pair has one memory entry, read here before this step's
     writes, and the replay writes it at most once a step, so these are the
     numbers the replay would compute.
   Returns how many pairs it left, in ln's arrays from 0 on. */
SAFE_STEP_CLONES
static int row_candidates(const stepper *sp, row_scratch *ln, int a, double h0)
{
    const int N = sp->n;
    const double *restrict X = sp->soa, *restrict Y = X + N, *restrict Rr = Y + N, *restrict VX = Rr + N,
                           *restrict VY = VX + N, *restrict W = VY + N, *restrict S = W + N;
    const int *idx = sp->idx;
    const double Rmax = sp->Rmax, smax = sp->smax, t = sp->t;
    const int i = idx[a];
    const double si = S[a], xa = X[a], ya = Y[a], ra = Rr[a], wa = W[a], vxa = VX[a], vya = VY[a];
    int lo = a + 1, hi = N; /* the first b with X[b] - xa > its bound */
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (X[mid] - xa > ra + Rmax + 2 * h0 * (si + smax)) hi = mid; else lo = mid + 1;
    }
    const int bend = lo;
    double *restrict gap = ln->gap;
    for (int b = a + 1; b < bend; ++b) {
        double dx = X[b] - xa, dy = Y[b] - ya, ux = vxa - VX[b], uy = vya - VY[b];
        double u2 = ux * ux + uy * uy, A = ra + Rr[b] + 2 * h0 * (wa + W[b]);
        double rhs = A * A + 4 * h0 * h0 * u2 + 2 * h0 * A * (u2 + 1);
        gap[b] = dx * dx + dy * dy - (rhs * (1 + 1e-9) + 1e-12);
    }
    int *restrict through = ln->through, n_through = 0;
    for (int b = a + 1; b < bend; ++b) {
        through[n_through] = b;
        n_through += !(gap[b] > 0); /* NaN too: the exact tests decide it */
    }
    const float *urow = sp->until ? sp->until + (size_t)i * (size_t)N : NULL;
    int *restrict cb = ln->cb;
    double *restrict cd2 = ln->cd2, *restrict cL = ln->cL, *restrict clb = ln->clb;
    int nc = 0;
    for (int c = 0; c < n_through; ++c) {
        const int b = through[c], j = idx[b];
        double dx = X[b] - xa, dy = Y[b] - ya, d2 = dx * dx + dy * dy;
        double reach = ra + Rr[b] + 2 * h0 * (si + smax);
        int keep = (abs(i - j) >= 2) & !(d2 > reach * reach) & !(urow && urow[j] >= t + h0);
        cb[nc] = b;
        cd2[nc] = d2;
        nc += keep;
    }
    int nk = 0;
    for (int c = 0; c < nc; ++c) {
        const int b = cb[c];
        double ux = vxa - VX[b], uy = vya - VY[b];
        double L = sqrt(ux * ux + uy * uy) + wa + W[b];
        double lb = sqrt(cd2[c]) - ra - Rr[b];
        cb[nk] = b;
        cd2[nk] = cd2[c];
        cL[nk] = L;
        clb[nk] = lb;
        nk += !(lb >= 2 * h0 * L);
    }
    batch_gather(sp, ln->q, cb, nk, i);
    batch_bounds(N, &sp->bi[i], &sp->bm[i], ln->q, nk, cL, ln->cg, ln->crate, ln->chp);
    return nk;
}

/* The replay of the row of place a: its pairs left, in order, through every
   test with the running step *h, those looked at remembered, *h lowered to
   their step bounds. Returns 0 if a pair looked at has separation <= 0. */
static int replay_row(stepper *sp, const row_scratch *ln, int a, int n, double *h, double *gmin)
{
    const int N = sp->n;
    const double *X = sp->soa, *Rr = X + 2 * (size_t)N, *S = X + 6 * (size_t)N;
    const int i = sp->idx[a];
    const double si = S[a], xa = X[a], ra = Rr[a], t = sp->t, Rmax = sp->Rmax, smax = sp->smax;
    const float *urow = sp->until ? sp->until + (size_t)i * (size_t)N : NULL;
    for (int c = 0; c < n; ++c) {
        const int b = ln->cb[c];
        double dx = X[b] - xa;
        if (dx > ra + Rmax + 2 * *h * (si + smax)) break;
        const int j = sp->idx[b];
        double reach = ra + Rr[b] + 2 * *h * (si + smax);
        if (ln->cd2[c] > reach * reach) continue;
        if (urow && urow[j] >= t + *h) continue;
        if (ln->clb[c] >= 2 * *h * ln->cL[c]) continue;
        if (!take_pair(sp, i, j, ln->cg[c], ln->crate[c], ln->chp[c], h, gmin)) return 0;
    }
    return 1;
}

/* The pairs of the head and of bench 1 with every bench not adjacent, in index
   order, each through every test with the running step *h (those of plain_row):
   the only pairs that can collide first once the others replay their past
   (front_only). Returns 0 if a pair looked at has separation <= 0. */
static int front_pairs(stepper *sp, double *h, double *gmin)
{
    const int N = sp->n;
    const bench_info *bi = sp->bi;
    const bench_motion *bm = sp->bm;
    const double smax = sp->smax, t = sp->t;
    for (int i = 0; i < 2 && i < N; ++i) {
        const double si = bm[i].speed + bm[i].w;
        for (int j = i + 2; j < N; ++j) {
            double dx = bi[j].cx - bi[i].cx, dy = bi[j].cy - bi[i].cy, d2 = dx * dx + dy * dy;
            double reach = bi[i].R + bi[j].R + 2 * *h * (si + smax);
            if (d2 > reach * reach) continue;
            if (sp->until && sp->until[(size_t)i * (size_t)N + (size_t)j] >= t + *h) continue;
            double ux = bm[i].vx - bm[j].vx, uy = bm[i].vy - bm[j].vy;
            double L = sqrt(ux * ux + uy * uy) + bm[i].w + bm[j].w;
            double lb = sqrt(d2) - bi[i].R - bi[j].R;
            if (lb >= 2 * *h * L) continue;
            double rate, g = sat_rate(bi, bm, i, j, &rate);
            if (!take_pair(sp, i, j, g, rate, step_bound(sp, bm, i, j, g, rate, L), h, gmin)) return 0;
        }
    }
    return 1;
}

/* The step over which no non-adjacent pair is predicted to lose more than
   half its margin, up to @p hmax, from the state at time @p t. For a pair with
   separation g (the bound above), its rate g' and closing speed L, the step is
   the larger of
     g / (2 L)                       (it cannot close faster than L), and
     the root of g + g' h - A h^2 / 2 = g / 2,
   A standing for |g''|: (|omega_i| + |omega_j|) (L + |v_i| + |v_j|) (how fast
   the relative velocity can turn and change) for a pair not seen lately; for
   a pair also looked at within STEP_MEMORY_AGE, 4 x the change of its rate
   since, per second, but not below 1/16 of the first (on the contest's spiral
   the first is ~30 x the true |g''|; on tight fast coils ~1.6 x; a kink where
   the closest features switch shows as a large change and shortens the step).
   A pair whose last step bound still covers [t, t + h] is not looked at again.
   A heuristic (the speeds change over a step); dragon-verify proves or refutes
   what the search finds.
   Broad phase: sweep along x. A pair is looked at only if its centres are
   within R_i + R_j + 2 h (s_i + s_max) in x, and then only if the distance
   of its centres less the circumradii is below 2 h L: every other pair's
   margin exceeds 2 h L and its own step is at least h.
   The pairs are taken row by row (a bench against those after it in x order),
   in order, h falling as they go; which pairs are looked at depends on that
   order, and so do the memory's writes and the next steps.
   @p mode STEP_FRONT: only the head's and bench 1's pairs (front_pairs).
   STEP_PLAIN: each pair through the tests one after the other, as stated here
   (the definition, kept for the tests). STEP_ROWS: each row's first pass
   (row_candidates, with the h the row starts with) and its replay
   (replay_row), which give the same steps.
   Returns 0 if some pair looked at has separation <= 0 (the benches touch or
   overlap: the separating-axis bound is exact in its sign for two
   rectangles). *gmin: the smallest separation of the pairs looked at. */
enum { STEP_ROWS, STEP_PLAIN, STEP_FRONT };
static double safe_step(const dragon_model_t *m, const dragon_state_t *st, stepper *sp, double t,
                        double hmax, int mode, double *gmin)
{
    int N = m->benches;
    bench_info *bi = sp->bi;
    bench_motion *bm = sp->bm;
    int *order = sp->order;
    *gmin = INFINITY;
    /* their shapes: stepper_init; their rectangles only where the exact margins are
       wanted (fill_rect, before evaluate_with) */
    for (int k = 0; k < N; ++k) fill_axis(st, k, &bi[k]);
    fill_motion(m, st, sp->reach, bm);
    double smax = 0.0, Rmax = 0.0;
    for (int k = 0; k < N; ++k) {
        smax = fmax(smax, bm[k].speed + bm[k].w);
        Rmax = fmax(Rmax, bi[k].R);
    }
    sp->t = t;
    sp->Rmax = Rmax;
    sp->smax = smax;
    double h = hmax;
    if (mode == STEP_FRONT) return isfinite(smax) && front_pairs(sp, &h, gmin) ? h : 0.0;
    for (int a = 1; a < N; ++a) { /* insertion sort by centre x */
        int k = order[a], b = a - 1;
        while (b >= 0 && bi[order[b]].cx > bi[k].cx) { order[b + 1] = order[b]; --b; }
        order[b + 1] = k;
    }
    if (!isfinite(smax)) return 0.0;
    /* the sweep's data in x order, one array a quantity */
    double *restrict X = sp->soa, *restrict Y = X + N, *restrict Rr = Y + N, *restrict VX = Rr + N,
                     *restrict VY = VX + N, *restrict W = VY + N, *restrict S = W + N;
    int *idx = sp->idx;
    for (int a = 0; a < N; ++a) {
        int k = order[a];
        idx[a] = k;
        S[a] = bm[k].speed + bm[k].w;
        X[a] = bi[k].cx;
        Y[a] = bi[k].cy;
        Rr[a] = bi[k].R;
        VX[a] = bm[k].vx;
        VY[a] = bm[k].vy;
        W[a] = bm[k].w;
    }
    if (mode == STEP_PLAIN) {
        for (int a = 0; a < N; ++a)
            if (!plain_row(sp, a, &h, gmin)) return 0.0;
        return h;
    }
    /* each row's first pass with the h the row starts with, then its replay */
    for (int a = 0; a < N; ++a)
        if (!replay_row(sp, &sp->rows, a, row_candidates(sp, &sp->rows, a, h), &h, gmin)) return 0.0;
    return h;
}

static dragon_status eval_at(tracker *tr, double t)
{
    dragon_status s = dragon_state_at_time(tr->m, t, tr->st);
    if (s != DRAGON_OK) return s;
    tr->count++;
    return evaluate(tr->m, tr->st, INFINITY, tr->last.k, tr->last.m, &tr->last);
}

#define STEP_MIN 1e-4
#define STEP_MAX 1.0

/* The time shift of alike benches (docs/design.md §6). On the spiral each handle
   behind the head is the first point behind the one before at that bench's
   spacing, a function of that handle's angle alone. Where benches 1..N-1 are
   alike (the same spacing and width; the inset is the troupe's), bench k's place
   is then one function P of its front handle's angle, and bench k + m's is P of
   F^m of it: a pair (k, k + m) with k >= 2 is at time t where the pair
   (k - 1, k - 1 + m) was at a time tau when handle k - 1 had handle k's angle
   now. At a t where handle k is inward of where handle k - 1 was at t_from, for
   every k >= 2 (front_only), such a tau lies in [t_from, t) by continuity alone
   (handle k - 1 is ahead of handle k at t): whatever such a pair does, a pair
   with a smaller first index did earlier, within the search, and by induction a
   pair of the head or of bench 1. So at the steps where front_only holds (tested
   at each: near the centre a handle can move outward again) only those 2N - 5
   pairs are searched. */
static int alike_behind(const dragon_model_t *m)
{
    if (m->path || m->benches < 4) return 0;
    const double d = dragon_model_spacing(m, 1), w = dragon_model_bench_width(m, 1);
    for (int k = 2; k < m->benches; ++k)
        if (!(dragon_model_spacing(m, k) == d && dragon_model_bench_width(m, k) == w)) return 0;
    return 1;
}

/* Every handle k = 2..N-1 past (inward of) handle k - 1's angle at t_from,
   @p th_from, with room for rounding. */
static int front_only(const dragon_state_t *st, const double *th_from, int N)
{
    for (int k = 2; k < N; ++k)
        if (!(st->theta[k] < th_from[k - 1] - 1e-9 * (1.0 + fabs(th_from[k - 1])))) return 0;
    return 1;
}

/* One step into the steps' hash (FNV-1a over the bits of its length and of
   its smallest separation). */
static void hash_step(dragon_collide_opts_t *o, double h, double gmin)
{
    if (!o) return;
    uint64_t v[2];
    memcpy(&v[0], &h, sizeof h);
    memcpy(&v[1], &gmin, sizeof gmin);
    for (int k = 0; k < 2; ++k)
        for (int b = 0; b < 8; ++b) {
            o->steps_hash ^= (v[k] >> (8 * b)) & 0xffu;
            o->steps_hash *= 1099511628211ull;
        }
    o->steps++;
}

dragon_status dragon_collide_first(const dragon_model_t *m, double t_from, double t_to, double tol,
                                   dragon_collision_t *out)
{
    return dragon_collide_first_ex(m, t_from, t_to, tol, NULL, out);
}

dragon_status dragon_collide_first_ex(const dragon_model_t *m, double t_from, double t_to, double tol,
                                      dragon_collide_opts_t *opts, dragon_collision_t *out)
{
    if (!m || !out || !isfinite(t_from) || !isfinite(t_to) || !(t_to >= t_from) || !(tol >= 1e-12))
        return DRAGON_E_INVAL;
    const int plain = opts && opts->plain;
    const int shift = !(opts && opts->all_pairs) && alike_behind(m);
    double *th_from = NULL;
    int front = 0;
    if (opts) {
        opts->steps_hash = 14695981039346656037ull;
        opts->steps = 0;
        opts->front_from = NAN;
    }
    memset(out, 0, sizeof *out);
    out->jump = -1;
    tracker tr = {m, dragon_state_alloc(m->benches), {INFINITY, -1, -1, {0, 0, 0}, 0}, 0};
    if (!tr.st) return DRAGON_E_NOMEM;
    stepper sp;
    memset(&sp, 0, sizeof sp);
    dragon_status s = eval_at(&tr, t_from);
    double lo = t_from, hi = t_from;
    double glo = tr.last.margin, smallest = glo;
    if (s != DRAGON_OK) goto done;
    if (glo > 0 && shift) {
        th_from = malloc(sizeof *th_from * (size_t)tr.st->n_handles);
        if (!th_from) { s = DRAGON_E_NOMEM; goto done; }
        memcpy(th_from, tr.st->theta, sizeof *th_from * (size_t)tr.st->n_handles);
    }
    if (glo > 0) {
        /* Step control (safe_step): every close pair's separation, its rate
           and a bound on how fast it can change give a step over which none is
           predicted to lose half its margin; floored at STEP_MIN, capped at
           STEP_MAX. (Extrapolating the rate at which the smallest margin fell,
           as this search once did, steps over a second pair that closes in
           while the closest one opens: audit seed 31 claim 22, cases/regress/.) */
        if (!stepper_init(m, &sp)) { s = DRAGON_E_NOMEM; goto done; }
        /* A bracket whose safe end is not safe means the stepping went over an
           earlier, short contact (the step bound assumes speeds that change
           slowly; a bench swinging round a turn tighter than its spacing breaks
           that): the search starts again from t_from with steps capped 16 times
           lower, at most three times (random paths of the audit, --paths random). */
        double step_max = STEP_MAX, step_min = STEP_MIN;
        int restarts = 0;
    restart:;
        double gmin, gseen = INFINITY, prev = t_from;
        lo = t_from;
        front = 0;
        if (opts) opts->front_from = NAN;
        s = eval_at(&tr, lo);
        if (s != DRAGON_OK) goto done;
        double h = safe_step(m, tr.st, &sp, lo, step_max, plain ? STEP_PLAIN : STEP_ROWS, &gmin);
        hash_step(opts, h, gmin);
        for (;;) {
            if (!(h >= step_min)) h = step_min;
            double tn = fmin(lo + h, t_to);
            /* the chain alone: the separations in the step bound decide whether
               the benches touch at tn; exact margins only at a new smallest
               separation (for the report) and for the bracket below */
            s = dragon_state_at_time(m, tn, tr.st);
            if (s != DRAGON_OK) goto done;
            tr.count++;
            if (th_from) { /* at every step: near the centre a handle can move outward again */
                int was = front;
                front = front_only(tr.st, th_from, m->benches);
                if (front && !was && opts && !(opts->front_from <= tn)) opts->front_from = tn;
            }
            /* at most twice the last step: steps grow gradually, and the
               pairs the step bound must look at stay few */
            double hn = safe_step(m, tr.st, &sp, tn, fmin(step_max, 2 * h),
                                  front ? STEP_FRONT : plain ? STEP_PLAIN : STEP_ROWS, &gmin);
            hash_step(opts, hn, gmin);
            if (hn == 0.0 || gmin < gseen) {
                /* safe_step filled the benches of this state */
                /* only a margin below the smallest so far matters (a contact, or
                   the report's smallest): pairs whose bounds exceed it are skipped,
                   and `smallest` and the contact test come out as with no cutoff */
                for (int k = 0; k < m->benches; ++k) fill_rect(m, tr.st, k, &sp.bi[k]);
                if (front) evaluate_front(sp.bi, m->benches, smallest, &tr.last);
                else s = evaluate_with(m, tr.st, sp.bi, smallest, tr.last.k, tr.last.m, &tr.last);
                if (s != DRAGON_OK) goto done;
                if (tr.last.margin <= 0) { hi = tn; break; }
                if (tr.last.margin < smallest) smallest = tr.last.margin;
                if (gmin < gseen) gseen = gmin;
                if (hn == 0.0) hn = step_min; /* the bound at its limit; the margin decides */
            }
            prev = lo;
            lo = tn;
            h = hn;
            if (tn >= t_to) {
                out->t_lo = t_to;
                out->margin_lo = smallest;
                out->evaluations = tr.count;
                s = DRAGON_E_NOTFOUND;
                goto done;
            }
        }
        /* the exact margin at lo (the stepping decided its sign by the
           separation bounds; if rounding makes them disagree, lo moves back) */
        s = eval_at(&tr, lo);
        if (s != DRAGON_OK) goto done;
        glo = tr.last.margin;
        if (!(glo > 0)) {
            hi = lo;
            lo = prev;
            s = eval_at(&tr, lo);
            if (s != DRAGON_OK) goto done;
            glo = tr.last.margin;
        }
        if (!(glo > 0)) {
            if (restarts++ < 3) {
                step_max /= 16;
                step_min /= 16;
                stepper_free(&sp);
                memset(&sp, 0, sizeof sp);
                if (!stepper_init(m, &sp)) { s = DRAGON_E_NOMEM; goto done; }
                goto restart;
            }
            s = DRAGON_E_NOCONV; /* no safe instant before the contact found: say so, no bracket */
            goto done;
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
    out->jump = -1;
    if (m->path) {
        /* continuity across the bracket: every handle moves by at most its speed
           times the bracket's width (with room for rounding); a larger move is the
           first-point-behind rule switching stretches of the path */
        s = eval_at(&tr, lo);
        if (s != DRAGON_OK) goto done;
        int n = tr.st->n_handles;
        double *sl = malloc(sizeof *sl * (size_t)n * 2);
        if (!sl) { s = DRAGON_E_NOMEM; goto done; }
        for (int k = 0; k < n; ++k) { sl[k] = tr.st->theta[k]; sl[n + k] = fabs(tr.st->thetadot[k]); }
        s = eval_at(&tr, hi);
        if (s != DRAGON_OK) { free(sl); goto done; }
        for (int k = 0; k < n && out->jump < 0; ++k) {
            double v = fmax(sl[n + k], fabs(tr.st->thetadot[k]));
            if (fabs(tr.st->theta[k] - sl[k]) > 4 * v * (hi - lo) + 1e-9 * (1 + fabs(sl[k]))) {
                out->jump = k;
                out->jump_from = sl[k];
                out->jump_to = tr.st->theta[k];
            }
        }
        free(sl);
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
    free(th_from);
    stepper_free(&sp);
    dragon_state_free(tr.st);
    return s;
}
