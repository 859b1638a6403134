/* uturn.c - the U-turn path, the chain on it and the head-speed limit (dragon/uturn.h). */
#include "dragon/uturn.h"
#include "par.h"
#include "dragon/spiral.h"
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

static int finite_in(double x, double lo, double hi) { return isfinite(x) && x >= lo && x <= hi; }

/* largest |C + r e(psi)| for psi swept from a by sweep (signed) */
static double arc_max_radius(const double C[2], double r, double a, double sweep)
{
    double e0 = hypot(C[0] + r * cos(a), C[1] + r * sin(a));
    double e1 = hypot(C[0] + r * cos(a + sweep), C[1] + r * sin(a + sweep));
    double best = fmax(e0, e1);
    double psi = atan2(C[1], C[0]); /* the farthest point of the full circle */
    double lo = sweep >= 0 ? a : a + sweep, w = fabs(sweep);
    double rel = fmod(psi - lo, 2.0 * PI);
    if (rel < 0) rel += 2.0 * PI;
    if (rel <= w) best = fmax(best, hypot(C[0], C[1]) + r);
    return best;
}

static void build_pieces(dragon_uturn_t *u);

dragon_status dragon_uturn_init(double pitch, double radius, double ratio, dragon_uturn_t *u)
{
    if (!u || !finite_in(pitch, 1e-3, 1e6) || !finite_in(radius, 1e-3, 1e6) || !finite_in(ratio, 1e-3, 1e3))
        return DRAGON_E_INVAL;
    memset(u, 0, sizeof *u);
    u->pitch = pitch;
    u->radius = radius;
    u->ratio = ratio;
    u->b = pitch / (2.0 * PI);
    double th = radius / u->b;
    u->theta_a = th;
    u->s_a = dragon_spiral_arclength(u->b, th);
    dragon_spiral_point(u->b, th, u->entry);
    u->exit[0] = -u->entry[0];
    u->exit[1] = -u->entry[1];
    double dp[2];
    dragon_spiral_dpoint(u->b, th, dp);
    double n = hypot(dp[0], dp[1]);
    u->tangent[0] = -dp[0] / n; /* inward: theta decreasing */
    u->tangent[1] = -dp[1] / n;
    /* A x P'(theta) = b^2 theta^2 > 0, so A . rot90(T) > 0: the centre side is
       to the right of T and arc 1 turns clockwise (as the spiral does). */
    u->normal[0] = u->tangent[1];
    u->normal[1] = -u->tangent[0];
    double sum = radius * sqrt(1.0 + th * th) / th; /* r1 + r2 = -R^2 / (A . N) */
    u->r2 = sum / (ratio + 1.0);
    u->r1 = ratio * u->r2;
    u->alpha = 2.0 * atan(th);
    u->len1 = u->r1 * u->alpha;
    u->len2 = u->r2 * u->alpha;
    u->length = sum * u->alpha;
    for (int i = 0; i < 2; ++i) {
        u->c1[i] = u->entry[i] + u->r1 * u->normal[i];
        u->c2[i] = u->exit[i] - u->r2 * u->normal[i];
    }
    u->phi1 = atan2(-u->normal[1], -u->normal[0]);
    u->phi2 = atan2(u->normal[1], u->normal[0]) - u->alpha;
    u->joint[0] = u->c1[0] + u->r1 * cos(u->phi1 - u->alpha);
    u->joint[1] = u->c1[1] + u->r1 * sin(u->phi1 - u->alpha);
    u->max_radius = fmax(arc_max_radius(u->c1, u->r1, u->phi1, -u->alpha),
                         arc_max_radius(u->c2, u->r2, u->phi2, u->alpha));
    build_pieces(u);
    return DRAGON_OK;
}

/* The four pieces on the path's arc length (s = 0 at the entry), in closed form:
   the spiral in (open: every theta >= theta_A), arc 1, arc 2, the spiral out (open). */
