// boxes.cpp - the head-angle sweep (see boxes.h).
#include "boxes.h"
#include "progress.h"
#include "exact.h"
#include "tangency.h"
#include "fast.h"
#include "parallel.h"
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
    bool shifted = false;  // decided for the front's pairs alone (Front)
    std::string detail, cert;
};

struct Aabb { double x0, x1, y0, y1; int k; };

// every bound of a bench's corner intervals finite (checked bound by bound: the
// bounding box alone would not do, std::min and std::max drop a NaN argument)
bool corners_finite(const CornerIv &c)
{
    bool f = true;
    for (int i = 0; i < 4; ++i)
        f = f && std::isfinite(c.x0[i]) && std::isfinite(c.x1[i]) && std::isfinite(c.y0[i]) && std::isfinite(c.y1[i]);
    return f;
}

// bench k's bounding box from its corner intervals (std::min and std::max drop a
// NaN: callers check the corners' finiteness themselves, corners_finite)
Aabb aabb_of(const CornerIv &c, int k)
{
    Aabb q{INFINITY, -INFINITY, INFINITY, -INFINITY, k};
    for (int i = 0; i < 4; ++i) {
        q.x0 = std::min(q.x0, c.x0[i]);
        q.x1 = std::max(q.x1, c.x1[i]);
        q.y0 = std::min(q.y0, c.y0[i]);
        q.y1 = std::max(q.y1, c.y1[i]);
    }
    return q;
}

// The sort-and-sweep on x shared by both levels: test(k, m) (k < m) is called for
// every non-adjacent pair, not excluded, whose rigorous bounding boxes meet (pairs
// whose boxes are apart cannot touch: the bounds are rounded outward, and comparing
// doubles is exact). test returns 0 separated, 1 overlap (stop), 2 undecided (stop
// unless collect). Returns 0 all separated, 1 stopped at an overlap, 2 some undecided;
// candidates counts the pairs tested.
template <class T>
int sweep_pairs(const std::vector<Aabb> &box, int ex_k, int ex_m, int only_k, int only_m, bool collect, T &&test,
                long &candidates)
{
    std::vector<Aabb> sorted(box);
    std::sort(sorted.begin(), sorted.end(), [](const Aabb &p, const Aabb &q) { return p.x0 < q.x0; });
    bool undecided = false;
    for (size_t i = 0; i < sorted.size(); ++i) {
        for (size_t j = i + 1; j < sorted.size() && sorted[j].x0 <= sorted[i].x1; ++j) {
            int k = std::min(sorted[i].k, sorted[j].k), mm = std::max(sorted[i].k, sorted[j].k);
            if (mm - k < 2) continue;
            if (sorted[i].y1 < sorted[j].y0 || sorted[j].y1 < sorted[i].y0) continue;
            if (k == ex_k && mm == ex_m) continue;
            if (only_k >= 0 && !(k == only_k && mm == only_m)) continue;
            ++candidates;
            int t = test(k, mm);
            if (t == 1) return 1;
            if (t == 2) { undecided = true; if (!collect) return 2; }
        }
    }
    return undecided ? 2 : 0;
}

// Every edge normal of the stand-ins P, S (4 points each, doubles) that separates
// them, oriented from P toward S, with its separation: f(nx, ny, sep) is called for
// each, and stops the walk by returning true. Any direction is sound for the tests
// below (they bound every projection rigorously); these are just good ones.
template <class F> bool for_separating_normals(const double P[4][2], const double S[4][2], F f)
{
    for (int who = 0; who < 2; ++who)
        for (int e = 0; e < 4; ++e) {
            const double(*Q)[2] = who ? S : P, (*R)[2] = who ? P : S;
            double nx = Q[(e + 1) & 3][1] - Q[e][1], ny = Q[e][0] - Q[(e + 1) & 3][0];
            double L = std::sqrt(nx * nx + ny * ny);  // a direction only: any is sound
            if (!(L > 0)) continue;
            nx /= L;
            ny /= L;
            double mq = -INFINITY, mr = INFINITY;
            for (int i = 0; i < 4; ++i) {
                mq = std::max(mq, nx * Q[i][0] + ny * Q[i][1]);
                mr = std::min(mr, nx * R[i][0] + ny * R[i][1]);
            }
            if (!(mr > mq)) continue;
            if (who ? f(-nx, -ny, mr - mq) : f(nx, ny, mr - mq)) return true;
        }
    return false;
}

// the one with the largest separation
bool best_direction(const double P[4][2], const double S[4][2], double bn[2])
{
    double best = -INFINITY;
    for_separating_normals(P, S, [&](double nx, double ny, double sep) {
        if (sep > best) { best = sep; bn[0] = nx; bn[1] = ny; }
        return false;
    });
    return best > 0;
}

