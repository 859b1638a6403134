// path.cpp - paths as balls (see path.h). Soundness notes next to each step.
#include "path.h"
#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace dv {
using namespace detail;

namespace detail {
void hull(arb_t acc, const arb_t x, bool first, slong prec)
{
    if (first) arb_set(acc, x);
    else arb_union(acc, acc, x, prec);
}
}  // namespace detail

namespace {

void set2(Ball v[2], const arb_t x, const arb_t y)
{
    arb_set(v[0].v, x);
    arb_set(v[1].v, y);
}

// (cx, cy) := Rot(c, s) (x, y) for a rotation given by its cosine and sine balls
void rotate(arb_t ox, arb_t oy, const arb_t c, const arb_t s, const arb_t x, const arb_t y, slong prec)
{
    Ball a, b;
    arb_mul(a.v, c, x, prec);
    arb_submul(a.v, s, y, prec);
    arb_mul(b.v, s, x, prec);
    arb_addmul(b.v, c, y, prec);
    arb_swap(ox, a.v);
    arb_swap(oy, b.v);
}

// curvature magnitude of the spiral (2 + th^2) / (b (1 + th^2)^{3/2})
void spiral_kappa(arb_t out, const arb_t b, const arb_t th, slong prec)
{
    Ball w, n, d;
    arb_sqr(w.v, th, prec);
    arb_add_ui(n.v, w.v, 2, prec);
    arb_add_ui(w.v, w.v, 1, prec);
    arb_sqrt(d.v, w.v, prec);
    arb_mul(d.v, d.v, w.v, prec);
    arb_mul(d.v, d.v, b, prec);
    arb_div(out, n.v, d.v, prec);
}

// the raw spiral's point mirror b th (cos, sin) and its unit direction of travel
// dir mirror P'(th) / |P'(th)|, |P'| = b sqrt(1 + th^2)
void spiral_raw(const BallPiece &q, const arb_t th, Ball X[2], Ball T[2], slong prec)
{
    Ball dx, dy, n;
    spiral_point(X[0].v, X[1].v, q.b.v, th, prec);
    spiral_dpoint(dx.v, dy.v, q.b.v, th, prec);
    arb_sqr(n.v, th, prec);
    arb_add_ui(n.v, n.v, 1, prec);
    arb_sqrt(n.v, n.v, prec);
    arb_mul(n.v, n.v, q.b.v, prec);
    const int sd = q.dir * q.mirror;
    arb_div(T[0].v, dx.v, n.v, prec);
    arb_div(T[1].v, dy.v, n.v, prec);
    if (sd < 0) {
        arb_neg(T[0].v, T[0].v);
        arb_neg(T[1].v, T[1].v);
    }
    if (q.mirror < 0) {
        arb_neg(X[0].v, X[0].v);
        arb_neg(X[1].v, X[1].v);
    }
}

// theta with S(theta) = U (U a ball) by interval Newton on the increasing S
// tries: newton_tries of the arc length asked for (U itself is never exact: S_min is
// an enclosure)
bool spiral_theta(const BallPiece &q, const arb_t U, int tries, arb_t th, slong prec, std::string &why)
{
    double um = ball_mid(U), hint;
    if (dragon_spiral_theta_of_arclength(q.bd, um, &hint, nullptr) != DRAGON_OK) {
        why = "spiral angle: no double hint";
        return false;
    }
    double w = ball_hi(U) - ball_lo(U);
    double h0 = 1e-12 * (1 + hint) + 2.0 * w / (q.bd * std::sqrt(1 + hint * hint));
    // over a box of arc lengths, a failure fails the link or box that asked, which is
    // then split (BOX_NEWTON_TRIES); a point or a narrow ball keeps every try
    return theta_of_arclength(q.b.v, U, hint, h0, th, prec, why, tries);
}

void arc_pt(const BallPiece &q, int j, const arb_t s, PathPt &o, slong prec)
{
    Ball phi, sn, cs;
    arb_sub(phi.v, s, q.s0.v, prec);
    arb_div(phi.v, phi.v, q.r.v, prec);
    if (q.sg < 0) arb_neg(phi.v, phi.v);
    arb_sin_cos(sn.v, cs.v, phi.v, prec);
    rotate(o.x.v, o.y.v, cs.v, sn.v, q.e[0].v, q.e[1].v, prec);
    arb_add(o.x.v, o.x.v, q.C[0].v, prec);
    arb_add(o.y.v, o.y.v, q.C[1].v, prec);
    rotate(o.tx.v, o.ty.v, cs.v, sn.v, q.T0[0].v, q.T0[1].v, prec);
    arb_inv(o.kap.v, q.r.v, prec);
    if (q.sg < 0) arb_neg(o.kap.v, o.kap.v);
    arb_indeterminate(o.theta.v);
    o.piece = j;
}

void line_pt(const BallPiece &q, int j, const arb_t s, PathPt &o, slong prec)
{
    Ball u;
    arb_sub(u.v, s, q.s0.v, prec);
    arb_set(o.x.v, q.P0[0].v);
    arb_addmul(o.x.v, u.v, q.T0[0].v, prec);
    arb_set(o.y.v, q.P0[1].v);
    arb_addmul(o.y.v, u.v, q.T0[1].v, prec);
    arb_set(o.tx.v, q.T0[0].v);
    arb_set(o.ty.v, q.T0[1].v);
    arb_zero(o.kap.v);
    arb_indeterminate(o.theta.v);
    o.piece = j;
}

bool piece_eval(const BallPath &p, int j, const arb_t s, PathPt &o, std::string &why)
{
    const BallPiece &q = p.pc[j];
    slong prec = p.prec;
    switch (q.kind) {
    case DRAGON_LINE: line_pt(q, j, s, o, prec); return true;
    case DRAGON_ARC: arc_pt(q, j, s, o, prec); return true;
    default: {
        Ball u, th;
        arb_sub(u.v, s, q.s_min.v, prec);
        if (q.dir < 0) arb_neg(u.v, u.v);
        arb_add(u.v, u.v, q.S_min.v, prec);
        if (!spiral_theta(q, u.v, newton_tries(s), th.v, prec, why)) return false;
        spiral_pt(q, j, th.v, o, prec);
        return true;
    }
    }
}

// the lookup ends of a piece: s0 rounded down, s1 rounded up, as doubles
void piece_bounds(BallPiece &q, slong prec)
{
    arf_t a;
    arf_init(a);
    if (q.open0) q.lo = -INFINITY;
    else {
        arb_get_lbound_arf(a, q.s0.v, prec);
        q.lo = arf_get_d(a, ARF_RND_FLOOR);
    }
    if (q.open1) q.hi = INFINITY;
    else {
        arb_get_ubound_arf(a, q.s1.v, prec);
        q.hi = arf_get_d(a, ARF_RND_CEIL);
    }
    arf_clear(a);
}

}  // namespace

