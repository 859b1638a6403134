/* dragon/pitch.h - the minimum spiral pitch that lets the head reach the U-turn circle. */
#ifndef DRAGON_PITCH_H
#define DRAGON_PITCH_H
#include "status.h"
#include "model.h"
#include "collide.h"
#ifdef __cplusplus
extern "C" {
#endif

#define DRAGON_PITCH_MAX_FLIPS 16

/** Feasibility of one pitch: the approach from t = 0 until the head reaches radius R. */
typedef struct dragon_feasibility_t {
    int feasible;           /**< 1: no collision found up to and including t_R */
    double t_reach;         /**< instant the head reaches radius R */
    dragon_collision_t hit; /**< when infeasible: the first collision found */
    double head_radius;     /**< when infeasible: handle 0's radius at hit.t_hi */
} dragon_feasibility_t;

/** Feasibility of pitch m->pitch for radius @p R (collision search to width @p tol_t). */
dragon_status dragon_pitch_feasible(const dragon_model_t *m, double R, double tol_t,
                                    dragon_feasibility_t *out);

typedef struct dragon_pitch_result_t {
    double pitch_lo, pitch_hi;   /**< pitch_lo infeasible, pitch_hi feasible, width <= tol */
    int k, m;                    /**< colliding pair at pitch_lo */
    dragon_contact_t contact;
    double head_radius;          /**< head radius at that collision */
    double t_collision;          /**< its instant (bracket upper end) */
    int n_scan;                  /**< scan samples */
    int n_flips;                 /**< feasibility changes seen along the scan */
    double flips[DRAGON_PITCH_MAX_FLIPS]; /**< pitch where the scan flipped (midpoint of the samples) */
    int nonmonotone;             /**< 1 if more than one flip: feasibility is not monotone */
    int lo_feasible;             /**< 1 if range[0] itself is feasible (then no bracket) */
} dragon_pitch_result_t;

/**
 * The least pitch at which the question has an answer for radius @p R: below it
 * the head starts inside the circle (its start radius is pitch x start_turn), so
 * it never comes in to radius R. The smallest double p >= R / start_turn for
 * which the head starts on or outside the circle in dragon_head_time_at_radius's
 * arithmetic (at p itself the head is on the circle at t = 0). The bench width
 * is a separate bound (pitch > width). NaN for R <= 0 or an invalid model.
 */
double dragon_pitch_domain_lo(const dragon_model_t *m, double R);

/**
 * Least feasible pitch in [@p lo, @p hi]: scan with @p n_scan uniform samples
 * (>= 2), recording every change of feasibility (non-monotonicity is reported,
 * never assumed away), take the lowest infeasible->feasible change, and narrow
 * it to width <= @p tol. The samples are independent runs, spread over the
 * machine's cores (C11 threads; the result does not depend on how many). The
 * narrowing: Brent's method on the smallest margin, over the approach, of the
 * pair that collides at the infeasible end (a continuous function of the pitch
 * that crosses zero where that pair starts to collide), handed to the next pair
 * when another one collides first; the bracket's ends are always decided by
 * dragon_pitch_feasible runs of the whole troupe, and bisection finishes what
 * the pair margins do not. The bracket is only as good as the scan: a feasible
 * island narrower than the scan step below the reported bracket is not seen.
 * DRAGON_E_NOTFOUND if no sample in the range is feasible; DRAGON_E_INVAL if
 * @p lo is below dragon_pitch_domain_lo (the head would start inside the circle).
 */
dragon_status dragon_pitch_min(const dragon_model_t *m, double R, double lo, double hi,
                               int n_scan, double tol, dragon_pitch_result_t *out);

#ifdef __cplusplus
}
#endif
#endif
