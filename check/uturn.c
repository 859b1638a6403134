/* uturn.c - the U-turn's S-curve, derived from its definition, and uturn claims (check.h).
 *
 * The definition (docs/design.md, section 1): the spiral in r = b theta (b = pitch /
 * 2 pi) is left at the entry A = P(theta_a), theta_a = R / b, travelled inward
 * (tangent T = -P' / |P'|); arc 1 of radius r1 turns right (centre C1 = A + r1 N, N =
 * (T_y, -T_x)), arc 2 of radius r2 = r1 / ratio turns left and meets the spiral out (the
 * spiral in reflected through the centre) at B = -A with the same tangent T (centre C2 =
 * B - r2 N); the arcs touch (|C1 - C2| = r1 + r2). Nothing of the closed forms is taken
 * on trust: with s = r1 + r2 the touching condition |2 A + s N|^2 = s^2 reads |A|^2 + s
 * A.N = 0, so s = -|A|^2 / (A.N) (A.N proven negative: the centres on the right side);
 * the touching point is Tp = C1 + r1 (C2 - C1) / s; arc 1 sweeps the clockwise angle
 * from A - C1 to Tp - C1, arc 2 the counter-clockwise angle from Tp - C2 to B - C2, each
 * by its cosine (a dot product) and the sign of its sine (a cross product), proven.
 */
#include "check.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dragon/uturn.h>

#define IV(name) mpfi_t name; mpfi_init2(name, CHECK_PREC)

/* the angle from unit u to unit w, clockwise (cw = 1) or counter-clockwise: 0 when its
   sine's sign is not proven */
static int turn(mpfi_t out, mpfi_t u[2], mpfi_t w[2], int cw, mpfi_srcptr pi)
{
    IV(c); IV(s); IV(t);
    mpfi_mul(c, u[0], w[0]);
    mpfi_mul(t, u[1], w[1]);
    mpfi_add(c, c, t);
    mpfi_mul(s, u[0], w[1]);
    mpfi_mul(t, u[1], w[0]);
    mpfi_sub(s, s, t); /* sin of the ccw angle */
    if (cw) mpfi_neg(s, s);
    mpfi_interv_si(t, -1, 1);
    mpfi_intersect(c, c, t); /* a cosine is in [-1, 1] */
    int ok = !mpfi_is_empty(c) && (mpfi_is_strictly_pos(s) || mpfi_is_strictly_neg(s));
    if (ok) {
        mpfi_acos(out, c);
        if (mpfi_is_strictly_neg(s)) { /* past pi: 2 pi - acos */
            mpfi_mul_ui(t, pi, 2);
            mpfi_sub(out, t, out);
        }
    }
    mpfi_clear(c); mpfi_clear(s); mpfi_clear(t);
    return ok;
}

