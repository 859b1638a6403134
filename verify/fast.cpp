// fast.cpp - the double level (see fast.h for what it guarantees and why).
// Every function in the anonymous namespace below runs under the upward rounding
// guard and uses only interval operations on its inputs; the public entries set the
// guard, and keep every double computed without it (hints, box ends) out of the
// enclosures.
#include "fast.h"
#include <CGAL/Interval_nt.h>
#include <algorithm>
#include <cmath>
#include <optional>
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace dv {
namespace fast {

bool enabled = true;
bool mutate_rounding = false;

namespace {

typedef CGAL::Interval_nt<false> I;  // every operation assumes the rounding mode is upward

// Sets the rounding mode upward for one public call and restores it. With the
// tests' mutation (mutate_rounding) it leaves round-to-nearest in place, so the
// interval operations round their ends inward about half the time.
struct Guard {
    std::optional<CGAL::Protect_FPU_rounding<true>> p;
    Guard() { if (!mutate_rounding) p.emplace(CGAL_FE_UPWARD); }
};

// The guard sets the rounding bits only. Flush-to-zero or denormals-are-zero (set by
// nothing in this program, but a library built with -ffast-math could) would flush a
// tiny upper bound to 0 and read 2^-1074 as 0: then the double level declines and the
// box goes to Arb.
bool flushing(std::string &why)
{
#if defined(__SSE__) || defined(__x86_64__)
    if (_mm_getcsr() & 0x8040) {
        why = "the floating-point unit flushes subnormals (FTZ/DAZ): no double level";
        return true;
    }
#endif
    (void)why;
    return false;
}

const int MAXDEG = 40;
struct Row { double t; int M; double E; };  // |r| <= t: degree M, remainder <= E
struct Consts {
    double P1;       // a 33-bit double near pi/2: k P1 is exact for |k| < 2^20
    double P2lo, P2hi;  // pi/2 - P1 in [P2lo, P2hi]
    double pilo, pihi;
    double alo[MAXDEG + 1], ahi[MAXDEG + 1];  // 1/j! in [alo, ahi]
    std::vector<Row> rows;
};

// Rounded outward from Arb at 128 bits, once; computed without the guard (Arb's
// conversions to double assume nothing of the mode, but need not be tested on it).
const Consts &consts()
{
    static const Consts K = [] {
        Consts k;
        const slong prec = 128;
        Ball pio2, t, f;
        arb_const_pi(pio2.v, prec);
        k.pilo = ball_lo(pio2.v);
        k.pihi = ball_hi(pio2.v);
        arb_mul_2exp_si(pio2.v, pio2.v, -1);
        k.P1 = std::ldexp(std::floor(std::ldexp(ball_mid(pio2.v), 32)), -32);
        arb_set_d(t.v, k.P1);  // exact: P1 is a double
        arb_sub(t.v, pio2.v, t.v, prec);
        k.P2lo = ball_lo(t.v);
        k.P2hi = ball_hi(t.v);
        arb_one(f.v);
        for (int j = 0; j <= MAXDEG; ++j) {
            if (j > 0) arb_mul_ui(f.v, f.v, (ulong)j, prec);
            arb_inv(t.v, f.v, prec);
            k.alo[j] = ball_lo(t.v);
            k.ahi[j] = ball_hi(t.v);
        }
        // for |r| <= tr: the least degree M with tr^(M+1)/(M+1)! < 2^-62, and that bound
        for (double tr = 1.0 / 64; tr <= 2.0; tr *= 2) {
            Ball p, e, lim;
            arb_set_d(lim.v, std::ldexp(1.0, -62));
            for (int M = 1; M < MAXDEG; ++M) {
                arb_set_d(p.v, tr);
                arb_pow_ui(p.v, p.v, (ulong)(M + 1), prec);
                arb_fac_ui(e.v, (ulong)(M + 1), prec);
                arb_div(e.v, p.v, e.v, prec);
                if (arb_lt(e.v, lim.v)) {
                    k.rows.push_back({tr, M, ball_hi(e.v)});
                    break;
                }
            }
        }
        return k;
    }();
    return K;
}

inline I iv(const Iv &a) { return I(a.lo, a.hi); }
inline Iv out(const I &a) { return Iv{a.inf(), a.sup()}; }
inline bool finite(const I &a) { return std::isfinite(a.inf()) && std::isfinite(a.sup()); }
inline bool has_zero(const I &a) { return a.inf() <= 0 && a.sup() >= 0; }
inline bool is_point(const I &a) { return a.inf() == a.sup(); }
// an exact double inside a (finite): the ends' mean rounded up lies in [lo, hi]
inline double mid(const I &a) { return std::min(a.sup(), std::max(a.inf(), 0.5 * a.inf() + 0.5 * a.sup())); }
inline double width(const I &a) { return a.sup() - a.inf(); }  // rounded up: an upper bound
// a := a intersect b (both enclose one number); false when they are disjoint
inline bool meet(I &a, const I &b)
{
    double lo = std::max(a.inf(), b.inf()), hi = std::min(a.sup(), b.sup());
    if (!(lo <= hi)) return false;
    a = I(lo, hi);
    return true;
}

// sin and cos of every x in [x]
void sc(const I &x, I &s, I &c)
{
    const Consts &K = consts();
    const I unit(-1.0, 1.0);
    s = c = unit;
    if (!finite(x) || !(width(x) <= 1.0) || !(std::fabs(x.inf()) < 1e6) || !(std::fabs(x.sup()) < 1e6)) return;
    // k: any integer is sound (the reduction is interval arithmetic); the nearest
    // multiple of pi/2 keeps |r| small. floor does not depend on the rounding mode.
    double kd = std::floor(mid(x) / 1.5707963267948966 + 0.5);
    I r = (x - I(kd) * I(K.P1)) - I(kd) * I(K.P2lo, K.P2hi);
    double rm = std::max(-r.inf(), r.sup());
    const Row *row = nullptr;
    for (const Row &q : K.rows)
        if (rm <= q.t) { row = &q; break; }
    if (!row) return;
    const I r2 = CGAL::square(r), E(-row->E, row->E);
    auto a = [&](int j) { return (j & 2) ? I(-K.ahi[j], -K.alo[j]) : I(K.alo[j], K.ahi[j]); };  // (-1)^(j/2) / j!
    int ms = (row->M & 1) ? row->M : row->M - 1, mc = (row->M & 1) ? row->M - 1 : row->M;
    I ps = a(ms), pc = a(mc);
    for (int j = ms - 2; j >= 1; j -= 2) ps = a(j) + r2 * ps;
    for (int j = mc - 2; j >= 0; j -= 2) pc = a(j) + r2 * pc;
    I S = r * ps + E, C = pc + E;  // Lagrange: every derivative of sin and cos is in [-1, 1]
    long q = (long)std::fmod(kd, 4.0);
    if (q < 0) q += 4;
    switch (q) {
    case 0: s = S; c = C; break;
    case 1: s = C; c = -S; break;
    case 2: s = -S; c = -C; break;
    default: s = -C; c = S; break;
    }
    meet(s, unit);  // cannot be disjoint: both hold the true value
    meet(c, unit);
}

struct FModel {
    I b, pi, inset;
    const Model *m;
    int first = 0;  // bench k of a chain here is the troupe's bench first + k
    I D2(int k) const { return iv(m->D2[m->cls[first + k]]); }
    I d(int k) const { return iv(m->d[m->cls[first + k]]); }
    I halfw(int k) const { return iv(m->halfw[m->cls[first + k]]); }
};

// the spiral link g(th, delta) = delta^2 + 4 th (th + delta) s^2 - D2 (s = sin(delta/2))
// and its partials, from s^2 and sin(delta) = 2 s cos(delta/2)
struct LinkTrig { I s2, sd; };
inline LinkTrig trig(const I &delta)
{
    I s, c;
    sc(delta / 2, s, c);
    return {CGAL::square(s), 2 * s * c};
}
inline I g(const I &th, const I &delta, const LinkTrig &t, const I &D2) { return CGAL::square(delta) + 4 * th * (th + delta) * t.s2 - D2; }
inline I g_th(const I &th, const I &delta, const LinkTrig &t) { return 4 * (2 * th + delta) * t.s2; }
inline I g_delta(const I &th, const I &delta, const LinkTrig &t) { return 2 * delta + 4 * th * t.s2 + 2 * th * (th + delta) * t.sd; }

// Interval Newton with epsilon inflation, as ball.cpp's interval_newton: on success X
// holds N(X) with N(X) inside the previous X and 0 not in F'(X), hence the unique root.
template <class F, class DF> bool newton(const F &f, const DF &df, double x0, double h0, I &X, std::string &why)
{
    if (!std::isfinite(x0) || !std::isfinite(h0)) { why = "no finite starting box"; return false; }
    X = I(x0) + I(-h0, h0);
    bool ok = false;
    for (int it = 0; it < 60; ++it) {
        double m = mid(X);
        I fm = f(m), dfx = df(X);
        if (!finite(fm) || !finite(dfx) || has_zero(dfx)) {
            why = "derivative enclosure contains zero";
            if (ok) return true;
            X = I(m) + I(-0.25, 0.25) * width(X);
            continue;
        }
        I N = I(m) - fm / dfx;
        if (!finite(N)) { why = "Newton step not finite"; return false; }
        if (X.inf() <= N.inf() && N.sup() <= X.sup()) {
            bool at_prec = width(N) <= std::ldexp(std::fabs(mid(N)), -46) || width(N) <= 1e-300;
            if (ok) {
                if (width(N) >= width(X)) return true;
                bool slow = width(N) > 0.5 * width(X);
                X = N;
                if (slow || at_prec) return true;
            } else {
                ok = true;
                X = N;
                if (at_prec) return true;
            }
        } else if (ok) {
            if (!meet(X, N)) { why = "Newton step disjoint from its box"; return false; }
            return true;
        } else {
            // inflate: the hull of X and N, twice as wide about its centre
            I H(std::min(X.inf(), N.inf()), std::max(X.sup(), N.sup()));
            X = I(mid(H)) + I(-1.0, 1.0) * width(H);
        }
    }
    if (!ok) why = "interval Newton did not contract";
    return ok;
}

// delta for every theta in Th (see ball.cpp's spiral_link_delta for the argument)
bool link_root(const FModel &fm, const I &Th, const I &D2, double hint, I &X, std::string &why)
{
    // g_delta > 0 on (0, pi] (the first-root argument) needs theta (theta + delta) >= 0
    if (!(Th.inf() >= 0)) { why = "the handle's angle is not certainly non-negative"; return false; }
    const double c = mid(Th);
    const I C(c), dev = Th - C;
    auto F = [&](double x) {
        I xi(x), xs = xi;
        LinkTrig t = trig(xs);
        return g(C, xi, t, D2) + g_th(Th, xi, t) * dev;
    };
    auto dF = [&](const I &Xb) { return g_delta(Th, Xb, trig(Xb)); };
    // the first box: delta moves with theta by about g_th / g_delta (a starting point only)
    I H(hint), T(c);
    LinkTrig ht = trig(H);
    I sl = g_th(T, H, ht) / g_delta(T, H, ht);
    double slope = std::max(std::fabs(sl.inf()), std::fabs(sl.sup()));
    if (!std::isfinite(slope)) slope = 2;
    double h0 = 1e-10 + (0.25 + 2 * slope) * width(Th);
    if (!newton(F, dF, hint, h0, X, why)) return false;
    if (!(X.inf() > 0) || !(X.sup() < fm.pi.inf())) {
        why = "root not certainly in (0, pi): cannot prove it is the first root behind";
        return false;
    }
    return true;
}

inline void point(const FModel &fm, const I &th, I &x, I &y)
{
    I s, c;
    sc(th, s, c);
    I r = fm.b * th;
    x = r * c;
    y = r * s;
}
// ball.cpp's corners_from, at this level (the map is linear: derivative inputs give derivatives)
void corners_from(const FModel &fm, int k, const I &Fx, const I &Fy, const I &Bx, const I &By, I cx[4], I cy[4])
{
    const I d = fm.d(k), hw = fm.halfw(k);
    I ux = (Bx - Fx) / d, uy = (By - Fy) / d;
    I tx = -ux, ty = -uy, lx = uy, ly = -ux;
    I fx = Fx + fm.inset * tx, fy = Fy + fm.inset * ty, bx = Bx - fm.inset * tx, by = By - fm.inset * ty;
    I a = hw * lx, w = hw * ly;
    cx[DRAGON_FR] = fx - a; cy[DRAGON_FR] = fy - w;
    cx[DRAGON_FL] = fx + a; cy[DRAGON_FL] = fy + w;
    cx[DRAGON_RL] = bx + a; cy[DRAGON_RL] = by + w;
    cx[DRAGON_RR] = bx - a; cy[DRAGON_RR] = by - w;
}

struct Chain {
    std::vector<I> th, x, y, tc, phic, dphi, delta;
    std::vector<I> sn, cs, pcx, pcy;  // sin and cos of th, and the point at th's centre tc
    std::vector<char> form;  // link k has its mean-value form (tc, phic, dphi)
    // P'(th_k) from the cached sin and cos
    void dpoint(const FModel &fm, int k, I &dx, I &dy) const
    {
        dx = fm.b * (cs[k] - th[k] * sn[k]);
        dy = fm.b * (sn[k] + th[k] * cs[k]);
    }
};

// ball.cpp's ball_chain, at this level: handles 0 .. n-1
bool chain(const FModel &fm, double lo, double hi, const double *hints, int n, Chain &ch, std::string &why)
{
    ch.th.assign(n, I(0));
    ch.x.assign(n, I(0));
    ch.y.assign(n, I(0));
    ch.tc.assign(n, I(0));
    ch.phic.assign(n, I(0));
    ch.dphi.assign(n, I(0));
    ch.form.assign(n, 0);
    ch.delta.assign(n, I(0));
    ch.th[0] = I(lo, hi);
    for (int k = 0; k + 1 < n; ++k) {
        const I Th = ch.th[k], D2 = fm.D2(k);
        const double c = mid(Th);
        const I C(c), dev = Th - C;
        I X;
        if (!link_root(fm, Th, D2, hints[k + 1] - hints[k], X, why)) {
            why = "handle " + std::to_string(k + 1) + ": " + why;
            return false;
        }
        ch.th[k + 1] = Th + X;
        ch.delta[k] = X;
        ch.tc[k] = C;
        if (is_point(Th)) continue;  // a point box: the direct enclosure is the form
        // the root at the exact centre: two Newton steps from X keep delta(c) (ball.cpp)
        I Xc = X;
        bool ok_c = true;
        for (int it = 0; it < 2 && ok_c; ++it) {
            double yv = mid(Xc);
            I Y(yv);
            I gy = g(C, Y, trig(Y), D2), gd = g_delta(C, Xc, trig(Xc));
            if (!finite(gy) || !finite(gd) || has_zero(gd)) { ok_c = false; break; }
            if (!meet(Xc, Y - gy / gd)) {  // both hold delta(c): disjoint means a broken enclosure
                why = "handle " + std::to_string(k + 1) + ": the centre root left its enclosure";
                return false;
            }
        }
        if (!ok_c || !finite(Xc)) continue;
        LinkTrig t = trig(X);
        I gd = g_delta(Th, X, t);
        if (has_zero(gd)) continue;
        ch.phic[k] = C + Xc;
        ch.dphi[k] = 1 - g_th(Th, X, t) / gd;
        if (!finite(ch.dphi[k])) continue;
        ch.form[k] = 1;
        if (!meet(ch.th[k + 1], ch.phic[k] + ch.dphi[k] * dev)) {
            why = "handle " + std::to_string(k + 1) + ": two enclosures of its angle are disjoint";
            return false;
        }
        if (!finite(ch.th[k + 1])) { why = "handle " + std::to_string(k + 1) + ": angle not finite"; return false; }
    }
    ch.sn.assign(n, I(0));
    ch.cs.assign(n, I(0));
    ch.pcx.assign(n, I(0));
    ch.pcy.assign(n, I(0));
    for (int k = 0; k < n; ++k) {
        const I &Th = ch.th[k];
        sc(Th, ch.sn[k], ch.cs[k]);
        const I r = fm.b * Th;
        ch.x[k] = r * ch.cs[k];
        ch.y[k] = r * ch.sn[k];
        if (is_point(Th)) continue;
        // the centre: the link's tc when the link was solved from this very angle
        const I cc = k + 1 < n ? ch.tc[k] : I(mid(Th)), dv2 = Th - cc;
        I dx, dy;
        point(fm, cc, ch.pcx[k], ch.pcy[k]);
        ch.dpoint(fm, k, dx, dy);
        if (!meet(ch.x[k], ch.pcx[k] + dx * dv2) || !meet(ch.y[k], ch.pcy[k] + dy * dv2)) {
            why = "handle " + std::to_string(k) + ": two enclosures of its position are disjoint";
            return false;
        }
    }
    return true;
}

struct Scope {  // the model and its guard, for one public call
    FModel fm;
    explicit Scope(const Model &m)
    {
        fm.m = &m;
        fm.b = iv(m.b);
        fm.pi = iv(m.pi);
        fm.inset = iv(m.inset);
    }
};

}  // namespace

Model model_from(const BallModel &bm, const arb_t b)
{
    Model m = model_from(bm);
    if (!m.ok) return m;
    // the spiral's own b, and (d / b)^2 from it: every length an enclosure of the true one
    Ball q;
    m.b.lo = ball_lo(b);
    m.b.hi = ball_hi(b);
    m.ok = std::isfinite(m.b.lo) && std::isfinite(m.b.hi) && m.b.lo > 0;
    for (size_t j = 0; j < bm.dc.size() && m.ok; ++j) {
        arb_div(q.v, bm.dc[j].v, b, 128);
        arb_sqr(q.v, q.v, 128);
        m.D2[j].lo = ball_lo(q.v);
        m.D2[j].hi = ball_hi(q.v);
        m.ok = std::isfinite(m.D2[j].lo) && std::isfinite(m.D2[j].hi);
    }
    return m;
}

Model model_from(const BallModel &bm)
{
    consts();
    Model m;
    m.N = bm.N;
    auto cv = [&](const arb_t x, Iv &o) {
        o.lo = ball_lo(x);
        o.hi = ball_hi(x);
        return std::isfinite(o.lo) && std::isfinite(o.hi) && o.lo <= o.hi;
    };
    bool ok = bm.dbl.path == nullptr && cv(bm.b.v, m.b) && cv(bm.pi.v, m.pi) && cv(bm.inset.v, m.inset) && m.b.lo > 0;
    m.cls = bm.cls;
    size_t nc = bm.dc.size();
    m.d.resize(nc);
    m.D2.resize(nc);
    m.halfw.resize(nc);
    for (size_t j = 0; j < nc && ok; ++j)
        ok = cv(bm.dc[j].v, m.d[j]) && cv(bm.D2c[j].v, m.D2[j]) && cv(bm.halfwc[j].v, m.halfw[j]) && m.d[j].lo > 0;
    m.ok = ok && (int)m.cls.size() >= m.N;
    return m;
}

namespace {
// The speed ratios of handles first .. first + n - 1 of a solved chain (chain_ratios),
// R[0] = R0; in the caller's guard.
bool ratios_of(const Chain &ch, int first, int n, Iv R0, std::vector<Iv> &R, std::string &why)
{
    R.resize(n);
    I r(R0.lo, R0.hi);
    R[0] = R0;
    for (int k = 0; k + 1 < n; ++k) {
        // links.cpp's spiral_link_rho: rho = phi' sqrt((1 + theta_{k+1}^2) / (1 + theta_k^2)),
        // phi' = 1 - g_theta / g_delta over (Theta_k, X_k), each proven positive
        const I &Th = ch.th[k], &X = ch.delta[k], &Ph = ch.th[k + 1];
        LinkTrig t = trig(X);
        I gd = g_delta(Th, X, t);
        if (!(gd.inf() > 0)) { why = "handle " + std::to_string(first + k + 1) + ": g_delta not certainly positive"; return false; }
        I dp = 1 - g_th(Th, X, t) / gd;
        I rho = dp * CGAL::sqrt((1 + CGAL::square(Ph)) / (1 + CGAL::square(Th)));
        if (!(dp.inf() > 0) || !(rho.inf() > 0) || !finite(rho)) {
            why = "handle " + std::to_string(first + k + 1) + ": speed ratio not certainly positive";
            return false;
        }
        r = r * rho;
        if (!finite(r)) { why = "handle " + std::to_string(first + k + 1) + ": speed ratio not finite"; return false; }
        R[(size_t)k + 1] = out(r);
    }
    return true;
}
}  // namespace

Iv iv_of(const arb_t b) { return Iv{ball_lo(b), ball_hi(b)}; }

void ball_of(arb_t out, const Iv &v, slong prec)
{
    arf_t a, c;
    arf_init(a);
    arf_init(c);
    arf_set_d(a, v.lo);
    arf_set_d(c, v.hi);
    arb_set_interval_arf(out, a, c, prec);
    arf_clear(a);
    arf_clear(c);
}

bool chain_handles(const Model &m, double lo, double hi, const double *hints, int upto, std::vector<Iv> &theta,
                   std::vector<Iv> &x, std::vector<Iv> &y, std::string &why, std::vector<Iv> *R)
{
    if (!m.ok) { why = "the model has no double level"; return false; }
    if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) { why = "no box"; return false; }
    consts();
    if (flushing(why)) return false;
    int n = (upto >= 0 && upto < m.N ? upto : m.N) + 1;
    Guard guard;
    Scope sc(m);
    Chain ch;
    if (!chain(sc.fm, lo, hi, hints, n, ch, why)) return false;
    theta.resize(n);
    x.resize(n);
    y.resize(n);
    for (int k = 0; k < n; ++k) { theta[k] = out(ch.th[k]); x[k] = out(ch.x[k]); y[k] = out(ch.y[k]); }
    if (R && upto >= 0 && upto < m.N) { why = "speed ratios of the whole chain only"; return false; }
    return !R || ratios_of(ch, 0, n, Iv{1.0, 1.0}, *R, why);
}

bool chain_corners(const Model &m, double lo, double hi, const double *hints, int upto, std::vector<CornerIv> &civ,
                   std::vector<CornerMV> &mv, std::string &why, int first, std::vector<Iv> *theta)
{
    if (!m.ok) { why = "the model has no double level"; return false; }
    if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) { why = "no box"; return false; }
    if (first < 0 || first >= m.N) { why = "no bench to start from"; return false; }
    consts();
    if (flushing(why)) return false;
    const int left = m.N - first, benches = upto >= 0 && upto < left ? upto : left;
    civ.resize(benches);
    mv.assign(benches, CornerMV());
    Guard guard;
    Scope sc(m);
    sc.fm.first = first;
    const FModel &fm = sc.fm;
    Chain ch;
    if (!chain(fm, lo, hi, hints, benches + 1, ch, why)) return false;
    for (int k = 0; k < benches; ++k) {
        I cx[4], cy[4];
        corners_from(fm, k, ch.x[k], ch.y[k], ch.x[k + 1], ch.y[k + 1], cx, cy);
        if (ch.form[k] && !is_point(ch.th[k])) {
            // the mean-value form over theta_k (ball.cpp's ball_corners)
            I bx, by, dfx, dfy, dbx, dby;
            const I &fx = ch.pcx[k], &fy = ch.pcy[k];  // P(tc_k)
            point(fm, ch.phic[k], bx, by);
            ch.dpoint(fm, k, dfx, dfy);
            ch.dpoint(fm, k + 1, dbx, dby);
            dbx = dbx * ch.dphi[k];
            dby = dby * ch.dphi[k];
            I dev = ch.th[k] - ch.tc[k];
            I c0x[4], c0y[4], c1x[4], c1y[4];
            corners_from(fm, k, fx, fy, bx, by, c0x, c0y);
            corners_from(fm, k, dfx, dfy, dbx, dby, c1x, c1y);
            CornerMV &f = mv[k];
            f.r = std::max(-dev.inf(), dev.sup());
            bool ok = std::isfinite(f.r);
            for (int i = 0; i < 4; ++i) {
                f.x0[i] = c0x[i].inf(); f.x1[i] = c0x[i].sup();
                f.y0[i] = c0y[i].inf(); f.y1[i] = c0y[i].sup();
                f.dx0[i] = c1x[i].inf(); f.dx1[i] = c1x[i].sup();
                f.dy0[i] = c1y[i].inf(); f.dy1[i] = c1y[i].sup();
                ok = ok && finite(c0x[i]) && finite(c0y[i]) && finite(c1x[i]) && finite(c1y[i]);
                if (ok && (!meet(cx[i], c0x[i] + c1x[i] * dev) || !meet(cy[i], c0y[i] + c1y[i] * dev))) {
                    why = "bench " + std::to_string(k) + ": two enclosures of a corner are disjoint";
                    return false;
                }
            }
            f.ok = ok;
        }
        for (int i = 0; i < 4; ++i) {
            if (!finite(cx[i]) || !finite(cy[i])) { why = "bench " + std::to_string(k) + ": corner not finite"; return false; }
            civ[k].x0[i] = cx[i].inf(); civ[k].x1[i] = cx[i].sup();
            civ[k].y0[i] = cy[i].inf(); civ[k].y1[i] = cy[i].sup();
        }
    }
    if (theta) {
        theta->resize((size_t)benches + 1);
        for (int k = 0; k <= benches; ++k) (*theta)[k] = out(ch.th[k]);
    }
    return true;
}

