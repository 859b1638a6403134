/* cli_draw.c - `dragon draw`, `dragon plot margin|speed` and `dragon animate`. */
#define _POSIX_C_SOURCE 200809L
#include "cli.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <jansson.h>
#include <spawn.h>
#include <sys/wait.h>

int cli_pic_option(opts *o, pic *p, int argc, char **argv, int *i, int *rc)
{
    const char *a = argv[*i], *v = *i + 1 < argc ? argv[*i + 1] : NULL;
    *rc = 0;
    if (!strcmp(a, "--path")) {
        if (!v || (strcmp(v, "spiral") && strcmp(v, "uturn")))
            *rc = cli_bad_input(o, "--path must be spiral or uturn (got '%s')%s", v ? v : "", "");
        else p->uturn = !strcmp(v, "uturn");
        ++*i;
        return 1;
    }
    if (!strcmp(a, "--radius")) { *rc = cli_parse_double(o, a, v, &p->radius); ++*i; return 1; }
    if (!strcmp(a, "--ratio")) { *rc = cli_parse_double(o, a, v, &p->ratio); ++*i; return 1; }
    if (!strcmp(a, "-o")) {
        if (!v) *rc = cli_bad_input(o, "-o needs a file%s%s", "", "");
        p->out = v;
        ++*i;
        return 1;
    }
    if (!strcmp(a, "--format")) {
        p->format = dragon_format_parse(v);
        if (p->format == DRAGON_FORMAT_AUTO) *rc = cli_bad_input(o, "--format must be png, svg, pdf or html (got '%s')%s", v ? v : "", "");
        ++*i;
        return 1;
    }
    return cli_model_option(o, argc, argv, i, rc);
}

int cli_is_stream(const char *path)
{
    struct stat sb;
    if (!strcmp(path, "-") || !strcmp(path, "/dev/stdout")) return 1;
    return stat(path, &sb) == 0 && (S_ISCHR(sb.st_mode) || S_ISBLK(sb.st_mode) || S_ISFIFO(sb.st_mode));
}

static const char *format_name(dragon_format f)
{
    return f == DRAGON_FORMAT_PNG ? "png" : f == DRAGON_FORMAT_SVG ? "svg" : f == DRAGON_FORMAT_PDF ? "pdf" : "html";
}

int cli_pic_finish(opts *o, pic *p, dragon_uturn_t *u, unsigned want, dragon_format dflt)
{
    if (p->uturn && o->model.path)
        return cli_bad_input(o, "--path uturn does not apply: the model of --case has its own path%s%s", "", "");
    if (p->uturn && !o->pitch_set) o->model.pitch = 1.7;
    if (cli_check_model(o)) return 2;
    if (p->uturn && cli_uturn_path(o, p->radius, p->ratio, u)) return 2;
    if (!p->out) return cli_bad_input(o, "-o FILE is required%s%s", "", "");
    if (!want) {
        if (p->format != DRAGON_FORMAT_AUTO) return cli_bad_input(o, "--format does not apply: -o names a folder%s%s", "", "");
        return 0;
    }
    char names[64] = "";
    for (int f = DRAGON_FORMAT_PNG; f <= DRAGON_FORMAT_HTML; ++f)
        if (want & (1u << f)) {
            size_t n = strlen(names);
            snprintf(names + n, sizeof names - n, "%s.%s", n ? ", " : "", format_name((dragon_format)f));
        }
    p->to_stream = cli_is_stream(p->out);
    dragon_format ext = dragon_draw_format(p->out);
    if (p->format == DRAGON_FORMAT_AUTO) {
        if (ext != DRAGON_FORMAT_AUTO && (want & (1u << ext))) p->format = ext;
        else if (p->to_stream) p->format = dflt;
        else return cli_bad_input(o, "-o %s: the name must end in one of %s (or give --format)", p->out, names);
    } else if (ext != DRAGON_FORMAT_AUTO && ext != p->format && !p->to_stream) {
        char why[160];
        snprintf(why, sizeof why, "the name ends in .%s but --format is %s", format_name(ext), format_name(p->format));
        return cli_bad_input(o, "-o %s: %s", p->out, why);
    }
    if (!(want & (1u << p->format)))
        return cli_bad_input(o, "--format %s: this command writes %s", format_name(p->format), names);
    if (cli_out_check(o, p->out)) return 2;
    return 0;
}

