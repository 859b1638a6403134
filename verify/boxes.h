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
// whole box is a collision witness. A pair still undecided over a sub-box at
// most LEMMA_MAX_WIDTH wide is handed to the tangency lemma (tangency.h), which
// proves it apart over the whole sub-box when it passes at a clearance far below
// the enclosures' width; only what the lemma cannot prove is split further.
// On the spiral with benches 1..N-1 alike, a box whose handle 2 is proven inside
// handle 1's angle at the range's top is safe once the head's and bench 1's pairs
// are: every other pair of it is a pair with a smaller first bench at another angle
// of the range (the time shift, boxes.cpp's Front; design.md §5a).
#ifndef DRAGON_VERIFY_BOXES_H
#define DRAGON_VERIFY_BOXES_H
#include <arb.h>
#include <cmath>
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
    long refined = 0;        ///< sub-boxes decided for a box's few undecided pairs alone
    long lemma = 0;          ///< pairs proven over a whole sub-box by the tangency lemma (tangency.h)
    /// boxes decided for the head's and bench 1's pairs alone, by the time shift of
    /// alike benches (boxes.cpp's Front), and the top of the highest of them (-inf: none)
    long shifted = 0;
    double shift_top = -INFINITY;
    double seconds = 0;
    int k = -1, m = -1;      ///< the deciding pair (collision) or the offending pair (undecided)
    double box_lo = 0, box_hi = 0;  ///< the deciding / offending box of head angles
    std::string why;
    std::string witness_json;
    std::string reused;      ///< what an earlier claim of this run proved of the range (reuse.h), or ""
    std::string reused_from; ///< that claim's id, or ""
    /// SAFE: the proven boxes of head angles [lo, hi], ascending, tiling the swept
    /// range (consecutive boxes share their end); how: 0 every pair by bounding boxes,
    /// projections or mean-value forms (or the exact test), 1 some pairs by the
    /// tangency lemma, 2 some pairs on sub-boxes. What --certificates writes.
    struct Leaf { double lo, hi; int how; };
    std::vector<Leaf> leaves;
};

/// At least one ulp above (below) v, for v computed in round-to-nearest: |v| 2^-52 is
/// at least ulp(v) for a normal v and 2^-1074 is the ulp of a subnormal, and rounding
/// is monotone, so v + (|v| 2^-52 + 2^-1074) rounds to a double >= the next one above v.
/// Three flops instead of nextafter's library call (tested against it in
/// tests/test_fast.cpp). An infinite or NaN v gives an infinity or NaN, never a finite
/// wrong bound: callers check finiteness.
inline double ulp_up(double v) { return v + (std::fabs(v) * 0x1p-52 + 0x1p-1074); }
inline double ulp_dn(double v) { return v - (std::fabs(v) * 0x1p-52 + 0x1p-1074); }

/// A bench's corners as double intervals (corner i in [x0, x1] x [y0, y1]), rounded
/// outward from an enclosure (the Arb balls, or the double level of fast.h).
struct CornerIv { double x0[4], x1[4], y0[4], y1[4]; };
/// The corner intervals of four corner balls, rounded outward.
CornerIv corner_iv(arb_srcptr cx[4], arb_srcptr cy[4]);

/// A bench's corners as a mean-value form in one parameter u (its own head angle
/// theta_k on the spiral, the head's arc length on the U-turn): for every
/// configuration of the box, corner_i = C_i + D_i t for some C_i in the centre
/// enclosure, D_i in the derivative enclosure and |t| <= r. All bounds are doubles
/// rounded outward from the Arb balls; ok is false when the form is unavailable.
///
/// Why it exists: over a box a bench moves along the spiral by |D| r -- metres
/// for a wide box -- but its projection on a separating direction n (nearly the
/// spiral's normal for the close pairs, which sit on adjacent turns) moves only
/// by |n . D| r, so a pair can be proven apart over boxes many times wider than
/// the axis-aligned enclosures allow.
struct CornerMV {
    bool ok = false;
    double r = 0;
    double x0[4], x1[4], y0[4], y1[4];      ///< centre enclosures C_i
    double dx0[4], dx1[4], dy0[4], dy1[4];  ///< derivative enclosures D_i
};
/// Fill from balls (c0: the corners at the centre, c1: their derivatives over the
/// box, dev: the parameter's deviation from the centre, a ball around 0).
void corner_mv_set(CornerMV &f, arb_srcptr c0x[4], arb_srcptr c0y[4], arb_srcptr c1x[4], arb_srcptr c1y[4], const arb_t dev);
/// The separating-line test on the forms: true only if a line n . x = c (n a
/// pair of doubles) is proven to have every corner of A on one side and every
/// corner of B on the other, for every configuration of the box.
bool mv_separated(const CornerMV &A, const CornerMV &B);

