/* path.c - paths as data and the chain on them (dragon/path.h). */
#include "dragon/path.h"
#include "dragon/chain.h"
#include "dragon/model.h"
#include "dragon/spiral.h"
#include "why.h"
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;
/* the join tolerance of a spiral that follows another piece (path.h) */
#define JOIN_TOL 1e-9

/* ---- one piece ------------------------------------------------------------------------ */

/* the spiral before its rigid move: m b theta (cos, sin), its derivative in theta */
static void spiral_raw(const dragon_piece_t *q, double th, double xy[2], double d[2])
{
    double sn = sin(th), cs = cos(th), m = q->mirror * q->b;
    xy[0] = m * th * cs;
    xy[1] = m * th * sn;
    if (d) {
        d[0] = m * (cs - th * sn);
        d[1] = m * (sn + th * cs);
    }
}

static void rotate(const double rot[2], const double v[2], double out[2])
{
    double x = rot[0] * v[0] - rot[1] * v[1], y = rot[1] * v[0] + rot[0] * v[1];
    out[0] = x;
    out[1] = y;
}

/* theta of a spiral piece at arc length s: S(theta) = S_min + dir (s - s_min) */
static dragon_status spiral_theta(const dragon_piece_t *q, double s, double *th)
{
    double S = q->S_min + q->dir * (s - q->s_min);
    if (S < 0) S = 0;
    return dragon_spiral_theta_of_arclength(q->b, S, th, NULL);
}

/* point, tangent, curvature of piece q at its local parameter u (theta on a spiral,
   arc length from the start on a line or an arc) */
static void piece_at_local(const dragon_piece_t *q, double u, double xy[2], double tan[2], double *curv)
{
    switch (q->kind) {
    case DRAGON_LINE:
        xy[0] = q->p0[0] + u * q->t0[0];
        xy[1] = q->p0[1] + u * q->t0[1];
        if (tan) { tan[0] = q->t0[0]; tan[1] = q->t0[1]; }
        if (curv) *curv = 0;
        return;
    case DRAGON_ARC: {
        double psi = q->psi0 + q->sg * u / q->r, sn = sin(psi), cs = cos(psi);
        xy[0] = q->c[0] + q->r * cs;
        xy[1] = q->c[1] + q->r * sn;
        if (tan) { tan[0] = -q->sg * sn; tan[1] = q->sg * cs; }
        if (curv) *curv = q->sg / q->r;
        return;
    }
    default: {
        double raw[2], d[2];
        spiral_raw(q, u, raw, d);
        rotate(q->rot, raw, xy);
        xy[0] += q->off[0];
        xy[1] += q->off[1];
        if (tan) {
            double n = q->b * sqrt(1.0 + u * u), t[2] = {q->dir * d[0] / n, q->dir * d[1] / n};
            rotate(q->rot, t, tan);
        }
        if (curv) {
            double w = 1.0 + u * u;
            *curv = q->dir * (2.0 + u * u) / (q->b * w * sqrt(w));
        }
        return;
    }
    }
}

/* the local parameter of arc length s on piece q */
static dragon_status piece_local(const dragon_piece_t *q, double s, double *u)
{
    if (q->kind == DRAGON_SPIRAL) return spiral_theta(q, s, u);
    *u = s - q->s0;
    return DRAGON_OK;
}

/* arc length of local parameter u on piece q */
static double piece_s(const dragon_piece_t *q, double u)
{
    if (q->kind != DRAGON_SPIRAL) return q->s0 + u;
    return q->s_min + q->dir * (dragon_spiral_arclength(q->b, u) - q->S_min);
}

/* ---- building ----------------------------------------------------------------------------- */

static double wrap(double a)
{
    while (a > PI) a -= 2 * PI;
    while (a < -PI) a += 2 * PI;
    return a;
}

static int finite_in(double x, double lo, double hi) { return isfinite(x) && x >= lo && x <= hi; }