// Rigorous bounds of n . (x, y) for x in [x0, x1], y in [y0, y1], n exact
// doubles: each product and sum is rounded to nearest, then moved at least one ulp
// outward (ulp_up, ulp_dn), which contains the exact result of that operation (the rounding
// error is at most half an ulp). Infinite or NaN inputs give useless (never
// wrong) bounds: comparisons with NaN are false.
inline double up(double v) { return ulp_up(v); }
inline double dn(double v) { return ulp_dn(v); }
inline double proj_hi(double nx, double ny, double x0, double x1, double y0, double y1)
{
    return up(up(nx * (nx > 0 ? x1 : x0)) + up(ny * (ny > 0 ? y1 : y0)));
}
inline double proj_lo(double nx, double ny, double x0, double x1, double y0, double y1)
{
    return dn(dn(nx * (nx > 0 ? x0 : x1)) + dn(ny * (ny > 0 ? y0 : y1)));
}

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
    double P[4][2], S[4][2], bn[2];
    for (int i = 0; i < 4; ++i) {
        P[i][0] = 0.5 * (A.x0[i] + A.x1[i]); P[i][1] = 0.5 * (A.y0[i] + A.y1[i]);
        S[i][0] = 0.5 * (B.x0[i] + B.x1[i]); S[i][1] = 0.5 * (B.y0[i] + B.y1[i]);
    }
    if (!best_direction(P, S, bn)) return false;
    for (int i = 0; i < 4; ++i)  // the bounds below use std::max, which drops a NaN
        if (!std::isfinite(A.x0[i] + A.x1[i] + A.y0[i] + A.y1[i] + B.x0[i] + B.x1[i] + B.y0[i] + B.y1[i])) return false;
    const double nx = bn[0], ny = bn[1], E = 2 * DBL_EPSILON;
    double maxA = -INFINITY, minB = INFINITY;
    for (int i = 0; i < 4; ++i) {
        double ax = nx * (nx > 0 ? A.x1[i] : A.x0[i]), ay = ny * (ny > 0 ? A.y1[i] : A.y0[i]);
        maxA = std::max(maxA, ax + ay + E * (std::fabs(ax) + std::fabs(ay)) + DBL_MIN);
        double bx = nx * (nx > 0 ? B.x0[i] : B.x1[i]), by = ny * (ny > 0 ? B.y0[i] : B.y1[i]);
        minB = std::min(minB, bx + by - E * (std::fabs(bx) + std::fabs(by)) - DBL_MIN);
    }
    return std::isfinite(maxA) && std::isfinite(minB) && maxA < minB;  // a NaN direction drops out of max/min
}

}  // namespace

CornerIv corner_iv(arb_srcptr cx[4], arb_srcptr cy[4])
{
    CornerIv c;
    for (int i = 0; i < 4; ++i) {
        c.x0[i] = ball_lo(cx[i]);
        c.x1[i] = ball_hi(cx[i]);
        c.y0[i] = ball_lo(cy[i]);
        c.y1[i] = ball_hi(cy[i]);
    }
    return c;
}

void corner_mv_set(CornerMV &f, arb_srcptr c0x[4], arb_srcptr c0y[4], arb_srcptr c1x[4], arb_srcptr c1y[4], const arb_t dev)
{
    f.ok = false;
    double r = std::max(-ball_lo(dev), ball_hi(dev));  // |t| <= r, rounded up
    if (!std::isfinite(r)) return;
    f.r = r;
    for (int i = 0; i < 4; ++i) {
        f.x0[i] = ball_lo(c0x[i]); f.x1[i] = ball_hi(c0x[i]);
        f.y0[i] = ball_lo(c0y[i]); f.y1[i] = ball_hi(c0y[i]);
        f.dx0[i] = ball_lo(c1x[i]); f.dx1[i] = ball_hi(c1x[i]);
        f.dy0[i] = ball_lo(c1y[i]); f.dy1[i] = ball_hi(c1y[i]);
        if (!std::isfinite(f.x0[i] + f.x1[i] + f.y0[i] + f.y1[i] + f.dx0[i] + f.dx1[i] + f.dy0[i] + f.dy1[i])) return;
    }
    f.ok = true;
}

// corner_i = C_i + D_i t with |t| <= r, so for a direction n
//   n . corner_i <= max(n . C) + max|n . D| r   and   >= min(n . C) - max|n . D| r;
// each bench has its own t (its own parameter), which is fine: the bounds hold
// for every t, so they hold for the pair's true configuration.
bool mv_separated(const CornerMV &A, const CornerMV &B)
{
    if (!A.ok || !B.ok) return false;
    double P[4][2], S[4][2];
    for (int i = 0; i < 4; ++i) {
        P[i][0] = 0.5 * (A.x0[i] + A.x1[i]); P[i][1] = 0.5 * (A.y0[i] + A.y1[i]);
        S[i][0] = 0.5 * (B.x0[i] + B.x1[i]); S[i][1] = 0.5 * (B.y0[i] + B.y1[i]);
    }
    // Every edge normal of the stand-ins that separates them is tried: the one
    // with the widest gap at the centre may be the one the benches move along
    // (two benches end to end on one turn), where the spread is largest.
    return for_separating_normals(P, S, [&](double nx, double ny, double) {
        auto spread = [&](const CornerMV &F, int i) {  // >= max |n . D_i| r
            double a = std::fabs(proj_lo(nx, ny, F.dx0[i], F.dx1[i], F.dy0[i], F.dy1[i])),
                   b = std::fabs(proj_hi(nx, ny, F.dx0[i], F.dx1[i], F.dy0[i], F.dy1[i]));
            if (!std::isfinite(a) || !std::isfinite(b)) return (double)INFINITY;  // std::max would drop a NaN
            return up(std::max(a, b) * F.r);
        };
        double maxA = -INFINITY, minB = INFINITY;
        bool finite = true;  // std::max drops a NaN: every bound is checked instead
        for (int i = 0; i < 4; ++i) {
            double ua = up(proj_hi(nx, ny, A.x0[i], A.x1[i], A.y0[i], A.y1[i]) + spread(A, i));
            double lb = dn(proj_lo(nx, ny, B.x0[i], B.x1[i], B.y0[i], B.y1[i]) - spread(B, i));
            finite = finite && std::isfinite(ua) && std::isfinite(lb);
            maxA = std::max(maxA, ua);
            minB = std::min(minB, lb);
        }
        return finite && maxA < minB;
    });
}


