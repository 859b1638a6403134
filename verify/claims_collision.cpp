// claims_collision.cpp - claims over [0, T] on the spiral: safe_until and first_collision.
#include "claims_common.h"
#include "tangency.h"
#include "decimal.h"
#include <flint/flint.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <thread>
#include <vector>

namespace dv {
namespace cl {

// ---- safe_until / first_collision (witness side) -----------------------------------------

Outcome decide_safe_until(Ctx &X)
{
    const dragon_case_t &c = X.c;
    if (on_path(c)) return decide_safe_path(X);
    Outcome o;
    dragon_collision_t hit;
    dragon_status s = dragon_collide_first(&c.model, 0.0, c.time.value, 1e-9, &hit);
    if (s == DRAGON_OK) {
        Ball T;
        need_decimal(T.v, c.time, "claim.time", 128);
        std::string tw;
        PairProof pp;
        // the contact in high precision: where to look when the solver's bracket
        // reaches past the claimed instant (a candidate; the overlap is proven)
        Ball tc;
        bool have_tc = contact_instant_candidate(c, hit.t_lo, hit.k, hit.m, tc.v);
        if (witness_collision(X, hit.t_hi, -1.0, T, tw, pp, have_tc ? tc.v : nullptr, hit.k, hit.m)) {
            o.verdict = Verdict::REFUTED;
            o.prec_used = pp.prec;
            o.sentence = "a collision before " + std::string(c.time.text) + " s is proven: " + overlap_sentence(c, tw, pp) +
                         "; the solver's first collision is at " + fmt(hit.t_lo, 13) + " s";
            o.witness_json = pair_witness_json(tw, pp);
            return o;
        }
        o.sentence = "the solver finds a collision at " + fmt(hit.t_hi, 13) + " s <= " + c.time.text +
                     " s but no overlap could be proven at a decimal instant after it (within the budget)";
        return o;
    }
    if (s == DRAGON_E_NOTFOUND) {
        SweepOut sw = sweep_until_time(X, c.time.text);
        o.witness_json = sweep_json(sw);
        if (sw.result == Sweep::SAFE) {
            o.verdict = Verdict::CERTIFIED;
            o.sentence = "no two benches touch at any t in [0, " + std::string(c.time.text) + "] s: " + sweep_stats(sw);
        } else if (sw.result == Sweep::COLLISION) {
            o.verdict = Verdict::REFUTED;
            o.sentence = label(sw.k, c.model.benches) + " and " + label(sw.m, c.model.benches) +
                         " overlap " + sweep_where(sw) + ", reached before " + c.time.text + " s (" + sw.why + ")";
        } else {
            std::string tw;
            PairProof pp;
            Ball T;
            need_decimal(T.v, c.time, "claim.time", 128);
            if (witness_near_sweep(X, sw, T, tw, pp)) {
                o.verdict = Verdict::REFUTED;
                o.prec_used = pp.prec;
                o.sentence = "a collision before " + std::string(c.time.text) + " s is proven: " + overlap_sentence(c, tw, pp);
                o.witness_json = pair_witness_json(tw, pp);
            } else o.sentence = "not certified: " + sweep_undecided(c, sw);
        }
        return o;
    }
    o.sentence = std::string("the solver could not search: ") + dragon_strerror(s);
    return o;
}

Outcome decide_first_collision(Ctx &X)
{
    const dragon_case_t &c = X.c;
    if (on_path(c)) return decide_first_collision_path(X);
    Outcome o;
    Ball lo, hi;
    plus_minus(c.time, "claim.time", c.tolerance, 128, lo.v, hi.v);
    dragon_collision_t hit;
    // the solver's bracket must be finer than the claimed interval
    double stol = std::max(1e-12, std::min(1e-9, c.tolerance.value / 8));
    dragon_status s = dragon_collide_first(&c.model, 0.0, ball_hi(hi.v) + 1.0, stol, &hit);
    // the contact in high precision (a candidate: it only says where to look, and
    // which of the branches below to try; every verdict is still proven)
    Ball tc;
    bool have_tc = s == DRAGON_OK && contact_instant_candidate(c, hit.t_lo, hit.k, hit.m, tc.v);
    if (have_tc && ball_mid(tc.v) > hit.t_lo - 1e-9 && ball_mid(tc.v) < hit.t_hi + 1e-9) {
        hit.t_lo = std::nextafter(ball_mid(tc.v), -INFINITY);
        hit.t_hi = std::nextafter(ball_mid(tc.v), INFINITY);
    } else have_tc = false;
    const arb_struct *hint = have_tc ? tc.v : nullptr;
    // "T* < lo" needs lo > 0: an overlap at tw in [0, lo] gives T* < tw by continuity
    // only for tw > 0, and with lo = 0 the claim [0, 2 tol] holds whatever T* >= 0 is
    // (a troupe that collides at t = 0 has T* = 0)
    // (the sign of the exact decimal time - tolerance: a ball of it can straddle 0)
    const bool lo_positive = decimal_positive(decimal_add(c.time.text, c.tolerance.text, -1));
    // the contact before the lower end: by the candidate proven below it (exact
    // comparison: at 1e-13 from the contact the doubles cannot tell), or by the solver
    if (s == DRAGON_OK && lo_positive && ((have_tc && arb_lt(tc.v, lo.v)) || hit.t_hi < ball_lo(lo.v))) {
        std::string tw;
        PairProof pp;
        if (witness_collision(X, hit.t_hi, -1.0, lo, tw, pp, hint, hit.k, hit.m, true)) {
            o.verdict = Verdict::REFUTED;
            o.prec_used = pp.prec;
            o.sentence = "the first collision is earlier than " + std::string(c.time.text) + " - " + c.tolerance.text +
                         " s: " + overlap_sentence(c, tw, pp) + "; the first contact is near [" + fmt(hit.t_lo, 16) + ", " +
                         fmt(hit.t_hi, 16) + "] s";
            o.witness_json = pair_witness_json(tw, pp);
            return o;
        }
        o.sentence = "the solver's collision at " + fmt(hit.t_hi, 13) + " s lies before the claimed interval, but no overlap could be proven";
        // a candidate a hair below the lower end proves nothing either way: try to
        // certify instead (the branch below proves all it says); the solver's own
        // bracket, without a candidate, keeps this answer
        if (!have_tc) return o;
    }
    if (s == DRAGON_OK && hit.t_hi <= ball_lo(hi.v)) {
        // certify: a proven collision by the upper end, and no collision before the lower end
        std::string tw;
        PairProof pp;
        if (!witness_collision(X, hit.t_hi, -1.0, hi, tw, pp, hint, hit.k, hit.m)) {
            o.sentence = "the solver's collision at " + fmt(hit.t_hi, 13) + " s could not be proven by the upper end";
            return o;
        }
        std::string lo_text = decimal_add(c.time.text, c.tolerance.text, -1);  // exact
        if (lo_text.empty()) { o.sentence = "time or tolerance is not a plain decimal"; return o; }
        // [0, lo]: nothing to prove when lo = 0 (T* >= 0 always), else a sweep
        SweepOut sw;
        if (lo_positive) sw = sweep_until_time(X, lo_text.c_str());
        else sw.result = Sweep::SAFE;
        std::string wit = "{\"collision\":" + pair_witness_json(tw, pp) + ",\"safe_before\":" + sweep_json(sw) + "}";
        o.witness_json = wit;
        std::string tw2;
        PairProof pp2;
        if (sw.result == Sweep::UNDECIDED && lo_positive && witness_near_sweep(X, sw, lo, tw2, pp2, true)) {
            o.verdict = Verdict::REFUTED;
            o.prec_used = pp2.prec;
            o.sentence = "a collision before " + std::string(c.time.text) + " - " + c.tolerance.text + " s is proven: " +
                         overlap_sentence(c, tw2, pp2);
            o.witness_json = pair_witness_json(tw2, pp2);
            return o;
        }
        if (sw.result == Sweep::COLLISION) {
            // T* < lo needs an overlap strictly before lo: the box reaching above the
            // head angle at lo (angles fall with time); one that only touches it says T* <= lo
            BallModel bm;
            Ball th_lo, top;
            std::string w2;
            arb_set_d(top.v, sw.box_hi);
            if (!ball_model_init(bm, c, 128, w2) || !head_angle_ball(X, bm, lo_text.c_str(), th_lo.v, w2) || !arb_gt(top.v, th_lo.v)) {
                o.sentence = overlap_sentence(c, tw, pp) + ", and an overlap is proven " + sweep_where(sw) +
                             ", not proven before the lower end: T* <= " + lo_text + " s only";
                return o;
            }
            o.verdict = Verdict::REFUTED;
            o.sentence = "a collision before " + std::string(c.time.text) + " - " + c.tolerance.text + " s is proven: " +
                         label(sw.k, c.model.benches) + " and " + label(sw.m, c.model.benches) + " overlap " +
                         sweep_where(sw);
            return o;
        }
        if (sw.result != Sweep::SAFE) {
            o.sentence = overlap_sentence(c, tw, pp) + ", but safety before the lower end is not certified: " + sweep_undecided(c, sw);
            return o;
        }
        std::string both = (lo_positive ? "no collision for t in [0, " + lo_text + "] s (" + sweep_stats(sw) + ")"
                                        : std::string("T* >= 0, the claimed lower end")) +
                           " and " + overlap_sentence(c, tw, pp);
        if (c.has_pair) {
            int k = std::min(c.pair[0], c.pair[1]), m = std::max(c.pair[0], c.pair[1]);
            if (k != pp.k || m != pp.m) {
                // the claimed pair must not touch before the witness instant
                SweepOut sp = sweep_until_time(X, tw.c_str(), -1, -1, k, m);
                if (sp.result == Sweep::SAFE) {
                    o.verdict = Verdict::REFUTED;
                    o.sentence = "the first collision is in the claimed interval but not between " + label(k, c.model.benches) +
                                 " and " + label(m, c.model.benches) + ": they stay apart up to " + tw + " s, while " + both;
                } else {
                    o.sentence = both + "; which pair touches first is not decided (" + sweep_undecided(c, sp) + ")";
                }
                return o;
            }
            // no other pair may touch in [lo, t_w] (before lo none touches at all)
            SweepOut so = sweep_until_time(X, tw.c_str(), k, m, -1, -1, lo_text.c_str());
            if (so.result != Sweep::SAFE) {
                o.sentence = both + "; that no other pair touches first is not certified (" + sweep_undecided(c, so) + ")";
                return o;
            }
            both += "; no other pair touches up to " + tw + " s";
        }
        o.verdict = Verdict::CERTIFIED;
        o.bracket_lo = lo_text;  // the claimed interval (the witness instant tw inside it is in the sentence)
        o.bracket_hi = decimal_add(c.time.text, c.tolerance.text, +1);
        o.sentence = "the first collision is in [" + lo_text + ", " + tw + "] s: " + both;
        return o;
    }
    // the solver sees no collision by the upper end: refute by certifying safety there
    std::string hi_text = decimal_add(c.time.text, c.tolerance.text, +1);
    if (hi_text.empty()) { o.sentence = "time or tolerance is not a plain decimal"; return o; }
    SweepOut sw = sweep_until_time(X, hi_text.c_str());
    o.witness_json = sweep_json(sw);
    if (sw.result == Sweep::SAFE) {
        o.verdict = Verdict::REFUTED;
        o.sentence = "no collision happens by " + std::string(c.time.text) + " + " + c.tolerance.text + " s: " + sweep_stats(sw);
    } else {
        o.sentence = "the solver finds no collision by the upper end, but that is not certified: " + sweep_undecided(c, sw);
    }
    return o;
}

}  // namespace cl
}  // namespace dv