const char *dragon_piece_spec_check(const dragon_piece_spec_t *sp, char *why, size_t len)
{
    switch (sp->kind) {
    case DRAGON_LINE:
        if (!finite_in(sp->length, 0, 1e6) || !(sp->length > 0)) {
            dragon_why(why, len, "a line's length must be > 0 and <= 1e6 m (got %g)", sp->length);
            return "length";
        }
        return NULL;
    case DRAGON_ARC:
        if (!finite_in(sp->radius, 0, 1e6) || !(sp->radius > 0)) {
            dragon_why(why, len, "an arc's radius must be > 0 and <= 1e6 m (got %g)", sp->radius);
            return "radius";
        }
        if (!finite_in(sp->sweep, -1e3, 1e3) || sp->sweep == 0) {
            dragon_why(why, len, "an arc's sweep must be a non-zero angle of at most 1000 rad (positive: a left turn) (got %g)", sp->sweep);
            return "sweep";
        }
        return NULL;
    case DRAGON_SPIRAL:
        if (!finite_in(sp->pitch, 0, 1e3) || !(sp->pitch > 0)) {
            dragon_why(why, len, "a spiral's pitch must be > 0 and <= 1000 m (got %g)", sp->pitch);
            return "pitch";
        }
        if (!finite_in(sp->from, 0, 1e6)) {
            dragon_why(why, len, "a spiral's from must be an angle from 0 to 1e6 rad (got %g)", sp->from);
            return "from";
        }
        if (!finite_in(sp->to, 0, 1e6) || sp->from == sp->to) {
            dragon_why(why, len, "a spiral's to must be an angle from 0 to 1e6 rad other than from (got %g)", sp->to);
            return "to";
        }
        return NULL;
    }
    dragon_why(why, len, "unknown piece kind %d", (int)sp->kind);
    return "kind";
}

dragon_status dragon_path_build(const dragon_piece_spec_t *specs, int n, const double start[2], double heading,
                                dragon_path_t *p, int *bad, char *why, size_t len)
{
    if (bad) *bad = -1;
    if (!p) return DRAGON_E_INVAL;
    memset(p, 0, sizeof *p);
    if (!specs || n < 1 || n > DRAGON_PATH_MAX_PIECES) {
        dragon_why(why, len, "a path needs 1 to %d pieces (got %d)", DRAGON_PATH_MAX_PIECES, n);
        return DRAGON_E_INVAL;
    }
    if (specs[0].kind != DRAGON_SPIRAL && (!start || !finite_in(start[0], -1e6, 1e6) || !finite_in(start[1], -1e6, 1e6) ||
                                           !finite_in(heading, -1e6, 1e6))) {
        dragon_why(why, len, "the start must be a finite point within 1000 km and the heading a finite angle");
        return DRAGON_E_INVAL;
    }
    p->pieces = calloc((size_t)n, sizeof *p->pieces);
    if (!p->pieces) return DRAGON_E_NOMEM;
    p->n = n;
    double E[2] = {start ? start[0] : 0, start ? start[1] : 0}, T[2] = {cos(heading), sin(heading)}, s = 0;
    for (int i = 0; i < n; ++i) {
        const dragon_piece_spec_t *sp = &specs[i];
        dragon_piece_t *q = &p->pieces[i];
        q->kind = sp->kind;
        q->rot[0] = 1;
        q->s0 = s;
        double L = 0;
        if (dragon_piece_spec_check(sp, why, len)) {
            if (bad) *bad = i;
            goto fail;
        }
        switch (sp->kind) {
        case DRAGON_LINE:
            L = sp->length;
            memcpy(q->p0, E, sizeof E);
            memcpy(q->t0, T, sizeof T);
            break;
        case DRAGON_ARC:
            q->r = sp->radius;
            q->sg = sp->sweep > 0 ? 1 : -1;
            memcpy(q->p0, E, sizeof E);
            memcpy(q->t0, T, sizeof T);
            q->c[0] = E[0] - q->sg * q->r * T[1]; /* the centre: to the left for a left turn */
            q->c[1] = E[1] + q->sg * q->r * T[0];
            q->psi0 = atan2(E[1] - q->c[1], E[0] - q->c[0]);
            L = q->r * fabs(sp->sweep);
            break;
        default: {
            q->b = sp->pitch / (2 * PI);
            q->th_from = sp->from;
            q->th_to = sp->to;
            q->dir = sp->to > sp->from ? 1 : -1;
            q->mirror = sp->mirror ? -1 : 1;
            q->th_min = fmin(sp->from, sp->to);
            q->S_min = dragon_spiral_arclength(q->b, q->th_min);
            L = fabs(dragon_spiral_arclength(q->b, sp->to) - dragon_spiral_arclength(q->b, sp->from));
            q->s_min = q->dir > 0 ? s : s + L;
            double raw[2], d[2], tr[2];
            spiral_raw(q, sp->from, raw, d);
            double nd = hypot(d[0], d[1]);
            tr[0] = q->dir * d[0] / nd;
            tr[1] = q->dir * d[1] / nd;
            if (i == 0) {
                memcpy(E, raw, sizeof E);
                memcpy(T, tr, sizeof T);
                p->start[0] = raw[0];
                p->start[1] = raw[1];
                heading = atan2(tr[1], tr[0]);
            } else {
                /* join the current end point and tangent within JOIN_TOL, then move rigidly onto them */
                double gap = hypot(raw[0] - E[0], raw[1] - E[1]);
                double ang = wrap(atan2(T[1], T[0]) - atan2(tr[1], tr[0]));
                if (!(gap <= JOIN_TOL) || !(fabs(ang) <= JOIN_TOL)) {
                    if (bad) *bad = i;
                    dragon_why(why, len,
                               "a spiral must join the end of the piece before it within %g m and %g rad: the path ends at "
                               "(%.9g, %.9g) heading %.9g rad, the spiral starts at (%.9g, %.9g) heading %.9g rad, %.3g m and "
                               "%.3g rad apart",
                               JOIN_TOL, JOIN_TOL, E[0], E[1], atan2(T[1], T[0]), raw[0], raw[1], atan2(tr[1], tr[0]), gap, fabs(ang));
                    goto fail;
                }
                q->rot[0] = cos(ang);
                q->rot[1] = sin(ang);
                double rr[2];
                rotate(q->rot, raw, rr);
                q->off[0] = E[0] - rr[0];
                q->off[1] = E[1] - rr[1];
            }
            memcpy(q->p0, E, sizeof E);
            memcpy(q->t0, T, sizeof T);
            break;
        }
        }
        if (i == 0 && sp->kind != DRAGON_SPIRAL) {
            p->start[0] = E[0];
            p->start[1] = E[1];
        }
        q->s1 = s + L;
        double u1 = sp->kind == DRAGON_SPIRAL ? sp->to : L;
        piece_at_local(q, u1, q->p1, q->t1, NULL);
        memcpy(E, q->p1, sizeof E);
        memcpy(T, q->t1, sizeof T);
        s += L;
        if (!(s <= 1e7)) {
            if (bad) *bad = i;
            dragon_why(why, len, "the path is longer than 1e7 m");
            goto fail;
        }
    }
    p->heading = heading;
    p->s_begin = 0;
    p->s_end = s;
    return DRAGON_OK;
fail:
    dragon_path_free(p);
    return DRAGON_E_INVAL;
}

