// cover.cpp - covers of head positions on a path (see cover.h).
#include "cover.h"
#include "progress.h"
#include "boxes.h"
#include "fast.h"
#include "parallel.h"
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

namespace dv {
using namespace detail;

namespace {
// What path_fast_corners and path_fast_ratios share: the chain in Arb up to handle
// ks, the first on the in-spiral over the whole box, and the start of the double
// level's spiral troupe there.
struct FastStart {
    PathChain pc, box;
    int ks = -1;
    fast::Model fm;
    double lo = 0, hi = 0;   // handle ks's angle, every head position of the box
    std::vector<double> h;   // hints for handles ks .. N (starting points only)
};
bool fast_start(const BallModel &m, const BallPath &p, const arb_t S0, FastStart &f, std::string &why)
{
    if (p.pc.empty()) { why = "no path"; return false; }
    const BallPiece &q = p.pc[0];
    // the lemma's hypotheses, each checked: open behind (as a piece, in its angle and as
    // the path's start), inward, and the plain form b theta (cos, sin)
    if (q.kind != DRAGON_SPIRAL || !q.open0 || !q.th_hi_open || !p.open_lo || q.dir != -1 || q.mirror != 1 ||
        !arb_is_one(q.rot[0].v) || !arb_is_zero(q.rot[1].v) || !arb_is_zero(q.off[0].v) || !arb_is_zero(q.off[1].v)) {
        why = "the path does not start with a plain inward spiral";
        return false;
    }
    const int N = m.N;
    f.fm = fast::model_from(m, q.b.v);  // the piece's b: the troupe's pitch is not used on a path
    if (!f.fm.ok) { why = "the model has no double level"; return false; }
    f.ks = N;
    if (!path_chain_centred_until(m, p, S0, 0, f.pc, f.box, f.ks, why)) return false;
    if (f.ks >= N) { why = "no handle on the in-spiral"; return false; }  // then nothing to gain: Arb's chain is whole
    const arb_struct *th = f.box.pt[f.ks].theta.v;
    f.lo = ball_lo(th);
    f.hi = ball_hi(th);
    if (!(f.lo > 0) || !(f.lo <= f.hi) || !std::isfinite(f.hi)) { why = "the in-spiral angle is not enclosed"; return false; }
    f.h.assign((size_t)(N - f.ks) + 1, 0.0);
    f.h[0] = 0.5 * (f.lo + f.hi);
    for (int j = 0; j < N - f.ks; ++j) {
        double d = dragon_model_spacing(&m.dbl, f.ks + j), del;
        if (dragon_chain_link(q.bd, f.h[j], d, d / (q.bd * std::sqrt(1 + f.h[j] * f.h[j])), &del) != DRAGON_OK) {
            why = "no hint";
            return false;
        }
        f.h[(size_t)j + 1] = f.h[j] + del;
    }
    return true;
}
}  // namespace

bool path_fast_corners(const BallModel &m, const BallPath &p, const arb_t S0, std::vector<CornerIv> &civ,
                       std::vector<CornerMV> &mv, int &ks, std::string &why)
{
    FastStart f;
    if (!fast_start(m, p, S0, f, why)) return false;
    const int N = m.N;
    ks = f.ks;
    // every bench is filled below; NaN until then, so that one left unfilled fails fast_pairs
    CornerIv nan;
    for (int i = 0; i < 4; ++i) nan.x0[i] = nan.x1[i] = nan.y0[i] = nan.y1[i] = NAN;
    civ.assign(N, nan);
    mv.assign(N, CornerMV());
    const slong prec = p.prec;
    Ball mid, dev;
    arb_get_mid_arb(mid.v, S0);
    arb_sub(dev.v, S0, mid.v, prec);
    for (int k = 0; k < ks; ++k) {
        Ball cx[4], cy[4];
        arb_ptr px[4], py[4];
        for (int i = 0; i < 4; ++i) { px[i] = cx[i].v; py[i] = cy[i].v; }
        path_corners(m, f.box, &f.pc, dev.v, k, px, py, &mv[k]);
        arb_srcptr qx[4] = {px[0], px[1], px[2], px[3]}, qy[4] = {py[0], py[1], py[2], py[3]};
        civ[k] = corner_iv(qx, qy);
    }
    std::vector<CornerIv> fc;
    std::vector<CornerMV> fmv;
    if (!fast::chain_corners(f.fm, f.lo, f.hi, f.h.data(), -1, fc, fmv, why, ks)) return false;
    for (int j = 0; j < N - ks; ++j) {
        civ[(size_t)(ks + j)] = fc[(size_t)j];
        mv[(size_t)(ks + j)] = fmv[(size_t)j];
    }
    return true;
}

bool path_fast_ratios(const BallModel &m, const BallPath &p, const arb_t S0, std::vector<fast::Iv> &R, int &ks,
                      std::string &why)
{
    FastStart f;
    if (!fast_start(m, p, S0, f, why)) return false;
    ks = f.ks;
    const int N = m.N;
    R.assign((size_t)N + 1, fast::Iv{0, 0});
    for (int k = 0; k <= ks; ++k) {
        R[(size_t)k] = fast::iv_of(f.box.ratio[k].v);
        if (!std::isfinite(R[(size_t)k].lo) || !std::isfinite(R[(size_t)k].hi)) { why = "a speed ratio is not enclosed"; return false; }
    }
    std::vector<fast::Iv> Rs;
    if (!fast::chain_ratios(f.fm, f.lo, f.hi, f.h.data(), ks, R[(size_t)ks], Rs, why)) return false;
    for (int j = 1; j <= N - ks; ++j) R[(size_t)(ks + j)] = Rs[(size_t)j];
    return true;
}

namespace {
typedef std::chrono::steady_clock Clock;

// Boxes of head positions wider than this (m) that the double level's enclosures
// leave undecided are split without asking Arb (see in_spiral_fast).
const double FAST_SPLIT_WIDTH = 1e-6;

struct CoverShared {
    Clock::time_point start;
    double budget;
    std::atomic<bool> stop{false};
    Progress *pg = nullptr;  // told how much is proven (never asked anything)
    PairFilter filter;
    double total = 1;
};

// The double level on the U-turn (path_fast_corners, cover.h), its pairs decided by
// the double level's tests: PROVEN when every pair is proven apart; LEFT when every
// enclosure held but some pair is not proven (left names the first); NO otherwise.
enum class Fast { NO, PROVEN, LEFT };
Fast in_spiral_fast(const BallModel &m, const BallPath &p, const arb_t S0, const PairFilter &f, long &pairs, PairKM &left)
{
    std::vector<CornerIv> civ;
    std::vector<CornerMV> mv;
    int ks;
    std::string why;
    if (!fast::enabled || !path_fast_corners(m, p, S0, civ, mv, ks, why)) return Fast::NO;
    FastPairs fp = fast_pairs(m.N, civ, mv, f.ex_k, f.ex_m, f.only_k, f.only_m);
    if (!fp.finite) return Fast::NO;
    pairs = fp.pairs;
    if (!fp.failed.empty()) {
        left = fp.failed[0];
        return Fast::LEFT;
    }
    return Fast::PROVEN;
}

// The ratio cover's test on the same split: PROVEN when every |R_k| < tau (up: the
// largest upper bound of |R_k|), LEFT when some is not proven below, NO otherwise.
Fast ratios_fast(const BallModel &m, const BallPath &p, const arb_t S0, const arb_t tau, double &up)
{
    std::vector<fast::Iv> R;
    int ks;
    std::string why;
    if (!fast::enabled || !path_fast_ratios(m, p, S0, R, ks, why)) return Fast::NO;
    const double t = ball_lo(tau);  // |R| <= hi < t <= tau: comparisons of doubles are exact
    up = 0;
    for (const fast::Iv &r : R) {
        double a = std::max(-r.lo, r.hi);
        if (!(a < t)) return Fast::LEFT;
        up = std::fmax(up, a);
    }
    return Fast::PROVEN;
}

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
    // what a proven box records: it counts, the walk widens after a fresh one, progress
    auto box_proven = [&](const Box &bx, long pairs) {
        ++o.boxes;
        if (bx.fresh) w *= 1.5;
        if (sh.pg) sh.pg->add((bx.b - bx.a) / sh.total, 1, pairs);
    };
    auto collision_box_proven = [&](const Box &bx, long pairs) {  // the box too, for a certificate
        o.pair_certs += pairs;
        box_proven(bx, pairs);
        o.bounds.push_back({bx.a, bx.b, 0.0});
    };
    auto ratio_box_proven = [&](const Box &bx, double up) {  // and its bound, for reuse.h
        box_proven(bx, 0);
        o.max_upper = std::fmax(o.max_upper, up);
        o.bounds.push_back({bx.a, bx.b, up});
    };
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
        long fpairs = 0;
        PairKM left{-1, -1};
        double fup = 0;
        Fast fr = tau ? ratios_fast(m, p, S0.v, tau, fup) : in_spiral_fast(m, p, S0.v, sh.filter, fpairs, left);
        if (fr == Fast::PROVEN) {
            if (tau) ratio_box_proven(bx, fup);
            else collision_box_proven(bx, fpairs);
            continue;
        }
        if (fr == Fast::LEFT && bx.b - bx.a > FAST_SPLIT_WIDTH) {
            // as in the spiral sweeps (boxes.h, ARB_MIN_BOX): on a wide box Arb's digits
            // decide no more; split at once (only speed depends on this choice)
            ++o.splits;
            if (bx.fresh) w = 0.5 * (bx.b - bx.a);
            stack.push_back({c, bx.b, false});
            stack.push_back({bx.a, c, false});
            continue;
        }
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
                collision_box_proven(bx, 0);  // pair_certs counted above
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
            ratio_box_proven(bx, up);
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
    parallel_for(n_chunks, threads, [&](int i) {
        cover_range(m, p, cut[i], cut[i + 1], tau, sh, parts[i]);
        if (parts[i].result != CoverOut::PROVEN) sh.stop.store(true);
    });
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
