// claims_pitch.cpp - min_pitch: feasibility by sweeps, infeasibility by pitch boxes.
#include "claims_common.h"
#include "pitch_jet.h"
#include "tangency.h"
#include "progress.h"
#include <exception>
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

// ---- min_pitch (witness side) ---------------------------------------------------------------

// Feasibility of every pitch in the ball: no collision for any head angle in
// [R / b, theta_start], i.e. on the whole approach up to and including the
// moment the head reaches radius R.
// pitch_text: the pitch as the exact decimal the ball holds (for a certificate).
SweepOut sweep_pitch(Ctx &X, const arb_t pitch, const std::string &pitch_text)
{
    SweepOut o;
    std::string why;
    BallModel bm;
    if (!ball_model_init(bm, X.c, SWEEP_PREC, why)) { o.why = why; return o; }
    ball_model_set_pitch(bm, pitch);
    Ball R, thR;
    need_decimal(R.v, X.c.radius, "claim.radius", 128);
    arb_div(thR.v, R.v, bm.b.v, 128);
    if (!arb_lt(thR.v, bm.theta0.v)) { o.why = "the head starts inside the circle"; return o; }
    if (X.opt.progress) X.opt.progress->begin_phase("feasibility of pitch " + fmt(ball_mid(pitch), 12) + " m");
    o = sweep_head_angles(bm, ball_lo(thR.v), ball_hi(bm.theta0.v), X.opt.budget_seconds - X.elapsed(), sweep_threads(), -1, -1,
                          -1, -1, X.opt.progress, X.opt.time_shift);
    witness_in_range(o, thR.v, bm.theta0.v);
    if (o.result == Sweep::SAFE)  // the boxes, for a certificate (a pitch sweep is never reused)
        X.cert_pitch_sweeps.push_back("{\"pitch\":\"" + json_escape(pitch_text) + "\",\"boxes\":" + sweep_boxes_json(o) + "}");
    return o;
}

// A configuration to try: head at angle theta (decimal), benches k and m.

