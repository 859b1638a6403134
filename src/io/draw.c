/* draw.c - cairo pictures of the troupe and line plots (dragon/draw.h). */
#define _POSIX_C_SOURCE 200809L
#include "dragon/draw.h"
#include "dragon/output.h"
#include "dragon/chain.h"
#include "dragon/geom.h"
#include "dragon/spiral.h"
#include <cairo.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

dragon_draw_opts_t dragon_draw_opts_default(void)
{
    dragon_draw_opts_t o;
    memset(&o, 0, sizeof o);
    o.width = 1000;
    o.height = 1000;
    o.circle = 4.5;
    o.inset = 1;
    return o;
}

dragon_format dragon_draw_format(const char *path)
{
    const char *d = path ? strrchr(path, '.') : NULL;
    if (!d || strchr(d, '/')) return DRAGON_FORMAT_AUTO;
    if (!strcmp(d, ".png")) return DRAGON_FORMAT_PNG;
    if (!strcmp(d, ".svg")) return DRAGON_FORMAT_SVG;
    if (!strcmp(d, ".pdf")) return DRAGON_FORMAT_PDF;
    if (!strcmp(d, ".html") || !strcmp(d, ".htm")) return DRAGON_FORMAT_HTML;
    return DRAGON_FORMAT_AUTO;
}

dragon_format dragon_format_parse(const char *name)
{
    if (!name) return DRAGON_FORMAT_AUTO;
    if (!strcmp(name, "png")) return DRAGON_FORMAT_PNG;
    if (!strcmp(name, "svg")) return DRAGON_FORMAT_SVG;
    if (!strcmp(name, "pdf")) return DRAGON_FORMAT_PDF;
    if (!strcmp(name, "html")) return DRAGON_FORMAT_HTML;
    return DRAGON_FORMAT_AUTO;
}

/* the picture format to write: the one asked for, else the extension's; AUTO if none */
static dragon_format picture_format(const char *path, dragon_format asked)
{
    dragon_format f = asked != DRAGON_FORMAT_AUTO ? asked : dragon_draw_format(path);
    return f == DRAGON_FORMAT_HTML ? DRAGON_FORMAT_AUTO : f;
}

/* ---- surfaces written to <path>.tmp, renamed when complete ---- */
typedef struct canvas {
    cairo_surface_t *sf;
    cairo_t *cr;
    dragon_format fmt;
    dragon_output_t out;
} canvas;

static dragon_status canvas_open(canvas *c, const char *path, int w, int h, dragon_format asked)
{
    memset(c, 0, sizeof *c);
    c->fmt = picture_format(path, asked);
    if (c->fmt == DRAGON_FORMAT_AUTO || w < 16 || h < 16 || w > 20000 || h > 20000) return DRAGON_E_INVAL;
    if (dragon_output_open(&c->out, path, NULL, 0) != DRAGON_OK) return DRAGON_E_IO;
    if (c->fmt == DRAGON_FORMAT_PNG) c->sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    else if (c->fmt == DRAGON_FORMAT_SVG) c->sf = cairo_svg_surface_create(c->out.tmp, w, h);
    else c->sf = cairo_pdf_surface_create(c->out.tmp, w, h);
    if (cairo_surface_status(c->sf) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(c->sf);
        dragon_output_abort(&c->out);
        return DRAGON_E_IO;
    }
    c->cr = cairo_create(c->sf);
    cairo_set_source_rgb(c->cr, 1, 1, 1);
    cairo_paint(c->cr);
    return DRAGON_OK;
}