static void build_pieces(dragon_uturn_t *u)
{
    dragon_piece_t *q = u->pieces;
    memset(q, 0, sizeof u->pieces);
    for (int i = 0; i < 4; ++i) q[i].rot[0] = 1;
    /* the spiral in: theta from +inf down to theta_A, s from -inf to 0 */
    q[0].kind = DRAGON_SPIRAL;
    q[0].s0 = -INFINITY;
    q[0].s1 = 0;
    q[0].b = u->b;
    q[0].th_from = INFINITY;
    q[0].th_to = u->theta_a;
    q[0].dir = -1;
    q[0].mirror = 1;
    q[0].th_min = u->theta_a;
    q[0].S_min = u->s_a;
    q[0].s_min = 0;
    /* arc 1, clockwise, from A */
    q[1].kind = DRAGON_ARC;
    q[1].s0 = 0;
    q[1].s1 = u->len1;
    q[1].r = u->r1;
    q[1].sg = -1;
    q[1].c[0] = u->c1[0];
    q[1].c[1] = u->c1[1];
    q[1].psi0 = u->phi1;
    /* arc 2, counter-clockwise, from the joint */
    q[2].kind = DRAGON_ARC;
    q[2].s0 = u->len1;
    q[2].s1 = u->length;
    q[2].r = u->r2;
    q[2].sg = 1;
    q[2].c[0] = u->c2[0];
    q[2].c[1] = u->c2[1];
    q[2].psi0 = u->phi2;
    /* the spiral out: the spiral in turned by pi, theta from theta_A up */
    q[3].kind = DRAGON_SPIRAL;
    q[3].s0 = u->length;
    q[3].s1 = INFINITY;
    q[3].b = u->b;
    q[3].th_from = u->theta_a;
    q[3].th_to = INFINITY;
    q[3].dir = 1;
    q[3].mirror = -1;
    q[3].th_min = u->theta_a;
    q[3].S_min = u->s_a;
    q[3].s_min = u->length;
    for (int i = 0; i < 4; ++i) {
        double pt[2], tg[2];
        double s0 = isfinite(q[i].s0) ? q[i].s0 : q[i].s1;
        dragon_path_t v = dragon_uturn_path(u);
        dragon_path_eval(&v, s0, pt, tg, NULL, NULL, NULL);
        memcpy(q[i].p0, pt, sizeof pt);
        memcpy(q[i].t0, tg, sizeof tg);
    }
}

dragon_path_t dragon_uturn_path(const dragon_uturn_t *u)
{
    dragon_path_t p;
    memset(&p, 0, sizeof p);
    p.n = 4;
    p.pieces = (dragon_piece_t *)u->pieces;  /* a view: dragon_path_free must not be called on it */
    p.s_begin = -INFINITY;
    p.s_end = INFINITY;
    p.start[0] = u->entry[0];
    p.start[1] = u->entry[1];
    p.heading = atan2(u->tangent[1], u->tangent[0]);
    return p;
}

dragon_piece dragon_uturn_piece(const dragon_uturn_t *u, double s)
{
    if (s < 0) return DRAGON_PIECE_IN;
    if (s < u->len1) return DRAGON_PIECE_ARC1;
    if (s < u->length) return DRAGON_PIECE_ARC2;
    return DRAGON_PIECE_OUT;
}

dragon_status dragon_uturn_eval(const dragon_uturn_t *u, double s, double xy[2], double tan[2], double *curvature)
{
    if (!u) return DRAGON_E_INVAL;
    dragon_path_t p = dragon_uturn_path(u);
    return dragon_path_eval(&p, s, xy, tan, curvature, NULL, NULL);
}

dragon_status dragon_uturn_chain(const dragon_model_t *m, const dragon_uturn_t *u, double s0, dragon_state_t *st)
{
    if (!u) return DRAGON_E_INVAL;
    dragon_path_t p = dragon_uturn_path(u);
    return dragon_path_chain(m, &p, s0, st);
}

dragon_status dragon_uturn_state_at_time(const dragon_model_t *m, const dragon_uturn_t *u, double t, dragon_state_t *st)
{
    if (!m || !isfinite(t)) return DRAGON_E_INVAL;
    dragon_status s = dragon_uturn_chain(m, u, m->head_speed * t, st);
    if (s == DRAGON_OK) st->t = t;
    return s;
}