PairsResult decide_pairs(int N, const std::vector<Ball> &cx, const std::vector<Ball> &cy, int ex_k, int ex_m, int only_k,
                         int only_m, const std::vector<CornerMV> *mv, const std::vector<PairKM> *subset,
                         std::vector<PairKM> *failed, double exact_width)
{
    PairsResult out;
    std::vector<Aabb> box(N);
    std::vector<CornerIv> civ(N);
    std::vector<PreparedRect> prep(N);
    std::vector<char> have(N, 0);
    // the rigorous bounding box and corner intervals of bench k (outward-rounded doubles)
    auto fill = [&](int k) {
        if (have[k]) return std::isfinite(box[k].x0 + box[k].x1 + box[k].y0 + box[k].y1);
        have[k] = 1;
        arb_srcptr px[4], py[4];
        for (int i = 0; i < 4; ++i) { px[i] = cx[4 * k + i].v; py[i] = cy[4 * k + i].v; }
        civ[k] = corner_iv(px, py);
        Aabb &q = box[k];
        q = aabb_of(civ[k], k);
        bool finite = corners_finite(civ[k]);
        if (!finite) q.x0 = NAN;  // remembered for a second call
        return finite && std::isfinite(q.x0 + q.x1 + q.y0 + q.y1);
    };
    auto prepared = [&](int k) -> const PreparedRect & {
        if (!prep[k].impl) {
            arb_srcptr px[4], py[4];
            for (int i = 0; i < 4; ++i) { px[i] = cx[4 * k + i].v; py[i] = cy[4 * k + i].v; }
            prep[k] = exact_prepare(px, py);
        }
        return prep[k];
    };
    auto width = [&](int k) {
        double w = 0;
        for (int i = 0; i < 4; ++i) w = std::max(w, std::max(civ[k].x1[i] - civ[k].x0[i], civ[k].y1[i] - civ[k].y0[i]));
        return w;
    };
    // One candidate pair (k < mm, both filled): 0 separated, 1 overlap (out
    // filled, stop), 2 undecided (out.k/m/detail filled).
    auto test = [&](int k, int mm) -> int {
        if (iv_separated(civ[k], civ[mm])) { out.pairs++; return 0; }
        if (mv && mv_separated((*mv)[k], (*mv)[mm])) { out.pairs++; out.by_mv++; return 0; }
        if (exact_width < INFINITY && (width(k) > exact_width || width(mm) > exact_width)) {
            // wide enclosures: the exact test would not decide either (it needs the
            // corners' radii to clear); leave the pair undecided, to be split
            if (out.k < 0) { out.k = k; out.m = mm; out.detail = "the enclosures are too wide to separate the pair"; }
            if (failed) failed->push_back({k, mm});
            return 2;
        }
        out.exact++;
        GeoResult g = exact_decide_prepared(prepared(k), prepared(mm), false);
        if (g.verdict == Geo::DISJOINT) { out.pairs++; return 0; }
        if (g.verdict == Geo::OVERLAP) g = exact_decide_prepared(prepared(k), prepared(mm), true);
        if (g.verdict == Geo::OVERLAP) {
            out.k = k;
            out.m = mm;
            out.r = PairsResult::COLLISION;
            out.detail = g.how;
            out.cert = g.cert_json;
            return 1;
        }
        if (out.k < 0) { out.k = k; out.m = mm; out.detail = g.how; }  // the first undecided pair names the box
        if (failed) failed->push_back({k, mm});
        return 2;
    };
    bool undecided = false;
    if (subset) {
        // only the listed pairs (the rest of the box is proven already)
        for (const PairKM &q : *subset) {
            int k = std::min(q.k, q.m), mm = std::max(q.k, q.m);
            if (mm - k < 2 || mm >= N || k < 0) continue;
            if (!fill(k) || !fill(mm)) {
                out.k = k; out.m = mm;
                out.detail = "corner enclosure not finite";
                if (failed) failed->push_back({k, mm});
                undecided = true;
                if (!failed) return out;
                continue;
            }
            if (box[k].x1 < box[mm].x0 || box[mm].x1 < box[k].x0 || box[k].y1 < box[mm].y0 || box[mm].y1 < box[k].y0) {
                out.pruned++;
                continue;
            }
            int t = test(k, mm);
            if (t == 1) return out;
            if (t == 2) { undecided = true; if (!failed) return out; }
        }
        if (!undecided) out.r = PairsResult::SAFE;
        return out;
    }
    for (int k = 0; k < N; ++k)
        if (!fill(k)) { out.detail = "corner enclosure not finite"; return out; }
    long candidates = 0;
    int r = sweep_pairs(box, ex_k, ex_m, only_k, only_m, failed != nullptr, test, candidates);
    if (r == 1) return out;
    undecided = r == 2;
    long total_pairs = (long)N * (N - 1) / 2 - (N - 1);
    out.pruned = (only_k >= 0 ? 1 : total_pairs) - candidates;
    if (!undecided) out.r = PairsResult::SAFE;
    return out;
}

