/* xlsx.c - the competition's result workbooks, written atomically. */
#include "dragon/xlsx.h"
#include "dragon/output.h"
#include "dragon/chain.h"
#include "dragon/uturn.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <xlsxwriter.h>

static const char *handle_name(int k, int benches, char *buf, size_t len)
{
    if (k == 0) snprintf(buf, len, "龙头");
    else if (k == benches) snprintf(buf, len, "龙尾（后）");
    else if (k == benches - 1) snprintf(buf, len, "龙尾");
    else snprintf(buf, len, "第%d节龙身", k);
    return buf;
}

const char *dragon_xlsx_row_label(int k, int benches, char axis, char *buf, size_t len)
{
    char name[64];
    handle_name(k, benches, name, sizeof name);
    /* exactly as the contest's templates: speed rows of the body sections and the
     * tail have two spaces before the unit, the head and the tail (rear) one */
    if (axis) snprintf(buf, len, "%s%c (m)", name, axis);
    else snprintf(buf, len, "%s%s(m/s)", name, (k == 0 || k == benches) ? " " : "  ");
    return buf;
}

/* The double nearest the 6-decimal rounding of v (round(v*1e6)/1e6 is not:
   it gives 8.800000000000001 for 8.8). */
static double round6(double v)
{
    char buf[64];
    snprintf(buf, sizeof buf, "%.6f", v);
    double r = strtod(buf, NULL);
    return r == 0.0 ? 0.0 : r; /* no "-0.000000" */
}

/* workbooks are written to the output's temporary and committed (dragon/output.h) */
static dragon_status finish(lxw_workbook *wb, dragon_output_t *out)
{
    lxw_error e = workbook_close(wb);
    if (e != LXW_NO_ERROR) { dragon_output_abort(out); return DRAGON_E_IO; }
    return dragon_output_commit(out, NULL, 0);
}

static dragon_status write_trace(const char *path, const dragon_model_t *m, const dragon_uturn_t *u,
                                 const double *times, int n_times)
{
    if (!path || !m || !times || n_times < 1 || n_times > 16000) return DRAGON_E_INVAL;
    int N = m->benches;
    dragon_state_t *st = dragon_state_alloc(N);
    double *val = malloc(sizeof(double) * (size_t)(N + 1) * 3 * (size_t)n_times);
    if (!st || !val) { dragon_state_free(st); free(val); return DRAGON_E_NOMEM; }
    dragon_status s = DRAGON_OK;
    for (int j = 0; j < n_times && s == DRAGON_OK; ++j) {
        s = u ? dragon_uturn_state_at_time(m, u, times[j], st) : dragon_state_at_time(m, times[j], st);
        for (int k = 0; k <= N && s == DRAGON_OK; ++k) {
            size_t base = ((size_t)j * (size_t)(N + 1) + (size_t)k) * 3;
            val[base] = st->x[k];
            val[base + 1] = st->y[k];
            val[base + 2] = st->speed[k];
        }
    }
    dragon_state_free(st);
    if (s != DRAGON_OK) { free(val); return s; }
    dragon_output_t out;
    if (dragon_output_open(&out, path, NULL, 0) != DRAGON_OK) { free(val); return DRAGON_E_IO; }
    lxw_workbook *wb = workbook_new(out.tmp);
    if (!wb) { free(val); dragon_output_abort(&out); return DRAGON_E_IO; }
    lxw_format *num = workbook_add_format(wb);
    format_set_num_format(num, "0.000000");
    lxw_worksheet *pos = workbook_add_worksheet(wb, "位置");
    lxw_worksheet *spd = workbook_add_worksheet(wb, "速度");
    char buf[96];
    for (int j = 0; j < n_times; ++j) {
        snprintf(buf, sizeof buf, "%.10g s", times[j]);
        worksheet_write_string(pos, 0, (lxw_col_t)(j + 1), buf, NULL);
        worksheet_write_string(spd, 0, (lxw_col_t)(j + 1), buf, NULL);
    }
    for (int k = 0; k <= N; ++k) {
        worksheet_write_string(pos, (lxw_row_t)(2 * k + 1), 0, dragon_xlsx_row_label(k, N, 'x', buf, sizeof buf), NULL);
        worksheet_write_string(pos, (lxw_row_t)(2 * k + 2), 0, dragon_xlsx_row_label(k, N, 'y', buf, sizeof buf), NULL);
        worksheet_write_string(spd, (lxw_row_t)(k + 1), 0, dragon_xlsx_row_label(k, N, 0, buf, sizeof buf), NULL);
        for (int j = 0; j < n_times; ++j) {
            size_t base = ((size_t)j * (size_t)(N + 1) + (size_t)k) * 3;
            worksheet_write_number(pos, (lxw_row_t)(2 * k + 1), (lxw_col_t)(j + 1), round6(val[base]), num);
            worksheet_write_number(pos, (lxw_row_t)(2 * k + 2), (lxw_col_t)(j + 1), round6(val[base + 1]), num);
            worksheet_write_number(spd, (lxw_row_t)(k + 1), (lxw_col_t)(j + 1), round6(val[base + 2]), num);
        }
    }
    free(val);
    return finish(wb, &out);
}

dragon_status dragon_xlsx_write_trace(const char *path, const dragon_model_t *m, const double *times, int n_times)
{
    return write_trace(path, m, NULL, times, n_times);
}

dragon_status dragon_xlsx_write_trace_uturn(const char *path, const dragon_model_t *m, const dragon_uturn_t *u,
                                            const double *times, int n_times)
{
    if (!u) return DRAGON_E_INVAL;
    return write_trace(path, m, u, times, n_times);
}

dragon_status dragon_xlsx_write_snapshot(const char *path, const dragon_model_t *m, double t)
{
    if (!path || !m || !isfinite(t)) return DRAGON_E_INVAL;
    int N = m->benches;
    dragon_state_t *st = dragon_state_alloc(N);
    if (!st) return DRAGON_E_NOMEM;
    dragon_status s = dragon_state_at_time(m, t, st);
    if (s != DRAGON_OK) { dragon_state_free(st); return s; }
    dragon_output_t out;
    if (dragon_output_open(&out, path, NULL, 0) != DRAGON_OK) { dragon_state_free(st); return DRAGON_E_IO; }
    lxw_workbook *wb = workbook_new(out.tmp);
    if (!wb) { dragon_state_free(st); dragon_output_abort(&out); return DRAGON_E_IO; }
    lxw_format *num = workbook_add_format(wb);
    format_set_num_format(num, "0.000000");
    lxw_worksheet *ws = workbook_add_worksheet(wb, NULL);
    worksheet_write_string(ws, 0, 1, "横坐标x (m)", NULL);
    worksheet_write_string(ws, 0, 2, "纵坐标y (m)", NULL);
    worksheet_write_string(ws, 0, 3, "速度 (m/s)", NULL);
    char name[64];
    for (int k = 0; k <= N; ++k) {
        worksheet_write_string(ws, (lxw_row_t)(k + 1), 0, handle_name(k, N, name, sizeof name), NULL);
        worksheet_write_number(ws, (lxw_row_t)(k + 1), 1, round6(st->x[k]), num);
        worksheet_write_number(ws, (lxw_row_t)(k + 1), 2, round6(st->y[k]), num);
        worksheet_write_number(ws, (lxw_row_t)(k + 1), 3, round6(st->speed[k]), num);
    }
    dragon_state_free(st);
    return finish(wb, &out);
}
