/* cli.c - option parsing and output of the `dragon` subcommands. */
#define _POSIX_C_SOURCE 200809L
#include "cli.h"
#include <dragon.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* ---- trace ---------------------------------------------------------------------- */

int dragon_cli_trace(int argc, char **argv)
{
    opts o = {"trace", dragon_model_default(), 0, 0};
    if (cli_wants_help(argc, argv)) {
        printf("usage: dragon trace [--path spiral|uturn] [--from T0] [--to T1] [--step DT] [--format csv|json]\n"
               "                    [-o FILE] [--radius R] [--ratio K] [model options]\n"
               "Positions and exact speeds (rigid-bench relation, no differences) of handles 0..N\n"
               "at T0, T0+DT, ..., up to T1 (defaults 0, 300, 1). CSV header: t,handle,label,x,y,speed.\n"
               "--path uturn: the U-turn path (pitch 1.7 unless given, circle R = 4.5, arc ratio\n"
               "K = 2); t = 0 when the head reaches the entry point; default window -100..100 s.\n%s",
               CLI_MODEL_HELP);
        return 0;
    }
    if (cli_prescan_case(&o, argc, argv)) return 2;
    double from = NAN, to = NAN, step = 1, radius = 4.5, ratio = 2;
    const char *fmt = "csv", *out = NULL, *from_text = NULL, *step_text = "1";
    int uturn = 0;
    for (int i = 1; i < argc; ++i) {
        int rc;
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (cli_model_option(&o, argc, argv, &i, &rc)) { if (rc) return rc; continue; }
        if (!strcmp(a, "--from")) { if (cli_parse_double(&o, a, v, &from)) return 2; from_text = v; ++i; }
        else if (!strcmp(a, "--to")) { if (cli_parse_double(&o, a, v, &to)) return 2; ++i; }
        else if (!strcmp(a, "--step")) { if (cli_parse_double(&o, a, v, &step)) return 2; step_text = v; ++i; }
        else if (!strcmp(a, "--radius")) { if (cli_parse_double(&o, a, v, &radius)) return 2; ++i; }
        else if (!strcmp(a, "--ratio")) { if (cli_parse_double(&o, a, v, &ratio)) return 2; ++i; }
        else if (!strcmp(a, "--path")) {
            if (!v || (strcmp(v, "spiral") && strcmp(v, "uturn"))) return cli_bad_input(&o, "--path must be spiral or uturn (got '%s')%s", v ? v : "", "");
            uturn = !strcmp(v, "uturn");
            ++i;
        } else if (!strcmp(a, "--format")) {
            if (!v || (strcmp(v, "csv") && strcmp(v, "json"))) return cli_bad_input(&o, "--format must be csv or json (got '%s')%s", v ? v : "", "");
            fmt = v;
            ++i;
        } else if (!strcmp(a, "-o")) { if (!v) return cli_bad_input(&o, "-o needs a file%s%s", "", ""); out = v; ++i; }
        else return cli_bad_input(&o, "unknown option '%s'%s", a, "");
    }
    if (uturn && o.model.path) return cli_bad_input(&o, "--path uturn does not apply: the model of --case has its own path%s%s", "", "");
    if (uturn && !o.pitch_set) o.model.pitch = 1.7;
    if (isnan(from)) { from = uturn ? -100 : 0; from_text = uturn ? "-100" : "0"; }
    if (isnan(to)) {
        to = uturn ? 100 : 300;
        if (o.model.path) dragon_model_time_range(&o.model, NULL, &to);  /* to the path's end */
    }
    if (cli_check_model(&o)) return 2;
    dragon_uturn_t path;
    if (uturn && cli_uturn_path(&o, radius, ratio, &path)) return 2;
    if (!(step > 0)) return cli_bad_input(&o, "--step must be > 0%s%s", "", "");
    if (!(to >= from)) return cli_bad_input(&o, "--to must not be below --from%s%s", "", "");
    double n_inst = floor((to - from) / step + 1e-9) + 1;
    if (n_inst > 1e6) return cli_bad_input(&o, "too many instants (more than 1e6): raise --step%s%s", "", "");
    dragon_state_t *st = dragon_state_alloc(o.model.benches);
    if (!st) return cli_failed(&o, "allocation", DRAGON_E_NOMEM);
    outfile of;
    int rc = cli_out_open(&o, &of, out);
    if (rc) { dragon_state_free(st); return rc; }
    int json = !strcmp(fmt, "json");
    if (json) fprintf(of.f, "{\"path\":\"%s\",\"model\":{\"pitch\":%.17g,\"head_speed\":%.17g,\"benches\":%d},\"instants\":[",
                      uturn ? "uturn" : o.model.path ? "model" : "spiral", o.model.pitch, o.model.head_speed, o.model.benches);
    else fprintf(of.f, "t,handle,label,x,y,speed\n");
    char label[32];
    dragon_status s = DRAGON_OK;
    char tt[80];
    for (long j = 0; j < (long)n_inst; ++j) {
        /* the instant from + j step as a decimal, exactly (the CSV says what was asked),
           and the double nearest it; in doubles when the texts are too long for that */
        double t = from + (double)j * step;
        if (cli_decimal_step(from_text, step_text, j, tt, sizeof tt)) t = strtod(tt, NULL);
        else snprintf(tt, sizeof tt, "%s", cli_instant(t));
        if (t > to) break;
        s = uturn ? dragon_uturn_state_at_time(&o.model, &path, t, st) : dragon_state_at_time(&o.model, t, st);
        if (s != DRAGON_OK) {
            char tb[64];
            snprintf(tb, sizeof tb, "the troupe at t = %.9g s", t);
            cli_failed(&o, tb, s);
            break;
        }
        if (json) fprintf(of.f, "%s{\"t\":%s,\"handles\":[", j ? "," : "", tt);
        for (int k = 0; k < st->n_handles; ++k) {
            dragon_handle_label(k, o.model.benches, label, sizeof label);
            if (json)
                fprintf(of.f, "%s{\"index\":%d,\"label\":\"%s\",\"x\":%.17g,\"y\":%.17g,\"speed\":%.17g}", k ? "," : "",
                        k, label, st->x[k], st->y[k], st->speed[k]);
            else
                fprintf(of.f, "%s,%d,%s,%s,%s,%s\n", tt, k, label, cli_fixed(st->x[k], 12), cli_fixed(st->y[k], 12),
                        cli_fixed(st->speed[k], 12));
        }
        if (json) fprintf(of.f, "]}");
    }
    if (json) fprintf(of.f, "]}\n");
    dragon_state_free(st);
    rc = cli_out_close(&o, &of, s == DRAGON_OK);
    return s != DRAGON_OK ? 1 : rc;
}