namespace detail {
void spiral_pt(const BallPiece &q, int j, const arb_t th, PathPt &o, slong prec)
{
    Ball X[2], T[2];
    spiral_raw(q, th, X, T, prec);
    rotate(o.x.v, o.y.v, q.rot[0].v, q.rot[1].v, X[0].v, X[1].v, prec);
    arb_add(o.x.v, o.x.v, q.off[0].v, prec);
    arb_add(o.y.v, o.y.v, q.off[1].v, prec);
    rotate(o.tx.v, o.ty.v, q.rot[0].v, q.rot[1].v, T[0].v, T[1].v, prec);
    spiral_kappa(o.kap.v, q.b.v, th, prec);
    if (q.dir < 0) arb_neg(o.kap.v, o.kap.v);  // inward: clockwise
    arb_set(o.theta.v, th);
    o.piece = j;
}

void spiral_s_of_theta(const BallPiece &q, const arb_t th, arb_t s, slong prec)
{
    Ball S;
    arclength(S.v, q.b.v, th, prec);
    arb_sub(S.v, S.v, q.S_min.v, prec);
    if (q.dir < 0) arb_neg(S.v, S.v);
    arb_add(s, S.v, q.s_min.v, prec);
}

void spiral_dtheta_ds(const BallPiece &q, const arb_t th, arb_t out, slong prec)
{
    Ball w;
    arb_sqr(w.v, th, prec);
    arb_add_ui(w.v, w.v, 1, prec);
    arb_sqrt(w.v, w.v, prec);
    arb_mul(w.v, w.v, q.b.v, prec);
    arb_inv(out, w.v, prec);
    if (q.dir < 0) arb_neg(out, out);
}
}  // namespace detail

