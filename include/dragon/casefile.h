/* dragon/casefile.h - strict loading of claim files (docs/design.md §3), with the
 * file, line, column and field of the first error. Shared by `dragon --case`
 * and `dragon-verify`, so both read the same model. */
#ifndef DRAGON_CASEFILE_H
#define DRAGON_CASEFILE_H
#include <stddef.h>
#include "status.h"
#include "model.h"
#include "path.h"
#ifdef __cplusplus
extern "C" {
#endif

/** First error wins (as in jansson): where, which field, what is wrong. */
typedef struct dragon_error_t {
    char source[256];  /**< file name */
    int line, column;  /**< 1-based; 0 when unknown (e.g. file cannot be opened) */
    char field[128];   /**< dotted path, e.g. "claim.handles[2].x"; empty for syntax errors */
    char text[320];    /**< what is wrong, in words */
} dragon_error_t;

/** Format as "source:line:col: error: field: text" into @p buf. */
const char *dragon_error_format(const dragon_error_t *e, char *buf, size_t len);

/** A number as written in the file: its exact decimal text is kept, so the
 *  verifier can read it as an exact rational instead of trusting the double. */
typedef struct dragon_number_t {
    int present;
    double value;
    char text[64];
    int line, column;
} dragon_number_t;

typedef enum dragon_claim_kind {
    DRAGON_CLAIM_STATE = 0,
    DRAGON_CLAIM_COLLISION_AT,
    DRAGON_CLAIM_SAFE_UNTIL,
    DRAGON_CLAIM_FIRST_COLLISION,
    DRAGON_CLAIM_MIN_PITCH,
    DRAGON_CLAIM_UTURN,
    DRAGON_CLAIM_MAX_HEAD_SPEED,
    DRAGON_CLAIM_KIND_COUNT
} dragon_claim_kind;

typedef enum dragon_expect {
    DRAGON_EXPECT_NONE = 0, DRAGON_EXPECT_CERTIFIED, DRAGON_EXPECT_REFUTED, DRAGON_EXPECT_UNDECIDED
} dragon_expect;

typedef struct dragon_handle_claim_t {
    int index;
    int line, column;
    dragon_number_t x, y, speed;   /* each optional; at least one present */
} dragon_handle_claim_t;

/** The model as exact decimal texts (defaults filled in): "0.55", "1", ... */
typedef struct dragon_model_text_t {
    dragon_number_t pitch, head_speed, head_length, body_length, width, handle_inset, tail_length;
    dragon_number_t *lengths, *widths;  /**< NULL, or one text per bench (the case's "lengths", "widths") */
} dragon_model_text_t;

/** A path piece's numbers as written (those its kind has; the others absent). */
typedef struct dragon_piece_text_t {
    dragon_number_t length, radius, sweep, pitch, from, to;
    int line, column;  /**< where the piece stands in the file */
} dragon_piece_text_t;

/** The model's "path" as written: the pieces, their texts, the start, heading and head. */
typedef struct dragon_path_text_t {
    int n;                        /**< pieces (0: no path, the spiral) */
    dragon_piece_spec_t *specs;   /**< n specs (doubles, for the solver) */
    dragon_piece_text_t *text;    /**< n exact texts (for the verifier) */
    dragon_number_t start[2], heading, head;
} dragon_path_text_t;

typedef struct dragon_case_t {
    char id[128];
    char source[512];
    dragon_model_t model;           /**< its lengths, widths and path point into this case (see below) */
    dragon_model_text_t model_text;
    dragon_path_text_t path_text;   /**< n == 0 without a path */
    dragon_path_t *path;            /**< the built path (model.path), owned; NULL without one */
    double *lengths, *widths;       /**< owned; model.lengths and model.widths */
    dragon_claim_kind kind;
    int claim_line, claim_column;
    dragon_number_t time, tolerance, pitch, radius, ratio, length, speed, limit, r1, r2;
    dragon_number_t range[2], window[2];
    int has_pair, pair[2];
    int has_collides, collides;
    int uturn_path;                /* state, safe_until: 1 for "path": "uturn" (radius, ratio then set) */
    dragon_number_t from;          /* safe_until on the U-turn: start of the window (default -100 s) */
    int n_handles;
    dragon_handle_claim_t *handles;
    dragon_expect expect;
    /** An atlas point (dragon-verify --atlas --emit): the case's "atlas" object as compact
     * JSON text (manifest, point, values), owned; NULL otherwise. Such a case asks for its
     * claim's value: time, pitch, speed or length may be absent (present == 0). */
    char *atlas;
} dragon_case_t;

const char *dragon_claim_kind_name(dragon_claim_kind k);
const char *dragon_expect_name(dragon_expect e);

/**
 * Parse and validate a claim file (docs/design.md §3: the model -- the troupe, and
 * the spiral or a "path" of pieces -- and one claim). Rejects malformed JSON, duplicate keys,
 * unknown fields, wrong types, missing required fields and out-of-range values
 * (pitch too small for the benches to fit, negative tolerances, ...). On
 * failure returns DRAGON_E_PARSE (or DRAGON_E_IO) and fills @p err; @p c is left
 * zeroed (safe to dragon_case_free). A loaded case owns its path and per-bench
 * lists and its model points at them: shallow copies of the case share them, and
 * only one of the copies may be freed, after the others' last use.
 */
dragon_status dragon_case_load_file(const char *path, dragon_case_t *c, dragon_error_t *err);
dragon_status dragon_case_load_string(const char *text, size_t len, const char *source,
                                      dragon_case_t *c, dragon_error_t *err);
void dragon_case_free(dragon_case_t *c);

#ifdef __cplusplus
}
#endif
#endif