dragon_status dragon_path_ratio_at(const dragon_model_t *m, const dragon_path_t *u, double s0, dragon_state_t *st, double *ratio,
                                   int *handle)
{
    dragon_status s = dragon_path_chain(m, u, s0, st);
    if (s != DRAGON_OK) return s;
    double best = 0;
    for (int k = 0; k < st->n_handles; ++k) best = fmax(best, st->speed[k] / st->speed[0]);
    *ratio = best;
    /* handles on one arc move rigidly with equal speeds: name the first of them */
    if (handle)
        for (int k = 0; k < st->n_handles; ++k)
            if (st->speed[k] / st->speed[0] >= best * (1.0 - 1e-12)) { *handle = k; break; }
    return DRAGON_OK;
}

typedef struct { double t, g; } sample;

static int by_g_desc(const void *a, const void *b)
{
    double ga = ((const sample *)a)->g, gb = ((const sample *)b)->g;
    return (ga < gb) - (ga > gb);
}

/* The smallest |cos| of the angle between a bench and the path's tangent at
   its rear handle, over the chain in @p st: the rear speed is the front's
   times cos(front angle) / cos(rear angle), so where this comes near zero
   (a bench lying almost across the path on a tight arc) the speed ratio of
   every handle behind spikes. */
static double min_rear_cos(const dragon_state_t *st)
{
    double c = INFINITY;
    for (int k = 0; k + 1 < st->n_handles; ++k) {
        double Dx = st->x[k + 1] - st->x[k], Dy = st->y[k + 1] - st->y[k];
        double dn = hypot(Dx, Dy) * st->speed[k + 1];
        if (!(dn > 0)) continue;
        c = fmin(c, fabs(Dx * st->vx[k + 1] + Dy * st->vy[k + 1]) / dn);
    }
    return c;
}

/* What the peak search maximises at head time t (speed v): the largest speed
   ratio, or (cos_objective) minus min_rear_cos. */
static dragon_status objective(const dragon_model_t *m, const dragon_path_t *u, double u0, dragon_state_t *st, double t,
                               int cos_objective, double *f)
{
    double r;
    dragon_status s = dragon_path_ratio_at(m, u, u0 + m->head_speed * t, st, &r, NULL);
    *f = cos_objective ? -min_rear_cos(st) : r;
    return s;
}

/* Golden-section search for the largest objective on [a, b], down to a bracket
   of tol (times max(1, |a|) if rel): its best point *x and value *f, the final
   bracket [*ra, *rb]. */
static dragon_status golden_max(const dragon_model_t *m, const dragon_path_t *u, double u0, dragon_state_t *st, double a,
                                double b, double tol, int rel, int cos_objective, double *x, double *f, double *ra,
                                double *rb, int *evals)
{
    const double gr = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = b - gr * (b - a), x2 = a + gr * (b - a), g1 = -INFINITY, g2 = -INFINITY;
    dragon_status s = objective(m, u, u0, st, x1, cos_objective, &g1);
    if (s == DRAGON_OK) s = objective(m, u, u0, st, x2, cos_objective, &g2);
    *evals += 2;
    while (s == DRAGON_OK && b - a > tol * (rel ? fmax(1.0, fabs(a)) : 1.0)) {
        if (g1 >= g2) { b = x2; x2 = x1; g2 = g1; x1 = b - gr * (b - a); s = objective(m, u, u0, st, x1, cos_objective, &g1); }
        else { a = x1; x1 = x2; g1 = g2; x2 = a + gr * (b - a); s = objective(m, u, u0, st, x2, cos_objective, &g2); }
        ++*evals;
    }
    *f = fmax(g1, g2);
    *x = g1 >= g2 ? x1 : x2;
    *ra = a;
    *rb = b;
    return s;
}

/* The largest ratio over [a, b] (head times at speed v): 16 samples of [a, b],
   keeping the best one's neighbours, three times (to (b - a) / 2048; a spike
   narrower than the scan step is not smooth enough for the golden section to
   find from the scan's samples alone), then golden section to 1e-9 s. */
