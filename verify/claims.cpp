// claims.cpp - one decision procedure per claim kind (DESIGN.md §3).
#include "claims.h"
#include "uturn.h"
#include "ball.h"
#include "exact.h"
#include "boxes.h"
#include <flint/flint.h>
#include <thread>
#include <algorithm>
#include <chrono>
#include <gmp.h>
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

// Exact sum of two decimal texts (a + sign * b), as a decimal text; "" if either
// is not a plain decimal (digits, '.', exponent). Claims are decimals, so their
// sums and differences are decimals too.
bool parse_decimal(const char *s, mpz_t m, long &e)
{
    std::string digits;
    bool neg = false, dot = false, any = false;
    long frac = 0, ex = 0;
    const char *p = s;
    if (*p == '-' || *p == '+') neg = *p++ == '-';
    for (; *p && *p != 'e' && *p != 'E'; ++p) {
        if (*p == '.') { if (dot) return false; dot = true; continue; }
        if (*p < '0' || *p > '9') return false;
        digits += *p;
        any = true;
        if (dot) ++frac;
    }
    if (!any) return false;
    if (*p) {
        char *end;
        ex = std::strtol(p + 1, &end, 10);
        if (*end) return false;
    }
    mpz_set_str(m, digits.c_str(), 10);
    if (neg) mpz_neg(m, m);
    e = ex - frac;
    return true;
}

std::string decimal_add(const char *a, const char *b, int sign)
{
    mpz_t ma, mb;
    mpz_init(ma);
    mpz_init(mb);
    long ea, eb;
    std::string out;
    if (parse_decimal(a, ma, ea) && parse_decimal(b, mb, eb)) {
        long e = std::min(ea, eb);
        mpz_t t;
        mpz_init(t);
        mpz_ui_pow_ui(t, 10, (unsigned long)(ea - e));
        mpz_mul(ma, ma, t);
        mpz_ui_pow_ui(t, 10, (unsigned long)(eb - e));
        mpz_mul(mb, mb, t);
        if (sign < 0) mpz_sub(ma, ma, mb); else mpz_add(ma, ma, mb);
        bool neg = mpz_sgn(ma) < 0;
        mpz_abs(ma, ma);
        char *d = mpz_get_str(nullptr, 10, ma);
        std::string digits(d);
        free(d);
        mpz_clear(t);
        if (e >= 0) {
            out = digits + std::string((size_t)e, '0');
        } else {
            size_t f = (size_t)(-e);
            if (digits.size() <= f) digits = std::string(f - digits.size() + 1, '0') + digits;
            out = digits.substr(0, digits.size() - f) + "." + digits.substr(digits.size() - f);
            while (!out.empty() && out.back() == '0') out.pop_back();
            if (!out.empty() && out.back() == '.') out.pop_back();
        }
        if (neg && out != "0") out = "-" + out;
    }
    mpz_clear(ma);
    mpz_clear(mb);
    return out;
}

// Exact decision for benches k and m of an enclosed state.
GeoResult decide_benches(const BallModel &bm, const BallState &st, int k, int m)
{
    Ball ax[4], ay[4], bx[4], by[4];
    arb_ptr pax[4], pay[4], pbx[4], pby[4];
    for (int i = 0; i < 4; ++i) { pax[i] = ax[i].v; pay[i] = ay[i].v; pbx[i] = bx[i].v; pby[i] = by[i].v; }
    ball_corners(bm, st, k, pax, pay);
    ball_corners(bm, st, m, pbx, pby);
    arb_srcptr sax[4] = {pax[0], pax[1], pax[2], pax[3]}, say[4] = {pay[0], pay[1], pay[2], pay[3]};
    arb_srcptr sbx[4] = {pbx[0], pbx[1], pbx[2], pbx[3]}, sby[4] = {pby[0], pby[1], pby[2], pby[3]};
    return exact_decide(sax, say, sbx, sby);
}

