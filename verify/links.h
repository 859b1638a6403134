// links.h - the chain of handles on a path (path.h) as balls, as functions of the
// head's arc length s0: every handle k + 1 proven the first point behind handle k
// at distance d_k (closed forms where both handles lie on one piece -- a line, an
// arc, a spiral in or out -- else interval Newton on the distance with a walk that
// proves no nearer point), the signed speed ratios R_k = ds_k / ds0 and their
// derivatives, so a box's bound is second-order accurate near a peak.
#ifndef DRAGON_VERIFY_LINKS_H
#define DRAGON_VERIFY_LINKS_H
#include "path.h"

namespace dv {

struct CornerMV;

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
    /// how link k (handle k + 1) was proven: the closed form of one piece or the generic method
    enum Way : unsigned char { GENERIC = 0, SPIRAL_IN, SPIRAL_OUT, ARC, LINE };
    std::vector<unsigned char> way;
};

/// m: the troupe (its pitch is not used; the path's pieces have their own). If
/// center is given (the chain at the exact midpoint of S0), the mean-value forms
///   s_k(S0) in s_k(c) + R_k (S0 - c),   R_k(S0) in R_k(c) + dR_k (S0 - c)
/// tighten the enclosures. Every handle is proven to be the first root behind the
/// one before it. Returns false with why when an enclosure cannot be proven (a
/// handle outside the path among the reasons).
bool path_chain(const BallModel &m, const BallPath &p, const arb_t S0, const PathChain *center, PathChain &out,
                std::string &why);

/// path_chain at the exact midpoint of S0 (center) and then over S0 with it as the
/// centre (box), computed handle by handle so that a failure at a handle stops both
/// there. The same enclosures as the two calls of path_chain.
bool path_chain_centred(const BallModel &m, const BallPath &p, const arb_t S0, PathChain &center, PathChain &box,
                        std::string &why);

/// path_chain_centred up to the first handle k_end >= 1 that lies, over the whole box,
/// on the given piece with a finite spiral angle (k_end = N when none does, and always
/// for piece -1): handles 0 .. k_end of both chains hold, the rest are unset.
bool path_chain_centred_until(const BallModel &m, const BallPath &p, const arb_t S0, int piece, PathChain &center,
                              PathChain &box, int &k_end, std::string &why);

/// The chain at one exact head position s0 (a double, exact as a dyadic).
bool path_chain_at(const BallModel &m, const BallPath &p, double s0, PathChain &out, std::string &why);

/// Corners of bench k over a box (mean-value form around the centre chain if given;
/// form, optional: that form itself, in the head's arc length, see boxes.h).
void path_corners(const BallModel &m, const PathChain &box, const PathChain *center, const arb_t dev, int k,
                  arb_ptr cx[4], arb_ptr cy[4], CornerMV *form = nullptr);

/// One link alone (for tests): the follower of a leader at head arc length @p s_lead
/// (exact double) at distance @p d, found by interval Newton from @p hint and proven
/// the first point behind (the walk of path_link); false, with the reason, otherwise.
bool link_first_behind(const BallPath &p, double s_lead, const arb_t d, double hint, arb_t out, std::string &why);

/// For tests of the fast cases: on this thread, prove every link by the generic
/// method (interval Newton on the distance and the first-behind walk), never by a
/// piece's closed form. The enclosures of both ways must meet.
void links_force_generic(bool on);

}  // namespace dv
#endif