bool ball_path_init(BallPath &p, const char *pitch, const char *radius, const char *ratio, slong prec, std::string &why)
{
    p.prec = prec;
    p.uturn = true;
    Ball pitchb;
    if (!ball_from_decimal(pitchb.v, pitch, prec) || !ball_from_decimal(p.R.v, radius, prec) ||
        !ball_from_decimal(p.ratio.v, ratio, prec)) {
        why = "the U-turn's pitch, radius or ratio is not a decimal number";
        return false;
    }
    if (dragon_uturn_init(std::strtod(pitch, nullptr), std::strtod(radius, nullptr), std::strtod(ratio, nullptr), &p.dbl) !=
        DRAGON_OK) {
        why = "the U-turn cannot be built for these values";
        return false;
    }
    p.dpath = dragon_uturn_path(&p.dbl);
    arb_const_pi(p.pi.v, prec);
    arb_div(p.b.v, pitchb.v, p.pi.v, prec);
    arb_mul_2exp_si(p.b.v, p.b.v, -1);
    arb_div(p.theta_a.v, p.R.v, p.b.v, prec);
    arclength(p.s_a.v, p.b.v, p.theta_a.v, prec);
    Ball x, y, dx, dy, n, q, sum;
    spiral_point(x.v, y.v, p.b.v, p.theta_a.v, prec);
    set2(p.A, x.v, y.v);
    spiral_dpoint(dx.v, dy.v, p.b.v, p.theta_a.v, prec);
    // |P'| = b sqrt(1 + theta^2); T = -P' / |P'| (inward), N = (T_y, -T_x) (right of T,
    // the centre's side: A x P' = b^2 theta^2 > 0)
    arb_sqr(q.v, p.theta_a.v, prec);
    arb_add_ui(q.v, q.v, 1, prec);
    arb_sqrt(q.v, q.v, prec);
    arb_mul(n.v, q.v, p.b.v, prec);
    arb_div(p.T[0].v, dx.v, n.v, prec);
    arb_neg(p.T[0].v, p.T[0].v);
    arb_div(p.T[1].v, dy.v, n.v, prec);
    arb_neg(p.T[1].v, p.T[1].v);
    arb_set(p.N[0].v, p.T[1].v);
    arb_neg(p.N[1].v, p.T[0].v);
    // r1 + r2 = R sqrt(1+theta^2) / theta; r2 = sum / (ratio + 1); alpha = 2 atan(theta)
    arb_mul(sum.v, p.R.v, q.v, prec);
    arb_div(sum.v, sum.v, p.theta_a.v, prec);
    Ball k1;
    arb_add_ui(k1.v, p.ratio.v, 1, prec);
    arb_div(p.r2.v, sum.v, k1.v, prec);
    arb_mul(p.r1.v, p.ratio.v, p.r2.v, prec);
    arb_atan(p.alpha.v, p.theta_a.v, prec);
    arb_mul_2exp_si(p.alpha.v, p.alpha.v, 1);
    arb_mul(p.len1.v, p.r1.v, p.alpha.v, prec);
    arb_mul(p.len2.v, p.r2.v, p.alpha.v, prec);
    arb_mul(p.length.v, sum.v, p.alpha.v, prec);
    for (int i = 0; i < 2; ++i) {
        arb_mul(q.v, p.r1.v, p.N[i].v, prec);
        arb_add(p.C1[i].v, p.A[i].v, q.v, prec);
        arb_mul(q.v, p.r2.v, p.N[i].v, prec);
        arb_neg(x.v, p.A[i].v);
        arb_sub(p.C2[i].v, x.v, q.v, prec);  // C2 = B - r2 N, B = -A
    }
    arb_neg(x.v, p.N[0].v);
    arb_neg(y.v, p.N[1].v);
    arb_atan2(p.phi1.v, y.v, x.v, prec);
    arb_atan2(p.phi2.v, p.N[1].v, p.N[0].v, prec);
    arb_sub(p.phi2.v, p.phi2.v, p.alpha.v, prec);
    if (!arb_is_finite(p.phi1.v) || !arb_is_finite(p.phi2.v)) {
        why = "arc angles not finite";
        return false;
    }
    // the four pieces: the spiral in (s <= 0, S(theta) = s_a - s), arc 1 (clockwise,
    // psi = phi1 - s / r1), arc 2 (counter-clockwise, psi = phi2 + (s - len1) / r2),
    // the spiral out (s >= length, -P(theta), S(theta) = s_a + s - length)
    p.pc.assign(4, BallPiece());
    p.open_lo = p.open_hi = true;
    arb_set(p.s_end.v, p.length.v);
    for (int j : {0, 3}) {
        BallPiece &s = p.pc[j];
        s.kind = DRAGON_SPIRAL;
        arb_set(s.b.v, p.b.v);
        s.bd = p.dbl.b;
        arb_set(s.S_min.v, p.s_a.v);
        arb_set(s.th_lo.v, p.theta_a.v);
        s.th_hi_open = true;
        arb_one(s.rot[0].v);
        arb_zero(s.rot[1].v);
        arb_zero(s.off[0].v);
        arb_zero(s.off[1].v);
    }
    BallPiece &in = p.pc[0], &a1 = p.pc[1], &a2 = p.pc[2], &out = p.pc[3];
    in.open0 = true;
    arb_zero(in.s1.v);
    arb_zero(in.s_min.v);
    in.dir = -1;
    in.mirror = 1;
    out.open1 = true;
    arb_set(out.s0.v, p.length.v);
    arb_set(out.s_min.v, p.length.v);
    out.dir = 1;
    out.mirror = -1;
    auto arc = [&](BallPiece &a, const Ball C[2], const arb_t r, const arb_t psi, int sg, const arb_t s0, const arb_t s1) {
        a.kind = DRAGON_ARC;
        a.sg = sg;
        arb_set(a.r.v, r);
        arb_set(a.s0.v, s0);
        arb_set(a.s1.v, s1);
        Ball sn, cs;
        arb_sin_cos(sn.v, cs.v, psi, prec);
        for (int i = 0; i < 2; ++i) arb_set(a.C[i].v, C[i].v);
        arb_mul(a.e[0].v, r, cs.v, prec);
        arb_mul(a.e[1].v, r, sn.v, prec);
        arb_add(a.P0[0].v, a.C[0].v, a.e[0].v, prec);
        arb_add(a.P0[1].v, a.C[1].v, a.e[1].v, prec);
        arb_mul_si(a.T0[0].v, sn.v, -sg, prec);  // sg (-sin psi, cos psi)
        arb_mul_si(a.T0[1].v, cs.v, sg, prec);
    };
    Ball zero;
    arc(a1, p.C1, p.r1.v, p.phi1.v, -1, zero.v, p.len1.v);
    arc(a2, p.C2, p.r2.v, p.phi2.v, 1, p.len1.v, p.length.v);
    for (auto &q2 : p.pc) piece_bounds(q2, prec);
    return true;
}

