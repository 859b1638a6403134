/* cli_uturn.c - `dragon uturn` (the U-turn geometry) and `dragon maxspeed` (the head-speed limit). */
#include "cli.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *piece_name(const dragon_path_t *path, int p)
{
    static const char *names[] = {"spiral in", "arc 1", "arc 2", "spiral out"};
    if (!path) return p >= 0 && p <= 3 ? names[p] : "?";
    static char b[64];
    static const char *kinds[] = {"line", "arc", "spiral"};
    if (p < 0 || p >= path->n) return "?";
    snprintf(b, sizeof b, "piece %d (%s)", p, kinds[path->pieces[p].kind]);
    return b;
}

int cli_uturn_path(opts *o, double radius, double ratio, dragon_uturn_t *u)
{
    double start = o->model.pitch * o->model.start_turn;
    if (!(radius > 0 && radius < start)) {
        char b[64];
        snprintf(b, sizeof b, "%g m", start);
        return cli_bad_input(o, "--radius must be > 0 and below the start radius %s%s", b, "");
    }
    if (!(ratio >= 1e-3 && ratio <= 1e3)) return cli_bad_input(o, "--ratio must be from 0.001 to 1000%s%s", "", "");
    if (dragon_uturn_init(o->model.pitch, radius, ratio, u) != DRAGON_OK)
        return cli_bad_input(o, "the U-turn cannot be built for pitch %s%s", "and radius given", "");
    return 0;
}

static const char UTURN_HELP[] =
    "  --radius R       the turning circle (default 4.5 m)\n"
    "  --ratio K        arc radii r1 / r2 (default 2)\n"
    "  (the pitch defaults to 1.7 m for the U-turn)\n";

/* common options of uturn / maxspeed; returns 1 if argv[*i] was one */
static int uturn_option(opts *o, int argc, char **argv, int *i, double *radius, double *ratio, int *rc)
{
    const char *a = argv[*i], *v = *i + 1 < argc ? argv[*i + 1] : NULL;
    *rc = 0;
    if (!strcmp(a, "--radius")) { *rc = cli_parse_double(o, a, v, radius); ++*i; return 1; }
    if (!strcmp(a, "--ratio")) { *rc = cli_parse_double(o, a, v, ratio); ++*i; return 1; }
    return cli_model_option(o, argc, argv, i, rc);
}