/* the picture formats of draw and plot */
#define PICTURES ((1u << DRAGON_FORMAT_PNG) | (1u << DRAGON_FORMAT_SVG) | (1u << DRAGON_FORMAT_PDF))

static int draw_failed(opts *o, const char *path, dragon_status s, double t)
{
    if (s == DRAGON_E_IO) fprintf(stderr, "dragon %s: error: %s: cannot write\n", o->cmd, path);
    else if (s == DRAGON_E_DOMAIN)
        fprintf(stderr, "dragon %s: error: no troupe at t = %g s (the head would be past the centre of the spiral)\n", o->cmd, t);
    else fprintf(stderr, "dragon %s: error: %s: %s\n", o->cmd, path, dragon_strerror(s));
    return s == DRAGON_E_DOMAIN || s == DRAGON_E_INVAL ? 2 : 1;
}

static const char PIC_HELP[] =
    "  --path spiral|uturn  the spiral in (default) or the U-turn path (pitch 1.7 unless given)\n"
    "  --radius R, --ratio K  the U-turn's circle and arc ratio (4.5, 2)\n"
    "  -o FILE          output: a file (written to a temporary, renamed when complete), or '-',\n"
    "                   /dev/stdout, a device or a FIFO (written into directly)\n"
    "  --format png|svg|pdf  the format; by default the file's extension (.png, .svg, .pdf),\n"
    "                   PNG for '-' and devices\n";

/* "p/q" or a decimal, as a double (for drawing only). Integers of more than 300
   digits (the exact witnesses of 1024-bit proofs) lose the same number of trailing
   digits in both, so that their ratio stays finite. */
static int rational_d(json_t *j, double *out)
{
    if (json_is_number(j)) { *out = json_number_value(j); return 1; }
    if (!json_is_string(j)) return 0;
    const char *t = json_string_value(j), *slash = strchr(t, '/');
    char *end;
    if (!slash) {
        double p = strtod(t, &end);
        if (end == t || *end) return 0;
        *out = p;
        return isfinite(p);
    }
    size_t ln = (size_t)(slash - t), ld = strlen(slash + 1);
    size_t sn = ln > 0 && (t[0] == '-' || t[0] == '+'), big = ln - sn > ld ? ln - sn : ld;
    size_t cut = big > 300 ? big - 300 : 0;
    if (ln == sn || ld == 0 || ld > 100000 || ln > 100000) return 0;
    for (size_t i = sn; i < ln; ++i) if (t[i] < '0' || t[i] > '9') return 0;
    for (size_t i = 0; i < ld; ++i) if (slash[1 + i] < '0' || slash[1 + i] > '9') return 0;
    char nb[400], db[400];
    size_t kn = ln - sn > cut ? ln - sn - cut : 0, kd = ld > cut ? ld - cut : 0;
    if (kd == 0) return 0;
    if (kn == 0) { *out = 0; return 1; }
    snprintf(nb, sizeof nb, "%.*s%.*s", (int)sn, t, (int)kn, t + sn);
    snprintf(db, sizeof db, "%.*s", (int)kd, slash + 1);
    double p = strtod(nb, NULL), q = strtod(db, NULL);
    if (q == 0) return 0;
    *out = p / q;
    return isfinite(*out);
}

static int corners_d(json_t *rect, double c[4][2], double *radius)
{
    json_t *cs = json_object_get(rect, "corners");
    if (!json_is_array(cs) || json_array_size(cs) != 4) return 0;
    for (size_t i = 0; i < 4; ++i) {
        json_t *pt = json_array_get(cs, i);
        if (!json_is_array(pt) || json_array_size(pt) != 2 || !rational_d(json_array_get(pt, 0), &c[i][0]) ||
            !rational_d(json_array_get(pt, 1), &c[i][1]))
            return 0;
    }
    return rational_d(json_object_get(rect, "radius"), radius);
}

/* the first object holding "geometry" (with "time" and "pair" beside it) */
static json_t *find_geometry(json_t *j)
{
    if (json_is_object(j)) {
        if (json_object_get(j, "geometry") && json_object_get(j, "time") && json_object_get(j, "pair")) return j;
        const char *k;
        json_t *v;
        json_object_foreach(j, k, v) {
            json_t *r = find_geometry(v);
            if (r) return r;
        }
    } else if (json_is_array(j)) {
        for (size_t i = 0; i < json_array_size(j); ++i) {
            json_t *r = find_geometry(json_array_get(j, i));
            if (r) return r;
        }
    }
    return NULL;
}

