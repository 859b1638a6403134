/* cli_view.c - `dragon view`: the self-contained browser page (dragon/view.h). */
#define _XOPEN_SOURCE 700
#include "cli.h"
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char VIEW_HELP[] =
    "usage: dragon view -o FILE.html|- [--path spiral|uturn] [--from T0] [--to T1] [--fps F]\n"
    "                   [--certificates DIR] [--radius R] [--ratio K] [model options]\n"
    "One self-contained HTML page (no network, no external files) to explore the motion:\n"
    "a time slider, play/pause and speed, frame steps (arrow keys), pan (drag) and zoom\n"
    "(wheel, +/-), every bench hoverable (handles, speeds, smallest margin, nearest bench),\n"
    "overlapping pairs in red, the solver's first collision and the pitch question's event\n"
    "on the timeline, and with --certificates the certified instants of dragon-verify\n"
    "--certificates DIR (select one to jump there and see its witness). Frames every 1/F s\n"
    "(default 10 per second) from T0 to T1 (defaults 0..420 s on the spiral, -100..100 s\n"
    "on the U-turn). A view can be linked: FILE.html#t=412.5&x=1.6&y=2&w=3 (time, centre\n"
    "and width of the view in m) or #cert=ID.\n";

int dragon_cli_view(int argc, char **argv)
{
    opts o = {"view", dragon_model_default(), 0, 0};
    if (cli_wants_help(argc, argv)) {
        printf("%s%s", VIEW_HELP, CLI_MODEL_HELP);
        return 0;
    }
    if (cli_prescan_case(&o, argc, argv)) return 2;
    pic p = {0, 4.5, 2, NULL, DRAGON_FORMAT_AUTO, 0};
    double from = NAN, to = NAN, fps = 10;
    const char *certdir = NULL;
    for (int i = 1; i < argc; ++i) {
        int rc;
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--from")) { if (cli_parse_double(&o, a, v, &from)) return 2; ++i; continue; }
        if (!strcmp(a, "--to")) { if (cli_parse_double(&o, a, v, &to)) return 2; ++i; continue; }
        if (!strcmp(a, "--fps")) { if (cli_parse_double(&o, a, v, &fps)) return 2; ++i; continue; }
        if (!strcmp(a, "--certificates")) {
            if (!v) return cli_bad_input(&o, "--certificates needs a folder%s%s", "", "");
            certdir = v;
            ++i;
            continue;
        }
        if (cli_pic_option(&o, &p, argc, argv, &i, &rc)) { if (rc) return rc; continue; }
        return cli_bad_input(&o, "unknown option '%s'%s", a, "");
    }
    dragon_uturn_t u;
    if (cli_pic_finish(&o, &p, &u, 1u << DRAGON_FORMAT_HTML, DRAGON_FORMAT_HTML)) return 2;
    if (isnan(from)) from = p.uturn ? -100 : 0;
    if (isnan(to)) {
        to = p.uturn ? 100 : 420;
        if (o.model.path) dragon_model_time_range(&o.model, NULL, &to);  /* to the path's end */
    }
    if (!(fps > 0 && fps <= 1000)) return cli_bad_input(&o, "--fps must be > 0 and <= 1000%s%s", "", "");
    if (!(to > from)) return cli_bad_input(&o, "--to must be above --from%s%s", "", "");
    /* certificates with a geometry witness (others are listed as skipped) */
    dragon_cert_t *certs = NULL;
    int nc = 0, skipped = 0;
    if (certdir) {
        DIR *d = opendir(certdir);
        if (!d) return cli_bad_input(&o, "--certificates: '%s' is not a folder%s", certdir, "");
        struct dirent *e;
        while ((e = readdir(d))) {
            size_t n = strlen(e->d_name);
            if (n < 6 || strcmp(e->d_name + n - 5, ".json")) continue;
            char file[4096];
            snprintf(file, sizeof file, "%s/%s", certdir, e->d_name);
            dragon_cert_t c;
            int uturn = 0, r = cli_read_certificate(file, &c, &uturn);
            if (r == 2) { closedir(d); free(certs); return 2; }
            if (r || uturn != p.uturn) { ++skipped; continue; }
            dragon_cert_t *nn = realloc(certs, sizeof *certs * (size_t)(nc + 1));
            if (!nn) { closedir(d); free(certs); return cli_failed(&o, "allocation", DRAGON_E_NOMEM); }
            certs = nn;
            certs[nc++] = c;
        }
        closedir(d);
    }
    dragon_view_opts_t vo = {from, to, fps, certs, nc, NULL};
    char why[512] = "";
    dragon_status s = dragon_view_write(p.out, &o.model, p.uturn ? &u : NULL, &vo, why, sizeof why);
    free(certs);
    if (s == DRAGON_E_INVAL) return cli_bad_input(&o, "%s%s", why, "");
    if (s != DRAGON_OK) {
        fprintf(stderr, "dragon view: error: %s\n", why[0] ? why : dragon_strerror(s));
        return 1;
    }
    if (!p.to_stream)
        fprintf(stderr, "wrote %s (%s, t = %g .. %g s at %g frames per second, %d certificate(s)%s)\n", p.out,
                p.uturn ? "the U-turn" : o.model.path ? "the path of the case" : "the spiral in", from, to, fps, nc, skipped ? ", others without a geometry witness skipped" : "");
    return 0;
}