bool ball_path_from_case(BallPath &p, const dragon_case_t &c, slong prec, std::string &why)
{
    const dragon_path_text_t &pt = c.path_text;
    if (pt.n < 1 || !c.path || c.path->n != pt.n) {
        why = "the case has no path";
        return false;
    }
    p.prec = prec;
    p.uturn = false;
    p.open_lo = p.open_hi = false;
    arb_const_pi(p.pi.v, prec);
    p.dpieces.assign(c.path->pieces, c.path->pieces + c.path->n);
    p.dpath = *c.path;
    p.dpath.pieces = p.dpieces.data();
    p.pc.assign(pt.n, BallPiece());
    auto dec = [&](arb_t out, const dragon_number_t &n, const std::string &field) {
        if (!ball_from_decimal(out, n.text, prec)) {
            why = field + " is not a decimal number";
            return false;
        }
        return true;
    };
    Ball E[2], T[2], h, s;
    if (!dec(E[0].v, pt.start[0], "model.path.start[0]") || !dec(E[1].v, pt.start[1], "model.path.start[1]") ||
        !dec(h.v, pt.heading, "model.path.heading"))
        return false;
    arb_sin_cos(T[1].v, T[0].v, h.v, prec);
    arb_zero(s.v);
    for (int j = 0; j < pt.n; ++j) {
        BallPiece &q = p.pc[j];
        const dragon_piece_text_t &tx = pt.text[j];
        const dragon_piece_spec_t &sp = pt.specs[j];
        const std::string at = "model.path.pieces[" + std::to_string(j) + "]";
        q.kind = sp.kind;
        arb_set(q.s0.v, s.v);
        Ball L;
        switch (sp.kind) {
        case DRAGON_LINE: {
            if (!dec(L.v, tx.length, at + ".line.length")) return false;
            for (int i = 0; i < 2; ++i) {
                arb_set(q.P0[i].v, E[i].v);
                arb_set(q.T0[i].v, T[i].v);
                arb_addmul(E[i].v, L.v, T[i].v, prec);
            }
            break;
        }
        case DRAGON_ARC: {
            Ball sw, asw, sn, cs;
            if (!dec(q.r.v, tx.radius, at + ".arc.radius") || !dec(sw.v, tx.sweep, at + ".arc.sweep")) return false;
            if (!arb_is_nonzero(sw.v)) {
                why = at + ".arc.sweep: not proven non-zero";
                return false;
            }
            q.sg = arb_is_positive(sw.v) ? 1 : -1;
            arb_abs(asw.v, sw.v);
            arb_mul(L.v, q.r.v, asw.v, prec);
            // C = E + sg r (-T_y, T_x), e = E - C; the end: Rot(sweep) about C
            for (int i = 0; i < 2; ++i) {
                arb_set(q.P0[i].v, E[i].v);
                arb_set(q.T0[i].v, T[i].v);
            }
            arb_mul(q.e[0].v, q.r.v, T[1].v, prec);
            arb_mul(q.e[1].v, q.r.v, T[0].v, prec);
            arb_neg(q.e[1].v, q.e[1].v);
            if (q.sg < 0) {
                arb_neg(q.e[0].v, q.e[0].v);
                arb_neg(q.e[1].v, q.e[1].v);
            }
            arb_sub(q.C[0].v, E[0].v, q.e[0].v, prec);
            arb_sub(q.C[1].v, E[1].v, q.e[1].v, prec);
            arb_sin_cos(sn.v, cs.v, sw.v, prec);
            Ball ex, ey;
            rotate(ex.v, ey.v, cs.v, sn.v, q.e[0].v, q.e[1].v, prec);
            arb_add(E[0].v, q.C[0].v, ex.v, prec);
            arb_add(E[1].v, q.C[1].v, ey.v, prec);
            rotate(T[0].v, T[1].v, cs.v, sn.v, T[0].v, T[1].v, prec);
            break;
        }
        default: {
            Ball pitch, from, to, Sf, St;
            if (!dec(pitch.v, tx.pitch, at + ".spiral.pitch") || !dec(from.v, tx.from, at + ".spiral.from") ||
                !dec(to.v, tx.to, at + ".spiral.to"))
                return false;
            if (!arb_is_nonnegative(from.v) || !arb_is_nonnegative(to.v) || !arb_is_positive(pitch.v)) {
                why = at + ".spiral: from and to are not proven >= 0, or the pitch > 0 (exact decimals)";
                return false;
            }
            arb_div(q.b.v, pitch.v, p.pi.v, prec);
            arb_mul_2exp_si(q.b.v, q.b.v, -1);
            q.bd = sp.pitch / (2 * M_PI);
            q.mirror = sp.mirror ? -1 : 1;
            if (arb_gt(to.v, from.v)) q.dir = 1;
            else if (arb_lt(to.v, from.v)) q.dir = -1;
            else {
                why = at + ".spiral: from and to are not proven different";
                return false;
            }
            arb_set(q.th_lo.v, q.dir > 0 ? from.v : to.v);
            arb_set(q.th_hi.v, q.dir > 0 ? to.v : from.v);
            arclength(Sf.v, q.b.v, from.v, prec);
            arclength(St.v, q.b.v, to.v, prec);
            arclength(q.S_min.v, q.b.v, q.th_lo.v, prec);
            arb_sub(L.v, St.v, Sf.v, prec);
            if (q.dir < 0) arb_neg(L.v, L.v);
            if (q.dir > 0) arb_set(q.s_min.v, s.v);
            else arb_add(q.s_min.v, s.v, L.v, prec);
            Ball X0[2], Tr[2];
            spiral_raw(q, from.v, X0, Tr, prec);
            if (j == 0) {
                // a first spiral sets the start and heading itself
                arb_one(q.rot[0].v);
                arb_zero(q.rot[1].v);
                arb_zero(q.off[0].v);
                arb_zero(q.off[1].v);
            } else {
                // the rotation taking the spiral's own tangent Tr to T: cos = Tr . T,
                // sin = Tr x T (both unit in exact arithmetic, so it is a rotation), then
                // the translation taking its start onto E
                arb_mul(q.rot[0].v, Tr[0].v, T[0].v, prec);
                arb_addmul(q.rot[0].v, Tr[1].v, T[1].v, prec);
                arb_mul(q.rot[1].v, Tr[0].v, T[1].v, prec);
                arb_submul(q.rot[1].v, Tr[1].v, T[0].v, prec);
                Ball rx, ry;
                rotate(rx.v, ry.v, q.rot[0].v, q.rot[1].v, X0[0].v, X0[1].v, prec);
                arb_sub(q.off[0].v, E[0].v, rx.v, prec);
                arb_sub(q.off[1].v, E[1].v, ry.v, prec);
            }
            PathPt e;
            spiral_pt(q, j, to.v, e, prec);
            arb_set(E[0].v, e.x.v);
            arb_set(E[1].v, e.y.v);
            arb_set(T[0].v, e.tx.v);
            arb_set(T[1].v, e.ty.v);
            break;
        }
        }
        arb_add(s.v, s.v, L.v, prec);
        arb_set(q.s1.v, s.v);
        piece_bounds(q, prec);
        if (!arb_is_finite(s.v) || !arb_is_positive(L.v)) {
            why = at + ": its length is not proven positive";
            return false;
        }
    }
    arb_set(p.s_end.v, s.v);
    return true;
}

