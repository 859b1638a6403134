/* cli_common.c - option parsing and atomic output shared by the `dragon` subcommands. */
#define _POSIX_C_SOURCE 200809L
#define _XOPEN_SOURCE 700
#include "cli.h"
#include <sys/stat.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- shared option handling --------------------------------------------------- */


int cli_bad_input(opts *o, const char *fmt, const char *a, const char *b)
{
    fprintf(stderr, "dragon %s: error: ", o->cmd);
    fprintf(stderr, fmt, a, b);
    fprintf(stderr, "\n");
    o->bad = 1;
    return 2;
}

int cli_parse_double(opts *o, const char *name, const char *s, double *out)
{
    if (!s) return cli_bad_input(o, "%s needs a value%s", name, "");
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end || errno == ERANGE || !isfinite(v))
        return cli_bad_input(o, "%s: '%s' is not a finite number", name, s);
    *out = v;
    return 0;
}

int cli_parse_int(opts *o, const char *name, const char *s, int lo, int hi, int *out)
{
    if (!s) return cli_bad_input(o, "%s needs a value%s", name, "");
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (end == s || *end || errno == ERANGE || v < lo || v > hi) {
        char rng[64];
        snprintf(rng, sizeof rng, "a whole number from %d to %d", lo, hi);
        fprintf(stderr, "dragon %s: error: %s: '%s' is not %s\n", o->cmd, name, s, rng);
        o->bad = 1;
        return 2;
    }
    *out = (int)v;
    return 0;
}

/* The case of --case stays loaded while the command runs: its model points at its
   path and per-bench lists. Freed at exit. */
static dragon_case_t g_case;
static void free_case(void) { dragon_case_free(&g_case); }

/* --case FILE: read the model of a claim file (same loader as dragon-verify). */
int cli_load_case_model(opts *o, const char *path)
{
    if (!path) return cli_bad_input(o, "--case needs a file%s", "", "");
    dragon_error_t e;
    dragon_case_free(&g_case);
    if (dragon_case_load_file(path, &g_case, &e) != DRAGON_OK) {
        char buf[1024];
        fprintf(stderr, "%s\n", dragon_error_format(&e, buf, sizeof buf));
        o->bad = 1;
        return 2;
    }
    static int registered;
    if (!registered) { atexit(free_case); registered = 1; }
    o->model = g_case.model;
    o->pitch_set = 1;
    return 0;
}

/* Model options shared by every subcommand; returns 1 if argv[*i] was one. */
int cli_model_option(opts *o, int argc, char **argv, int *i, int *rc)
{
    const char *a = argv[*i];
    const char *v = *i + 1 < argc ? argv[*i + 1] : NULL;
    *rc = 0;
    if ((!strcmp(a, "--pitch") || !strcmp(a, "--start-turn")) && o->model.path) {
        *rc = cli_bad_input(o, "%s does not apply: the model of --case has its own path%s", a, "");
        ++*i;
        return 1;
    }
    if (!strcmp(a, "--benches") && (o->model.lengths || o->model.widths)) {
        *rc = cli_bad_input(o, "--benches does not apply: the model of --case lists every bench%s%s", "", "");
        ++*i;
        return 1;
    }
    if (!strcmp(a, "--pitch")) { *rc = cli_parse_double(o, a, v, &o->model.pitch); o->pitch_set = 1; ++*i; return 1; }
    if (!strcmp(a, "--speed")) { *rc = cli_parse_double(o, a, v, &o->model.head_speed); ++*i; return 1; }
    if (!strcmp(a, "--benches")) { *rc = cli_parse_int(o, a, v, 1, 100000, &o->model.benches); ++*i; return 1; }
    if (!strcmp(a, "--start-turn")) { *rc = cli_parse_int(o, a, v, 1, 10000, &o->model.start_turn); ++*i; return 1; }
    if (!strcmp(a, "--case")) { ++*i; return 1; } /* handled first, in prescan */
    return 0;
}

int cli_prescan_case(opts *o, int argc, char **argv)
{
    o->model = dragon_model_default();
    for (int i = 1; i < argc; ++i)
        if (!strcmp(argv[i], "--case")) return cli_load_case_model(o, i + 1 < argc ? argv[i + 1] : NULL);
    return 0;
}

int cli_check_model(opts *o)
{
    char field[64], why[256];
    if (dragon_model_check(&o->model, field, sizeof field, why, sizeof why) != DRAGON_OK) {
        fprintf(stderr, "dragon %s: error: %s: %s\n", o->cmd, field, why);
        o->bad = 1;
        return 2;
    }
    return 0;
}

int cli_no_path(opts *o, const char *what)
{
    if (!o->model.path) return 0;
    fprintf(stderr, "dragon %s: error: %s is a question about the spiral (and its U-turn): the model of --case has a "
                    "path of its own\n", o->cmd, what);
    o->bad = 1;
    return 2;
}

int cli_wants_help(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) return 1;
    return 0;
}

const char CLI_MODEL_HELP[] =
    "  --pitch P        spiral pitch in m (default 0.55)\n"
    "  --speed V        head speed in m/s (default 1)\n"
    "  --benches N      number of benches (default 223)\n"
    "  --start-turn K   the head starts on turn K, theta = 2 pi K (default 16)\n"
    "  --case FILE      read the model from a claim file (options after it override):\n"
    "                   its per-bench lengths and widths, and its path if it has one\n";

int cli_failed(opts *o, const char *what, dragon_status s)
{
    fprintf(stderr, "dragon %s: error: %s: %s\n", o->cmd, what, dragon_strerror(s));
    return 1;
}