FastPairs fast_pairs(int N, const std::vector<CornerIv> &civ, const std::vector<CornerMV> &mv, int ex_k, int ex_m,
                     int only_k, int only_m, const std::vector<PairKM> *subset)
{
    FastPairs out;
    auto test = [&](int k, int mm) -> int {
        if (iv_separated(civ[k], civ[mm]) || mv_separated(mv[k], mv[mm])) { out.pairs++; return 0; }
        out.failed.push_back({k, mm});
        return 2;
    };
    auto finite = [&](int k) { return corners_finite(civ[k]); };
    if (subset) {
        for (const PairKM &q : *subset) {
            int k = std::min(q.k, q.m), mm = std::max(q.k, q.m);
            if (mm - k < 2 || mm >= N || k < 0) continue;
            if (!finite(k) || !finite(mm)) { out.finite = false; return out; }
            test(k, mm);
        }
        return out;
    }
    std::vector<Aabb> box;
    for (int k = 0; k < N; ++k) {
        if (!finite(k)) { out.finite = false; return out; }
        box.push_back(aabb_of(civ[k], k));
    }
    long candidates = 0;
    sweep_pairs(box, ex_k, ex_m, only_k, only_m, true, test, candidates);
    out.pruned = (only_k >= 0 ? 1 : (long)N * (N - 1) / 2 - (N - 1)) - candidates;
    return out;
}