static dragon_status canvas_close(canvas *c, int ok)
{
    dragon_status s = DRAGON_OK;
    if (cairo_status(c->cr) != CAIRO_STATUS_SUCCESS) s = DRAGON_E_IO;
    cairo_destroy(c->cr);
    if (ok && s == DRAGON_OK && c->fmt == DRAGON_FORMAT_PNG && cairo_surface_write_to_png(c->sf, c->out.tmp) != CAIRO_STATUS_SUCCESS)
        s = DRAGON_E_IO;
    cairo_surface_finish(c->sf);
    if (cairo_surface_status(c->sf) != CAIRO_STATUS_SUCCESS) s = DRAGON_E_IO;
    cairo_surface_destroy(c->sf);
    if (ok && s == DRAGON_OK) s = dragon_output_commit(&c->out, NULL, 0);
    else dragon_output_abort(&c->out);
    return ok ? s : DRAGON_OK;
}

/* a "nice" tick step near span / 8 */
static double nice_step(double span)
{
    double raw = span / 8.0, p = pow(10.0, floor(log10(raw))), f = raw / p;
    return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}

/* ---- the scene ---- */
typedef struct view {
    double x0, y0, scale; /* device = (x - x0) * scale + ox, (y0 - y) * scale + oy */
    double ox, oy, w, h;  /* the viewport on the device */
} view;

static void to_dev(const view *v, double x, double y, double *dx, double *dy)
{
    *dx = v->ox + (x - v->x0) * v->scale;
    *dy = v->oy + (v->y0 - y) * v->scale;
}

static void fit(view *v, double xmin, double xmax, double ymin, double ymax, double ox, double oy, double w, double h)
{
    double sx = w / (xmax - xmin), sy = h / (ymax - ymin);
    v->scale = fmin(sx, sy);
    double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
    v->x0 = cx - 0.5 * w / v->scale;
    v->y0 = cy + 0.5 * h / v->scale;
    v->ox = ox;
    v->oy = oy;
    v->w = w;
    v->h = h;
}

typedef struct scene {
    const dragon_model_t *m;
    const dragon_uturn_t *u;
    const dragon_state_t *st;
    dragon_rect_t *rect;
    unsigned char *hot; /* bench k collides with some bench */
    double circle;
} scene;

static void path_line(cairo_t *cr, const view *v, const scene *sc)
{
    const dragon_state_t *st = sc->st;
    cairo_new_path(cr);
    dragon_path_t up;
    const dragon_path_t *p = sc->m->path;
    if (sc->u) {
        up = dragon_uturn_path(sc->u);
        p = &up;
    }
    if (!p) {
        double b = dragon_model_b(sc->m);
        double th1 = st->theta[st->n_handles - 1] + 2 * PI;
        int n = 6000;
        for (int i = 0; i <= n; ++i) {
            double th = th1 * i / n, dx, dy;
            to_dev(v, b * th * cos(th), b * th * sin(th), &dx, &dy);
            if (i) cairo_line_to(cr, dx, dy); else cairo_move_to(cr, dx, dy);
        }
        cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
        cairo_set_line_width(cr, 0.8);
        cairo_stroke(cr);
        return;
    }
    /* a path: its stretch around the troupe (the U-turn's open spirals), or all of a
       case's path, sampled by its turning; its joints marked across it */
    double s0 = fmax(p->s_begin, st->theta[st->n_handles - 1] - 20), s1 = fmin(p->s_end, st->theta[0] + 20);
    if (!sc->u) {
        s0 = p->s_begin;
        s1 = p->s_end;
        int max = 20000 + 4 * p->n;
        double *xy = malloc(sizeof *xy * 2 * (size_t)max);
        int n = xy ? dragon_path_sample(p, xy, max, NULL) : 0;
        for (int i = 0; i < n; ++i) {
            double dx, dy;
            to_dev(v, xy[2 * i], xy[2 * i + 1], &dx, &dy);
            if (i) cairo_line_to(cr, dx, dy); else cairo_move_to(cr, dx, dy);
        }
        free(xy);
    } else {
        int n = 6000, pen = 0;
        for (int i = 0; i <= n; ++i) {
            double xy[2], dx, dy;
            if (dragon_path_eval(p, s0 + (s1 - s0) * i / n, xy, NULL, NULL, NULL, NULL) != DRAGON_OK) { pen = 0; continue; }
            to_dev(v, xy[0], xy[1], &dx, &dy);
            if (pen) cairo_line_to(cr, dx, dy); else cairo_move_to(cr, dx, dy);
            pen = 1;
        }
    }
    cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
    cairo_set_line_width(cr, 1.4);
    for (int i = 1; i <= p->n; ++i) {
        double sj = i < p->n ? p->pieces[i].s0 : p->s_end, xy[2], tg[2], dx, dy;
        if (!isfinite(sj) || sj < s0 || sj > s1 || dragon_path_eval(p, sj, xy, tg, NULL, NULL, NULL) != DRAGON_OK) continue;
        to_dev(v, xy[0], xy[1], &dx, &dy);
        double nx = -tg[1] * 7, ny = -tg[0] * 7; /* 7 px across the path (device y runs down) */
        cairo_move_to(cr, dx - nx, dy - ny);
        cairo_line_to(cr, dx + nx, dy + ny);
        cairo_stroke(cr);
    }
    if (!sc->u && p->s_begin == 0) { /* the start too */
        double xy[2], tg[2], dx, dy;
        if (dragon_path_eval(p, 0, xy, tg, NULL, NULL, NULL) == DRAGON_OK) {
            to_dev(v, xy[0], xy[1], &dx, &dy);
            cairo_arc(cr, dx, dy, 3, 0, 2 * PI);
            cairo_fill(cr);
        }
    }
}

