/* geom.c - bench rectangles and the signed margin between convex quadrilaterals. */
#include "dragon/geom.h"
#include <math.h>

static const char *CORNER_NAMES[4] = {"front-right", "front-left", "rear-left", "rear-right"};
static const char *EDGE_NAMES[4] = {"front", "left", "rear", "right"};

const char *dragon_corner_name(int c) { return (c >= 0 && c < 4) ? CORNER_NAMES[c] : "?"; }
const char *dragon_edge_name(int e) { return (e >= 0 && e < 4) ? EDGE_NAMES[e] : "?"; }

void dragon_rect_from_handles(double fx, double fy, double bx, double by, double inset,
                              double hw, dragon_rect_t *r)
{
    double ux = bx - fx, uy = by - fy;
    double L = hypot(ux, uy);
    ux /= L;
    uy /= L;
    /* travel direction t = -u; left normal l = rot90(t) = (u_y, -u_x) */
    double tx = -ux, ty = -uy, lx = uy, ly = -ux;
    r->c[DRAGON_FR][0] = fx + inset * tx - hw * lx;
    r->c[DRAGON_FR][1] = fy + inset * ty - hw * ly;
    r->c[DRAGON_FL][0] = fx + inset * tx + hw * lx;
    r->c[DRAGON_FL][1] = fy + inset * ty + hw * ly;
    r->c[DRAGON_RL][0] = bx - inset * tx + hw * lx;
    r->c[DRAGON_RL][1] = by - inset * ty + hw * ly;
    r->c[DRAGON_RR][0] = bx - inset * tx - hw * lx;
    r->c[DRAGON_RR][1] = by - inset * ty - hw * ly;
}

void dragon_bench_rect(const dragon_model_t *m, const dragon_state_t *st, int k, dragon_rect_t *r)
{
    dragon_rect_from_handles(st->x[k], st->y[k], st->x[k + 1], st->y[k + 1], m->handle_inset,
                             0.5 * dragon_model_bench_width(m, k), r);
}

/* Distance from point p to segment [a, b]. */
static double point_segment(const double p[2], const double a[2], const double b[2])
{
    double ex = b[0] - a[0], ey = b[1] - a[1];
    double wx = p[0] - a[0], wy = p[1] - a[1];
    double ee = ex * ex + ey * ey;
    double s = ee > 0 ? (wx * ex + wy * ey) / ee : 0.0;
    if (s < 0) s = 0;
    if (s > 1) s = 1;
    return hypot(wx - s * ex, wy - s * ey);
}

/* Max over edges e of P of (min over vertices q of Q of the signed distance of q
   outside e). Records the edge and the vertex achieving it. */
static double max_edge_sep(const dragon_rect_t *P, const dragon_rect_t *Q, int *edge, int *vertex)
{
    double best = -INFINITY;
    for (int e = 0; e < 4; ++e) {
        const double *a = P->c[e], *b = P->c[(e + 1) & 3];
        double ex = b[0] - a[0], ey = b[1] - a[1];
        double L = hypot(ex, ey);
        double nx = ey / L, ny = -ex / L; /* outward normal of a CCW polygon */
        double mn = INFINITY;
        int mv = 0;
        for (int v = 0; v < 4; ++v) {
            double s = nx * (Q->c[v][0] - a[0]) + ny * (Q->c[v][1] - a[1]);
            if (s < mn) { mn = s; mv = v; }
        }
        if (mn > best) { best = mn; *edge = e; *vertex = mv; }
    }
    return best;
}

double dragon_rect_margin(const dragon_rect_t *a, const dragon_rect_t *b, dragon_contact_t *contact)
{
    int ea = 0, va = 0, eb = 0, vb = 0; /* set by max_edge_sep; initialised for NaN corners */
    double sa = max_edge_sep(a, b, &ea, &va); /* b's vertices against a's edges */
    double sb = max_edge_sep(b, a, &eb, &vb); /* a's vertices against b's edges */
    if (sa <= 0 && sb <= 0) {
        /* overlapping or touching: minus the minimum translation distance */
        if (contact) {
            if (sa >= sb) { contact->corner_of = 1; contact->corner = va; contact->edge = ea; }
            else { contact->corner_of = 0; contact->corner = vb; contact->edge = eb; }
        }
        return sa >= sb ? sa : sb;
    }
    /* disjoint: the distance is attained at a vertex of one and an edge of the other */
    double best = INFINITY;
    dragon_contact_t c = {0, 0, 0};
    for (int v = 0; v < 4; ++v)
        for (int e = 0; e < 4; ++e) {
            double d1 = point_segment(a->c[v], b->c[e], b->c[(e + 1) & 3]);
            if (d1 < best) { best = d1; c.corner_of = 0; c.corner = v; c.edge = e; }
            double d2 = point_segment(b->c[v], a->c[e], a->c[(e + 1) & 3]);
            if (d2 < best) { best = d2; c.corner_of = 1; c.corner = v; c.edge = e; }
        }
    if (contact) *contact = c;
    return best;
}
