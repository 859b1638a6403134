/* model.c - model defaults, checks, spacings and labels. */
#include "dragon/model.h"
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
    CHECK_RANGE("width", m->width, 0.0, 10.0, "must be > 0 and <= 10 m");
    if (!isfinite(m->handle_inset)) return fail(field, fl, why, wl, "handle_inset", "must be a finite number");
    if (!(m->handle_inset >= 0.0 && m->handle_inset <= 10.0))
        return fail(field, fl, why, wl, "handle_inset", "must be >= 0 and <= 10 m");
    CHECK_RANGE("head_length", m->head_length, 2.0 * m->handle_inset, 100.0,
                "must exceed twice handle_inset (the handles must not cross) and be <= 100 m");
    CHECK_RANGE("body_length", m->body_length, 2.0 * m->handle_inset, 100.0,
                "must exceed twice handle_inset (the handles must not cross) and be <= 100 m");
    CHECK_RANGE("head_speed", m->head_speed, 0.0, 100.0, "must be > 0 and <= 100 m/s");
    if (!isfinite(m->pitch)) return fail(field, fl, why, wl, "pitch", "must be a finite number");
    if (!(m->pitch > 0.0)) return fail(field, fl, why, wl, "pitch", "must be > 0");
    if (!(m->pitch > m->width)) {
        char msg[160];
        snprintf(msg, sizeof msg,
                 "%.10g m is too small for the benches to fit: adjacent turns overlap unless pitch > width (%.10g m)",
                 m->pitch, m->width);
        return fail(field, fl, why, wl, "pitch", msg);
    }
    if (!(m->pitch <= 100.0)) return fail(field, fl, why, wl, "pitch", "must be <= 100 m");
    if (m->start_turn < 1 || m->start_turn > 10000)
        return fail(field, fl, why, wl, "start_turn", "must be an integer from 1 to 10000");
    if (m->benches < 1 || m->benches > 100000)
        return fail(field, fl, why, wl, "benches", "must be an integer from 1 to 100000");
    return DRAGON_OK;
}

double dragon_model_spacing(const dragon_model_t *m, int k)
{
    return (k == 0 ? m->head_length : m->body_length) - 2.0 * m->handle_inset;
}

double dragon_model_bench_length(const dragon_model_t *m, int k)
{
    return k == 0 ? m->head_length : m->body_length;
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