// Candidates from the solver at the box's middle pitch: the deepest overlaps (any
// pair) it sees between a contact and the head's arrival at R.
constexpr double CANDIDATE_WINDOW = 30.0;
std::vector<Cand> pitch_candidates(Ctx &X, const arb_t box, std::string &why)
{
    const dragon_case_t &c = X.c;
    std::vector<Cand> cands;
    double thR = 2 * M_PI * c.radius.value / ball_lo(box);  // hint; proven later
    // the solver's deepest overlaps at pitch p, between its first contact and R
    auto scan = [&](double p) {
        std::vector<Cand> out;
        dragon_model_t md = c.model;
        md.pitch = p;
        if (dragon_model_check(&md, nullptr, 0, nullptr, 0) != DRAGON_OK) { why = "pitch outside the model"; return out; }
        // Any overlap on the approach is a witness, not only the first: the search
        // looks first at the last CANDIDATE_WINDOW s before the arrival (where the
        // deepest overlaps of a pitch near the critical one are, and a fraction of a
        // run from t = 0), then, if it sees none there, at the whole approach.
        dragon_feasibility_t f{};
        double t_reach = 0;
        bool seen = false;
        if (dragon_head_time_at_radius(&md, c.radius.value, &t_reach) == DRAGON_OK && t_reach > CANDIDATE_WINDOW &&
            dragon_collide_first(&md, t_reach - CANDIDATE_WINDOW, t_reach, 1e-6, &f.hit) == DRAGON_OK) {
            f.t_reach = t_reach;
            seen = true;
        }
        if (!seen && (dragon_pitch_feasible(&md, c.radius.value, 1e-6, &f) != DRAGON_OK || f.feasible)) {
            why = "the solver finds pitch " + fmt(md.pitch, 12) + " feasible";
            return out;
        }
        if (f.hit.t_hi == 0.0) {  // already at the start: the configuration of t = 0, for every pitch of the box
            out.push_back({f.hit.margin_hi, dragon_model_theta_start(&md), f.hit.k, f.hit.m, true});
            return out;
        }
        dragon_state_t *st = dragon_state_alloc(md.benches);
        double t1 = f.t_reach;
        for (int i = 0; i <= 160; ++i) {
            double t = f.hit.t_hi + (t1 - f.hit.t_hi) * (i < 40 ? i * i / 1600.0 * 0.05 : (i - 40) / 120.0);
            if (t > t1) break;
            if (dragon_state_at_time(&md, t, st) != DRAGON_OK) break;
            if (st->theta[0] < thR * (1 + 1e-9)) break;
            dragon_pair_margin_t pm;
            if (dragon_state_min_margin(&md, st, 0.0, &pm) != DRAGON_OK || !(pm.margin < 0)) continue;
            out.push_back({pm.margin, st->theta[0], pm.k, pm.m});
        }
        dragon_state_free(st);
        std::sort(out.begin(), out.end(), [](const Cand &x, const Cand &y) { return x.margin < y.margin; });
        if (out.size() > 4) out.resize(4);
        return out;
    };
    const double pm = ball_mid(box);
    cands = scan(pm);
    if (!cands.empty()) return cands;
    // Just below a tangency the overlap (~1e-13 m) is below what the solver's
    // stepping sees: ask it a little lower, where the same pair overlaps visibly,
    // and move each contact to this pitch by the closest approach in balls
    // (tangency.h): the deepest point of that pass, a candidate for try_candidate.
    std::vector<Cand> lower;
    for (double dp : {1e-9, 1e-8, 1e-7, 1e-6}) {
        lower = scan(pm * (1 - dp));
        if (!lower.empty()) break;
    }
    BallModel bm;
    std::string w2;
    if (lower.empty() || !ball_model_init(bm, c, 128, w2)) return cands;
    Ball p, th, f;
    arb_set_d(p.v, pm);
    ball_model_set_pitch(bm, p.v);
    // the head's arrival at R at this pitch: a pass whose deepest point lies inside the
    // circle overlaps, if at all, at the range's end (a contact at the moment of arrival)
    Ball R, thA;
    arb_set_d(R.v, 0);
    const bool have_R = ball_from_decimal(R.v, c.radius.text, 128);
    arb_div(thA.v, R.v, bm.b.v, 128);
    {  // theta_R is proportional to 1 / pitch: at the box's lowest pitch
        Ball pl, pmb;
        arb_set_d(pl.v, ball_lo(box));
        arb_set_d(pmb.v, pm);
        arb_mul(thA.v, thA.v, pmb.v, 128);
        arb_div(thA.v, thA.v, pl.v, 128);
    }
    for (const Cand &cd : lower) {
        const bool near = closest_approach(bm, cd.theta - 0.05, cd.theta + 0.05, cd.theta, cd.k, cd.m, th.v, f.v);
        if (near && ball_mid(f.v) < 0 && ball_mid(th.v) >= ball_mid(thA.v)) {
            cands.push_back({ball_mid(f.v), ball_mid(th.v), cd.k, cd.m});
            continue;
        }
        if (!have_R) continue;
        // just after the start of the range: theta_R (1 + eps), eps from 2^-50 (a few
        // ulps) to 2^-20, the deepest overlap in balls (try_candidate proves it, and
        // that the angle is on the approach)
        Cand best{0, 0, cd.k, cd.m};
        for (int e = 50; e >= 20; e -= 2) {
            Ball t, fe;
            arb_mul_2exp_si(t.v, thA.v, -e);
            arb_add(t.v, thA.v, t.v, 128);
            arb_get_mid_arb(t.v, t.v);
            if (!clearance_at(bm, t.v, cd.k, cd.m, fe.v)) continue;
            if (ball_mid(fe.v) < best.margin) best = {ball_mid(fe.v), ball_mid(t.v), cd.k, cd.m};
        }
        if (best.margin < 0) cands.push_back(best);
    }
    if (!cands.empty()) why.clear();
    else why = "the solver finds pitch " + fmt(pm, 12) + " feasible, and no pass of the pairs it sees overlapping just below "
               "is proven to overlap here";
    return cands;
}

bool critical_pitch_candidate(Ctx &X, double plo, double phi, arb_t p, std::string &why)
{
    Ball box;
    arb_set_d(box.v, plo);
    std::vector<Cand> cands = pitch_candidates(X, box.v, why);
    BallModel bm;
    if (cands.empty() || !ball_model_init(bm, X.c, 192, why)) return false;
    Ball th, R, thR;
    const bool have_R = ball_from_decimal(R.v, X.c.radius.text, 192);
    for (const Cand &cd : cands) {
        if (critical_pitch(bm, cd.theta, plo, phi, cd.k, cd.m, p, th.v, why)) {
            // a tangency inside the circle (after the head's arrival) does not bound the
            // pitch: there the pair touches at the arrival itself (arrival_pitch)
            BallModel at = bm;
            ball_model_set_pitch(at, p);
            arb_div(thR.v, R.v, at.b.v, 192);
            if (!have_R || ball_mid(th.v) >= ball_mid(thR.v)) return true;
        }
        if (have_R && arrival_pitch(bm, R.v, plo, phi, cd.k, cd.m, p, why)) return true;
    }
    return false;
}

