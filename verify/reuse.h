// reuse.h - proofs shared between the claims of one run of dragon-verify.
//
// Contract. An entry is a statement proven earlier in this process, about the
// exact model its key names (every model text, the bench count and start turn;
// on the U-turn also the path's pitch, radius and ratio texts):
//   - spiral: "no two benches touch for any head angle in [lo, hi]", for the pair
//     filter in the key (all pairs, all but one, or one alone);
//   - U-turn, tau given: "every speed ratio |R_k| < lower(tau) for every head
//     position in [lo, hi]" (the cover proves |R_k| < tau with arb_lt, which
//     compares with tau's lower end);
//   - U-turn, no tau: "no two benches touch for any head position in [lo, hi]".
// A query is answered only by what those statements imply, with exact
// comparisons: a range inside a stored one (doubles compared exactly, stored
// ranges being the exact ranges proven), and a bound whose lower end is at or
// above the stored one's (a claim needs |R_k| below its tau's true value, which
// is at least the lower end). A part not implied is proven afresh by the caller,
// and the union is stored only when the caller proved its part. Nothing here is
// ever a double estimate: no entry is made but from a PROVEN/SAFE result.
#ifndef DRAGON_VERIFY_REUSE_H
#define DRAGON_VERIFY_REUSE_H
#include <arb.h>
#include <array>
#include <string>
#include <vector>
#include <dragon.h>

namespace dv {

/// The key of a case's model (spiral); with path (U-turn) texts appended when given.
std::string reuse_key(const dragon_case_t &c, const char *path_pitch = nullptr);
/// The key of a spiral sweep with a pair filter (sweep_head_angles' ex/only pairs).
std::string reuse_sweep_key(const dragon_case_t &c, int ex_k, int ex_m, int only_k, int only_m);

/// The part of [lo, hi] still to prove: true when [lo, hi] is implied whole; else
/// false with [lo, todo_hi] (todo_hi = hi, or the lower end of a stored range that
/// covers [todo_hi, hi]) and, in *note, what was reused and the id of the claim
/// that proved it (*owner, when given, gets that id).
bool reuse_spiral(const std::string &key, double lo, double hi, double &todo_hi, std::string *note,
                  std::string *owner = nullptr);
/// owner: the id of the claim whose proof this is.
void reuse_spiral_store(const std::string &key, double lo, double hi, const std::string &owner);

/// One box of a stored U-turn cover: head positions [a, b] and the proven upper bound there.
typedef std::array<double, 3> CoverBound;
/// U-turn covers (tau == nullptr: collisions). The best stored entry with bound <=
/// tau meeting [lo, hi]: true with [have_lo, have_hi] (its range clipped to [lo,
/// hi]), the largest proven upper bound over the boxes that meet [have_lo,
/// have_hi] (not over the whole stored range) and the id of the claim that proved
/// it; the caller proves the rest.
bool reuse_uturn(const std::string &key, const arb_struct *tau, double lo, double hi, double &have_lo, double &have_hi,
                 double &max_upper, std::string *owner = nullptr);
/// bounds: the cover's proven boxes with their upper bounds (CoverOut::bounds).
void reuse_uturn_store(const std::string &key, const arb_struct *tau, double lo, double hi, const std::vector<CoverBound> &bounds,
                       const std::string &owner);

/// Forget everything (tests; a run that must not share).
void reuse_clear();
/// Reuse on or off for this process: off by default (the library's callers, the
/// tests and benchmarks decide each claim on its own); dragon-verify turns it on
/// for case files unless --no-reuse.
void reuse_enable(bool on);

}  // namespace dv
#endif
