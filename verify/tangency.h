// tangency.h - the local extremum lemma: two benches that pass each other at a
// clearance that vanishes quadratically (a tangency) or linearly (a crossing),
// decided on a whole interval of the head angle without bisecting down to the
// clearance.
//
// Setting. On the spiral every handle is a function of the head angle s = theta_0
// (ball.h). Over a box S = [lo, hi] of head angles, take bench A (corners c_i) and
// bench B with a directed edge p -> q (two consecutive corners of B). Let sigma be
// B's orientation (+1 when its corners run counter-clockwise) and
//     f_i(s) = -sigma cross(q - p, c_i - p)   (cross(u, v) = u_x v_y - u_y v_x),
// |q - p| times the signed distance of A's corner c_i outside the line of that
// edge. B lies in the closed half-plane f <= 0 of its own edge line (a convex
// polygon lies on its inner side of each edge), so
//     f_i(s) > 0 for i = 0..3 and every s in S  ==>  A and B are disjoint on S.
// That is the whole proof; what follows is how f_i > 0 is established when the
// clearance is far below the enclosures' width.
//
// Jets. Every quantity is carried as (v, d, dd): enclosures of its value and of
// its first and second derivatives in s, valid at every s of the box the chain
// was solved for. The chain's link theta_{j+1} = theta_j + delta_j with
// g(theta_j, delta_j) = 0, g = delta^2 + 4 theta (theta + delta) sin^2(delta/2) - D2,
// has g_delta > 0 on the proven roots (ball.h), so by the implicit function
// theorem delta_j is C^2 in s and, differentiating g(theta(s), delta(s)) = 0 twice,
//     delta'  = -g_t theta' / g_d,
//     delta'' = -(g_tt theta'^2 + 2 g_td theta' delta' + g_dd delta'^2 + g_t theta'') / g_d,
// with g_t = 4 (2 theta + delta) S2, g_d = 2 delta + 4 theta S2 + 2 theta (theta + delta) sin delta,
// g_tt = 8 S2, g_td = 4 S2 + 2 (2 theta + delta) sin delta,
// g_dd = 2 + 4 theta sin delta + 2 theta (theta + delta) cos delta, S2 = sin^2(delta/2).
// Evaluated on the box enclosures (Theta_j, Delta_j) these enclose the true
// derivatives at every s of the box. Handles P = b theta (cos theta, sin theta) follow
// by the chain rule; corners are a linear map of a bench's two handles (ball.h,
// corners_from), so their jets are that map applied to the handles' jets; f is a
// polynomial in the corners (product rule).
//
// Lemma (second-order lower bound). Let m be a point of S, F0 and F1 enclosures
// of f(m) and f'(m) (from a chain solved at the single point m: tight), and
// c <= f''(xi)/2 for every xi in S (from the box jets). For s = m + h in S,
// Taylor's theorem gives f(s) = f(m) + f'(m) h + f''(xi) h^2 / 2 >= f(m) + f'(m) h + c h^2
// =: phi(h). The minimum of phi over H = S - m is at an end of H or, when c > 0,
// at h* = -f'(m) / (2c) where phi = f(m) - f'(m)^2 / (4c); so
//     min_S f >= min( lower(phi(H_lo)), lower(phi(H_hi)), lower(F0 - F1^2/(4c)) )
// with the last term included only when c > 0 and the ball -F1/(2c) meets H.
// This covers both shapes the issue names:
//   - a tangency (f'' > 0, the minimiser inside S): m is put at the minimiser by
//     Newton on f' (a choice, not a hypothesis: any m is sound), where f'(m) is
//     tiny and the bound is f(m) - O(f'(m)^2): the clearance to ~1e-15 of itself;
//   - a crossing (f' of one sign on S): m at the end where f is least and the bound
//     is about f there.
// When neither holds -- the clearance is a corner against a corner, two features
// trade places inside S, or f really reaches 0 -- the bound is not positive and the
// lemma answers that it cannot decide; it never guesses. Every other corner of A
// gets the same bound (and its plain enclosure); a pair is proven only when all
// four are positive.
#ifndef DRAGON_VERIFY_TANGENCY_H
#define DRAGON_VERIFY_TANGENCY_H
#include <arb.h>
#include <string>
#include <vector>
#include "ball.h"