int dragon_cli_uturn(int argc, char **argv)
{
    opts o = {"uturn", dragon_model_default(), 0, 0};
    if (cli_wants_help(argc, argv)) {
        printf("usage: dragon uturn [--pitch P] [--radius R] [--ratio K] [--json]\n"
               "The U-turn path: spiral in (pitch P), at radius R an S-curve of two tangent arcs\n"
               "r1 = K r2, tangent to the spiral in at the entry and to the spiral out (the spiral\n"
               "in reflected through the centre) at the exit. Prints the radii, centres, entry,\n"
               "exit, joint, swept angle and lengths (closed forms, double precision).\n%s%s",
               UTURN_HELP, CLI_MODEL_HELP);
        return 0;
    }
    if (cli_prescan_case(&o, argc, argv)) return 2;
    double radius = 4.5, ratio = 2;
    int json = 0;
    for (int i = 1; i < argc; ++i) {
        int rc;
        if (uturn_option(&o, argc, argv, &i, &radius, &ratio, &rc)) { if (rc) return rc; continue; }
        if (!strcmp(argv[i], "--json")) json = 1;
        else return cli_bad_input(&o, "unknown option '%s'%s", argv[i], "");
    }
    if (cli_no_path(&o, "the U-turn")) return 2;
    if (!o.pitch_set) o.model.pitch = 1.7;
    if (cli_check_model(&o)) return 2;
    dragon_uturn_t u;
    if (cli_uturn_path(&o, radius, ratio, &u)) return 2;
    if (json) {
        printf("{\"pitch\":%.17g,\"radius\":%.17g,\"ratio\":%.17g,\"length\":%.17g,\"r1\":%.17g,\"r2\":%.17g,"
               "\"len1\":%.17g,\"len2\":%.17g,\"alpha\":%.17g,\"theta_entry\":%.17g,"
               "\"entry\":[%.17g,%.17g],\"exit\":[%.17g,%.17g],\"centers\":[[%.17g,%.17g],[%.17g,%.17g]],"
               "\"joint\":[%.17g,%.17g],\"tangent\":[%.17g,%.17g],\"max_radius\":%.17g,\"inside\":%s}\n",
               u.pitch, u.radius, u.ratio, u.length, u.r1, u.r2, u.len1, u.len2, u.alpha, u.theta_a, u.entry[0],
               u.entry[1], u.exit[0], u.exit[1], u.c1[0], u.c1[1], u.c2[0], u.c2[1], u.joint[0], u.joint[1],
               u.tangent[0], u.tangent[1], u.max_radius, u.max_radius <= u.radius * (1 + 1e-12) ? "true" : "false");
        return 0;
    }
    printf("U-turn for pitch %g m, circle radius %g m, arc ratio %g\n", u.pitch, u.radius, u.ratio);
    printf("S-curve length: %.12f m (arc 1: %.12f m, arc 2: %.12f m)\n", u.length, u.len1, u.len2);
    printf("radii: r1 = %.12f m, r2 = %.12f m (r1 + r2 = R sqrt(1 + theta^2) / theta)\n", u.r1, u.r2);
    printf("each arc sweeps %.12f rad (= 2 atan(theta_entry), theta_entry = %.12f)\n", u.alpha, u.theta_a);
    printf("entry A = (%s, %s), exit B = (%s, %s)\n", cli_fixed(u.entry[0], 9), cli_fixed(u.entry[1], 9), cli_fixed(u.exit[0], 9),
           cli_fixed(u.exit[1], 9));
    printf("centres C1 = (%s, %s), C2 = (%s, %s); joint (%s, %s)\n", cli_fixed(u.c1[0], 9), cli_fixed(u.c1[1], 9),
           cli_fixed(u.c2[0], 9), cli_fixed(u.c2[1], 9), cli_fixed(u.joint[0], 9), cli_fixed(u.joint[1], 9));
    printf("farthest point of the S-curve from the centre: %.9f m (%s the circle)\n", u.max_radius,
           u.max_radius <= u.radius * (1 + 1e-12) ? "inside" : "OUTSIDE");
    return 0;
}