// value - tol and value + tol as balls (from the claim's exact decimals)
void plus_minus(const dragon_number_t &value, const dragon_number_t &tol, slong prec, arb_t lo, arb_t hi)
{
    Ball v, t;
    ball_from_decimal(v.v, value.text, prec);
    ball_from_decimal(t.v, tol.text, prec);
    arb_sub(lo, v.v, t.v, prec);
    arb_add(hi, v.v, t.v, prec);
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
        out.g = decide_benches(bm, st, k, m);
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
    for (int j = 0; j <= 12; ++j) cands.push_back(ceil_decimal(solver_t_hi, j));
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

// ---- sweeps over the approach ---------------------------------------------------------

// Sweep boxes are far wider than 2^-64 relative: 64-bit balls lose nothing there
// and cost half as much as 128-bit ones.
const slong SWEEP_PREC = 64;

int sweep_threads()
{
    unsigned n = std::thread::hardware_concurrency();
    return n >= 2 ? 2 : 1;
}

// No pair collides for any t in [0, T] (T a decimal text): the head angles
// [theta0(T), theta_start] are covered by certified boxes.
bool head_angle_ball(Ctx &X, const BallModel &bm, const char *T_text, arb_t th, std::string &why)
{
    Ball T;
    double h, hd;
    if (!ball_from_decimal(T.v, T_text, 128) ||
        dragon_head_theta(&X.c.model, std::strtod(T_text, nullptr), &h, &hd) != DRAGON_OK ||
        !ball_head_theta(bm, T.v, h, th, why)) {
        why = "cannot enclose the head angle at " + std::string(T_text) + " s: " + why;
        return false;
    }
    return true;
}

// ... and for t in [T0, T] when T0_text is given.
SweepOut sweep_until_time(Ctx &X, const char *T_text, int ex_k = -1, int ex_m = -1, int only_k = -1, int only_m = -1,
                          const char *T0_text = nullptr)
{
    SweepOut o;
    std::string why;
    BallModel bm;
    if (!ball_model_init(bm, X.c, SWEEP_PREC, why)) { o.why = why; return o; }
    Ball th, th0;
    if (!head_angle_ball(X, bm, T_text, th.v, why)) { o.why = why; return o; }
    double top = ball_hi(bm.theta0.v);
    if (T0_text) {
        if (!head_angle_ball(X, bm, T0_text, th0.v, why)) { o.why = why; return o; }
        top = ball_hi(th0.v);
    }
    double budget = X.opt.budget_seconds - X.elapsed();
    return sweep_head_angles(bm, ball_lo(th.v), top, budget, sweep_threads(), ex_k, ex_m, only_k, only_m);
}

std::string sweep_stats(const SweepOut &s)
{
    std::ostringstream o;
    o << s.boxes << " head-angle boxes, " << s.pairs << " pair certificates (" << s.exact << " exact CGAL, the rest by interval projections), "
      << s.pruned << " pairs apart by bounding boxes, " << s.splits << " splits, " << fmt(s.seconds, 3) << " s";
    return o.str();
}

std::string sweep_json(const SweepOut &s)
{
    std::ostringstream o;
    o << "{\"boxes\":" << s.boxes << ",\"pair_certificates\":" << s.pairs << ",\"exact_certificates\":" << s.exact
      << ",\"pruned_pairs\":" << s.pruned << ",\"splits\":" << s.splits << ",\"seconds\":" << s.seconds;
    if (s.result == Sweep::COLLISION) o << ",\"collision\":" << s.witness_json;
    o << "}";
    return o.str();
}

std::string sweep_undecided(const dragon_case_t &c, const SweepOut &s)
{
    std::string r = s.why;
    if (s.k >= 0)
        r += " [benches " + label(s.k, c.model.benches) + " and " + label(s.m, c.model.benches) + ", head angle in [" +
             fmt(s.box_lo, 15) + ", " + fmt(s.box_hi, 15) + "] rad]";
    return r + "; a larger --budget or a claim farther from contact would decide it";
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
        if (!c.uturn_path) {
            if (!ball_state_at_time(bm, c.time.text, st, why)) {
                o.sentence = "could not enclose the state at t = " + std::string(c.time.text) + " s: " + why;
                return o;
            }
        } else {
            // on the U-turn path: head at s0 = v t (exact decimals), the chain by path_chain
            BallPath bp;
            PathChain pc;
            Ball t, s0;
            if (!ball_path_init(bp, c.model_text.pitch.text, c.radius.text, c.ratio.text, prec, why)) { o.sentence = why; return o; }
            ball_from_decimal(t.v, c.time.text, prec);
            arb_mul(s0.v, bm.v.v, t.v, prec);
            if (!path_chain(bm, bp, s0.v, nullptr, pc, why)) {
                o.sentence = "could not enclose the state on the U-turn at t = " + std::string(c.time.text) + " s: " + why;
                return o;
            }
            int n = bm.N + 1;
            st.x.assign(n, Ball());
            st.y.assign(n, Ball());
            st.speed.assign(n, Ball());
            for (int k = 0; k < n; ++k) {
                arb_set(st.x[k].v, pc.pt[k].x.v);
                arb_set(st.y[k].v, pc.pt[k].y.v);
                arb_mul(st.speed[k].v, pc.R[k].v, bm.v.v, prec);
            }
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

Outcome decide_safe_uturn(Ctx &X);

Outcome decide_safe_until(Ctx &X)
{
    const dragon_case_t &c = X.c;
    if (c.uturn_path) return decide_safe_uturn(X);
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
        SweepOut sw = sweep_until_time(X, c.time.text);
        o.witness_json = sweep_json(sw);
        if (sw.result == Sweep::SAFE) {
            o.verdict = Verdict::CERTIFIED;
            o.sentence = "no two benches touch at any t in [0, " + std::string(c.time.text) + "] s: " + sweep_stats(sw);
        } else if (sw.result == Sweep::COLLISION) {
            o.verdict = Verdict::REFUTED;
            o.sentence = label(sw.k, c.model.benches) + " and " + label(sw.m, c.model.benches) +
                         " overlap for every head angle in [" + fmt(sw.box_lo, 15) + ", " + fmt(sw.box_hi, 15) +
                         "] rad, reached before " + c.time.text + " s (" + sw.why + ")";
        } else {
            o.sentence = "not certified: " + sweep_undecided(c, sw);
        }
        return o;
    }
    o.sentence = std::string("the solver could not search: ") + dragon_strerror(s);
    return o;
}

Outcome decide_first_collision(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    Ball lo, hi;
    plus_minus(c.time, c.tolerance, 128, lo.v, hi.v);
    dragon_collision_t hit;
    // the solver's bracket must be finer than the claimed interval
    double stol = std::max(1e-12, std::min(1e-9, c.tolerance.value / 8));
    dragon_status s = dragon_collide_first(&c.model, 0.0, ball_hi(hi.v) + 1.0, stol, &hit);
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
        // certify: a proven collision by the upper end, and no collision before the lower end
        std::string tw;
        PairProof pp;
        if (!witness_collision(X, hit.t_hi, -1.0, hi, tw, pp)) {
            o.sentence = "the solver's collision at " + fmt(hit.t_hi, 13) + " s could not be proven by the upper end";
            return o;
        }
        std::string lo_text = decimal_add(c.time.text, c.tolerance.text, -1);  // exact
        if (lo_text.empty()) { o.sentence = "time or tolerance is not a plain decimal"; return o; }
        SweepOut sw = sweep_until_time(X, lo_text.c_str());
        std::string wit = "{\"collision\":" + pair_witness_json(tw, pp) + ",\"safe_before\":" + sweep_json(sw) + "}";
        o.witness_json = wit;
        if (sw.result == Sweep::COLLISION) {
            o.verdict = Verdict::REFUTED;
            o.sentence = "a collision before " + std::string(c.time.text) + " - " + c.tolerance.text + " s is proven: " +
                         label(sw.k, c.model.benches) + " and " + label(sw.m, c.model.benches) + " overlap for head angles in [" +
                         fmt(sw.box_lo, 15) + ", " + fmt(sw.box_hi, 15) + "] rad";
            return o;
        }
        if (sw.result != Sweep::SAFE) {
            o.sentence = overlap_sentence(c, tw, pp) + ", but safety before the lower end is not certified: " + sweep_undecided(c, sw);
            return o;
        }
        std::string both = "no collision for t in [0, " + lo_text + "] s (" + sweep_stats(sw) + ") and " + overlap_sentence(c, tw, pp);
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
        o.sentence = "the first collision is in [" + lo_text + ", " + tw + "] s: " + both;
        return o;
    }
    // the solver sees no collision by the upper end: refute by certifying safety there
    std::string hi_text = decimal_add(c.time.text, c.tolerance.text, +1);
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

// ---- min_pitch (witness side) ---------------------------------------------------------------

struct PitchBoxProof {
    std::string lo, hi, theta;
    PairProof p;
};

void set_pitch(BallModel &bm, const arb_t pitch)
{
    slong prec = bm.prec;
    arb_set(bm.pitch.v, pitch);
    arb_div(bm.b.v, bm.pitch.v, bm.pi.v, prec);
    arb_mul_2exp_si(bm.b.v, bm.b.v, -1);
    for (int i = 0; i < 2; ++i) {
        arb_div(bm.D2[i].v, bm.d[i].v, bm.b.v, prec);
        arb_sqr(bm.D2[i].v, bm.D2[i].v, prec);
    }
    bm.dbl.pitch = ball_mid(pitch);
}

// Feasibility of every pitch in the ball: no collision for any head angle in
// [R / b, theta_start], i.e. on the whole approach up to and including the
// moment the head reaches radius R.
SweepOut sweep_pitch(Ctx &X, const arb_t pitch)
{
    SweepOut o;
    std::string why;
    BallModel bm;
    if (!ball_model_init(bm, X.c, SWEEP_PREC, why)) { o.why = why; return o; }
    set_pitch(bm, pitch);
    Ball R, thR;
    ball_from_decimal(R.v, X.c.radius.text, 128);
    arb_div(thR.v, R.v, bm.b.v, 128);
    if (!arb_lt(thR.v, bm.theta0.v)) { o.why = "the head starts inside the circle"; return o; }
    return sweep_head_angles(bm, ball_lo(thR.v), ball_hi(bm.theta0.v), X.opt.budget_seconds - X.elapsed(), sweep_threads());
}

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
        set_pitch(bm, box);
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
        GeoResult g = decide_benches(bm, bs, cd.k, cd.m);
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
        if (mag_cmp_2exp_si(arb_radref(bs.x[cd.k].v), -60) > 0) return false;
    }
    return false;
}