static void draw_scene(cairo_t *cr, const view *v, const scene *sc)
{
    cairo_save(cr);
    cairo_rectangle(cr, v->ox, v->oy, v->w, v->h);
    cairo_clip(cr);
    path_line(cr, v, sc);
    if (sc->circle > 0) {
        double cx, cy;
        to_dev(v, 0, 0, &cx, &cy);
        cairo_new_path(cr);
        cairo_arc(cr, cx, cy, sc->circle * v->scale, 0, 2 * PI);
        cairo_set_source_rgb(cr, 0.2, 0.5, 0.2);
        double dash[] = {6, 4};
        cairo_set_dash(cr, dash, 2, 0);
        cairo_set_line_width(cr, 1.2);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
    }
    int nb = sc->m->benches;
    for (int k = nb - 1; k >= 0; --k) {
        const dragon_rect_t *r = &sc->rect[k];
        cairo_new_path(cr);
        for (int i = 0; i < 4; ++i) {
            double dx, dy;
            to_dev(v, r->c[i][0], r->c[i][1], &dx, &dy);
            if (i) cairo_line_to(cr, dx, dy); else cairo_move_to(cr, dx, dy);
        }
        cairo_close_path(cr);
        if (sc->hot[k]) cairo_set_source_rgb(cr, DRAGON_DRAW_WARN_R, DRAGON_DRAW_WARN_G, DRAGON_DRAW_WARN_B);
        else if (k == 0) cairo_set_source_rgb(cr, 0.98, 0.62, 0.2);
        else cairo_set_source_rgb(cr, 0.72, 0.82, 0.95);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.1, 0.2, 0.45);
        cairo_set_line_width(cr, 0.7);
        cairo_stroke(cr);
    }
    double hr = fmax(1.2, fmin(4.0, 0.05 * v->scale));
    for (int k = 0; k < sc->st->n_handles; ++k) {
        double dx, dy;
        to_dev(v, sc->st->x[k], sc->st->y[k], &dx, &dy);
        cairo_new_path(cr);
        cairo_arc(cr, dx, dy, k == 0 ? 1.6 * hr : hr, 0, 2 * PI);
        if (k == 0) cairo_set_source_rgb(cr, 0.75, 0.3, 0.0);
        else cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        cairo_fill(cr);
    }
    cairo_restore(cr);
}