/// Every non-adjacent pair of N benches whose corners (cx, cy: 4 per bench, FR, FL,
/// RL, RR) are balls: SAFE when each pair is proven apart (bounding boxes, interval
/// projections, or the exact CGAL test), COLLISION with the first pair proven to
/// overlap (exact test), UNKNOWN with the first pair neither proves.
struct PairsResult {
    enum R { SAFE, COLLISION, UNKNOWN } r = UNKNOWN;
    int k = -1, m = -1;
    long pairs = 0, pruned = 0, exact = 0;
    long by_mv = 0;  ///< of the pairs, those proven by the mean-value forms
    std::string detail, cert;
};
/// mv (optional, one per bench): mean-value forms, tried when the enclosures'
/// own projections do not separate a pair.
/// subset (optional): decide only these pairs (only their benches' corners are
/// read), nothing else. failed (optional): collect every undecided pair instead
/// of stopping at the first (a proven overlap still stops at once); the result is
/// UNKNOWN when any is undecided, and k, m, detail name the first.
struct PairKM { int k, m; };
PairsResult decide_pairs(int N, const std::vector<Ball> &cx, const std::vector<Ball> &cy, int ex_k = -1, int ex_m = -1,
                         int only_k = -1, int only_m = -1, const std::vector<CornerMV> *mv = nullptr,
                         const std::vector<PairKM> *subset = nullptr, std::vector<PairKM> *failed = nullptr,
                         double exact_width = INFINITY);
/// The double level's pair tests (fast.h): iv_separated, then mv_separated, on corner
/// intervals and forms of N benches, every non-adjacent pair whose bounding boxes
/// meet (filtered as decide_pairs does) or only the pairs of subset (then only their
/// benches are read). failed: the pairs neither test proves apart (it never proves an
/// overlap); finite is false, and nothing is proven, when a bench read is not finite.
struct FastPairs {
    long pairs = 0, pruned = 0;
    bool finite = true;
    std::vector<PairKM> failed;
};
FastPairs fast_pairs(int N, const std::vector<CornerIv> &civ, const std::vector<CornerMV> &mv, int ex_k, int ex_m,
                     int only_k, int only_m, const std::vector<PairKM> *subset = nullptr);
/// exact_width: the exact CGAL test is tried only on pairs whose corner
/// intervals are all at most this wide (m); wider pairs stay undecided (never
/// a wrong verdict: the box is split). The sweeps use SWEEP_EXACT_WIDTH: over
/// wide boxes the exact test, rational arithmetic, costs much and decides nothing
/// the projections did not.
const double SWEEP_EXACT_WIDTH = 1e-6;
/// Boxes of head angles wider than this (rad) are not handed to Arb for the pairs
/// the double level (fast.h) leaves undecided, unless the exact test could apply
/// (boxes.cpp): there 128 bits decide nothing that 53 did not.
const double ARB_MIN_BOX = 1e-9;
/// The widest sub-box of head angles (rad) handed to the tangency lemma: its
/// second-derivative enclosure is still tight there, and wider boxes are decided
/// by the projections anyway (any width would be sound).
const double LEMMA_MAX_WIDTH = 1e-3;

/// Cover head angles [lo, hi] (doubles; lo is rounded down and hi up to dyadics,
/// so the true range must lie inside) for the model m (which may have a pitch box).
/// exclude_k/m: one pair to leave out (-1 for none); only_k/m: decide only that pair
/// (either pair in either order). time_shift: prove only the head's and bench 1's pairs
/// where the time shift of alike benches allows it (boxes.cpp's Front); false proves
/// every pair on every box, as certificates need (dragon-check re-proves every pair of
/// their boxes, and the shift's wider boxes would cost it ~10x).
struct Progress;
SweepOut sweep_head_angles(const BallModel &m, double lo, double hi, double budget_seconds, int threads,
                           int exclude_k = -1, int exclude_m = -1, int only_k = -1, int only_m = -1,
                           Progress *progress = nullptr, bool time_shift = true);

}  // namespace dv
#endif
