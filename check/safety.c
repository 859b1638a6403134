/* safety.c - safe_until and first_collision claims on the spiral (check.h).
 *
 * A sweep of the certificate up to time U (from time F, or from the start) with no
 * pair left out says: no two benches touch at any t in [0, U] ([F, U]); the
 * checker proves it over the head angles [theta_0(U), theta_0(F) or theta_s] (the
 * head's angle falls with time). Times are exact decimals, compared exactly (GMP
 * rationals).
 *   safe_until T, CERTIFIED: a sweep from the start up to U >= T.
 *   safe_until T, REFUTED: two benches overlap at an instant t_w <= T (the
 *     witness's time, pair and interior point).
 *   first_collision, [lo, hi] = [time - tolerance, time + tolerance], CERTIFIED: an
 *     overlap at t_w <= hi and, when lo > 0, a sweep from the start up to U >= lo:
 *     then lo <= T* <= t_w. With a claimed pair, the overlap is that pair's and a
 *     sweep leaving it out covers [F, U] with F <= lo and U >= t_w: no other pair
 *     touches by t_w, so the first to touch is the claimed one.
 *   first_collision, REFUTED: an overlap at t_w < lo (T* <= t_w < lo), or a sweep
 *     from the start up to U >= hi (T* > hi).
 */
#include "check.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define IV(name) mpfi_t name; mpfi_init2(name, CHECK_PREC)

/* a <= b (strict = 0) or a < b (strict = 1), exactly; 0 also when either is no decimal */
static int q_le(const char *a, mpq_srcptr b, int strict)
{
    mpq_t x;
    mpq_init(x);
    int ok = check_decimal_q(x, a) && (strict ? mpq_cmp(x, b) < 0 : mpq_cmp(x, b) <= 0);
    mpq_clear(x);
    return ok;
}

/* the head angle at a decimal time (the hint is the solver's) */
static int head_at(const dragon_case_t *c, const check_model *m, const char *time_text, mpfi_t th)
{
    double hth = 0, hd = 0;
    if (dragon_head_theta(&c->model, strtod(time_text, NULL), &hth, &hd) != DRAGON_OK) return 0;
    return check_head_angle(m, time_text, hth, th);
}

/* A sweep leaving out exactly pair (exk, exm) (none: -1), from a time <= from_le
   (NULL: from the start) up to a time >= until_ge, proven. */
