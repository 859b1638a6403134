// claims_common.cpp - what the per-family deciders share (claims_common.h).
#include "claims_common.h"
#include "tangency.h"
#include "reuse.h"
#include "progress.h"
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
std::string fmt_up(double x, int prec)
{
    char b[48];
    snprintf(b, sizeof b, "%.*g", prec, x);
    for (int i = 0; i < 4 && std::strtod(b, nullptr) < x; ++i) {  // round the printed text up, not to nearest
        double y = std::strtod(b, nullptr), step = std::fabs(y) * std::pow(10.0, 1 - prec);
        snprintf(b, sizeof b, "%.*g", prec, y + (i + 1) * step * 0.5);
    }
    return b;
}

const dragon_number_t &widest_width(const dragon_case_t &c, std::string *field)
{
    const dragon_model_text_t &t = c.model_text;
    if (field) *field = "model.width";
    if (!t.widths) return t.width;
    int best = 0;
    for (int k = 1; k < c.model.benches; ++k) {
        bool ok = true;
        if (decimal_cmp_scaled(t.widths[k].text, 1, t.widths[best].text, &ok) > 0 && ok) best = k;
        if (!ok) throw DecimalError("model.widths[" + std::to_string(k) + "]", "not a decimal number");
    }
    if (field) *field = "model.widths[" + std::to_string(best) + "]";
    return t.widths[best];
}

std::string fmt(double x, int prec)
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
    snprintf(b, sizeof b, "%.*f", j, n / s + 0.0);  // + 0.0: never "-0"
    if (b[0] == '-' && std::strspn(b + 1, "0.") == std::strlen(b + 1)) std::memmove(b, b + 1, std::strlen(b));
    return b;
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
void plus_minus(const dragon_number_t &value, const char *value_field, const dragon_number_t &tol, slong prec, arb_t lo,
                arb_t hi)
{
    Ball v, t;
    need_decimal(v.v, value, value_field, prec);
    need_decimal(t.v, tol, "claim.tolerance", prec);
    arb_sub(lo, v.v, t.v, prec);
    arb_add(hi, v.v, t.v, prec);
}

// ---- the path of a claim ------------------------------------------------------------

bool on_path(const dragon_case_t &c) { return c.model.path != nullptr || c.uturn_path; }

bool path_ctx(const dragon_case_t &c, const char *uturn_pitch, slong prec, PathCtx &x, std::string &why)
{
    x.own = c.model.path != nullptr;
    if (x.own) {
        x.where = "on the path";
        if (!ball_path_from_case(x.p, c, prec, why) || !ball_model_init(x.m, c, prec, why)) return false;
        need_decimal(x.s_head.v, c.path_text.head, "model.path.head", prec);
        return true;
    }
    x.where = "on the U-turn";
    arb_zero(x.s_head.v);
    return ball_path_init(x.p, uturn_pitch, c.radius.text, c.ratio.text, prec, why) &&
           ball_model_init(x.m, c, prec, why, uturn_pitch, uturn_pitch);
}

void head_position(const PathCtx &x, const dragon_number_t &t, const char *field, arb_t out, slong prec)
{
    Ball tb;
    need_decimal(tb.v, t, field, prec);
    arb_mul(out, x.m.v.v, tb.v, prec);
    arb_add(out, out, x.s_head.v, prec);
}

bool ball_state_of_case(const dragon_case_t &c, const BallModel &bm, const char *t_text, BallState &st, std::string &why)
{
    if (!on_path(c)) return ball_state_at_time(bm, t_text, st, why);
    slong prec = bm.prec;
    PathCtx x;
    if (!path_ctx(c, c.model_text.pitch.text, prec, x, why)) return false;
    dragon_number_t t{};
    t.present = 1;
    snprintf(t.text, sizeof t.text, "%s", t_text);
    Ball s0;
    head_position(x, t, "the instant", s0.v, prec);
    PathChain pc;
    if (!path_chain(bm, x.p, s0.v, nullptr, pc, why)) {
        why = "could not enclose the troupe " + x.where + " at t = " + std::string(t_text) + " s: " + why;
        return false;
    }
    int n = bm.N + 1;
    st = BallState();
    st.x.assign(n, Ball());
    st.y.assign(n, Ball());
    st.speed.assign(n, Ball());
    for (int k = 0; k < n; ++k) {
        arb_set(st.x[k].v, pc.pt[k].x.v);
        arb_set(st.y[k].v, pc.pt[k].y.v);
        arb_abs(st.speed[k].v, pc.R[k].v);  // a speed is |R_k| v_0 (R_k may be negative)
        arb_mul(st.speed[k].v, st.speed[k].v, bm.v.v, prec);
    }
    return true;
}

