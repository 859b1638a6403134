/* pitch.c - feasibility of a pitch for the U-turn circle, and the minimum pitch. */
#include "dragon/pitch.h"
#include "dragon/spiral.h"
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "par.h"

dragon_status dragon_pitch_feasible(const dragon_model_t *m, double R, double tol_t, dragon_feasibility_t *out)
{
    if (!m || !out || !(R > 0) || !isfinite(R)) return DRAGON_E_INVAL;
    memset(out, 0, sizeof *out);
    double tR;
    dragon_status s = dragon_head_time_at_radius(m, R, &tR);
    if (s != DRAGON_OK) return s;
    out->t_reach = tR;
    s = dragon_collide_first(m, 0.0, tR, tol_t, &out->hit);
    if (s == DRAGON_E_NOTFOUND) {
        out->feasible = 1;
        return DRAGON_OK;
    }
    if (s != DRAGON_OK) return s;
    out->feasible = 0;
    out->head_radius = hypot(out->hit.head_x, out->hit.head_y);
    return DRAGON_OK;
}

static dragon_status feasible_at(const dragon_model_t *base, double p, double R, double tol_t,
                                 dragon_feasibility_t *f)
{
    dragon_model_t m = *base;
    m.pitch = p;
    if (dragon_model_check(&m, NULL, 0, NULL, 0) != DRAGON_OK) return DRAGON_E_INVAL;
    return dragon_pitch_feasible(&m, R, tol_t, f);
}

#define SCAN_TOL_T 1e-6
#define MAX_SCAN 4096

/* The scan's samples are independent runs: they are spread over the machine's
   cores (par.h), and read in order after, so the result is the same as one after
   the other. */
typedef struct scan_job {
    const dragon_model_t *m;
    double R, lo, hi;
    int n;
    dragon_feasibility_t *res; /* each sample's run (its collision steers the narrowing) */
    dragon_status *status;
} scan_job;

static double scan_pitch(double lo, double hi, int n, int i)
{
    return lo + (hi - lo) * (double)i / (double)(n - 1);
}

static void scan_sample(void *arg, int i)
{
    scan_job *j = arg;
    j->status[i] = feasible_at(j->m, scan_pitch(j->lo, j->hi, j->n, i), j->R, SCAN_TOL_T, &j->res[i]);
}

/* The smallest margin of benches k and km over the approach at pitch p, looked for
   in the last @p window seconds before the head reaches R: the window sampled
   every PAIR_SAMPLE s, the least sample refined by golden section to 1e-9 s (the
   margin near its minimum in time is smooth, or has a kink where the closest
   features switch or at the arrival, and golden section finds either). A double
   estimate that steers the search; the bracket's ends are decided by
   dragon_pitch_feasible. */
#define PAIR_SAMPLE 0.25
#define PAIR_SAMPLES_MAX 4096
static dragon_status pair_min_margin(const dragon_model_t *base, double p, double R, int k, int km, double window,
                                     double *F)
{
    dragon_model_t m = *base;
    m.pitch = p;
    if (dragon_model_check(&m, NULL, 0, NULL, 0) != DRAGON_OK) return DRAGON_E_INVAL;
    m.benches = (k > km ? k : km) + 1; /* the benches behind do not move these two: the same handles, fewer links */
    double tR;
    dragon_status s = dragon_head_time_at_radius(&m, R, &tR);
    if (s != DRAGON_OK) return s;
    double t0 = fmax(0.0, tR - window);
    dragon_rect_t rk, rm;
    dragon_state_t *st = dragon_state_alloc(m.benches);
    if (!st) return DRAGON_E_NOMEM;
#define PAIR_AT(t, g)                                                            \
    do {                                                                         \
        s = dragon_state_at_time(&m, (t), st);                                   \
        if (s != DRAGON_OK) { dragon_state_free(st); return s; }                 \
        dragon_bench_rect(&m, st, k, &rk);                                       \
        dragon_bench_rect(&m, st, km, &rm);                                      \
        (g) = dragon_rect_margin(&rk, &rm, NULL);                                \
    } while (0)
    double nd = ceil((tR - t0) / PAIR_SAMPLE); /* at most PAIR_SAMPLES_MAX samples, however long the window */
    int n = nd < 1 ? 1 : nd > PAIR_SAMPLES_MAX ? PAIR_SAMPLES_MAX : (int)nd;
    double best = INFINITY, tb = tR;
    for (int i = 0; i <= n; ++i) {
        double t = i == n ? tR : t0 + (tR - t0) * (double)i / (double)n, g;
        PAIR_AT(t, g);
        if (g < best) { best = g; tb = t; }
    }
    double step = (tR - t0) / (double)n;
    double lo = fmax(t0, tb - step), hi = fmin(tR, tb + step);
    const double gr = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = hi - gr * (hi - lo), x2 = lo + gr * (hi - lo), g1, g2;
    PAIR_AT(x1, g1);
    PAIR_AT(x2, g2);
    /* to 1e-9 s, or to a few ulps of the time where doubles are coarser (a slow head
       arrives after 1e7 s), and at most 200 steps */
    for (int it = 0; it < 200 && hi - lo > fmax(1e-9, 8 * DBL_EPSILON * fabs(hi)); ++it) {
        if (g1 <= g2) { hi = x2; x2 = x1; g2 = g1; x1 = hi - gr * (hi - lo); PAIR_AT(x1, g1); }
        else { lo = x1; x1 = x2; g1 = g2; x2 = lo + gr * (hi - lo); PAIR_AT(x2, g2); }
    }
#undef PAIR_AT
    dragon_state_free(st);
    *F = fmin(best, fmin(g1, g2));
    return DRAGON_OK;
}

