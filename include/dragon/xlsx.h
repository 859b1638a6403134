/* dragon/xlsx.h - the competition's result workbooks (sheets 位置 and 速度). */
#ifndef DRAGON_XLSX_H
#define DRAGON_XLSX_H
#include "status.h"
#include "model.h"
#ifdef __cplusplus
extern "C" {
#endif

/** Contest row label for handle @p k and axis @p axis ('x', 'y' or 0 for speed), UTF-8. */
const char *dragon_xlsx_row_label(int k, int benches, char axis, char *buf, size_t len);

/**
 * Write a workbook with sheets 位置 (rows 龙头x (m), 龙头y (m), 第1节龙身x (m), ...,
 * 龙尾（后）y (m)) and 速度 (rows 龙头 (m/s), ...), one column per instant
 * labelled "<t> s", values rounded to 6 decimals. The states come from
 * dragon_state_at_time for each instant in @p times. Written to "<path>.tmp"
 * and renamed, so no half-written file is left behind.
 */
dragon_status dragon_xlsx_write_trace(const char *path, const dragon_model_t *m,
                                      const double *times, int n_times);

struct dragon_uturn_t;
/** As dragon_xlsx_write_trace, for the troupe on the U-turn path @p u (result4 layout). */
dragon_status dragon_xlsx_write_trace_uturn(const char *path, const dragon_model_t *m, const struct dragon_uturn_t *u,
                                            const double *times, int n_times);
/**
 * Write the contest's snapshot workbook (result2 layout): one sheet, rows 龙头,
 * 第1节龙身, ..., 龙尾（后）, columns 横坐标x (m), 纵坐标y (m), 速度 (m/s), for the
 * troupe at time @p t. Temporary file + rename, as above.
 */
dragon_status dragon_xlsx_write_snapshot(const char *path, const dragon_model_t *m, double t);

#ifdef __cplusplus
}
#endif
#endif
