// ball.h - rigorous Arb enclosures of the troupe: head angle, every handle
// (first root behind, proven), corners and speeds. Never trusts a double: the
// solver's doubles are used only as starting guesses for interval Newton.
#ifndef DRAGON_VERIFY_BALL_H
#define DRAGON_VERIFY_BALL_H
#include <arb.h>
#include <functional>
#include <string>
#include <vector>
#include <dragon.h>
#include "decimal.h"

namespace dv {

/// RAII arb_t.
struct Ball {
    arb_t v;
    Ball() { arb_init(v); }
    Ball(const Ball &o) { arb_init(v); arb_set(v, o.v); }
    Ball &operator=(const Ball &o) { if (this != &o) arb_set(v, o.v); return *this; }
    ~Ball() { arb_clear(v); }
};

/// Lower/upper end of a ball as a double rounded outward (for messages and hints only).
double ball_lo(const arb_t x);
double ball_hi(const arb_t x);
double ball_mid(const arb_t x);
std::string ball_str(const arb_t x, slong digits = 12);

/// The model as balls: every length from the case file's exact decimals. Benches
/// come in classes of equal (length, width) texts (the contest's troupe has two:
/// the head and the rest), so a pitch change recomputes one (d / b)^2 per class.
struct BallModel {
    slong prec = 128;
    int N = 223;
    Ball pitch, b, v, inset, theta0, pi;
    std::vector<int> cls;               ///< bench k's class
    std::vector<Ball> dc, D2c, halfwc;  ///< per class: handle spacing d (length - 2 inset), (d / b)^2, half width
    dragon_model_t dbl;  ///< the same model in doubles, for hints (its arrays and path point into the case)
    const arb_struct *d(int k) const { return dc[cls[k]].v; }
    const arb_struct *D2(int k) const { return D2c[cls[k]].v; }
    const arb_struct *halfw(int k) const { return halfwc[cls[k]].v; }
};

/// Build from a case's model texts. If pitch_lo/pitch_hi are given, the pitch is
/// the whole interval [pitch_lo, pitch_hi] (a pitch box). Returns false with why.
bool ball_model_init(BallModel &m, const dragon_case_t &c, slong prec, std::string &why,
                     const char *pitch_lo = nullptr, const char *pitch_hi = nullptr);

/// Replace the model's pitch by the ball p (b and the (d/b)^2 follow; the double
/// model's pitch, for hints, becomes p's midpoint).
void ball_model_set_pitch(BallModel &m, const arb_t p);

/// Handle angles, positions and (optionally) speeds, each a ball that contains the
/// true value for every parameter in the boxes the model and head were given.
struct BallState {
    std::vector<Ball> theta, x, y, thetadot, speed;
    /// Per link k (bench k), for mean-value forms over the box: the exact centre
    /// c_k of theta_k, an enclosure of phi(c_k) (= theta_{k+1} when theta_k = c_k),
    /// and of the derivative dtheta_{k+1}/dtheta_k over the box.
    std::vector<Ball> tc, phic, dphi;
    /// Per link k: delta_k = theta_{k+1} - theta_k for every parameter of the box
    /// (the proven root enclosure itself, tighter than the difference of the two).
    std::vector<Ball> delta;
};

/// Head angle at time t (t may be a ball: then every t in it). Proven by interval
/// Newton on the monotone arc length: existence and uniqueness of the root in
/// the returned ball. hint: the solver's double.
bool ball_head_theta(const BallModel &m, const arb_t t, double hint, arb_t out, std::string &why);
/// The same at the decimal instant t_text (exact), hinted by the double solver's
/// state there, which is left in ds (N + 1 handles: the chain's starting points).
bool ball_head_at_time(const BallModel &m, const char *t_text, dragon_state_t *ds, arb_t th0, std::string &why);

/// The whole chain from a head angle ball. Each link is the unique root in
/// (0, pi] of g(delta) = delta^2 + 4 theta (theta + delta) sin^2(delta/2) - (d/b)^2,
/// proven by parametric interval Newton (a centred form in theta). The next
/// angle is then enclosed by the mean-value form
///   theta_{k+1} in phi(c) + phi'(Theta, X) (Theta - c),  phi' = 1 - g_theta / g_delta,
/// (implicit function theorem), which keeps the correlation between theta_k and
/// delta_k, so radii grow only like the chain's true sensitivity dtheta_k/dtheta_0.
/// hints: the solver's angles (size N+1). Speeds need thetadot0.
/// upto (optional): solve only benches 0 .. upto-1 (handles 0 .. upto); the chain
/// is solved from the head backwards, so these are exactly the full chain's.
bool ball_chain(const BallModel &m, const arb_t theta0, const double *hints, BallState &st, std::string &why,
                const arb_t thetadot0 = nullptr, int upto = -1);

/// Corners (FR, FL, RL, RR; counter-clockwise) of bench k: the intersection of
/// the direct enclosure and the mean-value form corner(c) + corner'(Theta) (Theta - c).
/// form (optional): that mean-value form itself, in theta_k (boxes.h).
struct CornerMV;
void ball_corners(const BallModel &m, const BallState &st, int k, arb_ptr cx[4], arb_ptr cy[4], CornerMV *form = nullptr);

/// x := an enclosure of x and y's intersection, for two enclosures of one number:
/// the smaller ball when it provably lies inside the other (an upper bound of the
/// distance of the midpoints plus its radius is at most the other's radius: then the
/// intersection is exactly that ball), else arb_intersection at prec. Returns false,
/// x unchanged, when the two are disjoint (two true enclosures always meet, so the
/// caller treats that as "trust neither"; a non-finite y gives true and leaves x
/// indeterminate, as arb_intersection does). The containment test is the fast path:
/// arb_intersection's exact comparisons cost more than the rest of a chain link.
bool meet(arb_t x, const arb_t y, slong prec);

/// Building blocks shared with the U-turn enclosures (uturn.cpp).
namespace detail {
/// S(theta) = b/2 (theta sqrt(1+theta^2) + asinh theta), for a ball theta.
void arclength(arb_t out, const arb_t b, const arb_t th, slong prec);
/// Interval Newton with epsilon-inflation from x0 +- h0: F(out, m) encloses F at
/// the exact point m for every parameter in the boxes, dF(out, X) encloses F' over
/// X. On success X holds an enclosure of the unique root of F in X (0 is not in
/// F'(X), and N(X) subset of X proves existence). tries: the steps allowed before that
/// proof (inflations and halvings), at most 60 steps in all.
bool interval_newton(const std::function<void(arb_t, const arb_t)> &F, const std::function<void(arb_t, const arb_t)> &dF,
                     double x0, double h0, arb_t X, slong prec, std::string &why, int tries = 60);
/// The tries of an interval Newton over a box of parameters whose caller splits the
/// box when it fails (a path link, a point of a path over a ball of arc lengths): its
/// starting box already spans the root's spread over the parameters, so what the
/// steps before the proof do -- double the box, or halve it where F' is not proven
/// apart from 0 -- rarely helps after a few. On the U-turn's covers the first 60 such
/// steps of the failing links and points were half the CPU: halves of the box, each
/// far narrower, are proven sooner. Of the ~33k box runs that do prove their root on
/// the U-turn's safe_until, all but ~40 do so within 6 steps; with 6 tries the cover
/// does 16 % fewer Newton steps and 23 % fewer path evaluations than with 12 (and
/// splits 750 boxes instead of 762). A failure proves nothing, so this changes only
/// which boxes are split, never a verdict's soundness.
constexpr int BOX_NEWTON_TRIES = 6;
/// The tries for a Newton whose parameter is this ball: BOX_NEWTON_TRIES for a box, 60
/// for a point or a ball narrower than 2^-30 of its size (a follower of a point head
/// is such a ball: no one splits it, and narrow problems gain nothing from the cap).
inline int newton_tries(const arb_t param)
{
    return arb_is_exact(param) || arb_rel_accuracy_bits(param) > 30 ? 60 : BOX_NEWTON_TRIES;
}
/// theta with S(theta) = U for every U in the ball (interval Newton from hint +- h0).
bool theta_of_arclength(const arb_t b, const arb_t U, double hint, double h0, arb_t out, slong prec, std::string &why,
                        int tries = 60);
/// The spiral link g(delta) = delta^2 + 4 th (th+delta) sin^2(delta/2) - D2 and its partials.
void link_g(arb_t out, const arb_t th, const arb_t delta, const arb_t D2, slong prec);
void link_g_th(arb_t out, const arb_t th, const arb_t delta, slong prec);
void link_g_delta(arb_t out, const arb_t th, const arb_t delta, slong prec);
/// P(theta) = b theta (cos, sin) and dP/dtheta.
void spiral_point(arb_t x, arb_t y, const arb_t b, const arb_t th, slong prec);
void spiral_dpoint(arb_t dx, arb_t dy, const arb_t b, const arb_t th, slong prec);
/// Corners (FR, FL, RL, RR) of bench k from its front and rear handles F, B (true
/// |B - F| = d_k, so u = (B - F)/d_k); the map is linear, so derivative inputs give
/// the corners' derivatives.
void corners_from(const BallModel &m, int k, const arb_t Fx, const arb_t Fy, const arb_t Bx, const arb_t By, bool deriv,
                  arb_ptr cx[4], arb_ptr cy[4]);
/// delta = theta_{k+1} - theta_k for every theta_k in Th: proven the unique root in
/// (0, pi) of g (hence the first behind); hint: the solver's delta.
bool spiral_link_delta(const arb_t Th, const arb_t D2, const arb_t pi, double hint, arb_t X, slong prec, std::string &why);
}  // namespace detail

/// The troupe at time t (exact decimal text), with speeds.
bool ball_state_at_time(const BallModel &m, const char *t_text, BallState &st, std::string &why);

}  // namespace dv
#endif