double front_radius(const CornerIv &f0, const CornerIv &f1)
{
    consts();
    std::string why;
    if (flushing(why)) return INFINITY;
    Guard guard;
    double rho = 0;
    for (const CornerIv *f : {&f0, &f1})
        for (int i = 0; i < 4; ++i) {
            if (!std::isfinite(f->x0[i]) || !std::isfinite(f->x1[i]) || !std::isfinite(f->y0[i]) || !std::isfinite(f->y1[i]) ||
                !(f->x0[i] <= f->x1[i]) || !(f->y0[i] <= f->y1[i]))
                return INFINITY;
            const I r = CGAL::sqrt(CGAL::square(I(f->x0[i], f->x1[i])) + CGAL::square(I(f->y0[i], f->y1[i])));
            if (!finite(r)) return INFINITY;
            rho = std::max(rho, r.sup());
        }
    return rho;
}

bool beyond_front(const Model &m, double rho, Iv thJ, int J)
{
    if (!m.ok || J < 2 || !std::isfinite(thJ.lo) || !std::isfinite(thJ.hi) || !(thJ.lo <= thJ.hi) || !std::isfinite(rho) ||
        !(rho >= 0))
        return false;
    if (J >= m.N) return true;  // no bench from J on
    consts();
    std::string why;
    if (flushing(why)) return false;
    Guard guard;
    const I R = iv(m.b) * I(thJ.lo, thJ.hi), R2 = CGAL::square(R), inset = iv(m.inset);
    if (!(R.inf() > 0)) return false;
    std::vector<char> seen(m.d.size(), 0);
    for (int j = J; j < m.N; ++j) {
        const int c = m.cls[j];
        if (c < 0 || c >= (int)m.d.size()) return false;
        if (seen[c]) continue;
        seen[c] = 1;
        const I d = iv(m.d[c]), hw = iv(m.halfw[c]);
        const I h2 = R2 - CGAL::square(d) / 4;
        if (!(h2.inf() > 0)) return false;
        const I gap = CGAL::sqrt(h2) - CGAL::sqrt(CGAL::square(inset) + CGAL::square(hw)) - I(rho);
        if (!finite(gap) || !(gap.inf() > 0)) return false;
    }
    return true;
}

