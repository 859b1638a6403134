// boxes.cpp - the head-angle sweep (see boxes.h).
#include "boxes.h"
#include "progress.h"
#include "exact.h"
#include <flint/flint.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cfloat>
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

// Corner enclosures as double intervals, rounded outward from the Arb balls.
struct CornerIv { double x0[4], x1[4], y0[4], y1[4]; };

// A pair is separated over the whole box if, along some direction n (a pair of
// doubles, hence exact), the largest projection of one bench's corner intervals
// is below the smallest of the other's: the line n.x = c with c in between then
// separates the true corners, hence the true rectangles, for every angle of the
// box. Projections are bounded in doubles with their rounding error:
// |fl(fl(a x) + fl(b y)) - (a x + b y)| <= 3u (|a x| + |b y|) (u = 2^-53), so
// adding/subtracting 2 eps (|a x| + |b y|) + DBL_MIN gives rigorous bounds, and
// comparing doubles is exact. Directions tried: the edge normal of the two
// benches' midpoint stand-ins with the largest separation.
bool iv_separated(const CornerIv &A, const CornerIv &B)
{
    double P[4][2], S[4][2];
    for (int i = 0; i < 4; ++i) {
        P[i][0] = 0.5 * (A.x0[i] + A.x1[i]); P[i][1] = 0.5 * (A.y0[i] + A.y1[i]);
        S[i][0] = 0.5 * (B.x0[i] + B.x1[i]); S[i][1] = 0.5 * (B.y0[i] + B.y1[i]);
    }
    double best = -INFINITY, bn[2] = {0, 0};
    for (int who = 0; who < 2; ++who)
        for (int e = 0; e < 4; ++e) {
            const double(*Q)[2] = who ? S : P, (*R)[2] = who ? P : S;
            double nx = Q[(e + 1) & 3][1] - Q[e][1], ny = Q[e][0] - Q[(e + 1) & 3][0];
            double L = std::hypot(nx, ny);
            if (!(L > 0)) continue;
            nx /= L;
            ny /= L;
            double mq = -INFINITY, mr = INFINITY;
            for (int i = 0; i < 4; ++i) {
                mq = std::max(mq, nx * Q[i][0] + ny * Q[i][1]);
                mr = std::min(mr, nx * R[i][0] + ny * R[i][1]);
            }
            double sep = mr - mq;  // orient n from A toward B
            if (sep > best) { best = sep; bn[0] = who ? -nx : nx; bn[1] = who ? -ny : ny; }
        }
    if (!(best > 0)) return false;
    const double nx = bn[0], ny = bn[1], E = 2 * DBL_EPSILON;
    double maxA = -INFINITY, minB = INFINITY;
    for (int i = 0; i < 4; ++i) {
        double ax = nx * (nx > 0 ? A.x1[i] : A.x0[i]), ay = ny * (ny > 0 ? A.y1[i] : A.y0[i]);
        maxA = std::max(maxA, ax + ay + E * (std::fabs(ax) + std::fabs(ay)) + DBL_MIN);
        double bx = nx * (nx > 0 ? B.x0[i] : B.x1[i]), by = ny * (ny > 0 ? B.y0[i] : B.y1[i]);
        minB = std::min(minB, bx + by - E * (std::fabs(bx) + std::fabs(by)) - DBL_MIN);
    }
    return maxA < minB;
}

}  // namespace

PairsResult decide_pairs(int N, const std::vector<Ball> &cx, const std::vector<Ball> &cy, int ex_k, int ex_m, int only_k,
                         int only_m)
{
    PairsResult out;
    std::vector<Aabb> box(N);
    std::vector<CornerIv> civ(N);
    std::vector<PreparedRect> prep(N);
    for (int k = 0; k < N; ++k) {
        arb_srcptr px[4], py[4];
        for (int i = 0; i < 4; ++i) { px[i] = cx[4 * k + i].v; py[i] = cy[4 * k + i].v; }
        Aabb &q = box[k];
        q.k = k;
        q.x0 = q.y0 = INFINITY;
        q.x1 = q.y1 = -INFINITY;
        for (int i = 0; i < 4; ++i) {
            civ[k].x0[i] = ball_lo(px[i]);
            civ[k].x1[i] = ball_hi(px[i]);
            civ[k].y0[i] = ball_lo(py[i]);
            civ[k].y1[i] = ball_hi(py[i]);
            q.x0 = std::min(q.x0, civ[k].x0[i]);
            q.x1 = std::max(q.x1, civ[k].x1[i]);
            q.y0 = std::min(q.y0, civ[k].y0[i]);
            q.y1 = std::max(q.y1, civ[k].y1[i]);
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
            if (iv_separated(civ[k], civ[mm])) { out.pairs++; continue; }
            out.exact++;
            GeoResult g = exact_decide_prepared(prepared(k), prepared(mm), false);
            if (g.verdict == Geo::DISJOINT) { out.pairs++; continue; }
            if (g.verdict == Geo::OVERLAP) g = exact_decide_prepared(prepared(k), prepared(mm), true);
            out.k = k;
            out.m = mm;
            if (g.verdict == Geo::OVERLAP) {
                out.r = PairsResult::COLLISION;
                out.detail = g.how;
                out.cert = g.cert_json;
                return out;
            }
            out.detail = g.how;
            return out;  // UNKNOWN: split the box
        }
    }
    out.pruned = (only_k >= 0 ? 1 : total_pairs) - candidates;
    out.r = PairsResult::SAFE;
    return out;
}

