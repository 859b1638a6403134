// cover.h - covers of head positions on a path (links.h): every speed ratio below
// a bound, or no two non-adjacent benches touching, proven box by box over a range
// of the head's arc length, splitting where needed, in threads.
#ifndef DRAGON_VERIFY_COVER_H
#define DRAGON_VERIFY_COVER_H
#include <array>
#include "links.h"
#include "boxes.h"
#include "fast.h"

namespace dv {

struct Progress;

/// Which pairs a collision cover decides: all (default), all but (ex_k, ex_m), or
/// only (only_k, only_m) -- decide_pairs' filter (boxes.h).
struct PairFilter {
    int ex_k = -1, ex_m = -1, only_k = -1, only_m = -1;
    bool active() const { return ex_k >= 0 || only_k >= 0; }
};

/// The double level (fast.h) on the U-turn, for the handles on its in-spiral. Piece 0
/// is an inward spiral of the plain form b theta (cos, sin), open behind: once a handle
/// lies on it, every handle behind does too (behind it on a piece with no start), and
/// each of their links is the spiral link of ball.h -- the closed form links.cpp proves
/// there (in_link, by the same first-root lemma). So the chain is solved in Arb from
/// the head only up to the first handle ks >= 1 proven on piece 0 over the whole box
/// S0, and from there on it is the spiral troupe of benches ks .. N-1 with handle ks's
/// angle in its Arb enclosure, which the spiral sweep's double level encloses. civ and
/// mv (N benches): benches before ks from Arb (path_corners, forms in the head's arc
/// length), the rest from the double level (forms in each bench's own angle: the
/// separation tests hold for every value of each parameter). False, with why, when the
/// path has no such piece, the model has no double level, or an enclosure fails.
bool path_fast_corners(const BallModel &m, const BallPath &p, const arb_t S0, std::vector<CornerIv> &civ,
                       std::vector<CornerMV> &mv, int &ks, std::string &why);

/// The same split for the speed ratios: R[k] (k = 0 .. N) encloses R_k = ds_k / ds0 for
/// every head position of S0, from Arb (the path chain's best enclosure) up to ks and
/// from the double level (fast::chain_ratios) behind it.
bool path_fast_ratios(const BallModel &m, const BallPath &p, const arb_t S0, std::vector<fast::Iv> &R, int &ks,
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
                    double budget_seconds, int threads, Progress *progress = nullptr, const PairFilter &filter = PairFilter());

}  // namespace dv
#endif
