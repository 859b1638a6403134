/* dragon/path.h - any path as data: lines, circular arcs and Archimedean spirals in
 * the order the head travels them, one curve parametrised by arc length s; the
 * chain of handles on it (every handle the first point behind its leader at
 * distance d_k along the path), exact speeds, and the largest speed ratio.
 *
 * Pieces (docs/design.md §1, "Paths"):
 *  - line: `length` metres straight on, from the current end point and heading;
 *  - arc: a circle of `radius` swept by `sweep` radians (positive: a left turn),
 *    continuing the current end point and heading;
 *  - spiral: the absolute Archimedean spiral rho = pitch theta / (2 pi) about the
 *    origin (mirror: its point reflection through the origin, the U-turn's spiral
 *    out), travelled from theta = `from` to theta = `to` (decreasing: inward). A
 *    first piece that is a spiral sets the start and heading itself; a later one
 *    must meet the current end point within 1e-9 m and its tangent within 1e-9 rad,
 *    and is then moved rigidly by that much (a rotation about its start and a
 *    translation) so that the path continues it exactly: every path is C^1 by
 *    construction, and its pieces keep their own closed forms.
 * Guarantees: positions, tangents and curvatures are the closed forms evaluated in
 * doubles (a few ulp; on spirals theta(s) from dragon_spiral_theta_of_arclength).
 */