// ---- a proven overlap of two benches at one instant ------------------------------

// Decide benches (k, m) at time t_text, escalating precision.
bool decide_pair_at_time(const dragon_case_t &c, const char *t_text, int k, int m, long max_prec, PairProof &out)
{
    // only benches at least two apart can collide (neighbours share a handle and
    // "overlap" there): checked here, for every caller, never left to the solver
    if (k < 0 || m < 0 || k >= c.model.benches || m >= c.model.benches || std::abs(k - m) < 2) {
        out.why = "benches " + std::to_string(k) + " and " + std::to_string(m) + " are not a pair two apart";
        return false;
    }
    for (long prec = 128; prec <= max_prec; prec *= 2) {
        BallModel bm;
        if (!ball_model_init(bm, c, prec, out.why)) return false;
        BallState st;
        if (!ball_state_of_case(c, bm, t_text, st, out.why)) return false;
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
        const double reach = 2 * dragon_model_max_length(&m) + 2 * dragon_model_max_width(&m);
        const double reach2 = reach * reach;
        std::vector<std::pair<double, std::pair<int, int>>> v;
        for (int i = 0; i < m.benches; ++i) {
            for (int j = i + 2; j < m.benches; ++j) {
                double dx = rc[i].c[0][0] - rc[j].c[0][0], dy = rc[i].c[0][1] - rc[j].c[0][1];
                if (dx * dx + dy * dy > reach2) continue;  // hint only: corners farther apart than two benches cannot overlap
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
bool decimal_positive(const std::string &text)
{
    bool ok = true;
    int c = decimal_cmp_scaled(text.c_str(), 1, "0", &ok);
    return ok && c > 0;
}

bool witness_collision(Ctx &X, double solver_t_hi, double after, const Ball &upto, std::string &t_w, PairProof &pp,
                       const arb_struct *t_hint, int hint_k, int hint_m, bool strict)
{
    std::vector<std::string> cands;
    if (t_hint) {
        // a little after the contact, earliest first: the overlap grows from 0 there
        // (slowly, for a graze), and an instant on the contact itself cannot be decided
        Ball t;
        for (double dt : {1e-15, 1e-14, 3e-14, 1e-13, 3e-13, 1e-12, 1e-11, 1e-10, 1e-9})
            for (int j = 17; j >= 13; --j) {
                arb_set_d(t.v, dt);
                arb_add(t.v, t.v, t_hint, 192);
                std::string ts = decimal_round(t.v, j, +1);
                if (std::find(cands.begin(), cands.end(), ts) == cands.end()) cands.push_back(ts);
            }
    }
    for (int j = 0; j <= 12; ++j) cands.push_back(ceil_decimal(solver_t_hi, j));
    // the first overlap proven; one whose interior point is a pair of doubles (a
    // short certificate) is preferred among the next few candidates over one that
    // needed the exact intersection's point (a sliver just after the contact)
    bool have = false;
    int after_first = 0;
    for (const std::string &ts : cands) {
        if (have && ++after_first > 6) break;
        if (X.over_budget()) return have;
        if (ts.empty()) continue;
        Ball tb;
        need_decimal(tb.v, ts, "a candidate instant", 128);
        if (strict ? !arb_lt(tb.v, upto.v) : !arb_le(tb.v, upto.v)) continue;  // must be proven < (<=) the bound
        if (!arb_is_nonnegative(tb.v)) continue;  // and an instant of the motion (t >= 0)
        double t = std::strtod(ts.c_str(), nullptr);
        if (!(t > after)) continue;
        // the hint's pair first; the solver's overlapping pairs (up to three pairs in all)
        // are listed only when it does not prove an overlap
        std::vector<std::pair<int, int>> pairs;
        if (hint_k >= 0) pairs.push_back({std::min(hint_k, hint_m), std::max(hint_k, hint_m)});
        bool listed = false;
        for (size_t i = 0; i < 3; ++i) {
            if (i == pairs.size()) {
                if (listed) break;
                listed = true;
                for (const auto &q : overlapping_pairs(X.c.model, t))
                    if (hint_k < 0 || q != pairs[0]) pairs.push_back(q);
                if (i == pairs.size()) break;
            }
            const std::pair<int, int> pr = pairs[i];
            PairProof p;
            if (!decide_pair_at_time(X.c, ts.c_str(), pr.first, pr.second, X.opt.max_prec, p)) continue;
            if (p.g.verdict != Geo::OVERLAP) continue;
            bool exact_point = p.g.long_point;
            if (!have || !exact_point) { t_w = ts; pp = p; have = true; }
            if (!exact_point) return true;
            break;
        }
    }
    return have;
}

bool witness_near_sweep(Ctx &X, const SweepOut &sw, const Ball &upto, std::string &t_w, PairProof &pp, bool strict)
{
    if (sw.k < 0 || sw.m < 0 || !(sw.box_lo > 0) || X.over_budget()) return false;
    const dragon_model_t &m = X.c.model;
    // the instant of the box's head angle (a hint only)
    double b = dragon_model_b(&m);
    double t_near = (dragon_spiral_arclength(b, dragon_model_theta_start(&m)) - dragon_spiral_arclength(b, sw.box_lo)) / m.head_speed;
    Ball tc;
    if (!contact_instant_candidate(X.c, t_near, sw.k, sw.m, tc.v)) return false;
    return witness_collision(X, ball_mid(tc.v), -1.0, upto, t_w, pp, tc.v, sw.k, sw.m, strict);
}

bool contact_instant_candidate(const dragon_case_t &c, double t_near, int k, int m, arb_t t_out)
{
    if (on_path(c)) return false;  // the contact equations are the spiral's (tangency.h)
    BallModel bm;
    std::string why;
    if (!ball_model_init(bm, c, 192, why)) return false;
    dragon_state_t *st = dragon_state_alloc(c.model.benches);
    if (!st) return false;
    bool ok = dragon_state_at_time(&c.model, t_near, st) == DRAGON_OK;
    double th = ok ? st->theta[0] : 0;
    dragon_state_free(st);
    Ball thc;
    return ok && contact_instant(bm, th, k, m, t_out, thc.v, why);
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
SweepOut sweep_until_time(Ctx &X, const char *T_text, int ex_k, int ex_m, int only_k, int only_m, const char *T0_text)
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
    if (X.opt.progress) {
        std::string what = only_k >= 0 ? "the pair's safety up to " : "safety up to ";
        X.opt.progress->begin_phase(what + T_text + " s");
    }
    // what an earlier claim of this run proved of the same range (reuse.h) is not swept again
    const std::string key = reuse_sweep_key(X.c, ex_k, ex_m, only_k, only_m);
    const double lo = ball_lo(th.v);
    double todo_hi = top;
    std::string note, owner;
    if (X.opt.reuse && reuse_spiral(key, lo, top, todo_hi, &note, &owner)) {
        o.result = Sweep::SAFE;
        o.reused = note;
        o.reused_from = owner;
        X.reused.push_back(owner);
        if (X.opt.progress) X.opt.progress->add(1.0, 0, 0);
        return o;
    }
    o = sweep_head_angles(bm, lo, todo_hi, budget, sweep_threads(), ex_k, ex_m, only_k, only_m, X.opt.progress,
                          X.opt.time_shift);
    o.reused = note;
    o.reused_from = owner;
    if (!owner.empty()) X.reused.push_back(owner);
    if (o.result == Sweep::SAFE && X.opt.reuse) reuse_spiral_store(key, lo, top, X.c.id);
    if (o.result == Sweep::SAFE && owner.empty()) {
        // the boxes, for a certificate (exact doubles in hexadecimal); a range partly
        // proven by an earlier claim has none (--certificates turns reuse off)
        std::string j = "{\"until\":\"" + std::string(T_text) + "\",\"from\":" +
                        (T0_text ? "\"" + std::string(T0_text) + "\"" : std::string("null")) + ",\"ex\":" +
                        (ex_k >= 0 ? "[" + std::to_string(ex_k) + "," + std::to_string(ex_m) + "]" : std::string("null")) +
                        ",\"only\":" +
                        (only_k >= 0 ? "[" + std::to_string(only_k) + "," + std::to_string(only_m) + "]" : std::string("null")) +
                        ",\"boxes\":" + sweep_boxes_json(o);
        X.cert_sweeps.push_back(j + "}");
    }
    // the sweep covers the range rounded outward; a collision box must meet the exact range
    witness_in_range(o, th.v, T0_text ? th0.v : bm.theta0.v);
    return o;
}

std::string sweep_boxes_json(const SweepOut &o)
{
    std::string j = "[";
    char b[80];
    for (size_t i = 0; i < o.leaves.size(); ++i) {
        std::snprintf(b, sizeof b, "%s[\"%a\",\"%a\",%d]", i ? "," : "", o.leaves[i].lo, o.leaves[i].hi, o.leaves[i].how);
        j += b;
    }
    return j + "]";
}

bool box_meets(double a, double b, const arb_t lo, const arb_t hi)
{
    Ball A, B;
    arb_set_d(A.v, a);  // exact: a double is a dyadic
    arb_set_d(B.v, b);
    return arb_le(A.v, B.v) && arb_le(lo, B.v) && arb_le(A.v, hi);
}

void witness_in_range(SweepOut &o, const arb_t lo, const arb_t hi)
{
    if (o.result != Sweep::COLLISION || box_meets(o.box_lo, o.box_hi, lo, hi)) return;
    o.result = Sweep::UNDECIDED;
    o.why = "the only overlap found (head angles [" + fmt(o.box_lo, 17) + ", " + fmt(o.box_hi, 17) +
            "] rad) lies in the rounding margin outside the claimed range, so it witnesses nothing";
    o.witness_json.clear();
}

std::string sweep_stats(const SweepOut &s)
{
    if (!s.reused.empty() && s.boxes == 0 && s.splits == 0) return s.reused;  // nothing swept afresh
    std::ostringstream o;
    o << s.boxes << " head-angle boxes";
    if (s.shifted) o << " (" << s.shifted << " of them for the head's and bench 1's pairs alone, by the time shift of alike benches)";
    o << ", " << s.pairs << " pair certificates (" << s.exact << " exact CGAL, the rest by interval projections), "
      << s.pruned << " pairs apart by bounding boxes, " << s.splits << " splits, ";
    if (s.lemma) o << s.lemma << " pair(s) by the tangency lemma, ";
    o << fmt(s.seconds, 3) << " s";
    if (!s.reused.empty()) o << "; " << s.reused;
    return o.str();
}

std::string sweep_where(const SweepOut &s)
{
    if (s.box_lo == s.box_hi) return "at head angle " + fmt(s.box_lo, 17) + " rad";
    return "for every head angle in [" + fmt(s.box_lo, 15) + ", " + fmt(s.box_hi, 15) + "] rad";
}
std::string sweep_json(const SweepOut &s)
{
    std::ostringstream o;
    o << "{\"boxes\":" << s.boxes << ",\"pair_certificates\":" << s.pairs << ",\"exact_certificates\":" << s.exact
      << ",\"pruned_pairs\":" << s.pruned << ",\"splits\":" << s.splits << ",\"tangency_lemma_pairs\":" << s.lemma << ",\"seconds\":" << s.seconds;
    if (!s.reused.empty()) o << ",\"reused\":\"" << json_escape(s.reused) << "\"";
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

}  // namespace cl
}  // namespace dv
