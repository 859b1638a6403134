// pitch_jet.h - two benches at a fixed head angle, over a whole box of pitches,
// in coordinates that move with them: the overlap certificate of a pitch box.
//
// Lemma (the benches' motion in the pitch). Fix the head angle theta_0 (a
// decimal). For every pitch p in the box P = [p_lo, p_hi] the chain is the
// unique sequence theta_{k+1} = theta_k + delta_k with g(theta_k, delta_k; D2) = 0,
// g = delta^2 + 4 theta (theta + delta) sin^2(delta/2) - D2, D2 = (2 pi d / p)^2
// (ball.h). g is smooth and g_delta > 0 on the roots (proven by the interval
// Newton of ball_chain), so by the implicit function theorem each theta_k is a
// C^1 function of p with theta_0' = 0 and
//   theta_{k+1}' = theta_k' (1 - g_theta / g_delta) + D2' / g_delta,  D2' = -2 D2 / p
// (g_D2 = -1). The handles P_k = b theta_k (cos theta_k, sin theta_k), b = p / (2 pi),
// have P_k' = theta_k (cos, sin) / (2 pi) + P'(theta_k) theta_k', and each corner
// is an affine function of its bench's two handles (corners_from), so its
// derivative is the linear part applied to (P_k', P_{k+1}'). Evaluated on the
// box enclosures (Theta_k, X_k, P) these are enclosures of the derivatives at
// every pitch of the box.
//
// Certificate. Let q(p) = q_c + v (p - p_c) with q_c, v exact doubles and p_c the
// box's exact centre. By the mean value theorem, for every p in P each corner
// satisfies C(p) - q(p) in [C(p_c) - q_c] + [C'(P) - v] (P - p_c). If a point z is
// proven inside both rectangles for every choice of corners in those balls
// (exact_decide's OVERLAP), then z + q(p) lies inside both benches at every pitch
// of the box: the two benches overlap throughout. The corners move with the pitch
// by metres per metre of pitch, the overlap region barely -- so the relative
// enclosures stay narrow over boxes hundreds of times wider than the absolute ones.
//
// Second certificate (a corner strictly inside the other bench). If a corner c of
// bench A lies strictly inside bench B at every pitch of the box, the benches'
// interiors meet (points of A near c lie inside B): they overlap. c is strictly
// inside B iff sigma cross(q_e - p_e, c - p_e) > 0 for each of B's four directed
// edges p_e -> q_e (sigma: B's orientation, constant for a rigid bench). Each
// cross product h(p) is enclosed over the box by its mean-value form
// h(p_c) + h'(P) (P - p_c), with h' = cross(U', V) + cross(U, V') from the corners'
// forms (U = q_e - p_e, V = c - p_e). Unlike the corner balls, the cross product
// keeps the correlation of B's corners: a corner that slides along B's edge as
// the pitch changes (head and body 19 do, by tens of metres per metre of pitch)
// changes h only by its motion across the edge -- near the critical pitch the
// boxes this proves are ~100 times wider.
#ifndef DRAGON_VERIFY_PITCH_JET_H
#define DRAGON_VERIFY_PITCH_JET_H
#include <arb.h>
#include <string>
#include "ball.h"
#include "exact.h"

namespace dv {

/// The corners of a bench as a mean-value form in the pitch: for every pitch p of
/// the box, each corner C(p) lies in c0 + c1 (p - pc), with pc the box's exact
/// centre and dev = box - pc (a ball around 0).
struct PitchForm {
    Ball pc, dev;
    Ball c0x[4], c0y[4], c1x[4], c1y[4];
};
/// The forms of the listed benches (the chain is solved as far as they reach),
/// head at theta0 (a ball). False with why when an enclosure fails.
bool pitch_forms(const BallModel &bm, const arb_t pitch, const arb_t theta0, const double *hints, int n_benches,
                 const int *benches, PitchForm *out, std::string &why);

/// The second certificate on the forms of two benches: OVERLAP when some corner of
/// one is proven strictly inside the other at every pitch of the box.
GeoResult corner_inside_over_pitch_box(const PitchForm F[2], int k, int m, slong prec);

/// Benches k and m (|k - m| >= 2) with the head at theta0 (a ball, normally a
/// decimal point) for every pitch of the box `pitch` (a ball; bm holds the model,
/// its pitch is replaced): OVERLAP is a proof that they overlap at every pitch of
/// the box (the sentence names the moving point); anything else proves nothing.
/// hints: the solver's angles at the box's middle pitch (at least max(k, m) + 2).
GeoResult overlap_over_pitch_box(const BallModel &bm, const arb_t pitch, const arb_t theta0, const double *hints, int k,
                                 int m, std::string &why, bool whole_chain = false);

}  // namespace dv
#endif