// Proves that every pitch in the ball box collides before the head reaches R:
// for all such pitches the configuration with the head at the decimal angle
// theta* has a proven overlapping pair, and b theta* > R (head still outside the
// circle) with theta* <= 2 pi start_turn, so that configuration occurs on the way
// in (theta decreases continuously from the start to R / b).
bool try_candidate(Ctx &X, const arb_t box, const Cand &cd, PitchBoxProof &out, bool whole_chain, const PitchFloor *floor)
{
    const dragon_case_t &c = X.c;
    std::string why;
    // only benches at least two apart can collide (adjacent ones share a hinge):
    // checked here, not left to the solver's pair filter
    if (cd.k < 0 || cd.m < 0 || cd.k >= c.model.benches || cd.m >= c.model.benches || std::abs(cd.k - cd.m) < 2) return false;
    // the candidate's angle to 17 digits (its double): a contact at the head's arrival at R
    // overlaps only within ~3e-11 rad after theta_R, finer than 12 digits (1e-10 rad)
    char th[64];
    snprintf(th, sizeof th, "%.17g", cd.theta);
    dragon_model_t md = c.model;
    md.pitch = ball_mid(box);
    // a box of pitches is decided by its width, not the precision: 64-bit balls
    // first there (one limb); a single pitch starts at 128 bits and escalates
    for (long prec = arb_is_exact(box) ? 128 : 64; prec <= 256; prec *= 2) {
        BallModel bm;
        if (!ball_model_init(bm, c, prec, why)) return false;
        ball_model_set_pitch(bm, box);
        // benches behind the later of the two do not move them: the chain is solved
        // from the head backwards, so the first max(k, m) + 1 benches suffice
        if (!whole_chain) bm.N = std::max(cd.k, cd.m) + 1;
        Ball T, R, lhs;
        need_decimal(R.v, c.radius, "claim.radius", prec);
        if (cd.at_start) {
            // the start, t = 0: the head at theta_start for every pitch; on the approach
            // for every claimed pitch p >= floor, since floor start_turn >= R holds exactly
            // (floor = R / start_turn itself, or a decimal compared exactly)
            bool ok_cmp = false;
            if (!floor || (!floor->rk && (decimal_cmp_scaled(floor->text.c_str(), c.model.start_turn, c.radius.text, &ok_cmp) < 0 || !ok_cmp)))
                return false;
            arb_set(T.v, bm.theta0.v);
            snprintf(th, sizeof th, "2 pi x %d (the start)", c.model.start_turn);
        } else {
            need_decimal(T.v, std::string(th), "a candidate head angle", prec);
            arb_mul(lhs.v, bm.b.v, T.v, prec);
            // the configuration occurs on the approach, up to and including the moment
            // the head reaches R: R <= b theta* and theta* <= theta_start
            if (!arb_ge(lhs.v, R.v) || !arb_le(T.v, bm.theta0.v)) return false;
        }
        dragon_state_t *hs = dragon_state_alloc(md.benches);
        if (!hs || dragon_chain_solve(&md, cd.at_start ? dragon_model_theta_start(&md) : std::strtod(th, nullptr), -1.0, hs) != DRAGON_OK) {
            dragon_state_free(hs);
            return false;
        }
        GeoResult g;
        if (!arb_is_exact(box)) {
            // in coordinates moving with the pitch (pitch_jet.h): the two benches
            // move together, so far wider pitch boxes are proven this way than by
            // the plain enclosures, which are never tighter
            g = overlap_over_pitch_box(bm, box, T.v, hs->theta, cd.k, cd.m, why, whole_chain);
        }
        if (arb_is_exact(box)) {
            BallState bs;
            bool ok = ball_chain(bm, T.v, hs->theta, bs, why);
            if (!ok) {
                dragon_state_free(hs);
                return false;
            }
            g = decide_benches(bm, bs, cd.k, cd.m);
        }
        dragon_state_free(hs);
        if (g.verdict == Geo::OVERLAP) {
            out.lo = fmt(ball_lo(box), 15);
            if (cd.at_start && floor) out.lo = floor->rk ? "R / start_turn" : floor->text;  // what it proves: from the floor up
            out.hi = fmt(ball_hi(box), 15);
            out.box_lo = fmt(ball_lo(box), 17);
            out.box_hi = fmt(ball_hi(box), 17);
            out.theta = th;
            out.p.k = cd.k;
            out.p.m = cd.m;
            out.p.g = g;
            out.p.prec = prec;
            return true;
        }
        if (g.verdict == Geo::DISJOINT) return false;
        // radii dominated by the box width do not shrink with precision
        if (mag_cmp_2exp_si(arb_radref(box), -70) > 0) return false;
    }
    return false;
}