static dragon_status zoom_peak(const dragon_model_t *m, const dragon_path_t *u, double u0, dragon_state_t *st, double a,
                               double b, double *gm, double *tm, double *ra, double *rb, int *evals)
{
    const double v = m->head_speed;
    dragon_status s = DRAGON_OK;
    double zbest = -1, ztm = a;
    for (int z = 0; z < 3 && s == DRAGON_OK; ++z) {
        double h = (b - a) / 16, bg = -1;
        int bi = 0;
        for (int q = 0; q <= 16 && s == DRAGON_OK; ++q) {
            double gq, tq = q == 16 ? b : a + q * h;
            s = dragon_path_ratio_at(m, u, u0 + v * tq, st, &gq, NULL);
            ++*evals;
            if (gq > bg) { bg = gq; bi = q; }
            if (gq > zbest) { zbest = gq; ztm = tq; }
        }
        double na = a + (bi > 0 ? bi - 1 : 0) * h, nb = a + (bi < 16 ? bi + 1 : 16) * h;
        a = na;
        b = nb;
    }
    if (s != DRAGON_OK) return s;
    s = golden_max(m, u, u0, st, a, b, 1e-9, 0, 0, tm, gm, ra, rb, evals);
    /* the golden section assumes one peak; where the chain jumps (a link's
       first root behind changes piece: the ratio steps from ~1 to a spike) it
       can walk off the step into the flat side: the best zoom sample stands */
    if (s == DRAGON_OK && zbest > *gm) {
        *gm = zbest;
        *tm = ztm;
        *ra = *rb = ztm;
    }
    return s;
}

/* The instant in [a, b] where min_rear_cos is least (golden section: it is
   smooth near its minimum, unlike the spike it causes), and that value. */
static dragon_status least_cos(const dragon_model_t *m, const dragon_path_t *u, double u0, dragon_state_t *st, double a,
                               double b, double *tc, double *cmin, int *evals)
{
    double f, ra, rb;
    dragon_status s = golden_max(m, u, u0, st, a, b, 1e-12, 1, 1, tc, &f, &ra, &rb, evals);
    *cmin = -f;
    return s;
}

#define PEAK_CANDIDATES 20
/* A dip of the smallest cosine is refined only below this: a bench at 75 degrees or
   more to the path's tangent at its rear handle, where the ratio's spike (it grows
   like 1 / cos) becomes narrower than the scan can follow; above it the ratio is as
   smooth as the scan's own peaks (the contest's U-turn stays above it: its
   smallest cosine over -100..100 s is 0.31). */
#define DIP_COS 0.25

/* The scan and the candidates' zooms are independent pieces of work, spread over the
   machine's cores (par.h): the scan in SCAN_CHUNKS runs of consecutive samples, each
   chain warm-started from the one before it in its run and the run's first cold; each
   candidate's zoom from a cold chain. The results are read in order after, so they do
   not depend on the number of cores (a chain's warm start changes only its last bits). */
#define SCAN_CHUNKS 8
typedef struct ratio_job {
    const dragon_model_t *m;
    const dragon_path_t *u;
    double u0, t0, t1, step;
    int ns;
    double *g, *c;
    dragon_status *sst; /* per sample */
    /* the candidates */
    const sample *peaks, *dips;
    int np, nd;
    struct cand { dragon_status s; int used, evals; double gm, tm, a, b; } *cand;
} ratio_job;

static void scan_chunk(void *arg, int q)
{
    ratio_job *j = arg;
    const int from = (int)((long)j->ns * q / SCAN_CHUNKS), to = (int)((long)j->ns * (q + 1) / SCAN_CHUNKS);
    dragon_state_t *st = to > from ? dragon_state_alloc(j->m->benches) : NULL;
    for (int i = from; i < to; ++i) {
        double t = i + 1 == j->ns ? j->t1 : j->t0 + i * j->step;
        j->sst[i] = st ? dragon_path_ratio_at(j->m, j->u, j->u0 + j->m->head_speed * t, st, &j->g[i], NULL) : DRAGON_E_NOMEM;
        if (j->sst[i] == DRAGON_OK) j->c[i] = min_rear_cos(st);
    }
    dragon_state_free(st);
}

