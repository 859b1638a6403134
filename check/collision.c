/* collision.c - two benches at an instant: overlapping or apart (check.h).
 *
 * Bench k is the rectangle with centre c = (P_k + P_{k+1}) / 2, axis
 * u = (P_{k+1} - P_k) / |P_{k+1} - P_k|, normal n = (-u_y, u_x), half length
 * length_k / 2 (the handles sit the inset inside its ends) and half width
 * width_k / 2 (docs/design.md, section 1). With every quantity an interval that
 * holds the true one:
 *   - a point p lies inside both when |(p - c).u| < half length and
 *     |(p - c).n| < half width are proven for each (then they overlap);
 *   - they are apart when, along one of the four edge normals a (u or n of
 *     either), |(c_m - c_k).a| - r_k(a) - r_m(a) > 0 is proven, with
 *     r(a) = half length |u.a| + half width |n.a| the rectangle's reach along a
 *     (separating axes: two disjoint rectangles have one among their edge normals).
 */
#include "check.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define IV(name) mpfi_t name; mpfi_init2(name, CHECK_PREC)

typedef struct rect {
    mpfi_t cx, cy, ux, uy, hl, hw;
} rect;

static void rect_init(rect *q, const check_troupe *t, int k)
{
    mpfi_init2(q->cx, CHECK_PREC); mpfi_init2(q->cy, CHECK_PREC); mpfi_init2(q->ux, CHECK_PREC);
    mpfi_init2(q->uy, CHECK_PREC); mpfi_init2(q->hl, CHECK_PREC); mpfi_init2(q->hw, CHECK_PREC);
    mpfi_add(q->cx, t->x[k], t->x[k + 1]);
    mpfi_div_ui(q->cx, q->cx, 2);
    mpfi_add(q->cy, t->y[k], t->y[k + 1]);
    mpfi_div_ui(q->cy, q->cy, 2);
    IV(L); IV(a);
    mpfi_sub(q->ux, t->x[k + 1], t->x[k]);
    mpfi_sub(q->uy, t->y[k + 1], t->y[k]);
    mpfi_sqr(L, q->ux);
    mpfi_sqr(a, q->uy);
    mpfi_add(L, L, a);
    mpfi_sqrt(L, L);
    mpfi_div(q->ux, q->ux, L); /* an L holding 0 makes u unbounded, and every test below fail */
    mpfi_div(q->uy, q->uy, L);
    mpfi_set(q->hl, t->m.half_len[k]);
    mpfi_set(q->hw, t->m.half_wid[k]);
    mpfi_clear(L); mpfi_clear(a);
}

static void rect_clear(rect *q)
{
    mpfi_clear(q->cx); mpfi_clear(q->cy); mpfi_clear(q->ux); mpfi_clear(q->uy); mpfi_clear(q->hl); mpfi_clear(q->hw);
}

/* out = |v.a| for v = (vx, vy), a = (ax, ay) */
static void abs_dot(mpfi_t out, mpfi_srcptr vx, mpfi_srcptr vy, mpfi_srcptr ax, mpfi_srcptr ay)
{
    IV(t);
    mpfi_mul(out, vx, ax);
    mpfi_mul(t, vy, ay);
    mpfi_add(out, out, t);
    mpfi_abs(out, out);
    mpfi_clear(t);
}

/* q's reach along a: hl |u.a| + hw |n.a|, n = (-uy, ux) */
static void reach(mpfi_t out, const rect *q, mpfi_srcptr ax, mpfi_srcptr ay)
{
    IV(t); IV(nx);
    abs_dot(out, q->ux, q->uy, ax, ay);
    mpfi_mul(out, out, q->hl);
    mpfi_neg(nx, q->uy);
    abs_dot(t, nx, q->ux, ax, ay);
    mpfi_mul(t, t, q->hw);
    mpfi_add(out, out, t);
    mpfi_clear(t); mpfi_clear(nx);
}

/* 1: a separating edge normal is proven; axis: which (0..3) */
static int apart(const rect *A, const rect *B, int *axis)
{
    IV(ax); IV(ay); IV(g); IV(t); IV(dx); IV(dy);
    mpfi_sub(dx, B->cx, A->cx);
    mpfi_sub(dy, B->cy, A->cy);
    int found = 0;
    for (int i = 0; i < 4 && !found; ++i) {
        const rect *q = i < 2 ? A : B;
        if (i % 2 == 0) { mpfi_set(ax, q->ux); mpfi_set(ay, q->uy); }
        else { mpfi_neg(ax, q->uy); mpfi_set(ay, q->ux); }
        abs_dot(g, dx, dy, ax, ay);
        reach(t, A, ax, ay);
        mpfi_sub(g, g, t);
        reach(t, B, ax, ay);
        mpfi_sub(g, g, t);
        if (mpfi_is_strictly_pos(g)) { found = 1; *axis = i; }
    }
    mpfi_clear(ax); mpfi_clear(ay); mpfi_clear(g); mpfi_clear(t); mpfi_clear(dx); mpfi_clear(dy);
    return found;
}

