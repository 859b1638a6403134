// cover.cpp - covers of head positions on a path (see cover.h).
#include "cover.h"
#include "progress.h"
#include "boxes.h"
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

namespace dv {
using namespace detail;

namespace {
typedef std::chrono::steady_clock Clock;

struct CoverShared {
    Clock::time_point start;
    double budget;
    std::atomic<bool> stop{false};
    Progress *pg = nullptr;  // told how much is proven (never asked anything)
    PairFilter filter;
    double total = 1;
};

// one chunk [a, b] of head positions, boxes of about 0.1 m split where needed; with
// tau: every ratio < tau; without (nullptr): no two non-adjacent benches touch
void cover_range(const BallModel &m, const BallPath &p, double a, double b, const arb_struct *tau, CoverShared &sh,
                 CoverOut &o)
{
    slong prec = p.prec;
    struct Box { double a, b; bool fresh; };
    // A walk from a to b with adaptive widths: a fresh box of width w starts where
    // the last ended (shared double ends, so the boxes tile [a, b]); w grows by 1.5
    // after a fresh box is proven whole and becomes half of one that had to be
    // split. Split halves wait on the stack and are taken before the next fresh box.
    std::vector<Box> stack;
    double pos = a, w = 0.25;  // a chunk is a few metres: a first box near the usual width saves the ramp
    if (a == b) stack.push_back({a, a, false});  // a window of one point is that point's box, never no box
    while (pos < b || !stack.empty()) {
        if (stack.empty()) {
            double e = pos + w;
            if (!(e < b) || b - e < 0.25 * w) e = b;
            stack.push_back({pos, e, true});
            pos = e;
        }
        if (sh.stop.load()) { o.why = "stopped"; return; }
        if (std::chrono::duration<double>(Clock::now() - sh.start).count() > sh.budget) {
            o.why = "budget exhausted with " + std::to_string(stack.size()) + " boxes left in [" + std::to_string(a) + ", " +
                    std::to_string(b) + "]";
            return;
        }
        Box bx = stack.back();
        stack.pop_back();
        double c = 0.5 * (bx.a + bx.b);
        PathChain pc, box;
        std::string why;
        Ball S0;
        arf_t ea, eb;
        arf_init(ea);
        arf_init(eb);
        arf_set_d(ea, bx.a);
        arf_set_d(eb, bx.b);
        arb_set_interval_arf(S0.v, ea, eb, prec);
        arf_clear(ea);
        arf_clear(eb);
        // the centre chain at the exact midpoint of S0 (the mean-value forms need it)
        Ball mid;
        arb_get_mid_arb(mid.v, S0.v);
        bool ok = path_chain_centred(m, p, S0.v, pc, box, why);
        bool proven = ok;
        double up = 0;
        if (ok && !tau) {
            // collisions: corners over the box, every pair decided (boxes.h)
            int N = m.N;
            std::vector<Ball> cx(4 * (size_t)N), cy(4 * (size_t)N);
            std::vector<CornerMV> mv(N);
            Ball dev;
            arb_sub(dev.v, S0.v, mid.v, prec);
            for (int k = 0; k < N; ++k) {
                arb_ptr px[4], py[4];
                for (int i = 0; i < 4; ++i) { px[i] = cx[4 * k + i].v; py[i] = cy[4 * k + i].v; }
                path_corners(m, box, &pc, dev.v, k, px, py, &mv[k]);
            }
            PairsResult pr = decide_pairs(N, cx, cy, sh.filter.ex_k, sh.filter.ex_m, sh.filter.only_k, sh.filter.only_m, &mv);
            o.pair_certs += pr.pairs;
            if (pr.r == PairsResult::SAFE) {
                ++o.boxes;
                if (bx.fresh) w *= 1.5;
                if (sh.pg) sh.pg->add((bx.b - bx.a) / sh.total, 1, pr.pairs);
                continue;
            }
            if (pr.r == PairsResult::COLLISION) {
                o.result = CoverOut::EXCEEDED;
                o.witness_s = ball_mid(mid.v);
                o.witness_box[0] = bx.a;
                o.witness_box[1] = bx.b;
                o.witness_k = pr.k;
                o.witness_m = pr.m;
                o.witness_ratio = pr.detail;
                o.cert = pr.cert;
                return;
            }
            proven = false;
            why = "benches " + std::to_string(pr.k) + " and " + std::to_string(pr.m) + ": " + pr.detail;
            ok = false;
            if (bx.b - bx.a < 1e-7 * (1 + std::fabs(c))) {
                // a contact begins (or ends) inside this box: look for an exact head
                // position just ahead where the pair is proven to overlap
                for (int j = 0; j < 48; ++j) {
                    double s1 = bx.b + 1e-7 * std::pow(1.4, j);
                    if (s1 > b) break;
                    PathChain q;
                    std::string w2;
                    if (!path_chain_at(m, p, s1, q, w2)) continue;
                    std::vector<Ball> qx(4 * (size_t)N), qy(4 * (size_t)N);
                    for (int k : {pr.k, pr.m}) {
                        arb_ptr px[4], py[4];
                        for (int i = 0; i < 4; ++i) { px[i] = qx[4 * k + i].v; py[i] = qy[4 * k + i].v; }
                        path_corners(m, q, nullptr, nullptr, k, px, py);
                    }
                    PairsResult pw = decide_pairs(N, qx, qy, -1, -1, pr.k, pr.m);
                    if (pw.r == PairsResult::COLLISION) {
                        o.result = CoverOut::EXCEEDED;
                        o.witness_s = s1;
                        o.witness_box[0] = o.witness_box[1] = s1;
                        o.witness_k = pr.k;
                        o.witness_m = pr.m;
                        o.witness_ratio = pw.detail;
                        o.cert = pw.cert;
                        return;
                    }
                }
            }
        } else if (ok) {
            for (size_t k = 0; k < box.ratio.size(); ++k) {
                Ball a;  // the speed ratio is |R_k|
                arb_abs(a.v, box.ratio[k].v);
                if (!arb_lt(a.v, tau)) { proven = false; break; }
                up = std::fmax(up, ball_hi(a.v));
            }
        }
        if (proven) {
            if (bx.fresh) w *= 1.5;
            if (sh.pg) sh.pg->add((bx.b - bx.a) / sh.total, 1, 0);
            ++o.boxes;
            o.max_upper = std::fmax(o.max_upper, up);
            o.bounds.push_back({bx.a, bx.b, up});
            continue;
        }
        // a proven excess at the centre? The centre need not be a double: the witness is
        // the double nearest it, and the excess is proven again at exactly that double
        for (size_t k = 0; tau && k < pc.ratio.size(); ++k) {
            Ball a;  // the speed ratio |R_k|
            arb_abs(a.v, pc.ratio[k].v);
            if (!arb_gt(a.v, tau)) continue;
            double ws = ball_mid(mid.v);
            PathChain at;
            std::string w2;
            if (!path_chain_at(m, p, ws, at, w2) || k >= at.ratio.size()) continue;
            arb_abs(a.v, at.ratio[k].v);
            if (!arb_gt(a.v, tau)) continue;
            o.result = CoverOut::EXCEEDED;
            o.witness_s = ws;
            o.witness_k = (int)k;
            o.witness_ratio = ball_str(a.v, 20);
            return;
        }
        if (bx.b - bx.a < 1e-11 * (1 + std::fabs(c))) {
            o.why = "box [" + std::to_string(bx.a) + ", " + std::to_string(bx.b) + "] of head positions stays undecided" +
                    (ok ? " (a ratio equals the bound within rounding)" : ": " + why);
            return;
        }
        ++o.splits;
        if (bx.fresh) w = 0.5 * (bx.b - bx.a);
        stack.push_back({c, bx.b, false});
        stack.push_back({bx.a, c, false});
    }
    o.result = CoverOut::PROVEN;
}
}  // namespace

CoverOut cover_ratio(const BallModel &m, const BallPath &p, const arf_t lo, const arf_t hi, const arb_t tau,
                     double budget_seconds, int threads, Progress *progress)
{
    return cover_path(m, p, lo, hi, tau, budget_seconds, threads, progress);
}

CoverOut cover_collisions(const BallModel &m, const BallPath &p, const arf_t lo, const arf_t hi, double budget_seconds,
                          int threads, Progress *progress)
{
    return cover_path(m, p, lo, hi, nullptr, budget_seconds, threads, progress);
}

CoverOut cover_path(const BallModel &m, const BallPath &p, const arf_t lo, const arf_t hi, const arb_struct *tau,
                    double budget_seconds, int threads, Progress *progress, const PairFilter &filter)
{
    CoverShared sh;
    sh.filter = filter;
    sh.start = Clock::now();
    sh.budget = budget_seconds;
    double a = arf_get_d(lo, ARF_RND_FLOOR), b = arf_get_d(hi, ARF_RND_CEIL);
    if (!(a <= b)) {  // an empty (or NaN) window proves nothing
        CoverOut o;
        o.result = CoverOut::UNDECIDED;
        o.why = "the window of head positions is empty";
        return o;
    }
    sh.pg = progress;
    sh.total = b > a ? b - a : 1;
    // chunks taken in turn by the threads; shared doubles as ends, so they tile [a, b]
    const int n_chunks = threads > 1 ? 64 : 1;
    std::vector<double> cut(n_chunks + 1);
    for (int i = 0; i <= n_chunks; ++i) cut[i] = i == 0 ? a : i == n_chunks ? b : a + (b - a) * i / n_chunks;
    std::vector<CoverOut> parts(n_chunks);
    std::atomic<int> next{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, threads); ++t)
        pool.emplace_back([&] {
            for (int i; (i = next.fetch_add(1)) < n_chunks;) {
                cover_range(m, p, cut[i], cut[i + 1], tau, sh, parts[i]);
                if (parts[i].result != CoverOut::PROVEN) sh.stop.store(true);
            }
            flint_cleanup();  // this thread's FLINT/Arb caches
        });
    for (auto &t : pool) t.join();
    CoverOut o;
    o.result = CoverOut::PROVEN;
    for (auto &q : parts) {
        o.boxes += q.boxes;
        o.splits += q.splits;
        o.pair_certs += q.pair_certs;
        o.max_upper = std::fmax(o.max_upper, q.max_upper);
        o.bounds.insert(o.bounds.end(), q.bounds.begin(), q.bounds.end());
        if (q.result != CoverOut::PROVEN && o.result == CoverOut::PROVEN) o.result = CoverOut::UNDECIDED;
    }
    for (auto &q : parts)
        if (q.result == CoverOut::EXCEEDED) {
            o.result = CoverOut::EXCEEDED;
            o.witness_s = q.witness_s;
            o.witness_k = q.witness_k;
            o.witness_ratio = q.witness_ratio;
            o.witness_m = q.witness_m;
            o.witness_box[0] = q.witness_box[0];
            o.witness_box[1] = q.witness_box[1];
            o.cert = q.cert;
            break;
        }
    if (o.result == CoverOut::UNDECIDED) {
        o.why = "the cover did not finish";
        for (auto &q : parts)
            if (q.result == CoverOut::UNDECIDED && !q.why.empty() && q.why != "stopped") { o.why = q.why; break; }
    }
    o.seconds = std::chrono::duration<double>(Clock::now() - sh.start).count();
    return o;
}


}  // namespace dv