int check_uturn_init(check_uturn *u, const char *pitch, const char *radius, const char *ratio, char *why, size_t nwhy)
{
    mpfi_t *all[] = {&u->b, &u->pi, &u->tha, &u->A[0], &u->A[1], &u->T[0], &u->T[1], &u->N[0], &u->N[1], &u->r1, &u->r2,
                     &u->C1[0], &u->C1[1], &u->C2[0], &u->C2[1], &u->a1, &u->a2, &u->len1, &u->len2, &u->length,
                     &u->Sa, &u->V2[0], &u->V2[1]};
    for (size_t i = 0; i < sizeof all / sizeof *all; ++i) mpfi_init2(*all[i], CHECK_PREC);
    IV(p); IV(R); IV(q); IV(t); IV(s); IV(c); IV(n);
    int ok = check_decimal(p, pitch) && check_decimal(R, radius) && check_decimal(q, ratio) && mpfi_is_strictly_pos(p) &&
             mpfi_is_strictly_pos(R) && mpfi_is_strictly_pos(q);
    if (!ok) snprintf(why, nwhy, "the U-turn's pitch, radius or ratio is not a positive decimal");
    mpfi_const_pi(u->pi);
    mpfi_div(u->b, p, u->pi);
    mpfi_div_ui(u->b, u->b, 2);
    mpfi_div(u->tha, R, u->b);
    mpfi_cos(c, u->tha);
    mpfi_sin(s, u->tha);
    mpfi_mul(t, u->b, u->tha);
    mpfi_mul(u->A[0], t, c);
    mpfi_mul(u->A[1], t, s);
    /* P' / b = (cos - theta sin, sin + theta cos); T = -P' / |P'| */
    mpfi_mul(t, u->tha, s);
    mpfi_sub(u->T[0], c, t);
    mpfi_mul(t, u->tha, c);
    mpfi_add(u->T[1], s, t);
    mpfi_sqr(n, u->tha);
    mpfi_add_ui(n, n, 1);
    mpfi_sqrt(n, n);
    for (int i = 0; i < 2; ++i) {
        mpfi_div(u->T[i], u->T[i], n);
        mpfi_neg(u->T[i], u->T[i]);
    }
    mpfi_set(u->N[0], u->T[1]);
    mpfi_neg(u->N[1], u->T[0]);
    /* s = r1 + r2 = -|A|^2 / (A.N) */
    mpfi_mul(t, u->A[0], u->N[0]);
    mpfi_mul(s, u->A[1], u->N[1]);
    mpfi_add(t, t, s); /* A.N */
    if (ok && !mpfi_is_strictly_neg(t)) { snprintf(why, nwhy, "the entry's normal is not proven to point to the centre's side"); ok = 0; }
    mpfi_sqr(s, u->A[0]);
    mpfi_sqr(c, u->A[1]);
    mpfi_add(s, s, c);
    mpfi_div(s, s, t);
    mpfi_neg(s, s);
    mpfi_add_ui(t, q, 1);
    mpfi_div(u->r2, s, t);
    mpfi_mul(u->r1, q, u->r2);
    mpfi_t w[2], v[2];
    for (int i = 0; i < 2; ++i) {
        mpfi_init2(w[i], CHECK_PREC);
        mpfi_init2(v[i], CHECK_PREC);
        mpfi_mul(t, u->r1, u->N[i]);
        mpfi_add(u->C1[i], u->A[i], t);
        mpfi_mul(t, u->r2, u->N[i]);
        mpfi_neg(c, u->A[i]);
        mpfi_sub(u->C2[i], c, t);
    }
    /* arc 1: from A - C1 = -r1 N to Tp - C1, along (C2 - C1) / s, clockwise */
    for (int i = 0; i < 2; ++i) {
        mpfi_neg(v[i], u->N[i]);
        mpfi_sub(w[i], u->C2[i], u->C1[i]);
        mpfi_div(w[i], w[i], s);
    }
    if (ok && !turn(u->a1, v, w, 1, u->pi)) { snprintf(why, nwhy, "arc 1's sweep is not proven"); ok = 0; }
    /* arc 2: from Tp - C2, along (C1 - C2) / s, to B - C2 = r2 N, counter-clockwise */
    for (int i = 0; i < 2; ++i) {
        mpfi_neg(v[i], w[i]);
        mpfi_set(u->V2[i], v[i]);
        mpfi_set(w[i], u->N[i]);
    }
    if (ok && !turn(u->a2, v, w, 0, u->pi)) { snprintf(why, nwhy, "arc 2's sweep is not proven"); ok = 0; }
    /* S(theta_a) = b / 2 (theta sqrt(1 + theta^2) + asinh theta) */
    mpfi_mul(t, u->tha, n);
    mpfi_asinh(c, u->tha);
    mpfi_add(t, t, c);
    mpfi_mul(t, t, u->b);
    mpfi_div_ui(u->Sa, t, 2);
    mpfi_mul(u->len1, u->r1, u->a1);
    mpfi_mul(u->len2, u->r2, u->a2);
    mpfi_add(u->length, u->len1, u->len2);
    for (int i = 0; i < 2; ++i) { mpfi_clear(w[i]); mpfi_clear(v[i]); }
    mpfi_clear(p); mpfi_clear(R); mpfi_clear(q); mpfi_clear(t); mpfi_clear(s); mpfi_clear(c); mpfi_clear(n);
    return ok;
}

void check_uturn_clear(check_uturn *u)
{
    mpfi_t *all[] = {&u->b, &u->pi, &u->tha, &u->A[0], &u->A[1], &u->T[0], &u->T[1], &u->N[0], &u->N[1], &u->r1, &u->r2,
                     &u->C1[0], &u->C1[1], &u->C2[0], &u->C2[1], &u->a1, &u->a2, &u->len1, &u->len2, &u->length,
                     &u->Sa, &u->V2[0], &u->V2[1]};
    for (size_t i = 0; i < sizeof all / sizeof *all; ++i) mpfi_clear(*all[i]);
}