/* ---- collide -------------------------------------------------------------------- */

static void print_contact_text(const dragon_model_t *m, int k, int mm, const dragon_contact_t *c)
{
    char a[32], b[32];
    int cb = c->corner_of == 0 ? k : mm, eb = c->corner_of == 0 ? mm : k;
    printf("contact: %s corner of %s meets the %s edge of %s\n", dragon_corner_name(c->corner),
           dragon_bench_label(cb, m->benches, a, sizeof a), dragon_edge_name(c->edge),
           dragon_bench_label(eb, m->benches, b, sizeof b));
}

static void print_contact_json(FILE *f, int k, int mm, const dragon_contact_t *c)
{
    int cb = c->corner_of == 0 ? k : mm, eb = c->corner_of == 0 ? mm : k;
    fprintf(f, "\"contact\":{\"corner_bench\":%d,\"corner\":\"%s\",\"edge_bench\":%d,\"edge\":\"%s\"}", cb,
            dragon_corner_name(c->corner), eb, dragon_edge_name(c->edge));
}

int dragon_cli_collide(int argc, char **argv)
{
    opts o = {"collide", dragon_model_default(), 0, 0};
    if (cli_wants_help(argc, argv)) {
        printf("usage: dragon collide [--from T0] [--to T1] [--tol DT] [--json] [model options]\n"
               "First instant in [T0, T1] (defaults 0 and the head's last instant on the spiral,\n"
               "or at the end of the path of --case)\n"
               "at which two non-adjacent benches touch, as a bracket [t_lo, t_hi] of width <= DT\n"
               "(default 1e-9 s): the minimum margin is > 0 at t_lo and <= 0 at t_hi.\n"
               "The search steps adaptively in time and is a heuristic; dragon-verify proves it.\n%s",
               CLI_MODEL_HELP);
        return 0;
    }
    if (cli_prescan_case(&o, argc, argv)) return 2;
    double from = 0, to = NAN, tol = 1e-9;
    int json = 0;
    for (int i = 1; i < argc; ++i) {
        int rc;
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (cli_model_option(&o, argc, argv, &i, &rc)) { if (rc) return rc; continue; }
        if (!strcmp(a, "--from")) { if (cli_parse_double(&o, a, v, &from)) return 2; ++i; }
        else if (!strcmp(a, "--to")) { if (cli_parse_double(&o, a, v, &to)) return 2; ++i; }
        else if (!strcmp(a, "--tol")) { if (cli_parse_double(&o, a, v, &tol)) return 2; ++i; }
        else if (!strcmp(a, "--json")) json = 1;
        else return cli_bad_input(&o, "unknown option '%s'%s", a, "");
    }
    if (cli_check_model(&o)) return 2;
    if (!(tol >= 1e-12 && tol <= 10)) return cli_bad_input(&o, "--tol must be from 1e-12 to 10 s%s%s", "", "");
    if (isnan(to)) dragon_model_time_range(&o.model, NULL, &to);  /* the head's last instant in the model */
    if (!(to >= from)) return cli_bad_input(&o, "--to must not be below --from%s%s", "", "");
    dragon_collision_t c;
    dragon_status s = dragon_collide_first(&o.model, from, to, tol, &c);
    if (s == DRAGON_E_DOMAIN) {
        if (o.model.path)
            fprintf(stderr, "dragon collide: error: the troupe left the path before any collision (the head past its "
                            "end, or the tail before its start); change --from or --to\n");
        else
            fprintf(stderr, "dragon collide: error: the chain left the spiral model before any collision "
                            "(a bench would span more than half a turn near the centre); lower --to\n");
        return 1;
    }
    if (s == DRAGON_E_NOTFOUND) {
        if (json) printf("{\"collision\":false,\"t_from\":%.17g,\"t_to\":%.17g,\"smallest_margin\":%.17g,\"evaluations\":%d}\n", from, to, c.margin_lo, c.evaluations);
        else printf("no collision found in [%.9g, %.9g] s (smallest margin sampled %.6g m)\n", from, to, c.margin_lo);
        return 0;
    }
    if (s != DRAGON_OK) return cli_failed(&o, "collision search", s);
    char a[32], b[32];
    double r = hypot(c.head_x, c.head_y);
    if (json) {
        printf("{\"collision\":true,\"t_lo\":%.17g,\"t_hi\":%.17g,\"width\":%.3g,\"pair\":[%d,%d],"
               "\"pair_labels\":[\"%s\",\"%s\"],", c.t_lo, c.t_hi, c.t_hi - c.t_lo, c.k, c.m,
               dragon_bench_label(c.k, o.model.benches, a, sizeof a), dragon_bench_label(c.m, o.model.benches, b, sizeof b));
        print_contact_json(stdout, c.k, c.m, &c.contact);
        if (c.jump >= 0) printf(",\"jump\":{\"handle\":%d,\"from\":%.17g,\"to\":%.17g}", c.jump, c.jump_from, c.jump_to);
        else printf(",\"jump\":null");
        printf(",\"head\":{\"x\":%.17g,\"y\":%.17g,\"theta\":%.17g,\"radius\":%.17g},\"margin_lo\":%.3g,\"margin_hi\":%.3g,"
               "\"evaluations\":%d,\"method\":\"adaptive event location then bisection (heuristic; dragon-verify proves)\"}\n",
               c.head_x, c.head_y, c.head_theta, r, c.margin_lo, c.margin_hi, c.evaluations);
    } else {
        printf("first collision: t in [%.10f, %.10f] s (width %.2g s)\n", c.t_lo, c.t_hi, c.t_hi - c.t_lo);
        printf("pair: %s (bench %d) and %s (bench %d)\n", dragon_bench_label(c.k, o.model.benches, a, sizeof a), c.k,
               dragon_bench_label(c.m, o.model.benches, b, sizeof b), c.m);
        print_contact_text(&o.model, c.k, c.m, &c.contact);
        if (o.model.path)
            printf("head: x = %s m, y = %s m, at arc length %.9f m of the path\n", cli_fixed(c.head_x, 9), cli_fixed(c.head_y, 9),
                   c.head_theta);
        else
            printf("head: x = %s m, y = %s m, theta = %.9f rad (radius %.9f m)\n", cli_fixed(c.head_x, 9), cli_fixed(c.head_y, 9),
                   c.head_theta, r);
        printf("margin: %.3g m at t_lo, %.3g m at t_hi; %d evaluations\n", c.margin_lo, c.margin_hi, c.evaluations);
        if (c.jump >= 0) {
            char h[32];
            printf("warning: not a contact: %s (handle %d) jumps from arc length %.9f to %.9f m inside the bracket -- its\n"
                   "first point behind switched to a nearer stretch of the path, which comes back within a bench of\n"
                   "itself there (a turn tighter than half the bench spacing); the chain is not continuous\n",
                   dragon_handle_label(c.jump, o.model.benches, h, sizeof h), c.jump, c.jump_from, c.jump_to);
        }
    }
    return 0;
}