void dragon_path_free(dragon_path_t *p)
{
    if (!p) return;
    free(p->pieces);
    memset(p, 0, sizeof *p);
}

dragon_status dragon_path_copy(dragon_path_t *dst, const dragon_path_t *src)
{
    *dst = *src;
    dst->pieces = malloc(sizeof *src->pieces * (size_t)src->n);
    if (!dst->pieces) {
        memset(dst, 0, sizeof *dst);
        return DRAGON_E_NOMEM;
    }
    memcpy(dst->pieces, src->pieces, sizeof *src->pieces * (size_t)src->n);
    return DRAGON_OK;
}

int dragon_path_piece_at(const dragon_path_t *p, double s)
{
    int lo = 0, hi = p->n - 1;
    while (lo < hi) { /* the last piece whose s0 <= s */
        int mid = (lo + hi + 1) / 2;
        if (p->pieces[mid].s0 <= s) lo = mid;
        else hi = mid - 1;
    }
    return lo;
}

dragon_status dragon_path_eval(const dragon_path_t *p, double s, double xy[2], double tan[2], double *curvature, int *piece,
                               double *local)
{
    if (!p || !p->n || !isfinite(s)) return DRAGON_E_INVAL;
    if (s < p->s_begin || s > p->s_end) return DRAGON_E_DOMAIN;
    int i = dragon_path_piece_at(p, s);
    double u, pt[2], tg[2], k;
    dragon_status st = piece_local(&p->pieces[i], s, &u);
    if (st != DRAGON_OK) return st;
    piece_at_local(&p->pieces[i], u, pt, tg, &k);
    if (xy) { xy[0] = pt[0]; xy[1] = pt[1]; }
    if (tan) { tan[0] = tg[0]; tan[1] = tg[1]; }
    if (curvature) *curvature = k;
    if (piece) *piece = i;
    if (local) *local = u;
    return DRAGON_OK;
}

