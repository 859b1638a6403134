// claims_common.h - what the per-family deciders (claims_state.cpp,
// claims_collision.cpp, claims_pitch.cpp, claims_path.cpp) share: the claim's
// context and budget, labels and number formatting for sentences, a proven
// overlap of two benches at one instant, and the sweeps over the approach.
// Internal to verify/: claims.h is the interface.
#ifndef DRAGON_VERIFY_CLAIMS_COMMON_H
#define DRAGON_VERIFY_CLAIMS_COMMON_H
#include <chrono>
#include <string>
#include <utility>
#include <vector>
#include "ball.h"
#include "boxes.h"
#include "claims.h"
#include "decimal.h"
#include "exact.h"
#include "uturn.h"

namespace dv {
namespace cl {

typedef std::chrono::steady_clock Clock;

/// One claim being decided: the case, the options, the clock of its budget.
struct Ctx {
    const dragon_case_t &c;
    const Options &opt;
    Clock::time_point start;
    std::vector<std::string> reused = {};  ///< ids of the earlier claims whose proofs this one used (reuse.h)
    /// the SAFE spiral sweeps of this claim, as certificate objects (certificate.h)
    std::vector<std::string> cert_sweeps = {};
    /// the SAFE sweeps of a min_pitch claim at one pitch each, as certificate objects
    std::vector<std::string> cert_pitch_sweeps = {};
    /// the proven covers of head positions on a path, as certificate objects
    std::vector<std::string> cert_covers = {};
    double elapsed() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
    bool over_budget() const { return elapsed() > opt.budget_seconds; }
};

std::string label(int k, int N);   ///< bench label ("head", "body 8", "tail")
std::string hlabel(int k, int N);  ///< handle label
std::string fmt(double x, int prec = 10);
/// The widest bench's width text (widths[k] compared exactly, else width), and its field.
const dragon_number_t &widest_width(const dragon_case_t &c, std::string *field = nullptr);
/// x printed with prec significant digits, rounded up (a proven upper bound stays one)
std::string fmt_up(double x, int prec = 10);
/// A short decimal >= t with j decimals (a candidate instant; a hint, proven later).
std::string ceil_decimal(double t, int j);

/// Exact decision for benches k and m of an enclosed state.
GeoResult decide_benches(const BallModel &bm, const BallState &st, int k, int m);

/// value - tol and value + tol as balls, from the claim's exact decimals (field
/// names for the message if one cannot be read: DecimalError).
void plus_minus(const dragon_number_t &value, const char *value_field, const dragon_number_t &tol, slong prec, arb_t lo,
                arb_t hi);

/// A proven overlap (or separation) of two benches at one instant.
struct PairProof {
    int k = -1, m = -1;
    GeoResult g;
    long prec = 0;
    std::string why;
};

/// Decide benches (k, m) at time t_text (exact decimal), escalating precision.
bool decide_pair_at_time(const dragon_case_t &c, const char *t_text, int k, int m, long max_prec, PairProof &out);
/// Pairs the double solver sees overlapping at t, deepest first (hints only).
std::vector<std::pair<int, int>> overlapping_pairs(const dragon_model_t &m, double t);
/// A proven collision at some decimal instant t_w with after < t_w and t_w proven
/// <= upto; candidates are the shortest decimals above the solver's instant.
/// t_hint (optional): a high-precision contact instant (tangency.h contact_instant):
/// decimals (17 down to 13 places) a little after it are tried first, with the pair
/// (hint_k, hint_m) before the solver's overlapping pairs. Every instant tried is
/// proven in [0, upto]; the pair is checked (decide_pair_at_time).
/// strict: the witness instant proven < upto (a refutation of T* >= upto needs an
/// overlap strictly before it), else <= upto.
bool witness_collision(Ctx &X, double solver_t_hi, double after, const Ball &upto, std::string &t_w, PairProof &pp,
                       const arb_struct *t_hint = nullptr, int hint_k = -1, int hint_m = -1, bool strict = false);
/// A sweep that stopped UNDECIDED at a pair near a contact (its witness in the
/// outward-rounding margin of the range's end, or a box too close to the contact to
/// decide): the contact instant of that pair in high precision, and an overlap
/// proven at a decimal instant just after it and proven <= upto (witness_collision).
/// False when the sweep names no pair or no such overlap is proven.
bool witness_near_sweep(Ctx &X, const SweepOut &sw, const Ball &upto, std::string &t_w, PairProof &pp, bool strict = false);
/// The sign of an exact decimal text: true when it is proven > 0 (a text that is no
/// plain decimal: false).
bool decimal_positive(const std::string &text);
/// The instant the solver's first contact (benches k, m near time t_near) happens,
/// in high precision (a candidate, tangency.h); false when it cannot be located.
bool contact_instant_candidate(const dragon_case_t &c, double t_near, int k, int m, arb_t t_out);
std::string overlap_sentence(const dragon_case_t &c, const std::string &t, const PairProof &p);
std::string pair_witness_json(const std::string &t, const PairProof &p);

/// Sweep boxes are far wider than 2^-64 relative: 64-bit balls lose nothing there
/// and cost half as much as 128-bit ones.
const slong SWEEP_PREC = 64;
int sweep_threads();
/// The head angle at T_text s, as a ball (interval Newton on the arc length).
bool head_angle_ball(Ctx &X, const BallModel &bm, const char *T_text, arb_t th, std::string &why);
/// No pair collides for any t in [0, T] (or [T0, T] when T0_text is given): the
/// head angles [theta0(T), theta0(T0)] are covered by certified boxes. A
/// COLLISION box is reported only when it meets the exact range.
SweepOut sweep_until_time(Ctx &X, const char *T_text, int ex_k = -1, int ex_m = -1, int only_k = -1, int only_m = -1,
                          const char *T0_text = nullptr);
/// The box [a, b] of a parameter (exact dyadic ends) meets the exact range whose
/// ends lie in the balls lo and hi: b >= lo and a <= hi are proven. A witness found
/// by a sweep over an outward-rounded range counts only when this holds.
bool box_meets(double a, double b, const arb_t lo, const arb_t hi);
/// A COLLISION sweep whose box does not meet [lo, hi] becomes UNDECIDED (with why).
void witness_in_range(SweepOut &o, const arb_t lo, const arb_t hi);
std::string sweep_stats(const SweepOut &s);
/// Where a sweep's collision witness holds: "for every head angle in [a, b] rad",
/// or "at head angle a rad" (17 digits: the exact double) for a single angle.
std::string sweep_where(const SweepOut &s);
std::string sweep_json(const SweepOut &s);
/// A SAFE sweep's proven boxes for a certificate: "[[lo, hi, how], ...]", the head
/// angles as exact doubles in hexadecimal (certificate.h).
std::string sweep_boxes_json(const SweepOut &s);
std::string sweep_undecided(const dragon_case_t &c, const SweepOut &s);

/// min_pitch's pitch boxes (claims_pitch.cpp), declared here for the tests.
struct PitchBoxProof {
    std::string lo, hi, theta;
    std::string box_lo, box_hi;  ///< the box proven, its ends to 17 digits (a certificate's; lo may be the floor)
    PairProof p;
};
/// A configuration to try: head at angle theta (a hint), benches k and m, the solver's margin.
/// at_start: the configuration at t = 0 (head at the start angle 2 pi start_turn,
/// whatever the pitch), which occurs on the approach for every pitch p with
/// p start_turn >= R; theta is then a hint only.
struct Cand { double margin, theta; int k, m; bool at_start = false; };
/// Proves that every pitch in the ball box collides before the head reaches the
/// radius: with the head at the decimal angle cd.theta (b theta > R and theta <=
/// the start angle proven for all pitches of the box), benches cd.k and cd.m
/// (|k - m| >= 2, checked) proven to overlap. Only the chain up to max(k, m) + 1
/// is solved (the benches behind do not move these two) unless whole_chain.
/// The lowest pitch a cover claims, exactly: R / start_turn itself (rk), or a decimal.
struct PitchFloor {
    bool rk = false;   ///< the floor is R / start_turn (the head starts on the circle there)
    std::string text;  ///< else the floor's exact decimal text ("" for none)
};
/// floor (optional): the lowest pitch the caller claims; an at_start candidate needs
/// one proven, exactly, at or above R / start_turn (it proves the pitches of the box
/// from floor up: there the head starts on or outside the circle).
bool try_candidate(Ctx &X, const arb_t box, const Cand &cd, PitchBoxProof &out, bool whole_chain = false,
                   const PitchFloor *floor = nullptr);
/// The critical pitch in high precision (tangency.h critical_pitch) from the
/// solver's bracket [plo, phi] (plo infeasible): a candidate only.
bool critical_pitch_candidate(Ctx &X, double plo, double phi, arb_t p, std::string &why);
/// The largest head speed in high precision (claims_path.cpp; a candidate only),
/// for a max_head_speed case whose speed is near it.
bool speed_limit_candidate(const dragon_case_t &c, arb_t v, std::string &why);
/// The same pair's deepest overlap near cd.theta at md.pitch (a hint, by the solver).
/// p_lo > 0: the lowest pitch of the box the candidate is for (the search starts at the
/// head's arrival there, and prefers it when the overlap is deepest at the arrival).
bool refine_candidate(const dragon_model_t &md, double radius, const Cand &cd, Cand &out, double p_lo = 0);

/// The path a claim's troupe moves on -- the model's own (c.model.path), or the
/// U-turn of the claim (its radius and ratio; pitch: uturn_pitch) -- with the troupe
/// as balls and the head's arc length at t = 0 (the model's "head"; 0 on the U-turn,
/// whose t = 0 is the head's entry): the head is at s_head + v t.
struct PathCtx {
    BallPath p;
    BallModel m;
    Ball s_head;
    bool own = false;   ///< the model's path (else the U-turn)
    std::string where;  ///< "on the path" / "on the U-turn", for sentences
};
/// True for a claim decided on a path: the model has one, or the claim is on the U-turn.
bool on_path(const dragon_case_t &c);
bool path_ctx(const dragon_case_t &c, const char *uturn_pitch, slong prec, PathCtx &x, std::string &why);
/// s_head + v t for the decimal t (field: its name, for a message).
void head_position(const PathCtx &x, const dragon_number_t &t, const char *field, arb_t out, slong prec);
/// The troupe at the decimal instant t_text as balls: on the spiral (ball_state_at_time),
/// or on the claim's path (positions and speeds |R_k| v only). bm: the troupe at prec.
bool ball_state_of_case(const dragon_case_t &c, const BallModel &bm, const char *t_text, BallState &st, std::string &why);

/// Every handle of a state claim enclosed at prec bits (spiral, or the claim's path:
/// the model's, or the U-turn when c.uturn_path): positions and speeds.
bool enclose_state(const dragon_case_t &c, slong prec, BallState &st, std::string &why);
/// The same at the double level (fast.h) on the spiral, as balls holding its
/// outward-rounded intervals; false (Arb decides) on a path, with --arb-only, or when
/// the double level proves no enclosure. Every ball contains the true value.
bool fast_state(const dragon_case_t &c, BallState &st, std::string &why);

/// One claimed value of a state claim, decided on its own.
struct ValueCheck {
    enum R { UNDECIDED, WITHIN, OUTSIDE } result = UNDECIDED;
    int entry = 0, handle = 0;  ///< index in c.handles, and the handle
    char quantity = 'x';        ///< 'x', 'y' or 's' (speed)
    std::string enclosure;      ///< the proven value (an Arb ball, 17 digits); empty when WITHIN
    double distance = 0;        ///< a lower bound of |true - claimed| (rounded down)
    long prec = 0;
};
/// Every value of the state claim c against its tolerance: first at the double level
/// (fast_state, prec 53), then escalating Arb's precision for the ones it leaves on
/// the boundary, up to max_prec; why says what stayed open.
std::vector<ValueCheck> check_state_values(const dragon_case_t &c, long max_prec, std::string &why);

/// The deciders, one per kind (claims_*.cpp).
Outcome decide_state(Ctx &X);
Outcome decide_collision_at(Ctx &X);
Outcome decide_safe_until(Ctx &X);
Outcome decide_first_collision(Ctx &X);
Outcome decide_min_pitch(Ctx &X);
Outcome decide_uturn(Ctx &X);
Outcome decide_safe_path(Ctx &X);
Outcome decide_first_collision_path(Ctx &X);
Outcome decide_max_head_speed(Ctx &X);

}  // namespace cl
}  // namespace dv
#endif