static int safe_span(const json_t *cert, const dragon_case_t *c, mpq_srcptr until_ge, mpq_srcptr from_le, int exk, int exm,
                     int onk, int onm, check_sweep_stats *st, char *why, size_t nwhy)
{
    const json_t *sw = json_object_get(cert, "sweeps");
    const json_t *s = NULL;
    for (size_t i = 0; i < json_array_size(sw) && !s; ++i) {
        const json_t *x = json_array_get(sw, i);
        const char *u = json_string_value(json_object_get(x, "until")), *f = json_string_value(json_object_get(x, "from"));
        const json_t *ex = json_object_get(x, "ex"), *only = json_object_get(x, "only");
        if (!u || (json_object_get(x, "from") && !json_is_null(json_object_get(x, "from")) && !f)) continue;  /* from: a text or null */
        if (exk < 0 ? !json_is_null(ex) && ex != NULL
                    : !(json_array_size(ex) == 2 && json_is_integer(json_array_get(ex, 0)) && json_is_integer(json_array_get(ex, 1)) &&
                        json_integer_value(json_array_get(ex, 0)) == exk && json_integer_value(json_array_get(ex, 1)) == exm))
            continue;
        if (onk < 0 ? !json_is_null(only) && only != NULL
                    : !(json_array_size(only) == 2 && json_is_integer(json_array_get(only, 0)) && json_is_integer(json_array_get(only, 1)) &&
                        json_integer_value(json_array_get(only, 0)) == onk && json_integer_value(json_array_get(only, 1)) == onm))
            continue;
        mpq_t uq;
        mpq_init(uq);
        int fits = check_decimal_q(uq, u) && mpq_cmp(uq, until_ge) >= 0;
        mpq_clear(uq);
        if (fits && (from_le ? f && q_le(f, from_le, 0) : f == NULL)) s = x;
    }
    if (!s) {
        snprintf(why, nwhy, "no sweep in the certificate covers the span it needs%s",
                 exk >= 0 ? " (leaving the claimed pair out)" : onk >= 0 ? " (of the claimed pair alone)" : "");
        return 0;
    }
    const char *until = json_string_value(json_object_get(s, "until")), *from = json_string_value(json_object_get(s, "from"));
    check_model m;
    IV(a); IV(b);
    int ok = check_model_init(&m, c, why, nwhy);
    if (ok && !head_at(c, &m, until, a)) { snprintf(why, nwhy, "the head's angle at %s s is not enclosed", until); ok = 0; }
    if (ok && from && !head_at(c, &m, from, b)) { snprintf(why, nwhy, "the head's angle at %s s is not enclosed", from); ok = 0; }
    if (ok && !from) mpfi_set(b, m.ths);
    if (ok) {
        mpfi_union(a, a, b);
        if (!mpfi_is_strictly_pos(a)) { /* the chain's first-root-behind needs theta > 0 */
            snprintf(why, nwhy, "the head's angle at %s s is not proven positive: past the spiral's centre", until);
            ok = 0;
        }
    }
    if (ok) {
        char w2[700];
        ok = check_sweep(c, s, a, NULL, st, w2, sizeof w2);
        if (!ok) snprintf(why, nwhy, "the sweep up to %s s: %s", until, w2);
    }
    mpfi_clear(a); mpfi_clear(b);
    check_model_clear(&m);
    return ok;
}

/* the overlap of a witness {time, pair, geometry.point}; its time in tw (an exact
   decimal >= 0), its pair in order k < m */
static int witness_overlap(const dragon_case_t *c, const json_t *w, const char **tw, int *k, int *m, char *why, size_t nwhy)
{
    *tw = json_string_value(json_object_get(w, "time"));
    const json_t *pair = json_object_get(w, "pair");
    const int nb = c->model.benches;
    if (!*tw || json_array_size(pair) != 2 || !check_json_int(json_array_get(pair, 0), 0, nb - 1, k) ||
        !check_json_int(json_array_get(pair, 1), 0, nb - 1, m)) {
        snprintf(why, nwhy, "the witness has no instant and pair of an overlap");
        return 0;
    }
    if (*k > *m) { int q = *k; *k = *m; *m = q; }
    mpq_t t, zero;
    mpq_inits(t, zero, NULL);
    const int decimal = check_decimal_q(t, *tw), before_start = decimal && mpq_cmp(t, zero) < 0;
    mpq_clears(t, zero, NULL);
    if (!decimal) { /* the one form of a time here: the comparisons read it exactly */
        snprintf(why, nwhy, "the overlap's instant is not a plain decimal");
        return 0;
    }
    if (before_start) { /* the claims are about t >= 0 */
        snprintf(why, nwhy, "the overlap's instant %s s is before the start", *tw);
        return 0;
    }
    return check_overlap(c, *tw, NULL, *k, *m, json_object_get(json_object_get(w, "geometry"), "point"), why, nwhy);
}

/* the claimed pair in order */
static void claimed_pair(const dragon_case_t *c, int *k, int *m)
{
    *k = c->pair[0] < c->pair[1] ? c->pair[0] : c->pair[1];
    *m = c->pair[0] < c->pair[1] ? c->pair[1] : c->pair[0];
}