static void zoom_candidate(void *arg, int jc)
{
    ratio_job *j = arg;
    struct cand *o = &j->cand[jc];
    int dip = jc >= PEAK_CANDIDATES, jj = dip ? jc - PEAK_CANDIDATES : jc;
    o->used = 0;
    o->evals = 0;
    o->s = DRAGON_OK;
    if (jj >= (dip ? j->nd : j->np)) return;
    o->used = 1;
    const dragon_model_t *m = j->m;
    const dragon_path_t *u = j->u;
    const double u0 = j->u0, t0 = j->t0, t1 = j->t1, step = j->step, v = m->head_speed;
    const int ns = j->ns;
    dragon_state_t *st = dragon_state_alloc(m->benches);
    if (!st) { o->s = DRAGON_E_NOMEM; return; }
    dragon_status s = DRAGON_OK;
    int i = (int)(dip ? j->dips[jj].t : j->peaks[jj].t);
    double ta = i == 0 ? t0 : t0 + (i - 1) * step, tb = i + 1 >= ns ? t1 : fmin(t1, t0 + (i + 1) * step);
    if (dip) {
        /* the spike sits where the cosine is least; its width is about where
           the cosine has doubled: cos ~ c0 + c2 (t - tc)^2 / 2 */
        double tc, c0, e = 0, r;
        s = least_cos(m, u, u0, st, ta, tb, &tc, &c0, &o->evals);
        double w = 1e-6 * step;
        for (int z = 0; z < 40 && s == DRAGON_OK; ++z, w *= 2) {
            if (tc - w < ta && tc + w > tb) break;
            s = dragon_path_ratio_at(m, u, u0 + v * fmin(tb, tc + w), st, &r, NULL);
            ++o->evals;
            e = min_rear_cos(st);
            if (e > 2 * c0 + 1e-12) break;
        }
        ta = fmax(ta, tc - 2 * w);
        tb = fmin(tb, tc + 2 * w);
    }
    if (s == DRAGON_OK) s = zoom_peak(m, u, u0, st, ta, tb, &o->gm, &o->tm, &o->a, &o->b, &o->evals);
    o->s = s;
    dragon_state_free(st);
}

dragon_status dragon_path_max_ratio(const dragon_model_t *m, const dragon_path_t *u, double u0, double t0, double t1,
                                    double step, double limit, dragon_maxspeed_t *out)
{
    if (!m || !u || !out || !isfinite(t0) || !isfinite(t1) || !(t1 > t0) || !(step > 0) || !(limit > 0) ||
        !isfinite(limit) || (t1 - t0) / step > 1e7)
        return DRAGON_E_INVAL;
    memset(out, 0, sizeof *out);
    dragon_state_t *st = dragon_state_alloc(m->benches);
    if (!st) return DRAGON_E_NOMEM;
    int ns = (int)ceil((t1 - t0) / step) + 1;
    double *g = malloc(sizeof(double) * (size_t)ns);
    double *c = malloc(sizeof(double) * (size_t)ns);
    dragon_status *sst = malloc(sizeof(dragon_status) * (size_t)ns);
    sample *peaks = malloc(sizeof(sample) * (size_t)ns);
    sample *dips = malloc(sizeof(sample) * (size_t)ns);
    struct cand cand[2 * PEAK_CANDIDATES];
    dragon_status s = (!g || !c || !sst || !peaks || !dips) ? DRAGON_E_NOMEM : DRAGON_OK;
    double v = m->head_speed;
    int evals = 0;
    ratio_job job = {m, u, u0, t0, t1, step, ns, g, c, sst, peaks, dips, 0, 0, cand};
    if (s == DRAGON_OK) dragon_par_for(SCAN_CHUNKS, scan_chunk, &job);
    /* as one after the other: the first sample that failed ends the scan */
    for (int i = 0; i < ns && s == DRAGON_OK; ++i, ++evals) s = sst[i];
    /* candidates: the scan's local maxima of the ratio, and its local minima of
       min_rear_cos (a spike narrower than the scan step shows there first) */
    int np = 0, nd = 0;
    for (int i = 0; i < ns && s == DRAGON_OK; ++i) {
        int left = i == 0 || g[i] >= g[i - 1], right = i + 1 == ns || g[i] >= g[i + 1];
        if (left && right) { peaks[np].t = i; peaks[np].g = g[i]; ++np; }
        int cl = i == 0 || c[i] <= c[i - 1], cr = i + 1 == ns || c[i] <= c[i + 1];
        if (cl && cr && c[i] < DIP_COS) { dips[nd].t = i; dips[nd].g = -c[i]; ++nd; }
    }
    if (s == DRAGON_OK) {
        qsort(peaks, (size_t)np, sizeof *peaks, by_g_desc);
        qsort(dips, (size_t)nd, sizeof *dips, by_g_desc); /* the smallest cosines first */
        job.np = np;
        job.nd = nd;
        dragon_par_for(2 * PEAK_CANDIDATES, zoom_candidate, &job);
    }
    double best = -1, bt = 0, blo = 0, bhi = 0, lip = 0;
    for (int j = 0; j < 2 * PEAK_CANDIDATES && s == DRAGON_OK; ++j) {
        if (!cand[j].used) continue;
        evals += cand[j].evals;
        s = cand[j].s;
        if (s != DRAGON_OK) break;
        int dip = j >= PEAK_CANDIDATES, jj = dip ? j - PEAK_CANDIDATES : j;
        int i = (int)(dip ? dips[jj].t : peaks[jj].t);
        if (cand[j].gm > best) {
            best = cand[j].gm;
            bt = cand[j].tm;
            blo = cand[j].a;
            bhi = cand[j].b;
            double ga = i > 0 ? g[i - 1] : g[i], gb = i + 1 < ns ? g[i + 1] : g[i];
            lip = fmax(fabs(best - ga), fabs(best - gb)) / step;
        }
    }
    if (s == DRAGON_OK && best > 0) {
        int k = 0;
        double r;
        s = dragon_path_ratio_at(m, u, u0 + v * bt, st, &r, &k);
        ++evals;
        out->ratio_lo = best;
        out->ratio_hi = best + lip * (bhi - blo) + 4.0 * DBL_EPSILON * best;
        out->speed_lo = limit / out->ratio_hi;
        out->speed_hi = limit / out->ratio_lo;
        out->t_lo = blo;
        out->t_hi = bhi;
        out->handle = k;
        out->handle_last = k;
        while (out->handle_last + 1 < st->n_handles && st->speed[out->handle_last + 1] >= st->speed[k] * (1.0 - 1e-12))
            ++out->handle_last;
        out->piece = st->piece[k];
    }
    out->samples = evals;
    free(g);
    free(c);
    free(sst);
    free(peaks);
    free(dips);
    dragon_state_free(st);
    return s;
}