/* -1: x proven below lo or above hi; 1: proven inside [lo, hi]; 0: neither */
static int within(mpfi_srcptr x, mpq_srcptr lo, mpq_srcptr hi)
{
    mpfr_t l, h;
    mpfr_inits2(CHECK_PREC, l, h, (mpfr_ptr)0);
    mpfi_get_left(l, x);
    mpfi_get_right(h, x);
    int r = 0;
    if (mpfr_number_p(l) && mpfr_number_p(h)) {
        if (mpfr_cmp_q(l, lo) >= 0 && mpfr_cmp_q(h, hi) <= 0) r = 1;
        else if (mpfr_cmp_q(h, lo) < 0 || mpfr_cmp_q(l, hi) > 0) r = -1;
    }
    mpfr_clears(l, h, (mpfr_ptr)0);
    return r;
}

void check_uturn_claim(const json_t *cert, const dragon_case_t *c, check_result *r)
{
    const int refuted = !strcmp(json_string_value(json_object_get(cert, "verdict")), "REFUTED");
    check_uturn u;
    int ok = check_uturn_init(&u, c->pitch.text, c->radius.text, c->ratio.text, r->why, sizeof r->why);
    struct { const char *name; const dragon_number_t *n; mpfi_srcptr v; } qs[] = {
        {"length", &c->length, u.length}, {"r1", &c->r1, u.r1}, {"r2", &c->r2, u.r2}};
    mpq_t lo, hi, tol;
    mpq_inits(lo, hi, tol, NULL);
    int inside = 0, outside = 0, claimed = 0;
    const char *out_name = "";
    if (ok && !check_decimal_q(tol, c->tolerance.text)) { snprintf(r->why, sizeof r->why, "the tolerance is not a decimal"); ok = 0; }
    for (int i = 0; ok && i < 3; ++i) {
        if (!qs[i].n->present) continue;
        ++claimed;
        if (!check_decimal_q(lo, qs[i].n->text)) { snprintf(r->why, sizeof r->why, "%s is not a decimal", qs[i].name); ok = 0; break; }
        mpq_add(hi, lo, tol);
        mpq_sub(lo, lo, tol);
        const int w = within(qs[i].v, lo, hi);
        inside += w > 0;
        if (w < 0 && !outside++) out_name = qs[i].name;
    }
    if (ok) {
        char buf[200];
        snprintf(buf, sizeof buf, "%.15g m, r1 = %.15g m, r2 = %.15g m", mpfi_get_d(u.length), mpfi_get_d(u.r1), mpfi_get_d(u.r2));
        if (!refuted && claimed && inside == claimed)
            snprintf(r->why, sizeof r->why, "every claimed value proven within %s: length = %s (the S-curve derived at %d bits)",
                     c->tolerance.text, buf, CHECK_PREC);
        else if (refuted && outside)
            snprintf(r->why, sizeof r->why, "%s proven outside the claim +- %s: length = %s (the S-curve derived at %d bits)", out_name,
                     c->tolerance.text, buf, CHECK_PREC);
        else {
            snprintf(r->why, sizeof r->why, "the S-curve (length = %s) does not show the verdict: %d of %d claimed values proven inside, %d outside",
                     buf, inside, claimed, outside);
            ok = 0;
        }
    }
    r->accepted = ok;
    mpq_clears(lo, hi, tol, NULL);
    check_uturn_clear(&u);
}

/* ---- the troupe on the U-turn path ------------------------------------------------
 * The path (dragon/uturn.h), by arc length s, s = 0 at the entry: the spiral in P(theta),
 * S(theta) = S_a - s (s <= 0); arc 1, C1 + r1 R(-s / r1)(-N) (0 <= s <= len1, clockwise);
 * arc 2, C2 + r2 R((s - len1) / r2) V2 (len1 <= s <= length); the spiral out -P(theta),
 * S(theta) = S_a + s - length (s >= length). On both spirals the unit tangent is
 * -P'(theta) / |P'(theta)| (theta falls inward, and the reflected spiral is left outward).
 * Over an interval of s the point and tangent are the hull over the pieces it meets, each
 * piece's formula taken on its part of the interval with the piece's ends relaxed to
 * their enclosures' outer ends: every true point lies on the piece whose range holds it.
 * The path is C^1 and |P(s) - P(s')| <= |s - s'| (arc length). */
