/* spiral.c - Archimedean spiral geometry, closed-form arc length and its inverse. */
#include "dragon/spiral.h"
#include <float.h>
#include <math.h>

void dragon_spiral_point(double b, double theta, double xy[2])
{
    double s = sin(theta), c = cos(theta);
    xy[0] = b * theta * c;
    xy[1] = b * theta * s;
}

void dragon_spiral_dpoint(double b, double theta, double dxy[2])
{
    double s = sin(theta), c = cos(theta);
    dxy[0] = b * (c - theta * s);
    dxy[1] = b * (s + theta * c);
}

double dragon_spiral_arclength(double b, double theta)
{
    return 0.5 * b * (theta * sqrt(1.0 + theta * theta) + asinh(theta));
}

dragon_status dragon_spiral_theta_of_arclength(double b, double s, double *theta, double *residual)
{
    if (!theta || !(b > 0.0) || !isfinite(b) || !(s >= 0.0) || !isfinite(s)) return DRAGON_E_INVAL;
    if (s == 0.0) {
        *theta = 0.0;
        if (residual) *residual = 0.0;
        return DRAGON_OK;
    }
    /* S(theta) >= b theta^2 / 2, so the root is <= sqrt(2 s / b); S is convex and
       increasing, so Newton from above decreases monotonically to the root. */
    double lo = 0.0, hi = sqrt(2.0 * s / b) + 1.0;
    double th = sqrt(2.0 * s / b);
    double f = dragon_spiral_arclength(b, th) - s;
    for (int it = 0; it < 100; ++it) {
        if (f > 0) hi = th; else lo = th;
        double df = b * sqrt(1.0 + th * th);
        double nt = th - f / df;
        if (!(nt > lo && nt < hi)) nt = 0.5 * (lo + hi);
        double nf = dragon_spiral_arclength(b, nt) - s;
        int settled = fabs(nt - th) <= 4.0 * DBL_EPSILON * fabs(nt);
        th = nt;
        f = nf;
        if (settled || f == 0.0) {
            *theta = th;
            if (residual) *residual = fabs(f);
            return fabs(f) <= 64.0 * DBL_EPSILON * s + 1e-300 ? DRAGON_OK : DRAGON_E_NOCONV;
        }
    }
    *theta = th;
    if (residual) *residual = fabs(f);
    return DRAGON_E_NOCONV;
}

dragon_status dragon_head_theta(const dragon_model_t *m, double t, double *theta, double *thetadot)
{
    if (!m || !theta || !isfinite(t)) return DRAGON_E_INVAL;
    double b = dragon_model_b(m);
    double s0 = dragon_spiral_arclength(b, dragon_model_theta_start(m));
    double s = s0 - m->head_speed * t;
    if (!(s > 0.0)) return DRAGON_E_DOMAIN;
    dragon_status st = dragon_spiral_theta_of_arclength(b, s, theta, NULL);
    if (st != DRAGON_OK) return st;
    if (thetadot) *thetadot = -m->head_speed / (b * sqrt(1.0 + *theta * *theta));
    return DRAGON_OK;
}

dragon_status dragon_head_time_at_radius(const dragon_model_t *m, double R, double *t)
{
    if (!m || !t || !isfinite(R) || !(R > 0.0)) return DRAGON_E_INVAL;
    double b = dragon_model_b(m);
    double th0 = dragon_model_theta_start(m);
    double thR = R / b;
    if (thR > th0) return DRAGON_E_DOMAIN;
    *t = (dragon_spiral_arclength(b, th0) - dragon_spiral_arclength(b, thR)) / m->head_speed;
    return DRAGON_OK;
}
