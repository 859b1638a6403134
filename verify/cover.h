// cover.h - covers of head positions on a path (links.h): every speed ratio below
// a bound, or no two non-adjacent benches touching, proven box by box over a range
// of the head's arc length, splitting where needed, in threads.
#ifndef DRAGON_VERIFY_COVER_H
#define DRAGON_VERIFY_COVER_H
#include <array>
#include "links.h"

namespace dv {

struct Progress;

/// Which pairs a collision cover decides: all (default), all but (ex_k, ex_m), or
/// only (only_k, only_m) -- decide_pairs' filter (boxes.h).
struct PairFilter {
    int ex_k = -1, ex_m = -1, only_k = -1, only_m = -1;
    bool active() const { return ex_k >= 0 || only_k >= 0; }
};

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