// The same pair's deepest overlap at pitch md.pitch, near the head angle of cd
// (golden-section search on the solver's margin; a hint only, proven by
// try_candidate). Far cheaper than a fresh pitch_candidates scan, and the contact
// drifts only slowly with the pitch.
bool refine_candidate(const dragon_model_t &md, double radius, const Cand &cd, Cand &out, double p_lo)
{
    if (cd.at_start) {  // the start does not move with the pitch
        out = cd;
        return true;
    }
    dragon_model_t m = md;
    m.benches = std::max(cd.k, cd.m) + 1;  // the benches behind do not move these two
    dragon_state_t *st = dragon_state_alloc(m.benches);
    if (!st) return false;
    // from the head's arrival at R for the lowest pitch of the box (p_lo, else the
    // model's), a few ulps inside: a contact at the moment of arrival overlaps only there
    const double th_arrive = 2 * M_PI * radius / (p_lo > 0 ? p_lo : m.pitch) * (1 + 0x1p-48);
    double th_lo = 2 * M_PI * radius / m.pitch * (1 + 1e-9), th_hi = dragon_model_theta_start(&m);
    if (p_lo > 0) th_lo = th_arrive;
    auto margin = [&](double th) {
        if (dragon_chain_solve(&m, th, -1.0, st) != DRAGON_OK) return (double)INFINITY;
        dragon_rect_t a, b;
        dragon_bench_rect(&m, st, cd.k, &a);
        dragon_bench_rect(&m, st, cd.m, &b);
        return dragon_rect_margin(&a, &b, nullptr);
    };
    double a = std::max(th_lo, cd.theta - 0.3), b = std::min(th_hi, cd.theta + 0.3);
    bool ok = false;
    if (a < b) {
        const double g = 0.6180339887498949;
        double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = margin(x1), f2 = margin(x2);
        for (int i = 0; i < 48; ++i) {
            if (f1 < f2) { b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = margin(x1); }
            else { a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = margin(x2); }
        }
        double th = 0.5 * (a + b), f = margin(th);
        if (p_lo > 0) {  // deepest at the range's end: a contact at the arrival
            const double fe = margin(th_arrive);
            if (fe < 0 && fe <= f) th = th_arrive, f = fe;
        }
        if (f < 0) {
            out = {f, th, cd.k, cd.m};
            ok = true;
        }
    }
    dragon_state_free(st);
    return ok;
}

// Cover [lo, hi] (balls) by pitch boxes proven infeasible (each box for its pitches
// from lo up: lo is the floor of try_candidate's start configurations): an adaptive sweep from
// lo (widen after a success, halve after a failure); the last successful
// configuration is tried first, and after a failure fresh ones from the solver. Consecutive boxes share their exact dyadic end points, so their
// union covers [lo, hi].
bool cover_range(Ctx &X, const arb_t lo, const arb_t hi, const PitchFloor &floor, std::vector<PitchBoxProof> &proofs,
                 std::string &why, double share = 1.0)
{
    const slong P = 256;
    Ball pos, next, box, w, width, wmin;
    arb_set(pos.v, lo);
    arb_sub(width.v, hi, lo, P);
    arb_get_mid_arb(w.v, width.v);
    arb_mul_2exp_si(w.v, w.v, -3);
    arb_mul_2exp_si(wmin.v, w.v, -44);  // the approach to the critical pitch needs boxes ~1e-3 of the distance to it
    std::vector<Cand> last;  // witnesses to try, the last successful one first
    int misses = 0;
    const bool single = arb_is_zero(w.v);  // one pitch (lo == hi): one round of attempts
    while (!X.over_budget()) {
        arb_add(next.v, pos.v, w.v, P);
        arb_get_mid_arb(next.v, next.v);
        bool final = !arb_lt(next.v, hi);
        if (final) arb_set(next.v, hi);
        arb_union(box.v, pos.v, next.v, P);
        PitchBoxProof pb;
        bool ok = false;
        // after a failure, ask the solver for fresh configurations (deepest overlap
        // first) before the old ones: an old witness that still works only for very
        // narrow boxes would otherwise pin the sweep to tiny steps
        if (misses > 0 && !last.empty()) {
            // first the same contacts, moved to this box's middle pitch
            dragon_model_t md = X.c.model;
            md.pitch = ball_mid(box.v);
            for (size_t i = 0; i < last.size() && i < 2 && !ok; ++i) {
                Cand r;
                if (refine_candidate(md, X.c.radius.value, last[i], r, ball_lo(box.v)) && (ok = try_candidate(X, box.v, r, pb, false, &floor)))
                    last.insert(last.begin(), r);
            }
        }
        if (!ok && (misses > 1 || last.empty())) {
            std::vector<Cand> fresh = pitch_candidates(X, box.v, why);
            for (const Cand &cd : last) fresh.push_back(cd);
            if (fresh.size() > 8) fresh.resize(8);
            last.swap(fresh);
        }
        for (size_t i = 0; i < last.size() && !ok; ++i)
            if ((ok = try_candidate(X, box.v, last[i], pb, false, &floor)) && i > 0) std::swap(last[0], last[i]);
        if (last.size() > 8) last.resize(8);
        if (ok) {
            misses = 0;
            proofs.push_back(pb);
            if (X.opt.progress) {
                Ball bw;
                arb_sub(bw.v, next.v, pos.v, P);
                X.opt.progress->add(single ? 1.0 : share * ball_mid(bw.v) / ball_mid(width.v), 1, 1);
            }
            if (final) return true;
            arb_set(pos.v, next.v);
            // a box 1.25 times as wide next: in the approach to the critical pitch
            // the provable width shrinks with the distance to it, and doubling
            // would fail every other box
            arb_mul_2exp_si(w.v, w.v, -2);
            arb_mul_ui(w.v, w.v, 5, P);
        } else {
            ++misses;
            arb_mul_2exp_si(w.v, w.v, -1);
            if (single || arb_lt(w.v, wmin.v)) {
                why = "no overlap could be proven for pitches just above " + fmt(ball_lo(pos.v), 12) +
                      (why.empty() ? "" : " (" + why + ")");
                return false;
            }
        }
    }
    why = "the time budget ran out after " + std::to_string(proofs.size()) + " pitch boxes, at pitch " + fmt(ball_lo(pos.v), 12);
    return false;
}