/* ---- the chain ----------------------------------------------------------------------------- */

/* h(u) = |X(u) - Xk|^2 - d^2 on piece q at local u, and dh/du */
static double link_h(const dragon_piece_t *q, double u, const double Xk[2], double d2, double *dh)
{
    double xy[2], t[2];
    piece_at_local(q, u, xy, t, NULL);
    double ex = xy[0] - Xk[0], ey = xy[1] - Xk[1];
    if (dh) {
        /* d/du of the point: the unit tangent times ds/du (1 on lines and arcs, dir b sqrt(1 + u^2) on a spiral) */
        double sdu = q->kind == DRAGON_SPIRAL ? q->dir * q->b * sqrt(1.0 + u * u) : 1.0;
        *dh = 2.0 * (ex * t[0] + ey * t[1]) * sdu;
    }
    return ex * ex + ey * ey - d2;
}

/* the root of h on piece q between ua (h < 0) and ub (h >= 0): Newton kept in the
   bracket, bisection when it leaves; stops after a Newton step below 1e-10 of the
   bracket's scale (the error is then ~1e-20 of it) or a bracket of 4 ulp */
static dragon_status solve_bracket(const dragon_piece_t *q, const double Xk[2], double d2, double ua, double ub, double hint,
                                   double *u)
{
    double lo = ua, hi = ub;
    double scale = fmax(fabs(ua), fabs(ub)) + 1.0;
    double x = (hint - ua) * (hint - ub) < 0 ? hint : 0.5 * (ua + ub);
    for (int it = 0; it < 200; ++it) {
        double dh, h = link_h(q, x, Xk, d2, &dh);
        if (h == 0.0) { *u = x; return DRAGON_OK; }
        if (h < 0) lo = x; else hi = x;
        double nx = x - h / dh;
        int newton = isfinite(nx) && (nx - lo) * (nx - hi) < 0;
        if (!newton) nx = 0.5 * (lo + hi);
        double step = fabs(nx - x);
        x = nx;
        if ((newton && step <= 1e-10 * scale) || fabs(hi - lo) <= 4.0 * DBL_EPSILON * scale) {
            *u = x;
            return DRAGON_OK;
        }
    }
    *u = x;
    return DRAGON_E_NOCONV;
}

/* From ua (h < 0) towards uend in steps du (signed) until h >= 0: a bracket of the
   first sign change met (1), or none on the way (0) */
static int scan(const dragon_piece_t *q, const double Xk[2], double d2, double ua, double uend, double du, double *lo, double *hi)
{
    for (int i = 0; i < 1000000; ++i) {
        double ub = ua + du;
        int last = du > 0 ? ub >= uend : ub <= uend;
        if (last) ub = uend;
        if (link_h(q, ub, Xk, d2, NULL) >= 0) { *lo = ua; *hi = ub; return 1; }
        if (last) return 0;
        ua = ub;
    }
    return 0;
}