int cli_read_certificate(const char *file, dragon_cert_t *c, int *uturn)
{
    json_error_t e;
    json_t *root = json_load_file(file, 0, &e);
    if (!root) {
        fprintf(stderr, "%s:%d:%d: error: %s\n", file, e.line, e.column, e.text);
        return 2;
    }
    memset(c, 0, sizeof *c);
    json_t *w = find_geometry(json_object_get(root, "witness"));
    int ok = w != NULL;
    const char *id = json_string_value(json_object_get(root, "id")), *vd = json_string_value(json_object_get(root, "verdict"));
    snprintf(c->id, sizeof c->id, "%s", id ? id : "?");
    snprintf(c->verdict, sizeof c->verdict, "%s", vd ? vd : "?");
    if (ok) {
        json_t *g = json_object_get(w, "geometry"), *pr = json_object_get(w, "pair");
        const char *kind = json_string_value(json_object_get(g, "kind"));
        snprintf(c->kind, sizeof c->kind, "%s", kind ? kind : "");
        ok = rational_d(json_object_get(w, "time"), &c->t) && json_is_array(pr) && json_array_size(pr) == 2 &&
             corners_d(json_object_get(g, "A"), c->A, &c->ra) && corners_d(json_object_get(g, "B"), c->B, &c->rb);
        if (ok) {
            c->k = (int)json_integer_value(json_array_get(pr, 0));
            c->m = (int)json_integer_value(json_array_get(pr, 1));
        }
        if (ok && !strcmp(c->kind, "interior_point")) {
            json_t *pt = json_object_get(g, "point");
            ok = json_is_array(pt) && rational_d(json_array_get(pt, 0), &c->px) && rational_d(json_array_get(pt, 1), &c->py);
        } else if (ok && !strcmp(c->kind, "separating_line")) {
            json_t *l = json_object_get(g, "line");
            ok = rational_d(json_object_get(l, "a"), &c->la) && rational_d(json_object_get(l, "b"), &c->lb) &&
                 rational_d(json_object_get(l, "c"), &c->lc);
        } else ok = 0;
    }
    /* a U-turn witness: no spiral troupe behind it */
    json_t *wt = json_object_get(root, "witness");
    *uturn = wt && json_is_string(json_object_get(wt, "path")) && !strcmp(json_string_value(json_object_get(wt, "path")), "uturn");
    json_decref(root);
    return ok ? 0 : 1;
}

static int draw_certificate(opts *o, const char *file, const pic *p)
{
    dragon_cert_t c;
    int uturn = 0, r = cli_read_certificate(file, &c, &uturn);
    if (r == 2) return 2;
    if (r) {
        fprintf(stderr, "dragon draw: error: %s: no geometry witness (rectangles with an interior point or a separating\n"
                        "line at one instant); certificates of collision_at and first_collision claims have one\n", file);
        return 2;
    }
    dragon_status s = dragon_draw_certificate(p->out, &c, uturn ? NULL : &o->model, p->format);
    if (s != DRAGON_OK) return draw_failed(o, p->out, s, c.t);
    fprintf(p->to_stream ? stderr : stdout, "wrote %s (%s %s at t = %.13g s, benches %d and %d)\n", p->out, c.id, c.kind, c.t,
            c.k, c.m);
    return 0;
}