/* v M(v) - limit at head speed v, both ways round: lo with ratio_lo, hi with ratio_hi */
static dragon_status limit_gap(const dragon_model_t *m, const dragon_path_t *u, double u0, double t0, double t1, double step,
                               double limit, double v, double *lo, double *hi, dragon_maxspeed_t *r)
{
    dragon_model_t mv = *m;
    mv.head_speed = v;
    dragon_status s = dragon_path_max_ratio(&mv, u, u0, t0, t1, step, limit, r);
    if (s != DRAGON_OK) return s;
    *lo = v * r->ratio_lo - limit;
    *hi = v * r->ratio_hi - limit;
    return DRAGON_OK;
}

dragon_status dragon_path_speed_limit(const dragon_model_t *m, const dragon_path_t *u, double u0, double t0, double t1,
                                      double step, double limit, dragon_maxspeed_t *out)
{
    if (!m || !u || !out || !(t0 <= 0) || !(t1 >= 0) || !(t1 > t0) || !(m->head_speed > 0)) return DRAGON_E_INVAL;
    dragon_maxspeed_t r;
    double lo, hi;
    int samples = 0;
    /* the fixed point v = limit / M(v): exact as soon as the peak stays inside the
       window (M constant near the answer), which is the usual case */
    double v = m->head_speed;
    for (int it = 0; it < 6; ++it) {
        dragon_status s = limit_gap(m, u, u0, t0, t1, step, limit, v, &lo, &hi, &r);
        samples += r.samples;
        if (s != DRAGON_OK) return s;
        if (lo <= 0 && hi >= 0) {  /* v is inside its own bracket: self-consistent */
            *out = r;
            out->samples = samples;
            /* the peak's instant at the model's head speed, as dragon_maxspeed_t says */
            out->t_lo *= v / m->head_speed;
            out->t_hi *= v / m->head_speed;
            return DRAGON_OK;
        }
        v = 0.5 * (r.speed_lo + r.speed_hi);
    }
    /* a peak at the window's edge moves with v: bisect v M(v) - limit (increasing
       in v: the window of positions v [t0, t1] grows with v since t0 <= 0 <= t1) */
    double a = v, b = v, vr = v;  /* vr: the speed r was last evaluated at */
    if (limit_gap(m, u, u0, t0, t1, step, limit, v, &lo, &hi, &r)) return DRAGON_E_NOTFOUND;
    samples += r.samples;
    /* widen one way only: after widening up, b's evaluation has lo > 0 and must
       not send the bracket down again (audit seed 1, claim 5 of min_pitch and
       max_head_speed: [a, b] ended below the feasible a) */
    int up = hi < 0;
    for (int i = 0; i < 60 && hi < 0; ++i) {
        a = b;
        b *= 2;
        if (limit_gap(m, u, u0, t0, t1, step, limit, vr = b, &lo, &hi, &r)) return DRAGON_E_NOTFOUND;
        samples += r.samples;
    }
    for (int i = 0; i < 60 && !up && lo > 0; ++i) {
        b = a;
        a *= 0.5;
        if (limit_gap(m, u, u0, t0, t1, step, limit, vr = a, &lo, &hi, &r)) return DRAGON_E_NOTFOUND;
        samples += r.samples;
    }
    for (int i = 0; i < 80 && b - a > 1e-13 * b; ++i) {
        double c = 0.5 * (a + b);
        dragon_status s = limit_gap(m, u, u0, t0, t1, step, limit, vr = c, &lo, &hi, &r);
        samples += r.samples;
        if (s != DRAGON_OK) return s;
        if (hi < 0) a = c;
        else if (lo > 0) b = c;
        else { /* c inside its own bracket: that bracket, within [a, b] */
            double na = fmax(a, fmin(c, r.speed_lo)), nb = fmin(b, fmax(c, r.speed_hi));
            a = na;
            b = nb;
            break;
        }
    }
    /* [a, b]: a's ratio bound keeps every handle under the limit, b's does not.
       (The bracket of the last evaluation alone is not the answer's: with the
       peak at the window's edge M changes with v. Audit seed 1, claim 2 took the
       union of the two and claimed [0.347, 1.888] m/s.) */
    if (!(r.speed_lo <= b && b <= r.speed_hi) && vr != b) { /* report the peak as seen at b */
        if (limit_gap(m, u, u0, t0, t1, step, limit, vr = b, &lo, &hi, &r)) return DRAGON_E_NOTFOUND;
        samples += r.samples;
    }
    *out = r;
    out->speed_lo = a;
    out->speed_hi = b;
    out->samples = samples;
    out->t_lo *= vr / m->head_speed;  /* the peak's instant at the model's head speed */
    out->t_hi *= vr / m->head_speed;
    return DRAGON_OK;
}