static void axes(cairo_t *cr, const view *v)
{
    double xmin = v->x0, xmax = v->x0 + v->w / v->scale, ymax = v->y0, ymin = v->y0 - v->h / v->scale;
    double st = nice_step(fmax(xmax - xmin, ymax - ymin));
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, v->ox, v->oy, v->w, v->h);
    cairo_stroke(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    char buf[32];
    for (double x = ceil(xmin / st) * st; x <= xmax; x += st) {
        double dx, dy;
        to_dev(v, x, ymin, &dx, &dy);
        cairo_move_to(cr, dx, v->oy + v->h);
        cairo_line_to(cr, dx, v->oy + v->h + 5);
        cairo_stroke(cr);
        snprintf(buf, sizeof buf, "%g", fabs(x) < 1e-9 ? 0.0 : x);
        cairo_move_to(cr, dx - 8, v->oy + v->h + 18);
        cairo_show_text(cr, buf);
    }
    for (double y = ceil(ymin / st) * st; y <= ymax; y += st) {
        double dx, dy;
        to_dev(v, xmin, y, &dx, &dy);
        cairo_move_to(cr, v->ox - 5, dy);
        cairo_line_to(cr, v->ox, dy);
        cairo_stroke(cr);
        snprintf(buf, sizeof buf, "%g", fabs(y) < 1e-9 ? 0.0 : y);
        cairo_move_to(cr, v->ox - 40, dy + 4);
        cairo_show_text(cr, buf);
    }
    cairo_move_to(cr, v->ox + v->w / 2 - 20, v->oy + v->h + 36);
    cairo_show_text(cr, "x (m)");
    cairo_move_to(cr, v->ox - 44, v->oy - 8);
    cairo_show_text(cr, "y (m)");
    /* scale bar: the tick step, bottom left inside the frame */
    double len = st * v->scale, bx = v->ox + 20, by = v->oy + v->h - 20;
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, bx, by);
    cairo_line_to(cr, bx + len, by);
    cairo_stroke(cr);
    snprintf(buf, sizeof buf, "%g m", st);
    cairo_move_to(cr, bx, by - 8);
    cairo_show_text(cr, buf);
}