int dragon_cli_draw(int argc, char **argv)
{
    opts o = {"draw", dragon_model_default(), 0, 0};
    if (cli_wants_help(argc, argv)) {
        printf("usage: dragon draw --time T -o FILE [--path spiral|uturn] [--zoom X Y W] [--no-inset]\n"
               "                   [--size W H] [model options]\n"
               "       dragon draw --certificate CERT.json -o FILE [model options]\n"
               "The troupe at time T: the path, every bench as its true rectangle with its handles,\n"
               "the head in orange, the 4.5 m circle, axes in metres, a scale bar and a caption.\n"
               "Overlapping benches are filled red, with an inset zoomed on the first contact.\n"
               "--zoom X Y W frames the square of side W metres centred at (X, Y).\n"
               "--certificate: the witness a certificate file of dragon-verify proves (the two\n"
               "rectangles, the interior point or separating line, the radii) at its instant.\n%s%s",
               PIC_HELP, CLI_MODEL_HELP);
        return 0;
    }
    if (cli_prescan_case(&o, argc, argv)) return 2;
    pic p = {0, 4.5, 2, NULL, DRAGON_FORMAT_AUTO, 0};
    dragon_draw_opts_t d = dragon_draw_opts_default();
    double t = NAN;
    const char *cert = NULL;
    for (int i = 1; i < argc; ++i) {
        int rc;
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (cli_pic_option(&o, &p, argc, argv, &i, &rc)) { if (rc) return rc; continue; }
        if (!strcmp(a, "--time")) { if (cli_parse_double(&o, a, v, &t)) return 2; ++i; }
        else if (!strcmp(a, "--certificate")) {
            if (!v) return cli_bad_input(&o, "--certificate needs a file%s%s", "", "");
            cert = v;
            ++i;
        }
        else if (!strcmp(a, "--no-inset")) d.inset = 0;
        else if (!strcmp(a, "--zoom")) {
            if (cli_parse_double(&o, a, v, &d.zx) || cli_parse_double(&o, a, i + 2 < argc ? argv[i + 2] : NULL, &d.zy) ||
                cli_parse_double(&o, a, i + 3 < argc ? argv[i + 3] : NULL, &d.zw))
                return 2;
            if (!(d.zw > 0 && d.zw <= 1e4)) return cli_bad_input(&o, "--zoom: W must be > 0 and <= 10000 m%s%s", "", "");
            d.zoom = 1;
            i += 3;
        } else if (!strcmp(a, "--size")) {
            if (cli_parse_int(&o, a, v, 100, 8000, &d.width) ||
                cli_parse_int(&o, a, i + 2 < argc ? argv[i + 2] : NULL, 100, 8000, &d.height))
                return 2;
            i += 2;
        } else return cli_bad_input(&o, "unknown option '%s'%s", a, "");
    }
    if (isnan(t) && !cert) return cli_bad_input(&o, "--time T (or --certificate FILE) is required%s%s", "", "");
    dragon_uturn_t u;
    if (cli_pic_finish(&o, &p, &u, PICTURES, DRAGON_FORMAT_PNG)) return 2;
    if (cert) return draw_certificate(&o, cert, &p);
    if (p.uturn) d.circle = p.radius;
    d.format = p.format;
    int ncol = 0;
    dragon_status s = dragon_draw_state(p.out, &o.model, p.uturn ? &u : NULL, t, &d, &ncol);
    if (s != DRAGON_OK) return draw_failed(&o, p.out, s, t);
    fprintf(p.to_stream ? stderr : stdout, "wrote %s (t = %g s, %d overlapping pair(s))\n", p.out, t, ncol);
    return 0;
}