/* the last point (largest local u, i.e. largest s) of an earlier piece q at distance d from Xk: 1 and *u, or 0 */
static int last_root(const dragon_piece_t *q, const double Xk[2], double d, double hint, double *u)
{
    double d2 = d * d;
    if (q->kind == DRAGON_LINE) {
        /* |p0 + u t - X|^2 = d^2: u^2 + 2 B u + C = 0 */
        double ex = q->p0[0] - Xk[0], ey = q->p0[1] - Xk[1], B = ex * q->t0[0] + ey * q->t0[1];
        double C = ex * ex + ey * ey - d2, disc = B * B - C, L = q->s1 - q->s0;
        if (!(disc >= 0)) return 0;
        double r = sqrt(disc);
        for (int sg = 1; sg >= -1; sg -= 2) {
            double x = -B + sg * r;
            if (x >= 0 && x <= L) { *u = x; return 1; }
        }
        return 0;
    }
    if (q->kind == DRAGON_ARC) {
        /* the point at polar angle psi is at squared distance e^2 + r^2 + 2 r e cos(psi - alpha), E = C - X */
        double ex = q->c[0] - Xk[0], ey = q->c[1] - Xk[1], e = hypot(ex, ey), r = q->r, L = q->s1 - q->s0;
        if (!(e > 0)) return 0;
        double cc = (d2 - e * e - r * r) / (2.0 * r * e);
        if (!(cc >= -1.0 && cc <= 1.0)) return 0;
        double alpha = atan2(ey, ex), beta = acos(cc), per = 2.0 * PI * r, best = -1.0;
        for (int sg = -1; sg <= 1; sg += 2) {
            double psi = alpha + sg * beta;
            double u0 = fmod(q->sg * r * (psi - q->psi0), per);
            if (u0 < 0) u0 += per;
            double ub = u0 + per * floor((L - u0) / per);
            if (ub > L) ub -= per;
            if (ub >= 0 && ub > best) best = ub;
        }
        if (best < 0) return 0;
        /* polish in a small bracket, when it has one */
        double del = 1e-9 * (1.0 + r), ulo = fmin(L, best + del), uhi = fmax(0.0, best - del);
        if (link_h(q, ulo, Xk, d2, NULL) < 0 && link_h(q, uhi, Xk, d2, NULL) >= 0 && solve_bracket(q, Xk, d2, ulo, uhi, best, u) == DRAGON_OK)
            return 1;
        *u = best;
        return 1;
    }
    /* a spiral: from its end (the largest s, theta = to) backwards, towards theta = from
       (+infinity for the U-turn's open spiral in), in steps of d/8 of path */
    if (!isfinite(q->s1)) return 0;
    double lo, hi, u_end = q->th_to, u_start = isfinite(q->s0) ? q->th_from : (q->dir < 0 ? INFINITY : 0.0);
    if (!(link_h(q, u_end, Xk, d2, NULL) < 0)) return 0;
    /* theta steps worth at most d/8 of arc length at the end; nearer the centre a step of theta is shorter */
    double du = d / (8.0 * q->b * sqrt(1.0 + u_end * u_end));
    if (q->dir < 0) {
        /* inward: theta grows backwards; the steps stay d/8 of path as theta grows */
        double ua = u_end;
        for (int guard = 0; guard < 1000000; ++guard) {
            double step = d / (8.0 * q->b * sqrt(1.0 + ua * ua)), ub = fmin(ua + step, u_start);
            if (link_h(q, ub, Xk, d2, NULL) >= 0) return solve_bracket(q, Xk, d2, ua, ub, hint, u) == DRAGON_OK;
            if (ub >= u_start) return 0;
            ua = ub;
        }
        return 0;
    }
    if (!scan(q, Xk, d2, u_end, u_start, -du, &lo, &hi)) return 0;
    return solve_bracket(q, Xk, d2, lo, hi, hint, u) == DRAGON_OK;
}

/* the follower of the handle at (piece i, local u, point X) at distance d: on piece i
   behind it in closed form, else the last root of the earlier pieces in turn */
static dragon_status link_behind(const dragon_path_t *p, int i, double u, const double X[2], double d, int hint_i,
                                 double hint_u, int *ni, double *nu)
{
    const dragon_piece_t *q = &p->pieces[i];
    double d2 = d * d;
    switch (q->kind) {
    case DRAGON_LINE:
        if (u >= d) { *ni = i; *nu = u - d; return DRAGON_OK; }
        break; /* every point of the line behind is nearer than d */
    case DRAGON_ARC:
        if (d < 2.0 * q->r) { /* the chord 2 r sin(D / 2r) grows for D < pi r */
            double D = 2.0 * q->r * asin(d / (2.0 * q->r));
            if (D <= u) { *ni = i; *nu = u - D; return DRAGON_OK; }
        }
        break; /* behind on this arc every point is nearer than d */
    default:
        if (q->dir < 0) {
            /* inward: the follower at a larger theta, the spiral link (chain.h) */
            double delta;
            dragon_status s = dragon_chain_link(q->b, u, d, hint_i == i ? hint_u - u : -1.0, &delta);
            if (s == DRAGON_OK && u + delta <= q->th_from) { *ni = i; *nu = u + delta; return DRAGON_OK; }
            if (s != DRAGON_OK && s != DRAGON_E_DOMAIN) return s;
            if (s == DRAGON_E_DOMAIN && u + PI <= q->th_from) return DRAGON_E_DOMAIN; /* more than half a turn behind, on the piece */
        } else {
            /* outward: the follower at a smaller theta; the arc length over [theta - dl, theta] is at most
               b sqrt(1 + theta^2) dl, so the root is at least 0.999 dl behind in theta */
            double dl = d / (q->b * sqrt(1.0 + u * u)), ua = u - 0.999 * dl, lo, hi;
            if (ua > q->th_from && link_h(q, ua, X, d2, NULL) < 0 && scan(q, X, d2, ua, q->th_from, -dl / 8.0, &lo, &hi)) {
                *ni = i;
                return solve_bracket(q, X, d2, lo, hi, hint_i == i ? hint_u : -1.0, nu);
            }
        }
        break;
    }
    for (int j = i - 1; j >= 0; --j) {
        if (last_root(&p->pieces[j], X, d, hint_i == j ? hint_u : -1.0, nu)) {
            *ni = j;
            return DRAGON_OK;
        }
    }
    return DRAGON_E_DOMAIN; /* the follower would need path before the start */
}