// Each piece's formula is evaluated on the part of s that can lie in that piece
// (its range widened by the joints' own radii); the hull of the results contains
// the true point set because every s in the ball lies in one piece's true range --
// once the ball is proven inside the path: s >= 0 (exactly; the first piece starts
// there) and s below the lower end of s_end, unless the path is open there.
bool path_eval(const BallPath &p, const arb_t s, PathPt &out, std::string &why)
{
    slong prec = p.prec;
    if (!arb_is_finite(s)) {
        why = "arc length not finite";
        return false;
    }
    arf_t lo, hi, a, b, l2, h2;
    arf_init(lo); arf_init(hi); arf_init(a); arf_init(b); arf_init(l2); arf_init(h2);
    arb_get_lbound_arf(lo, s, prec);
    arb_get_ubound_arf(hi, s, prec);
    bool ok = true;
    if (!p.open_lo && arf_sgn(lo) < 0) {
        why = "a handle would be before the start of the path";
        ok = false;
    }
    if (ok && !p.open_hi) {
        arb_get_lbound_arf(a, p.s_end.v, prec);
        if (arf_cmp(hi, a) > 0) {
            why = "a handle would be past the end of the path";
            ok = false;
        }
    }
    int used = 0;
    if (ok) {
        // the pieces whose (outward-rounded) ranges meet [lo, hi]: from the first whose
        // upper end reaches lo (the ranges are ordered)
        const double dlo = arf_get_d(lo, ARF_RND_FLOOR), dhi = arf_get_d(hi, ARF_RND_CEIL);
        int j0 = (int)(std::lower_bound(p.pc.begin(), p.pc.end(), dlo, [](const BallPiece &q, double v) { return q.hi < v; }) -
                       p.pc.begin());
        for (int j = std::max(0, j0 - 1); j < (int)p.pc.size() && ok; ++j) {
            const BallPiece &q = p.pc[j];
            if (q.lo > dhi) break;
            if (q.open0) arf_neg_inf(a); else arb_get_lbound_arf(a, q.s0.v, prec);
            if (q.open1) arf_pos_inf(b); else arb_get_ubound_arf(b, q.s1.v, prec);
            if (arf_cmp(hi, a) < 0 || arf_cmp(lo, b) > 0) continue;
            arf_max(l2, lo, a);
            arf_min(h2, hi, b);
            Ball sub;
            arb_set_interval_arf(sub.v, l2, h2, prec);
            PathPt q2;
            if (!piece_eval(p, j, sub.v, q2, why)) { ok = false; break; }
            bool first = used == 0;
            hull(out.x.v, q2.x.v, first, prec);
            hull(out.y.v, q2.y.v, first, prec);
            hull(out.tx.v, q2.tx.v, first, prec);
            hull(out.ty.v, q2.ty.v, first, prec);
            hull(out.kap.v, q2.kap.v, first, prec);
            if (first) {
                arb_set(out.theta.v, q2.theta.v);
                out.piece = j;
            } else {
                arb_indeterminate(out.theta.v);
                out.piece = -1;
            }
            ++used;
        }
    }
    arf_clear(lo); arf_clear(hi); arf_clear(a); arf_clear(b); arf_clear(l2); arf_clear(h2);
    if (ok && !used) { why = "arc length outside every piece"; ok = false; }
    return ok;
}

}  // namespace dv