bool chain_ratios(const Model &m, double lo, double hi, const double *hints, int first, Iv R0, std::vector<Iv> &R,
                  std::string &why)
{
    if (!m.ok) { why = "the model has no double level"; return false; }
    if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi) || !(R0.lo <= R0.hi) || !std::isfinite(R0.lo) ||
        !std::isfinite(R0.hi)) { why = "no box"; return false; }
    if (first < 0 || first >= m.N) { why = "no bench to start from"; return false; }
    consts();
    if (flushing(why)) return false;
    const int n = m.N - first + 1;
    Guard guard;
    Scope sc(m);
    sc.fm.first = first;
    const FModel &fm = sc.fm;
    Chain ch;
    return chain(fm, lo, hi, hints, n, ch, why) && ratios_of(ch, first, n, R0, R, why);
}

bool pitch_forms(const Model &mc, const Model &mb, Iv pitch, Iv theta0, const double *hints, int n_benches,
                 const int *benches, PitchFormIv *out, std::string &why)
{
    if (!mc.ok || !mb.ok || mc.N != mb.N) { why = "the model has no double level"; return false; }
    if (!(theta0.lo <= theta0.hi) || !std::isfinite(theta0.lo) || !std::isfinite(theta0.hi) || !(pitch.lo > 0) ||
        !(pitch.lo <= pitch.hi) || !std::isfinite(pitch.hi)) { why = "no box"; return false; }
    int K = 0;
    for (int i = 0; i < n_benches; ++i) {
        if (benches[i] < 0 || benches[i] >= mb.N) { why = "no such bench"; return false; }
        K = std::max(K, benches[i] + 1);
    }
    const Consts &KC = consts();
    if (flushing(why)) return false;
    Guard guard;
    Scope sc(mc), sb(mb);
    Chain cc, cb;
    if (!chain(sc.fm, theta0.lo, theta0.hi, hints, K + 1, cc, why) || !chain(sb.fm, theta0.lo, theta0.hi, hints, K + 1, cb, why))
        return false;
    // pitch_jet.cpp's recurrence: theta_0' = 0,
    // theta_{j+1}' = theta_j' (1 - g_theta / g_delta) + D2' / g_delta, D2' = -2 D2 / p
    const I P(pitch.lo, pitch.hi), inv2pi = I(1) / (2 * I(KC.pilo, KC.pihi));
    std::vector<I> dth((size_t)K + 1, I(0));
    for (int j = 0; j < K; ++j) {
        const I &Th = cb.th[j], &X = cb.delta[j];
        LinkTrig t = trig(X);
        I gd = g_delta(Th, X, t);
        if (!(gd.inf() > 0)) { why = "g_delta not proven positive over the pitch box"; return false; }
        dth[(size_t)j + 1] = dth[j] * (1 - g_th(Th, X, t) / gd) + (-2 * sb.fm.D2(j) / P) / gd;
    }
    // P_j' = theta_j (cos, sin) / (2 pi) + P'(Theta_j) theta_j'
    std::vector<I> dx((size_t)K + 1), dy((size_t)K + 1);
    for (int j = 0; j <= K; ++j) {
        I px, py;
        cb.dpoint(sb.fm, j, px, py);
        dx[j] = cb.th[j] * cb.cs[j] * inv2pi + px * dth[j];
        dy[j] = cb.th[j] * cb.sn[j] * inv2pi + py * dth[j];
    }
    for (int q = 0; q < n_benches; ++q) {
        const int b = benches[q];
        I c0x[4], c0y[4], c1x[4], c1y[4];
        corners_from(sc.fm, b, cc.x[b], cc.y[b], cc.x[b + 1], cc.y[b + 1], c0x, c0y);
        corners_from(sb.fm, b, dx[b], dy[b], dx[b + 1], dy[b + 1], c1x, c1y);
        for (int i = 0; i < 4; ++i) {
            if (!finite(c0x[i]) || !finite(c0y[i]) || !finite(c1x[i]) || !finite(c1y[i])) {
                why = "bench " + std::to_string(b) + ": a pitch form is not finite";
                return false;
            }
            out[q].c0x[i] = fast::out(c0x[i]);
            out[q].c0y[i] = fast::out(c0y[i]);
            out[q].c1x[i] = fast::out(c1x[i]);
            out[q].c1y[i] = fast::out(c1y[i]);
        }
    }
    return true;
}

void sin_cos(double lo, double hi, Iv &s, Iv &c)
{
    consts();
    Guard guard;
    I S, C;
    sc(I(lo, hi), S, C);
    s = out(S);
    c = out(C);
}

bool link_delta(const Model &m, Iv Th, Iv D2, double hint, Iv &X, std::string &why)
{
    if (!m.ok) { why = "the model has no double level"; return false; }
    consts();
    if (flushing(why)) return false;
    Guard guard;
    Scope sc(m);
    I x;
    if (!link_root(sc.fm, iv(Th), iv(D2), hint, x, why)) return false;
    X = out(x);
    return true;
}

}  // namespace fast
}  // namespace dv