dragon_status dragon_path_chain_from(const dragon_model_t *m, const dragon_path_t *p, int piece, double local, double s0,
                                     double v0, int spiral_angles, dragon_state_t *st)
{
    if (!m || !p || !p->n || !st || st->n_handles != m->benches + 1 || !isfinite(local) || !isfinite(v0) || piece < 0 ||
        piece >= p->n)
        return DRAGON_E_INVAL;
    int n = st->n_handles, warm = st->valid;
    st->valid = 0;
    /* the warm start: the last chain's link offsets (local[k+1] - local[k]) change
       slowly, its angles move with the head; the hint keeps the offset */
    int old_piece = st->piece[0];
    double old_local = st->local[0];
    st->piece[0] = piece;
    st->local[0] = local;
    /* the spiral model (one spiral piece, no rigid move): its closed form with one
       sincos per handle and dP/dtheta unnormalised, speeds in theta below */
    const int plain = spiral_angles && p->n == 1 && p->pieces[0].kind == DRAGON_SPIRAL && p->pieces[0].rot[0] == 1 &&
                      p->pieces[0].rot[1] == 0 && p->pieces[0].off[0] == 0 && p->pieces[0].off[1] == 0 &&
                      p->pieces[0].mirror == 1;
    for (int k = 0;; ++k) {
        const dragon_piece_t *q = &p->pieces[st->piece[k]];
        double xy[2], tg[2];
        if (plain) {
            double th = st->local[k], sn = sin(th), cs = cos(th), b = q->b;
            xy[0] = b * th * cs;
            xy[1] = b * th * sn;
            tg[0] = b * (cs - th * sn); /* dP/dtheta for now */
            tg[1] = b * (sn + th * cs);
        } else {
            piece_at_local(q, st->local[k], xy, tg, NULL); /* the unit tangent for now */
        }
        st->x[k] = xy[0];
        st->y[k] = xy[1];
        st->vx[k] = tg[0];
        st->vy[k] = tg[1];
        st->theta[k] = spiral_angles ? st->local[k] : k == 0 ? s0 : piece_s(q, st->local[k]);
        if (k + 1 == n) break;
        int hp = warm ? st->piece[k + 1] : -1;
        double hq = warm ? st->local[k + 1] : 0.0;
        if (warm && hp == old_piece && old_piece == st->piece[k]) hq += st->local[k] - old_local;
        old_piece = warm ? st->piece[k + 1] : -1;
        old_local = st->local[k + 1];
        dragon_status s = link_behind(p, st->piece[k], st->local[k], xy, dragon_model_spacing(m, k), hp, hq, &st->piece[k + 1],
                                      &st->local[k + 1]);
        if (s != DRAGON_OK) return s;
    }
    if (plain) {
        /* the same rigid-bench relation with T = -P' / |P'| and ds/dt = -|P'| dtheta/dt:
           thetadot_{k+1} (D . P'_{k+1}) = thetadot_k (D . P'_k) */
        const double b = p->pieces[0].b;
        st->thetadot[0] = -v0 / (b * sqrt(1.0 + local * local));
        for (int k = 0; k + 1 < n; ++k) {
            double Dx = st->x[k + 1] - st->x[k], Dy = st->y[k + 1] - st->y[k];
            double num = Dx * st->vx[k] + Dy * st->vy[k];
            double den = Dx * st->vx[k + 1] + Dy * st->vy[k + 1];
            if (!(den > 0.0)) return DRAGON_E_DOMAIN;
            st->thetadot[k + 1] = st->thetadot[k] * num / den;
        }
        for (int k = 0; k < n; ++k) {
            st->vx[k] *= st->thetadot[k];
            st->vy[k] *= st->thetadot[k];
            st->speed[k] = fabs(st->thetadot[k]) * b * sqrt(1.0 + st->local[k] * st->local[k]);
        }
        st->valid = 1;
        return DRAGON_OK;
    }
    /* speeds: D . (v_{k+1} T_{k+1} - v_k T_k) = 0 for the rigid bench */
    st->thetadot[0] = v0;
    for (int k = 0; k + 1 < n; ++k) {
        double Dx = st->x[k + 1] - st->x[k], Dy = st->y[k + 1] - st->y[k];
        double num = Dx * st->vx[k] + Dy * st->vy[k];
        double den = Dx * st->vx[k + 1] + Dy * st->vy[k + 1];
        if (!(den < 0.0)) return DRAGON_E_DOMAIN; /* the bench would not be trailing its front handle */
        st->thetadot[k + 1] = st->thetadot[k] * num / den;
    }
    for (int k = 0; k < n; ++k) {
        st->speed[k] = fabs(st->thetadot[k]);
        st->vx[k] *= st->thetadot[k];
        st->vy[k] *= st->thetadot[k];
        if (spiral_angles) { /* dtheta/dt = (ds/dt) dir / (b sqrt(1 + theta^2)) on the piece */
            const dragon_piece_t *q = &p->pieces[st->piece[k]];
            st->thetadot[k] *= q->dir / (q->b * sqrt(1.0 + st->local[k] * st->local[k]));
        }
    }
    st->valid = 1;
    return DRAGON_OK;
}