dragon_status dragon_draw_state(const char *path, const dragon_model_t *m, const dragon_uturn_t *u, double t,
                                const dragon_draw_opts_t *opt, int *n_colliding)
{
    dragon_draw_opts_t o = opt ? *opt : dragon_draw_opts_default();
    if (!path || !m || !isfinite(t) || picture_format(path, o.format) == DRAGON_FORMAT_AUTO) return DRAGON_E_INVAL;
    if (o.zoom && !(o.zw > 0 && isfinite(o.zx) && isfinite(o.zy) && isfinite(o.zw))) return DRAGON_E_INVAL;
    if (m->path && !u) o.circle = 0;  /* the contest's turning circle is the spiral's, not a path's */
    int nb = m->benches;
    dragon_state_t *st = dragon_state_alloc(nb);
    dragon_rect_t *rect = malloc(sizeof *rect * (size_t)nb);
    unsigned char *hot = calloc((size_t)nb, 1);
    if (!st || !rect || !hot) { dragon_state_free(st); free(rect); free(hot); return DRAGON_E_NOMEM; }
    dragon_status s = u ? dragon_uturn_state_at_time(m, u, t, st) : dragon_state_at_time(m, t, st);
    if (s != DRAGON_OK) { dragon_state_free(st); free(rect); free(hot); return s; }
    for (int k = 0; k < nb; ++k) dragon_bench_rect(m, st, k, &rect[k]);
    /* every pair (k, j >= k + 2): broad phase by circumradius, then the signed margin */
    int ncol = 0, fk = -1, fj = -1;
    double minm = INFINITY;
    dragon_contact_t fc = {0, 0, 0};
    for (int k = 0; k < nb; ++k) {
        double rk = 0.5 * hypot(dragon_model_bench_length(m, k), dragon_model_bench_width(m, k));
        double cxk = 0.25 * (rect[k].c[0][0] + rect[k].c[1][0] + rect[k].c[2][0] + rect[k].c[3][0]);
        double cyk = 0.25 * (rect[k].c[0][1] + rect[k].c[1][1] + rect[k].c[2][1] + rect[k].c[3][1]);
        for (int j = k + 2; j < nb; ++j) {
            double rj = 0.5 * hypot(dragon_model_bench_length(m, j), dragon_model_bench_width(m, j));
            double cxj = 0.25 * (rect[j].c[0][0] + rect[j].c[1][0] + rect[j].c[2][0] + rect[j].c[3][0]);
            double cyj = 0.25 * (rect[j].c[0][1] + rect[j].c[1][1] + rect[j].c[2][1] + rect[j].c[3][1]);
            double gap = hypot(cxk - cxj, cyk - cyj) - rk - rj;
            if (gap > 0 && gap > minm) continue;
            dragon_contact_t c;
            double mg = dragon_rect_margin(&rect[k], &rect[j], &c);
            if (mg < minm) minm = mg;
            if (mg <= 0) {
                hot[k] = hot[j] = 1;
                if (!ncol) { fk = k; fj = j; fc = c; }
                ++ncol;
            }
        }
    }
    if (n_colliding) *n_colliding = ncol;
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    if (o.zoom) {
        xmin = o.zx - o.zw / 2; xmax = o.zx + o.zw / 2; ymin = o.zy - o.zw / 2; ymax = o.zy + o.zw / 2;
    } else {
        for (int k = 0; k < nb; ++k)
            for (int i = 0; i < 4; ++i) {
                xmin = fmin(xmin, rect[k].c[i][0]); xmax = fmax(xmax, rect[k].c[i][0]);
                ymin = fmin(ymin, rect[k].c[i][1]); ymax = fmax(ymax, rect[k].c[i][1]);
            }
        if (o.circle > 0) {
            xmin = fmin(xmin, -o.circle); xmax = fmax(xmax, o.circle);
            ymin = fmin(ymin, -o.circle); ymax = fmax(ymax, o.circle);
        }
        double pad = 0.04 * fmax(xmax - xmin, ymax - ymin);
        xmin -= pad; xmax += pad; ymin -= pad; ymax += pad;
    }
    canvas cv;
    s = canvas_open(&cv, path, o.width, o.height, o.format);
    if (s != DRAGON_OK) { dragon_state_free(st); free(rect); free(hot); return s; }
    cairo_t *cr = cv.cr;
    scene sc = {m, u, st, rect, hot, o.circle};
    view v;
    double ml = 60, mt = 50, mr = 20, mb = 70;
    fit(&v, xmin, xmax, ymin, ymax, ml, mt, o.width - ml - mr, o.height - mt - mb);
    draw_scene(cr, &v, &sc);
    axes(cr, &v);
    /* caption */
    char cap[512];
    if (m->path && !u)
        snprintf(cap, sizeof cap, "t = %.13g s  |  a path of %d piece%s, head at s = %.6g m  |  v = %g m/s  |  %d benches  |  min margin %.3g m%s",
                 t, m->path->n, m->path->n == 1 ? "" : "s", m->path_head + m->head_speed * t, m->head_speed, nb, minm, ncol ? "  |  COLLISION" : "");
    else
        snprintf(cap, sizeof cap, "t = %.13g s  |  %s  |  pitch %.10g m  |  v = %g m/s  |  %d benches  |  min margin %.3g m%s",
                 t, u ? "U-turn" : "spiral in", m->pitch, m->head_speed, nb, minm, ncol ? "  |  COLLISION" : "");
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, o.width >= 900 ? 13 : 11);
    cairo_move_to(cr, 10, 22);
    cairo_show_text(cr, cap);
    if (o.caption) {
        cairo_set_font_size(cr, 12);
        cairo_move_to(cr, ml, 40);
        cairo_show_text(cr, o.caption);
    }
    if (ncol) {
        char lab[96], a[32], b2[32];
        snprintf(lab, sizeof lab, "%d overlapping pair(s); first: %s and %s", ncol, dragon_bench_label(fk, nb, a, sizeof a),
                 dragon_bench_label(fj, nb, b2, sizeof b2));
        cairo_set_font_size(cr, 12);
        cairo_move_to(cr, ml, o.height - 12);
        cairo_show_text(cr, lab);
    }
    if (ncol && o.inset) {
        /* inset: 1 m around the corner in contact */
        const dragon_rect_t *cr0 = &rect[fc.corner_of == 0 ? fk : fj];
        double px = cr0->c[fc.corner][0], py = cr0->c[fc.corner][1];
        double side = 0.3 * fmin(o.width, o.height);
        view iv;
        double ox = o.width - mr - side - 10, oy = mt + 10;
        fit(&iv, px - 0.6, px + 0.6, py - 0.6, py + 0.6, ox, oy, side, side);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_rectangle(cr, ox, oy, side, side);
        cairo_fill(cr);
        draw_scene(cr, &iv, &sc);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 1.5);
        cairo_rectangle(cr, ox, oy, side, side);
        cairo_stroke(cr);
        cairo_set_font_size(cr, 11);
        cairo_move_to(cr, ox + 6, oy + 16);
        cairo_show_text(cr, "contact, 1.2 m frame");
    }
    s = canvas_close(&cv, 1);
    dragon_state_free(st);
    free(rect);
    free(hot);
    return s;
}