/* ---- pitch ------------------------------------------------------------------------ */

int dragon_cli_pitch(int argc, char **argv)
{
    opts o = {"pitch", dragon_model_default(), 0, 0};
    if (cli_wants_help(argc, argv)) {
        printf("usage: dragon pitch [--radius R] [--range LO HI] [--scan N] [--tol DP] [--json] [model options]\n"
               "Least pitch in [LO, HI] (default [0.35, 0.55]) for which the troupe, started as in\n"
               "the model, brings the head to radius R (default 4.5) with no collision on the way.\n"
               "The range is scanned with N samples (default 21) and every change of feasibility\n"
               "is reported (the samples run on all cores); the lowest infeasible->feasible change\n"
               "is narrowed to width DP (default 1e-8 m) by Brent's method on the colliding pair's\n"
               "smallest margin, each end decided by a run of the whole troupe. Heuristic (the\n"
               "collision search samples time); dragon-verify proves.\n%s",
               CLI_MODEL_HELP);
        return 0;
    }
    if (cli_prescan_case(&o, argc, argv)) return 2;
    double R = 4.5, lo = 0.35, hi = 0.55, tol = 1e-8;
    int n = 21, json = 0, range_given = 0;
    for (int i = 1; i < argc; ++i) {
        int rc;
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (cli_model_option(&o, argc, argv, &i, &rc)) { if (rc) return rc; continue; }
        if (!strcmp(a, "--radius")) { if (cli_parse_double(&o, a, v, &R)) return 2; ++i; }
        else if (!strcmp(a, "--range")) {
            if (cli_parse_double(&o, a, v, &lo)) return 2;
            if (cli_parse_double(&o, a, i + 2 < argc ? argv[i + 2] : NULL, &hi)) return 2;
            range_given = 1;
            i += 2;
        } else if (!strcmp(a, "--scan")) { if (cli_parse_int(&o, a, v, 2, 4096, &n)) return 2; ++i; }
        else if (!strcmp(a, "--tol")) { if (cli_parse_double(&o, a, v, &tol)) return 2; ++i; }
        else if (!strcmp(a, "--json")) json = 1;
        else return cli_bad_input(&o, "unknown option '%s'%s", a, "");
    }
    if (cli_no_path(&o, "the least pitch")) return 2;
    if (cli_check_model(&o)) return 2;
    if (!(R > 0 && R <= 1000)) return cli_bad_input(&o, "--radius must be > 0 and <= 1000 m%s%s", "", "");
    if (!(lo < hi)) return cli_bad_input(&o, "--range: LO must be below HI%s%s", "", "");
    if (!(lo > dragon_model_max_width(&o.model))) {
        char w[32];
        snprintf(w, sizeof w, "%g", dragon_model_max_width(&o.model));
        return cli_bad_input(&o, "--range: LO must exceed the bench width %s m (the benches cannot fit otherwise)%s", w, "");
    }
    if (!(hi <= 100)) return cli_bad_input(&o, "--range: HI must be <= 100 m%s%s", "", "");
    if (!(tol >= 1e-14 && tol <= 1)) return cli_bad_input(&o, "--tol must be from 1e-14 to 1 m%s%s", "", "");
    /* below radius / start turn the head starts inside the circle: no answer there */
    double dlo = dragon_pitch_domain_lo(&o.model, R);
    char why[256];
    if (!(hi >= dlo)) {
        snprintf(why, sizeof why, "every pitch of the range is below radius / start turn = %.10g m: the head starts inside the %g m circle", dlo, R);
        return cli_bad_input(&o, "--range: %s%s", why, "");
    }
    if (lo < dlo) {
        if (range_given) {
            snprintf(why, sizeof why, "LO = %g m is below radius / start turn = %.10g m: for smaller pitches the head starts inside the %g m circle", lo, dlo, R);
            return cli_bad_input(&o, "--range: %s; start the range at %s or above", why, "radius / start turn");
        }
        lo = dlo; /* the default range starts where the question has an answer (said below) */
    }
    dragon_pitch_result_t r;
    dragon_status s = dragon_pitch_min(&o.model, R, lo, hi, n, tol, &r);
    if (s == DRAGON_E_NOTFOUND) {
        if (json) printf("{\"feasible_in_range\":false,\"range\":[%.17g,%.17g],\"scan\":%d}\n", lo, hi, n);
        else printf("no pitch in [%g, %g] is feasible for radius %g (scan of %d)\n", lo, hi, R, n);
        return 0;
    }
    if (s != DRAGON_OK) return cli_failed(&o, "pitch search", s);
    char a[32], b[32];
    if (json) {
        printf("{\"feasible_in_range\":true,\"pitch_lo\":%.17g,\"pitch_hi\":%.17g,\"width\":%.3g,\"radius\":%.17g,"
               "\"range\":[%.17g,%.17g],\"lo_feasible\":%s,",
               r.pitch_lo, r.pitch_hi, r.pitch_hi - r.pitch_lo, R, lo, hi, r.lo_feasible ? "true" : "false");
        if (!r.lo_feasible) {
            printf("\"pair\":[%d,%d],", r.k, r.m);
            print_contact_json(stdout, r.k, r.m, &r.contact);
            printf(",\"head_radius\":%.17g,\"t_collision\":%.17g,", r.head_radius, r.t_collision);
        }
        printf("\"scan\":{\"samples\":%d,\"flips\":[", r.n_scan);
        for (int i = 0; i < r.n_flips && i < DRAGON_PITCH_MAX_FLIPS; ++i) printf("%s%.17g", i ? "," : "", r.flips[i]);
        printf("],\"nonmonotone\":%s}}\n", r.nonmonotone ? "true" : "false");
    } else {
        if (r.lo_feasible) {
            if (!range_given && lo == dlo)
                printf("the minimum pitch is radius / start turn = %.10g m: there the head starts on the %g m circle, and below\n"
                       "it inside; no lower pitch has an answer\n", lo, R);
            else printf("the low end of the range, %g m, is already feasible: widen --range\n", lo);
            return 0;
        }
        printf("minimum pitch: in [%.10f, %.10f] m (width %.2g m): infeasible below, feasible above\n", r.pitch_lo,
               r.pitch_hi, r.pitch_hi - r.pitch_lo);
        printf("critical contact at pitch %.10f: %s and %s at t = %.6f s, head radius %.6f m\n", r.pitch_lo,
               dragon_bench_label(r.k, o.model.benches, a, sizeof a), dragon_bench_label(r.m, o.model.benches, b, sizeof b),
               r.t_collision, r.head_radius);
        print_contact_text(&o.model, r.k, r.m, &r.contact);
        printf("scan: %d samples in [%.10g, %g]%s, %d change(s) of feasibility%s\n", r.n_scan, lo, hi,
               !range_given && lo == dlo ? " (from radius / start turn: below it the head starts inside the circle)" : "", r.n_flips,
               r.nonmonotone ? " -- feasibility is NOT monotone in the pitch here" : "");
    }
    return 0;
}