/* ---- the U-turn's: the path of dragon_uturn_path, the head at s = v t ---- */

dragon_status dragon_uturn_ratio_at(const dragon_model_t *m, const dragon_uturn_t *u, double s0, dragon_state_t *st,
                                    double *ratio, int *handle)
{
    if (!u) return DRAGON_E_INVAL;
    dragon_path_t p = dragon_uturn_path(u);
    return dragon_path_ratio_at(m, &p, s0, st, ratio, handle);
}

dragon_status dragon_uturn_max_ratio(const dragon_model_t *m, const dragon_uturn_t *u, double t0, double t1,
                                     double step, double limit, dragon_maxspeed_t *out)
{
    if (!u) return DRAGON_E_INVAL;
    dragon_path_t p = dragon_uturn_path(u);
    return dragon_path_max_ratio(m, &p, 0.0, t0, t1, step, limit, out);
}

dragon_status dragon_uturn_speed_limit(const dragon_model_t *m, const dragon_uturn_t *u, double t0, double t1,
                                       double step, double limit, dragon_maxspeed_t *out)
{
    if (!u) return DRAGON_E_INVAL;
    dragon_path_t p = dragon_uturn_path(u);
    return dragon_path_speed_limit(m, &p, 0.0, t0, t1, step, limit, out);
}