/* Brent-Dekker on F(p), the smallest margin of benches k and km over the
   approach (pair_min_margin), from F(*a) < 0 < F(*b) to a bracket of width
   <= tol: F = 0 where that pair starts to collide, so a graze or a contact at
   the arrival is found in a few steps where bisection takes 27. Returns 0 when
   F does not change sign on [*a, *b] (then nothing is narrowed). */
static int brent_pair(const dragon_model_t *m, double R, int k, int km, double window, double tol, double *a,
                      double *b)
{
    double xa = *a, xb = *b, fa = 0, fb = 0;
    if (pair_min_margin(m, xa, R, k, km, window, &fa) != DRAGON_OK ||
        pair_min_margin(m, xb, R, k, km, window, &fb) != DRAGON_OK || !(fa < 0) || !(fb > 0))
        return 0;
    /* xb the best estimate, xc the other end of the bracket */
    double xc = xa, fc = fa, d = xb - xa, e = d;
    for (int it = 0; it < 100; ++it) {
        if ((fb > 0) == (fc > 0)) { xc = xa; fc = fa; d = e = xb - xa; }
        if (fabs(fc) < fabs(fb)) { xa = xb; xb = xc; xc = xa; fa = fb; fb = fc; fc = fa; }
        double tol1 = 0.25 * tol, xm = 0.5 * (xc - xb);
        if (fabs(xc - xb) <= tol || fb == 0) break;
        if (fabs(e) >= tol1 && fabs(fa) > fabs(fb)) {
            double sr = fb / fa, pp, q;
            if (xa == xc) { pp = 2 * xm * sr; q = 1 - sr; }
            else {
                double qq = fa / fc, r = fb / fc;
                pp = sr * (2 * xm * qq * (qq - r) - (xb - xa) * (r - 1));
                q = (qq - 1) * (r - 1) * (sr - 1);
            }
            if (pp > 0) q = -q;
            pp = fabs(pp);
            if (2 * pp < fmin(3 * xm * q - fabs(tol1 * q), fabs(e * q))) { e = d; d = pp / q; }
            else { d = xm; e = d; }
        } else { d = xm; e = d; }
        xa = xb;
        fa = fb;
        xb += fabs(d) > tol1 ? d : (xm > 0 ? tol1 : -tol1);
        if (pair_min_margin(m, xb, R, k, km, window, &fb) != DRAGON_OK) return 0;
        if (it == 99) return 0; /* not converged: the newest point is not paired with its other end */
    }
    double lo_p = fb > 0 ? xc : xb, hi_p = fb > 0 ? xb : xc;
    if (lo_p > hi_p) { double t = lo_p; lo_p = hi_p; hi_p = t; }
    if (!(lo_p >= *a && hi_p <= *b && lo_p < hi_p)) return 0;
    *a = lo_p;
    *b = hi_p;
    return 1;
}

/* Narrows [*a, *b] (*a infeasible, *b feasible; @p fa the run at *a) towards
   width tol before the bisection. The pair that collides at *a steers
   (brent_pair); the bracket it gives is checked by a run of the whole troupe
   at each end. When another pair collides first at the feasible end, that end
   is the new infeasible one and its pair steers next, up to PAIR_ROUNDS
   pairs. An end that does not hold leaves the last ends that held to the
   bisection. */