typedef struct ut_ctx {
    const check_uturn *u;
    const check_model *m;
    mpfi_srcptr px, py, d2; /* the leader's point, d^2 (link roots) */
    int fail;               /* a spiral piece's angle was not proven */
} ut_ctx;

/* a double theta with S(theta) ~ S (a hint only) */
static double theta_hint(double b, double S)
{
    double th = sqrt(2 * fmax(S, 0) / b);
    for (int i = 0; i < 40; ++i) {
        const double q = sqrt(1 + th * th);
        th -= (b / 2 * (th * q + asinh(th)) - S) / (b * q);
        th = fmax(th, 0);
    }
    return th;
}

static void rot(mpfi_t out[2], mpfi_t v[2], mpfi_srcptr a) /* R(a) v */
{
    IV(c); IV(s); IV(t);
    mpfi_cos(c, a);
    mpfi_sin(s, a);
    mpfi_mul(out[0], c, v[0]);
    mpfi_mul(t, s, v[1]);
    mpfi_sub(out[0], out[0], t);
    mpfi_mul(out[1], s, v[0]);
    mpfi_mul(t, c, v[1]);
    mpfi_add(out[1], out[1], t);
    mpfi_clear(c); mpfi_clear(s); mpfi_clear(t);
}

/* point p and unit tangent tg over the arc lengths X: 0 if a spiral angle is not proven */
static int ut_eval(ut_ctx *x, mpfi_srcptr X, mpfi_ptr p0, mpfi_ptr p1, mpfi_ptr t0, mpfi_ptr t1)
{
    mpfi_ptr p[2] = {p0, p1}, tg[2] = {t0, t1};
    const check_uturn *u = x->u;
    IV(J); IV(a); IV(S); IV(th); IV(q); IV(dom);
    mpfi_t pp[2], tt[2], w[2];
    for (int i = 0; i < 2; ++i) { mpfi_init2(pp[i], CHECK_PREC); mpfi_init2(tt[i], CHECK_PREC); mpfi_init2(w[i], CHECK_PREC); }
    mpfr_t lo, hi;
    mpfr_inits2(CHECK_PREC, lo, hi, (mpfr_ptr)0);
    int any = 0, ok = mpfi_bounded_p(X);
    for (int j = 0; ok && j < 4; ++j) {
        /* piece j's range: (-inf, 0], [0, len1], [len1, length], [length, inf) relaxed */
        switch (j) {
        case 0: mpfr_set_inf(lo, -1); mpfr_set_zero(hi, 1); break;
        case 1: mpfr_set_zero(lo, 1); mpfi_get_right(hi, u->len1); break;
        case 2: mpfi_get_left(lo, u->len1); mpfi_get_right(hi, u->length); break;
        default: mpfi_get_left(lo, u->length); mpfr_set_inf(hi, 1);
        }
        mpfi_interv_fr(dom, lo, hi);
        mpfi_intersect(J, X, dom);
        if (mpfi_is_empty(J)) continue;
        if (j == 0 || j == 3) {
            if (j == 0) mpfi_sub(S, u->Sa, J);
            else {
                mpfi_add(S, u->Sa, J);
                mpfi_sub(S, S, u->length);
            }
            if (!mpfi_is_strictly_pos(S) || !check_spiral_angle(x->m, S, theta_hint(mpfi_get_d(u->b), mpfi_get_d(S)), th)) {
                ok = 0;
                break;
            }
            check_point(pp[0], pp[1], th, x->m);
            check_tangent(tt[0], tt[1], th, x->m);
            mpfi_sqr(q, th);
            mpfi_add_ui(q, q, 1);
            mpfi_sqrt(q, q);
            mpfi_mul(q, q, u->b); /* |P'| */
            for (int i = 0; i < 2; ++i) {
                mpfi_div(tt[i], tt[i], q);
                mpfi_neg(tt[i], tt[i]);
                if (j == 3) mpfi_neg(pp[i], pp[i]);
            }
        } else {
            mpfi_srcptr r = j == 1 ? u->r1 : u->r2;
            if (j == 1) {
                mpfi_div(a, J, r);
                mpfi_neg(a, a);
                for (int i = 0; i < 2; ++i) mpfi_neg(w[i], u->N[i]);
            } else {
                mpfi_sub(a, J, u->len1);
                mpfi_div(a, a, r);
                for (int i = 0; i < 2; ++i) mpfi_set(w[i], u->V2[i]);
            }
            rot(tt, w, a); /* the unit ray from the centre */
            for (int i = 0; i < 2; ++i) {
                mpfi_mul(pp[i], r, tt[i]);
                mpfi_add(pp[i], pp[i], j == 1 ? u->C1[i] : u->C2[i]);
            }
            /* clockwise: the ray turned by -90 degrees; counter-clockwise: by +90 */
            mpfi_swap(tt[0], tt[1]);
            mpfi_neg(tt[j == 1 ? 1 : 0], tt[j == 1 ? 1 : 0]);
        }
        for (int i = 0; i < 2; ++i) {
            if (any) {
                mpfi_union(p[i], p[i], pp[i]);
                mpfi_union(tg[i], tg[i], tt[i]);
            } else {
                mpfi_set(p[i], pp[i]);
                mpfi_set(tg[i], tt[i]);
            }
        }
        any = 1;
    }
    mpfr_clears(lo, hi, (mpfr_ptr)0);
    for (int i = 0; i < 2; ++i) { mpfi_clear(pp[i]); mpfi_clear(tt[i]); mpfi_clear(w[i]); }
    mpfi_clear(J); mpfi_clear(a); mpfi_clear(S); mpfi_clear(th); mpfi_clear(q); mpfi_clear(dom);
    return ok && any;
}