int dragon_cli_plot(int argc, char **argv)
{
    opts o = {"plot", dragon_model_default(), 0, 0};
    if (argc < 2 || cli_wants_help(argc, argv)) {
        printf("usage: dragon plot margin [--from T0] [--to T1] [--samples N] [--x time|radius] -o FILE [model options]\n"
               "       dragon plot speed --time T [--path spiral|uturn] -o FILE [model options]\n"
               "       dragon plot speed --peak [--from T0] [--to T1] [--samples N] -o FILE (the U-turn)\n"
               "margin: the smallest bench-to-bench margin on the spiral in against time (default\n"
               "0..420 s) or against the head's radius, with the first collision bracket marked.\n"
               "speed: every handle's speed along the chain at T, or (--peak) the largest speed\n"
               "ratio v_k / v_0 against time on the U-turn (default -100..100 s).\n%s%s",
               PIC_HELP, CLI_MODEL_HELP);
        return argc < 2 ? 2 : 0;
    }
    const char *what = argv[1];
    int margin = !strcmp(what, "margin"), speed = !strcmp(what, "speed");
    if (!margin && !speed) return cli_bad_input(&o, "plot: unknown figure '%s' (margin or speed)%s", what, "");
    argc -= 1;
    argv += 1;
    if (cli_prescan_case(&o, argc, argv)) return 2;
    pic p = {0, 4.5, 2, NULL, DRAGON_FORMAT_AUTO, 0};
    double from = NAN, to = NAN, t = NAN;
    int n = 0, peak = 0, by_radius = 0;
    for (int i = 1; i < argc; ++i) {
        int rc;
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (cli_pic_option(&o, &p, argc, argv, &i, &rc)) { if (rc) return rc; continue; }
        if (!strcmp(a, "--from")) { if (cli_parse_double(&o, a, v, &from)) return 2; ++i; }
        else if (!strcmp(a, "--to")) { if (cli_parse_double(&o, a, v, &to)) return 2; ++i; }
        else if (!strcmp(a, "--time")) { if (cli_parse_double(&o, a, v, &t)) return 2; ++i; }
        else if (!strcmp(a, "--samples")) { if (cli_parse_int(&o, a, v, 2, 200000, &n)) return 2; ++i; }
        else if (!strcmp(a, "--peak")) peak = 1;
        else if (!strcmp(a, "--x")) {
            if (!v || (strcmp(v, "time") && strcmp(v, "radius"))) return cli_bad_input(&o, "--x must be time or radius%s%s", "", "");
            by_radius = !strcmp(v, "radius");
            ++i;
        } else return cli_bad_input(&o, "unknown option '%s'%s", a, "");
    }
    const dragon_path_t *own = o.model.path;  /* the path of --case: --peak and margin run on it */
    if (peak && !own) p.uturn = 1;
    dragon_uturn_t u;
    if (cli_pic_finish(&o, &p, &u, PICTURES, DRAGON_FORMAT_PNG)) return 2;
    if (speed && !peak && isnan(t)) return cli_bad_input(&o, "plot speed needs --time T (or --peak)%s%s", "", "");
    if (margin && p.uturn) return cli_bad_input(&o, "plot margin is for the spiral in (--path spiral)%s%s", "", "");
    dragon_state_t *st = dragon_state_alloc(o.model.benches);
    if (!st) return cli_failed(&o, "allocation", DRAGON_E_NOMEM);
    double *xs = NULL, *ys = NULL, marks[2];
    int nm = 0, np = 0, rc = 0;
    char title[256];
    dragon_plot_t pl;
    memset(&pl, 0, sizeof pl);
    if (speed && !peak) {
        np = st->n_handles;
        xs = malloc(sizeof(double) * (size_t)np);
        ys = malloc(sizeof(double) * (size_t)np);
        dragon_status s = p.uturn ? dragon_uturn_state_at_time(&o.model, &u, t, st) : dragon_state_at_time(&o.model, t, st);
        if (s != DRAGON_OK) { rc = draw_failed(&o, p.out, s, t); goto out; }
        for (int k = 0; k < np; ++k) { xs[k] = k; ys[k] = st->speed[k]; }
        if (own)
            snprintf(title, sizeof title, "speed of every handle at t = %g s (the path of the case, head %g m/s)", t, o.model.head_speed);
        else
            snprintf(title, sizeof title, "speed of every handle at t = %g s (%s, pitch %g m, head %g m/s)", t,
                     p.uturn ? "U-turn" : "spiral in", o.model.pitch, o.model.head_speed);
        pl.xlabel = "handle (0 = head)";
        pl.ylabel = "speed (m/s)";
        pl.points = 1;
    } else {
        if (isnan(from)) from = peak && !own ? -100 : 0;
        if (isnan(to)) {
            to = peak ? 100 : 420;
            if (own) dragon_model_time_range(&o.model, NULL, &to);
        }
        dragon_path_t up;
        if (p.uturn) up = dragon_uturn_path(&u);
        const dragon_path_t *pth = own ? own : p.uturn ? &up : NULL;
        const double s_at_0 = own ? o.model.path_head : 0;
        if (!(to > from)) { rc = cli_bad_input(&o, "--to must be above --from%s%s", "", ""); goto out; }
        np = n ? n : (peak ? 4001 : 2101);
        xs = malloc(sizeof(double) * (size_t)np);
        ys = malloc(sizeof(double) * (size_t)np);
        if (!xs || !ys) { rc = cli_failed(&o, "allocation", DRAGON_E_NOMEM); goto out; }
        for (int i = 0; i < np; ++i) {
            double ti = from + (to - from) * i / (np - 1);
            xs[i] = ti;
            ys[i] = NAN;
            if (peak) {
                double r;
                if (dragon_path_ratio_at(&o.model, pth, s_at_0 + o.model.head_speed * ti, st, &r, NULL) == DRAGON_OK) ys[i] = r;
            } else {
                dragon_pair_margin_t pm;
                if (dragon_state_at_time(&o.model, ti, st) == DRAGON_OK &&
                    dragon_state_min_margin(&o.model, st, 0.5, &pm) == DRAGON_OK) {
                    ys[i] = isfinite(pm.margin) ? pm.margin : 0.5;
                    if (by_radius) xs[i] = own ? st->theta[0] : hypot(st->x[0], st->y[0]);
                }
            }
        }
        if (peak) {
            dragon_maxspeed_t ms;
            if (dragon_path_max_ratio(&o.model, pth, s_at_0, from, to, 0.1, 2, &ms) == DRAGON_OK) marks[nm++] = 0.5 * (ms.t_lo + ms.t_hi);
            if (own)
                snprintf(title, sizeof title, "largest speed ratio v_k / v_0 on the path of the case; red: the peak");
            else
                snprintf(title, sizeof title, "largest speed ratio v_k / v_0 on the U-turn (pitch %g m, ratio %g); red: the peak",
                         o.model.pitch, p.ratio);
            pl.xlabel = "t (s) at head speed 1 m/s";
            pl.ylabel = "max_k v_k / v_0";
        } else {
            dragon_collision_t c;
            if (dragon_collide_first(&o.model, from, to, 1e-9, &c) == DRAGON_OK) {
                if (by_radius) {
                    if (dragon_state_at_time(&o.model, c.t_lo, st) == DRAGON_OK) marks[nm++] = own ? st->theta[0] : hypot(st->x[0], st->y[0]);
                } else {
                    marks[nm++] = c.t_lo;
                    marks[nm++] = c.t_hi;
                }
            }
            if (own)
                snprintf(title, sizeof title, "smallest margin between non-adjacent benches (the path of the case)%s",
                         nm ? "; red: first collision" : "");
            else
                snprintf(title, sizeof title, "smallest margin between non-adjacent benches (pitch %g m)%s", o.model.pitch,
                         nm ? "; red: first collision" : "");
            pl.xlabel = by_radius ? (own ? "head arc length (m)" : "head radius (m)") : "t (s)";
            pl.ylabel = "margin (m), capped at 0.5";
            pl.zero_line = 1;
        }
    }
    pl.title = title;
    pl.x = xs;
    pl.y = ys;
    pl.n = np;
    pl.mark = marks;
    pl.n_mark = nm;
    pl.format = p.format;
    {
        dragon_status s = dragon_draw_plot(p.out, &pl);
        if (s != DRAGON_OK) { rc = draw_failed(&o, p.out, s, 0); goto out; }
    }
    fprintf(p.to_stream ? stderr : stdout, "wrote %s (%d points)\n", p.out, np);
out:
    free(xs);
    free(ys);
    dragon_state_free(st);
    return rc;
}

