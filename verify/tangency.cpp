// tangency.cpp - jets of the spiral chain and the local extremum lemma (the
// derivation is in tangency.h).
#include "tangency.h"
#include <algorithm>
#include <cmath>

namespace dv {
namespace {

void jet_sub(Jet &o, const Jet &a, const Jet &b, slong prec)
{
    arb_sub(o.v.v, a.v.v, b.v.v, prec);
    arb_sub(o.d.v, a.d.v, b.d.v, prec);
    arb_sub(o.dd.v, a.dd.v, b.dd.v, prec);
}
// o = a b: (ab)' = a'b + ab', (ab)'' = a''b + 2a'b' + ab''
void jet_mul(Jet &o, const Jet &a, const Jet &b, slong prec)
{
    Ball v, d, dd, t;
    arb_mul(v.v, a.v.v, b.v.v, prec);
    arb_mul(d.v, a.d.v, b.v.v, prec);
    arb_addmul(d.v, a.v.v, b.d.v, prec);
    arb_mul(dd.v, a.dd.v, b.v.v, prec);
    arb_addmul(dd.v, a.v.v, b.dd.v, prec);
    arb_mul(t.v, a.d.v, b.d.v, prec);
    arb_mul_2exp_si(t.v, t.v, 1);
    arb_add(dd.v, dd.v, t.v, prec);
    arb_swap(o.v.v, v.v);
    arb_swap(o.d.v, d.v);
    arb_swap(o.dd.v, dd.v);
}

}  // namespace

bool chain_jets(const BallModel &m, const BallState &st, int K, std::vector<Jet> &hx, std::vector<Jet> &hy, std::string &why)
{
    using namespace detail;
    const slong prec = m.prec;
    if (K < 0 || K + 1 > (int)st.theta.size() || K > (int)st.delta.size()) { why = "the chain is shorter than the benches asked for"; return false; }
    std::vector<Jet> th(K + 1);
    arb_set(th[0].v.v, st.theta[0].v);
    arb_one(th[0].d.v);
    arb_zero(th[0].dd.v);
    Ball h, s, s2, sd, cd, gt, gd, gtt, gtd, gdd, a, t, d1, d2;
    for (int j = 0; j < K; ++j) {
        const arb_struct *T = st.theta[j].v, *D = st.delta[j].v;
        arb_mul_2exp_si(h.v, D, -1);
        arb_sin(s.v, h.v, prec);
        arb_sqr(s2.v, s.v, prec);
        arb_sin_cos(sd.v, cd.v, D, prec);
        link_g_th(gt.v, T, D, prec);
        link_g_delta(gd.v, T, D, prec);
        if (!arb_is_positive(gd.v)) { why = "link " + std::to_string(j) + ": g_delta not proven positive"; return false; }
        // g_tt = 8 S2
        arb_mul_2exp_si(gtt.v, s2.v, 3);
        // g_td = 4 S2 + 2 (2 theta + delta) sin delta
        arb_mul_2exp_si(a.v, T, 1);
        arb_add(a.v, a.v, D, prec);
        arb_mul(a.v, a.v, sd.v, prec);
        arb_mul_2exp_si(a.v, a.v, 1);
        arb_mul_2exp_si(gtd.v, s2.v, 2);
        arb_add(gtd.v, gtd.v, a.v, prec);
        // g_dd = 2 + 4 theta sin delta + 2 theta (theta + delta) cos delta
        arb_mul(gdd.v, T, sd.v, prec);
        arb_mul_2exp_si(gdd.v, gdd.v, 2);
        arb_add(a.v, T, D, prec);
        arb_mul(a.v, a.v, T, prec);
        arb_mul(a.v, a.v, cd.v, prec);
        arb_mul_2exp_si(a.v, a.v, 1);
        arb_add(gdd.v, gdd.v, a.v, prec);
        arb_add_ui(gdd.v, gdd.v, 2, prec);
        const arb_struct *T1 = th[j].d.v, *T2 = th[j].dd.v;
        // delta' = -g_t theta' / g_d
        arb_mul(d1.v, gt.v, T1, prec);
        arb_div(d1.v, d1.v, gd.v, prec);
        arb_neg(d1.v, d1.v);
        // delta'' = -(g_tt theta'^2 + 2 g_td theta' delta' + g_dd delta'^2 + g_t theta'') / g_d
        arb_sqr(t.v, T1, prec);
        arb_mul(d2.v, gtt.v, t.v, prec);
        arb_mul(t.v, T1, d1.v, prec);
        arb_mul(t.v, t.v, gtd.v, prec);
        arb_mul_2exp_si(t.v, t.v, 1);
        arb_add(d2.v, d2.v, t.v, prec);
        arb_sqr(t.v, d1.v, prec);
        arb_addmul(d2.v, gdd.v, t.v, prec);
        arb_addmul(d2.v, gt.v, T2, prec);
        arb_div(d2.v, d2.v, gd.v, prec);
        arb_neg(d2.v, d2.v);
        arb_set(th[j + 1].v.v, st.theta[j + 1].v);
        arb_add(th[j + 1].d.v, T1, d1.v, prec);
        arb_add(th[j + 1].dd.v, T2, d2.v, prec);
    }
    // P = b theta (cos, sin): P' = P_t theta', P'' = P_tt theta'^2 + P_t theta''
    // x_t = b (cos - theta sin), x_tt = b (-2 sin - theta cos)
    // y_t = b (sin + theta cos), y_tt = b (2 cos - theta sin)
    hx.assign(K + 1, Jet());
    hy.assign(K + 1, Jet());
    Ball sn, cs, xt, yt, xtt, ytt, q;
    for (int j = 0; j <= K; ++j) {
        const arb_struct *T = st.theta[j].v;
        arb_sin_cos(sn.v, cs.v, T, prec);
        arb_mul(a.v, T, sn.v, prec);
        arb_mul(t.v, T, cs.v, prec);
        arb_sub(xt.v, cs.v, a.v, prec);
        arb_add(yt.v, sn.v, t.v, prec);
        arb_mul_2exp_si(xtt.v, sn.v, 1);
        arb_add(xtt.v, xtt.v, t.v, prec);
        arb_neg(xtt.v, xtt.v);
        arb_mul_2exp_si(ytt.v, cs.v, 1);
        arb_sub(ytt.v, ytt.v, a.v, prec);
        arb_mul(xt.v, xt.v, m.b.v, prec);
        arb_mul(yt.v, yt.v, m.b.v, prec);
        arb_mul(xtt.v, xtt.v, m.b.v, prec);
        arb_mul(ytt.v, ytt.v, m.b.v, prec);
        arb_set(hx[j].v.v, st.x[j].v);
        arb_set(hy[j].v.v, st.y[j].v);
        arb_mul(hx[j].d.v, xt.v, th[j].d.v, prec);
        arb_mul(hy[j].d.v, yt.v, th[j].d.v, prec);
        arb_sqr(q.v, th[j].d.v, prec);
        arb_mul(hx[j].dd.v, xtt.v, q.v, prec);
        arb_addmul(hx[j].dd.v, xt.v, th[j].dd.v, prec);
        arb_mul(hy[j].dd.v, ytt.v, q.v, prec);
        arb_addmul(hy[j].dd.v, yt.v, th[j].dd.v, prec);
        if (!arb_is_finite(hx[j].dd.v) || !arb_is_finite(hy[j].dd.v)) { why = "a handle's jet is not finite"; return false; }
    }
    return true;
}

void bench_jets(const BallModel &m, const std::vector<Jet> &hx, const std::vector<Jet> &hy, int k, BenchJets &out)
{
    // the corner map is linear in the two handles (ball.h), so it maps values,
    // first and second derivatives alike
    arb_ptr px[4], py[4];
    for (int i = 0; i < 4; ++i) { px[i] = out.x[i].v.v; py[i] = out.y[i].v.v; }
    detail::corners_from(m, k, hx[k].v.v, hy[k].v.v, hx[k + 1].v.v, hy[k + 1].v.v, false, px, py);
    for (int i = 0; i < 4; ++i) { px[i] = out.x[i].d.v; py[i] = out.y[i].d.v; }
    detail::corners_from(m, k, hx[k].d.v, hy[k].d.v, hx[k + 1].d.v, hy[k + 1].d.v, true, px, py);
    for (int i = 0; i < 4; ++i) { px[i] = out.x[i].dd.v; py[i] = out.y[i].dd.v; }
    detail::corners_from(m, k, hx[k].dd.v, hy[k].dd.v, hx[k + 1].dd.v, hy[k + 1].dd.v, true, px, py);
}

bool taylor_lower_bound(arf_t out, const arb_t F0, const arb_t F1, const arb_t F2, const arb_t hlo, const arb_t hhi, slong prec)
{
    if (!arb_is_finite(F0) || !arb_is_finite(F1) || !arb_is_finite(F2) || !arb_is_finite(hlo) || !arb_is_finite(hhi))
        return false;
    // m must lie in S (hlo <= 0 <= hhi): Taylor's xi lies between m and s, and F2
    // encloses f'' over S only
    if (!arb_is_nonpositive(hlo) || !arb_is_nonnegative(hhi)) return false;
    // c: an exact lower bound of f''/2 over S
    Ball c, q, t, H;
    arf_t lb;
    arf_init(lb);
    arb_get_lbound_arf(lb, F2, prec);
    arb_set_arf(c.v, lb);
    arb_mul_2exp_si(c.v, c.v, -1);
    // phi(h) = F0 + F1 h + c h^2 at both ends of H (balls holding the true ends)
    auto phi = [&](arb_t o, const arb_t h) {
        Ball s;
        arb_sqr(s.v, h, prec);
        arb_mul(s.v, s.v, c.v, prec);
        arb_mul(o, F1, h, prec);
        arb_add(o, o, s.v, prec);
        arb_add(o, o, F0, prec);
    };
    phi(q.v, hlo);
    arb_get_lbound_arf(out, q.v, prec);
    phi(q.v, hhi);
    arb_get_lbound_arf(lb, q.v, prec);
    if (arf_cmp(lb, out) < 0) arf_set(out, lb);
    if (arb_is_positive(c.v)) {
        // the vertex -F1/(2c): if it can lie in H, phi there is F0 - F1^2/(4c)
        arb_union(H.v, hlo, hhi, prec);
        arb_div(t.v, F1, c.v, prec);
        arb_mul_2exp_si(t.v, t.v, -1);
        arb_neg(t.v, t.v);
        if (arb_overlaps(t.v, H.v)) {
            arb_sqr(t.v, F1, prec);
            arb_div(t.v, t.v, c.v, prec);
            arb_mul_2exp_si(t.v, t.v, -2);
            arb_sub(q.v, F0, t.v, prec);
            arb_get_lbound_arf(lb, q.v, prec);
            if (arf_cmp(lb, out) < 0) arf_set(out, lb);
        }
    }
    arf_clear(lb);
    return arf_is_finite(out);
}

void edge_function(const BenchJets J[2], int owner, int edge, int corner, Jet &f, slong prec)
{
    const BenchJets &E = J[owner], &C = J[1 - owner];
    // orientation sigma of the owner: the sign of cross(C1 - C0, C2 - C1) at the
    // jets' values. A rigid bench keeps its orientation, and the corner map fixes
    // it (the bench's corners are F + a u + b u^perp with constant a, b), so the
    // sign proven at the enclosures is the sign everywhere.
    Ball ux, uy, vx, vy, cr;
    arb_sub(ux.v, E.x[1].v.v, E.x[0].v.v, prec);
    arb_sub(uy.v, E.y[1].v.v, E.y[0].v.v, prec);
    arb_sub(vx.v, E.x[2].v.v, E.x[1].v.v, prec);
    arb_sub(vy.v, E.y[2].v.v, E.y[1].v.v, prec);
    arb_mul(cr.v, ux.v, vy.v, prec);
    arb_submul(cr.v, uy.v, vx.v, prec);
    int sigma = arb_is_positive(cr.v) ? 1 : arb_is_negative(cr.v) ? -1 : 0;
    const int e1 = (edge + 1) & 3;
    Jet U[2], V[2], a, b;
    jet_sub(U[0], E.x[e1], E.x[edge], prec);
    jet_sub(U[1], E.y[e1], E.y[edge], prec);
    jet_sub(V[0], C.x[corner], E.x[edge], prec);
    jet_sub(V[1], C.y[corner], E.y[edge], prec);
    // f = -sigma (U_x V_y - U_y V_x) = sigma (U_y V_x - U_x V_y)
    jet_mul(a, U[1], V[0], prec);
    jet_mul(b, U[0], V[1], prec);
    jet_sub(f, a, b, prec);
    if (sigma < 0) {
        arb_neg(f.v.v, f.v.v);
        arb_neg(f.d.v, f.d.v);
        arb_neg(f.dd.v, f.dd.v);
    } else if (sigma == 0) {
        // orientation not proven: nothing is claimed
        arb_indeterminate(f.v.v);
        arb_indeterminate(f.d.v);
        arb_indeterminate(f.dd.v);
    }
}

EdgeLemma separate_by_edge(const BenchJets box[2], const BenchJets point[2], const arb_t hlo, const arb_t hhi, int owner,
                           int edge, slong prec)
{
    EdgeLemma out;
    out.owner = owner;
    out.edge = edge;
    if (owner < 0 || owner > 1 || edge < 0 || edge > 3) { out.why = "no such edge"; return out; }
    arf_t lb, best, worst;
    arf_init(lb);
    arf_init(best);
    arf_init(worst);
    arf_pos_inf(worst);
    bool ok = true;
    for (int i = 0; i < 4 && ok; ++i) {
        Jet fb, fp;
        edge_function(box, owner, edge, i, fb, prec);
        edge_function(point, owner, edge, i, fp, prec);
        // two sound lower bounds: the plain enclosure over S, and the lemma's
        arb_get_lbound_arf(best, fb.v.v, prec);
        if (!arf_is_finite(best)) arf_neg_inf(best);
        if (taylor_lower_bound(lb, fp.v.v, fp.d.v, fb.dd.v, hlo, hhi, prec) && arf_cmp(lb, best) > 0) arf_set(best, lb);
        if (arf_cmp(best, worst) < 0) {
            arf_set(worst, best);
            out.corner = i;
        }
        if (!(arf_sgn(best) > 0)) ok = false;
    }
    out.gap = arf_get_d(worst, ARF_RND_FLOOR);
    if (ok) out.separated = true;
    else {
        char buf[200];
        snprintf(buf, sizeof buf, "the second-order bound for corner %d against edge %d-%d of bench %s is %.3g, not positive",
                 out.corner, edge, (edge + 1) & 3, owner ? "B" : "A", out.gap);
        out.why = buf;
    }
    arf_clear(lb);
    arf_clear(best);
    arf_clear(worst);
    return out;
}

EdgeChoice choose_edge(const BenchJets point[2])
{
    EdgeChoice ch;
    double best = -INFINITY;
    for (int owner = 0; owner < 2; ++owner)
        for (int e = 0; e < 4; ++e) {
            double worst = INFINITY;
            int wc = -1;
            Jet f;
            double fv[4] = {0, 0, 0, 0}, dv[4] = {0, 0, 0, 0}, ddv[4] = {0, 0, 0, 0};
            for (int i = 0; i < 4; ++i) {
                edge_function(point, owner, e, i, f, 64);
                fv[i] = ball_mid(f.v.v);
                dv[i] = ball_mid(f.d.v);
                ddv[i] = ball_mid(f.dd.v);
                if (!std::isfinite(fv[i])) fv[i] = -INFINITY;
                if (fv[i] < worst) { worst = fv[i]; wc = i; }
            }
            if (worst > best) {
                best = worst;
                ch.owner = owner;
                ch.edge = e;
                ch.corner = wc;
                ch.f = fv[wc];
                ch.df = dv[wc];
                ch.ddf = ddv[wc];
            }
        }
    if (ch.owner < 0) return ch;
    // where does the closest corner's foot fall on the edge? off its ends (or at
    // them) the closest features are two corners
    const BenchJets &E = point[ch.owner], &C = point[1 - ch.owner];
    int e0 = ch.edge, e1 = (ch.edge + 1) & 3;
    double px = ball_mid(E.x[e0].v.v), py = ball_mid(E.y[e0].v.v);
    double ux = ball_mid(E.x[e1].v.v) - px, uy = ball_mid(E.y[e1].v.v) - py;
    double cx = ball_mid(C.x[ch.corner].v.v) - px, cy = ball_mid(C.y[ch.corner].v.v) - py;
    double L2 = ux * ux + uy * uy, tpar = L2 > 0 ? (cx * ux + cy * uy) / L2 : 0;
    ch.corner_corner = !(tpar > 1e-3 && tpar < 1 - 1e-3);
    return ch;
}

namespace {

// the chain and jets of benches k and mm at the head-angle ball th0 (a point or a box)
bool pair_jets(const BallModel &m, const arb_t th0, double hint_theta, int k, int mm, BenchJets J[2], dragon_state_t *ds,
               std::string &why)
{
    if (dragon_chain_solve(&m.dbl, hint_theta, -1.0, ds) != DRAGON_OK) { why = "the solver's chain failed"; return false; }
    int K = std::max(k, mm) + 1;
    BallState st;
    if (!ball_chain(m, th0, ds->theta, st, why, nullptr, K)) return false;
    std::vector<Jet> hx, hy;
    if (!chain_jets(m, st, K, hx, hy, why)) return false;
    bench_jets(m, hx, hy, k, J[0]);
    bench_jets(m, hx, hy, mm, J[1]);
    return true;
}

struct StateGuard {
    dragon_state_t *p;
    explicit StateGuard(int n) : p(dragon_state_alloc(n)) {}
    ~StateGuard() { dragon_state_free(p); }
};

}  // namespace

bool closest_approach(const BallModel &m, double lo, double hi, double th0, int k, int mm, arb_t th_out, arb_t f_out,
                      EdgeChoice *choice)
{
    const slong prec = m.prec;
    if (k < 0 || mm < 0 || std::abs(k - mm) < 2 || std::max(k, mm) >= m.N) return false;
    StateGuard ds(m.dbl.benches);
    if (!ds.p) return false;
    std::string why;
    Ball th, step, f1, f2;
    arb_set_d(th.v, th0);
    BenchJets J[2];
    EdgeChoice ch;
    for (int it = 0; it < 12; ++it) {
        if (!pair_jets(m, th.v, ball_mid(th.v), k, mm, J, ds.p, why)) return false;
        if (it == 0) {
            ch = choose_edge(J);
            if (ch.owner < 0) return false;
        }
        Jet f;
        edge_function(J, ch.owner, ch.edge, ch.corner, f, prec);
        // Newton on f' = 0 (midpoints: a candidate point only)
        arb_get_mid_arb(f1.v, f.d.v);
        arb_get_mid_arb(f2.v, f.dd.v);
        arb_set(f_out, f.v.v);
        if (!arb_is_nonzero(f2.v)) return false;
        arb_div(step.v, f1.v, f2.v, prec);
        arb_get_mid_arb(step.v, step.v);
        arb_sub(th.v, th.v, step.v, prec);
        arb_get_mid_arb(th.v, th.v);
        double t = ball_mid(th.v);
        if (!(t >= lo && t <= hi)) return false;
        if (arb_is_zero(step.v) || arf_cmpabs_2exp_si(arb_midref(step.v), -(prec - 8)) < 0) break;
    }
    // f at the final point
    if (!pair_jets(m, th.v, ball_mid(th.v), k, mm, J, ds.p, why)) return false;
    Jet f;
    edge_function(J, ch.owner, ch.edge, ch.corner, f, prec);
    arb_set(f_out, f.v.v);
    arb_set(th_out, th.v);
    if (choice) *choice = ch;
    return true;
}

EdgeLemma tangency_separate(const BallModel &m, double lo, double hi, int k, int mm)
{
    EdgeLemma out;
    const slong prec = m.prec;
    if (k < 0 || mm < 0 || std::abs(k - mm) < 2 || std::max(k, mm) >= m.N || !(lo <= hi)) {
        out.why = "not a pair of benches two apart over a box";
        return out;
    }
    StateGuard ds(m.dbl.benches);
    if (!ds.p) { out.why = "out of memory"; return out; }
    // where to expand: Newton on f' of the closest corner against the best edge,
    // started at the box's middle and kept inside it (any point of S is sound)
    double c = 0.5 * (lo + hi);
    Ball mth, a, b, S, hlo, hhi;
    BenchJets P[2], B[2];
    arb_set_d(mth.v, c);
    if (!pair_jets(m, mth.v, c, k, mm, P, ds.p, out.why)) return out;
    EdgeChoice ch = choose_edge(P);
    if (ch.owner < 0) { out.why = "no edge to try"; return out; }
    double mpt = c;
    for (int it = 0; it < 4; ++it) {
        if (!(ch.ddf > 0)) {
            // no minimum inside: the end where f is least (a crossing)
            mpt = ch.df > 0 ? lo : hi;
            break;
        }
        double nx = mpt - ch.df / ch.ddf;
        nx = std::min(hi, std::max(lo, nx));
        if (nx == mpt) break;
        mpt = nx;
        arb_set_d(mth.v, mpt);
        if (!pair_jets(m, mth.v, mpt, k, mm, P, ds.p, out.why)) return out;
        Jet f;
        edge_function(P, ch.owner, ch.edge, ch.corner, f, 64);
        ch.df = ball_mid(f.d.v);
        ch.ddf = ball_mid(f.dd.v);
    }
    arb_set_d(mth.v, mpt);
    if (!pair_jets(m, mth.v, mpt, k, mm, P, ds.p, out.why)) return out;
    arb_set_d(a.v, lo);
    arb_set_d(b.v, hi);
    arb_union(S.v, a.v, b.v, prec);
    if (!pair_jets(m, S.v, c, k, mm, B, ds.p, out.why)) return out;
    arb_sub(hlo.v, a.v, mth.v, prec);
    arb_sub(hhi.v, b.v, mth.v, prec);
    out = separate_by_edge(B, P, hlo.v, hhi.v, ch.owner, ch.edge, prec);
    out.point = mpt;
    if (!out.separated) {
        Jet f;
        edge_function(P, ch.owner, ch.edge, ch.corner, f, prec);
        out.negative_at_point = arb_is_negative(f.v.v);
    }
    if (!out.separated && ch.corner_corner)
        out.why = "the closest features are two corners (corner against corner): the lemma needs a corner against an edge; " +
                  out.why;
    return out;
}

namespace {
// The secant method on midpoints (a candidate only): from pa, pb with f(pa) = fa and
// f(pb) = fb, pb <- pb - fb (pb - pa) / (fb - fa) until the step is below 2^-(prec - 12),
// or 40 steps, or fb = fa. f(p, out) false, or keep(pb) false, stops it with false.
template <class F, class K> bool secant_mid(Ball &pa, Ball &pb, Ball &fa, Ball &fb, slong prec, F &&f, K &&keep)
{
    Ball t, num;
    for (int it = 0; it < 40; ++it) {
        arb_get_mid_arb(fa.v, fa.v);
        arb_get_mid_arb(fb.v, fb.v);
        arb_sub(t.v, fb.v, fa.v, prec);
        if (!arb_is_nonzero(t.v)) break;
        arb_sub(num.v, pb.v, pa.v, prec);
        arb_mul(num.v, num.v, fb.v, prec);
        arb_div(num.v, num.v, t.v, prec);
        arb_get_mid_arb(num.v, num.v);
        arb_swap(pa.v, pb.v);
        arb_swap(fa.v, fb.v);
        arb_sub(pb.v, pa.v, num.v, prec);
        arb_get_mid_arb(pb.v, pb.v);
        if (!keep(pb) || !f(pb.v, fb.v)) return false;
        if (arb_is_zero(num.v) || arf_cmpabs_2exp_si(arb_midref(num.v), -(prec - 12)) < 0) break;
    }
    return true;
}
}  // namespace

bool critical_pitch(const BallModel &base, double th_hint, double p0, double p1, int k, int mm, arb_t p_out, arb_t th_out,
                    std::string &why)
{
    const slong prec = base.prec;
    BallModel m = base;
    Ball pa, pb, fa, fb, th;
    auto fmin = [&](const arb_t p, arb_t f) {
        ball_model_set_pitch(m, p);
        return closest_approach(m, th_hint - 0.5, th_hint + 0.5, th_hint, k, mm, th.v, f);
    };
    arb_set_d(pa.v, p0);
    arb_set_d(pb.v, p1);
    if (!fmin(pa.v, fa.v) || !fmin(pb.v, fb.v)) { why = "the closest approach was not found at the bracket's ends"; return false; }
    th_hint = ball_mid(th.v);
    auto step = [&](const arb_t p, arb_t f) {  // each step's closest approach starts at the last one's
        if (!fmin(p, f)) return false;
        th_hint = ball_mid(th.v);
        return true;
    };
    if (!secant_mid(pa, pb, fa, fb, prec, step, [](const Ball &) { return true; })) {
        why = "the closest approach was lost during the secant iteration";
        return false;
    }
    arb_set(p_out, pb.v);
    arb_set(th_out, th.v);
    return true;
}

namespace {
// The signed clearance of corner ch.corner to edge ch.edge (the feature pair chosen by
// choose_edge at the first call, when *chosen is false, and kept after) at head angle th.
bool edge_clearance(const BallModel &m, const arb_t th, int k, int mm, dragon_state_t *ds, EdgeChoice &ch, bool &chosen,
                    arb_t f_out, std::string &why)
{
    BenchJets J[2];
    if (!pair_jets(m, th, ball_mid(th), k, mm, J, ds, why)) return false;
    if (!chosen) {
        ch = choose_edge(J);
        if (ch.owner < 0) { why = "no edge to follow"; return false; }
        chosen = true;
    }
    Jet e;
    edge_function(J, ch.owner, ch.edge, ch.corner, e, m.prec);
    arb_set(f_out, e.v.v);
    return true;
}
}  // namespace

bool clearance_at(const BallModel &m, const arb_t th, int k, int mm, arb_t f_out)
{
    if (k < 0 || mm < 0 || std::abs(k - mm) < 2 || std::max(k, mm) >= m.N) return false;
    StateGuard ds(m.dbl.benches);
    if (!ds.p) return false;
    std::string why;
    EdgeChoice ch;
    bool chosen = false;
    return edge_clearance(m, th, k, mm, ds.p, ch, chosen, f_out, why);
}

bool arrival_pitch(const BallModel &base, const arb_t R, double p0, double p1, int k, int mm, arb_t p_out, std::string &why)
{
    const slong prec = base.prec;
    if (k < 0 || mm < 0 || std::abs(k - mm) < 2 || std::max(k, mm) >= base.N) { why = "not a pair two apart"; return false; }
    BallModel m = base;
    StateGuard ds(m.dbl.benches);
    if (!ds.p) { why = "out of memory"; return false; }
    Ball pa, pb, fa, fb, th;
    EdgeChoice ch;
    bool chosen = false;
    // f at the head's arrival, theta_R = R / b, for one edge and corner throughout
    auto g = [&](const arb_t p, arb_t f) {
        ball_model_set_pitch(m, p);
        arb_div(th.v, R, m.b.v, prec);
        return edge_clearance(m, th.v, k, mm, ds.p, ch, chosen, f, why);
    };
    arb_set_d(pa.v, p0);
    arb_set_d(pb.v, p1);
    if (!g(pa.v, fa.v) || !g(pb.v, fb.v)) return false;
    auto near = [&](const Ball &q) {
        if (std::fabs(ball_mid(q.v) - 0.5 * (p0 + p1)) < 1e-4) return true;
        why = "the secant left the solver's bracket";
        return false;
    };
    if (!secant_mid(pa, pb, fa, fb, prec, g, near)) return false;
    arb_set(p_out, pb.v);
    return true;
}

bool contact_instant(const BallModel &m, double th_hint, int k, int mm, arb_t t_out, arb_t th_out, std::string &why)
{
    const slong prec = m.prec;
    if (k < 0 || mm < 0 || std::abs(k - mm) < 2 || std::max(k, mm) >= m.N) { why = "not a pair two apart"; return false; }
    StateGuard ds(m.dbl.benches);
    if (!ds.p) { why = "out of memory"; return false; }
    Ball th, step;
    arb_set_d(th.v, th_hint);
    BenchJets J[2];
    if (!pair_jets(m, th.v, th_hint, k, mm, J, ds.p, why)) return false;
    EdgeChoice ch = choose_edge(J);
    if (ch.owner < 0) { why = "no edge to follow"; return false; }
    for (int it = 0; it < 40; ++it) {
        if (!pair_jets(m, th.v, ball_mid(th.v), k, mm, J, ds.p, why)) return false;
        Jet f;
        edge_function(J, ch.owner, ch.edge, ch.corner, f, prec);
        Ball f0, f1;
        arb_get_mid_arb(f0.v, f.v.v);
        arb_get_mid_arb(f1.v, f.d.v);
        if (!arb_is_nonzero(f1.v)) { why = "f' vanishes: not a crossing"; return false; }
        arb_div(step.v, f0.v, f1.v, prec);
        arb_get_mid_arb(step.v, step.v);
        arb_sub(th.v, th.v, step.v, prec);
        arb_get_mid_arb(th.v, th.v);
        if (!(std::fabs(ball_mid(th.v) - th_hint) < 0.1)) { why = "Newton left the contact"; return false; }
        if (arb_is_zero(step.v) || arf_cmpabs_2exp_si(arb_midref(step.v), -(prec - 12)) < 0) break;
    }
    // t = (S(theta_start) - S(theta)) / v
    Ball s0, s1;
    detail::arclength(s0.v, m.b.v, m.theta0.v, prec);
    detail::arclength(s1.v, m.b.v, th.v, prec);
    arb_sub(s0.v, s0.v, s1.v, prec);
    arb_div(s0.v, s0.v, m.v.v, prec);
    arb_get_mid_arb(t_out, s0.v);
    arb_set(th_out, th.v);
    return true;
}

}  // namespace dv
