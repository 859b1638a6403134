// fast.h - the double level of the two-level arithmetic: the spiral chain, its
// corners and their mean-value forms in outward-rounded double intervals.
//
// Guarantee: every interval this module returns contains the true value for every
// parameter of the box it was given (head angles [lo, hi], and the model's pitch
// box), exactly as the Arb enclosures of ball.h do; it only has fewer digits (about
// 15 instead of 38). A box the double level cannot decide goes to Arb (boxes.cpp),
// so a verdict never rests on fewer digits than it needs; it never rests on a double
// either:
// - + - * / sqrt are CGAL::Interval_nt<false> (exact-rounded outward) under a
//   CGAL::Protect_FPU_rounding<true> guard, which sets the rounding mode upward for
//   the whole evaluation and restores it (no hand-rolled rounding modes). The
//   library is compiled with -frounding-math (CGAL's CMake target), so the compiler
//   folds no floating-point expression under the wrong mode.
// - sin and cos are not libm's (glibc documents its errors only as measured): they
//   are Taylor polynomials evaluated in that interval arithmetic after an interval
//   argument reduction by pi/2 = P1 + [P2] (P1 a 33-bit double, so k P1 is exact;
//   [P2] encloses the rest), plus the Lagrange remainder |r|^(M+1)/(M+1)!, the
//   coefficients and remainders enclosed once in Arb at 128 bits and rounded outward.
// - No libm call, and no double computed outside the interval arithmetic, is part of
//   an enclosure: the solver's doubles are only Newton's starting points, and the
//   midpoints of boxes are exact doubles inside them.
// Tested against Arb on 100k random arguments, links and boxes (tests/test_fast.cpp),
// and the same level with round-to-nearest in place of the guard (the mutation
// mutate_rounding) is caught by that test.
#ifndef DRAGON_VERIFY_FAST_H
#define DRAGON_VERIFY_FAST_H
#include <string>
#include <vector>
#include "ball.h"
#include "boxes.h"