namespace dv {

/// A second-order jet in one parameter: enclosures of the value and the first two
/// derivatives, at every point of the box it was computed for.
struct Jet {
    Ball v, d, dd;
};
/// The four corners (FR, FL, RL, RR) of one bench as jets.
struct BenchJets {
    Jet x[4], y[4];
};

/// Jets in the head angle of handles 0..K (benches 0..K-1) of the spiral chain st,
/// solved by ball_chain for a box (or a point) of head angles. False with why when
/// a derivative enclosure is not finite (g_d not proven positive).
bool chain_jets(const BallModel &m, const BallState &st, int K, std::vector<Jet> &hx, std::vector<Jet> &hy,
                std::string &why);
/// The corner jets of bench k from the handle jets.
void bench_jets(const BallModel &m, const std::vector<Jet> &hx, const std::vector<Jet> &hy, int k, BenchJets &out);

/// The lemma's bound: a lower bound (out, exact) of f over S = m + [hlo, hhi] from
/// F0 ⊇ f(m), F1 ⊇ f'(m) and F2 ⊇ f''(S). m must be a point of S (hlo <= 0 <= hhi,
/// checked: Taylor's xi lies between m and s). False when that fails or an input
/// is not finite.
bool taylor_lower_bound(arf_t out, const arb_t F0, const arb_t F1, const arb_t F2, const arb_t hlo, const arb_t hhi,
                        slong prec);

/// The outcome of the lemma for one pair over one box.
struct EdgeLemma {
    bool separated = false;
    int owner = -1;   ///< which bench (0 = A, 1 = B) owns the separating edge
    int edge = -1;    ///< its index: the edge from corner edge to corner edge+1
    int corner = -1;  ///< the other bench's closest corner
    double gap = 0;   ///< the proven lower bound of that corner's f (rounded down)
    std::string why;  ///< when not separated: what failed
    /// Where the bound was expanded (a point of the box), and whether f < 0 is
    /// proven there for the closest corner: then the benches may overlap at that
    /// very head angle, and the caller can try to prove it (a hint, not a proof).
    double point = 0;
    bool negative_at_point = false;
};

/// The lemma on given jets: box[q] hold bench q's corner jets over S, point[q] at
/// the single point m; h = [hlo, hhi] = S - m. Tries the edge (owner, edge): all
/// four corners of the other bench must get a positive bound.
EdgeLemma separate_by_edge(const BenchJets box[2], const BenchJets point[2], const arb_t hlo, const arb_t hhi, int owner,
                           int edge, slong prec);

/// Which edge to try and where to put m: from the point jets at a trial point
/// (midpoints only, a choice -- never trusted), the edge whose worst corner is
/// farthest outside, and the closest corner. Also names a corner-against-corner
/// configuration (the closest corner's foot lies off the edge).
struct EdgeChoice {
    int owner = -1, edge = -1, corner = -1;
    bool corner_corner = false;
    double f = 0, df = 0, ddf = 0;  ///< that corner's f, f', f'' at the trial point (midpoints)
};
EdgeChoice choose_edge(const BenchJets point[2]);
/// f, f', f'' of corner i of the non-owner against edge e of the owner (jets).
void edge_function(const BenchJets J[2], int owner, int edge, int corner, Jet &f, slong prec);

/// The lemma on the spiral: benches k and mm (|k - mm| >= 2) with the head angle in
/// [lo, hi] (exact doubles). separated is a proof that they are disjoint for every
/// head angle of the box; otherwise why says what would be needed.
EdgeLemma tangency_separate(const BallModel &m, double lo, double hi, int k, int mm);

/// The closest approach of benches k and mm near head angle th0 (a hint), located by
/// Newton on f' = 0 for the edge and corner choose_edge picks, in balls at m.prec
/// (midpoints: a candidate, proven by the callers). out_f: f there (the sign says
/// pass or overlap). False when the chain fails or Newton leaves [lo, hi].
bool closest_approach(const BallModel &m, double lo, double hi, double th0, int k, int mm, arb_t th_out, arb_t f_out,
                      EdgeChoice *choice = nullptr);

/// Candidates in high precision (never trusted: the claims they seed are proven).
/// The critical pitch of benches k and mm: the pitch at which their closest
/// approach near head angle th_hint is exactly 0 (f = 0 and f' = 0 in the head
/// angle), by the secant method on the pitch over closest_approach, started at the
/// solver's bracket [p0, p1]; at base.prec bits. p_out, th_out: midpoints.
bool critical_pitch(const BallModel &base, double th_hint, double p0, double p1, int k, int mm, arb_t p_out, arb_t th_out,
                    std::string &why);
/// The critical pitch of a contact at the moment of arrival: the pitch at which benches
/// k and mm touch exactly when the head reaches the circle, f(theta_R(p), p) = 0 with
/// theta_R(p) = 2 pi R / p -- the minimum pitch when the pair's closest approach lies
/// inside the circle (after arrival), so that feasibility is lost at the range's end
/// and not at a tangency. The secant method on the pitch from [p0, p1], the edge and
/// corner chosen once at p0; at base.prec bits. p_out: a midpoint (a candidate).
bool arrival_pitch(const BallModel &base, const arb_t R, double p0, double p1, int k, int mm, arb_t p_out, std::string &why);
/// f of benches k and mm at the head angle th (the edge and corner choose_edge picks
/// there): negative when a corner of one is inside the other's edge line. A hint.
bool clearance_at(const BallModel &m, const arb_t th, int k, int mm, arb_t f_out);
/// The instant benches k and mm first touch near head angle th_hint (a head angle
/// on the safe side of the contact, where the edge and corner are chosen by
/// choose_edge): Newton on f = 0 converges to the contact itself, then
/// t = (S(theta_start) - S(theta)) / v. t_out, th_out: midpoints (callers look a
/// little after it for a provable overlap).
bool contact_instant(const BallModel &m, double th_hint, int k, int mm, arb_t t_out, arb_t th_out, std::string &why);

}  // namespace dv
#endif
