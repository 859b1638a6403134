// pitch_jet.cpp - overlap over a pitch box in coordinates moving with the benches
// (the lemma and the certificate are in pitch_jet.h).
#include "pitch_jet.h"
#include "fast.h"
#include <algorithm>
#include <cmath>
#include <sstream>

namespace dv {


bool pitch_forms(const BallModel &base, const arb_t pitch, const arb_t theta0, const double *hints, int n_benches,
                 const int *benches, PitchForm *out, std::string &why)
{
    using namespace detail;
    const slong prec = base.prec;
    int K = 0;  // benches 0 .. K-1 move the ones asked for (the chain runs from the head)
    for (int i = 0; i < n_benches; ++i) {
        if (benches[i] < 0 || benches[i] >= base.N) { why = "no such bench"; return false; }
        K = std::max(K, benches[i] + 1);
    }
    Ball pc, dev;
    arb_get_mid_arb(pc.v, pitch);
    arb_sub(dev.v, pitch, pc.v, prec);
    BallModel mc = base, mb = base;
    ball_model_set_pitch(mc, pc.v);
    ball_model_set_pitch(mb, pitch);
    mc.N = mb.N = K;
    BallState sc, sb;
    if (!ball_chain(mc, theta0, hints, sc, why) || !ball_chain(mb, theta0, hints, sb, why)) return false;
    // theta_j' over the box (pitch_jet.h): theta_0' = 0,
    // theta_{j+1}' = theta_j' (1 - g_theta / g_delta) + D2' / g_delta, D2' = -2 D2 / p
    std::vector<Ball> dth(K + 1);
    arb_zero(dth[0].v);
    Ball gth, gd, t, dD2;
    for (int j = 0; j < K; ++j) {
        const arb_struct *D2 = mb.D2(j);
        link_g_th(gth.v, sb.theta[j].v, sb.delta[j].v, prec);
        link_g_delta(gd.v, sb.theta[j].v, sb.delta[j].v, prec);
        if (!arb_is_positive(gd.v)) { why = "g_delta not proven positive over the pitch box"; return false; }
        arb_div(t.v, gth.v, gd.v, prec);
        arb_sub_ui(t.v, t.v, 1, prec);
        arb_neg(t.v, t.v);
        arb_mul(dth[j + 1].v, dth[j].v, t.v, prec);
        arb_mul_2exp_si(dD2.v, D2, 1);
        arb_neg(dD2.v, dD2.v);
        arb_div(dD2.v, dD2.v, pitch, prec);
        arb_div(dD2.v, dD2.v, gd.v, prec);
        arb_add(dth[j + 1].v, dth[j + 1].v, dD2.v, prec);
    }
    // P_j' = theta_j (cos, sin) / (2 pi) + P'(Theta_j) theta_j'
    Ball inv2pi;
    arb_mul_2exp_si(inv2pi.v, mb.pi.v, 1);
    arb_inv(inv2pi.v, inv2pi.v, prec);
    std::vector<Ball> dx(K + 1), dy(K + 1);
    for (int j = 0; j <= K; ++j) {
        Ball ax, ay, bx, by;
        spiral_point(ax.v, ay.v, inv2pi.v, sb.theta[j].v, prec);
        spiral_dpoint(bx.v, by.v, mb.b.v, sb.theta[j].v, prec);
        arb_mul(bx.v, bx.v, dth[j].v, prec);
        arb_mul(by.v, by.v, dth[j].v, prec);
        arb_add(dx[j].v, ax.v, bx.v, prec);
        arb_add(dy[j].v, ay.v, by.v, prec);
    }
    // corners at the centre pitch and their derivatives over the box
    for (int q = 0; q < n_benches; ++q) {
        int b = benches[q];
        PitchForm &f = out[q];
        arb_set(f.pc.v, pc.v);
        arb_set(f.dev.v, dev.v);
        arb_ptr p0x[4], p0y[4], p1x[4], p1y[4];
        for (int i = 0; i < 4; ++i) { p0x[i] = f.c0x[i].v; p0y[i] = f.c0y[i].v; p1x[i] = f.c1x[i].v; p1y[i] = f.c1y[i].v; }
        corners_from(mc, b, sc.x[b].v, sc.y[b].v, sc.x[b + 1].v, sc.y[b + 1].v, false, p0x, p0y);
        corners_from(mb, b, dx[b].v, dy[b].v, dx[b + 1].v, dy[b + 1].v, true, p1x, p1y);
    }
    return true;
}

GeoResult corner_inside_over_pitch_box(const PitchForm F[2], int k, int m, slong prec)
{
    GeoResult g;
    const arb_struct *dev = F[0].dev.v;
    // corner values over the box: c0 + c1 dev
    Ball vx[2][4], vy[2][4];
    for (int q = 0; q < 2; ++q)
        for (int i = 0; i < 4; ++i) {
            arb_mul(vx[q][i].v, F[q].c1x[i].v, dev, prec);
            arb_add(vx[q][i].v, vx[q][i].v, F[q].c0x[i].v, prec);
            arb_mul(vy[q][i].v, F[q].c1y[i].v, dev, prec);
            arb_add(vy[q][i].v, vy[q][i].v, F[q].c0y[i].v, prec);
        }
    for (int owner = 0; owner < 2; ++owner) {
        const int o = owner, c = 1 - owner;
        // the owner's orientation, proven at the centre pitch (a rigid bench keeps it)
        Ball ux, uy, wx, wy, cr;
        arb_sub(ux.v, F[o].c0x[1].v, F[o].c0x[0].v, prec);
        arb_sub(uy.v, F[o].c0y[1].v, F[o].c0y[0].v, prec);
        arb_sub(wx.v, F[o].c0x[2].v, F[o].c0x[1].v, prec);
        arb_sub(wy.v, F[o].c0y[2].v, F[o].c0y[1].v, prec);
        arb_mul(cr.v, ux.v, wy.v, prec);
        arb_submul(cr.v, uy.v, wx.v, prec);
        const int sigma = arb_is_positive(cr.v) ? 1 : arb_is_negative(cr.v) ? -1 : 0;
        if (!sigma) continue;
        for (int i = 0; i < 4; ++i) {
            bool inside = true;
            double least = INFINITY;
            for (int e = 0; e < 4 && inside; ++e) {
                const int e1 = (e + 1) & 3;
                // U = q - p, V = c_i - p: centre values, box values, derivatives
                Ball U0x, U0y, V0x, V0y, UBx, UBy, VBx, VBy, U1x, U1y, V1x, V1y, h0, h1, t, h;
                arb_sub(U0x.v, F[o].c0x[e1].v, F[o].c0x[e].v, prec);
                arb_sub(U0y.v, F[o].c0y[e1].v, F[o].c0y[e].v, prec);
                arb_sub(V0x.v, F[c].c0x[i].v, F[o].c0x[e].v, prec);
                arb_sub(V0y.v, F[c].c0y[i].v, F[o].c0y[e].v, prec);
                arb_sub(UBx.v, vx[o][e1].v, vx[o][e].v, prec);
                arb_sub(UBy.v, vy[o][e1].v, vy[o][e].v, prec);
                arb_sub(VBx.v, vx[c][i].v, vx[o][e].v, prec);
                arb_sub(VBy.v, vy[c][i].v, vy[o][e].v, prec);
                arb_sub(U1x.v, F[o].c1x[e1].v, F[o].c1x[e].v, prec);
                arb_sub(U1y.v, F[o].c1y[e1].v, F[o].c1y[e].v, prec);
                arb_sub(V1x.v, F[c].c1x[i].v, F[o].c1x[e].v, prec);
                arb_sub(V1y.v, F[c].c1y[i].v, F[o].c1y[e].v, prec);
                // h = cross(U, V) = Ux Vy - Uy Vx at the centre, h' over the box
                arb_mul(h0.v, U0x.v, V0y.v, prec);
                arb_submul(h0.v, U0y.v, V0x.v, prec);
                arb_mul(h1.v, U1x.v, VBy.v, prec);
                arb_addmul(h1.v, UBx.v, V1y.v, prec);
                arb_submul(h1.v, U1y.v, VBx.v, prec);
                arb_submul(h1.v, UBy.v, V1x.v, prec);
                arb_mul(t.v, h1.v, dev, prec);
                arb_add(h.v, h0.v, t.v, prec);
                if (sigma < 0) arb_neg(h.v, h.v);
                inside = arb_is_positive(h.v);
                least = std::min(least, ball_lo(h.v));
            }
            if (!inside) continue;
            g.verdict = Geo::OVERLAP;
            g.clearance = least;
            std::ostringstream how, j;
            how.precision(6);
            how << "corner " << i << " of bench " << (owner ? k : m) << " lies strictly inside bench " << (owner ? m : k)
                << " at every pitch of the box (each edge's cross product, a mean-value form in the pitch, is at least "
                << least << ")";
            g.how = how.str();
            j.precision(17);
            j << "{\"kind\":\"corner_inside_over_pitch_box\",\"corner\":" << i << ",\"of_bench\":" << (owner ? k : m)
              << ",\"inside_bench\":" << (owner ? m : k) << ",\"least_cross_product\":" << least << "}";
            g.cert_json = j.str();
            return g;
        }
    }
    return g;
}

GeoResult certify_forms(const PitchForm *F, int k, int m, slong prec, std::string &why);

GeoResult overlap_over_pitch_box(const BallModel &base, const arb_t pitch, const arb_t theta0, const double *hints, int k,
                                 int m, std::string &why, bool whole_chain)
{
    GeoResult none;
    if (k < 0 || m < 0 || std::abs(k - m) < 2 || std::max(k, m) >= base.N) { why = "not a pair of benches two apart"; return none; }
    const slong prec = base.prec;
    // whole_chain: solve every bench (the same numbers for k and m: the chain runs
    // from the head; a cross-check of that shortcut)
    const int bench[3] = {k, m, base.N - 1};
    PitchForm F[3];
    // The double level first (fast.h): forms in outward-rounded double intervals, put
    // into balls exactly (a double interval is a ball with dyadic ends) and certified
    // by the same steps below. When they do not certify a wide box, the 64- to 256-bit
    // forms would not either (the box's width, not the precision, sets their radii):
    // nothing is proven, and the caller tries another box. On a narrow box Arb's
    // forms are tried next. Only speed depends on this choice.
    if (fast::enabled) {
        Ball pcb;
        arb_get_mid_arb(pcb.v, pitch);
        BallModel mc = base, mb = base;
        ball_model_set_pitch(mc, pcb.v);
        ball_model_set_pitch(mb, pitch);
        fast::Model fc = fast::model_from(mc), fb = fast::model_from(mb);
        fast::PitchFormIv G[3];
        std::string w;
        if (fc.ok && fb.ok &&
            fast::pitch_forms(fc, fb, fast::iv_of(pitch), fast::iv_of(theta0), hints, whole_chain ? 3 : 2, bench, G, w)) {
            auto ball = [](arb_t b, const fast::Iv &v) { fast::ball_of(b, v, 64); };
            PitchForm H[2];
            for (int q = 0; q < 2; ++q) {
                arb_set(H[q].pc.v, pcb.v);
                arb_sub(H[q].dev.v, pitch, pcb.v, prec);
                for (int i = 0; i < 4; ++i) {
                    ball(H[q].c0x[i].v, G[q].c0x[i]);
                    ball(H[q].c0y[i].v, G[q].c0y[i]);
                    ball(H[q].c1x[i].v, G[q].c1x[i]);
                    ball(H[q].c1y[i].v, G[q].c1y[i]);
                }
            }
            std::string w2;
            GeoResult g = certify_forms(H, k, m, prec, w2);
            if (g.verdict == Geo::OVERLAP) return g;
            if (mag_cmp_2exp_si(arb_radref(pitch), -40) > 0) { why = w2; return g; }
        }
    }
    if (!pitch_forms(base, pitch, theta0, hints, whole_chain ? 3 : 2, bench, F, why)) return none;
    return certify_forms(F, k, m, prec, why);
}

// The two certificates of pitch_jet.h on the forms of benches k and m (F[0], F[1]).
GeoResult certify_forms(const PitchForm *F, int k, int m, slong prec, std::string &why)
{
    GeoResult none;
    Ball c0x[2][4], c0y[2][4], c1x[2][4], c1y[2][4], dev, pc, t;
    arb_set(dev.v, F[0].dev.v);
    arb_set(pc.v, F[0].pc.v);
    for (int q = 0; q < 2; ++q)
        for (int i = 0; i < 4; ++i) {
            arb_set(c0x[q][i].v, F[q].c0x[i].v);
            arb_set(c0y[q][i].v, F[q].c0y[i].v);
            arb_set(c1x[q][i].v, F[q].c1x[i].v);
            arb_set(c1y[q][i].v, F[q].c1y[i].v);
        }
    // the moving origin q(p) = q_c + v (p - p_c): both exact doubles (any choice is
    // sound; this one follows the two benches)
    double qc[2] = {0, 0}, v[2] = {0, 0};
    for (int q = 0; q < 2; ++q)
        for (int i = 0; i < 4; ++i) {
            qc[0] += ball_mid(c0x[q][i].v) / 8;
            qc[1] += ball_mid(c0y[q][i].v) / 8;
            v[0] += ball_mid(c1x[q][i].v) / 8;
            v[1] += ball_mid(c1y[q][i].v) / 8;
        }
    Ball rx[2][4], ry[2][4], tq;
    for (int q = 0; q < 2; ++q)
        for (int i = 0; i < 4; ++i) {
            // (C(p_c) - q_c) + (C'(P) - v) (P - p_c)
            arb_set_d(tq.v, v[0]);
            arb_sub(t.v, c1x[q][i].v, tq.v, prec);
            arb_mul(t.v, t.v, dev.v, prec);
            arb_set_d(tq.v, qc[0]);
            arb_sub(rx[q][i].v, c0x[q][i].v, tq.v, prec);
            arb_add(rx[q][i].v, rx[q][i].v, t.v, prec);
            arb_set_d(tq.v, v[1]);
            arb_sub(t.v, c1y[q][i].v, tq.v, prec);
            arb_mul(t.v, t.v, dev.v, prec);
            arb_set_d(tq.v, qc[1]);
            arb_sub(ry[q][i].v, c0y[q][i].v, tq.v, prec);
            arb_add(ry[q][i].v, ry[q][i].v, t.v, prec);
        }
    arb_srcptr ax[4], ay[4], bx[4], by[4];
    for (int i = 0; i < 4; ++i) { ax[i] = rx[0][i].v; ay[i] = ry[0][i].v; bx[i] = rx[1][i].v; by[i] = ry[1][i].v; }
    bool finite = std::isfinite(qc[0] + qc[1] + v[0] + v[1]);
    for (int q = 0; q < 2; ++q)
        for (int i = 0; i < 4; ++i) finite = finite && arb_is_finite(rx[q][i].v) && arb_is_finite(ry[q][i].v);
    if (!finite) { why = "an enclosure in the moving coordinates is not finite"; return none; }
    GeoResult g = exact_decide(ax, ay, bx, by);
    if (g.verdict != Geo::OVERLAP) {
        GeoResult gi = corner_inside_over_pitch_box(F, k, m, prec);
        if (gi.verdict == Geo::OVERLAP) return gi;
        why = "in coordinates moving with the pitch: " + g.how;
        g.verdict = Geo::UNKNOWN;  // a separating line here proves nothing about the benches
        return g;
    }
    std::ostringstream h, j;
    h.precision(17);
    h << g.how << ", in coordinates whose origin moves with the pitch as (" << qc[0] << ", " << qc[1] << ") + (" << v[0]
      << ", " << v[1] << ") (p - " << ball_mid(pc.v) << ")";
    g.how = h.str();
    char *pcs = arb_get_str(pc.v, 40, ARB_STR_NO_RADIUS);
    j.precision(17);
    j << "{\"kind\":\"interior_point_moving_with_the_pitch\",\"origin\":[" << qc[0] << "," << qc[1] << "],\"velocity\":["
      << v[0] << "," << v[1] << "],\"pitch_centre\":\"" << pcs << "\",\"relative\":" << g.cert_json << "}";
    flint_free(pcs);
    g.cert_json = j.str();
    return g;
}

}  // namespace dv