dragon_status dragon_path_chain(const dragon_model_t *m, const dragon_path_t *p, double s0, dragon_state_t *st)
{
    if (!m || !p || !p->n || !st || st->n_handles != m->benches + 1 || !isfinite(s0)) return DRAGON_E_INVAL;
    if (s0 < p->s_begin || s0 > p->s_end) return DRAGON_E_DOMAIN;
    int pc;
    double u;
    dragon_status s = dragon_path_eval(p, s0, NULL, NULL, NULL, &pc, &u);
    if (s != DRAGON_OK) return s;
    return dragon_path_chain_from(m, p, pc, u, s0, m->head_speed, 0, st);
}

void dragon_path_spiral_piece(double b, dragon_piece_t *q)
{
    memset(q, 0, sizeof *q);
    q->kind = DRAGON_SPIRAL;
    q->s0 = -INFINITY;
    q->s1 = 0;
    q->b = b;
    q->th_from = INFINITY;
    q->th_to = 0;
    q->dir = -1;
    q->mirror = 1;
    q->th_min = 0;
    q->S_min = 0;
    q->s_min = 0;
    q->rot[0] = 1;
    q->t0[0] = 1;
}

/* ---- drawing ------------------------------------------------------------------------------- */

int dragon_path_sample(const dragon_path_t *p, double *xy, int max, int *first)
{
    if (!p || !xy || max < 2 * p->n) return 0;
    /* points per piece: by its length and turning, at least 2 */
    double total = 0;
    double *w = malloc(sizeof(double) * (size_t)p->n);
    if (!w) return 0;
    for (int i = 0; i < p->n; ++i) {
        const dragon_piece_t *q = &p->pieces[i];
        double L = isfinite(q->s1 - q->s0) ? q->s1 - q->s0 : 100.0;
        double turn = q->kind == DRAGON_LINE ? 0 : q->kind == DRAGON_ARC ? L / q->r : fabs(q->th_to - q->th_from);
        w[i] = (q->kind == DRAGON_LINE ? 1.0 : 1.0 + 20.0 * turn) + 1e-3 * L;
        total += w[i];
    }
    int k = 0, budget = max - 2 * p->n;
    for (int i = 0; i < p->n; ++i) {
        const dragon_piece_t *q = &p->pieces[i];
        int m = 2 + (q->kind == DRAGON_LINE ? 0 : (int)(budget * w[i] / total));
        if (first) first[i] = k;
        double a = isfinite(q->s0) ? q->s0 : q->s1 - 100.0, b = isfinite(q->s1) ? q->s1 : q->s0 + 100.0;
        for (int j = 0; j < m && k < max; ++j) {
            double s = a + (b - a) * j / (m - 1), u, pt[2];
            if (piece_local(q, s, &u) != DRAGON_OK) continue;
            piece_at_local(q, u, pt, NULL, NULL);
            xy[2 * k] = pt[0];
            xy[2 * k + 1] = pt[1];
            ++k;
        }
    }
    if (first) first[p->n] = k;
    free(w);
    return k;
}