namespace dv {
namespace fast {

/// A closed interval of doubles [lo, hi] (plain data: no CGAL in this header).
struct Iv { double lo, hi; };
/// A ball's ends as doubles rounded outward (ball_lo, ball_hi): the interval holds it.
Iv iv_of(const arb_t b);
/// A ball holding the interval (its ends are exact dyadics; arb_set_interval_arf rounds
/// the radius outward at prec bits).
void ball_of(arb_t out, const Iv &v, slong prec);

/// The model's lengths as double intervals, rounded outward from its balls.
struct Model {
    bool ok = false;  ///< false when a length is not finite or the model is not the spiral
    int N = 0;
    Iv b, pi, inset;
    std::vector<int> cls;
    std::vector<Iv> d, D2, halfw;  ///< per class
};
Model model_from(const BallModel &m);
/// The same troupe on a spiral of its own b (a path's piece): b, and (d / b)^2 from it.
Model model_from(const BallModel &m, const arb_t b);

/// Whether the sweeps, the state claims and the workbook cells use the double level
/// (default true; dragon-verify --arb-only turns it off, for comparison).
extern bool enabled;

/// Tests only: a wrongly rounded double level (round-to-nearest instead of upward),
/// which tests/test_fast.cpp must catch. Never set outside that test.
extern bool mutate_rounding;

/// The troupe over head angles [lo, hi] (exact doubles, lo <= hi): corner intervals
/// (civ) and mean-value forms (mv) of benches 0 .. upto-1 (every bench when upto <
/// 0; civ and mv have that many entries). hints: the solver's angles (size N+1), starting points only. False, with
/// why, when an enclosure cannot be proven at this level (then ask Arb).
/// first: the chain starts at handle `first` (its angle in [lo, hi]) and encloses
/// benches first .. N-1, civ[j] and mv[j] being bench first + j's (hints[j] is handle
/// first + j's angle; upto counts from there).
/// theta (optional): the enclosures of the handles' angles, handles first .. first + benches
/// (theta[j] for handle first + j), from the same chain.
bool chain_corners(const Model &m, double lo, double hi, const double *hints, int upto, std::vector<CornerIv> &civ,
                   std::vector<CornerMV> &mv, std::string &why, int first = 0, std::vector<Iv> *theta = nullptr);

/// The largest radius of the corners of benches 0 and 1 (f0, f1: enclosures of their
/// corners), rounded upward: benches 0 and 1, the convex hulls of their corners, lie in
/// the disc of that radius. +inf when an enclosure is not finite.
double front_radius(const CornerIv &f0, const CornerIv &f1);

/// The reach of the front (boxes.cpp's time shift): true only if every bench j >= J
/// (J <= j <= N - 1) is proven disjoint from the disc of radius rho (front_radius) for
/// every configuration of the box, given thJ (an enclosure of handle J's angle). Why it
/// holds, with nothing of benches J .. N - 1 computed: the handles' angles increase
/// along the chain (each link's root lies in (0, pi), the model's definition), so
/// handles j and j + 1 of bench j lie at radius at least R = b inf thJ; the segment
/// between two points at radius >= R, d apart, keeps sqrt(R^2 - d^2 / 4) from the
/// centre; bench j's rectangle lies within e = sqrt(inset^2 + halfw^2) of that segment.
/// So sqrt(R^2 - d^2 / 4) - e > rho, for bench j's own class, keeps them apart. All of
/// it in the outward-rounded interval arithmetic. The chain exists beyond J too: the
/// test needs d < 2R <= 2 b theta_j, and then the link equation at delta = pi,
/// b^2 pi^2 + 4 b^2 theta_j (theta_j + pi) - d^2, is positive, so each link has its root
/// in (0, pi).
bool beyond_front(const Model &m, double rho, Iv thJ, int J);

/// The signed speed ratios R = ds / ds0 of handles first .. N on an inward spiral
/// (R[j] for handle first + j), from R[0] in R0 (handle first's, every head position
/// of the box) by R_{k+1} = R_k rho_k, rho_k = phi'_k sqrt((1 + theta_{k+1}^2) /
/// (1 + theta_k^2)) (the implicit function theorem on the spiral link: links.cpp's
/// spiral_link_rho), each factor proven positive. Handle first's angle in [lo, hi].
bool chain_ratios(const Model &m, double lo, double hi, const double *hints, int first, Iv R0, std::vector<Iv> &R,
                  std::string &why);

/// The same chain's handle angles and positions (false as above), and when R is given,
/// from the same chain, every handle's speed ratio as chain_ratios gives it from
/// R_0 = 1 (upto < 0 only); state claims (claims_state.cpp fast_state) use both.
bool chain_handles(const Model &m, double lo, double hi, const double *hints, int upto, std::vector<Iv> &theta,
                   std::vector<Iv> &x, std::vector<Iv> &y, std::string &why, std::vector<Iv> *R = nullptr);

/// pitch_jet.h's pitch_forms at this level: the corners of the listed benches at the
/// exact centre pitch (c0, from mc, the model at that pitch) and their derivatives in
/// the pitch over the box (c1, from mb, the model over the pitch box `pitch`), the head
/// at every angle of theta0. Every corner C(p) then lies in c0 + c1 (p - pc).
struct PitchFormIv { Iv c0x[4], c0y[4], c1x[4], c1y[4]; };
bool pitch_forms(const Model &mc, const Model &mb, Iv pitch, Iv theta0, const double *hints, int n_benches,
                 const int *benches, PitchFormIv *out, std::string &why);

/// Enclosures of sin x and cos x for every x in [lo, hi] (for tests).
void sin_cos(double lo, double hi, Iv &s, Iv &c);

/// delta = theta_{k+1} - theta_k over theta_k in Th, D2 in [D2]: the root in (0, pi)
/// of the spiral link (ball.h's spiral_link_delta, at this level; for tests).
bool link_delta(const Model &m, Iv Th, Iv D2, double hint, Iv &X, std::string &why);

}  // namespace fast
}  // namespace dv
#endif
