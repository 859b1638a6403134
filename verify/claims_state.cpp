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
    Ball t, th0;
    if (!ball_from_decimal(t.v, c.time.text, bm.prec)) return false;
    dragon_state_t *ds = dragon_state_alloc(bm.N);
    if (!ds) return false;
    bool ok = dragon_state_at_time(&bm.dbl, std::strtod(c.time.text, nullptr), ds) == DRAGON_OK &&
              ball_head_theta(bm, t.v, ds->theta[0], th0.v, why);
    std::vector<fast::Iv> th, x, y, R;
    std::string w2;
    double lo = ok ? ball_lo(th0.v) : 0, hi = ok ? ball_hi(th0.v) : 0;
    ok = ok && fast::chain_handles(fm, lo, hi, ds->theta, -1, th, x, y, w2) &&
         fast::chain_ratios(fm, lo, hi, ds->theta, 0, fast::Iv{1.0, 1.0}, R, w2);
    dragon_state_free(ds);
    if (!ok && why.empty()) why = w2;
    const size_t n = (size_t)bm.N + 1;
    if (!ok || x.size() != n || y.size() != n || R.size() != n) return false;
    st = BallState();
    st.x.assign(n, Ball());
    st.y.assign(n, Ball());
    st.speed.assign(n, Ball());
    arf_t a, b;
    arf_init(a);
    arf_init(b);
    auto put = [&](arb_t out, const fast::Iv &iv) {
        arf_set_d(a, iv.lo);
        arf_set_d(b, iv.hi);
        arb_set_interval_arf(out, a, b, bm.prec);
    };
    for (size_t k = 0; k < n; ++k) {
        put(st.x[k].v, x[k]);
        put(st.y[k].v, y[k]);
        put(st.speed[k].v, R[k]);
        arb_abs(st.speed[k].v, st.speed[k].v);  // a speed is |R_k| v_0
        arb_mul(st.speed[k].v, st.speed[k].v, bm.v.v, bm.prec);
    }
    arf_clear(a);
    arf_clear(b);
    return true;
}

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
    // first the double level (prec 53: fast_state), then Arb at 128, 256, ... bits
    // for the values it leaves
    for (long prec = 53; prec <= max_prec && open > 0; prec = prec == 53 ? 128 : prec * 2) {
        BallState st;
        if (prec == 53) {
            std::string ignored;
            if (!fast_state(c, st, ignored)) continue;
        } else if (!enclose_state(c, prec, st, why)) return out;  // the undecided ones say so
        const long ap = std::max(prec, 128L);  // the comparisons' precision (balls: any is sound)
        Ball tol, claimed, diff, ad;
        need_decimal(tol.v, c.tolerance, "claim.tolerance", ap);
        open = 0;
        for (ValueCheck &v : out) {
            if (v.result != ValueCheck::UNDECIDED) continue;
            const dragon_handle_claim_t &h = c.handles[v.entry];
            const dragon_number_t &n = v.quantity == 'x' ? h.x : v.quantity == 'y' ? h.y : h.speed;
            const arb_struct *val = (v.quantity == 'x' ? st.x : v.quantity == 'y' ? st.y : st.speed)[h.index].v;
            std::string field = "claim.handles[" + std::to_string(v.entry) + "]." + (v.quantity == 's' ? "speed" : std::string(1, v.quantity));
            need_decimal(claimed.v, n, field.c_str(), ap);
            arb_sub(diff.v, val, claimed.v, ap);
            arb_abs(ad.v, diff.v);
            v.distance = std::fmax(0.0, ball_lo(ad.v));
            v.prec = prec;
            if (arb_le(ad.v, tol.v)) v.result = ValueCheck::WITHIN;
            else if (arb_gt(ad.v, tol.v)) v.result = ValueCheck::OUTSIDE;
            else ++open;
            // the text only where a report shows it (arb_get_str was a seventh of a
            // workbook check)
            v.enclosure = v.result == ValueCheck::WITHIN ? std::string() : ball_str(val, 17);
        }
    }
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
    // first the double level (fast_state: 53-bit enclosures), then Arb at 128, 256, ...
    // bits; the double level decides only when it decides every value
    for (long prec = 53; prec <= X.opt.max_prec; prec = prec == 53 ? 128 : prec * 2) {
        BallState st;
        if (prec == 53) {
            std::string ignored;
            if (!fast_state(c, st, ignored)) continue;
        } else if (!enclose_state(c, prec, st, why)) { o.sentence = why; return o; }
        const long ap = std::max(prec, 128L);  // the comparisons' precision (balls: any is sound)
        Ball tol, claimed, diff, ad;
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
                std::string field = "claim.handles[" + std::to_string(i) + "]." + e.name;
                need_decimal(claimed.v, *e.n, field.c_str(), ap);
                arb_sub(diff.v, e.v, claimed.v, ap);
                arb_abs(ad.v, diff.v);
                const char *res;
                if (arb_le(ad.v, tol.v)) { ++within; res = "within"; }
                else if (arb_gt(ad.v, tol.v)) {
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
        if (prec == 53 && unknown > 0) continue;  // Arb decides them all again
        o.prec_used = prec;
        o.witness_json = wit.str();
        if (far > 0) {
            o.verdict = Verdict::REFUTED;
            o.sentence = std::to_string(far) + " of " + std::to_string(total) + " values are proven outside the tolerance " +
                         c.tolerance.text + " at t = " + c.time.text + " s; the worst: " + first_far;
            return o;
        }
        if (unknown == 0) {
            o.verdict = Verdict::CERTIFIED;
            o.sentence = "all " + std::to_string(total) + " values at t = " + std::string(c.time.text) +
                         " s are proven within " + c.tolerance.text + " of the claim (" +
                         (prec == 53 ? std::string("double-interval") : std::to_string(prec) + "-bit") + " enclosures)";
            return o;
        }
        if (prec * 2 > X.opt.max_prec) {
            o.sentence = std::to_string(unknown) + " values sit on the tolerance boundary even at " + std::to_string(prec) +
                         " bits (e.g. " + first_unknown + "); a different tolerance would decide it";
            return o;
        }
    }
    if (o.sentence.empty())  // the double level left values open and --max-prec is below 128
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
