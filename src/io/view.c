/* view.c - the browser viewer (dragon/view.h): frames computed here, the page
 * itself is src/view.html, embedded at build time (view_html.c). */
#include "dragon/view.h"
#include "why.h"
#include "dragon/chain.h"
#include "dragon/collide.h"
#include "dragon/geom.h"
#include "dragon/output.h"
#include "dragon/pitch.h"
#include "dragon/spiral.h"
#include "dragon/path.h"
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

extern const char dragon_view_html[];  /* view_html.c, generated from src/view.html */

static void put_base64(FILE *f, const unsigned char *p, size_t n)
{
    static const char A[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    char out[4];
    for (size_t i = 0; i < n; i += 3) {
        unsigned v = (unsigned)p[i] << 16 | (i + 1 < n ? (unsigned)p[i + 1] << 8 : 0) | (i + 2 < n ? p[i + 2] : 0);
        out[0] = A[v >> 18 & 63];
        out[1] = A[v >> 12 & 63];
        out[2] = i + 1 < n ? A[v >> 6 & 63] : '=';
        out[3] = i + 2 < n ? A[v & 63] : '=';
        fwrite(out, 1, 4, f);
    }
}

/* little-endian bytes of v (the page reads typed arrays in the machine's order: x86 and ARM are little-endian) */
static void put_le(unsigned char *dst, uint32_t v, int bytes)
{
    for (int i = 0; i < bytes; ++i) dst[i] = (unsigned char)(v >> (8 * i));
}

static void json_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; ++s) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') fprintf(f, "\\%c", c);
        else if (c < 0x20) fprintf(f, "\\u%04x", c);
        else if (c == '<') fputs("\\u003c", f); /* never "</script>" inside the page */
        else fputc(c, f);
    }
    fputc('"', f);
}

static void put_rect(FILE *f, const double c[4][2])
{
    fprintf(f, "[[%.9g,%.9g],[%.9g,%.9g],[%.9g,%.9g],[%.9g,%.9g]]", c[0][0], c[0][1], c[1][0], c[1][1], c[2][0], c[2][1],
            c[3][0], c[3][1]);
}

