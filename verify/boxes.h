// boxes.h - certified statements over a continuum of head positions.
//
// Every handle's position is a function of the head angle alone (the chain is
// solved from the head backwards), so "no collision for t in [0, T]" is "no
// collision for head angle theta0 in [theta0(T), theta_start]". The range is
// covered by boxes of theta0; over each box the parametric interval Newton of
// ball_chain encloses every handle, hence every corner, for *every* theta0 in
// the box. A pair whose rigorous bounding boxes are apart is separated; every
// other non-adjacent pair gets an exact separating-line certificate
// (exact_decide). A box all of whose pairs are certified is safe for all its
// angles. Boxes that stay undecided are split; a pair proven to overlap over a
// whole box is a collision witness.
#ifndef DRAGON_VERIFY_BOXES_H
#define DRAGON_VERIFY_BOXES_H
#include <arb.h>
#include <string>
#include <vector>
#include "ball.h"

namespace dv {

enum class Sweep { SAFE, COLLISION, UNDECIDED };

struct SweepOut {
    Sweep result = Sweep::UNDECIDED;
    long boxes = 0;          ///< boxes certified
    long pairs = 0;          ///< pair certificates (interval projections or exact lines)
    long exact = 0;          ///< of which went to the exact CGAL test
    long pruned = 0;         ///< pairs separated by their bounding boxes
    long splits = 0;         ///< boxes that had to be split
    double seconds = 0;
    int k = -1, m = -1;      ///< the deciding pair (collision) or the offending pair (undecided)
    double box_lo = 0, box_hi = 0;  ///< the deciding / offending box of head angles
    std::string why;
    std::string witness_json;
};

/// Every non-adjacent pair of N benches whose corners (cx, cy: 4 per bench, FR, FL,
/// RL, RR) are balls: SAFE when each pair is proven apart (bounding boxes, interval
/// projections, or the exact CGAL test), COLLISION with the first pair proven to
/// overlap (exact test), UNKNOWN with the first pair neither proves.
struct PairsResult {
    enum R { SAFE, COLLISION, UNKNOWN } r = UNKNOWN;
    int k = -1, m = -1;
    long pairs = 0, pruned = 0, exact = 0;
    std::string detail, cert;
};
PairsResult decide_pairs(int N, const std::vector<Ball> &cx, const std::vector<Ball> &cy, int ex_k = -1, int ex_m = -1,
                         int only_k = -1, int only_m = -1);

/// Cover head angles [lo, hi] (doubles; lo is rounded down and hi up to dyadics,
/// so the true range must lie inside) for the model m (which may have a pitch box).
/// exclude_k/m: one pair to leave out (-1 for none); only_k/m: decide only that pair.
struct Progress;
SweepOut sweep_head_angles(const BallModel &m, double lo, double hi, double budget_seconds, int threads,
                           int exclude_k = -1, int exclude_m = -1, int only_k = -1, int only_m = -1,
                           Progress *progress = nullptr);

}  // namespace dv
#endif