namespace {

// The time shift of alike benches (design.md §5a, "The time shift in the sweep").
// On the spiral, when benches 1 .. N-1 are of one class (the same spacing and width),
// handle j + 1 is the same function F of handle j for every j >= 1, so the troupe
// from handle 1 back is a function of handle 1's angle alone. Let the sweep prove
// "no collision for head angles in [lo, top]". Take a box whose handle 2 is proven
// at most handle 1's angle at the range's top: sup theta_2(box) <= inf theta_1(top).
// For a head angle phi of the box, theta_1(phi) < theta_2(phi) <= theta_1(top), and
// theta_1 is continuous on [phi, top], so some psi in [phi, top] has theta_1(psi) =
// theta_2(phi); then handle j + 1 at phi is handle j at psi for every j >= 1, and the
// pair (k, k + m) at phi, k >= 2, is exactly the pair (k - 1, k - 1 + m) at psi. By
// induction on k, every pair with k >= 2 at phi is one with k = 1 at some angle of
// the range. So where every box proves the head's and bench 1's pairs, and the
// other pairs on the boxes that fail the condition, the range is proven for every
// pair. The induction is on the pair's first bench, not on time: the order in which
// boxes are swept does not matter. It does not hold with a pair left out (ex) unless
// that pair is the head's (k >= 2 steps down to k = 1, never to the head), nor for
// one pair alone (only), nor off the spiral (fast::Model has no path).
// Benches from J on are then proven apart from benches 0 and 1 by fast::beyond_front,
// so the chain is solved only as far as handle J.
struct Front {
    bool on = false;
    double th1_top = 0;  // a lower bound of handle 1's angle at the range's top, every pitch of the box
    fast::Model fm;
    // for choosing J (hints only; beyond_front decides): b, the front's and the body's extents
    double b = 0, e_front = 0, d_body = 0, e_body = 0;
};

// The solver's handle angles at one head angle c: Newton's starting points only (no
// enclosure rests on them), solved only as far back as a box asks. On the spiral link
// by link (dragon_chain_link, seeded by the links of the previous box that ds holds);
// on a path the whole chain at once.
struct Hints {
    const BallModel &m;
    double c;
    dragon_state_t *ds;
    int have = 0;         // handles 0 .. have - 1 are solved at c
    double old_last = 0;  // the previous box's angle of handle have - 1 (a seed's end)
    bool failed = false;
    // handles 0 .. n - 1 (n <= N + 1), or null when the solver fails
    const double *upto(int n)
    {
        n = std::min(n, m.N + 1);
        if (failed) return nullptr;
        if (n <= have) return ds->theta;
        double *t = ds->theta;
        if (m.dbl.path || (have == 0 && n == m.N + 1)) {
            // warm from the last whole chain, unless the links below have touched it since
            failed = dragon_chain_solve(&m.dbl, c, -1.0, ds) != DRAGON_OK;
            have = failed ? 0 : m.N + 1;
            return failed ? nullptr : t;
        }
        const double b = dragon_model_b(&m.dbl);
        ds->valid = 0;  // ds now holds a mix of two boxes' angles: no warm start from it
        if (have == 0) {
            old_last = t[0];
            t[0] = c;
            have = 1;
        }
        for (int k = have - 1; k + 1 < n; ++k) {
            const double old_next = t[k + 1], seed = old_next - old_last;  // the previous box's link k
            double delta;
            if (dragon_chain_link(b, t[k], dragon_model_spacing(&m.dbl, k), seed > 0 && seed < M_PI ? seed : -1.0, &delta) !=
                DRAGON_OK) {
                failed = true;
                return nullptr;
            }
            t[k + 1] = t[k] + delta;
            old_last = old_next;
        }
        have = n;
        return t;
    }
};

// A lower bound of handle 1's angle at the top of the range, and whether the shift
// applies at all (see Front).
Front front_of(const BallModel &m, double top, int ex_k, int ex_m, int only_k, int only_m, bool time_shift)
{
    Front f;
    if (!time_shift || !fast::enabled || only_k >= 0 || m.N < 4) return f;
    if (ex_k >= 0 && std::min(ex_k, ex_m) != 0) return f;
    for (int k = 2; k < m.N; ++k)
        if (m.cls[k] != m.cls[1]) return f;
    f.fm = fast::model_from(m);
    if (!f.fm.ok) return f;
    dragon_state_t *ds = dragon_state_alloc(m.N);
    if (!ds) return f;
    Hints H{m, top, ds};
    const double *h = H.upto(2);
    std::vector<fast::Iv> th, x, y;
    std::string why;
    bool ok = h && fast::chain_handles(f.fm, top, top, h, 1, th, x, y, why) && th.size() >= 2 && std::isfinite(th[1].lo);
    dragon_state_free(ds);
    if (!ok) return f;
    f.th1_top = th[1].lo;
    f.b = m.dbl.pitch / (2 * M_PI);
    const double ins = m.dbl.handle_inset;
    auto ext = [&](int k) { double hw = 0.5 * dragon_model_bench_width(&m.dbl, k); return std::sqrt(ins * ins + hw * hw); };
    f.e_front = std::max(ext(0), ext(1));
    f.d_body = dragon_model_spacing(&m.dbl, 1);
    f.e_body = ext(1);
    f.on = f.b > 0 && std::isfinite(f.e_front) && std::isfinite(f.d_body);
    return f;
}

// The chain and the front's pair tests of one box in the double level, when the
// shift applies to it (Front): the pairs (0, j), j >= 2, and (1, j), j >= 3, for j
// below the J that beyond_front proves out of reach. False when it does not apply or
// is not proven here (then the box is decided for every pair).
bool front_pairs_fast(const Front &f, int N, double lo, double hi, int ex_k, int ex_m, Hints &H,
                      std::vector<CornerIv> &civ, std::vector<CornerMV> &fmv, FastPairs &fp)
{
    const double *hints = f.on ? H.upto(3) : nullptr;
    if (!hints || !(hints[2] < f.th1_top)) return false;
    std::vector<fast::Iv> th;
    std::string why;
    // the front alone first (the three handles' chain): the condition, and rho
    if (!fast::chain_corners(f.fm, lo, hi, hints, 2, civ, fmv, why, 0, &th) || th.size() < 3) return false;
    if (!(th[2].hi <= f.th1_top)) return false;  // the shift's condition, proven
    const double rho = fast::front_radius(civ[0], civ[1]);
    if (!std::isfinite(rho)) return false;
    // J from the solver's chain at the box's middle: the first handle proven far enough
    // out, were its enclosure to reach down by 0.6 of the box (a handle behind turns
    // by less than the head: it is farther out at about the same speed) and 1 cm more;
    // then once eight handles more if that was not enough (beyond_front decides)
    const double w = hi - lo, d2 = 0.25 * f.d_body * f.d_body;
    int J = 3;
    while (J < N) {
        if (!(hints = H.upto(J + 1))) return false;
        const double R = f.b * (hints[J] - 0.6 * w);
        if (R * R > d2 && std::sqrt(R * R - d2) - f.e_body > rho + 0.01) break;
        ++J;
    }
    int upto = std::min(N, J + 1), reach = -1;
    for (int attempt = 0; attempt < 2 && reach < 0; ++attempt, upto = std::min(N, upto + 8)) {
        if (!(hints = H.upto(upto + 1))) return false;
        if (!fast::chain_corners(f.fm, lo, hi, hints, upto, civ, fmv, why, 0, &th) || (int)th.size() < upto + 1) return false;
        // the least proven reach in [3, upto], searched from J (beyond_front is nearly
        // monotone in J: the later handle is farther out and covers fewer benches, but
        // its enclosure is wider; only speed depends on it, each reach is proven)
        auto apart = [&](int r) { return fast::beyond_front(f.fm, rho, th[(size_t)r], r); };
        int r = std::min(J, upto);
        if (apart(r)) {
            while (r > 3 && apart(r - 1)) --r;
            reach = r;
        } else {
            do ++r; while (r <= upto && !apart(r));
            if (r <= upto) reach = r;
        }
        if (upto == N) break;
    }
    if (reach < 0) return false;
    std::vector<PairKM> list;
    for (int k = 0; k < 2; ++k)
        for (int j = k + 2; j < reach; ++j)
            if (!(k == std::min(ex_k, ex_m) && j == std::max(ex_k, ex_m))) list.push_back({k, j});
    fp = fast_pairs(N, civ, fmv, -1, -1, -1, -1, &list);
    return true;
}

// Decide one box of head angles [lo, hi] (exact doubles): every pair, or only
// the pairs of subset (then the chain is solved only as far back as they reach).
// failed: as in decide_pairs. front: the time shift of the sweep's range (Front), or
// null.
BoxEval eval_box(const BallModel &m, double lo, double hi, int ex_k, int ex_m, int only_k, int only_m,
                 dragon_state_t *ds, const std::vector<PairKM> *subset = nullptr, std::vector<PairKM> *failed = nullptr,
                 const Front *front = nullptr)
{
    BoxEval out;
    slong prec = m.prec;
    Ball a, b, th;
    arb_set_d(a.v, lo);
    arb_set_d(b.v, hi);
    arb_union(th.v, a.v, b.v, prec);
    // hints from the double chain at the box's middle angle, as far back as needed
    Hints H{m, 0.5 * (lo + hi), ds};
    auto hints = [&](int benches) {  // for the chain of benches 0 .. benches - 1 (all: < 0)
        const double *h = H.upto(benches < 0 ? m.N + 1 : benches + 1);
        if (!h) out.detail = "the solver's chain failed at this head angle";
        return h;
    };
    int N = m.N, upto = -1;
    std::vector<char> need;
    if (subset) {
        need.assign(N, 0);
        for (const PairKM &q : *subset) {
            if (q.k < 0 || q.m < 0 || q.k >= N || q.m >= N) continue;
            need[q.k] = need[q.m] = 1;
            upto = std::max(upto, std::max(q.k, q.m) + 1);
        }
        if (upto < 0) { out.r = BoxResult::SAFE; return out; }
    }
    std::string why;
    // The double level (fast.h) first. A pair it proves apart is proven: its
    // enclosures hold for every angle of the box, as Arb's do. Only the pairs it
    // leaves undecided (and every pair, when its chain fails) go to Arb below, which
    // decides them exactly as it would without the double level: a verdict never
    // rests on fewer digits than it needs.
    std::vector<PairKM> fast_failed;
    if (fast::enabled) {
        std::vector<CornerIv> civ;
        std::vector<CornerMV> fmv;
        FastPairs fp;
        bool have = !subset && front && front_pairs_fast(*front, N, lo, hi, ex_k, ex_m, H, civ, fmv, fp);
        if (have) out.shifted = true;
        else {
            fast::Model fm = front && front->on ? front->fm : fast::model_from(m);
            const double *h = fm.ok ? hints(upto) : nullptr;
            if (!h && H.failed) return out;
            have = h && fast::chain_corners(fm, lo, hi, h, upto, civ, fmv, why);
            if (have) fp = fast_pairs(N, civ, fmv, ex_k, ex_m, only_k, only_m, subset);
        }
        if (have) {
            if (fp.finite) {
                fast_failed = fp.failed;
                out.pairs = fp.pairs;
                out.pruned = fp.pruned;
                if (fast_failed.empty()) {
                    out.r = BoxResult::SAFE;
                    return out;
                }
                // Arb could decide these pairs no better when the box is wide and
                // each pair has a bench with corners wider than SWEEP_EXACT_WIDTH: its
                // 38 digits matter only where the double level's rounding (about 1e-15
                // relative) compares with the box's own width, and its exact test runs
                // only on narrower corners. The pairs are then left undecided at once
                // for the caller to refine or split. Only speed depends on this choice:
                // whatever is proven is proven by one level or the other.
                auto cw = [&](int k) {
                    double w = 0;
                    for (int i = 0; i < 4; ++i) w = std::max(w, std::max(civ[k].x1[i] - civ[k].x0[i], civ[k].y1[i] - civ[k].y0[i]));
                    return w;
                };
                bool arb_useless = hi - lo > ARB_MIN_BOX;
                for (const PairKM &q : fast_failed)
                    arb_useless = arb_useless && std::max(cw(q.k), cw(q.m)) > SWEEP_EXACT_WIDTH;
                if (arb_useless) {
                    out.k = fast_failed[0].k;
                    out.m = fast_failed[0].m;
                    out.detail = "the enclosures do not separate the pair over this box";
                    if (failed) *failed = fast_failed;
                    return out;
                }
                subset = &fast_failed;  // Arb decides what is left
                upto = -1;
                need.assign(N, 0);
                for (const PairKM &q : fast_failed) {
                    need[q.k] = need[q.m] = 1;
                    upto = std::max(upto, std::max(q.k, q.m) + 1);
                }
            } else {
                fast_failed.clear();
                out.shifted = false;  // every pair, in Arb
            }
        }
    }
    BallState st;
    const double *h = hints(upto);
    if (!h) return out;
    if (!ball_chain(m, th.v, h, st, why, nullptr, upto)) {
        out.detail = "chain enclosure failed: " + why;
        return out;
    }
    std::vector<Ball> cx(4 * (size_t)N), cy(4 * (size_t)N);
    std::vector<CornerMV> mv(N);
    for (int k = 0; k < N; ++k) {
        if (subset && !need[k]) continue;
        arb_ptr px[4], py[4];
        for (int i = 0; i < 4; ++i) { px[i] = cx[4 * k + i].v; py[i] = cy[4 * k + i].v; }
        ball_corners(m, st, k, px, py, &mv[k]);
    }
    PairsResult pr = decide_pairs(N, cx, cy, ex_k, ex_m, only_k, only_m, &mv, subset, failed, SWEEP_EXACT_WIDTH);
    out.k = pr.k;
    out.m = pr.m;
    out.pairs += pr.pairs;
    out.pruned += pr.pruned;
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

// The few pairs a box leaves undecided are refined on their own: the box's
// halves are decided for just those pairs (every other pair is proven over the
// whole box already, hence over each half), recursively, with the chain solved
// only as far back as those pairs reach. A tangency of the head with the turn
// inside it (benches 0 and 19 at the critical pitch) then costs a chain of 20
// benches per sub-box, not 223. The sub-boxes tile the box (shared double
// midpoints), so the box is proven when every leaf is.
struct Refine {
    const BallModel &m;
    int ex_k, ex_m, only_k, only_m;
    double wmin;
    Shared &sh;
    SweepOut &out;
    dragon_state_t *ds;
    std::string lemma_why;  // why the tangency lemma last failed (for the message)
    // 0 proven, 1 collision (out filled), 2 undecided (out filled)
    int run(double a, double b, const std::vector<PairKM> &pairs)
    {
        if (sh.stop.load()) { out.why = "stopped: the other half decided first"; return 2; }
        if (std::chrono::duration<double>(Clock::now() - sh.start).count() > sh.budget) {
            out.why = "the time budget ran out refining head angles [" + std::to_string(a) + ", " + std::to_string(b) + "] rad";
            out.box_lo = a;
            out.box_hi = b;
            return 2;
        }
        std::vector<PairKM> failed;
        BoxEval e = eval_box(m, a, b, ex_k, ex_m, only_k, only_m, ds, &pairs, &failed);
        out.pairs += e.pairs;
        out.exact += e.exact;
        out.refined++;
        if (e.r == BoxResult::SAFE) return 0;
        if (e.r == BoxResult::COLLISION) {
            collision(out, a, b, e);
            sh.stop.store(true);
            return 1;
        }
        if (failed.empty()) failed = pairs;  // the chain itself failed: all of them again
        else {
            int r = lemma_pass(a, b, failed);
            if (r != 2) return r;
        }
        return split(a, b, failed, e);
    }
    // The tangency lemma over the whole of [a, b] (at most LEMMA_MAX_WIDTH wide),
    // pair by pair: the proven pairs leave `failed`. 0 all proven, 1 a collision
    // proven at the lemma's point (out filled), 2 some pairs remain.
    int lemma_pass(double a, double b, std::vector<PairKM> &failed)
    {
        if (!(b - a <= LEMMA_MAX_WIDTH)) return 2;
        lemma_why.clear();  // the reason of this pass, not of an earlier box
        std::vector<PairKM> rest;
        long proven = 0;
        for (const PairKM &q : failed) {
            EdgeLemma L = tangency_separate(m, a, b, q.k, q.m);
            if (L.separated) {
                proven++;
                continue;
            }
            rest.push_back(q);
            lemma_why = L.why;
            if (L.negative_at_point && L.point >= a && L.point <= b) {
                // the closest corner is inside the edge's line at that head angle:
                // try to prove the overlap there (a degenerate box, a point of [a, b])
                std::vector<PairKM> one{q};
                BoxEval pe = eval_box(m, L.point, L.point, ex_k, ex_m, only_k, only_m, ds, &one, nullptr);
                out.pairs += pe.pairs;
                out.exact += pe.exact;
                if (pe.r == BoxResult::COLLISION) {
                    collision(out, L.point, L.point, pe);
                    sh.stop.store(true);
                    return 1;
                }
            }
        }
        failed.swap(rest);
        if (failed.empty()) out.lemma += proven;  // counted where they decided a box
        return failed.empty() ? 0 : 2;
    }
    // decide the halves of [a, b] for these pairs (e: why [a, b] did not decide)
    int split(double a, double b, const std::vector<PairKM> &pairs, const BoxEval &e)
    {
        double c = 0.5 * (a + b);
        if (b - a < wmin || !(c > a && c < b)) {
            undecided(out, a, b, e, wmin);
            if (!lemma_why.empty()) out.why += "; the tangency lemma: " + lemma_why;
            return 2;
        }
        out.splits++;
        int r = run(c, b, pairs);  // later angles first: the sweep runs from the start inward
        if (r) return r;
        return run(a, c, pairs);
    }
    static void collision(SweepOut &out, double a, double b, const BoxEval &e)
    {
        out.result = Sweep::COLLISION;
        out.k = e.k;
        out.m = e.m;
        out.box_lo = a;
        out.box_hi = b;
        out.why = e.detail;
        std::ostringstream o;
        o.precision(17);
        o << "{\"head_theta\":[" << a << "," << b << "],\"pair\":[" << e.k << "," << e.m << "],\"geometry\":" << e.cert << "}";
        out.witness_json = o.str();
    }
    static void undecided(SweepOut &out, double a, double b, const BoxEval &e, double wmin)
    {
        out.result = Sweep::UNDECIDED;
        out.k = e.k;
        out.m = e.m;
        out.box_lo = a;
        out.box_hi = b;
        char w[32];
        snprintf(w, sizeof w, "%.3g", wmin);
        out.why = "boxes of head angle below " + std::string(w) + " rad still do not decide " +
                  (e.k >= 0 ? "benches " + std::to_string(e.k) + " and " + std::to_string(e.m) + " (" + e.detail + ")" : e.detail);
    }
};

// Refinement pays when the undecided pairs are few and near the head (their
// chain is short); otherwise the whole box is retried at half the width.
bool worth_refining(const std::vector<PairKM> &failed, int N)
{
    if (failed.empty() || failed.size() > 16) return false;
    int top = 0;
    for (const PairKM &q : failed) top = std::max(top, std::max(q.k, q.m));
    return top + 1 <= std::max(8, N / 3);
}

// Sweep [lo, hi] from hi (early in the approach) down to lo with adaptive widths.
void sweep_range(const BallModel &base, double lo, double hi, int ex_k, int ex_m, int only_k, int only_m, const Front &front,
                 Shared &sh, SweepOut &out)
{
    BallModel m = base;  // private copy of the balls
    dragon_state_t *ds = dragon_state_alloc(m.N);
    double pos = hi;
    double w = std::max(1e-4, 1e-4 * hi);
    const double wmin = 1e-14 * std::max(1.0, hi);
    out.result = Sweep::SAFE;
    Refine ref{m, ex_k, ex_m, only_k, only_m, wmin, sh, out, ds, {}};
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
        std::vector<PairKM> failed;
        BoxEval e = eval_box(m, a, pos, ex_k, ex_m, only_k, only_m, ds, nullptr, &failed, &front);
        out.pairs += e.pairs;
        out.pruned += e.pruned;
        out.exact += e.exact;
        auto proven = [&](int how) {  // the box [a, pos] is proven
            out.boxes++;
            out.leaves.push_back({a, pos, how});
            if (e.shifted) {
                out.shifted++;
                out.shift_top = std::max(out.shift_top, pos);
            }
            pos = a;
        };
        if (e.r == BoxResult::SAFE) {
            if (sh.pg) sh.pg->add((pos - a) / sh.total, 1, e.pairs);
            proven(0);
            w *= 1.5;
            continue;
        }
        if (e.r == BoxResult::COLLISION) {
            Refine::collision(out, a, pos, e);
            sh.stop.store(true);
            break;
        }
        if (!failed.empty() && failed.size() <= 16) {
            // a narrow box whose few undecided pairs (too far back in the chain to be
            // refined alone) the tangency lemma may prove over the whole box; the
            // pairs it proves are proven over every part of it, so only the rest
            // go on to be refined
            int r = ref.lemma_pass(a, pos, failed);
            if (r == 1) break;  // a collision, proven at the lemma's point
            if (r == 0) {
                if (sh.pg) sh.pg->add((pos - a) / sh.total, 1, e.pairs);
                proven(1);
                continue;
            }
        }
        if (worth_refining(failed, m.N)) {
            long before = out.refined;
            int r = ref.split(a, pos, failed, e);
            if (r == 0) {
                if (sh.pg) sh.pg->add((pos - a) / sh.total, 1 + out.refined - before, e.pairs);
                proven(2);
                continue;  // the bulk decided this width: keep it
            }
            if (r == 2) out.result = Sweep::UNDECIDED;  // run() said why
            break;
        }
        out.splits++;
        w *= 0.5;
        if (w < wmin) {
            Refine::undecided(out, a, pos, e, wmin);
            if (!ref.lemma_why.empty()) out.why += "; the tangency lemma: " + ref.lemma_why;
            break;
        }
    }
    dragon_state_free(ds);
}

}  // namespace