dragon_status dragon_view_write(const char *path, const dragon_model_t *m, const dragon_uturn_t *u,
                                const dragon_view_opts_t *o, char *why, size_t len)
{
    if (!path || !m || !o) return DRAGON_E_INVAL;
    if (!(isfinite(o->t0) && isfinite(o->t1) && o->t1 > o->t0) || !(o->fps > 0 && o->fps <= 1000)) {
        dragon_why(why, len, "--from/--to must be finite with --to above --from, and --fps in (0, 1000]");
        return DRAGON_E_INVAL;
    }
    double nfd = floor((o->t1 - o->t0) * o->fps + 1e-9) + 1;
    if (nfd > 20000) {
        dragon_why(why, len, "%.0f frames: at most 20000 (lower --fps or shorten --from/--to)", nfd);
        return DRAGON_E_INVAL;
    }
    int nf = (int)nfd, N = m->benches, H = N + 1;
    double *X = malloc(sizeof(double) * (size_t)nf * H), *Y = malloc(sizeof(double) * (size_t)nf * H);
    double *V = malloc(sizeof(double) * (size_t)nf * H), *mar = malloc(sizeof(double) * (size_t)nf);
    int **ov = calloc((size_t)nf, sizeof *ov), *nov = calloc((size_t)nf, sizeof *nov);
    dragon_state_t *st = dragon_state_alloc(N);
    int *order = malloc(sizeof(int) * (size_t)N);  /* benches by centre x, kept from frame to frame */
    dragon_status s = DRAGON_OK;
    if (!X || !Y || !V || !mar || !ov || !nov || !st || !order) { s = DRAGON_E_NOMEM; goto out; }
    for (int k = 0; k < N; ++k) order[k] = k;
    const double cutoff = 1.0;
    int made = 0;
    for (int f = 0; f < nf; ++f) {
        double t = o->t0 + f / o->fps;
        dragon_status e = u ? dragon_uturn_state_at_time(m, u, t, st) : dragon_state_at_time(m, t, st);
        if (e != DRAGON_OK) break; /* the troupe left the model: stop here */
        for (int k = 0; k < H; ++k) {
            X[(size_t)f * H + k] = st->x[k];
            Y[(size_t)f * H + k] = st->y[k];
            V[(size_t)f * H + k] = st->speed[k];
        }
        /* the overlapping pairs and the smallest margin, by sort and sweep (collide.h) */
        double best;
        int np = 0;
        if (dragon_state_contacts(m, st, cutoff, &best, NULL, 0, &np, order) != DRAGON_OK) { s = DRAGON_E_NOMEM; goto out; }
        if (np > 0) {
            ov[f] = malloc(sizeof(int) * 2 * (size_t)np);
            if (!ov[f] || dragon_state_contacts(m, st, cutoff, &best, (int (*)[2])ov[f], np, &np, order) != DRAGON_OK) {
                s = DRAGON_E_NOMEM;
                goto out;
            }
            nov[f] = 2 * np;
        }
        mar[f] = best;
        made = f + 1;
    }
    if (made < 1) {
        dragon_why(why, len, m->path && !u ? "no troupe at t = %g s (it is not on the path then)"
                                          : "no troupe at t = %g s (the head is past the centre)", o->t0);
        s = DRAGON_E_INVAL;
        goto out;
    }
    nf = made;
    /* quantum: 1e-4 m unless a handle moves more than int16 differences can hold */
    double q = 1e-4, vmax = 0;
    for (int f = 1; f < nf; ++f)
        for (int k = 0; k < H; ++k) {
            size_t i = (size_t)f * H + k;
            double d = fmax(fabs(X[i] - X[i - H]), fabs(Y[i] - Y[i - H]));
            if (d / q > 30000) q = d / 30000;
        }
    for (size_t i = 0; i < (size_t)nf * H; ++i) vmax = fmax(vmax, V[i]);
    double sq = vmax > 0 ? vmax / 65000 : 1;
    size_t npos = (size_t)nf * H * 2;
    unsigned char *pos = malloc(4 * (size_t)H * 2 + 2 * (npos - (size_t)H * 2)), *spd = malloc(2 * (size_t)nf * H);
    if (!pos || !spd) { free(pos); free(spd); s = DRAGON_E_NOMEM; goto out; }
    /* first frame int32 absolute, then int16 differences of the rounded values (exact reconstruction) */
    size_t b = 0;
    for (size_t i = 0; i < (size_t)nf * H; ++i) {
        for (int c = 0; c < 2; ++c) {
            const double *A = c ? Y : X;
            long cur = lround(A[i] / q), prev = i >= (size_t)H ? lround(A[i - H] / q) : 0;
            if (i < (size_t)H) { put_le(pos + b, (uint32_t)(int32_t)cur, 4); b += 4; }
            else { put_le(pos + b, (uint32_t)(uint16_t)(int16_t)(cur - prev), 2); b += 2; }
        }
        put_le(spd + 2 * i, (uint32_t)(uint16_t)lround(V[i] / sq), 2);
    }
    dragon_output_t page;
    if (dragon_output_open(&page, path, why, len) != DRAGON_OK) { free(pos); free(spd); s = DRAGON_E_IO; goto out; }
    FILE *f = dragon_output_stream(&page);
    if (!f) { dragon_output_abort(&page); free(pos); free(spd); s = DRAGON_E_IO; goto out; }
    const char *tpl = dragon_view_html, *mark = strstr(tpl, "/*DRAGON_DATA*/");
    if (!mark) { dragon_output_abort(&page); free(pos); free(spd); s = DRAGON_E_INVAL; goto out; }
    fwrite(tpl, 1, (size_t)(mark - tpl), f);
    double ext = 0;
    for (int k = 0; k < H; ++k) ext = fmax(ext, fmax(fabs(X[k]), fabs(Y[k])));
    fputs("const DRAGON = {\"title\":", f);
    json_str(f, o->title ? o->title : (u ? "the U-turn" : m->path ? "the path of the case" : "the spiral in"));
    fprintf(f, ",\"model\":{\"benches\":%d,\"width\":%.17g,\"inset\":%.17g", N, m->width, m->handle_inset);
    if (m->widths) {
        fputs(",\"widths\":[", f);
        for (int k = 0; k < N; ++k) fprintf(f, k ? ",%.9g" : "%.9g", m->widths[k]);
        fputc(']', f);
    }
    fprintf(f, "},\"extent\":%.6g,", ext + 1);
    double b_sp = dragon_model_b(m);
    if (u) {
        double cr1 = (u->entry[0] - u->c1[0]) * u->tangent[1] - (u->entry[1] - u->c1[1]) * u->tangent[0];
        double sgn = cr1 > 0 ? 1 : -1;
        fprintf(f, "\"path\":{\"uturn\":true,\"b\":%.17g,\"theta_start\":%.17g,\"radius\":%.17g,\"theta_a\":%.17g,\"arcs\":["
                   "{\"cx\":%.17g,\"cy\":%.17g,\"r\":%.17g,\"phi\":%.17g,\"sweep\":%.17g},"
                   "{\"cx\":%.17g,\"cy\":%.17g,\"r\":%.17g,\"phi\":%.17g,\"sweep\":%.17g}]},",
                u->b, dragon_model_theta_start(m), u->radius, u->theta_a, u->c1[0], u->c1[1], u->r1, u->phi1, sgn * u->alpha,
                u->c2[0], u->c2[1], u->r2, u->phi2, -sgn * u->alpha);
    } else if (m->path) {
        /* a path of a case: a polyline sampled by its turning, and its joints (point, tangent) */
        const dragon_path_t *pp = m->path;
        int max = 8000 + 4 * pp->n;
        double *xy = malloc(sizeof *xy * 2 * (size_t)max);
        int np = xy ? dragon_path_sample(pp, xy, max, NULL) : 0;
        fputs("\"path\":{\"uturn\":false,\"b\":0,\"theta_start\":0,\"radius\":0,\"points\":[", f);
        for (int i = 0; i < np; ++i) fprintf(f, i ? ",%.6f,%.6f" : "%.6f,%.6f", xy[2 * i], xy[2 * i + 1]);
        free(xy);
        fputs("],\"joints\":[", f);
        for (int i = 0, w = 0; i <= pp->n; ++i) {
            double sj = i == 0 ? pp->s_begin : i < pp->n ? pp->pieces[i].s0 : pp->s_end, p2[2], tg[2];
            if (dragon_path_eval(pp, sj, p2, tg, NULL, NULL, NULL) != DRAGON_OK) continue;
            fprintf(f, "%s[%.6f,%.6f,%.6f,%.6f]", w++ ? "," : "", p2[0], p2[1], tg[0], tg[1]);
        }
        fputs("]},", f);
    } else {
        fprintf(f, "\"path\":{\"uturn\":false,\"b\":%.17g,\"theta_start\":%.17g,\"radius\":4.5},", b_sp,
                dragon_model_theta_start(m));
    }
    fprintf(f, "\"frames\":{\"t0\":%.17g,\"fps\":%.17g,\"n\":%d,\"q\":%.17g,\"sq\":%.17g,\"cutoff\":%g,\"pos\":\"", o->t0, o->fps,
            nf, q, sq, cutoff);
    put_base64(f, pos, b);
    fputs("\",\"speed\":\"", f);
    put_base64(f, spd, 2 * (size_t)nf * H);
    fputs("\",\"overlaps\":[", f);
    for (int k = 0; k < nf; ++k) {
        fputs(k ? ",[" : "[", f);
        for (int j = 0; j < nov[k]; ++j) fprintf(f, j ? ",%d" : "%d", ov[k][j]);
        fputc(']', f);
    }
    fputs("],\"margin\":[", f);
    for (int k = 0; k < nf; ++k) {
        if (isfinite(mar[k]) && mar[k] <= cutoff) fprintf(f, k ? ",%.6g" : "%.6g", mar[k]);
        else fputs(k ? ",null" : "null", f);
    }
    fputs("]},\"marks\":[", f);
    free(pos);
    free(spd);
    /* the solver's events, labelled as such */
    int nm = 0;
    if (!u) {
        double to;
        dragon_model_time_range(m, NULL, &to); /* to the path's end, or 0.999 of the spiral's */
        dragon_collision_t c;
        if (dragon_collide_first(m, 0, fmin(to, fmax(o->t1, 0)), 1e-6, &c) == DRAGON_OK) {
            char a[32], bb[32], lab[160];
            snprintf(lab, sizeof lab, "first collision %s / %s (solver: [%.6f, %.6f] s)", dragon_bench_label(c.k, N, a, sizeof a),
                     dragon_bench_label(c.m, N, bb, sizeof bb), c.t_lo, c.t_hi);
            fprintf(f, "{\"t\":%.17g,\"label\":", c.t_hi);
            json_str(f, lab);
            fputc('}', f);
            ++nm;
        }
        dragon_feasibility_t fe;
        /* the pitch question (the head reaching 4.5 m) is the spiral's, not a path's */
        if (!m->path && dragon_pitch_feasible(m, 4.5, 1e-6, &fe) == DRAGON_OK) {
            char lab[200];
            double t = fe.feasible ? fe.t_reach : fe.hit.t_hi;
            if (fe.feasible) snprintf(lab, sizeof lab, "head at 4.5 m: this pitch is feasible (solver)");
            else snprintf(lab, sizeof lab, "collision before the head reaches 4.5 m: infeasible pitch (solver, head at %.3f m)", fe.head_radius);
            fprintf(f, "%s{\"t\":%.17g,\"label\":", nm ? "," : "", t);
            json_str(f, lab);
            fputc('}', f);
            ++nm;
        }
    } else {
        fputs("{\"t\":0,\"label\":\"head enters the turn\"}", f);
    }
    fputs("],\"certs\":[", f);
    for (int i = 0; i < o->n_certs; ++i) {
        const dragon_cert_t *c = &o->certs[i];
        fputs(i ? ",{\"id\":" : "{\"id\":", f);
        json_str(f, c->id);
        fputs(",\"verdict\":", f);
        json_str(f, c->verdict);
        fputs(",\"kind\":", f);
        json_str(f, c->kind);
        fprintf(f, ",\"t\":%.17g,\"k\":%d,\"m\":%d,\"px\":%.17g,\"py\":%.17g,\"la\":%.17g,\"lb\":%.17g,\"lc\":%.17g,\"A\":", c->t, c->k,
                c->m, c->px, c->py, c->la, c->lb, c->lc);
        put_rect(f, c->A);
        fputs(",\"B\":", f);
        put_rect(f, c->B);
        fputc('}', f);
    }
    fputs("]};", f);
    const char *rest = mark + strlen("/*DRAGON_DATA*/");
    fwrite(rest, 1, strlen(rest), f);
    s = dragon_output_commit(&page, why, len);
out:
    if (ov)
        for (int k = 0; k < (int)nfd; ++k) free(ov[k]);
    free(ov);
    free(nov);
    free(X);
    free(Y);
    free(V);
    free(mar);
    free(order);
    dragon_state_free(st);
    return s;
}