dragon_status dragon_draw_plot(const char *path, const dragon_plot_t *p)
{
    if (!path || !p || !p->x || !p->y || p->n < 2 || picture_format(path, p->format) == DRAGON_FORMAT_AUTO) return DRAGON_E_INVAL;
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    for (int i = 0; i < p->n; ++i) {
        if (!isfinite(p->x[i]) || !isfinite(p->y[i])) continue;
        xmin = fmin(xmin, p->x[i]); xmax = fmax(xmax, p->x[i]);
        ymin = fmin(ymin, p->y[i]); ymax = fmax(ymax, p->y[i]);
    }
    if (!(xmax > xmin)) return DRAGON_E_INVAL;
    if (p->zero_line) { ymin = fmin(ymin, 0); ymax = fmax(ymax, 0); }
    if (!(ymax > ymin)) { ymin -= 1; ymax += 1; }
    double pad = 0.05 * (ymax - ymin);
    ymin -= pad;
    ymax += pad;
    int W = 1000, H = 600;
    canvas cv;
    dragon_status s = canvas_open(&cv, path, W, H, p->format);
    if (s != DRAGON_OK) return s;
    cairo_t *cr = cv.cr;
    double ml = 90, mt = 50, mr = 30, mb = 70, w = W - ml - mr, h = H - mt - mb;
#define PX(x) (ml + ((x) - xmin) / (xmax - xmin) * w)
#define PY(y) (mt + (ymax - (y)) / (ymax - ymin) * h)
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, ml, mt, w, h);
    cairo_stroke(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    char buf[64];
    double sx = nice_step(xmax - xmin), sy = nice_step(ymax - ymin);
    for (double x = ceil(xmin / sx) * sx; x <= xmax + 1e-12 * sx; x += sx) {
        cairo_move_to(cr, PX(x), mt + h);
        cairo_line_to(cr, PX(x), mt + h + 5);
        cairo_stroke(cr);
        snprintf(buf, sizeof buf, "%g", fabs(x) < 1e-12 * sx ? 0.0 : x);
        cairo_move_to(cr, PX(x) - 10, mt + h + 18);
        cairo_show_text(cr, buf);
    }
    for (double y = ceil(ymin / sy) * sy; y <= ymax + 1e-12 * sy; y += sy) {
        cairo_move_to(cr, ml - 5, PY(y));
        cairo_line_to(cr, ml, PY(y));
        cairo_stroke(cr);
        snprintf(buf, sizeof buf, "%g", fabs(y) < 1e-12 * sy ? 0.0 : y);
        cairo_move_to(cr, ml - 60, PY(y) + 4);
        cairo_show_text(cr, buf);
    }
    if (p->xlabel) { cairo_move_to(cr, ml + w / 2 - 40, H - 20); cairo_show_text(cr, p->xlabel); }
    if (p->ylabel) { cairo_move_to(cr, 10, mt - 10); cairo_show_text(cr, p->ylabel); }
    if (p->title) {
        cairo_set_font_size(cr, 15);
        cairo_move_to(cr, ml, 25);
        cairo_show_text(cr, p->title);
    }
    cairo_save(cr);
    cairo_rectangle(cr, ml, mt, w, h);
    cairo_clip(cr);
    if (p->zero_line) {
        cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
        double dash[] = {4, 3};
        cairo_set_dash(cr, dash, 2, 0);
        cairo_move_to(cr, ml, PY(0));
        cairo_line_to(cr, ml + w, PY(0));
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
    }
    for (int i = 0; i < p->n_mark; ++i) {
        cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
        cairo_set_line_width(cr, 1.2);
        cairo_move_to(cr, PX(p->mark[i]), mt);
        cairo_line_to(cr, PX(p->mark[i]), mt + h);
        cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.1, 0.3, 0.7);
    cairo_set_line_width(cr, 1.5);
    int started = 0;
    for (int i = 0; i < p->n; ++i) {
        if (!isfinite(p->x[i]) || !isfinite(p->y[i])) { started = 0; continue; }
        if (started) cairo_line_to(cr, PX(p->x[i]), PY(p->y[i]));
        else cairo_move_to(cr, PX(p->x[i]), PY(p->y[i]));
        started = 1;
    }
    cairo_stroke(cr);
    if (p->points)
        for (int i = 0; i < p->n; ++i) {
            if (!isfinite(p->x[i]) || !isfinite(p->y[i])) continue;
            cairo_arc(cr, PX(p->x[i]), PY(p->y[i]), 2.0, 0, 2 * PI);
            cairo_fill(cr);
        }
    cairo_restore(cr);
#undef PX
#undef PY
    return canvas_close(&cv, 1);
}

