/* dragon/model.h - the troupe and spiral parameters (docs/design.md §1) and their checks. */
#ifndef DRAGON_MODEL_H
#define DRAGON_MODEL_H
#include <stddef.h>
#include "status.h"
#ifdef __cplusplus
extern "C" {
#endif

struct dragon_path_t;

/** Model parameters; units m, s. The troupe (benches, their lengths and widths, the
 *  handles' inset) and where it moves: the spiral of `pitch` from `start_turn` when
 *  `path` is NULL, else `path` with the head at `path_head` at t = 0. The arrays and
 *  the path are the caller's (a case file's, say): a model only points at them, and
 *  copies of it share them. */
typedef struct dragon_model_t {
    double pitch;        /**< spiral pitch p (m); b = p / (2 pi) (the spiral only) */
    double head_speed;   /**< constant path speed v of handle 0 (m/s) */
    int start_turn;      /**< handle 0 starts at theta = 2 pi start_turn (the spiral only) */
    int benches;         /**< number of benches N (handles 0..N) */
    double head_length;  /**< bench 0 length (m) */
    double body_length;  /**< length of benches 1..N-2 (m) */
    double width;        /**< bench width (m) */
    double handle_inset; /**< handle distance from the bench end (m) */
    double tail_length;  /**< bench N-1 length (m) (the head's when N = 1) */
    const double *lengths;  /**< NULL, or N bench lengths: they replace head/body/tail_length */
    const double *widths;   /**< NULL, or N bench widths: they replace width */
    const struct dragon_path_t *path; /**< NULL: the spiral; else the path the troupe moves on */
    double path_head;    /**< with a path: the head's arc length from the path's start at t = 0 (m) */
} dragon_model_t;

/** The competition's model: p 0.55, v 1, turn 16, 223 benches, 3.41/2.20/2.20/0.30/0.275, the spiral. */
dragon_model_t dragon_model_default(void);

/**
 * Check every field of @p m. On failure returns DRAGON_E_INVAL, writes the
 * offending field's name (as in the case-file "model" object: "lengths[3]") to
 * @p field and a sentence to @p why (both may be NULL). Rejects NaN/inf,
 * non-positive sizes, absurd magnitudes, an inset of half a length or more, and
 * on the spiral a pitch too small for two turns of benches to fit (pitch <= the
 * widest bench: adjacent turns would overlap everywhere); with a path, a head
 * outside the path or less path behind it than the troupe's length.
 */
dragon_status dragon_model_check(const dragon_model_t *m, char *field, size_t field_len,
                                 char *why, size_t why_len);

/** Handle spacing d_k of bench k: its length less twice the inset. */
double dragon_model_spacing(const dragon_model_t *m, int k);
/** Full length of bench k: lengths[k], else head_length (k = 0), tail_length (k = N - 1), body_length. */
double dragon_model_bench_length(const dragon_model_t *m, int k);
/** Width of bench k: widths[k], else width. */
double dragon_model_bench_width(const dragon_model_t *m, int k);
/** The widest bench, and the longest (m). */
double dragon_model_max_width(const dragon_model_t *m);
double dragon_model_max_length(const dragon_model_t *m);
/** The troupe's length from the head's front handle to the tail's rear handle, along
 *  the chain (the sum of the spacings): the least path it needs behind the head. */
double dragon_model_chain_length(const dragon_model_t *m);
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