/* 1: p = (px, py) proven strictly inside q */
static int inside(const rect *q, mpfi_srcptr px, mpfi_srcptr py)
{
    IV(dx); IV(dy); IV(t); IV(nx);
    mpfi_sub(dx, px, q->cx);
    mpfi_sub(dy, py, q->cy);
    abs_dot(t, dx, dy, q->ux, q->uy);
    int in = mpfi_cmp(t, q->hl) < 0;
    mpfi_neg(nx, q->uy);
    abs_dot(t, dx, dy, nx, q->ux);
    in = in && mpfi_cmp(t, q->hw) < 0;
    mpfi_clear(dx); mpfi_clear(dy); mpfi_clear(t); mpfi_clear(nx);
    return in;
}

/* a rational "num/den" or integer text into x (the interval holding it) */
static int rational(mpfi_t x, const json_t *j)
{
    const char *s = json_string_value(j);
    if (!s || strlen(s) > 4000) return 0;
    for (const char *p = s; *p; ++p)
        if (!((*p >= '0' && *p <= '9') || *p == '-' || *p == '/')) return 0;
    mpq_t q;
    mpq_init(q);
    int ok = mpq_set_str(q, s, 10) == 0 && mpz_sgn(mpq_denref(q)) != 0;
    if (ok) {
        mpq_canonicalize(q);
        mpfi_set_q(x, q);
    }
    mpq_clear(q);
    return ok;
}

/* the witness point proven inside benches k and m of t */
static int overlap_in(const check_troupe *t, int k, int m, const json_t *point, const char *time_text, char *why, size_t nwhy)
{
    rect A, B;
    rect_init(&A, t, k);
    rect_init(&B, t, m);
    IV(px); IV(py);
    int ok = 0;
    if (!json_is_array(point) || json_array_size(point) != 2 || !rational(px, json_array_get(point, 0)) ||
        !rational(py, json_array_get(point, 1)))
        snprintf(why, nwhy, "the witness has no point (\"geometry\": {\"point\": [\"num/den\", \"num/den\"]}) for the overlap");
    else if (!inside(&A, px, py))
        snprintf(why, nwhy, "the witness point is not proven inside bench %d at %s", k, time_text);
    else if (!inside(&B, px, py))
        snprintf(why, nwhy, "the witness point is not proven inside bench %d at %s", m, time_text);
    else ok = 1;
    mpfi_clear(px); mpfi_clear(py);
    rect_clear(&A);
    rect_clear(&B);
    return ok;
}

/* k < m - 1, both benches of the troupe */
static int pair_ok(const dragon_case_t *c, int *k, int *m, char *why, size_t nwhy)
{
    if (*k > *m) { int q = *k; *k = *m; *m = q; }
    if (*k >= 0 && *m > *k + 1 && *m < c->model.benches) return 1;
    snprintf(why, nwhy, "the pair (%d, %d) is not two benches that are not neighbours", *k, *m);
    return 0;
}

int check_overlap(const dragon_case_t *c, const char *time_text, const double *angle, int k, int m, const json_t *point,
                  char *why, size_t nwhy)
{
    if (!pair_ok(c, &k, &m, why, nwhy)) return 0;
    check_troupe t;
    int ok = check_troupe_at(c, time_text, angle, NULL, &t, why, nwhy) && overlap_in(&t, k, m, point, time_text, why, nwhy);
    check_troupe_clear(&t);
    return ok;
}

void check_collision_at(const json_t *cert, const dragon_case_t *c, check_result *r)
{
    r->accepted = 0;
    const char *verdict = json_string_value(json_object_get(cert, "verdict"));
    const json_t *hints = json_object_get(json_object_get(cert, "hints"), c->path ? "s" : "theta");
    if (!json_is_array(hints)) { snprintf(r->why, sizeof r->why, "no hints.%s", c->path ? "s" : "theta"); return; }
    int k = c->pair[0], m = c->pair[1];
    if (!pair_ok(c, &k, &m, r->why, sizeof r->why)) return;
    check_troupe t;
    if (!check_troupe_at(c, c->time.text, NULL, hints, &t, r->why, sizeof r->why)) { check_troupe_clear(&t); return; }
    /* what the verdict says: the claim as stated holds (CERTIFIED) or not (REFUTED) */
    const int overlap_shown_needed = (c->collides != 0) == (verdict && !strcmp(verdict, "CERTIFIED"));
    if (overlap_shown_needed) {
        char at[96];
        snprintf(at, sizeof at, "t = %s s", c->time.text);
        if (overlap_in(&t, k, m, json_object_get(json_object_get(json_object_get(cert, "witness"), "geometry"), "point"), at, r->why,
                       sizeof r->why)) {
            r->accepted = 1;
            snprintf(r->why, sizeof r->why, "benches %d and %d overlap at t = %s s: the witness point lies inside both", k, m,
                     c->time.text);
        }
    } else {
        rect A, B;
        rect_init(&A, &t, k);
        rect_init(&B, &t, m);
        int axis = -1;
        if (apart(&A, &B, &axis)) {
            r->accepted = 1;
            snprintf(r->why, sizeof r->why, "benches %d and %d are apart at t = %s s: the %s of bench %d separates them", k, m,
                     c->time.text, axis % 2 ? "normal" : "axis", axis < 2 ? k : m);
        } else
            snprintf(r->why, sizeof r->why, "no edge normal of benches %d and %d is proven to separate them at t = %s s", k, m,
                     c->time.text);
        rect_clear(&A);
        rect_clear(&B);
    }
    check_troupe_clear(&t);
}