#define PAIR_ROUNDS 6
static dragon_status refine(const dragon_model_t *m, double R, const dragon_feasibility_t *fa, double tol, double *a,
                            double *b)
{
    dragon_feasibility_t f = *fa;
    dragon_status s = DRAGON_OK;
    for (int round = 0; round < PAIR_ROUNDS && *b - *a > tol && f.hit.k >= 0 && f.hit.m >= 0; ++round) {
        double lo_p = *a, hi_p = *b;
        double window = fmax(f.t_reach - f.hit.t_hi, 0.0) + 10.0;
        if (!brent_pair(m, R, f.hit.k, f.hit.m, window, tol, &lo_p, &hi_p)) break;
        s = feasible_at(m, hi_p, R, SCAN_TOL_T, &f);
        if (s != DRAGON_OK) break;
        if (!f.feasible) { *a = hi_p; continue; } /* another pair first: it steers above hi_p */
        *b = hi_p;
        s = feasible_at(m, lo_p, R, SCAN_TOL_T, &f);
        if (s != DRAGON_OK) break;
        if (f.feasible) *b = lo_p; /* the pair's margin was out: bisect below */
        else *a = lo_p;
        break;
    }
    return s;
}

double dragon_pitch_domain_lo(const dragon_model_t *m, double R)
{
    if (!m || !(R > 0) || !isfinite(R) || m->start_turn < 1) return NAN;
    dragon_model_t q = *m;
    q.pitch = R / (double)m->start_turn;
    for (int i = 0; i < 8 && R / dragon_model_b(&q) > dragon_model_theta_start(&q); ++i) q.pitch = nextafter(q.pitch, INFINITY);
    return q.pitch;
}

dragon_status dragon_pitch_min(const dragon_model_t *m, double R, double lo, double hi, int n_scan, double tol,
                               dragon_pitch_result_t *out)
{
    if (!m || !out || !(lo > 0) || !(hi >= lo) || !isfinite(hi) || n_scan < 2 || n_scan > MAX_SCAN ||
        !(tol > 0) || !(lo >= dragon_pitch_domain_lo(m, R)))
        return DRAGON_E_INVAL;
    memset(out, 0, sizeof *out);
    out->n_scan = n_scan;
    int prev = -1, first_feasible = -1;
    double prev_p = lo;
    dragon_feasibility_t f;
    scan_job job = {m, R, lo, hi, n_scan, malloc(sizeof(dragon_feasibility_t) * (size_t)n_scan),
                    malloc(sizeof(dragon_status) * (size_t)n_scan)};
    if (!job.res || !job.status) { free(job.res); free(job.status); return DRAGON_E_NOMEM; }
    dragon_par_for(n_scan, scan_sample, &job);
    for (int i = 0; i < n_scan; ++i) {
        double p = scan_pitch(lo, hi, n_scan, i);
        if (job.status[i] != DRAGON_OK) {
            dragon_status s = job.status[i];
            free(job.res);
            free(job.status);
            return s;
        }
        const int feasible = job.res[i].feasible;
        if (prev >= 0 && feasible != prev) {
            if (out->n_flips < DRAGON_PITCH_MAX_FLIPS) out->flips[out->n_flips] = 0.5 * (p + prev_p);
            out->n_flips++;
        }
        if (feasible && first_feasible < 0) first_feasible = i;
        prev = feasible;
        prev_p = p;
    }
    if (first_feasible > 0) f = job.res[first_feasible - 1]; /* the infeasible end's run */
    free(job.res);
    free(job.status);
    out->nonmonotone = out->n_flips > 1;
    if (first_feasible < 0) return DRAGON_E_NOTFOUND;
    if (first_feasible == 0) {
        out->lo_feasible = 1;
        out->pitch_lo = out->pitch_hi = lo;
        return DRAGON_OK;
    }
    double a = scan_pitch(lo, hi, n_scan, first_feasible - 1), b = scan_pitch(lo, hi, n_scan, first_feasible);
    dragon_status s = refine(m, R, &f, tol, &a, &b);
    if (s != DRAGON_OK) return s;
    while (b - a > tol) { /* bisection: where the pair's margin does not lead to the answer */
        double mid = 0.5 * (a + b);
        if (mid <= a || mid >= b) break;
        s = feasible_at(m, mid, R, SCAN_TOL_T, &f);
        if (s != DRAGON_OK) return s;
        if (f.feasible) b = mid; else a = mid;
    }
    s = feasible_at(m, a, R, 1e-9, &f);
    if (s != DRAGON_OK) return s;
    if (f.feasible) return DRAGON_E_NOCONV; /* the scan's infeasible end turned feasible: cannot happen */
    out->pitch_lo = a;
    out->pitch_hi = b;
    out->k = f.hit.k;
    out->m = f.hit.m;
    out->contact = f.hit.contact;
    out->head_radius = f.head_radius;
    out->t_collision = f.hit.t_hi;
    return DRAGON_OK;
}
