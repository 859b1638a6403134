// claims_state.cpp - claims about one instant: state (positions and speeds) and collision_at.
#include "claims_common.h"
#include "decimal.h"
#include <flint/flint.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <thread>
#include <vector>
#include "uturn.h"
#include "fast.h"

namespace dv {
namespace cl {

// ---- state ------------------------------------------------------------------------

bool enclose_state(const dragon_case_t &c, slong prec, BallState &st, std::string &why)
{
    BallModel bm;
    if (!ball_model_init(bm, c, prec, why)) return false;
    if (!ball_state_of_case(c, bm, c.time.text, st, why)) {
        if (!on_path(c)) why = "could not enclose the state at t = " + std::string(c.time.text) + " s: " + why;
        return false;
    }
    return true;
}

// The state at the claim's instant at the double level (fast.h), on the spiral: the
// head angle proven in Arb (ball_head_theta, from the exact decimal time), the chain's
// positions and speed ratios in outward-rounded double intervals from every angle of
// its enclosure, each put into a ball that holds the interval (arb_set_interval_arf
// rounds outward), the speeds |R_k| v in Arb. False when the claim is on a path, the
// double level is off (--arb-only) or cannot prove an enclosure: then Arb decides.
// Its verdicts say "double-interval enclosures"; their witnesses "level":"double" and
// precision_bits 53 (the head angle, the speeds and the comparisons are Arb's at 128).
bool fast_state(const dragon_case_t &c, BallState &st, std::string &why)
{
    if (!fast::enabled || on_path(c)) return false;
    BallModel bm;
    if (!ball_model_init(bm, c, 128, why)) return false;
    fast::Model fm = fast::model_from(bm);
    if (!fm.ok) return false;
    Ball th0;
    dragon_state_t *ds = dragon_state_alloc(bm.N);
    if (!ds) return false;
    std::vector<fast::Iv> th, x, y, R;
    std::string w2;
    bool ok = ball_head_at_time(bm, c.time.text, ds, th0.v, why);
    const fast::Iv h0 = ok ? fast::iv_of(th0.v) : fast::Iv{0, 0};
    ok = ok && fast::chain_handles(fm, h0.lo, h0.hi, ds->theta, -1, th, x, y, w2, &R);
    dragon_state_free(ds);
    if (!ok && why.empty()) why = w2;
    const size_t n = (size_t)bm.N + 1;
    if (!ok || x.size() != n || y.size() != n || R.size() != n) return false;
    st = BallState();
    st.x.assign(n, Ball());
    st.y.assign(n, Ball());
    st.speed.assign(n, Ball());
    for (size_t k = 0; k < n; ++k) {
        fast::ball_of(st.x[k].v, x[k], bm.prec);
        fast::ball_of(st.y[k].v, y[k], bm.prec);
        fast::ball_of(st.speed[k].v, R[k], bm.prec);
        arb_abs(st.speed[k].v, st.speed[k].v);  // a speed is |R_k| v_0
        arb_mul(st.speed[k].v, st.speed[k].v, bm.v.v, bm.prec);
    }
    return true;
}

namespace {
// The state claim's enclosures level by level: the double level (fast_state, called
// 53-bit) when it applies, then Arb at 128, 256, ... bits up to max_prec; each(prec,
// st) returns true when it is done. False, with why, when Arb cannot enclose the state.
template <class F> bool for_each_level(const dragon_case_t &c, long max_prec, std::string &why, F &&each)
{
    BallState st;
    std::string ignored;
    if (53 <= max_prec && fast_state(c, st, ignored) && each(53L, st)) return true;
    for (long prec = 128; prec <= max_prec; prec *= 2) {
        if (!enclose_state(c, prec, st, why)) return false;
        if (each(prec, st)) return true;
    }
    return true;
}

// One value against its claim: ad = |val - claimed| with the claimed decimal put into
// a ball at ap bits, then within or outside the tolerance ball tol, or undecided.
// field() names the value for need_decimal's error, made only when it throws.
template <class Field>
ValueCheck::R against(const arb_t val, const dragon_number_t &n, const Field &field, const arb_t tol, long ap, arb_t ad)
{
    Ball claimed;
    if (!n.text[0] || !ball_from_decimal(claimed.v, n.text, ap)) need_decimal(claimed.v, n, field().c_str(), ap);
    arb_sub(ad, val, claimed.v, ap);
    arb_abs(ad, ad);
    return arb_le(ad, tol) ? ValueCheck::WITHIN : arb_gt(ad, tol) ? ValueCheck::OUTSIDE : ValueCheck::UNDECIDED;
}

// the comparisons' precision at a level: 128 bits at least (balls: any is sound)
long compare_prec(long prec) { return std::max(prec, 128L); }
}  // namespace

std::vector<ValueCheck> check_state_values(const dragon_case_t &c, long max_prec, std::string &why)
{
    std::vector<ValueCheck> out;
    for (int i = 0; i < c.n_handles; ++i) {
        const dragon_handle_claim_t &h = c.handles[i];
        const dragon_number_t *q[3] = {&h.x, &h.y, &h.speed};
        for (int j = 0; j < 3; ++j)
            if (q[j]->present) {
                ValueCheck v;
                v.entry = i;
                v.handle = h.index;
                v.quantity = "xys"[j];
                out.push_back(v);
            }
    }
    size_t open = out.size();
    if (open == 0) return out;
    // each level decides the values the levels before it left
    bool enclosed = for_each_level(c, max_prec, why, [&](long prec, const BallState &st) {
        const long ap = compare_prec(prec);
        Ball tol, ad;
        need_decimal(tol.v, c.tolerance, "claim.tolerance", ap);
        open = 0;
        for (ValueCheck &v : out) {
            if (v.result != ValueCheck::UNDECIDED) continue;
            const dragon_handle_claim_t &h = c.handles[v.entry];
            const dragon_number_t &n = v.quantity == 'x' ? h.x : v.quantity == 'y' ? h.y : h.speed;
            const arb_struct *val = (v.quantity == 'x' ? st.x : v.quantity == 'y' ? st.y : st.speed)[h.index].v;
            auto field = [&] { return "claim.handles[" + std::to_string(v.entry) + "]." + (v.quantity == 's' ? "speed" : std::string(1, v.quantity)); };
            v.result = against(val, n, field, tol.v, ap, ad.v);
            v.distance = std::fmax(0.0, ball_lo(ad.v));
            v.prec = prec;
            open += v.result == ValueCheck::UNDECIDED;
            // the text only where a report shows it (arb_get_str was a seventh of a
            // workbook check)
            v.enclosure = v.result == ValueCheck::WITHIN ? std::string() : ball_str(val, 17);
        }
        return open == 0;
    });
    if (!enclosed) return out;  // the undecided ones say so
    if (open && max_prec < 128)
        why = std::to_string(open) + " values sit on the tolerance boundary at the double level, and a maximum precision of " +
              std::to_string(max_prec) + " bits allows no Arb precision (128 bits or more) to decide them";
    else if (open)
        why = std::to_string(open) + " values sit on the tolerance boundary at every precision tried (up to " +
              std::to_string(max_prec) + " bits)";
    return out;
}

Outcome decide_state(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    std::string why;
    // every value at one level; the double level decides only when it decides them all
    bool enclosed = for_each_level(c, X.opt.max_prec, why, [&](long prec, const BallState &st) {
        const long ap = compare_prec(prec);
        Ball tol, ad;
        need_decimal(tol.v, c.tolerance, "claim.tolerance", ap);
        int within = 0, far = 0, unknown = 0, total = 0;
        std::ostringstream wit;
        std::string first_far, first_unknown;
        double worst_far = -1;
        wit << "{\"time\":\"" << c.time.text << "\",\"tolerance\":\"" << c.tolerance.text << "\",\"precision_bits\":" << prec << (prec == 53 ? ",\"level\":\"double\"" : "")
            << ",\"values\":[";
        for (int i = 0; i < c.n_handles; ++i) {
            const dragon_handle_claim_t &h = c.handles[i];
            struct { const char *name; const dragon_number_t *n; const arb_struct *v; } q[3] = {
                {"x", &h.x, st.x[h.index].v}, {"y", &h.y, st.y[h.index].v}, {"speed", &h.speed, st.speed[h.index].v}};
            for (auto &e : q) {
                if (!e.n->present) continue;
                ++total;
                auto field = [&] { return "claim.handles[" + std::to_string(i) + "]." + e.name; };
                ValueCheck::R r = against(e.v, *e.n, field, tol.v, ap, ad.v);
                const char *res;
                if (r == ValueCheck::WITHIN) { ++within; res = "within"; }
                else if (r == ValueCheck::OUTSIDE) {
                    ++far;
                    res = "outside";
                    double dev = ball_lo(ad.v);
                    if (dev > worst_far) {
                        worst_far = dev;
                        first_far = hlabel(h.index, c.model.benches) + " " + e.name + " is " + ball_str(e.v, 12) +
                                    ", at least " + fmt(dev, 4) + " from the claimed " + e.n->text;
                    }
                } else {
                    ++unknown;
                    res = "undecided";
                    if (first_unknown.empty())
                        first_unknown = hlabel(h.index, c.model.benches) + " " + e.name + " " + ball_str(e.v, 20) +
                                        " vs claimed " + e.n->text + " +- " + c.tolerance.text;
                }
                char *s = arb_get_str(e.v, 25, 0);
                wit << (total > 1 ? "," : "") << "{\"handle\":" << h.index << ",\"quantity\":\"" << e.name
                    << "\",\"enclosure\":\"" << s << "\",\"claimed\":\"" << e.n->text << "\",\"result\":\"" << res << "\"}";
                flint_free(s);
            }
        }
        wit << "]}";
        if (prec == 53 && unknown > 0) return false;  // Arb decides them all again
        o.prec_used = prec;
        o.witness_json = wit.str();
        if (far > 0) {
            o.verdict = Verdict::REFUTED;
            o.sentence = std::to_string(far) + " of " + std::to_string(total) + " values are proven outside the tolerance " +
                         c.tolerance.text + " at t = " + c.time.text + " s; the worst: " + first_far;
            return true;
        }
        if (unknown == 0) {
            o.verdict = Verdict::CERTIFIED;
            o.sentence = "all " + std::to_string(total) + " values at t = " + std::string(c.time.text) +
                         " s are proven within " + c.tolerance.text + " of the claim (" +
                         (prec == 53 ? std::string("double-interval") : std::to_string(prec) + "-bit") + " enclosures)";
            return true;
        }
        if (prec * 2 > X.opt.max_prec) {
            o.sentence = std::to_string(unknown) + " values sit on the tolerance boundary even at " + std::to_string(prec) +
                         " bits (e.g. " + first_unknown + "); a different tolerance would decide it";
            return true;
        }
        return false;
    });
    if (!enclosed) o.sentence = why;
    else if (o.sentence.empty())  // the double level left values open and --max-prec is below 128
        o.sentence = "values sit on the tolerance boundary at the double level, and --max-prec " +
                     std::to_string(X.opt.max_prec) + " allows no Arb precision (128 bits or more) to decide them";
    return o;
}

// ---- collision_at ---------------------------------------------------------------------

Outcome decide_collision_at(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    PairProof p;
    if (!decide_pair_at_time(c, c.time.text, c.pair[0], c.pair[1], X.opt.max_prec, p)) {
        o.sentence = "could not enclose the state: " + p.why;
        return o;
    }
    o.prec_used = p.prec;
    std::string a = label(p.k, c.model.benches), b = label(p.m, c.model.benches);
    if (p.g.verdict == Geo::UNKNOWN) {
        o.sentence = a + " and " + b + " are too close to touching at t = " + c.time.text + " s to decide: " + p.why +
                     "; a claim at a nearby instant, or exact touching (not decidable with balls), explains it";
        return o;
    }
    bool overlap = p.g.verdict == Geo::OVERLAP;
    o.witness_json = pair_witness_json(c.time.text, p);
    o.verdict = overlap == (bool)c.collides ? Verdict::CERTIFIED : Verdict::REFUTED;
    o.sentence = a + " and " + b + (overlap ? " overlap" : " are disjoint") + " at t = " + c.time.text + " s: " + p.g.how +
                 " (" + std::to_string(p.prec) + "-bit enclosures)";
    return o;
}

}  // namespace cl
}  // namespace dv
