// boxes.cpp - the head-angle sweep (see boxes.h).
#include "boxes.h"
#include "exact.h"
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

namespace dv {
namespace {

typedef std::chrono::steady_clock Clock;

enum class BoxResult { SAFE, COLLISION, UNKNOWN };

struct BoxEval {
    BoxResult r = BoxResult::UNKNOWN;
    int k = -1, m = -1;
    long pairs = 0, pruned = 0, exact = 0;
    std::string detail, cert;
};

struct Aabb { double x0, x1, y0, y1; int k; };

// A pair is separated over the whole box if, along some direction n (a pair of
// doubles, hence exact), the largest projection of one bench's corner balls is
// below the smallest of the other's: the line n.x = c with c in between then
// separates the true corners, hence the true rectangles, for every angle of the
// box. The bounds are Arb upper/lower bounds rounded outward to doubles, and the
// comparison of doubles is exact. Directions tried: the edge normals of the two
// benches' midpoint stand-ins, best first.
bool ball_separated(const Ball *ax, const Ball *ay, const Ball *bx, const Ball *by, slong prec)
{
    double A[4][2], B[4][2];
    for (int i = 0; i < 4; ++i) {
        A[i][0] = ball_mid(ax[i].v); A[i][1] = ball_mid(ay[i].v);
        B[i][0] = ball_mid(bx[i].v); B[i][1] = ball_mid(by[i].v);
    }
    double best = -INFINITY, bn[2] = {0, 0};
    for (int who = 0; who < 2; ++who)
        for (int e = 0; e < 4; ++e) {
            const double(*P)[2] = who ? B : A, (*S)[2] = who ? A : B;
            double nx = P[(e + 1) & 3][1] - P[e][1], ny = P[e][0] - P[(e + 1) & 3][0];
            double L = std::hypot(nx, ny);
            if (!(L > 0)) continue;
            nx /= L;
            ny /= L;
            double mp = -INFINITY, ms = INFINITY;
            for (int i = 0; i < 4; ++i) {
                mp = std::max(mp, nx * P[i][0] + ny * P[i][1]);
                ms = std::min(ms, nx * S[i][0] + ny * S[i][1]);
            }
            // orient n from A toward B
            double sep = ms - mp;
            if (sep > best) { best = sep; bn[0] = who ? -nx : nx; bn[1] = who ? -ny : ny; }
        }
    if (!(best > 0)) return false;
    Ball n0, n1, s, t;
    arb_set_d(n0.v, bn[0]);
    arb_set_d(n1.v, bn[1]);
    double maxA = -INFINITY, minB = INFINITY;
    for (int i = 0; i < 4; ++i) {
        arb_mul(s.v, n0.v, ax[i].v, prec);
        arb_addmul(s.v, n1.v, ay[i].v, prec);
        maxA = std::max(maxA, ball_hi(s.v));
        arb_mul(t.v, n0.v, bx[i].v, prec);
        arb_addmul(t.v, n1.v, by[i].v, prec);
        minB = std::min(minB, ball_lo(t.v));
    }
    return maxA < minB;
}

// Decide one box of head angles [lo, hi] (exact doubles).
BoxEval eval_box(const BallModel &m, double lo, double hi, int ex_k, int ex_m, int only_k, int only_m,
                 dragon_state_t *ds)
{
    BoxEval out;
    slong prec = m.prec;
    Ball a, b, th;
    arb_set_d(a.v, lo);
    arb_set_d(b.v, hi);
    arb_union(th.v, a.v, b.v, prec);
    // hints from the double chain at the box's middle angle
    if (dragon_chain_solve(&m.dbl, 0.5 * (lo + hi), -1.0, ds) != DRAGON_OK) {
        out.detail = "the solver's chain failed at this head angle";
        return out;
    }
    BallState st;
    std::string why;
    if (!ball_chain(m, th.v, ds->theta, st, why)) {
        out.detail = "chain enclosure failed: " + why;
        return out;
    }
    int N = m.N;
    std::vector<Ball> cx(4 * (size_t)N), cy(4 * (size_t)N);
    std::vector<Aabb> box(N);
    std::vector<PreparedRect> prep(N);
    for (int k = 0; k < N; ++k) {
        arb_ptr px[4], py[4];
        for (int i = 0; i < 4; ++i) { px[i] = cx[4 * k + i].v; py[i] = cy[4 * k + i].v; }
        ball_corners(m, st, k, px, py);
        Aabb &q = box[k];
        q.k = k;
        q.x0 = q.y0 = INFINITY;
        q.x1 = q.y1 = -INFINITY;
        for (int i = 0; i < 4; ++i) {
            q.x0 = std::min(q.x0, ball_lo(px[i]));
            q.x1 = std::max(q.x1, ball_hi(px[i]));
            q.y0 = std::min(q.y0, ball_lo(py[i]));
            q.y1 = std::max(q.y1, ball_hi(py[i]));
        }
        if (!std::isfinite(q.x0 + q.x1 + q.y0 + q.y1)) { out.detail = "corner enclosure not finite"; return out; }
    }
    auto prepared = [&](int k) -> const PreparedRect & {
        if (!prep[k].impl) {
            arb_srcptr px[4], py[4];
            for (int i = 0; i < 4; ++i) { px[i] = cx[4 * k + i].v; py[i] = cy[4 * k + i].v; }
            prep[k] = exact_prepare(px, py);
        }
        return prep[k];
    };
    // Sweep on x: pairs whose rigorous bounding boxes are apart cannot touch (the
    // bounds are rounded outward, and comparing doubles is exact).
    std::vector<Aabb> sorted(box);
    std::sort(sorted.begin(), sorted.end(), [](const Aabb &p, const Aabb &q) { return p.x0 < q.x0; });
    long total_pairs = (long)N * (N - 1) / 2 - (N - 1);
    long candidates = 0;
    for (size_t i = 0; i < sorted.size(); ++i) {
        for (size_t j = i + 1; j < sorted.size() && sorted[j].x0 <= sorted[i].x1; ++j) {
            int k = std::min(sorted[i].k, sorted[j].k), mm = std::max(sorted[i].k, sorted[j].k);
            if (mm - k < 2) continue;
            if (sorted[i].y1 < sorted[j].y0 || sorted[j].y1 < sorted[i].y0) continue;
            if (k == ex_k && mm == ex_m) continue;
            if (only_k >= 0 && !(k == only_k && mm == only_m)) continue;
            ++candidates;
            if (ball_separated(&cx[4 * k], &cy[4 * k], &cx[4 * mm], &cy[4 * mm], prec)) { out.pairs++; continue; }
            out.exact++;
            GeoResult g = exact_decide_prepared(prepared(k), prepared(mm), false);
            if (g.verdict == Geo::DISJOINT) { out.pairs++; continue; }
            if (g.verdict == Geo::OVERLAP) g = exact_decide_prepared(prepared(k), prepared(mm), true);
            out.k = k;
            out.m = mm;
            if (g.verdict == Geo::OVERLAP) {
                out.r = BoxResult::COLLISION;
                out.detail = g.how;
                out.cert = g.cert_json;
                return out;
            }
            out.detail = g.how;
            return out;  // UNKNOWN: split the box
        }
    }
    out.pruned = (only_k >= 0 ? 1 : total_pairs) - candidates;
    out.r = BoxResult::SAFE;
    return out;
}

struct Shared {
    std::mutex mu;
    std::atomic<bool> stop{false};
    Clock::time_point start;
    double budget;
};

// Sweep [lo, hi] from hi (early in the approach) down to lo with adaptive widths.
void sweep_range(const BallModel &base, double lo, double hi, int ex_k, int ex_m, int only_k, int only_m, Shared &sh,
                 SweepOut &out)
{
    BallModel m = base;  // private copy of the balls
    dragon_state_t *ds = dragon_state_alloc(m.N);
    double pos = hi;
    double w = std::max(1e-4, 1e-4 * hi);
    const double wmin = 1e-14 * std::max(1.0, hi);
    out.result = Sweep::SAFE;
    while (pos > lo) {
        if (sh.stop.load()) { out.result = Sweep::UNDECIDED; out.why = "stopped: the other half decided first"; break; }
        if (std::chrono::duration<double>(Clock::now() - sh.start).count() > sh.budget) {
            out.result = Sweep::UNDECIDED;
            out.why = "the time budget ran out at head angle " + std::to_string(pos) + " rad";
            out.box_lo = lo;
            out.box_hi = pos;
            break;
        }
        double a = std::max(lo, pos - w);
        BoxEval e = eval_box(m, a, pos, ex_k, ex_m, only_k, only_m, ds);
        if (e.r == BoxResult::SAFE) {
            out.boxes++;
            out.pairs += e.pairs;
            out.pruned += e.pruned;
            out.exact += e.exact;
            pos = a;
            w *= 1.5;
            continue;
        }
        if (e.r == BoxResult::COLLISION) {
            out.result = Sweep::COLLISION;
            out.k = e.k;
            out.m = e.m;
            out.box_lo = a;
            out.box_hi = pos;
            out.why = e.detail;
            std::ostringstream o;
            o.precision(17);
            o << "{\"head_theta\":[" << a << "," << pos << "],\"pair\":[" << e.k << "," << e.m << "],\"geometry\":" << e.cert << "}";
            out.witness_json = o.str();
            sh.stop.store(true);
            break;
        }
        out.splits++;
        w *= 0.5;
        if (w < wmin) {
            out.result = Sweep::UNDECIDED;
            out.k = e.k;
            out.m = e.m;
            out.box_lo = a;
            out.box_hi = pos;
            out.why = "boxes of head angle below " + std::to_string(wmin) + " rad still do not decide " +
                      (e.k >= 0 ? "benches " + std::to_string(e.k) + " and " + std::to_string(e.m) + " (" + e.detail + ")"
                                : e.detail);
            break;
        }
    }
    dragon_state_free(ds);
}

}  // namespace

SweepOut sweep_head_angles(const BallModel &m, double lo, double hi, double budget, int threads, int ex_k, int ex_m,
                           int only_k, int only_m)
{
    SweepOut total;
    Shared sh;
    sh.start = Clock::now();
    sh.budget = budget;
    lo = std::nextafter(lo, -INFINITY);
    hi = std::nextafter(hi, INFINITY);
    if (threads < 1) threads = 1;
    std::vector<SweepOut> parts(threads);
    std::vector<std::thread> pool;
    for (int i = 0; i < threads; ++i) {
        // equal shares of the range; the later (inner) part has the tighter margins,
        // so it gets the smaller share
        double f0 = threads == 1 ? 0 : (i == 0 ? 0.0 : 0.35), f1 = threads == 1 ? 1 : (i == 0 ? 0.35 : 1.0);
        double a = lo + (hi - lo) * f0, b = i == threads - 1 ? hi : lo + (hi - lo) * f1;
        if (i == 0) a = lo;
        pool.emplace_back([&, i, a, b] { sweep_range(m, a, b, ex_k, ex_m, only_k, only_m, sh, parts[i]); });
    }
    for (auto &t : pool) t.join();
    total.result = Sweep::SAFE;
    for (auto &p : parts) {
        total.boxes += p.boxes;
        total.pairs += p.pairs;
        total.pruned += p.pruned;
        total.exact += p.exact;
        total.splits += p.splits;
    }
    for (auto &p : parts)
        if (p.result == Sweep::COLLISION) {
            total.result = Sweep::COLLISION;
            total.k = p.k; total.m = p.m; total.box_lo = p.box_lo; total.box_hi = p.box_hi;
            total.why = p.why; total.witness_json = p.witness_json;
        }
    if (total.result != Sweep::COLLISION)
        for (auto &p : parts)
            if (p.result == Sweep::UNDECIDED && p.why.rfind("stopped", 0) != 0) {
                total.result = Sweep::UNDECIDED;
                total.k = p.k; total.m = p.m; total.box_lo = p.box_lo; total.box_hi = p.box_hi;
                total.why = p.why;
                break;
            }
    total.seconds = std::chrono::duration<double>(Clock::now() - sh.start).count();
    return total;
}

}  // namespace dv