int dragon_cli_maxspeed(int argc, char **argv)
{
    opts o = {"maxspeed", dragon_model_default(), 0, 0};
    if (cli_wants_help(argc, argv)) {
        printf("usage: dragon maxspeed [--limit L] [--from T0] [--to T1] [--step DT] [--json] [--radius R]\n"
               "                       [--ratio K] [model options]\n"
               "Largest head speed v such that no handle exceeds L m/s (default 2) while the head\n"
               "travels the U-turn path for t in [T0, T1] at that speed v (default -100..100 s; with\n"
               "T0 <= 0 <= T1 the answer solves v max v_k / v_0 = L over the window's positions v t;\n"
               "otherwise the times are at the model's head speed). Speeds scale with the head speed;\n"
               "the maximum is found by a scan every DT s (default 0.1) refined by golden-section\n"
               "search of the continuous function max_k v_k / v_0 to 1e-9 s, and printed as a\n"
               "bracket. A heuristic: dragon-verify's max_head_speed claim proves the digits.\n"
               "With the path of --case: the head at its \"head\" at t = 0, default window 0 to the\n"
               "instant it reaches the path's end (--radius and --ratio do not apply).\n%s%s",
               UTURN_HELP, CLI_MODEL_HELP);
        return 0;
    }
    if (cli_prescan_case(&o, argc, argv)) return 2;
    double radius = 4.5, ratio = 2, limit = 2, from = NAN, to = NAN, step = 0.1;
    int json = 0, uturn_opt = 0;
    for (int i = 1; i < argc; ++i) {
        int rc;
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--radius") || !strcmp(a, "--ratio")) uturn_opt = 1;
        if (uturn_option(&o, argc, argv, &i, &radius, &ratio, &rc)) { if (rc) return rc; continue; }
        if (!strcmp(a, "--limit")) { if (cli_parse_double(&o, a, v, &limit)) return 2; ++i; }
        else if (!strcmp(a, "--from")) { if (cli_parse_double(&o, a, v, &from)) return 2; ++i; }
        else if (!strcmp(a, "--to")) { if (cli_parse_double(&o, a, v, &to)) return 2; ++i; }
        else if (!strcmp(a, "--step")) { if (cli_parse_double(&o, a, v, &step)) return 2; ++i; }
        else if (!strcmp(a, "--json")) json = 1;
        else return cli_bad_input(&o, "unknown option '%s'%s", a, "");
    }
    const dragon_path_t *own = o.model.path;
    if (own && uturn_opt) return cli_bad_input(&o, "--radius and --ratio do not apply: the model of --case has its own path%s%s", "", "");
    if (!o.pitch_set) o.model.pitch = 1.7;
    if (cli_check_model(&o)) return 2;
    dragon_uturn_t u;
    if (!own && cli_uturn_path(&o, radius, ratio, &u)) return 2;
    if (isnan(from)) from = own ? 0 : -100;
    if (isnan(to)) {
        to = 100;
        if (own) dragon_model_time_range(&o.model, NULL, &to);
    }
    if (!(limit > 0 && limit <= 1e6)) return cli_bad_input(&o, "--limit must be > 0 and <= 1e6 m/s%s%s", "", "");
    if (!(to > from)) return cli_bad_input(&o, "--to must be above --from%s%s", "", "");
    if (!(step >= 1e-6 && step <= 10)) return cli_bad_input(&o, "--step must be from 1e-6 to 10 s%s%s", "", "");
    if ((to - from) / step > 1e7) return cli_bad_input(&o, "too many samples (more than 1e7): raise --step%s%s", "", "");
    dragon_maxspeed_t r;
    dragon_path_t up;
    if (!own) up = dragon_uturn_path(&u);
    const dragon_path_t *path = own ? own : &up;
    double s_at_0 = own ? o.model.path_head : 0;
    dragon_status s = from <= 0 && to >= 0 ? dragon_path_speed_limit(&o.model, path, s_at_0, from, to, step, limit, &r)
                                         : dragon_path_max_ratio(&o.model, path, s_at_0, from, to, step, limit, &r);
    if (s != DRAGON_OK) return cli_failed(&o, "speed-ratio search", s);
    char lab[32];
    dragon_handle_label(r.handle, o.model.benches, lab, sizeof lab);
    if (json) {
        printf("{\"limit\":%.17g,\"speed_lo\":%.17g,\"speed_hi\":%.17g,\"ratio_lo\":%.17g,\"ratio_hi\":%.17g,"
               "\"t_lo\":%.17g,\"t_hi\":%.17g,\"handle\":%d,\"handle_last\":%d,\"label\":\"%s\",\"piece\":\"%s\",\"window\":[%.17g,%.17g],"
               "\"samples\":%d,\"method\":\"scan every %g s, golden-section refinement (heuristic; dragon-verify proves)\"}\n",
               limit, r.speed_lo, r.speed_hi, r.ratio_lo, r.ratio_hi, r.t_lo, r.t_hi, r.handle, r.handle_last, lab, piece_name(own, r.piece),
               from, to, r.samples, step);
        return 0;
    }
    printf("head-speed limit: in [%.10f, %.10f] m/s (no handle above %g m/s on t in [%g, %g] s)\n", r.speed_lo,
           r.speed_hi, limit, from, to);
    printf("peak speed ratio v_k / v_0 in [%.12f, %.12f], %s (handle %d) on %s", r.ratio_lo, r.ratio_hi, lab,
           r.handle, piece_name(own, r.piece));
    if (r.handle_last > r.handle) printf(" (handles %d..%d share it: they move rigidly on one arc)", r.handle, r.handle_last);
    printf("\n");
    printf("at t in [%.10f, %.10f] s (head speed %g m/s); %d chain solves\n", r.t_lo, r.t_hi, o.model.head_speed,
           r.samples);
    return 0;
}
