// claims_path.cpp - claims on a path (the model's own, or the U-turn): uturn (the U-turn's
// geometry), safe_until and first_collision on the path, max_head_speed.
#include "claims_common.h"
#include "reuse.h"
#include "decimal.h"
#include <flint/flint.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <thread>
#include <vector>
#include "uturn.h"
#include "progress.h"

namespace dv {
namespace cl {

// ---- the U-turn ---------------------------------------------------------------

// r1 + r2 = R sqrt(1 + theta^2) / theta, alpha = 2 atan(theta), length = (r1 + r2)
// alpha (README "The U-turn": tangency at A, the joint and B fixes them), in Arb.
Outcome decide_uturn(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    std::string why;
    for (long prec = 128; prec <= X.opt.max_prec; prec *= 2) {
        BallPath p;
        if (!ball_path_init(p, c.pitch.text, c.radius.text, c.ratio.text, prec, why)) { o.sentence = why; return o; }
        struct Q { const char *name, *field; const dragon_number_t *n; const arb_struct *v; } qs[] = {
            {"length", "claim.length", &c.length, p.length.v}, {"r1", "claim.r1", &c.r1, p.r1.v}, {"r2", "claim.r2", &c.r2, p.r2.v}};
        bool all_in = true, undecided = false;
        std::string refuted, enc;
        for (const Q &q : qs) {
            if (!q.n->present) continue;
            Ball lo, hi;
            plus_minus(*q.n, q.field, c.tolerance, prec, lo.v, hi.v);
            enc += std::string(enc.empty() ? "" : ", ") + q.name + " in " + ball_str(q.v, 15);
            if (arb_le(lo.v, q.v) && arb_le(q.v, hi.v)) continue;
            all_in = false;
            if (arb_lt(q.v, lo.v) || arb_gt(q.v, hi.v)) {
                if (refuted.empty()) refuted = std::string(q.name) + " = " + ball_str(q.v, 15) + " m is outside " + q.n->text + " +- " + c.tolerance.text;
            } else undecided = true;
        }
        o.prec_used = prec;
        std::ostringstream w;
        w << "{\"precision_bits\":" << prec << ",\"length\":\"" << ball_str(p.length.v, 20) << "\",\"r1\":\""
          << ball_str(p.r1.v, 20) << "\",\"r2\":\"" << ball_str(p.r2.v, 20) << "\",\"alpha\":\"" << ball_str(p.alpha.v, 20)
          << "\",\"theta_entry\":\"" << ball_str(p.theta_a.v, 20) << "\"}";
        if (!refuted.empty()) {
            o.verdict = Verdict::REFUTED;
            o.sentence = refuted + " (closed form in " + std::to_string(prec) + "-bit balls)";
            o.witness_json = w.str();
            return o;
        }
        if (all_in) {
            o.verdict = Verdict::CERTIFIED;
            o.bracket_lo = decimal_add(c.length.text, c.tolerance.text, -1);
            o.bracket_hi = decimal_add(c.length.text, c.tolerance.text, +1);
            o.sentence = "proven: " + enc + " m (" + std::to_string(prec) + "-bit balls), each within the tolerance " + c.tolerance.text;
            o.witness_json = w.str();
            return o;
        }
        (void)undecided;
    }
    o.sentence = "an enclosure straddles the claimed interval's end at " + std::to_string(X.opt.max_prec) +
                 " bits; raise --max-prec or change the tolerance";
    return o;
}

// A proven cover's boxes of head positions, for a certificate (certificate.h): each
// [a, b] an exact double in hexadecimal, ascending; none when part of the range was an
// earlier claim's proof. tau: the ratio bound (a ratio cover), or null (collisions).
void cert_cover(Ctx &X, const CoverOut &cv, const arb_struct *tau, const PairFilter &f = PairFilter())
{
    if (cv.result != CoverOut::PROVEN || !cv.reused.empty()) return;
    std::vector<CoverBound> b = cv.bounds;
    std::sort(b.begin(), b.end());
    auto pair = [](int k, int m) { return k >= 0 ? "[" + std::to_string(k) + "," + std::to_string(m) + "]" : std::string("null"); };
    std::string j = std::string("{\"of\":\"") + (tau ? "ratios" : "collisions") + "\",\"ex\":" + pair(f.ex_k, f.ex_m) +
                    ",\"only\":" + pair(f.only_k, f.only_m) + ",\"boxes\":[";
    char t[80];
    for (size_t i = 0; i < b.size(); ++i) {
        std::snprintf(t, sizeof t, "%s[\"%a\",\"%a\"]", i ? "," : "", b[i][0], b[i][1]);
        j += t;
    }
    X.cert_covers.push_back(j + "]}");
}

// cover_path with what earlier claims of this run proved (reuse.h): the stored
// part of [lo, hi] is not covered again, the rest is, and the union is stored
// when the rest is proven. key: reuse_key(c, path pitch text).
CoverOut cover_shared(Ctx &X, const std::string &key, const BallModel &m, const BallPath &p, const arf_t lo, const arf_t hi,
                      const arb_struct *tau)
{
    const double qlo = arf_get_d(lo, ARF_RND_FLOOR), qhi = arf_get_d(hi, ARF_RND_CEIL);  // hull of the query
    const double ilo = arf_get_d(lo, ARF_RND_CEIL), ihi = arf_get_d(hi, ARF_RND_FLOOR);  // inside it
    double a = 0, b = 0, mu = 0;
    std::string owner;
    if (!X.opt.reuse || !reuse_uturn(key, tau, qlo, qhi, a, b, mu, &owner))
    {
        CoverOut cv = cover_path(m, p, lo, hi, tau, X.opt.budget_seconds - X.elapsed(), 2, X.opt.progress);
        if (cv.result == CoverOut::PROVEN && X.opt.reuse) reuse_uturn_store(key, tau, ilo, ihi, cv.bounds, X.c.id);
        cert_cover(X, cv, tau);
        return cv;
    }
    // [a, b] (doubles, exact) is proven; cover [lo, a] and [b, hi] where they are not empty
    CoverOut total;
    total.result = CoverOut::PROVEN;
    total.max_upper = mu;
    total.bounds.push_back({a, b, mu});
    char note[200];
    snprintf(note, sizeof note, "head positions [%.17g, %.17g] m were proven by the earlier claim ", a, b);
    total.reused = note + owner + " of this run";
    total.reused_from = owner;
    X.reused.push_back(owner);
    arf_t ea, eb;
    arf_init(ea);
    arf_init(eb);
    arf_set_d(ea, a);
    arf_set_d(eb, b);
    for (int part = 0; part < 2; ++part) {
        const arf_struct *pl = part ? eb : lo, *ph = part ? hi : ea;
        if (arf_cmp(pl, ph) >= 0) continue;  // empty: the stored range reaches past this end
        CoverOut cv = cover_path(m, p, pl, ph, tau, X.opt.budget_seconds - X.elapsed(), 2, X.opt.progress);
        total.boxes += cv.boxes;
        total.splits += cv.splits;
        total.seconds += cv.seconds;
        total.pair_certs += cv.pair_certs;
        if (cv.result != CoverOut::PROVEN) {
            cv.boxes = total.boxes;
            cv.splits = total.splits;
            cv.seconds = total.seconds;
            cv.reused = total.reused;
            cv.reused_from = total.reused_from;
            arf_clear(ea);
            arf_clear(eb);
            return cv;
        }
        total.max_upper = std::fmax(total.max_upper, cv.max_upper);
        total.bounds.insert(total.bounds.end(), cv.bounds.begin(), cv.bounds.end());
    }
    arf_clear(ea);
    arf_clear(eb);
    reuse_uturn_store(key, tau, std::fmin(a, ilo), std::fmax(b, ihi), total.bounds, X.c.id);
    return total;
}

// The key of a cover on the claim's path (reuse.h): the model's texts, and the path's
// (the model's own pieces are in reuse_key; the U-turn's pitch, radius and ratio here).
std::string path_key(const dragon_case_t &c, const PathCtx &x, const char *uturn_pitch)
{
    return x.own ? reuse_key(c) + "|onpath" : reuse_key(c, uturn_pitch);
}

// The exact window of head positions [s_head + v t0, s_head + v t1] and its outward
// arf ends (the cover's), for decimal instants t0 <= t1.
void head_window(const PathCtx &x, const dragon_number_t &t0, const char *f0, const dragon_number_t &t1, const char *f1,
                 Ball &s_from, Ball &s_to, arf_t lo, arf_t hi, slong prec)
{
    head_position(x, t0, f0, s_from.v, prec);
    head_position(x, t1, f1, s_to.v, prec);
    arb_get_lbound_arf(lo, s_from.v, prec);
    arb_get_ubound_arf(hi, s_to.v, prec);
}

// A collision cover's sentence and witness for a window of instants (text).
void collision_cover_outcome(const dragon_case_t &c, const PathCtx &x, const CoverOut &cv, const std::string &window,
                             Outcome &o, std::ostringstream &w)
{
    w << "{\"boxes\":" << cv.boxes << ",\"splits\":" << cv.splits << ",\"pair_certificates\":" << cv.pair_certs
      << ",\"seconds\":" << fmt(cv.seconds, 4);
    if (cv.result == CoverOut::PROVEN) {
        o.verdict = Verdict::CERTIFIED;
        o.sentence = "no two benches touch " + x.where + " at any t in " + window + ": " +
                     (cv.boxes == 0 && !cv.reused.empty()
                          ? cv.reused
                          : std::to_string(cv.boxes) + " boxes of head positions, " + std::to_string(cv.pair_certs) +
                                " pair certificates, " + std::to_string(cv.splits) + " splits, " + fmt(cv.seconds, 3) + " s" +
                                (cv.reused.empty() ? "" : "; " + cv.reused));
    } else if (cv.result == CoverOut::EXCEEDED) {
        o.verdict = Verdict::REFUTED;
        const std::string t_of = x.own ? "t = (s0 - head) / v" : "t = s0 / v";
        std::string where = cv.witness_box[0] == cv.witness_box[1]
                                ? "at head position s0 = " + fmt(cv.witness_box[0], 17) + " m (" + t_of + ")"
                                : "for every head position in [" + fmt(cv.witness_box[0], 15) + ", " +
                                      fmt(cv.witness_box[1], 15) + "] m";
        o.sentence = label(cv.witness_k, c.model.benches) + " and " + label(cv.witness_m, c.model.benches) + " overlap " + x.where +
                     " " + where + ", inside " + window + " (" + cv.witness_ratio + ")";
        double sh = x.own ? c.path_text.head.value : 0;
        w << ",\"path\":\"" << (x.own ? "model" : "uturn") << "\",\"pair\":[" << cv.witness_k << "," << cv.witness_m
          << "],\"head_positions\":[" << fmt(cv.witness_box[0], 17) << "," << fmt(cv.witness_box[1], 17)
          << "],\"time\":" << fmt((cv.witness_s - sh) / c.model.head_speed, 17);
        if (!cv.cert.empty()) w << ",\"geometry\":" << cv.cert;
    } else {
        o.sentence = "not certified: " + cv.why + "; a larger --budget would decide it";
    }
    w << "}";
}

// A collision cover of the window [t0, t1] of instants: head positions from the
// exact window rounded outward; an overlap found only in the rounding margin
// witnesses nothing.
// past_end: the cover runs on beyond the window's end by 2^-30 (1 + |s|) m, so that
// "safe over the window" implies a first collision strictly after it (on a path the
// overlap set need not be closed where the first point behind jumps).
CoverOut collision_cover(Ctx &X, const PathCtx &x, const dragon_number_t &t0, const char *f0, const dragon_number_t &t1,
                         const char *f1, const char *phase, const PairFilter &filter = PairFilter(), bool past_end = false)
{
    const slong prec = 128;
    Ball s_from, s_to;
    arf_t lo, hi;
    arf_init(lo);
    arf_init(hi);
    head_window(x, t0, f0, t1, f1, s_from, s_to, lo, hi, prec);
    if (past_end) {
        arf_t e;
        arf_init(e);
        arf_abs(e, hi);
        arf_add_ui(e, e, 1, 64, ARF_RND_UP);
        arf_mul_2exp_si(e, e, -30);
        arf_add(hi, hi, e, 64, ARF_RND_UP);
        arf_clear(e);
    }
    if (X.opt.progress) X.opt.progress->begin_phase(phase);
    std::string key = path_key(X.c, x, X.c.model_text.pitch.text);
    CoverOut cv;
    if (filter.active()) {
        // a filtered cover proves less than "no pair touches": not stored, not reused
        cv = cover_path(x.m, x.p, lo, hi, nullptr, X.opt.budget_seconds - X.elapsed(), 2, X.opt.progress, filter);
        cert_cover(X, cv, nullptr, filter);
    } else {
        cv = cover_shared(X, key, x.m, x.p, lo, hi, nullptr);
    }
    arf_clear(lo);
    arf_clear(hi);
    if (cv.result == CoverOut::EXCEEDED && !box_meets(cv.witness_box[0], cv.witness_box[1], s_from.v, s_to.v)) {
        cv.result = CoverOut::UNDECIDED;
        cv.why = "the only overlap found (head positions [" + fmt(cv.witness_box[0], 17) + ", " + fmt(cv.witness_box[1], 17) +
                 "] m) lies in the rounding margin outside the claimed window, so it witnesses nothing";
    }
    return cv;
}

// safe_until on a path: no two non-adjacent benches touch for t in [from, time],
// i.e. for head positions s0 in [s_head + v from, s_head + v time], by the collision
// cover (cover.h) in 64-bit balls.
Outcome decide_safe_path(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    PathCtx x;
    if (!path_ctx(c, c.model_text.pitch.text, SWEEP_PREC, x, o.sentence)) return o;
    CoverOut cv = collision_cover(X, x, c.from, "claim.from", c.time, "claim.time", x.own ? "safety on the path" : "safety on the U-turn");
    std::ostringstream w;
    collision_cover_outcome(c, x, cv, "[" + std::string(c.from.text) + ", " + c.time.text + "] s", o, w);
    o.witness_json = w.str();
    return o;
}

// first_collision on the model's path: T* = the first instant t >= 0 at which two
// non-adjacent benches touch. Certified by a proven overlap at a decimal instant t_w
// <= time + tolerance and the collision cover of [0, time - tolerance] (nothing to
// prove when that end is 0); refuted by an overlap proven before time - tolerance
// (> 0), or by the cover of [0, time + tolerance].
Outcome decide_first_collision_path(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    PathCtx x;
    if (!path_ctx(c, c.model_text.pitch.text, SWEEP_PREC, x, o.sentence)) return o;
    Ball lo, hi;
    plus_minus(c.time, "claim.time", c.tolerance, 128, lo.v, hi.v);
    std::string lo_text = decimal_add(c.time.text, c.tolerance.text, -1), hi_text = decimal_add(c.time.text, c.tolerance.text, +1);
    if (lo_text.empty() || hi_text.empty()) { o.sentence = "time or tolerance is not a plain decimal"; return o; }
    // the sign of the exact lower end (a ball of it can straddle 0 when it is tiny)
    const bool lo_positive = decimal_positive(lo_text);
    dragon_number_t zero{}, t_lo{}, t_hi{};
    zero.present = t_lo.present = t_hi.present = 1;
    snprintf(zero.text, sizeof zero.text, "0");
    snprintf(t_lo.text, sizeof t_lo.text, "%s", lo_text.c_str());
    snprintf(t_hi.text, sizeof t_hi.text, "%s", hi_text.c_str());
    dragon_collision_t hit;
    double stol = std::max(1e-12, std::min(1e-9, c.tolerance.value / 8));
    dragon_status s = dragon_collide_first(&c.model, 0.0, ball_hi(hi.v) + 1.0, stol, &hit);
    if (s == DRAGON_OK && lo_positive && hit.t_hi < ball_lo(lo.v)) {
        std::string tw;
        PairProof pp;
        if (witness_collision(X, hit.t_hi, -1.0, lo, tw, pp, nullptr, hit.k, hit.m, true)) {
            o.verdict = Verdict::REFUTED;
            o.prec_used = pp.prec;
            o.sentence = "the first collision is earlier than " + lo_text + " s: " + overlap_sentence(c, tw, pp) +
                         "; the first contact is near [" + fmt(hit.t_lo, 16) + ", " + fmt(hit.t_hi, 16) + "] s";
            o.witness_json = pair_witness_json(tw, pp);
            return o;
        }
        o.sentence = "the solver's collision at " + fmt(hit.t_hi, 13) + " s lies before the claimed interval, but no overlap could be proven";
        return o;
    }
    if (s == DRAGON_OK && hit.t_hi <= ball_lo(hi.v)) {
        std::string tw;
        PairProof pp;
        if (!witness_collision(X, hit.t_hi, -1.0, hi, tw, pp, nullptr, hit.k, hit.m)) {
            o.sentence = "the solver's collision at " + fmt(hit.t_hi, 13) + " s could not be proven by the upper end";
            return o;
        }
        CoverOut cv;
        if (lo_positive) cv = collision_cover(X, x, zero, "0", t_lo, "claim.time - claim.tolerance", "safety before the first collision");
        else cv.result = CoverOut::PROVEN;
        std::ostringstream w;
        w << "{\"collision\":" << pair_witness_json(tw, pp) << ",\"safe_before\":{\"boxes\":" << cv.boxes
          << ",\"pair_certificates\":" << cv.pair_certs << "}}";
        o.witness_json = w.str();
        if (cv.result == CoverOut::EXCEEDED) {
            // T* < lo needs an overlap strictly before lo: the box's start proven below s(lo)
            Ball s_lo, a;
            head_position(x, t_lo, "claim.time - claim.tolerance", s_lo.v, 128);
            arb_set_d(a.v, cv.witness_box[0]);
            if (!arb_lt(a.v, s_lo.v)) {
                o.sentence = overlap_sentence(c, tw, pp) + ", and an overlap is proven at the lower end itself (head position " +
                             fmt(cv.witness_box[0], 17) + " m), not before it: T* <= " + lo_text + " s only";
                return o;
            }
            Outcome r;
            std::ostringstream w2;
            collision_cover_outcome(c, x, cv, "[0, " + lo_text + "] s", r, w2);
            o.verdict = Verdict::REFUTED;
            o.sentence = "a collision before " + lo_text + " s is proven: " + r.sentence;
            o.witness_json = w2.str();
            return o;
        }
        if (cv.result != CoverOut::PROVEN) {
            o.sentence = overlap_sentence(c, tw, pp) + ", but safety before the lower end is not certified: " + cv.why +
                         "; a larger --budget would decide it";
            return o;
        }
        // the chain is continuous from the lower end to the witness: a first point behind
        // that switches to a nearer stretch of the path (a path that comes back within a
        // bench of itself) makes an "overlap" no contact leads to. The ratio cover proves
        // every handle the first point behind, a continuous function of s0, on each box
        // (interval Newton's unique root with F' != 0), so on all of [lo, t_w].
        {
            dragon_number_t t_w{};
            t_w.present = 1;
            snprintf(t_w.text, sizeof t_w.text, "%s", tw.c_str());
            Ball s_a, s_b, big;
            arf_t ca, cb;
            arf_init(ca);
            arf_init(cb);
            head_window(x, lo_positive ? t_lo : zero, "claim.time - claim.tolerance", t_w, "the witness instant", s_a, s_b, ca, cb, 128);
            arb_set_ui(big.v, 1000000);
            CoverOut cc = cover_path(x.m, x.p, ca, cb, big.v, X.opt.budget_seconds - X.elapsed(), 2, X.opt.progress);
            cert_cover(X, cc, big.v);
            arf_clear(ca);
            arf_clear(cb);
            if (cc.result != CoverOut::PROVEN) {
                o.sentence = overlap_sentence(c, tw, pp) + ", but the chain is not proven continuous from " + lo_text + " s to then (" +
                             (cc.result == CoverOut::EXCEEDED ? "a speed ratio above 1e6" : cc.why) +
                             "): a handle may jump to a nearer stretch of the path, where it comes back within a bench of itself; "
                             "a claim before the jump, or a path whose turns are wider than half the bench spacing, would decide it";
                return o;
            }
        }
        std::string both = (lo_positive ? "no collision for t in [0, " + lo_text + "] s " + x.where + " (" +
                                              (cv.boxes == 0 && !cv.reused.empty() ? cv.reused
                                                                                     : std::to_string(cv.boxes) + " boxes of head positions, " +
                                                                                           std::to_string(cv.pair_certs) + " pair certificates, " +
                                                                                           fmt(cv.seconds, 3) + " s") + ")"
                                        : std::string("T* >= 0, the claimed lower end")) +
                           " and " + overlap_sentence(c, tw, pp);
        if (c.has_pair) {
            int k = std::min(c.pair[0], c.pair[1]), m = std::max(c.pair[0], c.pair[1]);
            dragon_number_t t_w{};
            t_w.present = 1;
            snprintf(t_w.text, sizeof t_w.text, "%s", tw.c_str());
            if (k != pp.k || m != pp.m) {
                // the claimed pair must not touch before the witness instant
                CoverOut cp = collision_cover(X, x, zero, "0", t_w, "the witness instant", "the claimed pair", PairFilter{-1, -1, k, m});
                if (cp.result == CoverOut::PROVEN) {
                    o.verdict = Verdict::REFUTED;
                    o.sentence = "the first collision is in the claimed interval but not between " + label(k, c.model.benches) +
                                 " and " + label(m, c.model.benches) + ": they stay apart up to " + tw + " s, while " + both;
                } else {
                    o.sentence = both + "; which pair touches first is not decided (" + cp.why + ")";
                }
                return o;
            }
            // no other pair may touch in [lo, t_w] (before lo none touches at all)
            CoverOut co = collision_cover(X, x, lo_positive ? t_lo : zero, "claim.time - claim.tolerance", t_w, "the witness instant",
                                          "the other pairs", PairFilter{k, m, -1, -1});
            if (co.result != CoverOut::PROVEN) {
                o.sentence = both + "; that no other pair touches first is not certified (" +
                             (co.result == CoverOut::EXCEEDED ? "another pair overlaps before the witness" : co.why) + ")";
                return o;
            }
            both += "; no other pair touches up to " + tw + " s";
        }
        o.verdict = Verdict::CERTIFIED;
        o.bracket_lo = lo_text;
        o.bracket_hi = hi_text;
        o.sentence = "the first collision is in [" + lo_text + ", " + tw + "] s: " + both;
        return o;
    }
    // the solver sees no collision by the upper end: refute by certifying safety there
    // (and a hair beyond it: then T* > hi strictly)
    CoverOut cv = collision_cover(X, x, zero, "0", t_hi, "claim.time + claim.tolerance", "safety up to the upper end", PairFilter(), true);
    std::ostringstream w;
    Outcome r;
    collision_cover_outcome(c, x, cv, "[0, " + hi_text + "] s", r, w);
    o.witness_json = w.str();
    if (cv.result == CoverOut::PROVEN) {
        o.verdict = Verdict::REFUTED;
        o.sentence = "no collision happens by " + hi_text + " s: " + r.sentence;
    } else if (cv.result == CoverOut::EXCEEDED) {
        o.sentence = "the solver finds no collision by the upper end, but the cover proves one: " + r.sentence +
                     "; the first collision is then earlier, but this run did not locate it";
    } else {
        o.sentence = "the solver finds no collision by the upper end, but that is not certified: " + cv.why;
    }
    return o;
}

// The largest head speed in high precision (a candidate, never trusted): the
// solver's peak, then the secant method on dR_k / ds0 = 0 for the peak handle in
// 192-bit balls (the chain's own derivative, path_chain), and limit / |R_k| there.
bool speed_limit_candidate(const dragon_case_t &c, arb_t v_out, std::string &why)
{
    PathCtx x;
    if (!path_ctx(c, c.pitch.text, 192, x, why)) return false;
    const BallPath &p = x.p;
    const BallModel &m = x.m;
    dragon_model_t dm = c.model;
    if (!x.own) dm.pitch = c.pitch.value;
    dm.head_speed = 1;
    dragon_maxspeed_t pk;
    double v = c.speed.value, sh = x.own ? c.path_text.head.value : 0;
    if (dragon_path_max_ratio(&dm, &p.dpath, sh, c.window[0].value * v, c.window[1].value * v, 0.05, c.limit.value, &pk) != DRAGON_OK) {
        why = "the solver found no speed peak";
        return false;
    }
    const double s_star = sh + 0.5 * (pk.t_lo + pk.t_hi);  // at head speed 1, s = s_head + t
    // the chain at the peak: which handle peaks (not needed at the window's end, where a
    // spike's top may be too near a singular configuration for the chain to be proven)
    PathChain at;
    const bool at_ok = path_chain_at(m, p, s_star, at, why);
    int kb = 0;
    for (size_t k = 1; at_ok && k < at.R.size(); ++k)
        if (std::fabs(ball_mid(at.R[k].v)) > std::fabs(ball_mid(at.R[kb].v))) kb = (int)k;
    // The peak at the window's end (found by the atlas: a U-turn whose speed ratio spikes
    // just outside the window, ratio 2.2 and up, circles of 4.0-4.2 m): the limit is then
    // where the end of the window, moving with the speed, meets the spike's flank,
    // v max_k |R_k(s_head + w v)| = limit, not a maximum of R: bisection on v, in balls (a
    // candidate: the claim it seeds is proven). The limit is the first constraint crossed:
    // the smaller of this and the interior peak's candidate below.
    Ball ve;
    bool have_edge = false;
    for (int side = 1; side >= 0; --side) {
        const double w = c.window[side].value, edge = sh + w * v;
        if (w == 0) continue;
        // the solver's peak within its scan step (0.05 m) of the end, or the ratio at the end
        // itself near limit / v (a spike's flank the scan stepped over)
        bool at_edge = std::fabs(s_star - edge) < 0.06;
        if (!at_edge) {  // a finer scan of the last and next 6 cm (step 1 mm, zoomed to 5e-7 m)
            dragon_maxspeed_t pe;
            at_edge = dragon_path_max_ratio(&dm, &p.dpath, sh, edge - 0.06 - sh, edge + 0.06 - sh, 0.001, c.limit.value, &pe) == DRAGON_OK &&
                      v * pe.ratio_hi >= 0.9 * c.limit.value;
        }
        if (!at_edge) continue;
        Ball L, W, SH, va, vb, Fa, num, sv;
        need_decimal(L.v, c.limit, "claim.limit", 192);
        need_decimal(W.v, c.window[side], side ? "claim.window[1]" : "claim.window[0]", 192);
        arb_set(SH.v, x.s_head.v);
        auto F = [&](const arb_t vv, arb_t out) {
            arb_mul(sv.v, W.v, vv, 192);
            arb_add(sv.v, sv.v, SH.v, 192);
            PathChain ch;
            if (!path_chain(m, p, sv.v, nullptr, ch, why) || ch.R.empty()) return false;
            // the largest ratio of any handle there (by midpoints: a hint)
            size_t kmax = 0;
            for (size_t k = 1; k < ch.R.size(); ++k)
                if (std::fabs(ball_mid(ch.R[k].v)) > std::fabs(ball_mid(ch.R[kmax].v))) kmax = k;
            arb_abs(out, ch.R[kmax].v);
            arb_mul(out, out, vv, 192);
            arb_sub(out, out, L.v, 192);
            return true;
        };
        // bisection, not the secant: past a spike's top F falls again, and the limit is the
        // first crossing (the rising flank). A bracket [va, vb] with F(va) < 0 < F(vb) around
        // the solver's limit, then 160 halvings on midpoints.
        // where the chain cannot be proven the bench is at the spike's singular top: past
        // the crossing (a hint either way)
        auto sign = [&](double vv) {
            Ball t, f;
            arb_set_d(t.v, vv);
            return !F(t.v, f.v) || ball_mid(f.v) > 0 ? 1 : -1;
        };
        double lo = v, hi = v;
        int sh_ = sign(hi), sl = sign(lo);
        for (double d = 1e-13; sh_ < 0 && d < 1e-3; d *= 2) sh_ = sign(hi = v * (1 + d));
        for (double d = 1e-13; sl > 0 && d < 1e-3; d *= 2) sl = sign(lo = v * (1 - d));
        if (!(sl < 0 && sh_ > 0)) continue;  // no crossing at this end near the solver's limit
        arb_set_d(va.v, lo);
        arb_set_d(vb.v, hi);
        for (int it = 0; it < 160; ++it) {
            arb_add(num.v, va.v, vb.v, 192);
            arb_mul_2exp_si(num.v, num.v, -1);
            if (!F(num.v, Fa.v) || ball_mid(Fa.v) > 0) arb_set(vb.v, num.v);
            else arb_set(va.v, num.v);
        }
        arb_set(ve.v, vb.v);
        have_edge = true;
        break;
    }
    // the interior peak: the secant on dR/ds0 = 0 for its handle, limit / R there
    auto interior = [&]() -> bool {
        Ball S0, S1, f0, f1, R, num, den;
        auto slope = [&](const arb_t s, arb_t f) {
            PathChain ch;
            if (!path_chain(m, p, s, nullptr, ch, why) || kb >= (int)ch.R.size()) return false;
            arb_set(R.v, ch.R[kb].v);
            arb_set(f, ch.dR[kb].v);
            if (arb_is_negative(R.v)) { arb_neg(R.v, R.v); arb_neg(f, f); }  // the speed ratio is |R|
            return true;
        };
        arb_set_d(S0.v, s_star);
        arb_set_d(S1.v, s_star + 1e-6);
        if (!slope(S0.v, f0.v) || !slope(S1.v, f1.v)) return false;
        for (int it = 0; it < 40; ++it) {
            arb_get_mid_arb(f0.v, f0.v);
            arb_get_mid_arb(f1.v, f1.v);
            arb_sub(den.v, f1.v, f0.v, 192);
            if (!arb_is_nonzero(den.v)) break;
            arb_sub(num.v, S1.v, S0.v, 192);
            arb_mul(num.v, num.v, f1.v, 192);
            arb_div(num.v, num.v, den.v, 192);
            arb_get_mid_arb(num.v, num.v);
            arb_swap(S0.v, S1.v);
            arb_swap(f0.v, f1.v);
            arb_sub(S1.v, S0.v, num.v, 192);
            arb_get_mid_arb(S1.v, S1.v);
            if (!(std::fabs(ball_mid(S1.v) - s_star) < 0.05)) { why = "the secant left the solver's peak"; return false; }
            if (!slope(S1.v, f1.v)) return false;
            if (arb_is_zero(num.v) || arf_cmpabs_2exp_si(arb_midref(num.v), -170) < 0) break;
        }
        Ball L;
        need_decimal(L.v, c.limit, "claim.limit", 192);
        arb_div(v_out, L.v, R.v, 192);
        arb_get_mid_arb(v_out, v_out);
        return true;
    };
    if (!at_ok || !interior()) {
        if (!have_edge) return false;
        arb_set(v_out, ve.v);
        return true;
    }
    if (have_edge && arf_cmp(arb_midref(ve.v), arb_midref(v_out)) < 0) arb_set(v_out, ve.v);
    return true;
}


// max_head_speed: (1) at speed v - tol every ratio v_k / v_0 < limit / (v - tol) for
// every head position of the window (cover_ratio), and (2) at v + tol some handle
// exceeds the limit inside its window (a proven point). Head at s = s_head + speed * t
// (s_head = 0 on the U-turn).
Outcome decide_max_head_speed(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    std::string why;
    const slong prec = 128;
    PathCtx x, x64;
    if (!path_ctx(c, c.pitch.text, prec, x, why) || !path_ctx(c, c.pitch.text, SWEEP_PREC, x64, why)) {
        o.sentence = why;
        return o;
    }
    const BallPath &p = x.p, &p64 = x64.p;
    const BallModel &m = x.m, &m64 = x64.m;
    const std::string key = path_key(c, x, c.pitch.text);
    Ball vlo, vhi, L, w0, w1, tau1, tau2, e, x_lo, x_hi;
    plus_minus(c.speed, "claim.speed", c.tolerance, prec, vlo.v, vhi.v);
    need_decimal(L.v, c.limit, "claim.limit", prec);
    need_decimal(w0.v, c.window[0], "claim.window[0]", prec);
    need_decimal(w1.v, c.window[1], "claim.window[1]", prec);
    // the window must hold t = 0 exactly (the loader compared doubles): only then do
    // the windows of head positions grow with the speed
    if (!arb_is_nonpositive(w0.v) || !arb_is_nonnegative(w1.v)) {
        o.sentence = "the window [" + std::string(c.window[0].text) + ", " + c.window[1].text +
                     "] is not proven to contain 0 s (exact decimals); no largest head speed is defined over it";
        return o;
    }
    arb_div(tau1.v, L.v, vlo.v, prec);
    arb_div(tau2.v, L.v, vhi.v, prec);
    // head positions s_head + v w (s_head = 0 on the U-turn)
    auto pos = [&](arb_t out, const arb_t v, const arb_t w) {
        arb_mul(out, v, w, prec);
        arb_add(out, out, x.s_head.v, prec);
    };
    // the exact window of head positions at speed - tolerance (where excess refutes)
    pos(x_lo.v, vlo.v, w0.v);
    pos(x_hi.v, vlo.v, w1.v);
    // windows of head positions: [v w0, v w1]; outer ends for the cover, inner for the witness
    arf_t c_lo, c_hi, i_lo, i_hi;
    arf_init(c_lo); arf_init(c_hi); arf_init(i_lo); arf_init(i_hi);
    pos(e.v, vlo.v, w0.v);
    arb_get_lbound_arf(c_lo, e.v, prec);
    pos(e.v, vlo.v, w1.v);
    arb_get_ubound_arf(c_hi, e.v, prec);
    pos(e.v, vhi.v, w0.v);
    arb_get_ubound_arf(i_lo, e.v, prec);
    pos(e.v, vhi.v, w1.v);
    arb_get_lbound_arf(i_hi, e.v, prec);
    auto done = [&]() { arf_clear(c_lo); arf_clear(c_hi); arf_clear(i_lo); arf_clear(i_hi); };
    // the solver's peak as the witness candidate
    dragon_model_t dm = c.model;
    if (!x.own) dm.pitch = c.pitch.value;
    dm.head_speed = 1;
    dragon_maxspeed_t pk;
    const double sh = x.own ? c.path_text.head.value : 0;  // a hint's offset only
    double s_from = std::fmin(c.window[0].value * (c.speed.value - c.tolerance.value), c.window[0].value * (c.speed.value + c.tolerance.value));
    double s_to = std::fmax(c.window[1].value * (c.speed.value - c.tolerance.value), c.window[1].value * (c.speed.value + c.tolerance.value));
    if (dragon_path_max_ratio(&dm, &p.dpath, sh, s_from, s_to, 0.05, c.limit.value, &pk) != DRAGON_OK) {
        o.sentence = "the solver found no speed peak to test";
        done();
        return o;
    }
    double s_star = sh + 0.5 * (pk.t_lo + pk.t_hi);
    PathChain at;
    if (!path_chain_at(m, p, s_star, at, why)) {
        o.sentence = "the chain at the solver's peak cannot be enclosed: " + why;
        done();
        return o;
    }
    // the speed ratio is |R_k| (R_k = ds_k / ds0 may be negative): the peak handle by it
    std::vector<Ball> absr(at.ratio.size());
    for (size_t k = 0; k < at.ratio.size(); ++k) arb_abs(absr[k].v, at.ratio[k].v);
    int kb = 0;
    for (size_t k = 1; k < absr.size(); ++k)
        if (ball_lo(absr[k].v) > ball_lo(absr[kb].v)) kb = (int)k;
    const arb_struct *W = absr[kb].v;
    arf_t sf;
    arf_init(sf);
    arf_set_d(sf, s_star);
    bool in_inner = arf_cmp(sf, i_lo) >= 0 && arf_cmp(sf, i_hi) <= 0;
    bool in_cover = box_meets(s_star, s_star, x_lo.v, x_hi.v);  // exact window, not the outer one
    arf_clear(sf);
    std::ostringstream peak;
    peak << "\"peak\":{\"s0\":" << fmt(s_star, 17) << ",\"handle\":" << kb << ",\"ratio\":\"" << ball_str(W, 15) << "\"}";
    std::string hl = hlabel(kb, c.model.benches);
    if (in_cover && arb_gt(W, tau1.v)) {
        o.verdict = Verdict::REFUTED;
        o.sentence = "at speed " + std::string(c.speed.text) + " - " + c.tolerance.text + " m/s " + hl + " already exceeds " +
                     c.limit.text + " m/s: its speed ratio at head position s0 = " + fmt(s_star, 17) + " m is " + ball_str(W, 20) +
                     " > limit / (speed - tolerance)";
        o.witness_json = "{" + peak.str() + "}";
        done();
        return o;
    }
    bool part2 = in_inner && arb_gt(W, tau2.v);
    std::string up_ratio = ball_str(W, 20), up_why, up_json;  // the upper end's witness: the peak, or the cover's excess
    double up_s = s_star;
    if (!part2) {
        // maybe even v + tol is safe: prove it over its whole window
        arf_t o_lo, o_hi;
        arf_init(o_lo); arf_init(o_hi);
        pos(e.v, vhi.v, w0.v);
        arb_get_lbound_arf(o_lo, e.v, prec);
        pos(e.v, vhi.v, w1.v);
        arb_get_ubound_arf(o_hi, e.v, prec);
        // a hair beyond the window at both ends: the ratios stay below the bound a little
        // past it, so a speed a little above speed + tolerance is safe too
        for (arf_struct *e : {o_lo, o_hi}) {
            arf_t d;
            arf_init(d);
            arf_abs(d, e);
            arf_add_ui(d, d, 1, 64, ARF_RND_UP);
            arf_mul_2exp_si(d, d, -30);
            if (e == o_lo) arf_sub(e, e, d, 64, ARF_RND_DOWN);
            else arf_add(e, e, d, 64, ARF_RND_UP);
            arf_clear(d);
        }
        if (X.opt.progress) X.opt.progress->begin_phase("speed ratios at speed + tolerance");
        CoverOut cv = cover_shared(X, key, m64, p64, o_lo, o_hi, tau2.v);
        arf_clear(o_lo); arf_clear(o_hi);
        up_why = cv.result == CoverOut::EXCEEDED ? "the excess it found, at head position " + fmt(cv.witness_s, 17) +
                                                      " m, is in the rounding margin outside that window"
                                                : cv.why;
        if (cv.result == CoverOut::PROVEN) {
            done();
            o.verdict = Verdict::REFUTED;
            o.sentence = "even at speed " + std::string(c.speed.text) + " + " + c.tolerance.text + " m/s no handle exceeds " + c.limit.text +
                         " m/s (every speed ratio proven below limit / (speed + tolerance) " +
                         (cv.boxes == 0 && !cv.reused.empty() ? std::string("over the window: ") + cv.reused
                                                              : "on " + std::to_string(cv.boxes) + " boxes of head positions" +
                                                                    (cv.reused.empty() ? "" : " (" + cv.reused + ")")) +
                         "; largest bound " + fmt_up(cv.max_upper, 12) + "): the speed is not the largest";
            o.witness_json = "{" + peak.str() + ",\"boxes\":" + std::to_string(cv.boxes) + "}";
            return o;
        }
        if (cv.result == CoverOut::EXCEEDED) {
            // an excess the cover found elsewhere than the solver's peak witnesses the upper end
            // too, if it lies in the exact window at speed + tolerance (the cover ran over
            // its outward-rounded hull)
            Ball ws, a0, a1;
            arb_set_d(ws.v, cv.witness_s);
            pos(a0.v, vhi.v, w0.v);
            pos(a1.v, vhi.v, w1.v);
            if (arb_ge(ws.v, a0.v) && arb_le(ws.v, a1.v)) {
                part2 = true;
                hl = hlabel(cv.witness_k, c.model.benches);
                up_ratio = cv.witness_ratio;
                up_s = cv.witness_s;
                up_json = ",\"upper_witness\":{\"s0\":" + fmt(up_s, 17) + ",\"handle\":" + std::to_string(cv.witness_k) +
                          ",\"ratio\":\"" + up_ratio + "\"}";
            }
        }
    }
    if (!part2) {
        done();
        o.sentence = "the peak ratio " + ball_str(W, 20) + " is not proven above limit / (speed + tolerance), and the cover of the "
                     "window at speed + tolerance did not finish (" + up_why + "); a larger tolerance or --budget would decide it";
        return o;
    }
    if (X.opt.progress) X.opt.progress->begin_phase("speed ratios at speed - tolerance");
    CoverOut cv = cover_shared(X, key, m64, p64, c_lo, c_hi, tau1.v);
    done();
    std::ostringstream w;
    w << "{" << peak.str() << up_json << ",\"boxes\":" << cv.boxes << ",\"splits\":" << cv.splits << ",\"cover_seconds\":" << fmt(cv.seconds, 4)
      << ",\"largest_upper_bound\":" << fmt_up(cv.max_upper, 15);
    if (cv.result == CoverOut::EXCEEDED)  // the excess at speed - tolerance: a refutation's witness
        w << ",\"excess\":{\"s0\":" << fmt(cv.witness_s, 17) << ",\"handle\":" << cv.witness_k << "}";
    w << "}";
    o.witness_json = w.str();
    if (cv.result == CoverOut::EXCEEDED && !box_meets(cv.witness_s, cv.witness_s, x_lo.v, x_hi.v)) {
        cv.result = CoverOut::UNDECIDED;
        cv.why = "the only excess found (head position " + fmt(cv.witness_s, 17) +
                 " m) lies in the rounding margin outside the claimed window, so it witnesses nothing";
    }
    if (cv.result == CoverOut::EXCEEDED) {
        o.verdict = Verdict::REFUTED;
        o.sentence = "at speed " + std::string(c.speed.text) + " - " + c.tolerance.text + " m/s " + hlabel(cv.witness_k, c.model.benches) +
                     " exceeds " + c.limit.text + " m/s: speed ratio " + cv.witness_ratio + " at head position s0 = " +
                     fmt(cv.witness_s, 12) + " m";
        return o;
    }
    if (cv.result == CoverOut::UNDECIDED) {
        o.sentence = "at speed + tolerance " + hl + " is proven above the limit, but the cover at speed - tolerance did not finish: " +
                     cv.why + "; a larger tolerance or --budget would decide it";
        return o;
    }
    o.verdict = Verdict::CERTIFIED;
    o.prec_used = prec;
    o.bracket_lo = decimal_add(c.speed.text, c.tolerance.text, -1);
    o.bracket_hi = decimal_add(c.speed.text, c.tolerance.text, +1);
    o.sentence = "the largest head speed is in [" + std::string(c.speed.text) + " - " + c.tolerance.text + ", " + c.speed.text + " + " +
                 c.tolerance.text + "] m/s: every speed ratio is proven below limit / (speed - tolerance) over the window (" +
                 (cv.boxes == 0 && !cv.reused.empty()
                      ? cv.reused
                      : std::to_string(cv.boxes) + " boxes, largest bound " + fmt_up(cv.max_upper, 12) + ", " + fmt(cv.seconds, 3) + " s" +
                            (cv.reused.empty() ? "" : "; " + cv.reused)) +
                 "), and " +
                 hl + " reaches ratio " + up_ratio + " > limit / (speed + tolerance) at head position s0 = " + fmt(up_s, 17) + " m";
    return o;
}

}  // namespace cl
}  // namespace dv