#ifndef DRAGON_PATH_H
#define DRAGON_PATH_H
#include <stddef.h>
#include "status.h"
#ifdef __cplusplus
extern "C" {
#endif

struct dragon_model_t;
struct dragon_state_t;

typedef enum dragon_piece_kind { DRAGON_LINE = 0, DRAGON_ARC = 1, DRAGON_SPIRAL = 2 } dragon_piece_kind;

/** A piece as a case file writes it. */
typedef struct dragon_piece_spec_t {
    dragon_piece_kind kind;
    double length;           /**< line: its length (m), > 0 */
    double radius, sweep;    /**< arc: radius (m) > 0 and signed swept angle (rad) != 0, positive = left turn */
    double pitch, from, to;  /**< spiral: pitch (m) > 0; theta from -> to (>= 0, from != to) */
    int mirror;              /**< spiral: 1 for the point reflection through the origin */
} dragon_piece_spec_t;

/** A piece placed on the path (built by dragon_path_build; read-only to callers). */
typedef struct dragon_piece_t {
    dragon_piece_kind kind;
    double s0, s1;            /**< its stretch of arc length; s0 = -INFINITY / s1 = +INFINITY for an open spiral */
    double p0[2], t0[2];      /**< start point and unit tangent (line: its direction) */
    double p1[2], t1[2];      /**< end point and unit tangent (finite pieces) */
    /* arc */
    double c[2], r, psi0, sg; /**< centre, radius, polar angle of the start about the centre, +1 left / -1 right */
    /* spiral: X(s) = Rot(X_spiral(theta(s))) + off, X_spiral = m b theta (cos, sin) */
    double b, th_from, th_to; /**< b = pitch / (2 pi); theta at s0 and at s1 */
    double dir;               /**< +1 when theta grows with s (outward), -1 inward */
    double mirror;            /**< +1, or -1 for the point reflection */
    double th_min, S_min, s_min; /**< the smaller theta of the two ends, S there, and its s: S(theta(s)) = S_min + dir (s - s_min) */
    double rot[2], off[2];    /**< the rigid move (cos, sin of its angle; translation): (1, 0), (0, 0) but for snapped spirals */
} dragon_piece_t;

typedef struct dragon_path_t {
    int n;                    /**< pieces */
    dragon_piece_t *pieces;   /**< owned (dragon_path_free) */
    double start[2], heading; /**< where the path starts and its direction there (rad) */
    double s_begin, s_end;    /**< its arc-length range (0 and the total length for a built path) */
} dragon_path_t;

/** At most this many pieces. */
#define DRAGON_PATH_MAX_PIECES 100000

/** NULL when the piece's numbers are in range; otherwise the offending field's name
 *  ("length", "radius", "sweep", "pitch", "from", "to") and a sentence in @p why. */
const char *dragon_piece_spec_check(const dragon_piece_spec_t *sp, char *why, size_t len);

/**
 * Build a path from @p n pieces, starting at @p start with heading @p heading
 * (rad; both ignored when the first piece is a spiral). On failure returns
 * DRAGON_E_INVAL, @p bad (may be NULL) the index of the offending piece (-1 for
 * the whole path) and @p why a sentence ("does not join: 3.2e-05 m and 0 rad
 * from the end of piece 2 (at most 1e-9)"); @p p is then empty.
 */
dragon_status dragon_path_build(const dragon_piece_spec_t *specs, int n, const double start[2], double heading,
                                dragon_path_t *p, int *bad, char *why, size_t len);
/** Free the pieces (safe on an empty or zeroed path). */
void dragon_path_free(dragon_path_t *p);
/** A deep copy (DRAGON_E_NOMEM on failure). */
dragon_status dragon_path_copy(dragon_path_t *dst, const dragon_path_t *src);

/** The piece that holds arc length @p s (joints belong to the later piece; clamped to the first and last). */
int dragon_path_piece_at(const dragon_path_t *p, double s);

/**
 * Point, unit tangent (direction of increasing s) and signed curvature (positive
 * turning left) at arc length @p s, with the piece and the local parameter (theta
 * on a spiral, the arc length from the piece's start on a line or an arc); any
 * output may be NULL. DRAGON_E_DOMAIN outside [s_begin, s_end].
 */
dragon_status dragon_path_eval(const dragon_path_t *p, double s, double xy[2], double tan[2], double *curvature,
                               int *piece, double *local);

/**
 * The troupe with the head at arc length @p s0, moving at the model's head speed.
 * Every handle k+1 is the first point behind handle k (the largest s < s_k) at
 * distance d_k: on the leader's own piece in closed form (a line: s_k - d; an arc:
 * s_k - 2 r asin(d / 2r); a spiral inward: the spiral link of dragon_chain_link,
 * outward: the same chord equation solved behind), otherwise on the earlier pieces
 * in turn, each searched from its end for its last point at distance d (a line or
 * an arc in closed form, a spiral by a scan in steps of d/8 of path and Newton in
 * the bracket: a double crossing inside one step would be missed, and
 * dragon-verify rules that out when it proves a state). Speeds by the rigid-bench
 * relation v_{k+1} (D . T_{k+1}) = v_k (D . T_k). In @p st: theta[k] holds s_k,
 * thetadot[k] = ds_k/dt, x, y, vx, vy, speed; piece[k] and local[k].
 * DRAGON_E_DOMAIN when the head is outside the path or a handle would need path
 * before its start ("outside the model").
 */
dragon_status dragon_path_chain(const struct dragon_model_t *m, const dragon_path_t *p, double s0, struct dragon_state_t *st);

/**
 * The chain with the head on piece @p piece at local parameter @p local (theta on a
 * spiral, else the arc length from the piece's start), at arc length @p s0, moving
 * at @p v0 (m/s along the path): what dragon_path_chain does after locating the
 * head. With @p spiral_angles (a path of spiral pieces: the spiral model), theta[k]
 * holds each handle's spiral angle and thetadot[k] its rate, else the arc lengths
 * and their rates as in dragon_path_chain.
 */
dragon_status dragon_path_chain_from(const struct dragon_model_t *m, const dragon_path_t *p, int piece, double local, double s0,
                                     double v0, int spiral_angles, struct dragon_state_t *st);

/** The spiral model as a piece: the inward spiral of constant @p b open outward, theta
 *  from +infinity down to 0 at s = -S(theta), so s in (-infinity, 0]. */
void dragon_path_spiral_piece(double b, dragon_piece_t *q);

/** Sample the path for drawing: at most @p max points (x, y) spread over each piece
 *  by its turning (at least 2 per piece), returned in @p xy (2 per point); the index of
 *  each piece's first point in @p first (n + 1 entries, may be NULL). Returns the count. */
int dragon_path_sample(const dragon_path_t *p, double *xy, int max, int *first);

#ifdef __cplusplus
}
#endif
#endif
