/* pitch.c - feasibility of a pitch for the U-turn circle, and the minimum pitch. */
#include "dragon/pitch.h"
#include "dragon/spiral.h"
#include <math.h>
#include <string.h>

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
    for (int i = 0; i < n_scan; ++i) {
        double p = lo + (hi - lo) * (double)i / (double)(n_scan - 1);
        dragon_status s = feasible_at(m, p, R, SCAN_TOL_T, &f);
        if (s != DRAGON_OK) return s;
        if (prev >= 0 && f.feasible != prev) {
            if (out->n_flips < DRAGON_PITCH_MAX_FLIPS) out->flips[out->n_flips] = 0.5 * (p + prev_p);
            out->n_flips++;
        }
        if (f.feasible && first_feasible < 0) first_feasible = i;
        prev = f.feasible;
        prev_p = p;
    }
    out->nonmonotone = out->n_flips > 1;
    if (first_feasible < 0) return DRAGON_E_NOTFOUND;
    if (first_feasible == 0) {
        out->lo_feasible = 1;
        out->pitch_lo = out->pitch_hi = lo;
        return DRAGON_OK;
    }
    double a = lo + (hi - lo) * (double)(first_feasible - 1) / (double)(n_scan - 1);
    double b = lo + (hi - lo) * (double)first_feasible / (double)(n_scan - 1);
    while (b - a > tol) {
        double mid = 0.5 * (a + b);
        if (mid <= a || mid >= b) break;
        dragon_status s = feasible_at(m, mid, R, SCAN_TOL_T, &f);
        if (s != DRAGON_OK) return s;
        if (f.feasible) b = mid; else a = mid;
    }
    dragon_status s = feasible_at(m, a, R, 1e-9, &f);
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
