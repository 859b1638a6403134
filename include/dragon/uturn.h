/* dragon/uturn.h - the U-turn path (docs/design.md §1): pitch-p spiral in, an S-curve
 * of two tangent circular arcs inside the circle of radius R, and the in-spiral
 * reflected through the centre, travelled outward. One C^1 curve parametrised
 * by arc length s, with s = 0 at the entry point; the chain of handles on it,
 * exact speeds, and the largest head speed that keeps every handle under a limit.
 *
 * Geometry (derivation in README "The U-turn"): with theta_A = R / b the entry
 * angle, A = P(theta_A), T the unit direction of motion at A (the exit B = -A
 * has the same T), N the unit normal at A on the centre's side (A . N < 0),
 * arc 1 has centre C1 = A + r1 N, arc 2 has centre C2 = B - r2 N, and the arcs
 * touch when |C1 - C2| = r1 + r2, which gives
 *     r1 + r2 = R sqrt(1 + theta_A^2) / theta_A,    r1 = ratio r2,
 * each arc sweeps alpha = 2 atan(theta_A), and the S-curve's length is
 * (r1 + r2) alpha -- the same for every ratio.
 */
#ifndef DRAGON_UTURN_H
#define DRAGON_UTURN_H
#include "status.h"
#include "model.h"
#include "chain.h"
#include "path.h"
#ifdef __cplusplus
extern "C" {
#endif

/** Pieces of the path, in the order the head travels them (their indices in dragon_uturn_path). */
typedef enum dragon_piece {
    DRAGON_PIECE_IN = 0,   /**< spiral in: P(theta), theta >= theta_A, s <= 0 */
    DRAGON_PIECE_ARC1 = 1, /**< arc 1 (radius r1, clockwise), 0 <= s <= len1 */
    DRAGON_PIECE_ARC2 = 2, /**< arc 2 (radius r2, counter-clockwise), len1 <= s <= length */
    DRAGON_PIECE_OUT = 3   /**< spiral out: -P(theta), theta >= theta_A, s >= length */
} dragon_piece;

typedef struct dragon_uturn_t {
    double pitch, radius, ratio; /**< the inputs (m, m, r1 / r2) */
    double b;                    /**< pitch / (2 pi) */
    double theta_a;              /**< spiral angle of the entry (and, on the out-spiral, of the exit) */
    double s_a;                  /**< spiral arc length from the centre to the entry, S(theta_a) */
    double entry[2], exit[2];    /**< A and B = -A */
    double tangent[2];           /**< unit direction of motion at A and at B */
    double normal[2];            /**< N: unit normal at A towards arc 1's centre */
    double c1[2], c2[2];         /**< arc centres */
    double r1, r2;               /**< arc radii */
    double joint[2];             /**< where the arcs touch */
    double alpha;                /**< angle swept by each arc (rad) */
    double len1, len2, length;   /**< arc lengths r1 alpha, r2 alpha, and their sum */
    double phi1, phi2;           /**< polar angle of A about C1, of the joint about C2 */
    double max_radius;           /**< largest distance of the S-curve from the centre */
    dragon_piece_t pieces[4];    /**< the path's four pieces (dragon/path.h), s = 0 at the entry */
} dragon_uturn_t;

/** The U-turn as a path (dragon/path.h): a view of u's four pieces (valid while u
 *  lives; never dragon_path_free it), the spirals open (s from -inf to +inf). */
dragon_path_t dragon_uturn_path(const dragon_uturn_t *u);

/**
 * Build the path for spiral pitch @p pitch, turning circle @p radius and arc
 * ratio r1 / r2 = @p ratio. Closed forms (above) evaluated in doubles: every
 * field is within a few ulp of its value (the verifier's `uturn` claim proves
 * digits). DRAGON_E_INVAL for non-finite or non-positive inputs, a ratio
 * outside [1e-3, 1e3], or radius / pitch outside [1e-3, 1e6].
 */
dragon_status dragon_uturn_init(double pitch, double radius, double ratio, dragon_uturn_t *u);

/** The piece that holds arc length @p s (joints belong to the later piece). */
dragon_piece dragon_uturn_piece(const dragon_uturn_t *u, double s);

/**
 * Point, unit tangent (direction of increasing s) and signed curvature (positive
 * when turning counter-clockwise) at arc length @p s; any of the outputs may be
 * NULL. On the spiral pieces theta(s) comes from dragon_spiral_theta_of_arclength
 * (|S(theta) - target| <= 64 eps target). DRAGON_E_INVAL for non-finite s.
 */
dragon_status dragon_uturn_eval(const dragon_uturn_t *u, double s, double xy[2], double tan[2], double *curvature);

/**
 * The troupe on the U-turn path with the head at arc length @p s0 moving at the
 * model's head speed: dragon_path_chain on dragon_uturn_path (every handle k+1 the
 * first point behind handle k at distance d_k: closed forms on one piece, the
 * earlier pieces searched in turn).
 * Speeds by the rigid-bench relation v_{k+1} (D . T_{k+1}) = v_k (D . T_k).
 * In @p st: theta[k] holds s_k (arc length along the path), thetadot[k] = ds_k/dt
 * (the path speed), x, y, vx, vy, speed as for the spiral-in; piece[k] and
 * local[k] (the spiral angle on a spiral piece, arc length from the arc's start
 * on an arc). st from dragon_state_alloc(m->benches).
 */
dragon_status dragon_uturn_chain(const dragon_model_t *m, const dragon_uturn_t *u, double s0, dragon_state_t *st);

/** The troupe at time @p t: head at s0 = v t (t = 0: head at the entry point). */
dragon_status dragon_uturn_state_at_time(const dragon_model_t *m, const dragon_uturn_t *u, double t, dragon_state_t *st);

/** Peak of the speed ratio v_k / v_0 over a time window (dragon_uturn_max_ratio). */
typedef struct dragon_maxspeed_t {
    double ratio_lo, ratio_hi; /**< bracket of the largest v_k / v_0 (see below) */
    double speed_lo, speed_hi; /**< limit / ratio_hi, limit / ratio_lo */
    double t_lo, t_hi;         /**< bracket of the instant of the peak (at head speed v) */
    int handle;                /**< the first handle that attains it */
    int handle_last;           /**< the last one (handles on one arc share a speed) */
    int piece;                 /**< the piece that handle is on at the peak */
    int samples;               /**< chain solves used */
} dragon_maxspeed_t;

/**
 * The largest speed ratio max_{t in [t0, t1], k} v_k(t) / v_0 along the U-turn
 * path and the head-speed limit @p limit / that ratio. The window is in time at
 * the model's head speed v (head at s = v t); the ratios depend on the head's
 * position only. Method: a scan every @p step seconds; around each of the twenty
 * best local maxima of the scan a zoom (three rounds of 16 samples, to step/2048,
 * for spikes narrower than the step: a bench nearly across the path on a tight
 * arc), then golden-section maximisation of g(t) = max_k v_k / v_0 (a continuous
 * function) to |t_hi - t_lo| <= 1e-9 s; ratio_lo is a value of g attained at a
 * point of [t_lo, t_hi], ratio_hi adds |g'| (t_hi - t_lo) with |g'| estimated
 * from the scan. A heuristic: a peak narrower than step/2048, or a twenty-first
 * local maximum, could be missed (the audit's max_head_speed claims measure how
 * often); dragon-verify's max_head_speed claim proves the digits. The scan and
 * the zooms run on the machine's cores (C11 threads; the result does not depend
 * on how many).
 */
dragon_status dragon_uturn_max_ratio(const dragon_model_t *m, const dragon_uturn_t *u, double t0, double t1,
                                     double step, double limit, dragon_maxspeed_t *out);

/**
 * The head-speed limit the contest asks for: the largest head speed v such that no
 * handle exceeds @p limit while t runs over [@p t0, @p t1] at that speed (head at
 * s = v t), i.e. v M(v) = limit with M(v) the largest ratio over s in v [t0, t1]
 * (t0 <= 0 <= t1, so the window of positions, and v M(v), grow with v: the answer
 * is unique). dragon_uturn_max_ratio answers at the model's head speed instead;
 * the two agree when the peak lies inside both windows. Method: the fixed point
 * v <- limit / M(v) from the model's head speed (exact once the peak stays inside
 * the window), else bisection of v M(v) - limit. M is dragon_uturn_max_ratio's
 * heuristic scan. t_lo, t_hi: the peak's instant at the model's head speed, as
 * in dragon_maxspeed_t (the head's position there is that at the answer's speed
 * times the answer's instant).
 */
dragon_status dragon_uturn_speed_limit(const dragon_model_t *m, const dragon_uturn_t *u, double t0, double t1,
                                       double step, double limit, dragon_maxspeed_t *out);

/**
 * The same three on any path (dragon/path.h), the head at s = @p s_at_0 + v t:
 * dragon_path_max_ratio, dragon_path_speed_limit and dragon_path_ratio_at (the
 * U-turn's are these on dragon_uturn_path with s_at_0 = 0).
 */
dragon_status dragon_path_max_ratio(const dragon_model_t *m, const dragon_path_t *p, double s_at_0, double t0, double t1,
                                    double step, double limit, dragon_maxspeed_t *out);
dragon_status dragon_path_speed_limit(const dragon_model_t *m, const dragon_path_t *p, double s_at_0, double t0, double t1,
                                      double step, double limit, dragon_maxspeed_t *out);
dragon_status dragon_path_ratio_at(const dragon_model_t *m, const dragon_path_t *p, double s0, dragon_state_t *st, double *ratio,
                                   int *handle);

/** Largest ratio over k of v_k / v_0 at head position s0 (and the first k attaining it to 1e-12, if non-NULL). */
dragon_status dragon_uturn_ratio_at(const dragon_model_t *m, const dragon_uturn_t *u, double s0, dragon_state_t *st,
                                    double *ratio, int *handle);

#ifdef __cplusplus
}
#endif
#endif