/* ---- solve --------------------------------------------------------------------------- */

/* The contest's table of selected handles: (x, y) speed at t0, t0 + dt, ..., t1. */
/* the handles the contest's tables ask for: head, bodies 1, 51, 101, 151, 201, tail, tail (rear) */
static const int TABLE_HANDLES[] = {0, 1, 51, 101, 151, 201, -1, -2};

/* Question 2's table: x, y and speed of the same handles at one instant. */
static void print_snapshot(const dragon_model_t *m, double t, dragon_state_t *st)
{
    if (dragon_state_at_time(m, t, st) != DRAGON_OK) return;
    printf("    at t = %s s:\n    %-14s  %12s  %12s  %12s\n", cli_instant(t), "handle", "x (m)", "y (m)", "speed (m/s)");
    char lab[32];
    for (int q = 0; q < 8; ++q) {
        int k = TABLE_HANDLES[q] == -1 ? m->benches - 1 : TABLE_HANDLES[q] == -2 ? m->benches : TABLE_HANDLES[q];
        if (k > m->benches) continue;
        printf("    %-14s  %12s  %12s  %12s\n", dragon_handle_label(k, m->benches, lab, sizeof lab), cli_fixed(st->x[k], 6),
               cli_fixed(st->y[k], 6), cli_fixed(st->speed[k], 6));
    }
}

