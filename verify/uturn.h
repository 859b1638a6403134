// uturn.h - rigorous enclosures on the U-turn path: its geometry from the closed
// forms (README "The U-turn"), the chain of handles on it as functions of the
// head's arc length s0, and the speed ratios v_k / v_0 over boxes of s0 -- with
// their derivatives, so a box's bound is second-order accurate near a peak.
#ifndef DRAGON_VERIFY_UTURN_H
#define DRAGON_VERIFY_UTURN_H
#include <arb.h>
#include <array>
#include <string>
#include <vector>
#include "ball.h"

namespace dv {

struct Progress;

/// The path as balls: every quantity contains the true value for the exact
/// decimal pitch, radius and ratio it was built from.
struct BallPath {
    slong prec = 128;
    Ball b, R, ratio, theta_a, s_a, pi;
    Ball A[2], T[2], N[2], C1[2], C2[2];
    Ball r1, r2, alpha, len1, len2, length, phi1, phi2;
    dragon_uturn_t dbl;  ///< the same path in doubles, for hints
};

bool ball_path_init(BallPath &p, const char *pitch, const char *radius, const char *ratio, slong prec, std::string &why);

/// A point set of the path: position, unit tangent and signed curvature, each a
/// ball containing the values at every arc length of the ball it came from; theta
/// is the spiral angle when the whole ball lies on one spiral piece (else indeterminate).
struct PathPt {
    Ball x, y, tx, ty, kap, theta;
    int piece = -1;  ///< the piece when there is just one, else -1
};
bool path_eval(const BallPath &p, const arb_t s, PathPt &out, std::string &why);

/// Per bench: D = X_{k+1} - X_k, the dot products D . T_k, D . T_{k+1} and their ratio rho = R_{k+1} / R_k.
struct LinkData {
    Ball Dx, Dy, num, den, rho;
};

/// The chain with the head's arc length in a ball S0: per handle its arc length
/// s_k, point set, the signed ratio R_k = ds_k / ds0 (the speed ratio v_k / v_0 is |R_k|:
/// a rear handle moves back along the path when its front handle moves towards it) and its derivative
/// dR_k / ds0, each enclosing the values for every s0 in S0.
struct PathChain {
    std::vector<Ball> s, R, dR;
    std::vector<PathPt> pt;
    std::vector<LinkData> link;
    std::vector<Ball> ratio;  ///< best enclosure of R_k over the box (direct and mean-value forms intersected)
};

/// m: the troupe (its pitch is not used; the path's is). If center is given (the
/// chain at the exact midpoint of S0), the mean-value forms
///   s_k(S0) in s_k(c) + R_k (S0 - c),   R_k(S0) in R_k(c) + dR_k (S0 - c)
/// tighten the enclosures. Every handle is proven to be the first root behind the
/// one before it. Returns false with why when an enclosure cannot be proven.
bool path_chain(const BallModel &m, const BallPath &p, const arb_t S0, const PathChain *center, PathChain &out,
                std::string &why);

/// path_chain at the exact midpoint of S0 (center) and then over S0 with it as the
/// centre (box), computed handle by handle so that a failure at a handle stops both
/// there. The same enclosures as the two calls of path_chain.
bool path_chain_centred(const BallModel &m, const BallPath &p, const arb_t S0, PathChain &center, PathChain &box,
                        std::string &why);

/// Cover head positions [lo, hi] (arc lengths; exact dyadic ends) with boxes and
/// prove every ratio v_k / v_0 < tau on each, splitting where needed.
struct CoverOut {
    enum { PROVEN, EXCEEDED, UNDECIDED } result = UNDECIDED;
    long boxes = 0, splits = 0;
    double seconds = 0;
    double max_upper = 0;       ///< largest proven upper bound of the ratio met on a proven box
    /// every proven box of head positions [a, b] with its proven upper bound of the ratios
    /// (0 for the collision cover): what reuse.h keeps, so a later claim's "largest
    /// bound" is over its own range
    std::vector<std::array<double, 3>> bounds;
    double witness_s = 0;       ///< EXCEEDED: head position (a double, taken exactly) where some |ratio| is proven > tau
    int witness_k = -1;
    std::string witness_ratio;  ///< its enclosure (collisions: how the overlap was proven)
    int witness_m = -1;         ///< collisions: the other bench
    double witness_box[2] = {0, 0};  ///< collisions: head positions over which the pair overlaps
    std::string cert;           ///< collisions: the exact certificate (JSON)
    long pair_certs = 0;        ///< collisions: pairs proven apart
    std::string why;
    std::string reused;         ///< what an earlier claim of this run proved of the range (reuse.h), or ""
    std::string reused_from;    ///< that claim's id, or ""
};
CoverOut cover_ratio(const BallModel &m, const BallPath &p, const arf_t lo, const arf_t hi, const arb_t tau,
                     double budget_seconds, int threads = 2, Progress *progress = nullptr);

/// Cover head positions [lo, hi] and prove that no two non-adjacent benches touch on
/// any box (corners by their mean-value forms, pairs by boxes.h's decide_pairs);
/// EXCEEDED here means a pair proven to overlap over a whole box.
CoverOut cover_collisions(const BallModel &m, const BallPath &p, const arf_t lo, const arf_t hi, double budget_seconds,
                          int threads = 2, Progress *progress = nullptr);
/// Both covers: tau = nullptr for collisions.
CoverOut cover_path(const BallModel &m, const BallPath &p, const arf_t lo, const arf_t hi, const arb_struct *tau,
                    double budget_seconds, int threads, Progress *progress = nullptr);
/// Corners of bench k over a box (mean-value form around the centre chain if given;
/// form, optional: that form itself, in the head's arc length, see boxes.h).
void path_corners(const BallModel &m, const PathChain &box, const PathChain *center, const arb_t dev, int k,
                  arb_ptr cx[4], arb_ptr cy[4], CornerMV *form = nullptr);

/// The chain at one exact head position s0 (a double, exact as a dyadic).
bool path_chain_at(const BallModel &m, const BallPath &p, double s0, PathChain &out, std::string &why);

/// One link alone (for tests): the follower of a leader at head arc length @p s_lead
/// (exact double) at distance @p d, found by interval Newton from @p hint and proven
/// the first point behind (the walk of path_link); false, with the reason, otherwise.
bool link_first_behind(const BallPath &p, double s_lead, const arb_t d, double hint, arb_t out, std::string &why);

}  // namespace dv
#endif