int cli_out_open(opts *o, outfile *of, const char *path)
{
    memset(of, 0, sizeof *of);
    if (!path || !strcmp(path, "-")) { of->f = stdout; return 0; }
    char why[512];
    if (dragon_output_open(&of->out, path, why, sizeof why) != DRAGON_OK || !(of->f = dragon_output_stream(&of->out))) {
        dragon_output_abort(&of->out);
        fprintf(stderr, "dragon %s: error: %s\n", o->cmd, why[0] ? why : "cannot write");
        o->bad = 1;
        of->f = NULL;
        return 2;
    }
    return 0;
}

int cli_out_close(opts *o, outfile *of, int ok)
{
    if (of->f == stdout) { return fflush(stdout) != 0; }
    if (!ok) { dragon_output_abort(&of->out); return 0; }
    char why[512];
    if (dragon_output_commit(&of->out, why, sizeof why) != DRAGON_OK) {
        fprintf(stderr, "dragon %s: error: %s\n", o->cmd, why);
        return 1;
    }
    return 0;
}

int cli_out_check(opts *o, const char *path)
{
    dragon_output_t t;
    char why[512];
    if (dragon_output_open(&t, path, why, sizeof why) != DRAGON_OK) {
        fprintf(stderr, "dragon %s: error: %s\n", o->cmd, why);
        o->bad = 1;
        return 2;
    }
    dragon_output_abort(&t);
    return 0;
}

int cli_out_dir(opts *o, const char *dir)
{
    char why[600];
    int created = 0;
    if (dragon_output_mkdirs(dir, &created, why, sizeof why) != DRAGON_OK) {
        fprintf(stderr, "dragon %s: error: %s\n", o->cmd, why);
        o->bad = 1;
        return 2;
    }
    if (created) fprintf(stderr, "dragon %s: created the folder %s\n", o->cmd, dir);
    return 0;
}

const char *cli_fixed(double v, int decimals)
{
    static char ring[16][64];
    static int next;
    char *b = ring[next++ & 15];
    snprintf(b, 64, "%.*f", decimals, v);
    if (b[0] == '-' && strspn(b + 1, "0.") == strlen(b + 1)) memmove(b, b + 1, strlen(b)); /* -0.000 -> 0.000 */
    return b;
}

const char *cli_instant(double t)
{
    static char ring[4][40];
    static int next;
    char *b = ring[next++ & 3];
    for (int p = 1; p <= 17; ++p) {
        snprintf(b, 40, "%.*g", p, t);
        if (strtod(b, NULL) == t) break;
    }
    if (!strcmp(b, "-0")) strcpy(b, "0");
    return b;
}

/* a decimal text as m * 10^e; 0 if it is not one or does not fit */
static int dec_parse(const char *s, long long *m, int *e)
{
    int neg = 0, digits = 0, frac = 0, dot = 0;
    long long v = 0;
    if (*s == '-' || *s == '+') neg = *s++ == '-';
    for (; *s && *s != 'e' && *s != 'E'; ++s) {
        if (*s == '.') { if (dot++) return 0; continue; }
        if (*s < '0' || *s > '9') return 0;
        if (v == 0 && *s == '0' && !dot) continue;
        if (++digits > 18) return 0;
        v = v * 10 + (*s - '0');
        if (dot) ++frac;
    }
    int ex = 0;
    if (*s) {
        char *end;
        long x = strtol(s + 1, &end, 10);
        if (*end || end == s + 1 || x > 18 || x < -18) return 0;
        ex = (int)x;
    }
    *m = neg ? -v : v;
    *e = ex - frac;
    return 1;
}

int cli_decimal_step(const char *from, const char *step, long j, char *out, size_t len)
{
    long long mf, ms;
    int ef, es;
    if (!from || !step || !dec_parse(from, &mf, &ef) || !dec_parse(step, &ms, &es)) return 0;
    int e = ef < es ? ef : es;
    if (e < -30) return 0;
    long long a = mf, b = ms, v;
    for (int i = e; i < ef; ++i)
        if (__builtin_mul_overflow(a, 10, &a)) return 0;
    for (int i = e; i < es; ++i)
        if (__builtin_mul_overflow(b, 10, &b)) return 0;
    if (__builtin_mul_overflow(b, (long long)j, &b) || __builtin_add_overflow(a, b, &v)) return 0;
    char d[64];
    int n = 0, neg = v < 0;
    unsigned long long u = neg ? 0ULL - (unsigned long long)v : (unsigned long long)v;
    do { d[n++] = (char)('0' + (int)(u % 10)); u /= 10; } while (u);
    while (e < 0 && n <= -e) d[n++] = '0';
    /* digits d[n-1] .. d[0]; a point before the last -e of them; trailing fraction zeros dropped */
    char t[80];
    int k = 0;
    if (neg) t[k++] = '-';
    for (int i = n - 1; i >= 0; --i) {
        if (e < 0 && i == -e - 1) t[k++] = '.';
        t[k++] = d[i];
    }
    for (int i = 0; i < e; ++i) t[k++] = '0';
    t[k] = 0;
    if (strchr(t, '.')) {
        while (t[k - 1] == '0') t[--k] = 0;
        if (t[k - 1] == '.') t[--k] = 0;
    }
    if (!strcmp(t, "-0")) strcpy(t, "0");
    if (strlen(t) + 1 > len) return 0;
    strcpy(out, t);
    return 1;
}