static void print_table(const dragon_model_t *m, const dragon_uturn_t *u, int t0, int t1, int dt, dragon_state_t *st)
{
    const int *show = TABLE_HANDLES;
    printf("    %-14s", "handle");
    for (int t = t0; t <= t1; t += dt) printf("  %22d s", t);
    printf("\n");
    char lab[32];
    for (int q = 0; q < 8; ++q) {
        int k = show[q] == -1 ? m->benches - 1 : show[q] == -2 ? m->benches : show[q];
        if (k > m->benches) continue;
        printf("    %-14s", dragon_handle_label(k, m->benches, lab, sizeof lab));
        for (int t = t0; t <= t1; t += dt) {
            dragon_status s = u ? dragon_uturn_state_at_time(m, u, t, st) : dragon_state_at_time(m, t, st);
            if (s != DRAGON_OK) { printf("  %24s", "-"); continue; }
            printf("  (%9s,%9s) %8s", cli_fixed(st->x[k], 6), cli_fixed(st->y[k], 6), cli_fixed(st->speed[k], 6));
        }
        printf("\n");
    }
}

int dragon_cli_solve(int argc, char **argv)
{
    opts o = {"solve", dragon_model_default(), 0, 0};
    if (cli_wants_help(argc, argv)) {
        printf("usage: dragon solve [-o DIR] [model options]\n"
               "Answers the competition's five questions and writes DIR/result1.xlsx (every handle\n"
               "each second 0..300 s: sheets 位置 and 速度), DIR/result2.xlsx (every handle at the\n"
               "first collision instant) and DIR/result4.xlsx (the U-turn path, pitch 1.7 m, each\n"
               "second -100..100 s). DIR defaults to the current folder. The model options apply to\n"
               "questions 1-3; questions 4-5 use pitch 1.7 m and the model's other values.\n%s", CLI_MODEL_HELP);
        return 0;
    }
    if (cli_prescan_case(&o, argc, argv)) return 2;
    const char *dir = ".";
    for (int i = 1; i < argc; ++i) {
        int rc;
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (cli_model_option(&o, argc, argv, &i, &rc)) { if (rc) return rc; continue; }
        if (!strcmp(a, "-o")) { if (!v) return cli_bad_input(&o, "-o needs a folder%s%s", "", ""); dir = v; ++i; }
        else return cli_bad_input(&o, "unknown option '%s'%s", a, "");
    }
    if (cli_no_path(&o, "the competition's five questions")) return 2;
    if (cli_check_model(&o)) return 2;
    if (cli_out_dir(&o, dir)) return 2;
    size_t dl = strlen(dir) + 32;
    char *p1 = malloc(dl), *p2 = malloc(dl), *p4 = malloc(dl);
    if (!p1 || !p2 || !p4) { free(p1); free(p2); free(p4); return cli_failed(&o, "allocation", DRAGON_E_NOMEM); }
    snprintf(p1, dl, "%s/result1.xlsx", dir);
    snprintf(p2, dl, "%s/result2.xlsx", dir);
    snprintf(p4, dl, "%s/result4.xlsx", dir);
    double times[301];
    for (int j = 0; j <= 300; ++j) times[j] = j;
    int rc = 0;
    dragon_status s = dragon_xlsx_write_trace(p1, &o.model, times, 301);
    if (s != DRAGON_OK) { rc = cli_failed(&o, p1, s); goto out; }
    printf("Q1: wrote %s (positions and speeds of %d handles, 0..300 s)\n", p1, o.model.benches + 1);
    dragon_state_t *st = dragon_state_alloc(o.model.benches);
    if (!st) { rc = cli_failed(&o, "allocation", DRAGON_E_NOMEM); goto out; }
    print_table(&o.model, NULL, 0, 300, 60, st);
    dragon_state_free(st);
    double to;
    dragon_model_time_range(&o.model, NULL, &to);
    dragon_collision_t c;
    s = dragon_collide_first(&o.model, 0, to, 1e-9, &c);
    if (s == DRAGON_OK) {
        s = dragon_xlsx_write_snapshot(p2, &o.model, c.t_hi);
        if (s != DRAGON_OK) { rc = cli_failed(&o, p2, s); goto out; }
        char a[32], bb[32];
        printf("Q2: first collision in [%.10f, %.10f] s: %s and %s; wrote %s (state at %s s)\n", c.t_lo, c.t_hi,
               dragon_bench_label(c.k, o.model.benches, a, sizeof a), dragon_bench_label(c.m, o.model.benches, bb, sizeof bb),
               p2, cli_instant(c.t_hi));
        dragon_state_t *s2 = dragon_state_alloc(o.model.benches);
        if (!s2) { rc = cli_failed(&o, "allocation", DRAGON_E_NOMEM); goto out; }
        print_snapshot(&o.model, c.t_hi, s2);
        dragon_state_free(s2);
    } else {
        printf("Q2: no collision found (%s); result2.xlsx not written\n", dragon_strerror(s));
    }
    dragon_pitch_result_t pr;
    s = dragon_pitch_min(&o.model, 4.5, 0.35, 0.55, 21, 1e-8, &pr);
    if (s == DRAGON_OK && !pr.lo_feasible)
        printf("Q3: minimum pitch for the 4.5 m circle in [%.10f, %.10f] m (scan 0.35..0.55, %d flip(s)%s)\n",
               pr.pitch_lo, pr.pitch_hi, pr.n_flips, pr.nonmonotone ? ", NOT monotone" : "");
    else
        printf("Q3: no bracket in [0.35, 0.55] (%s)\n", dragon_strerror(s));
    {
        dragon_model_t m4 = o.model;
        m4.pitch = 1.7;
        dragon_uturn_t u;
        s = dragon_uturn_init(m4.pitch, 4.5, 2, &u);
        if (s != DRAGON_OK) { rc = cli_failed(&o, "U-turn path", s); goto out; }
        double t4[201];
        for (int j = 0; j <= 200; ++j) t4[j] = j - 100;
        s = dragon_xlsx_write_trace_uturn(p4, &m4, &u, t4, 201);
        if (s != DRAGON_OK) { rc = cli_failed(&o, p4, s); goto out; }
        printf("Q4: U-turn S-curve length %.9f m (r1 = %.9f m, r2 = %.9f m); the same for every ratio\n"
               "    (r1 + r2 and the swept angle are fixed by the entry point); wrote %s (-100..100 s)\n",
               u.length, u.r1, u.r2, p4);
        dragon_state_t *s4 = dragon_state_alloc(m4.benches);
        if (!s4) { rc = cli_failed(&o, "allocation", DRAGON_E_NOMEM); goto out; }
        print_table(&m4, &u, -100, 100, 50, s4);
        dragon_state_free(s4);
        dragon_maxspeed_t ms;
        char lab4[32];
        s = dragon_uturn_max_ratio(&m4, &u, -100, 100, 0.1, 2, &ms);
        if (s != DRAGON_OK) { rc = cli_failed(&o, "speed-ratio search", s); goto out; }
        printf("Q5: largest head speed with every handle <= 2 m/s: in [%.10f, %.10f] m/s (peak ratio %.9f,\n"
               "    %s on %s, t = %.6f s at 1 m/s)\n", ms.speed_lo, ms.speed_hi, ms.ratio_hi,
               dragon_handle_label(ms.handle, m4.benches, lab4, sizeof lab4),
               ms.piece == 1 ? "arc 1" : ms.piece == 2 ? "arc 2" : ms.piece == 0 ? "the spiral in" : "the spiral out",
               0.5 * (ms.t_lo + ms.t_hi));
    }
out:
    free(p1);
    free(p2);
    free(p4);
    return rc;
}