void check_safe_until(const json_t *cert, const dragon_case_t *c, check_result *r)
{
    r->accepted = 0;
    const char *verdict = json_string_value(json_object_get(cert, "verdict"));
    mpq_t T;
    mpq_init(T);
    if (!check_decimal_q(T, c->time.text)) snprintf(r->why, sizeof r->why, "claim.time is not a decimal");
    else if (!strcmp(verdict, "CERTIFIED")) {
        check_sweep_stats st;
        if (safe_span(cert, c, T, NULL, -1, -1, -1, -1, &st, r->why, sizeof r->why)) {
            r->accepted = 1;
            snprintf(r->why, sizeof r->why, "no two benches touch for t in [0, %s] s: %ld boxes tile the head angles (%ld pairs, %ld on halves)",
                     c->time.text, st.boxes, st.pairs, st.halved);
        }
    } else if (json_object_get(json_object_get(json_object_get(cert, "witness"), "collision"), "head_theta")) {
        /* an overlap at a head angle theta_w the head reaches by T: theta_0(T) <= theta_w <= theta_s */
        const json_t *col = json_object_get(json_object_get(cert, "witness"), "collision");
        const json_t *ht = json_object_get(col, "head_theta"), *pair = json_object_get(col, "pair");
        const double a = json_number_value(json_array_get(ht, 0)), b = json_number_value(json_array_get(ht, 1));
        check_model mdl;
        IV(thT);
        char at[64];
        snprintf(at, sizeof at, "head angle %.17g rad", a);
        int k = -1, m = -1;
        const int pair_ok = json_array_size(pair) == 2 && check_json_int(json_array_get(pair, 0), 0, c->model.benches - 1, &k) &&
                            check_json_int(json_array_get(pair, 1), 0, c->model.benches - 1, &m);
        const int model_ok = check_model_init(&mdl, c, r->why, sizeof r->why);
        if (!(json_array_size(ht) == 2 && json_is_number(json_array_get(ht, 0)) && json_is_number(json_array_get(ht, 1)) && isfinite(a) &&
              a == b && pair_ok))
            snprintf(r->why, sizeof r->why, "the refutation's head angle is not one angle with a pair");
        else if (!model_ok || !head_at(c, &mdl, c->time.text, thT))
            snprintf(r->why, sizeof r->why, "the head's angle at %s s is not enclosed", c->time.text);
        else if (mpfi_nan_p(thT) || mpfi_nan_p(mdl.ths) || !(mpfi_cmp_d(thT, a) < 0 && mpfi_cmp_d(mdl.ths, a) > 0))  /* theta_0(T) < a < theta_s */
            snprintf(r->why, sizeof r->why, "the head angle %.17g rad is not proven between its angle at %s s and the start", a,
                     c->time.text);
        else if (check_overlap(c, at, &a, k, m, json_object_get(json_object_get(col, "geometry"), "point"), r->why, sizeof r->why)) {
            r->accepted = 1;
            snprintf(r->why, sizeof r->why, "benches %d and %d overlap with the head at %.17g rad, reached before %s s", k, m, a,
                     c->time.text);
        }
        mpfi_clear(thT);
        check_model_clear(&mdl);
    } else {
        const char *tw;
        int k, m;
        if (witness_overlap(c, json_object_get(cert, "witness"), &tw, &k, &m, r->why, sizeof r->why)) {
            if (!q_le(tw, T, 0)) snprintf(r->why, sizeof r->why, "the overlap's instant %s s is not <= %s s", tw, c->time.text);
            else {
                r->accepted = 1;
                snprintf(r->why, sizeof r->why, "benches %d and %d overlap at t = %s s <= %s s", k, m, tw, c->time.text);
            }
        }
    }
    mpq_clear(T);
}