// The same on both cores: the two halves of [lo, hi] (split at a dyadic point).
bool cover_infeasible(Ctx &X, const arb_t lo, const arb_t hi, const PitchFloor &floor, std::vector<PitchBoxProof> &proofs,
                      std::string &why)
{
    if (X.opt.progress) X.opt.progress->begin_phase("pitch boxes over [" + fmt(ball_mid(lo), 10) + ", " + fmt(ball_mid(hi), 10) + "] m");
    if (sweep_threads() < 2 || arb_equal(lo, hi)) return cover_range(X, lo, hi, floor, proofs, why);
    Ball mid;
    arb_add(mid.v, lo, hi, 256);
    arb_mul_2exp_si(mid.v, mid.v, -1);
    arb_get_mid_arb(mid.v, mid.v);
    std::vector<PitchBoxProof> p2;
    std::string why2;
    bool ok2 = false;
    // no exception may escape the worker (std::terminate) or skip the join: each
    // half's is caught, the worker joined, then the first one rethrown
    std::exception_ptr e1, e2;
    std::thread t([&] {
        try {
            ok2 = cover_range(X, mid.v, hi, floor, p2, why2, 0.5);  // the same floor: every pitch of it is above
        } catch (...) {
            ok2 = false;
            e2 = std::current_exception();
        }
        flint_cleanup();  // free this thread's FLINT/Arb caches
    });
    bool ok1 = false;
    try {
        ok1 = cover_range(X, lo, mid.v, floor, proofs, why, 0.5);
    } catch (...) {
        e1 = std::current_exception();
    }
    t.join();
    if (e1) std::rethrow_exception(e1);
    if (e2) std::rethrow_exception(e2);
    proofs.insert(proofs.end(), p2.begin(), p2.end());
    if (ok1 && !ok2) why = why2;
    return ok1 && ok2;
}

// The boxes for a certificate: each the box proven (its ends to 17 digits), the head's
// angle or "start" (the configuration of t = 0), the pair.
std::string pitch_boxes_cert(const std::vector<PitchBoxProof> &ps)
{
    std::string o = "\"pitch_boxes\":[";
    for (size_t i = 0; i < ps.size(); ++i)
        o += std::string(i ? "," : "") + "{\"lo\":\"" + ps[i].box_lo + "\",\"hi\":\"" + ps[i].box_hi + "\",\"theta\":\"" +
             (ps[i].theta.rfind("2 pi x", 0) == 0 ? std::string("start") : ps[i].theta) + "\",\"pair\":[" +
             std::to_string(ps[i].p.k) + "," + std::to_string(ps[i].p.m) + "]}";
    return o + "]";
}