int dragon_cli_animate(int argc, char **argv)
{
    opts o = {"animate", dragon_model_default(), 0, 0};
    if (cli_wants_help(argc, argv)) {
        printf("usage: dragon animate --from T0 --to T1 [--fps N] [--speedup S] -o DIR [--path spiral|uturn]\n"
               "                      [model options]\n"
               "Writes a folder: the frames of the troupe from T0 to T1 as DIR/frame_00000.png ...,\n"
               "N frames per second of film (default 10) showing S seconds of motion per second\n"
               "(default 10); DIR/index.html, which plays them in any browser; and, when ffmpeg is\n"
               "installed, DIR/dragon.mp4. DIR is created (as mkdir -p) when missing.\n"
               "  --path spiral|uturn  the spiral in (default) or the U-turn path (pitch 1.7 unless given)\n"
               "  --radius R, --ratio K  the U-turn's circle and arc ratio (4.5, 2)\n"
               "  -o DIR           the folder\n%s",
               CLI_MODEL_HELP);
        return 0;
    }
    if (cli_prescan_case(&o, argc, argv)) return 2;
    pic p = {0, 4.5, 2, NULL, DRAGON_FORMAT_AUTO, 0};
    double from = NAN, to = NAN, speedup = 10;
    int fps = 10;
    for (int i = 1; i < argc; ++i) {
        int rc;
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (cli_pic_option(&o, &p, argc, argv, &i, &rc)) { if (rc) return rc; continue; }
        if (!strcmp(a, "--from")) { if (cli_parse_double(&o, a, v, &from)) return 2; ++i; }
        else if (!strcmp(a, "--to")) { if (cli_parse_double(&o, a, v, &to)) return 2; ++i; }
        else if (!strcmp(a, "--fps")) { if (cli_parse_int(&o, a, v, 1, 120, &fps)) return 2; ++i; }
        else if (!strcmp(a, "--speedup")) { if (cli_parse_double(&o, a, v, &speedup)) return 2; ++i; }
        else return cli_bad_input(&o, "unknown option '%s'%s", a, "");
    }
    dragon_uturn_t u;
    if (cli_pic_finish(&o, &p, &u, 0, DRAGON_FORMAT_AUTO)) return 2;
    if (isnan(from) || isnan(to) || !(to > from)) return cli_bad_input(&o, "--from T0 --to T1 with T1 > T0 are required%s%s", "", "");
    if (!(speedup > 0 && speedup <= 1e4)) return cli_bad_input(&o, "--speedup must be > 0 and <= 10000%s%s", "", "");
    int nf = (int)ceil((to - from) / speedup * fps) + 1;
    if (nf > 20000) return cli_bad_input(&o, "more than 20000 frames: raise --speedup or lower --fps%s%s", "", "");
    if (cli_out_dir(&o, p.out)) return 2;
    size_t L = strlen(p.out) + 64;
    char *name = malloc(L);
    if (!name) return cli_failed(&o, "allocation", DRAGON_E_NOMEM);
    dragon_draw_opts_t d = dragon_draw_opts_default();
    d.width = d.height = 700;
    if (p.uturn) d.circle = p.radius;
    for (int f = 0; f < nf; ++f) {
        double t = f + 1 == nf ? to : from + f * speedup / fps;
        snprintf(name, L, "%s/frame_%05d.png", p.out, f);
        dragon_status s = dragon_draw_state(name, &o.model, p.uturn ? &u : NULL, t, &d, NULL);
        if (s != DRAGON_OK) { int rc = draw_failed(&o, name, s, t); free(name); return rc; }
    }
    snprintf(name, L, "%s/index.html", p.out);
    outfile of;
    int rc = cli_out_open(&o, &of, name);
    if (rc) { free(name); return rc; }
    fprintf(of.f,
            "<!doctype html><meta charset=\"utf-8\"><title>dragon %g..%g s</title>\n"
            "<body style=\"font-family:sans-serif\"><p>dragon: t = %g .. %g s, %d frames at %d fps "
            "(<span id=\"n\"></span>)</p><img id=\"f\" src=\"frame_00000.png\" width=\"700\">\n"
            "<script>var n=%d,i=0;setInterval(function(){i=(i+1)%%n;var s=('0000'+i).slice(-5);"
            "document.getElementById('f').src='frame_'+s+'.png';document.getElementById('n').textContent='frame '+i;},%d);"
            "</script>\n",
            from, to, from, to, nf, fps, nf, 1000 / fps);
    rc = cli_out_close(&o, &of, 1);
    printf("wrote %d frames and %s\n", nf, name);
    /* a video, only if ffmpeg is installed (no shell: the folder name is passed as is) */
    if (!rc && system("command -v ffmpeg >/dev/null 2>&1") == 0) {
        char rate[16], in[4096], mp4[4096];
        snprintf(rate, sizeof rate, "%d", fps);
        snprintf(in, sizeof in, "%s/frame_%%05d.png", p.out);
        snprintf(mp4, sizeof mp4, "%s/dragon.mp4", p.out);
        char *args[] = {"ffmpeg", "-loglevel", "error", "-y", "-framerate", rate, "-i", in, "-pix_fmt", "yuv420p",
                        "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", mp4, NULL};
        pid_t pid;
        int st = -1;
        if (posix_spawnp(&pid, "ffmpeg", NULL, NULL, args, NULL) == 0 && waitpid(pid, &st, 0) == pid &&
            WIFEXITED(st) && WEXITSTATUS(st) == 0)
            printf("wrote %s (ffmpeg)\n", mp4);
        else
            fprintf(stderr, "dragon animate: warning: ffmpeg did not make %s; the frames and the HTML player are complete\n", mp4);
    }
    free(name);
    return rc;
}