void check_first_collision(const json_t *cert, const dragon_case_t *c, check_result *r)
{
    r->accepted = 0;
    const char *verdict = json_string_value(json_object_get(cert, "verdict"));
    const json_t *w = json_object_get(cert, "witness");
    mpq_t lo, hi, tol, zero;
    mpq_inits(lo, hi, tol, zero, NULL);
    if (!check_decimal_q(lo, c->time.text) || !check_decimal_q(tol, c->tolerance.text)) {
        snprintf(r->why, sizeof r->why, "claim.time or claim.tolerance is not a decimal");
        mpq_clears(lo, hi, tol, zero, NULL);
        return;
    }
    mpq_add(hi, lo, tol);
    mpq_sub(lo, lo, tol);
    check_sweep_stats st = {0, 0, 0}, st2 = {0, 0, 0};
    const char *tw;
    int k, m;
    if (!strcmp(verdict, "CERTIFIED")) {
        const json_t *col = json_object_get(w, "collision");
        if (!witness_overlap(c, col, &tw, &k, &m, r->why, sizeof r->why)) {
        } else if (!q_le(tw, hi, 0)) {
            snprintf(r->why, sizeof r->why, "the overlap's instant %s s is not <= time + tolerance", tw);
        } else if (mpq_cmp(lo, zero) > 0 && !safe_span(cert, c, lo, NULL, -1, -1, -1, -1, &st, r->why, sizeof r->why)) {
        } else if (c->has_pair) {
            int ck, cm;
            claimed_pair(c, &ck, &cm);
            mpq_t twq;
            mpq_init(twq);
            check_decimal_q(twq, tw);  /* witness_overlap read it */
            if (ck != k || cm != m)
                snprintf(r->why, sizeof r->why, "the overlap is of benches %d and %d, not of the claimed pair", k, m);
            else if (safe_span(cert, c, twq, lo, k, m, -1, -1, &st2, r->why, sizeof r->why)) {
                r->accepted = 1;
                snprintf(r->why, sizeof r->why, "the first collision is in [time - tolerance, %s] s and between benches %d and %d: "
                         "%ld + %ld boxes, the overlap at %s s", tw, k, m, st.boxes, st2.boxes, tw);
            }
            mpq_clear(twq);
        } else {
            r->accepted = 1;
            snprintf(r->why, sizeof r->why, "the first collision is in [time - tolerance, %s] s: %ld boxes before it, benches %d and %d overlap at %s s",
                     tw, st.boxes, k, m, tw);
        }
    } else if (json_object_get(w, "collision") && c->has_pair) {
        /* another pair overlaps at t_w while the claimed pair is apart on [0, t_w]: the
           first to touch is not the claimed pair */
        int ck, cm;
        claimed_pair(c, &ck, &cm);
        if (witness_overlap(c, json_object_get(w, "collision"), &tw, &k, &m, r->why, sizeof r->why)) {
            mpq_t twq;
            mpq_init(twq);
            check_decimal_q(twq, tw);  /* witness_overlap read it */
            if (k == ck && m == cm) snprintf(r->why, sizeof r->why, "the overlap is of the claimed pair");
            else if (safe_span(cert, c, twq, NULL, -1, -1, ck, cm, &st, r->why, sizeof r->why)) {
                r->accepted = 1;
                snprintf(r->why, sizeof r->why, "benches %d and %d overlap at %s s while the claimed pair (%d, %d) is apart up to then: "
                         "%ld boxes", k, m, tw, ck, cm, st.boxes);
            }
            mpq_clear(twq);
        }
    } else if (json_object_get(w, "time")) {
        if (witness_overlap(c, w, &tw, &k, &m, r->why, sizeof r->why)) {
            if (!q_le(tw, lo, 1)) snprintf(r->why, sizeof r->why, "the overlap's instant %s s is not < time - tolerance", tw);
            else {
                r->accepted = 1;
                snprintf(r->why, sizeof r->why, "benches %d and %d overlap at t = %s s, before time - tolerance", k, m, tw);
            }
        }
    } else if (safe_span(cert, c, hi, NULL, -1, -1, -1, -1, &st, r->why, sizeof r->why)) {
        r->accepted = 1;
        snprintf(r->why, sizeof r->why, "no two benches touch by time + tolerance: %ld boxes", st.boxes);
    }
    mpq_clears(lo, hi, tol, zero, NULL);
}