// Cover [lo, hi] (balls) by pitch boxes proven infeasible: an adaptive sweep from
// lo (widen after a success, halve after a failure); the last successful
// configuration is tried first, and after a failure fresh ones from the solver. Consecutive boxes share their exact dyadic end points, so their
// union covers [lo, hi].
bool cover_range(Ctx &X, const arb_t lo, const arb_t hi, std::vector<PitchBoxProof> &proofs, std::string &why)
{
    const slong P = 256;
    Ball pos, next, box, w, width, wmin;
    arb_set(pos.v, lo);
    arb_sub(width.v, hi, lo, P);
    arb_get_mid_arb(w.v, width.v);
    arb_mul_2exp_si(w.v, w.v, -3);
    arb_mul_2exp_si(wmin.v, w.v, -24);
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
        if (misses > 0 || last.empty()) {
            std::vector<Cand> fresh = pitch_candidates(X, box.v, why);
            for (const Cand &cd : last) fresh.push_back(cd);
            if (fresh.size() > 8) fresh.resize(8);
            last.swap(fresh);
        }
        for (size_t i = 0; i < last.size() && !ok; ++i)
            if ((ok = try_candidate(X, box.v, last[i], pb)) && i > 0) std::swap(last[0], last[i]);
        if (ok) {
            misses = 0;
            proofs.push_back(pb);
            if (final) return true;
            arb_set(pos.v, next.v);
            arb_mul_2exp_si(w.v, w.v, 1);  // try a box twice as wide next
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
bool cover_infeasible(Ctx &X, const arb_t lo, const arb_t hi, std::vector<PitchBoxProof> &proofs, std::string &why)
{
    if (sweep_threads() < 2 || arb_equal(lo, hi)) return cover_range(X, lo, hi, proofs, why);
    Ball mid;
    arb_add(mid.v, lo, hi, 256);
    arb_mul_2exp_si(mid.v, mid.v, -1);
    arb_get_mid_arb(mid.v, mid.v);
    std::vector<PitchBoxProof> p2;
    std::string why2;
    bool ok2 = false;
    std::thread t([&] {
        ok2 = cover_range(X, mid.v, hi, p2, why2);
        flint_cleanup();  // free this thread's FLINT/Arb caches
    });
    bool ok1 = cover_range(X, lo, mid.v, proofs, why);
    t.join();
    proofs.insert(proofs.end(), p2.begin(), p2.end());
    if (ok1 && !ok2) why = why2;
    return ok1 && ok2;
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
    plus_minus(c.pitch, c.tolerance, P, lo.v, hi.v);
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
    // p + tol feasible?
    SweepOut sf = sweep_pitch(X, hi.v);
    std::string stats_json = "\"feasible_above\":" + sweep_json(sf);
    if (sf.result == Sweep::UNDECIDED) {
        o.sentence = "feasibility of pitch + tolerance is not certified: " + sweep_undecided(c, sf);
        o.witness_json = "{" + stats_json + "}";
        return o;
    }
    if (sf.result == Sweep::COLLISION) {
        o.sentence = "pitch + tolerance is proven infeasible (" + label(sf.k, c.model.benches) + " and " +
                     label(sf.m, c.model.benches) + " overlap for head angles in [" + fmt(sf.box_lo, 15) + ", " +
                     fmt(sf.box_hi, 15) + "] rad), so the minimum is not below it; the solver saw it feasible";
        o.witness_json = "{" + stats_json + "}";
        return o;
    }
    // p - tol infeasible?
    std::vector<PitchBoxProof> proofs;
    if (!cover_infeasible(X, lo.v, lo.v, proofs, why)) {
        SweepOut sl = sweep_pitch(X, lo.v);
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
    if (c.range[0].present) {
        Ball r0;
        ball_from_decimal(r0.v, c.range[0].text, P);
        std::vector<PitchBoxProof> rp;
        if (!cover_infeasible(X, r0.v, lo.v, rp, why)) {
            o.sentence = "pitch + tolerance is feasible and " + below + ", but the range below is not proven infeasible: " + why;
            return o;
        }
        below += "; every pitch in [" + std::string(c.range[0].text) + ", pitch - tolerance] is proven infeasible by " +
                 std::to_string(rp.size()) + " pitch boxes";
        proofs.insert(proofs.end(), rp.begin(), rp.end());
    }
    o.verdict = Verdict::CERTIFIED;
    o.sentence = "the minimum pitch is in [" + std::string(c.pitch.text) + " - " + c.tolerance.text + ", " + c.pitch.text +
                 " + " + c.tolerance.text + "] m: pitch + tolerance is feasible (" + sweep_stats(sf) + "); " + below;
    o.witness_json = "{" + stats_json + ",\"infeasible_boxes\":" + boxes_json(proofs) + "}";
    return o;
}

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
        struct Q { const char *name; const dragon_number_t *n; const arb_struct *v; } qs[] = {
            {"length", &c.length, p.length.v}, {"r1", &c.r1, p.r1.v}, {"r2", &c.r2, p.r2.v}};
        bool all_in = true, undecided = false;
        std::string refuted, enc;
        for (const Q &q : qs) {
            if (!q.n->present) continue;
            Ball lo, hi;
            plus_minus(*q.n, c.tolerance, prec, lo.v, hi.v);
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

// The U-turn path and the troupe on it for a case, in 128-bit balls (pitch: the path's).
bool path_setup(const dragon_case_t &c, const char *pitch, BallPath &p, BallModel &m, std::string &why)
{
    return ball_path_init(p, pitch, c.radius.text, c.ratio.text, 128, why) && ball_model_init(m, c, 128, why, pitch, pitch);
}

// safe_until on the U-turn: no two non-adjacent benches touch for t in [from, time],
// i.e. for head positions s0 in [v from, v time], by the collision cover of uturn.h.
Outcome decide_safe_uturn(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    std::string why;
    const slong prec = 128;
    BallPath p;
    BallModel m;
    if (!path_setup(c, c.model_text.pitch.text, p, m, why)) {
        o.sentence = why;
        return o;
    }
    Ball t0, t1, e;
    ball_from_decimal(t0.v, c.from.text, prec);
    ball_from_decimal(t1.v, c.time.text, prec);
    arf_t lo, hi;
    arf_init(lo);
    arf_init(hi);
    arb_mul(e.v, m.v.v, t0.v, prec);
    arb_get_lbound_arf(lo, e.v, prec);
    arb_mul(e.v, m.v.v, t1.v, prec);
    arb_get_ubound_arf(hi, e.v, prec);
    CoverOut cv = cover_collisions(m, p, lo, hi, X.opt.budget_seconds - X.elapsed());
    arf_clear(lo);
    arf_clear(hi);
    std::ostringstream w;
    w << "{\"boxes\":" << cv.boxes << ",\"splits\":" << cv.splits << ",\"pair_certificates\":" << cv.pair_certs
      << ",\"seconds\":" << fmt(cv.seconds, 4);
    std::string window = "[" + std::string(c.from.text) + ", " + c.time.text + "] s";
    if (cv.result == CoverOut::PROVEN) {
        o.verdict = Verdict::CERTIFIED;
        o.sentence = "no two benches touch on the U-turn at any t in " + window + ": " + std::to_string(cv.boxes) +
                     " boxes of head positions, " + std::to_string(cv.pair_certs) + " pair certificates, " +
                     std::to_string(cv.splits) + " splits, " + fmt(cv.seconds, 3) + " s";
    } else if (cv.result == CoverOut::EXCEEDED) {
        o.verdict = Verdict::REFUTED;
        std::string where = cv.witness_box[0] == cv.witness_box[1]
                                ? "at head position s0 = " + fmt(cv.witness_box[0], 17) + " m (t = s0 / v)"
                                : "for every head position in [" + fmt(cv.witness_box[0], 15) + ", " +
                                      fmt(cv.witness_box[1], 15) + "] m";
        o.sentence = label(cv.witness_k, c.model.benches) + " and " + label(cv.witness_m, c.model.benches) + " overlap on the U-turn " +
                     where + ", inside " + window + " (" + cv.witness_ratio + ")";
        w << ",\"path\":\"uturn\",\"pair\":[" << cv.witness_k << "," << cv.witness_m << "],\"head_positions\":["
          << fmt(cv.witness_box[0], 17) << "," << fmt(cv.witness_box[1], 17) << "],\"time\":" << fmt(cv.witness_s / c.model.head_speed, 17);
        if (!cv.cert.empty()) w << ",\"geometry\":" << cv.cert;
    } else {
        o.sentence = "not certified: " + cv.why + "; a larger --budget would decide it";
    }
    w << "}";
    o.witness_json = w.str();
    return o;
}

// max_head_speed: (1) at speed v - tol every ratio v_k / v_0 < limit / (v - tol) for
// every head position of the window (cover_ratio), and (2) at v + tol some handle
// exceeds the limit inside its window (a proven point). Head at s = speed * t.
Outcome decide_max_head_speed(Ctx &X)
{
    const dragon_case_t &c = X.c;
    Outcome o;
    std::string why;
    const slong prec = 128;
    BallPath p;
    BallModel m;
    if (!path_setup(c, c.pitch.text, p, m, why)) {
        o.sentence = why;
        return o;
    }
    Ball vlo, vhi, L, w0, w1, tau1, tau2, e;
    plus_minus(c.speed, c.tolerance, prec, vlo.v, vhi.v);
    ball_from_decimal(L.v, c.limit.text, prec);
    ball_from_decimal(w0.v, c.window[0].text, prec);
    ball_from_decimal(w1.v, c.window[1].text, prec);
    arb_div(tau1.v, L.v, vlo.v, prec);
    arb_div(tau2.v, L.v, vhi.v, prec);
    // windows of head positions: [v w0, v w1]; outer ends for the cover, inner for the witness
    arf_t c_lo, c_hi, i_lo, i_hi;
    arf_init(c_lo); arf_init(c_hi); arf_init(i_lo); arf_init(i_hi);
    arb_mul(e.v, vlo.v, w0.v, prec);
    arb_get_lbound_arf(c_lo, e.v, prec);
    arb_mul(e.v, vlo.v, w1.v, prec);
    arb_get_ubound_arf(c_hi, e.v, prec);
    arb_mul(e.v, vhi.v, w0.v, prec);
    arb_get_ubound_arf(i_lo, e.v, prec);
    arb_mul(e.v, vhi.v, w1.v, prec);
    arb_get_lbound_arf(i_hi, e.v, prec);
    auto done = [&]() { arf_clear(c_lo); arf_clear(c_hi); arf_clear(i_lo); arf_clear(i_hi); };
    // the solver's peak as the witness candidate
    dragon_model_t dm = c.model;
    dm.pitch = c.pitch.value;
    dm.head_speed = 1;
    dragon_maxspeed_t pk;
    double s_from = std::fmin(c.window[0].value * (c.speed.value - c.tolerance.value), c.window[0].value * (c.speed.value + c.tolerance.value));
    double s_to = std::fmax(c.window[1].value * (c.speed.value - c.tolerance.value), c.window[1].value * (c.speed.value + c.tolerance.value));
    if (dragon_uturn_max_ratio(&dm, &p.dbl, s_from, s_to, 0.05, c.limit.value, &pk) != DRAGON_OK) {
        o.sentence = "the solver found no speed peak to test";
        done();
        return o;
    }
    double s_star = 0.5 * (pk.t_lo + pk.t_hi);
    PathChain at;
    if (!path_chain_at(m, p, s_star, at, why)) {
        o.sentence = "the chain at the solver's peak cannot be enclosed: " + why;
        done();
        return o;
    }
    int kb = 0;
    for (size_t k = 1; k < at.ratio.size(); ++k)
        if (ball_lo(at.ratio[k].v) > ball_lo(at.ratio[kb].v)) kb = (int)k;
    const arb_struct *W = at.ratio[kb].v;
    arf_t sf;
    arf_init(sf);
    arf_set_d(sf, s_star);
    bool in_inner = arf_cmp(sf, i_lo) >= 0 && arf_cmp(sf, i_hi) <= 0;
    bool in_cover = arf_cmp(sf, c_lo) >= 0 && arf_cmp(sf, c_hi) <= 0;
    arf_clear(sf);
    std::ostringstream peak;
    peak << "\"peak\":{\"s0\":" << fmt(s_star, 17) << ",\"handle\":" << kb << ",\"ratio\":\"" << ball_str(W, 15) << "\"}";
    std::string hl = hlabel(kb, c.model.benches);
    if (in_cover && arb_gt(W, tau1.v)) {
        o.verdict = Verdict::REFUTED;
        o.sentence = "at speed " + std::string(c.speed.text) + " - " + c.tolerance.text + " m/s " + hl + " already exceeds " +
                     c.limit.text + " m/s: its speed ratio at head position s0 = " + fmt(s_star, 12) + " m is " + ball_str(W, 12) +
                     " > limit / (speed - tolerance)";
        o.witness_json = "{" + peak.str() + "}";
        done();
        return o;
    }
    bool part2 = in_inner && arb_gt(W, tau2.v);
    if (!part2) {
        // maybe even v + tol is safe: prove it over its whole window
        arf_t o_lo, o_hi;
        arf_init(o_lo); arf_init(o_hi);
        arb_mul(e.v, vhi.v, w0.v, prec);
        arb_get_lbound_arf(o_lo, e.v, prec);
        arb_mul(e.v, vhi.v, w1.v, prec);
        arb_get_ubound_arf(o_hi, e.v, prec);
        CoverOut cv = cover_ratio(m, p, o_lo, o_hi, tau2.v, X.opt.budget_seconds - X.elapsed());
        arf_clear(o_lo); arf_clear(o_hi);
        done();
        if (cv.result == CoverOut::PROVEN) {
            o.verdict = Verdict::REFUTED;
            o.sentence = "even at speed " + std::string(c.speed.text) + " + " + c.tolerance.text + " m/s no handle exceeds " + c.limit.text +
                         " m/s (every speed ratio proven below limit / (speed + tolerance) on " + std::to_string(cv.boxes) +
                         " boxes of head positions; largest bound " + fmt(cv.max_upper, 12) + "): the speed is not the largest";
            o.witness_json = "{" + peak.str() + ",\"boxes\":" + std::to_string(cv.boxes) + "}";
            return o;
        }
        o.sentence = "the peak ratio " + ball_str(W, 12) + " is not proven above limit / (speed + tolerance), and the cover of the "
                     "window at speed + tolerance did not finish (" + cv.why + "); a larger tolerance or --budget would decide it";
        return o;
    }
    CoverOut cv = cover_ratio(m, p, c_lo, c_hi, tau1.v, X.opt.budget_seconds - X.elapsed());
    done();
    std::ostringstream w;
    w << "{" << peak.str() << ",\"boxes\":" << cv.boxes << ",\"splits\":" << cv.splits << ",\"cover_seconds\":" << fmt(cv.seconds, 4)
      << ",\"largest_upper_bound\":" << fmt(cv.max_upper, 15) << "}";
    o.witness_json = w.str();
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
    o.sentence = "the largest head speed is in [" + std::string(c.speed.text) + " - " + c.tolerance.text + ", " + c.speed.text + " + " +
                 c.tolerance.text + "] m/s: every speed ratio is proven below limit / (speed - tolerance) over the window (" +
                 std::to_string(cv.boxes) + " boxes, largest bound " + fmt(cv.max_upper, 12) + ", " + fmt(cv.seconds, 3) + " s), and " +
                 hl + " reaches ratio " + ball_str(W, 12) + " > limit / (speed + tolerance) at head position s0 = " + fmt(s_star, 12) + " m";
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
    case DRAGON_CLAIM_UTURN: o = decide_uturn(X); break;
    case DRAGON_CLAIM_MAX_HEAD_SPEED: o = decide_max_head_speed(X); break;
    default:
        o.sentence = std::string("claims of kind \"") + dragon_claim_kind_name(c.kind) +
                     "\" (the U-turn) are not implemented in this version of dragon-verify";
        break;
    }
    if (o.witness_json.empty()) o.witness_json = "null";
    o.seconds = X.elapsed();
    return o;
}

namespace {
// a decimal text of v rounded down (dir < 0) or up (dir > 0) at j decimals
std::string round_decimal(double v, int j, int dir)
{
    double sc = std::pow(10.0, j);
    double n = dir < 0 ? std::floor(v * sc) : std::ceil(v * sc);
    char b[64];
    snprintf(b, sizeof b, "%.*f", j, n / sc);
    return b;
}
void set_number(dragon_number_t &n, const std::string &text)
{
    n.present = 1;
    snprintf(n.text, sizeof n.text, "%s", text.c_str());
    n.value = std::strtod(n.text, nullptr);
}
}  // namespace

Outcome tighten_case(const dragon_case_t &c0, const Options &opt, std::string *interval)
{
    Outcome o;
    dragon_case_t c = c0;  // shallow copy: handles are not used by these kinds
    std::string lo, hi;
    if (c.kind == DRAGON_CLAIM_FIRST_COLLISION) {
        dragon_collision_t hit;
        double b = dragon_model_b(&c.model);
        double to = 0.999 * dragon_spiral_arclength(b, dragon_model_theta_start(&c.model)) / c.model.head_speed;
        if (dragon_collide_first(&c.model, 0, to, 1e-10, &hit) != DRAGON_OK) {
            o.sentence = "the solver finds no collision to tighten around";
            return o;
        }
        lo = round_decimal(hit.t_lo, 9, -1);  // 9 decimals: the sweep resolves margins ~1e-11 m
        hi = round_decimal(hit.t_hi, 9, +1);
        c.has_pair = 1;
        c.pair[0] = hit.k;
        c.pair[1] = hit.m;
    } else if (c.kind == DRAGON_CLAIM_MIN_PITCH) {
        dragon_pitch_result_t r;
        if (dragon_pitch_min(&c.model, c.radius.value, 0.35, 0.55, 21, 1e-10, &r) != DRAGON_OK || r.lo_feasible) {
            o.sentence = "the solver finds no minimum pitch in [0.35, 0.55] to tighten around";
            return o;
        }
        lo = round_decimal(r.pitch_lo, 10, -1);
        hi = round_decimal(r.pitch_hi, 10, +1);
        c.range[0].present = 0;
    } else {
        o.sentence = "--tighten applies to first_collision and min_pitch cases";
        return o;
    }
    // claim: the midpoint +- half the width, both exact decimals
    std::string sum = decimal_add(lo.c_str(), hi.c_str(), +1), diff = decimal_add(hi.c_str(), lo.c_str(), -1);
    Ball s2, d2;
    // halves of decimals are decimals: multiply by 5 and shift one place
    std::string mid = decimal_add(sum.c_str(), "0", +1), half = diff;
    {
        mpz_t m;
        mpz_init(m);
        long e;
        parse_decimal(sum.c_str(), m, e);
        mpz_mul_ui(m, m, 5);
        char *t = mpz_get_str(nullptr, 10, m);
        mid = std::string(t) + "e" + std::to_string(e - 1);
        free(t);
        parse_decimal(diff.c_str(), m, e);
        mpz_mul_ui(m, m, 5);
        t = mpz_get_str(nullptr, 10, m);
        half = std::string(t) + "e" + std::to_string(e - 1);
        free(t);
        mpz_clear(m);
        mid = decimal_add(mid.c_str(), "0", +1);
        half = decimal_add(half.c_str(), "0", +1);
    }
    if (c.kind == DRAGON_CLAIM_FIRST_COLLISION) set_number(c.time, mid);
    else set_number(c.pitch, mid);
    set_number(c.tolerance, half);
    o = decide_case(c, opt);
    if (o.verdict == Verdict::CERTIFIED && interval) *interval = "[" + lo + ", " + hi + "]";
    return o;
}

}  // namespace dv