/* F(s) = |P(s) - P_k|^2 - d^2 and F'(s) = 2 (P(s) - P_k) . T(s) over the interval X */
static void link_fn(void *ctx, mpfi_t out, mpfi_srcptr X, int deriv)
{
    ut_ctx *x = ctx;
    mpfi_t p[2], t[2];
    IV(e);
    for (int i = 0; i < 2; ++i) { mpfi_init2(p[i], CHECK_PREC); mpfi_init2(t[i], CHECK_PREC); }
    if (!ut_eval(x, X, p[0], p[1], t[0], t[1])) {
        x->fail = 1;
        mpfi_interv_d(out, -INFINITY, INFINITY); /* no knowledge: no sign, no Newton step */
    } else {
        mpfi_sub(p[0], p[0], x->px);
        mpfi_sub(p[1], p[1], x->py);
        if (deriv) {
            mpfi_mul(out, p[0], t[0]);
            mpfi_mul(e, p[1], t[1]);
            mpfi_add(out, out, e);
            mpfi_mul_ui(out, out, 2);
        } else {
            mpfi_sqr(out, p[0]);
            mpfi_sqr(e, p[1]);
            mpfi_add(out, out, e);
            mpfi_sub(out, out, x->d2);
        }
    }
    for (int i = 0; i < 2; ++i) { mpfi_clear(p[i]); mpfi_clear(t[i]); }
    mpfi_clear(e);
}

/* F < 0 over [a, b], halving up to depth times (budget: intervals left) */
static int cover_negative(ut_ctx *x, mpfr_srcptr a, mpfr_srcptr b, int depth, long *budget)
{
    IV(J); IV(F);
    mpfi_interv_fr(J, a, b);
    x->fail = 0;
    link_fn(x, F, J, 0);
    int ok = !x->fail && mpfi_is_strictly_neg(F);
    if (!ok && depth > 0 && --*budget > 0) {
        mpfr_t mid;
        mpfr_init2(mid, CHECK_PREC);
        mpfi_mid(mid, J);
        ok = cover_negative(x, a, mid, depth - 1, budget) && cover_negative(x, mid, b, depth - 1, budget);
        mpfr_clear(mid);
    }
    mpfi_clear(J); mpfi_clear(F);
    return ok;
}

/* Handle k + 1 behind handle k (arc length Sk, point x->px, x->py, spacing d): s holds the
   first root behind, F(s) = 0 with F < 0 on (s, s_k): F' < 0 on W = [inf s, sup s + delta]
   gives F < 0 on (root, sup W]; halving shows it on [sup W, sup Sk - inf d]; and for s'
   above that, |P(s') - P_k| <= s_k - s' < d. 1 when proven, else 0 with why. */
