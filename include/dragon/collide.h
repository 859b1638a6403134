/* dragon/collide.h - the smallest bench-to-bench margin and the first collision instant. */
#ifndef DRAGON_COLLIDE_H
#define DRAGON_COLLIDE_H
#include <stdint.h>
#include "status.h"
#include "model.h"
#include "chain.h"
#include "geom.h"
#ifdef __cplusplus
extern "C" {
#endif

/** The smallest margin over all pairs of non-adjacent benches (|k - m| >= 2). */
typedef struct dragon_pair_margin_t {
    double margin;             /**< signed margin (m): > 0 apart, < 0 overlapping */
    int k, m;                  /**< bench indices, k < m (0 = head) */
    dragon_contact_t contact;  /**< corner_of 0 means bench k's corner */
    int pairs_tested;          /**< pairs that passed the broad phase */
} dragon_pair_margin_t;

/**
 * Minimum signed margin over every non-adjacent pair at the state @p st.
 * Broad phase: a pair is skipped only if the distance between the benches'
 * centres exceeds the sum of their circumradii plus @p cutoff, which proves their
 * margin is larger than @p cutoff (no pair that might touch is ever skipped; pass
 * cutoff = INFINITY to test every pair). If every pair is skipped,
 * out->margin = INFINITY and k = m = -1.
 */
dragon_status dragon_state_min_margin(const dragon_model_t *m, const dragon_state_t *st,
                                      double cutoff, dragon_pair_margin_t *out);

/**
 * Every pair of non-adjacent benches that overlaps or touches (signed margin
 * <= 0) at the state @p st, and the smallest margin over all pairs when it is at
 * most @p cutoff (else *min_margin = INFINITY). Broad phase: sort and sweep of
 * the benches' centres along x (pairs farther apart in x than the sum of their
 * circumradii plus the cutoff are never looked at), then the separating-axis
 * lower bound; a pair is skipped only when that bound proves its margin
 * positive and above both the cutoff and the smallest margin found so far, so
 * no overlapping pair and no pair attaining the minimum is ever dropped.
 * @p pairs receives (k, m) with k < m, at most @p max_pairs of them (in
 * *n_pairs, which counts all of them even beyond max_pairs). @p order: a
 * permutation of 0..benches-1 kept by the caller between states of one motion
 * (the sort is then nearly linear), or NULL.
 */
dragon_status dragon_state_contacts(const dragon_model_t *m, const dragon_state_t *st, double cutoff, double *min_margin,
                                    int (*pairs)[2], int max_pairs, int *n_pairs, int *order);

/** The first collision instant, as a bracket. */
typedef struct dragon_collision_t {
    double t_lo, t_hi;        /**< no collision found at t_lo (margin > 0), collision at t_hi */
    double margin_lo, margin_hi; /**< the minimum margins at t_lo and t_hi */
    int k, m;                 /**< colliding pair at t_hi */
    dragon_contact_t contact; /**< the feature pair at t_hi */
    double head_x, head_y, head_theta; /**< handle 0 at t_hi */
    int evaluations;          /**< chain + margin evaluations spent */
    int jump;                 /**< on a path: -1, or the first handle whose place jumps between t_lo and
                                   t_hi (its first point behind switched to a nearer stretch of the path:
                                   the path comes back within a bench of itself), so the "collision" is
                                   the chain's discontinuity, not a contact */
    double jump_from, jump_to; /**< that handle's arc length at t_lo and at t_hi */
} dragon_collision_t;

/**
 * Earliest sign change of the minimum margin on [t_from, t_to], bracketed to
 * width <= @p tol (>= 1e-12).
 * Method: step control on every close pair. At a safe instant each pair of
 * non-adjacent benches within reach gets a step over which it is predicted to
 * keep half its margin: the larger of g / 2L (L bounds how fast the pair can
 * close: the relative speed of their front handles plus |omega| times the
 * reach of each bench) and the root of g + g' h - A h^2 / 2 = g / 2 (g' the
 * rate of its separating-axis bound, A a bound on g'': from the turn rates
 * and speeds for a pair first seen, from the change of its rate since it was
 * last seen otherwise). The step is the least of these, at most twice the
 * last and 1 s, floored at 1e-4 s. Heuristic limit, stated plainly: the
 * speeds and the estimate of g'' change over a step, so a contact much
 * shorter than the steps around it can be missed; `dragon-verify` proves or
 * refutes the answer, and `dragon-verify --audit` measures how often this
 * fails (README "The audit"). Then bisection on the sign of the minimum
 * margin.
 * On the spiral with benches 1..N-1 alike (the same spacing and width), once
 * every handle k >= 2 is past where handle k - 1 was at t_from, only the
 * head's and bench 1's pairs are stepped and compared: any other pair (k, j)
 * is then where (k - 1, j - 1) was earlier in [t_from, t], so the first
 * collision is not among them (tested at each step; see
 * dragon_collide_opts_t.all_pairs). The argument is exact; the steps, bounded by
 * fewer pairs, can be longer, which the audit backs as it does the step rule.
 * With no collision found, margin_lo is then the smallest margin of the pairs
 * searched at the samples.
 * If the troupe already collides at t_from, t_lo = t_hi = t_from.
 * Returns DRAGON_E_NOTFOUND if no collision is found on [t_from, t_to]; then
 * out->t_lo = t_to and out->margin_lo is the smallest margin seen at a sample.
 */
dragon_status dragon_collide_first(const dragon_model_t *m, double t_from, double t_to,
                                   double tol, dragon_collision_t *out);

/** Options of dragon_collide_first_ex. */
typedef struct dragon_collide_opts_t {
    int plain;    /**< nonzero: the step control in its plain form, each pair through every test one
                       after the other (its definition; slower). The same result, bit for bit: the
                       default form lists each row's pairs through the tests with the row's first
                       step, in a batch, then replays them in order with the running step. */
    int all_pairs; /**< nonzero: search every pair throughout. By default, on the spiral with benches
                        1..N-1 alike, once every bench has passed where the one before it was at
                        t_from, only the head's and bench 1's pairs are searched: every other pair
                        then replays what a pair with a smaller first index did earlier in the
                        search (docs/design.md §6). */
    uint64_t steps_hash; /**< out: a hash of every step's length and smallest separation, bit for bit,
                              to compare two runs step by step */
    int steps;    /**< out: the steps taken */
    double front_from; /**< out: the first step at which the search went to the head's and bench 1's
                            pairs only, or NaN */
} dragon_collide_opts_t;

/**
 * dragon_collide_first with options (@p opts may be NULL: the default form).
 */
dragon_status dragon_collide_first_ex(const dragon_model_t *m, double t_from, double t_to, double tol,
                                      dragon_collide_opts_t *opts, dragon_collision_t *out);

#ifdef __cplusplus
}
#endif
#endif