dragon_status dragon_draw_certificate(const char *path, const dragon_cert_t *c, const dragon_model_t *m, dragon_format format)
{
    if (!path || !c || picture_format(path, format) == DRAGON_FORMAT_AUTO) return DRAGON_E_INVAL;
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    for (int i = 0; i < 4; ++i) {
        xmin = fmin(xmin, fmin(c->A[i][0], c->B[i][0]));
        xmax = fmax(xmax, fmax(c->A[i][0], c->B[i][0]));
        ymin = fmin(ymin, fmin(c->A[i][1], c->B[i][1]));
        ymax = fmax(ymax, fmax(c->A[i][1], c->B[i][1]));
    }
    if (!isfinite(xmin) || !isfinite(ymax)) return DRAGON_E_INVAL;
    double pad = 0.15 * fmax(xmax - xmin, ymax - ymin);
    xmin -= pad; xmax += pad; ymin -= pad; ymax += pad;
    canvas cv;
    dragon_status s = canvas_open(&cv, path, 1000, 1000, format);
    if (s != DRAGON_OK) return s;
    cairo_t *cr = cv.cr;
    view v;
    double ml = 60, mt = 70, mr = 20, mb = 70;
    fit(&v, xmin, xmax, ymin, ymax, ml, mt, 1000 - ml - mr, 1000 - mt - mb);
    cairo_save(cr);
    cairo_rectangle(cr, v.ox, v.oy, v.w, v.h);
    cairo_clip(cr);
    /* the solver's troupe around the pair, pale */
    if (m) {
        dragon_state_t *st = dragon_state_alloc(m->benches);
        if (st && dragon_state_at_time(m, c->t, st) == DRAGON_OK) {
            for (int k = 0; k < m->benches; ++k) {
                dragon_rect_t r;
                dragon_bench_rect(m, st, k, &r);
                cairo_new_path(cr);
                for (int i = 0; i < 4; ++i) {
                    double dx, dy;
                    to_dev(&v, r.c[i][0], r.c[i][1], &dx, &dy);
                    if (i) cairo_line_to(cr, dx, dy); else cairo_move_to(cr, dx, dy);
                }
                cairo_close_path(cr);
                cairo_set_source_rgb(cr, 0.9, 0.92, 0.96);
                cairo_fill_preserve(cr);
                cairo_set_source_rgb(cr, 0.7, 0.72, 0.8);
                cairo_set_line_width(cr, 0.6);
                cairo_stroke(cr);
            }
        }
        dragon_state_free(st);
    }
    int overlap = !strcmp(c->kind, "interior_point");
    const double (*R[2])[2] = {c->A, c->B};
    for (int q = 0; q < 2; ++q) {
        cairo_new_path(cr);
        for (int i = 0; i < 4; ++i) {
            double dx, dy;
            to_dev(&v, R[q][i][0], R[q][i][1], &dx, &dy);
            if (i) cairo_line_to(cr, dx, dy); else cairo_move_to(cr, dx, dy);
        }
        cairo_close_path(cr);
        if (overlap) cairo_set_source_rgba(cr, DRAGON_DRAW_WARN_R, DRAGON_DRAW_WARN_G, DRAGON_DRAW_WARN_B, 0.45);
        else if (q == 0) cairo_set_source_rgba(cr, 0.98, 0.62, 0.2, 0.6);
        else cairo_set_source_rgba(cr, 0.4, 0.6, 0.95, 0.6);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.3);
        cairo_set_line_width(cr, 1.5);
        cairo_stroke(cr);
    }
    if (overlap) {
        double dx, dy;
        to_dev(&v, c->px, c->py, &dx, &dy);
        cairo_new_path(cr);
        cairo_arc(cr, dx, dy, 5, 0, 2 * PI);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_fill(cr);
    } else if (isfinite(c->la) && isfinite(c->lb) && (c->la != 0 || c->lb != 0)) {
        /* la x + lb y + lc = 0 across the frame */
        double x0, y0, x1, y1, dx, dy;
        if (fabs(c->lb) > fabs(c->la)) {
            x0 = xmin; x1 = xmax;
            y0 = -(c->la * x0 + c->lc) / c->lb;
            y1 = -(c->la * x1 + c->lc) / c->lb;
        } else {
            y0 = ymin; y1 = ymax;
            x0 = -(c->lb * y0 + c->lc) / c->la;
            x1 = -(c->lb * y1 + c->lc) / c->la;
        }
        cairo_set_source_rgb(cr, 0.0, 0.5, 0.1);
        cairo_set_line_width(cr, 2);
        double dash[] = {8, 5};
        cairo_set_dash(cr, dash, 2, 0);
        to_dev(&v, x0, y0, &dx, &dy);
        cairo_move_to(cr, dx, dy);
        to_dev(&v, x1, y1, &dx, &dy);
        cairo_line_to(cr, dx, dy);
        cairo_stroke(cr);
        cairo_set_dash(cr, NULL, 0, 0);
    }
    cairo_restore(cr);
    axes(cr, &v);
    char cap[512];
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 14);
    snprintf(cap, sizeof cap, "%s: %s at t = %.13g s, benches %d and %d", c->id, c->verdict, c->t, c->k, c->m);
    cairo_move_to(cr, ml, 24);
    cairo_show_text(cr, cap);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    snprintf(cap, sizeof cap, "%s; enclosure radii %.3g m, %.3g m",
             overlap ? "black dot: a rational point proven inside both rectangles" :
                       "green dashed: a rational line proven to separate the rectangles",
             c->ra, c->rb);
    cairo_move_to(cr, ml, 46);
    cairo_show_text(cr, cap);
    return canvas_close(&cv, 1);
}