namespace {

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
    for (int k = 0; k < N; ++k) {
        arb_ptr px[4], py[4];
        for (int i = 0; i < 4; ++i) { px[i] = cx[4 * k + i].v; py[i] = cy[4 * k + i].v; }
        ball_corners(m, st, k, px, py);
    }
    PairsResult pr = decide_pairs(N, cx, cy, ex_k, ex_m, only_k, only_m);
    out.k = pr.k;
    out.m = pr.m;
    out.pairs = pr.pairs;
    out.pruned = pr.pruned;
    out.exact = pr.exact;
    out.detail = pr.detail;
    out.cert = pr.cert;
    out.r = pr.r == PairsResult::SAFE ? BoxResult::SAFE : pr.r == PairsResult::COLLISION ? BoxResult::COLLISION : BoxResult::UNKNOWN;
    return out;
}

struct Shared {
    std::mutex mu;
    std::atomic<bool> stop{false};
    Clock::time_point start;
    double budget;
    Progress *pg = nullptr;  // told how much of the range is proven (never asked anything)
    double total = 1;        // the range's width, for the shares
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
            if (sh.pg) sh.pg->add((pos - a) / sh.total, 1, e.pairs);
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
                           int only_k, int only_m, Progress *progress)
{
    SweepOut total;
    Shared sh;
    sh.start = Clock::now();
    sh.budget = budget;
    sh.pg = progress;
    sh.total = hi > lo ? hi - lo : 1;
    lo = std::nextafter(lo, -INFINITY);
    hi = std::nextafter(hi, INFINITY);
    if (threads < 1) threads = 1;
    // The range is cut into chunks that the threads take in turn (the late,
    // tight part of the approach costs far more per radian than the early part).
    // Chunk ends are shared doubles, so the chunks cover [lo, hi].
    // 32 equal chunks, the first (late in the approach, where the margins are
    // smallest and the boxes narrowest) cut further at 10^-2 .. 10^-6 of the range.
    std::vector<double> cut;
    if (threads == 1) cut = {lo, hi};
    else {
        cut.push_back(lo);
        for (int k = 6; k >= 2; --k) cut.push_back(lo + (hi - lo) * std::pow(10.0, -k));
        for (int i = 1; i <= 32; ++i) cut.push_back(i == 32 ? hi : lo + (hi - lo) * i / 32.0);
    }
    const int n_chunks = (int)cut.size() - 1;
    cut[0] = lo;
    cut[n_chunks] = hi;
    std::vector<SweepOut> parts(n_chunks);
    std::atomic<int> next{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&] {
            for (int i; (i = next.fetch_add(1)) < n_chunks;) {
                sweep_range(m, cut[i], cut[i + 1], ex_k, ex_m, only_k, only_m, sh, parts[i]);
                if (parts[i].result != Sweep::SAFE) sh.stop.store(true);
            }
            flint_cleanup();  // free this thread's FLINT/Arb caches (pi, ...)
        });
    for (auto &t : pool) t.join();
    total.result = Sweep::SAFE;
    bool all_done = true;
    for (int i = 0; i < n_chunks; ++i) {
        auto &p = parts[i];
        total.boxes += p.boxes;
        total.pairs += p.pairs;
        total.pruned += p.pruned;
        total.exact += p.exact;
        total.splits += p.splits;
        // a chunk never started (stopped early) has result UNDECIDED with no reason
        if (p.result != Sweep::SAFE) all_done = false;
    }
    for (auto &p : parts)
        if (p.result == Sweep::COLLISION) {
            total.result = Sweep::COLLISION;
            total.k = p.k; total.m = p.m; total.box_lo = p.box_lo; total.box_hi = p.box_hi;
            total.why = p.why; total.witness_json = p.witness_json;
        }
    if (total.result != Sweep::COLLISION && !all_done) {
        total.result = Sweep::UNDECIDED;
        total.why = "the sweep did not finish";
        for (auto &p : parts)
            if (p.result == Sweep::UNDECIDED && !p.why.empty() && p.why.rfind("stopped", 0) != 0) {
                total.k = p.k; total.m = p.m; total.box_lo = p.box_lo; total.box_hi = p.box_hi;
                total.why = p.why;
                break;
            }
    }
    total.seconds = std::chrono::duration<double>(Clock::now() - sh.start).count();
    return total;
}

}  // namespace dv