static int ut_link(ut_ctx *x, mpfi_srcptr Sk, mpfi_srcptr d, double hint, mpfi_t s, int k, char *why, size_t nwhy)
{
    x->fail = 0;
    if (!check_newton(link_fn, x, hint, 0.0, s) || x->fail) {
        snprintf(why, nwhy, "handle %d: no interval Newton step from the hint contracted onto the link's root", k + 1);
        return 0;
    }
    IV(W); IV(dF); IV(t);
    mpfr_t a, b;
    mpfr_inits2(CHECK_PREC, a, b, (mpfr_ptr)0);
    mpfi_get_right(a, s);
    mpfi_get_left(b, Sk);
    int ok = mpfr_less_p(a, b);
    if (!ok) snprintf(why, nwhy, "handle %d: the link's root is not proven behind handle %d", k + 1, k);
    int shown = 0;
    for (int i = 0; ok && i < 5 && !shown; ++i) {
        mpfi_div_ui(t, d, 4u << (2 * i)); /* d / 4, d / 16, ... */
        mpfi_get_left(b, t);
        mpfr_add(b, a, b, MPFR_RNDD);
        mpfi_get_left(a, s);
        mpfi_interv_fr(W, a, b);
        mpfi_get_right(a, s);
        x->fail = 0;
        link_fn(x, dF, W, 1);
        shown = !x->fail && mpfi_is_strictly_neg(dF);
    }
    if (ok && !shown) {
        snprintf(why, nwhy, "handle %d: the distance to handle %d is not proven to grow through the root", k + 1, k);
        ok = 0;
    }
    if (ok) {
        mpfr_t e;
        mpfr_init2(e, CHECK_PREC);
        mpfi_get_right(a, W);
        mpfi_get_right(b, Sk);
        mpfi_get_left(e, d);
        mpfr_sub(b, b, e, MPFR_RNDU); /* sup Sk - inf d, rounded up */
        long budget = 4096;
        if (mpfr_less_p(a, b) && !cover_negative(x, a, b, 30, &budget)) {
            snprintf(why, nwhy, "handle %d: another root behind handle %d, nearer than this one, is not ruled out", k + 1, k);
            ok = 0;
        }
        mpfr_clear(e);
    }
    mpfr_clears(a, b, (mpfr_ptr)0);
    mpfi_clear(W); mpfi_clear(dF); mpfi_clear(t);
    return ok;
}

/* the solver's arc lengths with the head at s0 (libdragon's chain in doubles: hints) */
static int uturn_hints(const dragon_case_t *c, double s0, double *h, int n)
{
    dragon_uturn_t du;
    dragon_state_t *st = dragon_state_alloc(c->model.benches);
    int ok = st && dragon_uturn_init(c->model.pitch, c->radius.value, c->ratio.value, &du) == DRAGON_OK &&
             dragon_uturn_chain(&c->model, &du, s0, st) == DRAGON_OK && st->n_handles == n;
    for (int k = 0; ok && k < n; ++k) h[k] = st->theta[k];
    dragon_state_free(st);
    return ok;
}

