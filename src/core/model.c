/* model.c - model defaults, checks, spacings and labels. */
#include "dragon/model.h"
#include "dragon/path.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

dragon_model_t dragon_model_default(void)
{
    dragon_model_t m;
    m.pitch = 0.55;
    m.head_speed = 1.0;
    m.start_turn = 16;
    m.benches = 223;
    m.head_length = 3.41;
    m.body_length = 2.20;
    m.width = 0.30;
    m.handle_inset = 0.275;
    m.tail_length = 2.20;
    m.lengths = NULL;
    m.widths = NULL;
    m.path = NULL;
    m.path_head = 0;
    return m;
}

static dragon_status fail(char *field, size_t fl, char *why, size_t wl, const char *f, const char *msg)
{
    if (field && fl) snprintf(field, fl, "%s", f);
    if (why && wl) snprintf(why, wl, "%s", msg);
    return DRAGON_E_INVAL;
}

#define CHECK_RANGE(name, v, lo, hi, what)                                                   \
    do {                                                                                    \
        if (!isfinite(v)) return fail(field, fl, why, wl, name, "must be a finite number"); \
        if (!((v) > (lo) && (v) <= (hi))) return fail(field, fl, why, wl, name, what);      \
    } while (0)

dragon_status dragon_model_check(const dragon_model_t *m, char *field, size_t fl, char *why, size_t wl)
{
    if (!m) return fail(field, fl, why, wl, "model", "is missing");
    if (m->benches < 1 || m->benches > 100000)
        return fail(field, fl, why, wl, "benches", "must be an integer from 1 to 100000");
    if (!isfinite(m->handle_inset)) return fail(field, fl, why, wl, "handle_inset", "must be a finite number");
    if (!(m->handle_inset >= 0.0 && m->handle_inset <= 10.0))
        return fail(field, fl, why, wl, "handle_inset", "must be >= 0 and <= 10 m");
    char f[64], msg[200];
    if (m->widths) {
        for (int k = 0; k < m->benches; ++k) {
            snprintf(f, sizeof f, "widths[%d]", k);
            CHECK_RANGE(f, m->widths[k], 0.0, 10.0, "must be > 0 and <= 10 m");
        }
    } else CHECK_RANGE("width", m->width, 0.0, 10.0, "must be > 0 and <= 10 m");
    const char *what = "must exceed twice handle_inset (the handles must not cross) and be <= 100 m";
    if (m->lengths) {
        for (int k = 0; k < m->benches; ++k) {
            snprintf(f, sizeof f, "lengths[%d]", k);
            CHECK_RANGE(f, m->lengths[k], 2.0 * m->handle_inset, 100.0, what);
        }
    } else {
        CHECK_RANGE("head_length", m->head_length, 2.0 * m->handle_inset, 100.0, what);
        CHECK_RANGE("body_length", m->body_length, 2.0 * m->handle_inset, 100.0, what);
        CHECK_RANGE("tail_length", m->tail_length, 2.0 * m->handle_inset, 100.0, what);
    }
    CHECK_RANGE("head_speed", m->head_speed, 0.0, 100.0, "must be > 0 and <= 100 m/s");
    if (m->path) {
        if (!isfinite(m->path_head)) return fail(field, fl, why, wl, "path.head", "must be a finite number");
        if (!(m->path_head >= m->path->s_begin && m->path_head <= m->path->s_end)) {
            snprintf(msg, sizeof msg, "%.10g m is not on the path (its length is %.10g m)", m->path_head, m->path->s_end);
            return fail(field, fl, why, wl, "path.head", msg);
        }
        double need = dragon_model_chain_length(m);
        if (!(m->path->s_end - m->path->s_begin >= need)) {
            snprintf(msg, sizeof msg, "the path (%.10g m) is shorter than the troupe (%.10g m from the head's front handle to the tail's rear one)",
                     m->path->s_end - m->path->s_begin, need);
            return fail(field, fl, why, wl, "path", msg);
        }
        if (!(m->path_head - m->path->s_begin >= need)) {
            snprintf(msg, sizeof msg, "%.10g m leaves too little path behind the head at t = 0: the troupe needs at least "
                     "%.10g m (the sum of its handle spacings)", m->path_head, need);
            return fail(field, fl, why, wl, "path.head", msg);
        }
        return DRAGON_OK;
    }
    if (!isfinite(m->pitch)) return fail(field, fl, why, wl, "pitch", "must be a finite number");
    if (!(m->pitch > 0.0)) return fail(field, fl, why, wl, "pitch", "must be > 0");
    double wmax = dragon_model_max_width(m);
    if (!(m->pitch > wmax)) {
        snprintf(msg, sizeof msg,
                 "%.10g m is too small for the benches to fit: adjacent turns overlap unless pitch > width (%.10g m)",
                 m->pitch, wmax);
        return fail(field, fl, why, wl, "pitch", msg);
    }
    if (!(m->pitch <= 100.0)) return fail(field, fl, why, wl, "pitch", "must be <= 100 m");
    if (m->start_turn < 1 || m->start_turn > 10000)
        return fail(field, fl, why, wl, "start_turn", "must be an integer from 1 to 10000");
    return DRAGON_OK;
}

double dragon_model_bench_length(const dragon_model_t *m, int k)
{
    if (m->lengths) return m->lengths[k];
    if (k == 0) return m->head_length;
    return k == m->benches - 1 ? m->tail_length : m->body_length;
}

double dragon_model_spacing(const dragon_model_t *m, int k) { return dragon_model_bench_length(m, k) - 2.0 * m->handle_inset; }

double dragon_model_bench_width(const dragon_model_t *m, int k) { return m->widths ? m->widths[k] : m->width; }

double dragon_model_max_width(const dragon_model_t *m)
{
    if (!m->widths) return m->width;
    double w = 0;
    for (int k = 0; k < m->benches; ++k) w = fmax(w, m->widths[k]);
    return w;
}

double dragon_model_max_length(const dragon_model_t *m)
{
    double l = 0;
    for (int k = 0; k < m->benches; ++k) l = fmax(l, dragon_model_bench_length(m, k));
    return l;
}

double dragon_model_chain_length(const dragon_model_t *m)
{
    double l = 0;
    for (int k = 0; k < m->benches; ++k) l += dragon_model_spacing(m, k);
    return l;
}

double dragon_model_b(const dragon_model_t *m) { return m->pitch / (2.0 * PI); }

double dragon_model_theta_start(const dragon_model_t *m) { return 2.0 * PI * (double)m->start_turn; }

const char *dragon_handle_label(int k, int benches, char *buf, size_t len)
{
    if (k == 0) snprintf(buf, len, "head");
    else if (k == benches) snprintf(buf, len, "tail (rear)");
    else if (k == benches - 1) snprintf(buf, len, "tail");
    else snprintf(buf, len, "body %d", k);
    return buf;
}

const char *dragon_bench_label(int k, int benches, char *buf, size_t len)
{
    if (k == 0) snprintf(buf, len, "head");
    else if (k == benches - 1) snprintf(buf, len, "tail");
    else snprintf(buf, len, "body %d", k);
    return buf;
}
