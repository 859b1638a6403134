/* dragon/chain.h - the chain of handles behind the head, and their exact speeds. */
#ifndef DRAGON_CHAIN_H
#define DRAGON_CHAIN_H
#include "status.h"
#include "model.h"
#ifdef __cplusplus
extern "C" {
#endif

/** The troupe at one instant. Arrays have n_handles = benches + 1 entries. */
typedef struct dragon_state_t {
    int n_handles;
    double t;          /**< time (s) */
    double *theta;     /**< spiral angle of each handle */
    double *thetadot;  /**< dtheta/dt of each handle (negative: moving inward) */
    double *x, *y;     /**< position (m) */
    double *vx, *vy;   /**< velocity (m/s) */
    double *speed;     /**< |velocity| (m/s) */
    double *local;     /**< U-turn states only: parameter on the handle's piece (dragon/uturn.h) */
    int *piece;        /**< U-turn states only: the handle's piece (dragon_piece) */
    int valid;         /**< non-zero once theta holds a solved chain (used as warm start) */
} dragon_state_t;

/** Allocate a state for @p benches benches (NULL on failure). */
dragon_state_t *dragon_state_alloc(int benches);
void dragon_state_free(dragon_state_t *s);

/**
 * The handle behind: phi = theta + delta, delta the unique root in (0, pi] of
 *   f(delta) = |P(theta+delta) - P(theta)|^2 - d^2
 *            = b^2 delta^2 + 4 b^2 theta (theta+delta) sin^2(delta/2) - d^2,
 * which is strictly increasing on [0, pi] (both terms are), so the root there
 * is the *first* root behind theta. Newton steps kept inside a bisection
 * bracket; @p hint_delta (or <= 0 for none) seeds it. Stops after a Newton step
 * below 1e-9 delta (quadratic convergence leaves an error ~1e-18 delta) or when
 * the bracket is 4 ulp wide. Tested: | |P_{k+1} - P_k| - d | <= 1e-12 m.
 * DRAGON_E_DOMAIN when f(pi) <= 0 (the handle would sit more than half a turn
 * behind: only possible within about d / (2 b) of the centre).
 */
dragon_status dragon_chain_link(double b, double theta, double d, double hint_delta, double *delta);

/**
 * Solve the whole chain for handle 0 at @p theta0 moving with @p thetadot0:
 * angles, positions, and speeds by the rigid-bench relation
 *   thetadot_{k+1} = thetadot_k (D . P'(theta_k)) / (D . P'(theta_{k+1})), D = P_{k+1} - P_k,
 * i.e. both handles of a bench share the velocity component along the bench.
 * If st->valid, the previous angles seed the roots (warm start).
 */
dragon_status dragon_chain_solve(const dragon_model_t *m, double theta0, double thetadot0, dragon_state_t *st);

/** The troupe at time @p t: on the spiral the head by dragon_head_theta, then
 *  dragon_chain_solve (theta[k] the spiral angles); on the model's path the head at
 *  arc length path_head + v t, then dragon_path_chain (theta[k] the arc lengths s_k;
 *  DRAGON_E_DOMAIN when the head leaves the path or the tail would need path before
 *  its start). */
dragon_status dragon_state_at_time(const dragon_model_t *m, double t, dragon_state_t *st);

/** The instants the model's motion is defined for, as far as closed forms tell:
 *  on the spiral [0, 0.999 S(theta_start) / v] (the head's approach to the centre;
 *  the chain may leave the model earlier near it), on a path [tmin, (s_end - path_head) / v]
 *  with tmin the instant the head is at arc length chain_length (the least path the
 *  troupe needs behind its head: at a curve it needs more, and the chain says
 *  DRAGON_E_DOMAIN there). Either output may be NULL. */
void dragon_model_time_range(const dragon_model_t *m, double *t0, double *t1);

#ifdef __cplusplus
}
#endif
#endif
