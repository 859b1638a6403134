/* dragon/model.h - the troupe and spiral parameters (docs/design.md §1) and their checks. */
#ifndef DRAGON_MODEL_H
#define DRAGON_MODEL_H
#include <stddef.h>
#include "status.h"
#ifdef __cplusplus
extern "C" {
#endif

/** Model parameters; units m, s. */
typedef struct dragon_model_t {
    double pitch;        /**< spiral pitch p (m); b = p / (2 pi) */
    double head_speed;   /**< constant path speed v of handle 0 (m/s) */
    int start_turn;      /**< handle 0 starts at theta = 2 pi start_turn */
    int benches;         /**< number of benches N (handles 0..N) */
    double head_length;  /**< bench 0 length (m) */
    double body_length;  /**< length of benches 1..N-1 (m) */
    double width;        /**< bench width (m) */
    double handle_inset; /**< handle distance from the bench end (m) */
} dragon_model_t;

/** The competition's model: p 0.55, v 1, turn 16, 223 benches, 3.41/2.20/0.30/0.275. */
dragon_model_t dragon_model_default(void);

/**
 * Check every field of @p m. On failure returns DRAGON_E_INVAL, writes the
 * offending field's name (as in the case-file "model" object) to @p field and a
 * sentence to @p why (both may be NULL). Rejects NaN/inf, non-positive sizes,
 * absurd magnitudes, and a pitch too small for two turns of benches to fit
 * (pitch <= width: adjacent turns would overlap everywhere).
 */
dragon_status dragon_model_check(const dragon_model_t *m, char *field, size_t field_len,
                                 char *why, size_t why_len);

/** Handle spacing d_k of bench k: head_length - 2 inset for k == 0, else body_length - 2 inset. */
double dragon_model_spacing(const dragon_model_t *m, int k);
/** Full length of bench k. */
double dragon_model_bench_length(const dragon_model_t *m, int k);
/** Spiral constant b = pitch / (2 pi). */
double dragon_model_b(const dragon_model_t *m);
/** theta of handle 0 at t = 0: 2 pi start_turn. */
double dragon_model_theta_start(const dragon_model_t *m);

/**
 * Competition label of handle @p k of a troupe of @p benches benches:
 * "head", "body 1" .. "body N-2", "tail", "tail (rear)". Writes into @p buf.
 */
const char *dragon_handle_label(int k, int benches, char *buf, size_t len);
/** Label of bench @p k ("head", "body k", "tail"). */
const char *dragon_bench_label(int k, int benches, char *buf, size_t len);

#ifdef __cplusplus
}
#endif
#endif
