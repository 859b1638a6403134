// links.cpp - the chain on a path as balls (see links.h). Soundness notes next to each step.
#include "links.h"
#include "boxes.h"
#include <cmath>
#include <functional>
#include <memory>

namespace dv {
using namespace detail;

namespace {
thread_local bool g_generic = false;  // tests: every link by the generic method
}  // namespace

void links_force_generic(bool on) { g_generic = on; }

namespace {

// (X(x) - X_k) . T(x) over a ball x, for all X_k in its ball
void dist_slope(const PathPt &q, const PathPt &k, arb_t out, slong prec)
{
    Ball ex, ey, t;
    arb_sub(ex.v, q.x.v, k.x.v, prec);
    arb_sub(ey.v, q.y.v, k.y.v, prec);
    arb_mul(out, ex.v, q.tx.v, prec);
    arb_mul(t.v, ey.v, q.ty.v, prec);
    arb_add(out, out, t.v, prec);
}

// speed ratio of bench k and its derivative along s0, from the two handles'
// point sets, their ratios R (= ds/ds0) and the derivative of R_k:
//   rho = (D . T_k) / (D . T_{k+1}),  D = X_{k+1} - X_k,
//   d/ds0: X' = T R, T' = kappa n R with n = (-T_y, T_x).
// With the link at the box centre (cl) and dev = S0 - c, D, D . T_k and D . T_{k+1}
// are also enclosed by their mean-value forms f(c) + f'(S0) dev and intersected
// with the direct ones: the two handles move together, and the direct difference
// X_{k+1} - X_k would lose that correlation.
void ratio_step(const PathPt &a, const PathPt &b, const arb_t Ra, const arb_t dRa, arb_t Rb, arb_t dRb,
                const LinkData *cl, const arb_t dev, LinkData &lk, slong prec, const arb_struct *rho_alt = nullptr)
{
    Ball t, rho, Dpx, Dpy, nump, denp, rhop, dn, mv, in;
    arb_sub(lk.Dx.v, b.x.v, a.x.v, prec);
    arb_sub(lk.Dy.v, b.y.v, a.y.v, prec);
    auto dots = [&]() {
        arb_mul(lk.num.v, lk.Dx.v, a.tx.v, prec);
        arb_addmul(lk.num.v, lk.Dy.v, a.ty.v, prec);
        arb_mul(lk.den.v, lk.Dx.v, b.tx.v, prec);
        arb_addmul(lk.den.v, lk.Dy.v, b.ty.v, prec);
    };
    auto tighten = [&](arb_t x, const arb_t xc, const arb_t dx) {
        arb_mul(mv.v, dx, dev, prec);
        arb_add(mv.v, mv.v, xc, prec);
        meet(x, mv.v, prec);
    };
    // Derivatives along s0 with R_a factored out (R_b = R_a rho), so the width of
    // R_a enters only as a relative factor, never through a difference:
    //   Q = rho T_b - T_a,  D' = R_a Q,
    //   num' = R_a (Q . T_a + kappa_a D . n_a) = R_a nq,
    //   den' = R_a (Q . T_b + rho kappa_b D . n_b) = R_a dq,
    //   rho' = R_a (nq - rho dq) / den.
    Ball Qx, Qy, nq, dq;
    auto derivs = [&]() {
        arb_mul(Qx.v, b.tx.v, rho.v, prec);
        arb_sub(Qx.v, Qx.v, a.tx.v, prec);
        arb_mul(Qy.v, b.ty.v, rho.v, prec);
        arb_sub(Qy.v, Qy.v, a.ty.v, prec);
        arb_mul(Dpx.v, Qx.v, Ra, prec);
        arb_mul(Dpy.v, Qy.v, Ra, prec);
        arb_mul(nq.v, Qx.v, a.tx.v, prec);
        arb_addmul(nq.v, Qy.v, a.ty.v, prec);
        arb_mul(dn.v, lk.Dy.v, a.tx.v, prec);  // D . n_a = -Dx T_y + Dy T_x
        arb_submul(dn.v, lk.Dx.v, a.ty.v, prec);
        arb_addmul(nq.v, dn.v, a.kap.v, prec);
        arb_mul(dq.v, Qx.v, b.tx.v, prec);
        arb_addmul(dq.v, Qy.v, b.ty.v, prec);
        arb_mul(dn.v, lk.Dy.v, b.tx.v, prec);
        arb_submul(dn.v, lk.Dx.v, b.ty.v, prec);
        arb_mul(dn.v, dn.v, b.kap.v, prec);
        arb_addmul(dq.v, dn.v, rho.v, prec);
        arb_mul(nump.v, nq.v, Ra, prec);
        arb_mul(denp.v, dq.v, Ra, prec);
    };
    auto rho_prime = [&]() {
        arb_mul(rhop.v, rho.v, dq.v, prec);
        arb_sub(rhop.v, nq.v, rhop.v, prec);
        arb_div(rhop.v, rhop.v, lk.den.v, prec);
        arb_mul(rhop.v, rhop.v, Ra, prec);
    };
    // another enclosure of the same rho (both handles on the in-spiral), if given
    // (two true enclosures of one number always meet: disjoint ones mean a bug, and
    // rho becomes indeterminate, so the chain fails rather than proving anything)
    auto alt = [&]() {
        if (!rho_alt) return;
        if (!meet(rho.v, rho_alt, prec)) arb_indeterminate(rho.v);
    };
    dots();
    arb_div(rho.v, lk.num.v, lk.den.v, prec);
    alt();
    arb_mul(Rb, Ra, rho.v, prec);
    for (int pass = 0; cl && pass < 2; ++pass) {
        derivs();
        tighten(lk.Dx.v, cl->Dx.v, Dpx.v);
        tighten(lk.Dy.v, cl->Dy.v, Dpy.v);
        Ball n0, d0;
        arb_set(n0.v, lk.num.v);
        arb_set(d0.v, lk.den.v);
        dots();
        meet(lk.num.v, n0.v, prec);
        meet(lk.den.v, d0.v, prec);
        tighten(lk.num.v, cl->num.v, nump.v);
        tighten(lk.den.v, cl->den.v, denp.v);
        arb_div(rho.v, lk.num.v, lk.den.v, prec);
        alt();
        // rho itself in its mean-value form: num and den vary together, their ratio barely
        rho_prime();
        tighten(rho.v, cl->rho.v, rhop.v);
        arb_mul(Rb, Ra, rho.v, prec);
    }
    derivs();
    rho_prime();
    arb_set(lk.rho.v, rho.v);
    // dR_b = dR_a rho + R_a rho'
    arb_mul(dRb, dRa, rho.v, prec);
    arb_addmul(dRb, Ra, rhop.v, prec);
}

// The implicit-function speed ratio of a spiral link in size, ds_outer / ds_inner,
// for the handles at the inner angle theta and the outer angle phi = theta + delta
// (g(theta, delta) = 0, phi' = 1 - g_th / g_delta, S' = b sqrt(1 + theta^2)):
//   rho = phi' sqrt((1 + phi^2) / (1 + theta^2)).
// Every factor is enclosed over the balls, so rho is for every point of them.
// Indeterminate (and false) unless g_delta, phi' and rho are proven positive.
// On the in-spiral the leader is inner (R_{k+1} = R_k rho), on the out-spiral outer
// (R_{k+1} = R_k / rho).
bool spiral_link_rho(const arb_t inner, const arb_t X, const arb_t outer, arb_t rho, slong prec)
{
    Ball gth, gd, q, r, w;
    link_g_th(gth.v, inner, X, prec);
    link_g_delta(gd.v, inner, X, prec);
    arb_div(q.v, gth.v, gd.v, prec);
    arb_sub_ui(q.v, q.v, 1, prec);
    arb_neg(q.v, q.v);  // phi'
    arb_sqr(r.v, outer, prec);
    arb_add_ui(r.v, r.v, 1, prec);
    arb_sqr(w.v, inner, prec);
    arb_add_ui(w.v, w.v, 1, prec);
    arb_div(r.v, r.v, w.v, prec);
    arb_sqrt(r.v, r.v, prec);
    arb_mul(rho, q.v, r.v, prec);
    if (arb_is_positive(gd.v) && arb_is_positive(q.v) && arb_is_positive(rho)) return true;
    arb_indeterminate(rho);
    return false;
}

// Spiral link on the in-spiral (both handles there): theta_{k+1} = theta_k + delta
// with delta proven by spiral_link_delta (ball.h), the first root behind.
// rho (optional) gets the link's speed ratio ds_{k+1}/ds_k over the box from the
// implicit function theorem instead of the bench relation: with s = s_A - S(theta)
// on the in-spiral, S' = b sqrt(1 + theta^2), and theta_{k+1} = phi(theta_k),
//   rho = S'(theta_{k+1}) phi'(theta_k) / S'(theta_k)
//       = phi'(Theta_k) sqrt(1 + Theta_{k+1}^2) / sqrt(1 + Theta_k^2),
// phi' = 1 - g_theta / g_delta over (Theta_k, X) as in ball_chain. Each factor is
// enclosed over the whole box, so rho is; it does not go through the difference
// of the two handles' positions, whose enclosures move apart over wide boxes.
// On the out-spiral (the in-spiral turned by pi, s = length - s_A + S(theta)) a
// follower lies inside its leader: theta_k = phi(theta_{k+1}) with phi as above at
// the follower's angle, so d theta_{k+1} / d theta_k = 1 / phi'(theta_{k+1}) and
//   rho = sqrt(1 + Theta_{k+1}^2) / (sqrt(1 + Theta_k^2) phi'(Theta_{k+1})),
// phi' over (Theta_{k+1}, Theta_k - Theta_{k+1}) (which holds delta). Indeterminate
// unless both handles are proven on the out-spiral and phi' is proven positive.
void out_link_rho(const BallPath &p, const PathPt &a, const PathPt &b, arb_t rho, slong prec)
{
    arb_indeterminate(rho);
    if (a.piece < 0 || b.piece != a.piece || p.pc[a.piece].kind != DRAGON_SPIRAL || p.pc[a.piece].dir < 0 ||
        !arb_is_finite(a.theta.v) || !arb_is_finite(b.theta.v))
        return;
    Ball dl, r;
    arb_sub(dl.v, a.theta.v, b.theta.v, prec);
    if (spiral_link_rho(b.theta.v, dl.v, a.theta.v, r.v, prec)) arb_inv(rho, r.v, prec);
}

bool in_link(const BallPath &p, const BallPiece &q, const arb_t Th, const arb_t D2, double hint, arb_t out, std::string &why,
             arb_ptr rho = nullptr, arb_ptr delta = nullptr)
{
    Ball X;
    slong prec = p.prec;
    if (!arb_is_nonnegative(Th)) {  // the link lemma (ball.h) is for theta >= 0
        why = "in-spiral link: the leader's angle is not proven >= 0";
        return false;
    }
    if (!spiral_link_delta(Th, D2, p.pi.v, hint, X.v, prec, why)) return false;
    if (delta) arb_set(delta, X.v);
    arb_add(out, Th, X.v, prec);
    // the follower (and so the stretch of spiral between the two) on this piece
    if (!q.th_hi_open && !arb_le(out, q.th_hi.v)) {
        why = "in-spiral link: the follower is not proven on the leader's piece";
        return false;
    }
    if (rho) spiral_link_rho(Th, X.v, out, rho, prec);  // used only where proven positive
    return true;
}

// The derivative along s0 of a spiral link's speed ratio, from the implicit
// function theorem alone (no difference of the two handles' positions). With inner
// angle theta, outer phi = theta + delta(theta), g(theta, delta) = 0:
//   delta' = -g_th / g_d,  delta'' = -(g_thth + 2 g_thd delta' + g_dd delta'^2) / g_d,
//   rho(theta) = phi' sqrt((1 + phi^2) / (1 + theta^2))   (ds_outer / ds_inner in size),
//   d rho / d theta = rho L,  L = phi'' / phi' + phi phi' / (1 + phi^2) - theta / (1 + theta^2),
// g = delta^2 + 4 theta (theta + delta) S - D2, S = sin^2(delta/2), S' = sin(delta)/2,
// S'' = cos(delta)/2:  g_th = 4 (2 theta + delta) S,  g_d = 2 delta + 4 theta S + 4 theta (theta + delta) S',
// g_thth = 8 S,  g_thd = 4 S + 4 (2 theta + delta) S',  g_dd = 2 + 8 theta S' + 4 theta (theta + delta) S''.
// Every factor is enclosed over the balls (theta, delta, phi over the box), so rho and
// L are for every head position of it. False unless g_d and phi' are proven positive.
//   In-spiral (leader inner, theta_k = theta): R_{k+1} = R_k rho, dtheta_k/ds0 = -R_k / (b sqrt(1 + theta_k^2)),
//     dR_{k+1} = dR_k rho + R_k rho L dtheta_k/ds0.
//   Out-spiral (leader outer, theta_{k+1} = theta): R_{k+1} = R_k / rho,
//     dtheta_{k+1}/ds0 = R_{k+1} / (b sqrt(1 + theta_{k+1}^2)), d(1/rho)/ds0 = -(L / rho) dtheta_{k+1}/ds0,
//     dR_{k+1} = dR_k / rho - R_k (L / rho) dtheta_{k+1}/ds0.
bool spiral_link_jet(const arb_t Th, const arb_t X, const arb_t Phi, arb_t rho, arb_t L, slong prec)
{
    Ball h, sn, cs, S, S1, S2, t2d, ttd, gth, gd, gtt, gtd, gdd, d1, d2, q, w, ph1;
    arb_mul_2exp_si(h.v, X, -1);
    arb_sin(S.v, h.v, prec);
    arb_sqr(S.v, S.v, prec);
    arb_sin_cos(sn.v, cs.v, X, prec);
    arb_mul_2exp_si(S1.v, sn.v, -1);
    arb_mul_2exp_si(S2.v, cs.v, -1);
    arb_mul_2exp_si(t2d.v, Th, 1);
    arb_add(t2d.v, t2d.v, X, prec);  // 2 theta + delta
    arb_add(ttd.v, Th, X, prec);
    arb_mul(ttd.v, ttd.v, Th, prec);  // theta (theta + delta)
    arb_mul(gth.v, t2d.v, S.v, prec);
    arb_mul_2exp_si(gth.v, gth.v, 2);
    arb_mul(gd.v, Th, S.v, prec);
    arb_addmul(gd.v, ttd.v, S1.v, prec);
    arb_mul_2exp_si(gd.v, gd.v, 2);
    arb_addmul_si(gd.v, X, 2, prec);
    arb_mul_2exp_si(gtt.v, S.v, 3);
    arb_mul(gtd.v, t2d.v, S1.v, prec);
    arb_add(gtd.v, gtd.v, S.v, prec);
    arb_mul_2exp_si(gtd.v, gtd.v, 2);
    arb_mul(gdd.v, Th, S1.v, prec);
    arb_mul_2exp_si(gdd.v, gdd.v, 1);
    arb_addmul(gdd.v, ttd.v, S2.v, prec);
    arb_mul_2exp_si(gdd.v, gdd.v, 2);
    arb_add_ui(gdd.v, gdd.v, 2, prec);
    arb_div(d1.v, gth.v, gd.v, prec);
    arb_neg(d1.v, d1.v);  // delta'
    arb_mul(d2.v, gdd.v, d1.v, prec);
    arb_addmul_si(d2.v, gtd.v, 2, prec);
    arb_mul(d2.v, d2.v, d1.v, prec);
    arb_add(d2.v, d2.v, gtt.v, prec);
    arb_div(d2.v, d2.v, gd.v, prec);
    arb_neg(d2.v, d2.v);  // delta'' = phi''
    arb_add_ui(ph1.v, d1.v, 1, prec);  // phi'
    arb_sqr(q.v, Phi, prec);
    arb_add_ui(q.v, q.v, 1, prec);
    arb_sqr(w.v, Th, prec);
    arb_add_ui(w.v, w.v, 1, prec);
    arb_div(rho, q.v, w.v, prec);
    arb_sqrt(rho, rho, prec);
    arb_mul(rho, rho, ph1.v, prec);
    arb_div(L, d2.v, ph1.v, prec);
    arb_mul(h.v, Phi, ph1.v, prec);
    arb_div(h.v, h.v, q.v, prec);
    arb_add(L, L, h.v, prec);
    arb_div(h.v, Th, w.v, prec);
    arb_sub(L, L, h.v, prec);
    return arb_is_positive(gd.v) && arb_is_positive(ph1.v) && arb_is_finite(L);
}

// dR_{k+1} of a spiral link by spiral_link_jet (sg = +1 in-spiral: inner = theta_k;
// -1 out-spiral: inner = theta_{k+1}); indeterminate when the jet is not proven.
void spiral_link_dR(const BallPiece &p, int sg, const arb_t inner, const arb_t X, const arb_t outer, const arb_t Rk,
                    const arb_t dRk, const arb_t Rk1, arb_t out, slong prec)
{
    Ball rho, L, w, t;
    if (!spiral_link_jet(inner, X, outer, rho.v, L.v, prec)) {
        arb_indeterminate(out);
        return;
    }
    arb_sqr(w.v, inner, prec);
    arb_add_ui(w.v, w.v, 1, prec);
    arb_sqrt(w.v, w.v, prec);
    arb_mul(w.v, w.v, p.b.v, prec);  // b sqrt(1 + inner^2)
    if (sg > 0) {
        // dR_k rho + R_k rho L (-R_k / w)
        arb_mul(t.v, Rk, Rk, prec);
        arb_mul(t.v, t.v, rho.v, prec);
        arb_mul(t.v, t.v, L.v, prec);
        arb_div(t.v, t.v, w.v, prec);
        arb_neg(t.v, t.v);
        arb_mul(out, dRk, rho.v, prec);
        arb_add(out, out, t.v, prec);
    } else {
        // dR_k / rho - R_k (L / rho) R_{k+1} / w
        arb_mul(t.v, Rk, Rk1, prec);
        arb_mul(t.v, t.v, L.v, prec);
        arb_div(t.v, t.v, rho.v, prec);
        arb_div(t.v, t.v, w.v, prec);
        arb_div(out, dRk, rho.v, prec);
        arb_sub(out, out, t.v, prec);
    }
}

// Spiral link on the out-spiral (the in-spiral turned by pi, both handles on it):
// the follower lies inside its leader, theta_{k+1} = Theta - delta with delta the
// root of G(Theta, delta) = g(Theta - delta, delta) (the chord between the angles
// Theta - delta and Theta is b sqrt(G + D2), g as in link_g), by interval Newton on
// the centred form in Theta (G_Theta = g_th(Theta - delta, delta) over the box, as
// spiral_link_delta does on the in-spiral), G_delta = g_delta - g_th at
// (Theta - delta, delta). First behind: over Delta = [0, delta_hi],
//   G_delta = 2 delta + 4 Theta sin(delta/2) ((Theta - delta) cos(delta/2) - sin(delta/2)),
// with delta/2 in [0, pi) and the last factor proven positive G_delta > 0 for delta > 0,
// so G (= -D2 < 0 at delta = 0) is strictly increasing there: the root is the only
// point of the out-spiral behind the leader at distance d up to it, and theta_{k+1}
// proven >= the piece's start angle keeps that whole stretch on the piece. rho (optional) is the
// implicit-function ratio ds_{k+1}/ds_k = 1 / spiral_link_rho(theta_{k+1}, delta, Theta)
// (s = length - s_A + S(theta) grows with theta here).
bool out_link(const BallPath &p, const BallPiece &pq, const arb_t Th, const arb_t D2, double hint, arb_t out, std::string &why,
              arb_ptr rho = nullptr, arb_ptr delta = nullptr)
{
    slong prec = p.prec;
    Ball c, dev, X;
    arb_get_mid_arb(c.v, Th);
    arb_sub(dev.v, Th, c.v, prec);
    auto F = [&](arb_t o, const arb_t x) {
        Ball ic, ib, t;
        arb_sub(ic.v, c.v, x, prec);
        link_g(o, ic.v, x, D2, prec);
        arb_sub(ib.v, Th, x, prec);
        link_g_th(t.v, ib.v, x, prec);
        arb_mul(t.v, t.v, dev.v, prec);
        arb_add(o, o, t.v, prec);
    };
    auto dF = [&](arb_t o, const arb_t Xb) {
        Ball ib, t;
        arb_sub(ib.v, Th, Xb, prec);
        link_g_delta(o, ib.v, Xb, prec);
        link_g_th(t.v, ib.v, Xb, prec);
        arb_sub(o, o, t.v, prec);
    };
    double h0 = 1e-10 + 4.0 * (ball_hi(Th) - ball_lo(Th));
    if (!interval_newton(F, dF, hint, h0, X.v, prec, why)) return false;
    if (!arb_is_positive(X.v)) {
        why = "out-spiral link: delta not proven positive";
        return false;
    }
    // the lemma's hypotheses over Delta = [0, delta_hi]
    Ball D, h, sn, cs, q, pi;
    arf_t hi;
    arf_init(hi);
    arb_get_ubound_arf(hi, X.v, prec);
    arb_set_arf(q.v, hi);
    arf_clear(hi);
    arb_zero(h.v);
    arb_union(D.v, q.v, h.v, prec);  // a ball holding [0, delta_hi]
    arb_mul_2exp_si(h.v, D.v, -1);
    arb_const_pi(pi.v, prec);
    if (!arb_is_positive(Th) || !arb_lt(h.v, pi.v)) {  // delta/2 in [0, pi): sin(delta/2) >= 0
        why = "out-spiral link: the first-behind lemma's range is not proven";
        return false;
    }
    arb_sin_cos(sn.v, cs.v, h.v, prec);
    arb_sub(q.v, Th, D.v, prec);
    arb_mul(q.v, q.v, cs.v, prec);
    arb_sub(q.v, q.v, sn.v, prec);
    if (!arb_is_positive(q.v)) {
        why = "out-spiral link: cannot prove the distance to the leader increasing up to the root";
        return false;
    }
    Ball th1;
    arb_sub(th1.v, Th, X.v, prec);
    if (!arb_ge(th1.v, pq.th_lo.v)) {
        why = "out-spiral link: the follower is not proven on the out-spiral";
        return false;
    }
    arb_set(out, th1.v);
    if (delta) arb_set(delta, X.v);
    if (rho) {
        // the follower is the inner handle: ds_{k+1}/ds_k = 1 / spiral_link_rho
        Ball r;
        if (spiral_link_rho(out, X.v, Th, r.v, prec)) arb_inv(rho, r.v, prec);
        else arb_indeterminate(rho);
    }
    return true;
}

// Generic link: s_{k+1} = the largest x < s_k with |X(x) - X(s_k)| = d, proven by
// (1) interval Newton on F(x) = |X(x) - X_k|^2 - d^2 (parametric in X_k), and
// (2) F < 0 on (root, s_k,hi - d], walked from the root forwards over pieces J
// of H = [x_lo, s_k,hi - d] (bisected, left piece first): the first piece holds
// the whole root enclosure and has F' < 0 on it (F is strictly decreasing there,
// so the root is its only zero and F < 0 after it); each later piece [a, b] has
// F' < 0 on it (F(a) <= 0 is already proven by the piece before, so F < 0 on
// (a, b]), or an upper bound of F over J and every leader below 0. On
// (s_k - d, s_k) the chord is shorter than the arc, |X(x) - X_k| < d. So no
// point between the two handles is at distance d: the root is the first behind.
// (F' < 0 on all of H, the earlier test, fails where the path curls back so the
// distance is not monotone although it stays below d: tight U-turn arcs.)
//
// With the leader at the box centre given (lead_c at arc length s_c, a point of
// the box, so s_c lies in Sk), F at a point x is the centred form in the
// leader's arc length s (mean value theorem in s, xi between s and s_c in Sk):
//   F(x; s) = F(x; s_c) + F_s(x; xi) (s - s_c),  F_s(x; s) = -2 (X(x) - X(s)) . T(s),
// with X(xi), T(xi) in the leader's point set over Sk. Its width follows the
// follower's true sensitivity to the leader, not the leader's whole box in x and y.
// The walk's limits: pieces down to 2^-LINK_WALK_DEPTH of H, LINK_WALK_PIECES tests.
constexpr int LINK_WALK_DEPTH = 30;
constexpr int LINK_WALK_PIECES = 400;

bool path_link_one(const BallPath &p, const PathPt &lead, const arb_t Sk, const arb_t d, double hint, arb_t out,
                   std::string &why, const PathPt *lead_c, const arb_struct *s_c)
{
    slong prec = p.prec;
    Ball d2, dev;
    arb_sqr(d2.v, d, prec);
    if (lead_c && s_c) arb_sub(dev.v, Sk, s_c, prec);
    auto F = [&](arb_t o, const arb_t x) {
        PathPt q;
        if (!path_eval(p, x, q, why)) { arb_indeterminate(o); return; }
        Ball ex, ey;
        if (lead_c && s_c) {
            Ball fs, t;
            arb_sub(ex.v, q.x.v, lead_c->x.v, prec);
            arb_sub(ey.v, q.y.v, lead_c->y.v, prec);
            arb_sqr(o, ex.v, prec);
            arb_addmul(o, ey.v, ey.v, prec);
            arb_sub(o, o, d2.v, prec);
            // + F_s(x; Sk) (Sk - s_c)
            arb_sub(ex.v, q.x.v, lead.x.v, prec);
            arb_sub(ey.v, q.y.v, lead.y.v, prec);
            arb_mul(fs.v, ex.v, lead.tx.v, prec);
            arb_mul(t.v, ey.v, lead.ty.v, prec);
            arb_add(fs.v, fs.v, t.v, prec);
            arb_mul_2exp_si(fs.v, fs.v, 1);
            arb_neg(fs.v, fs.v);
            arb_mul(fs.v, fs.v, dev.v, prec);
            arb_add(o, o, fs.v, prec);
            return;
        }
        arb_sub(ex.v, q.x.v, lead.x.v, prec);
        arb_sub(ey.v, q.y.v, lead.y.v, prec);
        arb_sqr(o, ex.v, prec);
        arb_addmul(o, ey.v, ey.v, prec);
        arb_sub(o, o, d2.v, prec);
    };
    auto dF = [&](arb_t o, const arb_t Xb) {
        PathPt q;
        if (!path_eval(p, Xb, q, why)) { arb_indeterminate(o); return; }
        dist_slope(q, lead, o, prec);
        arb_mul_2exp_si(o, o, 1);
    };
    double h0 = 1e-10 + (ball_hi(Sk) - ball_lo(Sk));  // the follower moves about as far as its leader
    // a box of leaders: path_link splits it when this fails (newton_tries)
    if (!interval_newton(F, dF, hint, h0, out, prec, why, newton_tries(Sk))) return false;
    // behind the leader: a hint pointing ahead must not yield a root there
    if (!arb_lt(out, Sk)) {
        why = "the link root is not proven behind its leader";
        return false;
    }
    arf_t lo, hi, t;
    arf_init(lo); arf_init(hi); arf_init(t);
    Ball top;
    arb_sub(top.v, Sk, d, prec);
    arb_get_lbound_arf(lo, out, prec);
    arb_get_ubound_arf(hi, top.v, prec);
    arb_get_ubound_arf(t, out, prec);
    if (arf_cmp(hi, t) < 0) arf_set(hi, t);
    // the walk of (2): a piece is [a, b]; `first` holds the root enclosure
    // [lo, t]; at most LINK_WALK_PIECES evaluations of F or F'
    int evals = 0;
    std::function<bool(const arf_t, const arf_t, int, bool)> walk = [&](const arf_t a, const arf_t b, int depth,
                                                                      bool first) -> bool {
        if (++evals > LINK_WALK_PIECES) return false;
        Ball J, v;
        arb_set_interval_arf(J.v, a, b, prec);
        dF(v.v, J.v);
        if (arb_is_negative(v.v)) return true;
        if (!first) {
            // F over J by its centred form F(mid) + F'(J) (J - mid) (mean value theorem,
            // F'(J) enclosing F' over J for every leader), intersected with the direct
            // enclosure: near the distance's local maximum F' is small and the centred
            // form is what shows F < 0 there
            Ball direct, mid, fm, dev;
            F(direct.v, J.v);
            arb_get_mid_arb(mid.v, J.v);
            F(fm.v, mid.v);
            arb_sub(dev.v, J.v, mid.v, prec);
            arb_mul(dev.v, dev.v, v.v, prec);
            arb_add(fm.v, fm.v, dev.v, prec);
            arb_set(v.v, direct.v);
            if (!meet(v.v, fm.v, prec)) return false;  // cannot be: trust neither
            if (arb_is_negative(v.v)) return true;
        }
        if (depth >= LINK_WALK_DEPTH) return false;
        arf_t m;
        arf_init(m);
        arf_add(m, a, b, ARF_PREC_EXACT, ARF_RND_DOWN);
        arf_mul_2exp_si(m, m, -1);
        if (first && arf_cmp(m, t) < 0) arf_set(m, t);  // the first piece keeps the whole root
        bool ok = arf_cmp(m, b) < 0 && walk(a, m, depth + 1, first) && walk(m, b, depth + 1, false);
        arf_clear(m);
        return ok;
    };
    bool ok = walk(lo, hi, 0, true);
    arf_clear(lo); arf_clear(hi); arf_clear(t);
    if (!ok) why = "cannot prove the link root is the first behind (the distance to the leader is neither shown "
                   "monotone nor below d on every piece between them)";
    return ok;
}

// A link on one arc of radius r: from the leader at s_k the chord to x behind it is
// 2 r sin((s_k - x) / 2r), increasing while s_k - x < pi r, so with d < 2r the first
// point behind at distance d is at s_k - c, c = 2 r asin(d / 2r) < pi r -- if all of
// [s_k - c, s_k] lies on that arc (its range proven to hold both ends, joints
// included: the arc's formula holds on its closed range). Then s_{k+1} = s_k - c for
// every leader of the ball and ds_{k+1}/ds_k = 1. False when any of it is not proven.
bool same_arc(const BallPath &p, const PathPt &lead, const arb_t Sk, const arb_t d, arb_t out)
{
    if (lead.piece < 0 || p.pc[lead.piece].kind != DRAGON_ARC) return false;
    const BallPiece &q = p.pc[lead.piece];
    slong prec = p.prec;
    Ball two_r, c, x;
    arb_mul_2exp_si(two_r.v, q.r.v, 1);
    if (!arb_lt(d, two_r.v)) return false;
    arb_div(c.v, d, two_r.v, prec);
    arb_asin(c.v, c.v, prec);
    arb_mul(c.v, c.v, two_r.v, prec);
    arb_sub(x.v, Sk, c.v, prec);
    if (!arb_is_finite(x.v) || !arb_ge(x.v, q.s0.v) || !arb_le(Sk, q.s1.v)) return false;
    arb_set(out, x.v);
    return true;
}

// A link on one line: the distance to x behind the leader is s_k - x, strictly
// increasing, so the first point behind at distance d is s_k - d -- if [s_k - d, s_k]
// lies on the line (proven for every leader of the ball). ds_{k+1}/ds_k = 1.
bool same_line(const BallPath &p, const PathPt &lead, const arb_t Sk, const arb_t d, arb_t out)
{
    if (lead.piece < 0 || p.pc[lead.piece].kind != DRAGON_LINE) return false;
    const BallPiece &q = p.pc[lead.piece];
    Ball x;
    arb_sub(x.v, Sk, d, p.prec);
    if (!arb_is_finite(x.v) || !arb_ge(x.v, q.s0.v) || !arb_le(Sk, q.s1.v)) return false;
    arb_set(out, x.v);
    return true;
}

// path_link_one, and where it fails the leader's ball split: every leader of Sk lies
// in one of the two halves, and the follower of each half is proven (its own root
// enclosure, first behind) over that half's point set, so the union of the two
// encloses the follower of every leader of Sk. Halves down to LINK_SPLIT_DEPTH.
// (A leader ball wide against the path's curvature -- a bench behind another on a
// tight U-turn arc -- makes the parametric Newton step wider than its box: the
// halves contract where the whole does not.)
constexpr int LINK_SPLIT_DEPTH = 3;

bool path_link(const BallPath &p, const PathPt &lead, const arb_t Sk, const arb_t d, double hint, arb_t out,
               std::string &why, const PathPt *lead_c = nullptr, const arb_struct *s_c = nullptr, int depth = 0)
{
    if (path_link_one(p, lead, Sk, d, hint, out, why, lead_c, s_c)) return true;
    if (depth >= LINK_SPLIT_DEPTH || mag_is_zero(arb_radref(Sk)) || !arb_is_finite(Sk)) return false;
    slong prec = p.prec;
    arf_t lo, hi, mid;
    arf_init(lo); arf_init(hi); arf_init(mid);
    arb_get_lbound_arf(lo, Sk, prec);
    arb_get_ubound_arf(hi, Sk, prec);
    arf_add(mid, lo, hi, ARF_PREC_EXACT, ARF_RND_DOWN);
    arf_mul_2exp_si(mid, mid, -1);
    const double c = ball_mid(Sk);
    bool ok = true;
    Ball all;
    for (int half = 0; half < 2 && ok; ++half) {
        Ball P, o;
        if (half == 0) arb_set_interval_arf(P.v, lo, mid, prec);
        else arb_set_interval_arf(P.v, mid, hi, prec);
        PathPt lp;
        // the follower moves about as far as its leader: the hint follows the half's centre
        ok = path_eval(p, P.v, lp, why) && path_link(p, lp, P.v, d, hint + (ball_mid(P.v) - c), o.v, why, nullptr, nullptr, depth + 1);
        if (ok) hull(all.v, o.v, half == 0, prec);
    }
    arf_clear(lo); arf_clear(hi); arf_clear(mid);
    if (ok) arb_set(out, all.v);
    return ok;
}

}  // namespace

bool link_first_behind(const BallPath &p, double s_lead, const arb_t d, double hint, arb_t out, std::string &why)
{
    Ball S;
    arb_set_d(S.v, s_lead);
    PathPt lead;
    if (!path_eval(p, S.v, lead, why)) return false;
    return path_link(p, lead, S.v, d, hint, out, why);
}

namespace {

typedef std::unique_ptr<dragon_state_t, void (*)(dragon_state_t *)> Hints;

// the solver's chain at head position s0 (hints only, never trusted)
bool chain_hints(const BallModel &m, const BallPath &p, double s0, Hints &st, std::string &why)
{
    dragon_model_t dm = m.dbl;
    if (p.uturn) dm.pitch = p.dbl.pitch;
    dm.head_speed = 1;
    dm.path = &p.dpath;
    st.reset(dragon_state_alloc(dm.benches));
    if (!st || dragon_path_chain(&dm, &p.dpath, s0, st.get()) != DRAGON_OK) {
        why = "no double chain for hints";
        return false;
    }
    return true;
}

// the head (handle 0) of a chain over S0; dev = S0 - mid(S0) when a centre is used
bool chain_start(const BallModel &m, const BallPath &p, const arb_t S0, bool centred, PathChain &out, Ball &dev,
                 std::string &why)
{
    int n = m.N + 1;
    out.s.assign(n, Ball());
    out.R.assign(n, Ball());
    out.dR.assign(n, Ball());
    out.ratio.assign(n, Ball());
    out.pt.assign(n, PathPt());
    out.link.assign(n - 1, LinkData());
    out.way.assign(n - 1, PathChain::GENERIC);
    if (centred) {
        Ball c;
        arb_get_mid_arb(c.v, S0);
        arb_sub(dev.v, S0, c.v, p.prec);
    }
    arb_set(out.s[0].v, S0);
    if (!path_eval(p, S0, out.pt[0], why)) return false;
    arb_one(out.R[0].v);
    arb_zero(out.dR[0].v);
    arb_one(out.ratio[0].v);
    return true;
}

// handle k + 1 of the chain from handle k (every quantity of handles 0..k already
// in out; with a centre, the centre's handles 0..k + 1 already in center)
bool chain_link(const BallModel &m, const BallPath &p, const dragon_state_t *st, int k, const PathChain *center,
                const arb_t dev, PathChain &out, std::string &why)
{
    slong prec = p.prec;
    Ball tmp, mv;
    {
        const arb_struct *d = m.d(k);
        PathPt &a = out.pt[k], &b = out.pt[k + 1];
        // the leader's piece when its whole ball lies on one
        const BallPiece *qa = a.piece >= 0 ? &p.pc[a.piece] : nullptr;
        Ball rho_in;  // the implicit-function ratio of a link on one spiral (indeterminate: none)
        arb_indeterminate(rho_in.v);
        Ball th, delta_in;  // a spiral link: theta_{k+1} and delta; its point set is made once theta is final
        bool have_b = true, same = false;
        int sg = 0;  // a spiral link on the leader's piece: +1 inward (the follower further out), -1 outward
        auto in_point = [&]() {
            spiral_pt(*qa, a.piece, th.v, b, prec);
            have_b = true;
        };
        if (!g_generic && qa && qa->kind == DRAGON_SPIRAL && arb_is_finite(a.theta.v)) {
            // both handles on the leader's spiral piece: the link in theta, (d / b)^2 of that piece
            Ball D2;
            arb_div(D2.v, d, qa->b.v, prec);
            arb_sqr(D2.v, D2.v, prec);
            std::string w;
            if (qa->dir < 0) {
                double hint = st->piece[k + 1] == a.piece ? st->local[k + 1] - st->local[k] : 0.1;
                if (!(hint > 0)) hint = 0.1;
                if (in_link(p, *qa, a.theta.v, D2.v, hint, th.v, w, rho_in.v, delta_in.v)) sg = 1;
            } else {
                // tried whatever the solver says (its hint aside): out_link itself proves the
                // follower on this piece, or fails and the generic link takes over
                double th_d = ball_mid(a.theta.v), hint = st->local[k] - st->local[k + 1];
                if (st->piece[k + 1] != a.piece || st->piece[k] != a.piece || !(hint > 0))
                    hint = ball_mid(d) / (qa->bd * std::sqrt(1 + th_d * th_d));
                if (out_link(p, *qa, a.theta.v, D2.v, hint, th.v, w, rho_in.v, delta_in.v)) sg = -1;
            }
            if (sg != 0) {
                spiral_s_of_theta(*qa, th.v, out.s[k + 1].v, prec);
                have_b = false;
                out.way[k] = sg > 0 ? PathChain::SPIRAL_IN : PathChain::SPIRAL_OUT;
            } else {
                arb_indeterminate(rho_in.v);  // a failed attempt leaves nothing behind
            }
        }
        if (sg == 0) {
            if (!g_generic && same_arc(p, a, out.s[k].v, d, out.s[k + 1].v)) {
                same = true;
                out.way[k] = PathChain::ARC;
            } else if (!g_generic && same_line(p, a, out.s[k].v, d, out.s[k + 1].v)) {
                same = true;
                out.way[k] = PathChain::LINE;
            } else {
                if (!path_link(p, a, out.s[k].v, d, st->theta[k + 1], out.s[k + 1].v, why, center ? &center->pt[k] : nullptr,
                               center ? center->s[k].v : nullptr)) {
                    why = "handle " + std::to_string(k + 1) + ": " + why;
                    return false;
                }
                out.way[k] = PathChain::GENERIC;
            }
            if (!path_eval(p, out.s[k + 1].v, b, why)) {
                why = "handle " + std::to_string(k + 1) + ": " + why;
                return false;
            }
            if (!same) out_link_rho(p, a, b, rho_in.v, prec);
        }
        const arb_struct *alt = arb_is_finite(rho_in.v) ? rho_in.v : nullptr;
        if (!center) {
            if (!have_b) in_point();
            ratio_step(a, b, out.R[k].v, out.dR[k].v, out.R[k + 1].v, out.dR[k + 1].v, nullptr, dev, out.link[k], prec, alt);
            arb_set(out.ratio[k + 1].v, out.R[k + 1].v);
        } else {
            // s_{k+1}(S0) in s_{k+1}(c) + R_{k+1}(S0) (S0 - c), with any enclosure of R_{k+1}
            // over the box: R_k times the implicit-function ratio of a spiral link, R_k itself
            // on one arc, else the bench relation's ratio (its width enters the form only as
            // a relative factor of the deviation)
            Ball Rest;
            if (sg != 0 && alt) {
                arb_mul(Rest.v, out.R[k].v, alt, prec);
            } else if (same) {
                arb_set(Rest.v, out.R[k].v);  // R_{k+1} = R_k on one arc
            } else {
                if (!have_b) in_point();
                Ball dRest;
                LinkData lk;
                ratio_step(a, b, out.R[k].v, out.dR[k].v, Rest.v, dRest.v, &center->link[k], dev, lk, prec, alt);
            }
            arb_mul(mv.v, Rest.v, dev, prec);
            arb_add(mv.v, mv.v, center->s[k + 1].v, prec);
            arb_set(tmp.v, out.s[k + 1].v);
            if (arb_is_finite(Rest.v) && meet(tmp.v, mv.v, prec) && mag_cmp(arb_radref(tmp.v), arb_radref(out.s[k + 1].v)) < 0) {
                arb_set(out.s[k + 1].v, tmp.v);
                if (sg != 0) {
                    // theta(s) is monotone: theta in theta(c) + theta'(Theta) (s - s(c)) with
                    // theta' = dir / (b sqrt(1 + theta^2)) on the piece (s = s_min + dir (S(theta) -
                    // S_min)); the centre's theta is of the same piece only when its follower's
                    // point set lies on it; intersect with the direct enclosure
                    if (center->pt[k + 1].piece == a.piece) {
                        Ball q, th2;
                        spiral_dtheta_ds(*qa, th.v, q.v, prec);
                        arb_sub(th2.v, out.s[k + 1].v, center->s[k + 1].v, prec);
                        arb_mul(th2.v, th2.v, q.v, prec);
                        arb_add(th2.v, center->pt[k + 1].theta.v, th2.v, prec);
                        if (arb_is_finite(th2.v)) meet(th.v, th2.v, prec);
                    }
                    in_point();
                } else {
                    PathPt q;
                    if (path_eval(p, out.s[k + 1].v, q, why)) b = q;
                }
            }
            if (!have_b) in_point();
            ratio_step(a, b, out.R[k].v, out.dR[k].v, out.R[k + 1].v, out.dR[k + 1].v, &center->link[k], dev, out.link[k], prec, alt);
            if (sg != 0) {
                // dR_{k+1} also from the implicit function theorem (spiral_link_dR): meet the two
                Ball dR2;
                if (sg > 0) spiral_link_dR(*qa, 1, a.theta.v, delta_in.v, th.v, out.R[k].v, out.dR[k].v, out.R[k + 1].v, dR2.v, prec);
                else spiral_link_dR(*qa, -1, th.v, delta_in.v, a.theta.v, out.R[k].v, out.dR[k].v, out.R[k + 1].v, dR2.v, prec);
                if (arb_is_finite(dR2.v) && !meet(out.dR[k + 1].v, dR2.v, prec)) arb_indeterminate(out.dR[k + 1].v);
            }
            // R_{k+1}(S0) in R_{k+1}(c) + dR_{k+1}(S0) (S0 - c)
            arb_mul(mv.v, out.dR[k + 1].v, dev, prec);
            arb_add(mv.v, mv.v, center->R[k + 1].v, prec);
            // two enclosures of one value cannot be disjoint; if they are, trust neither
            arb_set(out.ratio[k + 1].v, out.R[k + 1].v);
            if (!meet(out.ratio[k + 1].v, mv.v, prec)) arb_indeterminate(out.ratio[k + 1].v);
            arb_set(out.R[k + 1].v, out.ratio[k + 1].v);  // both enclose R_{k+1}: carry the tighter on
        }
        if (same && arb_is_finite(out.ratio[k + 1].v)) {
            // both handles on one arc for every head position of the box: R_{k+1} = R_k
            // exactly, and so dR_{k+1} = dR_k (the enclosures of handle k are the tightest;
            // a failed meet above, which would mean a bug, is left to fail the chain)
            arb_set(out.R[k + 1].v, out.R[k].v);
            arb_set(out.dR[k + 1].v, out.dR[k].v);
            arb_set(out.ratio[k + 1].v, out.ratio[k].v);
        }
        // R_{k+1} = ds_{k+1} / ds0 may be of either sign (a rear handle moves back along
        // the path when its bench's front handle moves towards it); its speed is |R|
        if (!arb_is_finite(out.ratio[k + 1].v) || !arb_is_finite(out.R[k + 1].v)) {
            why = "handle " + std::to_string(k + 1) + ": speed ratio not enclosed";
            return false;
        }
    }
    return true;
}

}  // namespace

bool path_chain(const BallModel &m, const BallPath &p, const arb_t S0, const PathChain *center, PathChain &out,
                std::string &why)
{
    Hints st(nullptr, dragon_state_free);
    Ball dev;
    if (center) {
        // the mean-value forms hold only about the chain at the exact midpoint of S0
        Ball mid;
        arb_get_mid_arb(mid.v, S0);
        if (center->s.empty() || (int)center->s.size() != m.N + 1 || !arb_equal(center->s[0].v, mid.v)) {
            why = "the centre chain given is not the chain at the midpoint of the box";
            return false;
        }
    }
    if (!chain_hints(m, p, ball_mid(S0), st, why) || !chain_start(m, p, S0, center != nullptr, out, dev, why)) return false;
    for (int k = 0; k < m.N; ++k)
        if (!chain_link(m, p, st.get(), k, center, dev.v, out, why)) return false;
    return true;
}

// The same two chains as path_chain at the exact midpoint and then over S0 with it
// as centre, handle by handle: handle k + 1 over the box needs only the centre's
// handles up to k + 1, so a box that fails at a handle stops both chains there.
bool path_chain_centred(const BallModel &m, const BallPath &p, const arb_t S0, PathChain &center, PathChain &box,
                        std::string &why)
{
    int k_end;
    return path_chain_centred_until(m, p, S0, -1, center, box, k_end, why);  // no piece -1: the whole chain
}

bool path_chain_centred_until(const BallModel &m, const BallPath &p, const arb_t S0, int piece, PathChain &center,
                              PathChain &box, int &k_end, std::string &why)
{
    Hints st(nullptr, dragon_state_free);
    Ball mid, none, dev;
    arb_get_mid_arb(mid.v, S0);
    k_end = m.N;
    if (!chain_hints(m, p, ball_mid(S0), st, why) || !chain_start(m, p, mid.v, false, center, none, why) ||
        !chain_start(m, p, S0, true, box, dev, why))
        return false;
    for (int k = 0; k < m.N; ++k) {
        if (!chain_link(m, p, st.get(), k, nullptr, none.v, center, why) ||
            !chain_link(m, p, st.get(), k, &center, dev.v, box, why))
            return false;
        if (box.pt[k + 1].piece == piece && arb_is_finite(box.pt[k + 1].theta.v)) {
            k_end = k + 1;
            return true;
        }
    }
    return true;
}

bool path_chain_at(const BallModel &m, const BallPath &p, double s0, PathChain &out, std::string &why)
{
    Ball S;
    arb_set_d(S.v, s0);
    return path_chain(m, p, S.v, nullptr, out, why);
}

void path_corners(const BallModel &m, const PathChain &box, const PathChain *center, const arb_t dev, int k,
                  arb_ptr cx[4], arb_ptr cy[4], CornerMV *form)
{
    if (form) form->ok = false;
    slong prec = m.prec;
    const PathPt &F = box.pt[k], &B = box.pt[k + 1];
    corners_from(m, k, F.x.v, F.y.v, B.x.v, B.y.v, false, cx, cy);
    if (!center) return;
    // mean-value form: corner(c) + corner'(box) (S0 - c), with F' = T_k R_k, B' = T_{k+1} R_{k+1}
    Ball c0x[4], c0y[4], c1x[4], c1y[4], fx, fy, bx, by;
    arb_ptr p0x[4], p0y[4], p1x[4], p1y[4];
    for (int i = 0; i < 4; ++i) { p0x[i] = c0x[i].v; p0y[i] = c0y[i].v; p1x[i] = c1x[i].v; p1y[i] = c1y[i].v; }
    const PathPt &Fc = center->pt[k], &Bc = center->pt[k + 1];
    corners_from(m, k, Fc.x.v, Fc.y.v, Bc.x.v, Bc.y.v, false, p0x, p0y);
    arb_mul(fx.v, F.tx.v, box.R[k].v, prec);
    arb_mul(fy.v, F.ty.v, box.R[k].v, prec);
    arb_mul(bx.v, B.tx.v, box.R[k + 1].v, prec);
    arb_mul(by.v, B.ty.v, box.R[k + 1].v, prec);
    corners_from(m, k, fx.v, fy.v, bx.v, by.v, true, p1x, p1y);
    if (form) {
        arb_srcptr a[4], b[4], c[4], d[4];
        for (int i = 0; i < 4; ++i) { a[i] = p0x[i]; b[i] = p0y[i]; c[i] = p1x[i]; d[i] = p1y[i]; }
        corner_mv_set(*form, a, b, c, d, dev);
    }
    for (int i = 0; i < 4; ++i) {
        Ball mx, my, ix, iy;
        arb_mul(mx.v, c1x[i].v, dev, prec);
        arb_add(mx.v, mx.v, c0x[i].v, prec);
        arb_mul(my.v, c1y[i].v, dev, prec);
        arb_add(my.v, my.v, c0y[i].v, prec);
        meet(cx[i], mx.v, prec);
        meet(cy[i], my.v, prec);
    }
}


}  // namespace dv
