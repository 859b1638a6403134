// atlas_draw.cpp - the atlas's pictures (atlas.h): atlas.svg and atlas.png, one drawing
// on two cairo surfaces. Top: the certified value against the (first) varied field, a
// marker per point coloured by its colliding pair (or limiting handle), a dashed line
// where the pair changes; points not certified in grey at the solver's value, points
// without an answer as crosses on the axis. Bottom, on a log scale: each bracket's width
// (proven) and the solver's distance from the bracket's midpoint -- 1e-12 is invisible
// on the curve itself.
#include "atlas.h"
#include <cairo.h>
#include <cairo-svg.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace dv {
namespace atlas {

namespace {

const double W = 1000, H = 760;
const double L = 90, R = 200, T1 = 50, B1 = 430, T2 = 500, B2 = 700;

struct Pt {
    double x, y;        // y: the bracket's midpoint (certified) or the solver's value
    bool cert, none;
    std::string pair;   // "" when none
    double width, err;  // log panel (NaN when absent)
    size_t series;
};

// the k-th pair's colour: ten distinct ones, then hues a golden angle apart
void rgb(cairo_t *cr, int k)
{
    static const double pal[][3] = {{0.12, 0.47, 0.71}, {0.84, 0.15, 0.16}, {0.17, 0.63, 0.17}, {1.0, 0.5, 0.05},
                                    {0.58, 0.4, 0.74},  {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.09, 0.75, 0.81},
                                    {0.74, 0.74, 0.13}, {0.3, 0.3, 0.3}};
    if (k < 10) {
        cairo_set_source_rgb(cr, pal[k][0], pal[k][1], pal[k][2]);
        return;
    }
    const double h = std::fmod(k * 0.618033988749895, 1.0) * 6, x = 1 - std::fabs(std::fmod(h, 2) - 1), v = 0.75, c = 0.6;
    double r = 0, g = 0, b = 0;
    switch ((int)h) {
    case 0: r = c, g = c * x; break;
    case 1: r = c * x, g = c; break;
    case 2: g = c, b = c * x; break;
    case 3: g = c * x, b = c; break;
    case 4: r = c * x, b = c; break;
    default: r = c, b = c * x; break;
    }
    cairo_set_source_rgb(cr, r + v - c, g + v - c, b + v - c);
}

void text(cairo_t *cr, double x, double y, const std::string &s, double size = 12, double align = 0)
{
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    cairo_move_to(cr, x - align * e.x_advance, y);
    cairo_show_text(cr, s.c_str());
}

// ticks at 1, 2 or 5 times a power of ten, about n of them over [a, b]
std::vector<double> ticks(double a, double b, int n)
{
    const double raw = (b - a) / n, p = std::pow(10, std::floor(std::log10(raw))), f = raw / p;
    const double step = (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
    std::vector<double> t;
    for (double v = std::ceil(a / step) * step; v <= b + 1e-9 * step; v += step) t.push_back(std::fabs(v) < 1e-12 * step ? 0 : v);
    return t;
}

std::string num(double v, int sig = 6)
{
    char b[48];
    std::snprintf(b, sizeof b, "%.*g", sig, v);
    return b;
}

void paint(cairo_t *cr, const Spec &s, const std::vector<Row> &rows)
{
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    // the points
    std::vector<Pt> pts;
    std::vector<std::string> pairs, series;
    for (const Row &r : rows) {
        std::vector<std::string> v = point_values(s, r.point);
        Pt p;
        p.x = std::strtod(v[0].c_str(), nullptr);
        p.cert = r.verdict == "CERTIFIED" && !r.lo.empty();
        p.none = r.verdict == "NO_ANSWER";
        const double lo = std::strtod(r.lo.c_str(), nullptr), hi = std::strtod(r.hi.c_str(), nullptr);
        p.y = p.cert ? 0.5 * (lo + hi) : r.solver;
        p.width = p.cert ? hi - lo : NAN;
        p.err = p.cert && std::isfinite(r.solver) ? std::fabs(r.solver - p.y) : NAN;
        p.pair = pair_text(r);
        if (!p.pair.empty() && s.kind == "max_head_speed") p.pair = "handle " + p.pair;
        if (!p.pair.empty() && std::find(pairs.begin(), pairs.end(), p.pair) == pairs.end()) pairs.push_back(p.pair);
        const std::string sname = v.size() > 1 ? s.vary[1].field + " = " + v[1] : "";
        auto it = std::find(series.begin(), series.end(), sname);
        p.series = (size_t)(it - series.begin());
        if (it == series.end()) series.push_back(sname);
        pts.push_back(p);
    }
    const char *ylabel = s.kind == "first_collision" ? "first collision T* (s)" : s.kind == "min_pitch" ? "minimum pitch p* (m)"
                       : s.kind == "max_head_speed" ? "head-speed limit (m/s)" : "U-turn length (m)";
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (const Pt &p : pts) {
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
        if (std::isfinite(p.y) && !p.none) y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    if (!std::isfinite(x0)) x0 = 0, x1 = 1;
    if (x1 == x0) x0 -= 0.5, x1 += 0.5;
    if (!std::isfinite(y0)) y0 = 0, y1 = 1;
    if (y1 == y0) y0 -= 0.5 * std::max(1e-9, std::fabs(y0) * 1e-3), y1 += 0.5 * std::max(1e-9, std::fabs(y1) * 1e-3);
    const double pad = 0.06 * (y1 - y0);
    y0 -= pad, y1 += pad;
    auto X = [&](double x) { return L + (x - x0) / (x1 - x0) * (W - L - R); };
    auto Y = [&](double y) { return B1 - (y - y0) / (y1 - y0) * (B1 - T1); };
    // title and axes
    cairo_set_source_rgb(cr, 0, 0, 0);
    std::string title = std::string(ylabel) + " against " + s.vary[0].field + ": every marker a certified bracket no wider than " + s.tolerance;
    text(cr, L, 28, title, 15);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, L, T1, W - L - R, B1 - T1);
    cairo_rectangle(cr, L, T2, W - L - R, B2 - T2);
    cairo_stroke(cr);
    for (double xv : ticks(x0, x1, 6)) {
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
        cairo_move_to(cr, X(xv), T1), cairo_line_to(cr, X(xv), B1);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, X(xv), B1 + 16, num(xv, 8), 11, 0.5);
        text(cr, X(xv), B2 + 16, num(xv, 8), 11, 0.5);
    }
    for (double yv : ticks(y0, y1, 6)) {
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
        cairo_move_to(cr, L, Y(yv)), cairo_line_to(cr, W - R, Y(yv));
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, L - 6, Y(yv) + 4, num(yv, 8), 11, 1);
    }
    text(cr, (L + W - R) / 2, B1 + 34, s.vary[0].field, 13, 0.5);
    text(cr, (L + W - R) / 2, B2 + 34, s.vary[0].field, 13, 0.5);
    cairo_save(cr);
    cairo_translate(cr, 18, (T1 + B1) / 2);
    cairo_rotate(cr, -M_PI / 2);
    text(cr, 0, 0, ylabel, 13, 0.5);
    cairo_restore(cr);
    // each series' line, then the markers
    for (size_t q = 0; q < series.size(); ++q) {
        cairo_set_source_rgba(cr, 0.3, 0.3, 0.3, 0.6);
        bool on = false;
        for (const Pt &p : pts) {
            if (p.series != q) continue;
            if (!p.cert) { on = false; continue; }
            if (on) cairo_line_to(cr, X(p.x), Y(p.y));
            else cairo_move_to(cr, X(p.x), Y(p.y));
            on = true;
        }
        cairo_stroke(cr);
        if (!series[q].empty()) {
            for (auto it = pts.rbegin(); it != pts.rend(); ++it)
                if (it->series == q && it->cert) { cairo_set_source_rgb(cr, 0.2, 0.2, 0.2); text(cr, X(it->x) + 6, Y(it->y) + 4, series[q], 10); break; }
        }
    }
    // where the pair changes along a series: a dashed line between the two points
    int n_jump = 0;
    for (size_t q = 0; q < series.size(); ++q) {
        const Pt *prev = nullptr;
        for (const Pt &p : pts) {
            if (p.series != q || !p.cert) continue;
            if (prev && !prev->pair.empty() && !p.pair.empty() && prev->pair != p.pair) {
                const double xm = X(0.5 * (prev->x + p.x));
                const double dash[] = {4, 3};
                cairo_set_dash(cr, dash, 2, 0);
                cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
                cairo_move_to(cr, xm, T1), cairo_line_to(cr, xm, B1);
                cairo_stroke(cr);
                cairo_set_dash(cr, nullptr, 0, 0);
                // the change written up the line, at the panel's foot
                cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
                cairo_save(cr);
                cairo_translate(cr, xm - 2, B1 - 4);
                cairo_rotate(cr, -M_PI / 2);
                text(cr, 0, 0, prev->pair + " \u2192 " + p.pair, 9);
                cairo_restore(cr);
                ++n_jump;
            }
            prev = &p;
        }
    }
    for (const Pt &p : pts) {
        if (p.none) {
            cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
            cairo_move_to(cr, X(p.x) - 4, B1 - 8), cairo_line_to(cr, X(p.x) + 4, B1);
            cairo_move_to(cr, X(p.x) + 4, B1 - 8), cairo_line_to(cr, X(p.x) - 4, B1);
            cairo_stroke(cr);
            continue;
        }
        if (!std::isfinite(p.y)) continue;
        cairo_new_sub_path(cr);
        cairo_arc(cr, X(p.x), Y(p.y), 4, 0, 2 * M_PI);
        if (p.cert) {
            const int k = (int)(std::find(pairs.begin(), pairs.end(), p.pair) - pairs.begin());
            if (p.pair.empty()) cairo_set_source_rgb(cr, 0, 0, 0);
            else rgb(cr, k);
            cairo_fill(cr);
        } else {
            cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
            cairo_stroke(cr);
        }
    }
    // legend
    double ly = T1 + 10;
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, W - R + 14, ly, s.kind == "max_head_speed" ? "limiting handle" : "colliding pair", 12);
    for (size_t k = 0; k < pairs.size() && k < 24; ++k) {
        ly += 17;
        rgb(cr, (int)k);
        cairo_new_sub_path(cr);
        cairo_arc(cr, W - R + 20, ly - 4, 4, 0, 2 * M_PI);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, W - R + 30, ly, pairs[k], 11);
    }
    ly += 24;
    cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
    cairo_new_sub_path(cr);
        cairo_arc(cr, W - R + 20, ly - 4, 4, 0, 2 * M_PI);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, W - R + 30, ly, "not certified", 11);
    text(cr, W - R + 30, ly + 14, "(solver's value)", 11);
    ly += 34;
    cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
    cairo_move_to(cr, W - R + 16, ly - 8), cairo_line_to(cr, W - R + 24, ly);
    cairo_move_to(cr, W - R + 24, ly - 8), cairo_line_to(cr, W - R + 16, ly);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, W - R + 30, ly, "no answer", 11);
    if (n_jump) {
        ly += 20;
        const double dash[] = {4, 3};
        cairo_set_dash(cr, dash, 2, 0);
        cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
        cairo_move_to(cr, W - R + 20, ly - 10), cairo_line_to(cr, W - R + 20, ly + 2);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, W - R + 30, ly, std::string(s.kind == "max_head_speed" ? "the handle changes (" : "the pair changes (") + std::to_string(n_jump) + ")", 11);
    }
    // the log panel
    double e0 = INFINITY, e1 = -INFINITY;
    const double tol = std::strtod(s.tolerance.c_str(), nullptr);
    for (const Pt &p : pts)
        for (double v : {p.width, p.err})
            if (std::isfinite(v) && v > 0) e0 = std::min(e0, std::log10(v)), e1 = std::max(e1, std::log10(v));
    e0 = std::floor(std::min(std::isfinite(e0) ? e0 : -16, std::log10(tol))) - 0.2;
    e1 = std::ceil(std::max(std::isfinite(e1) ? e1 : -8, std::log10(tol))) + 0.2;
    auto Y2 = [&](double v) { return B2 - (std::log10(v) - e0) / (e1 - e0) * (B2 - T2); };
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, L, T2 - 10, "on a log scale: each bracket's width (proven, squares) and |solver - bracket midpoint| (dots)", 12);
    for (int k = (int)std::ceil(e0); k <= (int)std::floor(e1); ++k) {
        cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
        cairo_move_to(cr, L, Y2(std::pow(10, k))), cairo_line_to(cr, W - R, Y2(std::pow(10, k)));
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, L - 6, Y2(std::pow(10, k)) + 4, "1e" + std::to_string(k), 10, 1);
    }
    const double dash[] = {6, 3};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_source_rgb(cr, 0.8, 0.2, 0.2);
    cairo_move_to(cr, L, Y2(tol)), cairo_line_to(cr, W - R, Y2(tol));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    text(cr, W - R + 6, Y2(tol) + 4, "tolerance " + s.tolerance, 11);
    for (const Pt &p : pts) {
        if (std::isfinite(p.width) && p.width > 0) {
            cairo_set_source_rgb(cr, 0.12, 0.47, 0.71);
            cairo_rectangle(cr, X(p.x) - 3, Y2(p.width) - 3, 6, 6);
            cairo_fill(cr);
        }
        if (std::isfinite(p.err) && p.err > 0) {
            cairo_set_source_rgb(cr, 1.0, 0.5, 0.05);
            cairo_new_sub_path(cr);
        cairo_arc(cr, X(p.x), Y2(p.err), 3, 0, 2 * M_PI);
            cairo_fill(cr);
        }
    }
}

}  // namespace

bool draw(const std::string &dir, const Spec &s, const std::vector<Row> &rows, std::string &why)
{
    char w[600];
    for (int png = 0; png < 2; ++png) {
        const std::string path = dir + (png ? "/atlas.png" : "/atlas.svg");
        dragon_output_t o;
        if (dragon_output_open(&o, path.c_str(), w, sizeof w) != DRAGON_OK) { why = w; return false; }
        cairo_surface_t *sf = png ? cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)W, (int)H)
                                  : cairo_svg_surface_create(o.tmp, W, H);
        cairo_t *cr = cairo_create(sf);
        paint(cr, s, rows);
        cairo_destroy(cr);
        cairo_status_t st = png ? cairo_surface_write_to_png(sf, o.tmp) : (cairo_surface_finish(sf), cairo_surface_status(sf));
        cairo_surface_destroy(sf);
        if (st != CAIRO_STATUS_SUCCESS) {
            dragon_output_abort(&o);
            why = path + ": " + cairo_status_to_string(st);
            return false;
        }
        if (dragon_output_commit(&o, w, sizeof w) != DRAGON_OK) { why = w; return false; }
    }
    return true;
}

}  // namespace atlas
}  // namespace dv
