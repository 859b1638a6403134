/* chain.c - handles behind the head (first root behind) and exact speeds. */
#include "dragon/chain.h"
#include "dragon/spiral.h"
#include "dragon/path.h"
#include <float.h>
#include <math.h>
#include <stdlib.h>

static const double PI = 3.14159265358979323846;

dragon_state_t *dragon_state_alloc(int benches)
{
    if (benches < 1) return NULL;
    dragon_state_t *s = calloc(1, sizeof *s);
    if (!s) return NULL;
    int n = benches + 1;
    double *blk = calloc((size_t)n * 8, sizeof(double));
    int *pc = calloc((size_t)n, sizeof(int));
    if (!blk || !pc) { free(blk); free(pc); free(s); return NULL; }
    s->n_handles = n;
    s->theta = blk;
    s->thetadot = blk + n;
    s->x = blk + 2 * n;
    s->y = blk + 3 * n;
    s->vx = blk + 4 * n;
    s->vy = blk + 5 * n;
    s->speed = blk + 6 * n;
    s->local = blk + 7 * n;
    s->piece = pc;
    return s;
}

void dragon_state_free(dragon_state_t *s)
{
    if (!s) return;
    free(s->theta);
    free(s->piece);
    free(s);
}

/* g(delta) = |P(theta+delta) - P(theta)|^2 / b^2 - (d/b)^2 in a cancellation-free form. */
static double link_g(double theta, double D2, double delta, double *dg)
{
    double h = 0.5 * delta;
    double sh = sin(h), ch = cos(h);
    double s2 = sh * sh;
    if (dg) *dg = 2.0 * delta + 4.0 * theta * s2 + 4.0 * theta * (theta + delta) * sh * ch;
    return delta * delta + 4.0 * theta * (theta + delta) * s2 - D2;
}

dragon_status dragon_chain_link(double b, double theta, double d, double hint, double *delta)
{
    if (!delta || !(b > 0) || !(theta >= 0) || !(d > 0) || !isfinite(theta) || !isfinite(d))
        return DRAGON_E_INVAL;
    double D = d / b, D2 = D * D;
    double lo = 0.0, hi = PI;
    /* link_g(theta, D2, PI, NULL) without its sine: sin(PI / 2) is 1.0 in double
       (1 - 2e-33 rounded; test_chain checks the library's), the same bits */
    if (!(PI * PI + 4.0 * theta * (theta + PI) * 1.0 - D2 > 0.0)) return DRAGON_E_DOMAIN;
    double x = (hint > 0.0 && hint < PI) ? hint : fmin(0.5 * PI, D / sqrt(1.0 + theta * theta));
    for (int it = 0; it < 100; ++it) {
        double dg, g = link_g(theta, D2, x, &dg);
        if (g == 0.0) { *delta = x; return DRAGON_OK; }
        if (g < 0.0) lo = x; else hi = x;
        double nx = x - g / dg;
        int newton = nx > lo && nx < hi;
        if (!newton) nx = 0.5 * (lo + hi);
        double step = fabs(nx - x);
        x = nx;
        /* Newton converges quadratically here (g' > 0, |g''/g'| <~ 1/delta): after
           a Newton step below 1e-9 delta the error is ~1e-18 delta, below an ulp.
           (Not after a bisection step: its error is the step itself.) */
        if ((newton && step <= 1e-9 * x) || step <= 2.0 * DBL_EPSILON * x || hi - lo <= 4.0 * DBL_EPSILON * x) {
            *delta = x;
            return DRAGON_OK;
        }
    }
    *delta = x;
    return DRAGON_E_NOCONV;
}

dragon_status dragon_chain_solve(const dragon_model_t *m, double theta0, double thetadot0, dragon_state_t *st)
{
    if (!m || !st || st->n_handles != m->benches + 1 || !isfinite(theta0) || !(theta0 >= 0) || !isfinite(thetadot0))
        return DRAGON_E_INVAL;
    /* the spiral is a path of one piece (path.h): the same chain as every path, its
       spiral link in closed form (dragon_chain_link), angles kept as angles */
    double b = dragon_model_b(m);
    dragon_piece_t q;
    dragon_path_spiral_piece(b, &q);
    dragon_path_t p = {1, &q, {0, 0}, 0, -INFINITY, 0};
    double v0 = -thetadot0 * b * sqrt(1.0 + theta0 * theta0); /* ds/dt: s = -S(theta) */
    /* s0 (the head's arc length) is read only when angles are not kept as angles */
    return dragon_path_chain_from(m, &p, 0, theta0, 0.0, v0, 1, st);
}

dragon_status dragon_state_at_time(const dragon_model_t *m, double t, dragon_state_t *st)
{
    if (m && m->path) {
        /* on a path: the head at arc length path_head + v t (dragon/path.h) */
        if (!isfinite(t)) return DRAGON_E_INVAL;
        dragon_status s = dragon_path_chain(m, m->path, m->path_head + m->head_speed * t, st);
        if (s == DRAGON_OK) st->t = t;
        return s;
    }
    double th, thd;
    dragon_status s = dragon_head_theta(m, t, &th, &thd);
    if (s != DRAGON_OK) return s;
    s = dragon_chain_solve(m, th, thd, st);
    if (s == DRAGON_OK) st->t = t;
    return s;
}

void dragon_model_time_range(const dragon_model_t *m, double *t0, double *t1)
{
    double a = 0, b;
    if (m->path) {
        a = (dragon_model_chain_length(m) - m->path_head) / m->head_speed;
        if (a > 0) a = 0;  /* the model is checked to start with the troupe on the path */
        b = (m->path->s_end - m->path_head) / m->head_speed;
    } else {
        double bb = dragon_model_b(m);
        b = 0.999 * dragon_spiral_arclength(bb, dragon_model_theta_start(m)) / m->head_speed;
    }
    if (t0) *t0 = a;
    if (t1) *t1 = b;
}
