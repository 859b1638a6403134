// claims.cpp - one decision procedure per claim kind (DESIGN.md §3).
#include "claims.h"
#include "ball.h"
#include "exact.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

namespace dv {

const char *verdict_name(Verdict v)
{
    switch (v) {
    case Verdict::CERTIFIED: return "CERTIFIED";
    case Verdict::REFUTED: return "REFUTED";
    default: return "UNDECIDED";
    }
}

std::string json_escape(const std::string &s)
{
    std::string o;
    for (char ch : s) {
        if (ch == '"' || ch == '\\') { o += '\\'; o += ch; }
        else if ((unsigned char)ch < 0x20) { char b[8]; snprintf(b, sizeof b, "\\u%04x", ch); o += b; }
        else o += ch;
    }
    return o;
}

namespace {

typedef std::chrono::steady_clock Clock;

struct Ctx {
    const dragon_case_t &c;
    const Options &opt;
    Clock::time_point start;
    double elapsed() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
    bool over_budget() const { return elapsed() > opt.budget_seconds; }
};

std::string label(int k, int N)
{
    char b[32];
    return dragon_bench_label(k, N, b, sizeof b);
}
std::string hlabel(int k, int N)
{
    char b[32];
    return dragon_handle_label(k, N, b, sizeof b);
}
std::string fmt(double x, int prec = 10)
{
    std::ostringstream o;
    o.precision(prec);
    o << x;
    return o.str();
}

// A short decimal >= t with j decimals.
std::string ceil_decimal(double t, int j)
{
    double s = std::pow(10.0, j);
    double n = std::ceil(t * s - 1e-9);
    char b[64];
    snprintf(b, sizeof b, "%.*f", j, n / s);
    return b;
}

// ---- a proven overlap of two benches at one instant ------------------------------

struct PairProof {
    int k = -1, m = -1;
    GeoResult g;
    long prec = 0;
    std::string why;
};

// Decide benches (k, m) at time t_text, escalating precision.
bool decide_pair_at_time(const dragon_case_t &c, const char *t_text, int k, int m, long max_prec, PairProof &out)
{
    for (long prec = 128; prec <= max_prec; prec *= 2) {
        BallModel bm;
        if (!ball_model_init(bm, c, prec, out.why)) return false;
        BallState st;
        if (!ball_state_at_time(bm, t_text, st, out.why)) return false;
        Ball ax[4], ay[4], bx[4], by[4];
        arb_ptr pax[4], pay[4], pbx[4], pby[4];
        for (int i = 0; i < 4; ++i) { pax[i] = ax[i].v; pay[i] = ay[i].v; pbx[i] = bx[i].v; pby[i] = by[i].v; }
        ball_corners(bm, st, k, pax, pay);
        ball_corners(bm, st, m, pbx, pby);
        arb_srcptr sax[4] = {pax[0], pax[1], pax[2], pax[3]}, say[4] = {pay[0], pay[1], pay[2], pay[3]};
        arb_srcptr sbx[4] = {pbx[0], pbx[1], pbx[2], pbx[3]}, sby[4] = {pby[0], pby[1], pby[2], pby[3]};
        out.g = exact_decide(sax, say, sbx, sby);
        out.k = k;
        out.m = m;
        out.prec = prec;
        if (out.g.verdict != Geo::UNKNOWN) return true;
    }
    out.why = "at " + std::to_string(max_prec) + " bits " + out.g.how;
    return true;
}

// Pairs the double solver sees overlapping at t, deepest first (hints only).
std::vector<std::pair<int, int>> overlapping_pairs(const dragon_model_t &m, double t)
{
    std::vector<std::pair<int, int>> r;
    dragon_state_t *st = dragon_state_alloc(m.benches);
    if (!st) return r;
    if (dragon_state_at_time(&m, t, st) == DRAGON_OK) {
        std::vector<dragon_rect_t> rc(m.benches);
        for (int k = 0; k < m.benches; ++k) dragon_bench_rect(&m, st, k, &rc[k]);
        std::vector<std::pair<double, std::pair<int, int>>> v;
        for (int i = 0; i < m.benches; ++i) {
            for (int j = i + 2; j < m.benches; ++j) {
                double dx = rc[i].c[0][0] - rc[j].c[0][0], dy = rc[i].c[0][1] - rc[j].c[0][1];
                if (dx * dx + dy * dy > 49.0) continue;  // hint only: corners > 7 m apart cannot overlap
                double g = dragon_rect_margin(&rc[i], &rc[j], nullptr);
                if (g < 0) v.push_back({g, {i, j}});
            }
        }
        std::sort(v.begin(), v.end());
        for (auto &e : v) r.push_back(e.second);
    }
    dragon_state_free(st);
    return r;
}

// A proven collision at some decimal instant in (after, upto]; candidates are the
// shortest decimals above the solver's collision instant.
bool witness_collision(Ctx &X, double solver_t_hi, double after, const Ball &upto, std::string &t_w, PairProof &pp)
{
    std::vector<std::string> cands;
    for (int j = 0; j <= 9; ++j) cands.push_back(ceil_decimal(solver_t_hi, j));
    for (const std::string &ts : cands) {
        if (X.over_budget()) return false;
        Ball tb;
        ball_from_decimal(tb.v, ts.c_str(), 128);
        if (!arb_le(tb.v, upto.v)) continue;  // must be proven <= the bound
        double t = std::strtod(ts.c_str(), nullptr);
        if (!(t > after)) continue;
        auto pairs = overlapping_pairs(X.c.model, t);
        int tried = 0;
        for (auto &pr : pairs) {
            if (tried++ >= 3) break;
            PairProof p;
            if (!decide_pair_at_time(X.c, ts.c_str(), pr.first, pr.second, X.opt.max_prec, p)) continue;
            if (p.g.verdict == Geo::OVERLAP) { t_w = ts; pp = p; return true; }
        }
    }
    return false;
}

std::string overlap_sentence(const dragon_case_t &c, const std::string &t, const PairProof &p)
{
    return label(p.k, c.model.benches) + " and " + label(p.m, c.model.benches) + " overlap at t = " + t + " s (" +
           p.g.how + ", " + std::to_string(p.prec) + "-bit enclosures)";
}

std::string pair_witness_json(const std::string &t, const PairProof &p)
{
    std::ostringstream o;
    o << "{\"time\":\"" << t << "\",\"pair\":[" << p.k << "," << p.m << "],\"precision_bits\":" << p.prec
      << ",\"geometry\":" << (p.g.cert_json.empty() ? "null" : p.g.cert_json) << "}";
    return o.str();
}

// ---- state ------------------------------------------------------------------------

Outcome decide_state(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    std::string why;
    for (long prec = 128; prec <= X.opt.max_prec; prec *= 2) {
        BallModel bm;
        if (!ball_model_init(bm, c, prec, why)) { o.sentence = why; return o; }
        BallState st;
        if (!ball_state_at_time(bm, c.time.text, st, why)) {
            o.sentence = "could not enclose the state at t = " + std::string(c.time.text) + " s: " + why;
            return o;
        }
        Ball tol, claimed, diff, ad;
        ball_from_decimal(tol.v, c.tolerance.text, prec);
        int within = 0, far = 0, unknown = 0, total = 0;
        std::ostringstream wit;
        std::string first_far, first_unknown;
        double worst_far = -1;
        wit << "{\"time\":\"" << c.time.text << "\",\"tolerance\":\"" << c.tolerance.text << "\",\"precision_bits\":" << prec
            << ",\"values\":[";
        for (int i = 0; i < c.n_handles; ++i) {
            const dragon_handle_claim_t &h = c.handles[i];
            struct { const char *name; const dragon_number_t *n; const arb_struct *v; } q[3] = {
                {"x", &h.x, st.x[h.index].v}, {"y", &h.y, st.y[h.index].v}, {"speed", &h.speed, st.speed[h.index].v}};
            for (auto &e : q) {
                if (!e.n->present) continue;
                ++total;
                ball_from_decimal(claimed.v, e.n->text, prec);
                arb_sub(diff.v, e.v, claimed.v, prec);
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
                         " s are proven within " + c.tolerance.text + " of the claim (" + std::to_string(prec) + "-bit enclosures)";
            return o;
        }
        if (prec * 2 > X.opt.max_prec) {
            o.sentence = std::to_string(unknown) + " values sit on the tolerance boundary even at " + std::to_string(prec) +
                         " bits (e.g. " + first_unknown + "); a different tolerance would decide it";
            return o;
        }
    }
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

// ---- safe_until / first_collision (witness side) -----------------------------------------

Outcome decide_safe_until(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    dragon_collision_t hit;
    dragon_status s = dragon_collide_first(&c.model, 0.0, c.time.value, 1e-9, &hit);
    if (s == DRAGON_OK) {
        Ball T;
        ball_from_decimal(T.v, c.time.text, 128);
        std::string tw;
        PairProof pp;
        if (witness_collision(X, hit.t_hi, -1.0, T, tw, pp)) {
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
        o.sentence = "no collision found up to " + std::string(c.time.text) +
                     " s by the solver (a heuristic); certifying it needs validated enclosures over time boxes, "
                     "which this version of dragon-verify does not implement";
        return o;
    }
    o.sentence = std::string("the solver could not search: ") + dragon_strerror(s);
    return o;
}

Outcome decide_first_collision(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    int P = 128;
    Ball tau, tol, lo, hi;
    ball_from_decimal(tau.v, c.time.text, P);
    ball_from_decimal(tol.v, c.tolerance.text, P);
    arb_sub(lo.v, tau.v, tol.v, P);
    arb_add(hi.v, tau.v, tol.v, P);
    dragon_collision_t hit;
    dragon_status s = dragon_collide_first(&c.model, 0.0, ball_hi(hi.v) + 1.0, 1e-9, &hit);
    if (s == DRAGON_OK && hit.t_hi < ball_lo(lo.v)) {
        std::string tw;
        PairProof pp;
        if (witness_collision(X, hit.t_hi, -1.0, lo, tw, pp)) {
            o.verdict = Verdict::REFUTED;
            o.prec_used = pp.prec;
            o.sentence = "the first collision is earlier than " + std::string(c.time.text) + " - " + c.tolerance.text +
                         " s: " + overlap_sentence(c, tw, pp) + "; the solver's bracket is [" + fmt(hit.t_lo, 13) + ", " +
                         fmt(hit.t_hi, 13) + "] s";
            o.witness_json = pair_witness_json(tw, pp);
            return o;
        }
        o.sentence = "the solver's collision at " + fmt(hit.t_hi, 13) + " s lies before the claimed interval, but no overlap could be proven";
        return o;
    }
    if (s == DRAGON_OK && hit.t_hi <= ball_lo(hi.v)) {
        std::string tw;
        PairProof pp;
        std::string half;
        if (witness_collision(X, hit.t_hi, -1.0, hi, tw, pp))
            half = "a collision by the upper end is proven (" + overlap_sentence(c, tw, pp) + ")";
        else
            half = "the solver's collision at " + fmt(hit.t_hi, 13) + " s could not be proven";
        o.sentence = half + "; that nothing collides before " + std::string(c.time.text) + " - " + c.tolerance.text +
                     " s needs validated enclosures over time boxes, which this version does not implement";
        if (!tw.empty()) o.witness_json = pair_witness_json(tw, pp);
        return o;
    }
    o.sentence = "the solver finds no collision up to the claimed interval's upper end; refuting the claim needs a "
                 "proof of safety over time boxes, which this version does not implement";
    return o;
}

// ---- min_pitch (witness side) ---------------------------------------------------------------

struct PitchBoxProof {
    std::string lo, hi, theta;
    PairProof p;
};

// A configuration to try: head at angle theta (decimal), benches k and m.
struct Cand { double margin, theta; int k, m; };

// Candidates from the solver at the box's middle pitch: the deepest overlaps (any
// pair) it sees between the first contact and the head's arrival at R.
std::vector<Cand> pitch_candidates(Ctx &X, const arb_t box, std::string &why)
{
    const dragon_case_t &c = X.c;
    std::vector<Cand> cands;
    dragon_model_t md = c.model;
    md.pitch = ball_mid(box);
    if (dragon_model_check(&md, nullptr, 0, nullptr, 0) != DRAGON_OK) { why = "pitch outside the model"; return cands; }
    dragon_feasibility_t f;
    if (dragon_pitch_feasible(&md, c.radius.value, 1e-6, &f) != DRAGON_OK || f.feasible) {
        why = "the solver finds pitch " + fmt(md.pitch, 12) + " feasible";
        return cands;
    }
    double thR = 2 * M_PI * c.radius.value / ball_lo(box);  // hint; proven later
    dragon_state_t *st = dragon_state_alloc(md.benches);
    double t1 = f.t_reach;
    for (int i = 0; i <= 160; ++i) {
        double t = f.hit.t_hi + (t1 - f.hit.t_hi) * (i < 40 ? i * i / 1600.0 * 0.05 : (i - 40) / 120.0);
        if (t > t1) break;
        if (dragon_state_at_time(&md, t, st) != DRAGON_OK) break;
        if (st->theta[0] < thR * (1 + 1e-9)) break;
        dragon_pair_margin_t pm;
        if (dragon_state_min_margin(&md, st, 0.0, &pm) != DRAGON_OK || !(pm.margin < 0)) continue;
        cands.push_back({pm.margin, st->theta[0], pm.k, pm.m});
    }
    dragon_state_free(st);
    std::sort(cands.begin(), cands.end(), [](const Cand &x, const Cand &y) { return x.margin < y.margin; });
    if (cands.size() > 4) cands.resize(4);
    if (cands.empty()) why = "the solver sees no overlap before the head reaches R";
    return cands;
}

// Proves that every pitch in the ball box collides before the head reaches R:
// for all such pitches the configuration with the head at the decimal angle
// theta* has a proven overlapping pair, and b theta* > R (head still outside the
// circle) with theta* <= 2 pi start_turn, so that configuration occurs on the way
// in (theta decreases continuously from the start to R / b).
bool try_candidate(Ctx &X, const arb_t box, const Cand &cd, PitchBoxProof &out)
{
    const dragon_case_t &c = X.c;
    std::string why;
    char th[64];
    snprintf(th, sizeof th, "%.12g", cd.theta);
    dragon_model_t md = c.model;
    md.pitch = ball_mid(box);
    for (long prec = 128; prec <= 256; prec *= 2) {
        BallModel bm;
        if (!ball_model_init(bm, c, prec, why)) return false;
        arb_set(bm.pitch.v, box);
        arb_div(bm.b.v, bm.pitch.v, bm.pi.v, prec);  // what depends on the pitch
        arb_mul_2exp_si(bm.b.v, bm.b.v, -1);
        for (int i = 0; i < 2; ++i) {
            arb_div(bm.D2[i].v, bm.d[i].v, bm.b.v, prec);
            arb_sqr(bm.D2[i].v, bm.D2[i].v, prec);
        }
        bm.dbl.pitch = md.pitch;
        Ball T, R, lhs;
        ball_from_decimal(T.v, th, prec);
        ball_from_decimal(R.v, c.radius.text, prec);
        arb_mul(lhs.v, bm.b.v, T.v, prec);
        if (!arb_gt(lhs.v, R.v) || !arb_le(T.v, bm.theta0.v)) return false;
        dragon_state_t *hs = dragon_state_alloc(md.benches);
        if (!hs || dragon_chain_solve(&md, std::strtod(th, nullptr), -1.0, hs) != DRAGON_OK) {
            dragon_state_free(hs);
            return false;
        }
        BallState bs;
        bool ok = ball_chain(bm, T.v, hs->theta, bs, why);
        dragon_state_free(hs);
        if (!ok) return false;
        Ball ax[4], ay[4], bx[4], by[4];
        arb_ptr pax[4], pay[4], pbx[4], pby[4];
        for (int i = 0; i < 4; ++i) { pax[i] = ax[i].v; pay[i] = ay[i].v; pbx[i] = bx[i].v; pby[i] = by[i].v; }
        ball_corners(bm, bs, cd.k, pax, pay);
        ball_corners(bm, bs, cd.m, pbx, pby);
        arb_srcptr sax[4] = {pax[0], pax[1], pax[2], pax[3]}, say[4] = {pay[0], pay[1], pay[2], pay[3]};
        arb_srcptr sbx[4] = {pbx[0], pbx[1], pbx[2], pbx[3]}, sby[4] = {pby[0], pby[1], pby[2], pby[3]};
        GeoResult g = exact_decide(sax, say, sbx, sby);
        if (g.verdict == Geo::OVERLAP) {
            out.lo = fmt(ball_lo(box), 15);
            out.hi = fmt(ball_hi(box), 15);
            out.theta = th;
            out.p.k = cd.k;
            out.p.m = cd.m;
            out.p.g = g;
            out.p.prec = prec;
            return true;
        }
        if (g.verdict == Geo::DISJOINT) return false;
        // radii dominated by the box width do not shrink with precision
        if (mag_cmp_2exp_si(arb_radref(ax[0].v), -60) > 0) return false;
    }
    return false;
}

// Cover [lo, hi] (balls) by pitch boxes proven infeasible: an adaptive sweep from
// lo (widen after a success, halve after a failure); the last successful
// configuration is tried first on the next box. Consecutive boxes share their
// exact dyadic end points, so their union covers [lo, hi].
bool cover_infeasible(Ctx &X, const arb_t lo, const arb_t hi, std::vector<PitchBoxProof> &proofs, std::string &why)
{
    const slong P = 256;
    Ball pos, next, box, w, end, width;
    arb_set(pos.v, lo);
    arb_sub(width.v, hi, lo, P);
    arb_get_mid_arb(w.v, width.v);
    arb_mul_2exp_si(w.v, w.v, -3);
    Ball wmin;
    arb_mul_2exp_si(wmin.v, w.v, -20);
    std::vector<Cand> last;
    while (!X.over_budget()) {
        arb_add(next.v, pos.v, w.v, P);
        arb_get_mid_arb(next.v, next.v);
        bool final = !arb_lt(next.v, hi);
        if (final) arb_set(next.v, hi);
        arb_union(box.v, pos.v, next.v, P);
        PitchBoxProof pb;
        bool ok = false;
        for (const Cand &cd : last)
            if ((ok = try_candidate(X, box.v, cd, pb))) break;
        if (!ok) {
            std::vector<Cand> fresh = pitch_candidates(X, box.v, why);
            for (size_t i = 0; i < fresh.size() && !ok; ++i)
                if ((ok = try_candidate(X, box.v, fresh[i], pb))) {
                    last.assign(1, fresh[i]);
                    for (size_t j = 0; j < fresh.size(); ++j)
                        if (j != i) last.push_back(fresh[j]);
                }
        }
        if (ok) {
            proofs.push_back(pb);
            if (final) return true;
            arb_set(pos.v, next.v);
            arb_mul_2exp_si(w.v, w.v, 1);  // try a box twice as wide next
        } else {
            arb_mul_2exp_si(w.v, w.v, -1);
            if (arb_lt(w.v, wmin.v)) {
                why = "no overlap could be proven for pitches just above " + fmt(ball_lo(pos.v), 12) +
                      (why.empty() ? "" : " (" + why + ")");
                return false;
            }
        }
    }
    why = "the time budget ran out after " + std::to_string(proofs.size()) + " pitch boxes, at pitch " + fmt(ball_lo(pos.v), 12);
    return false;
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
    int P = 256;
    Ball p, tol, lo, hi;
    ball_from_decimal(p.v, c.pitch.text, P);
    ball_from_decimal(tol.v, c.tolerance.text, P);
    arb_sub(lo.v, p.v, tol.v, P);
    arb_add(hi.v, p.v, tol.v, P);
    // does the solver see the minimum above the whole claimed interval?
    dragon_model_t md = c.model;
    md.pitch = ball_hi(hi.v);
    dragon_feasibility_t f;
    std::string why;
    if (dragon_pitch_feasible(&md, c.radius.value, 1e-6, &f) == DRAGON_OK && !f.feasible) {
        std::vector<PitchBoxProof> proofs;
        if (cover_infeasible(X, lo.v, hi.v, proofs, why)) {
            o.verdict = Verdict::REFUTED;
            o.prec_used = proofs.empty() ? 0 : proofs[0].p.prec;
            const PitchBoxProof &b0 = proofs.front();
            o.sentence = "every pitch in [" + std::string(c.pitch.text) + " - " + c.tolerance.text + ", " + c.pitch.text +
                         " + " + c.tolerance.text + "] is proven infeasible by " + std::to_string(proofs.size()) +
                         " pitch box(es): e.g. for pitches in [" + b0.lo + ", " + b0.hi + "], with the head at theta = " +
                         b0.theta + " rad (still outside " + c.radius.text + " m), " + label(b0.p.k, c.model.benches) +
                         " and " + label(b0.p.m, c.model.benches) + " overlap (" + b0.p.g.how + ")";
            o.witness_json = "{\"infeasible_boxes\":" + boxes_json(proofs) + "}";
            return o;
        }
        o.sentence = "the solver finds the whole interval infeasible but the proof did not close: " + why;
        return o;
    }
    // otherwise the claimed minimum may be right or too high: prove the lower end infeasible
    std::vector<PitchBoxProof> proofs;
    std::string half;
    if (cover_infeasible(X, lo.v, lo.v, proofs, why)) {
        half = "pitch - tolerance is proven infeasible (head at theta = " + proofs[0].theta + " rad: " +
               label(proofs[0].p.k, c.model.benches) + " and " + label(proofs[0].p.m, c.model.benches) + " overlap)";
        o.witness_json = "{\"infeasible_boxes\":" + boxes_json(proofs) + "}";
    } else {
        half = "pitch - tolerance could not be proven infeasible (" + why + ")";
    }
    o.sentence = half + "; proving pitch + tolerance feasible (no collision over the whole approach) needs validated "
                        "enclosures over boxes of the head position, which this version does not implement";
    return o;
}

}  // namespace

Outcome decide_case(const dragon_case_t &c, const Options &opt)
{
    Ctx X{c, opt, Clock::now()};
    Outcome o;
    switch (c.kind) {
    case DRAGON_CLAIM_STATE: o = decide_state(X); break;
    case DRAGON_CLAIM_COLLISION_AT: o = decide_collision_at(X); break;
    case DRAGON_CLAIM_SAFE_UNTIL: o = decide_safe_until(X); break;
    case DRAGON_CLAIM_FIRST_COLLISION: o = decide_first_collision(X); break;
    case DRAGON_CLAIM_MIN_PITCH: o = decide_min_pitch(X); break;
    default:
        o.sentence = std::string("claims of kind \"") + dragon_claim_kind_name(c.kind) +
                     "\" (the U-turn) are not implemented in this version of dragon-verify";
        break;
    }
    if (o.witness_json.empty()) o.witness_json = "null";
    o.seconds = X.elapsed();
    return o;
}

}  // namespace dv