int check_uturn_troupe(const dragon_case_t *c, const char *time_text, const double *s0, const json_t *hints, check_troupe *t,
                       char *why, size_t nwhy)
{
    if (!check_troupe_init(c, t, why, nwhy)) return 0;
    const int n = t->n;
    check_uturn u;
    int ok = check_uturn_init(&u, c->model_text.pitch.text, c->radius.text, c->ratio.text, why, nwhy);
    double *h = malloc(sizeof(double) * (size_t)n);
    mpfi_t *tg = malloc(sizeof(mpfi_t) * (size_t)n * 2);
    if (!h || !tg) {
        snprintf(why, nwhy, "out of memory");
        ok = 0;
    }
    for (int k = 0; tg && k < 2 * n; ++k) mpfi_init2(tg[k], CHECK_PREC);
    IV(q); IV(num); IV(den); IV(sd); IV(d2);
    ut_ctx x = {&u, &t->m, NULL, NULL, d2, 0};
    if (ok && s0) mpfi_set_d(t->th[0], *s0); /* the head's arc length (a double: exact) */
    else if (ok && check_decimal(q, time_text)) mpfi_mul(t->th[0], t->m.v, q); /* s_0 = v t */
    else if (ok) {
        snprintf(why, nwhy, "the instant %s is not a decimal", time_text);
        ok = 0;
    }
    if (ok && hints) ok = check_hints_read(hints, h, n, "s", why, nwhy);
    else if (ok && !uturn_hints(c, s0 ? *s0 : mpfi_get_d(t->th[0]), h, n)) {
        snprintf(why, nwhy, "the solver gives no chain on the U-turn at %s to start from", time_text);
        ok = 0;
    }
    for (int k = 0; ok && k < n; ++k) {
        if (!ut_eval(&x, t->th[k], t->x[k], t->y[k], tg[2 * k], tg[2 * k + 1])) {
            snprintf(why, nwhy, "handle %d: its spiral angle is not proven from its arc length", k);
            ok = 0;
            break;
        }
        if (k + 1 == n) break;
        x.px = t->x[k];
        x.py = t->y[k];
        mpfi_sqr(d2, t->m.d[k]);
        ok = ut_link(&x, t->th[k], t->m.d[k], h[k + 1], t->th[k + 1], k, why, nwhy);
    }
    /* speeds: D . (sdot_{k+1} T_{k+1} - sdot_k T_k) = 0, sdot_0 = v */
    mpfi_set(sd, t->m.v);
    for (int k = 0; ok && k < n; ++k) {
        mpfi_abs(t->sp[k], sd);
        if (k + 1 == n) break;
        mpfi_sub(q, t->x[k + 1], t->x[k]);
        mpfi_mul(num, q, tg[2 * k]);
        mpfi_mul(den, q, tg[2 * k + 2]);
        mpfi_sub(q, t->y[k + 1], t->y[k]);
        mpfi_mul(q, q, tg[2 * k + 1]);
        mpfi_add(num, num, q);
        mpfi_sub(q, t->y[k + 1], t->y[k]);
        mpfi_mul(q, q, tg[2 * k + 3]);
        mpfi_add(den, den, q);
        if (!(mpfi_is_strictly_pos(den) || mpfi_is_strictly_neg(den))) {
            snprintf(why, nwhy, "handle %d: the bench's rigidity relation has a denominator not proven nonzero", k + 1);
            ok = 0;
            break;
        }
        mpfi_mul(sd, sd, num);
        mpfi_div(sd, sd, den);
    }
    for (int k = 0; tg && k < 2 * n; ++k) mpfi_clear(tg[k]);
    free(tg);
    free(h);
    mpfi_clear(q); mpfi_clear(num); mpfi_clear(den); mpfi_clear(sd); mpfi_clear(d2);
    check_uturn_clear(&u);
    return ok;
}

void check_uturn_safe_until(const json_t *cert, const dragon_case_t *c, check_result *r)
{
    /* REFUTED: an overlap with the head at s0, v from <= s0 <= v time (exact rationals) */
    r->accepted = 0;
    const json_t *w = json_object_get(cert, "witness"), *hp = json_object_get(w, "head_positions"), *pair = json_object_get(w, "pair");
    const double s0 = json_number_value(json_array_get(hp, 0));
    int k = -1, m = -1;
    if (!(json_array_size(hp) == 2 && json_is_real(json_array_get(hp, 0)) && json_is_real(json_array_get(hp, 1)) && isfinite(s0) &&
          s0 == json_number_value(json_array_get(hp, 1)) && json_array_size(pair) == 2 &&
          check_json_int(json_array_get(pair, 0), 0, c->model.benches - 1, &k) &&
          check_json_int(json_array_get(pair, 1), 0, c->model.benches - 1, &m))) {
        snprintf(r->why, sizeof r->why, "the witness has no head position (one number) and pair of an overlap");
        return;
    }
    mpq_t q, v, lo, hi;
    mpq_inits(q, v, lo, hi, NULL);
    mpq_set_d(q, s0);
    const int dec = check_decimal_q(v, c->model_text.head_speed.text) && check_decimal_q(lo, c->from.text) &&
                    check_decimal_q(hi, c->time.text);
    mpq_mul(lo, lo, v);
    mpq_mul(hi, hi, v);
    char at[96];
    snprintf(at, sizeof at, "head position %.17g m", s0);
    if (!dec) snprintf(r->why, sizeof r->why, "the head speed, claim.from or claim.time is not a decimal");
    else if (mpq_cmp(q, lo) < 0 || mpq_cmp(q, hi) > 0)
        snprintf(r->why, sizeof r->why, "the overlap's %s is not within v [%s, %s] s", at, c->from.text, c->time.text);
    else if (check_overlap(c, at, &s0, k, m, json_object_get(json_object_get(w, "geometry"), "point"), r->why, sizeof r->why)) {
        r->accepted = 1;
        snprintf(r->why, sizeof r->why, "benches %d and %d overlap on the U-turn at %s, within [%s, %s] s", k, m, at, c->from.text,
                 c->time.text);
    }
    mpq_clears(q, v, lo, hi, NULL);
}