SweepOut sweep_head_angles(const BallModel &m, double lo, double hi, double budget, int threads, int ex_k, int ex_m,
                           int only_k, int only_m, Progress *progress, bool time_shift)
{
    // one reading of a pair for every test below (sweep_pairs, the shift's gate and list)
    if (ex_k > ex_m) std::swap(ex_k, ex_m);
    if (only_k > only_m) std::swap(only_k, only_m);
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
    const Front front = front_of(m, hi, ex_k, ex_m, only_k, only_m, time_shift);
    parallel_for(n_chunks, threads, [&](int i) {
        sweep_range(m, cut[i], cut[i + 1], ex_k, ex_m, only_k, only_m, front, sh, parts[i]);
        if (parts[i].result != Sweep::SAFE) sh.stop.store(true);
    });
    total.result = Sweep::SAFE;
    bool all_done = true;
    for (int i = 0; i < n_chunks; ++i) {
        auto &p = parts[i];
        total.boxes += p.boxes;
        total.pairs += p.pairs;
        total.pruned += p.pruned;
        total.exact += p.exact;
        total.splits += p.splits;
        total.refined += p.refined;
        total.lemma += p.lemma;
        total.shifted += p.shifted;
        total.shift_top = std::max(total.shift_top, p.shift_top);
        total.leaves.insert(total.leaves.end(), p.leaves.rbegin(), p.leaves.rend());  // each chunk swept downward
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
