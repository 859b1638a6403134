// ball.cpp - Arb enclosures (see ball.h). Soundness notes are next to each step.
#include "ball.h"
#include <map>
#include "boxes.h"
#include <cmath>
#include <functional>
#include <cstring>

namespace dv {

namespace {
// an end of a ball as a double rounded outward
double ball_end(const arb_t x, bool upper)
{
    arf_t t;
    arf_init(t);
    if (upper) arb_get_ubound_arf(t, x, 53);
    else arb_get_lbound_arf(t, x, 53);
    double d = arf_get_d(t, upper ? ARF_RND_CEIL : ARF_RND_FLOOR);
    arf_clear(t);
    return d;
}
}  // namespace

double ball_lo(const arb_t x) { return ball_end(x, false); }
double ball_hi(const arb_t x) { return ball_end(x, true); }

double ball_mid(const arb_t x) { return arf_get_d(arb_midref(x), ARF_RND_NEAR); }

bool meet(arb_t x, const arb_t y, slong prec)
{
    if (arf_is_finite(arb_midref(x)) && arf_is_finite(arb_midref(y)) && mag_is_finite(arb_radref(x)) &&
        mag_is_finite(arb_radref(y))) {
        // d >= |mid x - mid y|: the difference rounded away from zero, then a mag upper bound
        arf_t t;
        mag_t d;
        arf_init(t);
        mag_init(d);
        arf_sub(t, arb_midref(x), arb_midref(y), MAG_BITS, ARF_RND_UP);
        arf_get_mag(d, t);
        arf_clear(t);
        bool y_small = mag_cmp(arb_radref(y), arb_radref(x)) < 0;
        mag_add(d, d, y_small ? arb_radref(y) : arb_radref(x));  // rounded up
        bool inside = mag_cmp(d, y_small ? arb_radref(x) : arb_radref(y)) <= 0;
        mag_clear(d);
        if (inside) {
            if (y_small) arb_set(x, y);
            return true;
        }
    }
    arb_t in;
    arb_init(in);
    bool ok = arb_intersection(in, x, y, prec) != 0;
    if (ok) arb_swap(x, in);
    arb_clear(in);
    return ok;
}

std::string ball_str(const arb_t x, slong digits)
{
    char *s = arb_get_str(x, digits, 0);
    std::string r(s);
    flint_free(s);
    return r;
}

bool ball_model_init(BallModel &m, const dragon_case_t &c, slong prec, std::string &why, const char *plo,
                     const char *phi)
{
    m.prec = prec;
    m.N = c.model.benches;
    m.dbl = c.model;
    const dragon_model_text_t &t = c.model_text;
    if (!ball_from_decimal(m.v.v, t.head_speed.text, prec) || !ball_from_decimal(m.inset.v, t.handle_inset.text, prec)) {
        why = "a model value is not a decimal number";
        return false;
    }
    if (plo && phi) {
        Ball a, b;
        if (!ball_from_decimal(a.v, plo, prec) || !ball_from_decimal(b.v, phi, prec)) {
            why = "pitch interval is not decimal";
            return false;
        }
        arb_union(m.pitch.v, a.v, b.v, prec);
        m.dbl.pitch = 0.5 * (std::strtod(plo, nullptr) + std::strtod(phi, nullptr));
    } else if (!ball_from_decimal(m.pitch.v, t.pitch.text, prec)) {
        why = "pitch is not a decimal number";
        return false;
    }
    arb_const_pi(m.pi.v, prec);
    arb_div(m.b.v, m.pitch.v, m.pi.v, prec);
    arb_mul_2exp_si(m.b.v, m.b.v, -1);
    // the benches' classes: bench k's length text (lengths[k], else head / body / tail)
    // and width text (widths[k], else width), from the case's exact decimals
    Ball two_e;
    arb_mul_2exp_si(two_e.v, m.inset.v, 1);
    std::map<std::pair<std::string, std::string>, int> keys;
    m.cls.assign(m.N, 0);
    m.dc.clear();
    m.D2c.clear();
    m.halfwc.clear();
    for (int k = 0; k < m.N; ++k) {
        const char *L = t.lengths ? t.lengths[k].text : k == 0 ? t.head_length.text
                                                     : k == m.N - 1 ? t.tail_length.text : t.body_length.text;
        const char *W = t.widths ? t.widths[k].text : t.width.text;
        std::pair<std::string, std::string> key(L, W);
        auto it = keys.find(key);
        int j = it == keys.end() ? (int)m.dc.size() : it->second;
        if (it == keys.end()) {
            Ball len, w, d, hw;
            if (!ball_from_decimal(len.v, L, prec) || !ball_from_decimal(w.v, W, prec)) {
                why = "bench " + std::to_string(k) + "'s length or width is not a decimal number";
                return false;
            }
            arb_sub(d.v, len.v, two_e.v, prec);
            arb_mul_2exp_si(hw.v, w.v, -1);
            keys.emplace(key, j);
            m.dc.push_back(d);
            m.halfwc.push_back(hw);
            m.D2c.push_back(Ball());
        }
        m.cls[k] = j;
    }
    for (size_t j = 0; j < m.dc.size(); ++j) {
        arb_div(m.D2c[j].v, m.dc[j].v, m.b.v, prec);
        arb_sqr(m.D2c[j].v, m.D2c[j].v, prec);
    }
    arb_mul_si(m.theta0.v, m.pi.v, 2 * c.model.start_turn, prec);
    return true;
}

void ball_model_set_pitch(BallModel &bm, const arb_t p)
{
    slong prec = bm.prec;
    arb_set(bm.pitch.v, p);
    arb_div(bm.b.v, bm.pitch.v, bm.pi.v, prec);
    arb_mul_2exp_si(bm.b.v, bm.b.v, -1);
    for (size_t j = 0; j < bm.dc.size(); ++j) {
        arb_div(bm.D2c[j].v, bm.dc[j].v, bm.b.v, prec);
        arb_sqr(bm.D2c[j].v, bm.D2c[j].v, prec);
    }
    bm.dbl.pitch = ball_mid(p);
}

namespace detail {

// S(theta) = b/2 (theta sqrt(1+theta^2) + asinh theta)
void arclength(arb_t out, const arb_t b, const arb_t th, slong prec)
{
    Ball q, a;
    arb_sqr(q.v, th, prec);
    arb_add_ui(q.v, q.v, 1, prec);
    arb_sqrt(q.v, q.v, prec);
    arb_mul(q.v, q.v, th, prec);
    arb_asinh(a.v, th, prec);
    arb_add(q.v, q.v, a.v, prec);
    arb_mul(q.v, q.v, b, prec);
    arb_mul_2exp_si(out, q.v, -1);
}

namespace {
// the radius is within 2^-(prec - 8) of |mid|: a further step cannot shrink it
// much, so stopping here only saves the step (the enclosure is proven already)
bool at_precision(const arb_t X, slong prec)
{
    mag_t a;
    mag_init(a);
    arf_get_mag(a, arb_midref(X));
    mag_mul_2exp_si(a, a, -(prec - 8));
    bool r = mag_cmp(arb_radref(X), a) <= 0;
    mag_clear(a);
    return r;
}
}  // namespace

// Interval Newton with epsilon-inflation. F(out, m) encloses F at the exact point
// m for every parameter in the boxes; dF(out, X) encloses F' over X (and the
// boxes). On success X holds N(X) with N(X) inside the previous X: by the mean
// value theorem every root of F in X lies in N(X), and since 0 is not in F'(X)
// F is strictly monotone on X, while N(X) subset of X gives existence (Brouwer).
// The later iterations X <- N(X) intersect X keep the root.
bool interval_newton(const std::function<void(arb_t, const arb_t)> &F, const std::function<void(arb_t, const arb_t)> &dF,
                     double x0, double h0, arb_t X, slong prec, std::string &why, int tries)
{
    Ball m, fm, dfx, N, tmp;
    arb_set_d(X, x0);
    mag_set_d(arb_radref(X), h0);
    bool ok = false;
    for (int it = 0; it < 60 && (ok || it < tries); ++it) {
        arb_get_mid_arb(m.v, X);
        F(fm.v, m.v);
        dF(dfx.v, X);
        if (arb_contains_zero(dfx.v)) {
            why = "derivative enclosure contains zero";
            if (ok) return true;
            mag_mul_2exp_si(arb_radref(X), arb_radref(X), -1);
            continue;
        }
        arb_div(tmp.v, fm.v, dfx.v, prec);
        arb_sub(N.v, m.v, tmp.v, prec);
        if (!arb_is_finite(N.v)) { why = "Newton step not finite"; return false; }
        if (arb_contains(X, N.v)) {
            if (ok) {
                // already proven; stop when no longer shrinking
                if (mag_cmp(arb_radref(N.v), arb_radref(X)) >= 0) return true;
                mag_t r;
                mag_init(r);
                mag_mul_2exp_si(r, arb_radref(X), -1);
                bool slow = mag_cmp(arb_radref(N.v), r) > 0;
                mag_clear(r);
                arb_set(X, N.v);
                if (slow || at_precision(X, prec)) return true;  // no longer halving: the parameters' width dominates
            } else {
                ok = true;
                arb_set(X, N.v);
                if (at_precision(X, prec)) return true;  // a point problem solved to the working precision
            }
        } else if (ok) {
            // both hold the root: they meet (if not, trust neither)
            if (!meet(X, N.v, prec)) { why = "Newton step disjoint from its box"; return false; }
            return true;
        } else {
            // inflate: hull of X and N, doubled
            arb_union(tmp.v, X, N.v, prec);
            arb_set(X, tmp.v);
            mag_mul_2exp_si(arb_radref(X), arb_radref(X), 1);
        }
    }
    if (!ok) why = "interval Newton did not contract";
    return ok;
}

// The link function and its partial derivatives; th may be a ball.
// g = delta^2 + 4 th (th+delta) s^2 - D2, s = sin(delta/2)
void link_g(arb_t out, const arb_t th, const arb_t delta, const arb_t D2, slong prec)
{
    Ball h, s, a, bb;
    arb_mul_2exp_si(h.v, delta, -1);
    arb_sin(s.v, h.v, prec);
    arb_sqr(s.v, s.v, prec);
    arb_add(a.v, th, delta, prec);
    arb_mul(a.v, a.v, th, prec);
    arb_mul(a.v, a.v, s.v, prec);
    arb_mul_2exp_si(a.v, a.v, 2);
    arb_sqr(bb.v, delta, prec);
    arb_add(a.v, a.v, bb.v, prec);
    arb_sub(out, a.v, D2, prec);
}
// dg/dtheta = 4 (2 th + delta) s^2
void link_g_th(arb_t out, const arb_t th, const arb_t delta, slong prec)
{
    Ball h, s, a;
    arb_mul_2exp_si(h.v, delta, -1);
    arb_sin(s.v, h.v, prec);
    arb_sqr(s.v, s.v, prec);
    arb_mul_2exp_si(a.v, th, 1);
    arb_add(a.v, a.v, delta, prec);
    arb_mul(a.v, a.v, s.v, prec);
    arb_mul_2exp_si(out, a.v, 2);
}
// dg/ddelta = 2 delta + 4 th s^2 + 2 th (th+delta) sin(delta)
void link_g_delta(arb_t out, const arb_t th, const arb_t delta, slong prec)
{
    Ball h, s, a, c, sd;
    arb_mul_2exp_si(h.v, delta, -1);
    arb_sin(s.v, h.v, prec);
    arb_sqr(s.v, s.v, prec);
    arb_mul(a.v, th, s.v, prec);
    arb_mul_2exp_si(a.v, a.v, 2);
    arb_sin(sd.v, delta, prec);
    arb_add(c.v, th, delta, prec);
    arb_mul(c.v, c.v, th, prec);
    arb_mul(c.v, c.v, sd.v, prec);
    arb_mul_2exp_si(c.v, c.v, 1);
    arb_add(a.v, a.v, c.v, prec);
    arb_mul_2exp_si(c.v, delta, 1);
    arb_add(out, a.v, c.v, prec);
}

void spiral_point(arb_t x, arb_t y, const arb_t b, const arb_t th, slong prec)
{
    Ball s, c, r;
    arb_sin_cos(s.v, c.v, th, prec);
    arb_mul(r.v, b, th, prec);
    arb_mul(x, r.v, c.v, prec);
    arb_mul(y, r.v, s.v, prec);
}

void spiral_dpoint(arb_t dx, arb_t dy, const arb_t b, const arb_t th, slong prec)
{
    Ball s, c, t;
    arb_sin_cos(s.v, c.v, th, prec);
    arb_mul(t.v, th, s.v, prec);
    arb_sub(dx, c.v, t.v, prec);
    arb_mul(dx, dx, b, prec);
    arb_mul(t.v, th, c.v, prec);
    arb_add(dy, s.v, t.v, prec);
    arb_mul(dy, dy, b, prec);
}

// The spiral link's root delta for every theta in the ball Th: parametric interval
// Newton on the centred form g(c; delta) + g_theta(Th, delta) (Th - c) (mean value
// theorem in theta), then the first-root argument: g(.; theta) is strictly
// increasing on [0, pi] (delta^2 strictly, 4 theta (theta+delta) sin^2(delta/2)
// non-decreasing there), so a root proven inside (0, pi) is the only one in
// (0, pi] and hence the first behind.
bool spiral_link_delta(const arb_t Th, const arb_t D2, const arb_t pi, double hint, arb_t X, slong prec, std::string &why)
{
    // g_delta > 0 on (0, pi] (the first-root argument below) needs theta (theta + delta) >= 0
    if (!arb_is_nonnegative(Th)) { why = "the handle's angle is not certainly non-negative"; return false; }
    Ball c, dev, gc, gth;
    arb_get_mid_arb(c.v, Th);
    arb_sub(dev.v, Th, c.v, prec);
    auto F = [&](arb_t o, const arb_t x) {
        link_g(gc.v, c.v, x, D2, prec);
        link_g_th(gth.v, Th, x, prec);
        arb_mul(gth.v, gth.v, dev.v, prec);
        arb_add(o, gc.v, gth.v, prec);
    };
    auto dF = [&](arb_t o, const arb_t Xb) { link_g_delta(o, Th, Xb, prec); };
    // the first box: delta moves with theta by about |delta'| = g_th / g_delta (at the
    // hint, in doubles: only where Newton starts, never part of the proof)
    const double t = ball_mid(Th), sh = std::sin(0.5 * hint), s2 = sh * sh;
    double slope = 4 * (2 * t + hint) * s2 / (2 * hint + 4 * t * s2 + 2 * t * (t + hint) * std::sin(hint));
    if (!std::isfinite(slope)) slope = 2;
    double h0 = 1e-10 + (0.25 + 2 * std::fabs(slope)) * (ball_hi(Th) - ball_lo(Th));  // was 4 x the width of Th
    if (!interval_newton(F, dF, hint, h0, X, prec, why)) return false;
    if (!arb_is_positive(X) || !arb_lt(X, pi)) {
        why = "root not certainly in (0, pi): cannot prove it is the first root behind";
        return false;
    }
    return true;
}

// theta with S(theta) = U for every U in the ball, by interval Newton on the
// strictly increasing S (S' = b sqrt(1 + theta^2) > 0), from hint +- h0.
bool theta_of_arclength(const arb_t b, const arb_t U, double hint, double h0, arb_t out, slong prec, std::string &why,
                        int tries)
{
    auto F = [&](arb_t o, const arb_t x) {
        arclength(o, b, x, prec);
        arb_sub(o, o, U, prec);
    };
    auto dF = [&](arb_t o, const arb_t X) {
        Ball q;
        arb_sqr(q.v, X, prec);
        arb_add_ui(q.v, q.v, 1, prec);
        arb_sqrt(q.v, q.v, prec);
        arb_mul(o, q.v, b, prec);
    };
    return interval_newton(F, dF, hint, h0, out, prec, why, tries);
}

}  // namespace detail
using namespace detail;

bool ball_head_theta(const BallModel &m, const arb_t t, double hint, arb_t out, std::string &why)
{
    slong prec = m.prec;
    Ball target, s0, vt;
    arclength(s0.v, m.b.v, m.theta0.v, prec);
    arb_mul(vt.v, m.v.v, t, prec);
    arb_sub(target.v, s0.v, vt.v, prec);
    if (!arb_is_positive(target.v)) {
        why = "the head is not certainly on the spiral at this time (past the centre)";
        return false;
    }
    double h0 = 1e-9 * (1.0 + std::fabs(hint)) + 2.0 * (ball_hi(t) - ball_lo(t)) / std::fmax(1e-3, ball_mid(m.b.v) * std::fabs(hint));
    if (!theta_of_arclength(m.b.v, target.v, hint, h0, out, prec, why)) {
        why = "head angle: " + why;
        return false;
    }
    if (!arb_is_positive(out)) { why = "head angle not certainly positive"; return false; }
    return true;
}

bool ball_chain(const BallModel &m, const arb_t theta0, const double *hints, BallState &st, std::string &why,
                const arb_t thetadot0, int upto)
{
    slong prec = m.prec;
    int n = (upto >= 0 && upto < m.N ? upto : m.N) + 1;
    st.theta.assign(n, Ball());
    st.x.assign(n, Ball());
    st.y.assign(n, Ball());
    st.tc.assign(n - 1, Ball());
    st.phic.assign(n - 1, Ball());
    st.dphi.assign(n - 1, Ball());
    st.delta.assign(n - 1, Ball());
    arb_set(st.theta[0].v, theta0);
    Ball c, dev, X, gc, gth, tmp;
    for (int k = 0; k + 1 < n; ++k) {
        const arb_struct *Th = st.theta[k].v;
        const arb_struct *D2 = m.D2(k);
        arb_get_mid_arb(c.v, Th);
        arb_sub(dev.v, Th, c.v, prec);  // Theta - c, a ball around 0
        if (!spiral_link_delta(Th, D2, m.pi.v, hints[k + 1] - hints[k], X.v, prec, why)) {
            why = "handle " + std::to_string(k + 1) + ": " + why;
            return false;
        }
        arb_add(st.theta[k + 1].v, Th, X.v, prec);  // direct enclosure
        arb_set(st.delta[k].v, X.v);
        arb_set(st.tc[k].v, c.v);
        // unusable until proven below: ball_corners then uses the direct enclosure only
        arb_indeterminate(st.phic[k].v);
        arb_indeterminate(st.dphi[k].v);
        if (mag_is_zero(arb_radref(dev.v))) {
            arb_set(st.phic[k].v, st.theta[k + 1].v);
            arb_one(st.dphi[k].v);
            continue;
        }
        // The root at the exact centre c: c lies in Th, so X (which holds delta(t)
        // for every t in Th) holds delta(c). Two interval Newton steps from X,
        // N(Y) = y - g(c, y) / g_delta(c, Y) with y = mid(Y), keep it: delta(c) =
        // y - g(c, y) / g_delta(c, xi) for some xi in Y (mean value theorem), so
        // delta(c) lies in N(Y) ∩ Y. No existence proof is needed -- delta(c) is
        // already known to be in X -- and the result lies in X (up to outward rounding).
        Ball Xc, gd, mv, inter, y, gy, step;
        arb_set(Xc.v, X.v);
        bool ok_c = true;
        for (int it = 0; it < 2 && ok_c; ++it) {
            arb_get_mid_arb(y.v, Xc.v);
            link_g(gy.v, c.v, y.v, D2, prec);
            link_g_delta(gd.v, c.v, Xc.v, prec);
            if (arb_contains_zero(gd.v)) { ok_c = false; break; }
            arb_div(step.v, gy.v, gd.v, prec);
            arb_sub(step.v, y.v, step.v, prec);
            ok_c = meet(Xc.v, step.v, prec);
        }
        if (!ok_c || !arb_is_finite(Xc.v)) continue;  // then the direct enclosure only
        arb_add(st.phic[k].v, c.v, Xc.v, prec);
        link_g_th(gth.v, Th, X.v, prec);
        link_g_delta(gd.v, Th, X.v, prec);
        arb_div(tmp.v, gth.v, gd.v, prec);
        arb_sub_ui(tmp.v, tmp.v, 1, prec);
        arb_neg(st.dphi[k].v, tmp.v);  // phi' = 1 - g_theta / g_delta over the box
        arb_mul(mv.v, st.dphi[k].v, dev.v, prec);
        arb_add(mv.v, mv.v, st.phic[k].v, prec);
        meet(st.theta[k + 1].v, mv.v, prec);
    }
    for (int k = 0; k < n; ++k) {
        spiral_point(st.x[k].v, st.y[k].v, m.b.v, st.theta[k].v, prec);
        if (mag_is_zero(arb_radref(st.theta[k].v))) continue;
        // mean-value form of the position in theta: P(c) + P'(Theta) (Theta - c)
        Ball cc, dv2, px, py, dx, dy, t1, t2;
        arb_get_mid_arb(cc.v, st.theta[k].v);
        arb_sub(dv2.v, st.theta[k].v, cc.v, prec);
        spiral_point(px.v, py.v, m.b.v, cc.v, prec);
        spiral_dpoint(dx.v, dy.v, m.b.v, st.theta[k].v, prec);
        arb_mul(t1.v, dx.v, dv2.v, prec);
        arb_add(t1.v, t1.v, px.v, prec);
        arb_mul(t2.v, dy.v, dv2.v, prec);
        arb_add(t2.v, t2.v, py.v, prec);
        meet(st.x[k].v, t1.v, prec);
        meet(st.y[k].v, t2.v, prec);
    }
    if (thetadot0) {
        st.thetadot.assign(n, Ball());
        st.speed.assign(n, Ball());
        arb_set(st.thetadot[0].v, thetadot0);
        std::vector<Ball> px(n), py(n);
        for (int k = 0; k < n; ++k) spiral_dpoint(px[k].v, py[k].v, m.b.v, st.theta[k].v, prec);
        Ball Dx, Dy, num, den, t2;
        for (int k = 0; k + 1 < n; ++k) {
            // rigid bench: D . (P'_{k+1} thd_{k+1} - P'_k thd_k) = 0
            arb_sub(Dx.v, st.x[k + 1].v, st.x[k].v, prec);
            arb_sub(Dy.v, st.y[k + 1].v, st.y[k].v, prec);
            arb_mul(num.v, Dx.v, px[k].v, prec);
            arb_addmul(num.v, Dy.v, py[k].v, prec);
            arb_mul(den.v, Dx.v, px[k + 1].v, prec);
            arb_addmul(den.v, Dy.v, py[k + 1].v, prec);
            if (!arb_is_positive(den.v)) { why = "speed relation: denominator not certainly positive"; return false; }
            arb_mul(t2.v, st.thetadot[k].v, num.v, prec);
            arb_div(st.thetadot[k + 1].v, t2.v, den.v, prec);
        }
        for (int k = 0; k < n; ++k) {
            arb_sqr(t2.v, st.theta[k].v, prec);
            arb_add_ui(t2.v, t2.v, 1, prec);
            arb_sqrt(t2.v, t2.v, prec);
            arb_mul(t2.v, t2.v, m.b.v, prec);
            arb_abs(tmp.v, st.thetadot[k].v);
            arb_mul(st.speed[k].v, t2.v, tmp.v, prec);
        }
    }
    return true;
}

namespace detail {
// Corners from the front and rear handle (F, B), or - with derivative inputs -
// the derivatives of the corners from those of F and B (the map is linear in
// (F, B) given u, and u = (B - F) / d is linear too).
void corners_from(const BallModel &m, int k, const arb_t Fx, const arb_t Fy, const arb_t Bx, const arb_t By, bool deriv,
                  arb_ptr cx[4], arb_ptr cy[4])
{
    slong prec = m.prec;
    const arb_struct *d = m.d(k);
    // true |B - F| = d exactly, so u = (B - F) / d; t = -u; l = (u_y, -u_x)
    Ball ux, uy, tx, ty, lx, ly, fx, fy, bx, by, a, w;
    arb_sub(ux.v, Bx, Fx, prec);
    arb_div(ux.v, ux.v, d, prec);
    arb_sub(uy.v, By, Fy, prec);
    arb_div(uy.v, uy.v, d, prec);
    arb_neg(tx.v, ux.v);
    arb_neg(ty.v, uy.v);
    arb_set(lx.v, uy.v);
    arb_neg(ly.v, ux.v);
    (void)deriv;  // the same linear formulas hold for derivatives
    // front end F + inset t, rear end B - inset t
    arb_set(fx.v, Fx);
    arb_addmul(fx.v, m.inset.v, tx.v, prec);
    arb_set(fy.v, Fy);
    arb_addmul(fy.v, m.inset.v, ty.v, prec);
    arb_set(bx.v, Bx);
    arb_submul(bx.v, m.inset.v, tx.v, prec);
    arb_set(by.v, By);
    arb_submul(by.v, m.inset.v, ty.v, prec);
    // FR = front - w l, FL = front + w l, RL = rear + w l, RR = rear - w l
    arb_mul(a.v, m.halfw(k), lx.v, prec);
    arb_mul(w.v, m.halfw(k), ly.v, prec);
    arb_sub(cx[DRAGON_FR], fx.v, a.v, prec);
    arb_sub(cy[DRAGON_FR], fy.v, w.v, prec);
    arb_add(cx[DRAGON_FL], fx.v, a.v, prec);
    arb_add(cy[DRAGON_FL], fy.v, w.v, prec);
    arb_add(cx[DRAGON_RL], bx.v, a.v, prec);
    arb_add(cy[DRAGON_RL], by.v, w.v, prec);
    arb_sub(cx[DRAGON_RR], bx.v, a.v, prec);
    arb_sub(cy[DRAGON_RR], by.v, w.v, prec);
}
}  // namespace detail

void ball_corners(const BallModel &m, const BallState &st, int k, arb_ptr cx[4], arb_ptr cy[4], CornerMV *form)
{
    if (form) form->ok = false;
    slong prec = m.prec;
    corners_from(m, k, st.x[k].v, st.y[k].v, st.x[k + 1].v, st.y[k + 1].v, false, cx, cy);
    if (st.dphi.empty() || mag_is_zero(arb_radref(st.theta[k].v)) || !arb_is_finite(st.dphi[k].v) ||
        !arb_is_finite(st.phic[k].v))
        return;
    // Mean-value form over the box theta_k in Theta: with F(theta) = P(theta),
    // B(theta) = P(phi(theta)), each corner is an affine function of (F, B), so
    // corner(theta) in corner(c) + corner'(Theta) (Theta - c), with
    // F' = P'(Theta_k) and B' = P'(Theta_{k+1}) phi'(Theta_k).
    Ball fx, fy, bx, by, dfx, dfy, dbx, dby, dev, t;
    spiral_point(fx.v, fy.v, m.b.v, st.tc[k].v, prec);
    spiral_point(bx.v, by.v, m.b.v, st.phic[k].v, prec);
    spiral_dpoint(dfx.v, dfy.v, m.b.v, st.theta[k].v, prec);
    spiral_dpoint(dbx.v, dby.v, m.b.v, st.theta[k + 1].v, prec);
    arb_mul(dbx.v, dbx.v, st.dphi[k].v, prec);
    arb_mul(dby.v, dby.v, st.dphi[k].v, prec);
    arb_sub(dev.v, st.theta[k].v, st.tc[k].v, prec);
    Ball c0x[4], c0y[4], c1x[4], c1y[4];
    arb_ptr p0x[4], p0y[4], p1x[4], p1y[4];
    for (int i = 0; i < 4; ++i) { p0x[i] = c0x[i].v; p0y[i] = c0y[i].v; p1x[i] = c1x[i].v; p1y[i] = c1y[i].v; }
    corners_from(m, k, fx.v, fy.v, bx.v, by.v, false, p0x, p0y);
    // derivatives: the corner map is affine in (F, B) with the inset / half-width
    // terms linear in u = (B - F)/d, so the derivative is the same map applied to
    // (F', B') without the constant part: corners_from(F', B') - corners_from(0, 0)
    // = corners_from(F', B') since corners_from(0,0) = 0.
    corners_from(m, k, dfx.v, dfy.v, dbx.v, dby.v, true, p1x, p1y);
    if (form) {
        arb_srcptr a[4], b[4], c[4], d[4];
        for (int i = 0; i < 4; ++i) { a[i] = p0x[i]; b[i] = p0y[i]; c[i] = p1x[i]; d[i] = p1y[i]; }
        corner_mv_set(*form, a, b, c, d, dev.v);
    }
    for (int i = 0; i < 4; ++i) {
        Ball mx, my, ix, iy;
        arb_mul(mx.v, c1x[i].v, dev.v, prec);
        arb_add(mx.v, mx.v, c0x[i].v, prec);
        arb_mul(my.v, c1y[i].v, dev.v, prec);
        arb_add(my.v, my.v, c0y[i].v, prec);
        meet(cx[i], mx.v, prec);
        meet(cy[i], my.v, prec);
    }
}

bool ball_head_at_time(const BallModel &m, const char *t_text, dragon_state_t *ds, arb_t th0, std::string &why)
{
    Ball t;
    if (!ball_from_decimal(t.v, t_text, m.prec)) { why = "time is not a decimal number"; return false; }
    dragon_status s = dragon_state_at_time(&m.dbl, std::strtod(t_text, nullptr), ds);
    if (s != DRAGON_OK) {
        why = std::string("the solver found no state to start from: ") + dragon_strerror(s);
        return false;
    }
    return ball_head_theta(m, t.v, ds->theta[0], th0, why);
}

bool ball_state_at_time(const BallModel &m, const char *t_text, BallState &st, std::string &why)
{
    Ball th0, thd0, q;
    dragon_state_t *ds = dragon_state_alloc(m.N);
    if (!ds) { why = "out of memory"; return false; }
    bool ok = ball_head_at_time(m, t_text, ds, th0.v, why);
    if (ok) {
        // thetadot0 = -v / (b sqrt(1 + theta0^2))
        arb_sqr(q.v, th0.v, m.prec);
        arb_add_ui(q.v, q.v, 1, m.prec);
        arb_sqrt(q.v, q.v, m.prec);
        arb_mul(q.v, q.v, m.b.v, m.prec);
        arb_div(thd0.v, m.v.v, q.v, m.prec);
        arb_neg(thd0.v, thd0.v);
        ok = ball_chain(m, th0.v, ds->theta, st, why, thd0.v);
    }
    dragon_state_free(ds);
    return ok;
}

}  // namespace dv