std::string boxes_json(const std::vector<PitchBoxProof> &ps)
{
    std::ostringstream o;
    o << "[";
    for (size_t i = 0; i < ps.size(); ++i)
        o << (i ? "," : "") << "{\"pitch_lo\":\"" << ps[i].lo << "\",\"pitch_hi\":\"" << ps[i].hi << "\",\"head_theta\":\""
          << ps[i].theta << "\",\"pair\":[" << ps[i].p.k << "," << ps[i].p.m << "],\"precision_bits\":" << ps[i].p.prec
          << ",\"geometry\":" << ps[i].p.g.cert_json << "}";
    o << "]";
    return o.str();
}

Outcome decide_min_pitch(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    const slong P = 256;
    Ball lo, hi;
    plus_minus(c.pitch, "claim.pitch", c.tolerance, P, lo.v, hi.v);
    // The claim's hypotheses, exactly (the loader compared doubles): the range
    // starts at or below pitch - tolerance (from the bench width by default) and,
    // when it has an end, pitch + tolerance lies inside it.
    // The question has an answer for pitches from R / start_turn up (below it the
    // head starts inside the circle) and above the bench width: the default range
    // starts at the larger of the two.
    const bool given = c.range[0].present;
    Ball r0, rk, R;
    need_decimal(R.v, c.radius, "claim.radius", P);
    arb_div_si(rk.v, R.v, c.model.start_turn, P);
    // for the sentences: R / K as written ("5 / 16"), with its value to 12 digits
    const std::string rk_text = std::string(c.radius.text) + " / " + std::to_string(c.model.start_turn) + " = " + fmt(ball_mid(rk.v), 12);
    std::string wfield;
    const dragon_number_t &width = widest_width(c, &wfield);
    need_decimal(r0.v, given ? c.range[0] : width, given ? "claim.range[0]" : wfield.c_str(), P);
    // every comparison with R / start_turn on the exact decimals: x >= R / K is x K >= R
    const long K = c.model.start_turn;
    bool ok1 = true, ok2 = true, ok3 = true;
    const std::string lo_text = decimal_add(c.pitch.text, c.tolerance.text, -1);
    bool from_rk = !given && decimal_cmp_scaled(width.text, K, c.radius.text, &ok1) < 0;  // R / K above the width
    if (from_rk) arb_set(r0.v, rk.v);
    std::string r0_text = given ? c.range[0].text : from_rk ? rk_text : width.text;
    if (given && (decimal_cmp_scaled(c.range[0].text, K, c.radius.text, &ok2) < 0 || !ok2)) {
        o.sentence = "the claim's range starts at " + r0_text + " m, below radius / start_turn = " + rk_text +
                     " m, where the head starts inside the circle: the question has no answer there; start the range at or above it";
        return o;
    }
    if (!ok1 || lo_text.empty() ||
        (from_rk ? decimal_cmp_scaled(lo_text.c_str(), K, c.radius.text, &ok3) < 0 || !ok3 : !arb_le(r0.v, lo.v))) {
        o.sentence = std::string("the claim does not fit its range: ") + (given ? "range[0] = " : from_rk ? "radius / start_turn = " : "the bench width ") + r0_text +
                     " is not proven at or below pitch - tolerance (exact decimals); lower range[0] or the tolerance";
        return o;
    }
    // the covers' floors: the range's start (R / K itself when the range starts there)
    PitchFloor floor_r0, floor_lo;
    floor_r0.rk = from_rk;
    floor_r0.text = from_rk ? "" : r0_text;
    floor_lo.text = lo_text;
    const std::string default_range = from_rk ? " (the default range starts at radius / start_turn = " + rk_text +
                                                    " m, where the head starts on the circle; below it the head starts inside)"
                                              : " (the default range starts at the bench width)";
    if (c.range[1].present) {
        Ball r1;
        need_decimal(r1.v, c.range[1], "claim.range[1]", P);
        if (!arb_le(hi.v, r1.v)) {
            o.sentence = "the claim does not fit its range: pitch + tolerance is not proven at or below range[1] = " +
                         std::string(c.range[1].text) + " (exact decimals)";
            return o;
        }
    }
    // does the solver see the minimum above the whole claimed interval?
    dragon_model_t md = c.model;
    md.pitch = ball_hi(hi.v);
    dragon_feasibility_t f;
    std::string why;
    if (dragon_pitch_feasible(&md, c.radius.value, 1e-6, &f) == DRAGON_OK && !f.feasible) {
        std::vector<PitchBoxProof> proofs;
        if (cover_infeasible(X, lo.v, hi.v, floor_lo, proofs, why)) {
            o.verdict = Verdict::REFUTED;
            o.prec_used = proofs.empty() ? 0 : proofs[0].p.prec;
            const PitchBoxProof &b0 = proofs.front();
            o.sentence = "every pitch in [" + std::string(c.pitch.text) + " - " + c.tolerance.text + ", " + c.pitch.text +
                         " + " + c.tolerance.text + "] is proven infeasible by " + std::to_string(proofs.size()) +
                         " pitch box(es): e.g. for pitches in [" + b0.lo + ", " + b0.hi + "], with the head at theta = " +
                         b0.theta + " rad (still outside " + c.radius.text + " m), " + label(b0.p.k, c.model.benches) +
                         " and " + label(b0.p.m, c.model.benches) + " overlap (" + b0.p.g.how + ")";
            o.witness_json = "{\"infeasible_boxes\":" + boxes_json(proofs) + "}";
            o.cert_json = pitch_boxes_cert(proofs);
            return o;
        }
        o.sentence = "the solver finds the whole interval infeasible but the proof did not close: " + why;
        return o;
    }
    // p + tol feasible?
    SweepOut sf = sweep_pitch(X, hi.v, decimal_add(c.pitch.text, c.tolerance.text, +1));
    std::string stats_json = "\"feasible_above\":" + sweep_json(sf);
    if (sf.result == Sweep::UNDECIDED) {
        o.sentence = "feasibility of pitch + tolerance is not certified: " + sweep_undecided(c, sf);
        o.witness_json = "{" + stats_json + "}";
        return o;
    }
    if (sf.result == Sweep::COLLISION) {
        // is every pitch of the interval infeasible? then the claim is refuted
        std::vector<PitchBoxProof> all;
        std::string why_all;
        if (cover_infeasible(X, lo.v, hi.v, floor_lo, all, why_all)) {
            o.verdict = Verdict::REFUTED;
            o.prec_used = all.empty() ? 0 : all[0].p.prec;
            o.sentence = "every pitch in [" + std::string(c.pitch.text) + " - " + c.tolerance.text + ", " + c.pitch.text +
                         " + " + c.tolerance.text + "] is proven infeasible by " + std::to_string(all.size()) +
                         " pitch box(es) (the solver saw the upper end feasible; the sweep found " +
                         label(sf.k, c.model.benches) + " and " + label(sf.m, c.model.benches) + " overlapping there)";
            o.witness_json = "{" + stats_json + ",\"infeasible_boxes\":" + boxes_json(all) + "}";
            o.cert_json = pitch_boxes_cert(all);
            return o;
        }
        o.sentence = "pitch + tolerance is proven infeasible (" + label(sf.k, c.model.benches) + " and " +
                     label(sf.m, c.model.benches) + " overlap " + sweep_where(sf) + "), although the solver saw it feasible; the claim's upper end needs a feasible pitch";
        o.witness_json = "{" + stats_json + "}";
        return o;
    }
    // p - tol infeasible? Where the solver sees it clearly feasible (its smallest margin
    // sampled above 1e-6 m), its feasibility is tried first: a claim whose lower end is
    // feasible is refuted without a candidate search for overlaps that are not there.
    // Both are proofs; the order changes only what the budget is spent on first, so a
    // lower end near a tangency (where the solver misses overlaps of ~1e-13 m and sees
    // it feasible) keeps the search for infeasible boxes first.
    dragon_model_t ml = c.model;
    ml.pitch = ball_mid(lo.v);
    dragon_feasibility_t fl;
    const bool lo_looks_feasible = dragon_model_check(&ml, nullptr, 0, nullptr, 0) == DRAGON_OK &&
                                   dragon_pitch_feasible(&ml, c.radius.value, 1e-6, &fl) == DRAGON_OK && fl.feasible &&
                                   fl.hit.margin_lo > 1e-6;
    SweepOut sl;
    if (lo_looks_feasible) sl = sweep_pitch(X, lo.v, lo_text);
    std::vector<PitchBoxProof> proofs;
    if ((lo_looks_feasible && sl.result == Sweep::SAFE) || !cover_infeasible(X, lo.v, lo.v, floor_lo, proofs, why)) {
        if (!lo_looks_feasible) sl = sweep_pitch(X, lo.v, lo_text);
        if (sl.result == Sweep::SAFE) {
            o.verdict = Verdict::REFUTED;
            o.sentence = "pitch - tolerance is itself feasible (" + sweep_stats(sl) + "): the minimum lies lower";
            o.witness_json = "{" + stats_json + ",\"feasible_below\":" + sweep_json(sl) + "}";
            return o;
        }
        o.sentence = "pitch + tolerance is proven feasible (" + sweep_stats(sf) + ") but pitch - tolerance is neither proven "
                     "infeasible (" + why + ") nor feasible (" + sweep_undecided(c, sl) + ")";
        o.witness_json = "{" + stats_json + "}";
        return o;
    }
    std::string below = "pitch - tolerance is proven infeasible (head at theta = " + proofs[0].theta + " rad: " +
                        label(proofs[0].p.k, c.model.benches) + " and " + label(proofs[0].p.m, c.model.benches) + " overlap)";
    // Feasibility need not be monotone in the pitch: "the least feasible pitch is
    // above pitch - tolerance" needs every lower pitch of the range proven
    // infeasible, from range[0] or, by default, from the bench width (the model
    // takes pitches above the width only: below it the benches of neighbouring
    // turns cannot lie side by side).
    std::vector<PitchBoxProof> rp;
    if (!cover_infeasible(X, r0.v, lo.v, floor_r0, rp, why)) {
        // a pitch of the range the solver sees feasible, proven feasible, refutes the
        // claim: the least feasible pitch lies below pitch - tolerance (near radius /
        // start_turn the head reaches the circle before any bench can touch)
        for (double f : {1e-6, 1e-3, 1e-2, 0.1, 0.3, 0.5, 0.7, 0.9}) {
            if (X.over_budget()) break;
            Ball q, d, fb;  // a point of the range to try (f only chooses where: qt is proven inside)
            arb_sub(d.v, lo.v, r0.v, P);
            arb_set_d(fb.v, f);
            arb_mul(d.v, d.v, fb.v, P);
            arb_add(q.v, r0.v, d.v, P);
            std::string qt = decimal_round(q.v, 12, +1);
            Ball qb;
            need_decimal(qb.v, qt, "a pitch of the range", P);
            if (!arb_gt(qb.v, r0.v) || !arb_lt(qb.v, lo.v)) continue;
            dragon_model_t mq = c.model;
            mq.pitch = std::strtod(qt.c_str(), nullptr);
            dragon_feasibility_t fq;
            if (dragon_model_check(&mq, nullptr, 0, nullptr, 0) != DRAGON_OK ||
                dragon_pitch_feasible(&mq, c.radius.value, 1e-6, &fq) != DRAGON_OK || !fq.feasible)
                continue;
            SweepOut sq = sweep_pitch(X, qb.v, qt);
            if (sq.result != Sweep::SAFE) continue;
            o.verdict = Verdict::REFUTED;
            o.sentence = "pitch " + qt + " m, in [" + r0_text + ", pitch - tolerance], is proven feasible (" + sweep_stats(sq) +
                         "): the least feasible pitch of the range" + (given ? "" : default_range) + " lies below the claim";
            o.witness_json = "{" + stats_json + ",\"feasible_below\":{\"pitch\":\"" + qt + "\",\"sweep\":" + sweep_json(sq) + "}}";
            return o;
        }
        o.sentence = "pitch + tolerance is feasible and " + below + ", but not every pitch in [" + r0_text +
                     ", pitch - tolerance] is proven infeasible" + (given ? "" : default_range) +
                     ": " + why + "; a narrower range or a larger --budget would decide it";
        o.witness_json = "{" + stats_json + "}";
        return o;
    }
    below += "; every pitch in [" + r0_text + ", pitch - tolerance] is proven infeasible by " + std::to_string(rp.size()) +
             " pitch boxes";
    proofs.insert(proofs.end(), rp.begin(), rp.end());
    o.verdict = Verdict::CERTIFIED;
    o.bracket_lo = decimal_add(c.pitch.text, c.tolerance.text, -1);
    o.bracket_hi = decimal_add(c.pitch.text, c.tolerance.text, +1);
    std::string what = given ? "the least feasible pitch from " + r0_text + " m up"
                             : from_rk ? "the minimum pitch (the least feasible pitch from radius / start_turn = " + r0_text +
                                             " m up: below it the head starts inside the circle)"
                                       : "the minimum pitch (the least feasible pitch from the bench width " + r0_text + " m up)";
    o.sentence = what + " is in (" + std::string(c.pitch.text) + " - " + c.tolerance.text + ", " + c.pitch.text + " + " +
                 c.tolerance.text + "] m: pitch + tolerance is feasible (" + sweep_stats(sf) + "); " + below;
    o.witness_json = "{" + stats_json + ",\"infeasible_boxes\":" + boxes_json(proofs) + "}";
    o.cert_json = pitch_boxes_cert(proofs);
    return o;
}

}  // namespace cl
}  // namespace dv
