// The local extremum lemma (verify/tangency.*) and the pitch-box corner
// certificate (verify/pitch_jet.*): the jets contain the true derivatives, the
// lemma never certifies a pass that touches, and it declines a corner against a
// corner.
#define BOOST_TEST_MODULE tangency
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include <string>
#include "ball.h"
#include "case_util.h"
#include "claims_common.h"
#include "decimal.h"
#include "pitch_jet.h"
#include "tangency.h"

using namespace dv;

namespace {

// the critical pitch of head and body 19 on the contest spiral (a candidate, from
// the same code the verifier uses; the tests below check the lemma on both sides
// of it, so a wrong candidate would fail them)
struct Critical {
    Ball p, th;
    bool ok = false;
    Critical()
    {
        dragon_case_t c = load(R"({"id":"x","claim":{"kind":"min_pitch","pitch":0.45,"tolerance":1e-3,"radius":4.5}})");
        Options opt;
        cl::Ctx X{c, opt, cl::Clock::now()};
        std::string why;
        ok = cl::critical_pitch_candidate(X, 0.4503373930, 0.4503373931, p.v, why);
        BallModel bm;
        if (ok && ball_model_init(bm, c, 192, why)) {
            ball_model_set_pitch(bm, p.v);
            Ball f;
            ok = closest_approach(bm, 63.3, 64.3, 63.7977522, 0, 19, th.v, f.v);
        }
        dragon_case_free(&c);
    }
};
const Critical &critical()
{
    static Critical c;
    return c;
}

// the case's model in balls at prec bits, its pitch replaced by the ball p if given
BallModel model_at(const dragon_case_t &c, slong prec, const arb_struct *p = nullptr)
{
    BallModel bm;
    std::string why;
    BOOST_REQUIRE_MESSAGE(ball_model_init(bm, c, prec, why), why);
    if (p) ball_model_set_pitch(bm, p);
    return bm;
}

// benches k, mm of the model at the head-angle ball th (a point or a box) as jets
bool jets_at(const BallModel &bm, const arb_t th, int k, int mm, BenchJets J[2], std::vector<Jet> *hx = nullptr,
             std::vector<Jet> *hy = nullptr)
{
    dragon_state_t *ds = dragon_state_alloc(bm.dbl.benches);
    std::string why;
    bool ok = dragon_chain_solve(&bm.dbl, ball_mid(th), -1, ds) == DRAGON_OK;
    BallState st;
    int K = std::max(k, mm) + 1;
    ok = ok && ball_chain(bm, th, ds->theta, st, why, nullptr, K);
    std::vector<Jet> x, y;
    ok = ok && chain_jets(bm, st, K, x, y, why);
    if (ok) {
        bench_jets(bm, x, y, k, J[0]);
        bench_jets(bm, x, y, mm, J[1]);
        if (hx) *hx = x;
        if (hy) *hy = y;
    }
    dragon_state_free(ds);
    return ok;
}

// |x - ball| <= tol for a number x known to within tol: the ball, widened by tol, holds x
bool holds(const arb_t ball, const arb_t x, double tol)
{
    Ball w;
    arb_set(w.v, ball);
    arb_add_error_2exp_si(w.v, (slong)std::floor(std::log2(tol)));
    return arb_contains(w.v, x);
}

}  // namespace

// The jets over a box hold the derivatives at every point of it, and the jets
// at a point agree with central differences in 256-bit arithmetic to 1e-40 (a
// wrong term of the second derivative would be off by ~1e-2..1).
BOOST_AUTO_TEST_CASE(jets_contain_finite_differences_in_256_bits)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    std::mt19937_64 rng(11);
    long checked = 0;
    for (double pitch : {0.55, 0.45033739302719549, 0.7}) {
        Ball pb;
        arb_set_d(pb.v, pitch);
        BallModel bm = model_at(c, 256, pb.v);
        const double th_start = ball_mid(bm.theta0.v);
        std::uniform_real_distribution<double> centre(th_start * 0.45, th_start * 0.98);
        for (int box = 0; box < 6; ++box) {
            const double w = std::pow(10.0, -2 - box % 4), c0 = centre(rng), lo = c0 - w / 2, hi = c0 + w / 2;
            const int k = box % 3 == 0 ? 0 : 3 * box, mm = k + 2 + 9 * box % 17;
            Ball a, b, S;
            arb_set_d(a.v, lo);
            arb_set_d(b.v, hi);
            arb_union(S.v, a.v, b.v, 256);
            BenchJets B[2];
            BOOST_REQUIRE(jets_at(bm, S.v, k, mm, B));
            std::uniform_real_distribution<double> in(lo, hi);
            for (int s = 0; s < 6; ++s) {
                const double th = in(rng);
                // f(th + j h), j = -1, 0, 1, and the point jets at th
                const double h = std::ldexp(1.0, -60);
                BenchJets P[3], Pt[2];
                for (int j = -1; j <= 1; ++j) {
                    Ball t, dh;
                    arb_set_d(t.v, th);
                    arb_set_d(dh.v, h * j);
                    arb_add(t.v, t.v, dh.v, 256);
                    BenchJets J[2];
                    BOOST_REQUIRE(jets_at(bm, t.v, k, mm, J));
                    P[j + 1] = J[0];
                    if (j == 0) { Pt[0] = J[0]; Pt[1] = J[1]; }
                }
                Ball hb;
                arb_set_d(hb.v, h);
                for (int i = 0; i < 4; ++i)
                    for (int xy = 0; xy < 2; ++xy) {
                        const arb_struct *fm = xy ? P[0].y[i].v.v : P[0].x[i].v.v, *f0 = xy ? P[1].y[i].v.v : P[1].x[i].v.v,
                                         *fp = xy ? P[2].y[i].v.v : P[2].x[i].v.v;
                        // d ~ (f+ - f-) / 2h (error h^2 |f'''| / 6 < 1e-35), dd ~ (f+ - 2 f0 + f-) / h^2
                        Ball d1, d2, t;
                        arb_sub(d1.v, fp, fm, 256);
                        arb_div(d1.v, d1.v, hb.v, 256);
                        arb_mul_2exp_si(d1.v, d1.v, -1);
                        arb_add(d2.v, fp, fm, 256);
                        arb_mul_2exp_si(t.v, f0, 1);
                        arb_sub(d2.v, d2.v, t.v, 256);
                        arb_div(d2.v, d2.v, hb.v, 256);
                        arb_div(d2.v, d2.v, hb.v, 256);
                        const Jet &pt = xy ? Pt[0].y[i] : Pt[0].x[i];
                        const Jet &bx = xy ? B[0].y[i] : B[0].x[i];
                        BOOST_TEST_INFO("pitch " << pitch << " box " << box << " at " << th << " corner " << i << " xy " << xy);
                        BOOST_CHECK(holds(pt.d.v, d1.v, 1e-30));
                        BOOST_CHECK(holds(pt.dd.v, d2.v, 1e-30));
                        // the box jets hold the point's derivatives (and so the true ones)
                        BOOST_CHECK(arb_overlaps(bx.d.v, pt.d.v));
                        BOOST_CHECK(arb_overlaps(bx.dd.v, pt.dd.v));
                        BOOST_CHECK(arb_contains(bx.v.v, pt.v.v));
                        // and the test is not vacuous: the point jets are tight
                        BOOST_CHECK_LT(mag_get_d(arb_radref(pt.dd.v)), 1e-50);
                        ++checked;
                    }
            }
        }
    }
    BOOST_CHECK_EQUAL(checked, 3 * 6 * 6 * 8);
    dragon_case_free(&c);
}

// The edge function's jets against differences of the edge function itself, at
// the critical pitch (the very pair and edge the minimum pitch hangs on).
BOOST_AUTO_TEST_CASE(the_clearance_jet_matches_its_differences_at_the_tangency)
{
    const Critical &cr = critical();
    BOOST_REQUIRE(cr.ok);
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    BallModel bm = model_at(c, 256, cr.p.v);
    BenchJets P[2];
    BOOST_REQUIRE(jets_at(bm, cr.th.v, 0, 19, P));
    EdgeChoice ch = choose_edge(P);
    BOOST_REQUIRE(ch.owner >= 0);
    BOOST_CHECK(!ch.corner_corner);
    Jet f;
    edge_function(P, ch.owner, ch.edge, ch.corner, f, 256);
    // at the critical pitch the closest approach is a tangency: f = 0, f' = 0, f'' > 0
    BOOST_CHECK_LT(std::fabs(ball_mid(f.v.v)), 1e-25);
    BOOST_CHECK_LT(std::fabs(ball_mid(f.d.v)), 1e-20);
    BOOST_CHECK_GT(ball_lo(f.dd.v), 1e-3);
    const double h = std::ldexp(1.0, -50);
    Jet fj[3];
    for (int j = -1; j <= 1; ++j) {
        Ball t, dh;
        arb_set_d(dh.v, h * j);
        arb_add(t.v, cr.th.v, dh.v, 256);
        BenchJets J[2];
        BOOST_REQUIRE(jets_at(bm, t.v, 0, 19, J));
        edge_function(J, ch.owner, ch.edge, ch.corner, fj[j + 1], 256);
    }
    Ball d1, d2, t, hb;
    arb_set_d(hb.v, h);
    arb_sub(d1.v, fj[2].v.v, fj[0].v.v, 256);
    arb_div(d1.v, d1.v, hb.v, 256);
    arb_mul_2exp_si(d1.v, d1.v, -1);
    arb_add(d2.v, fj[2].v.v, fj[0].v.v, 256);
    arb_mul_2exp_si(t.v, fj[1].v.v, 1);
    arb_sub(d2.v, d2.v, t.v, 256);
    arb_div(d2.v, d2.v, hb.v, 256);
    arb_div(d2.v, d2.v, hb.v, 256);
    BOOST_CHECK(holds(f.d.v, d1.v, 1e-25));
    BOOST_CHECK(holds(f.dd.v, d2.v, 1e-25));
    dragon_case_free(&c);
}

// The lemma's bound is below the true minimum of random cubics on random boxes,
// at any expansion point, and close to it when f'' is tight.
BOOST_AUTO_TEST_CASE(the_second_order_bound_is_below_the_true_minimum)
{
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    int close = 0;
    for (int n = 0; n < 2000; ++n) {
        const double a = u(rng) * 1e-9, b = u(rng) * 1e-4, cq = u(rng) + (n % 2 ? 2 : 0), d = u(rng);
        const double lo = -std::pow(10.0, -1 - n % 4), hi = -lo * (0.5 + 0.5 * (u(rng) + 1));
        auto f = [&](double s) { return a + s * (b + s * (cq + s * d)); };
        const double m = n % 3 == 0 ? lo + (hi - lo) * (u(rng) + 1) / 2 : n % 3 == 1 ? lo : -b / (2 * cq);
        if (!(m >= lo && m <= hi)) continue;
        // F0, F1 exact-ish at m; F2 = 2 cq + 6 d S over the box
        Ball F0, F1, F2, S, hl, hh, t, A, Bv, Cq, Dv, M;
        arb_set_d(A.v, a);
        arb_set_d(Bv.v, b);
        arb_set_d(Cq.v, cq);
        arb_set_d(Dv.v, d);
        arb_set_d(M.v, m);
        // a + x (b + x (c + x d)) in balls
        auto cubic = [&](arb_t out, const arb_t x) {
            Ball v;
            arb_mul(v.v, x, Dv.v, 128);
            arb_add(v.v, v.v, Cq.v, 128);
            arb_mul(v.v, v.v, x, 128);
            arb_add(v.v, v.v, Bv.v, 128);
            arb_mul(v.v, v.v, x, 128);
            arb_add(out, v.v, A.v, 128);
        };
        cubic(F0.v, M.v);
        // F1 = b + 2 c m + 3 d m^2
        arb_mul(t.v, M.v, Dv.v, 128);
        arb_mul_ui(t.v, t.v, 3, 128);
        arb_addmul_ui(t.v, Cq.v, 2, 128);
        arb_mul(t.v, t.v, M.v, 128);
        arb_add(F1.v, t.v, Bv.v, 128);
        Ball a0, b0;
        arb_set_d(a0.v, lo);
        arb_set_d(b0.v, hi);
        arb_union(S.v, a0.v, b0.v, 128);
        arb_mul(t.v, S.v, Dv.v, 128);
        arb_mul_ui(t.v, t.v, 6, 128);
        arb_addmul_ui(t.v, Cq.v, 2, 128);
        arb_set(F2.v, t.v);
        arb_sub(hl.v, a0.v, M.v, 128);
        arb_sub(hh.v, b0.v, M.v, 128);
        arf_t lb;
        arf_init(lb);
        BOOST_REQUIRE(taylor_lower_bound(lb, F0.v, F1.v, F2.v, hl.v, hh.v, 128));
        double bound = arf_get_d(lb, ARF_RND_UP);
        arf_clear(lb);
        // every sample is >= the true minimum: the bound must be below each (samples
        // in balls, compared with their upper ends: no rounding of the test's own)
        double fmin = INFINITY;
        bool below = true;
        for (int i = 0; i <= 4000; ++i) {
            double si = lo + (hi - lo) * i / 4000.0;
            fmin = std::min(fmin, f(si));
            Ball x, v;
            arb_set_d(x.v, si);
            cubic(v.v, x.v);
            if (!(bound <= ball_hi(v.v))) below = false;
        }
        BOOST_TEST_INFO("n " << n << " a " << a << " b " << b << " c " << cq << " d " << d << " m " << m);
        BOOST_CHECK(below);
        if (n % 3 == 2 && cq > 1.5 && std::fabs(bound - fmin) < 1e-12 + 10 * std::fabs(d) * std::pow(hi - lo, 3)) ++close;
    }
    BOOST_CHECK_GT(close, 100);  // the bound is not vacuous
}

// At a pitch 1e-12 m below the critical one the head penetrates body 19 by ~1e-12
// m: no box around the pass is ever certified, at any width; at 1e-12 m above, the
// same boxes are (so the first half is not vacuous).
BOOST_AUTO_TEST_CASE(the_lemma_never_certifies_a_pass_that_touches)
{
    const Critical &cr = critical();
    BOOST_REQUIRE(cr.ok);
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    const double th = ball_mid(cr.th.v);
    for (int side = -1; side <= 1; side += 2) {
        for (double dp : {1e-12, 3e-12, 1e-11}) {
            Ball p, d;
            arb_set_d(d.v, side * dp);
            arb_add(p.v, cr.p.v, d.v, 128);
            BallModel bm = model_at(c, 64, p.v);
            int separated = 0, tried = 0;
            for (double w : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-9})
                for (double off : {0.0, 0.3, -0.45}) {
                    const double lo = th - w / 2 + off * w, hi = th + w / 2 + off * w;
                    EdgeLemma L = tangency_separate(bm, lo, hi, 0, 19);
                    ++tried;
                    if (L.separated) ++separated;
                    BOOST_TEST_INFO("pitch offset " << side * dp << " box [" << lo << ", " << hi << "]: " << L.why);
                    if (side < 0) BOOST_CHECK(!L.separated);
                }
            if (side > 0) BOOST_CHECK_EQUAL(separated, tried);
        }
    }
    dragon_case_free(&c);
}

namespace {
// a unit square B = [0, 1]^2 (counter-clockwise) and a bench A -- a unit square,
// or the same square turned by 45 degrees (a diamond, its left corner first) --
// whose corners move with s: A's first corner at (ox + ax s^2, oy + ay s^2); jets
// exact (polynomials)
void squares(double s, const double *o, const double *q, bool diamond, BenchJets J[2], bool box = false, double lo = 0,
             double hi = 0)
{
    const double bx[4] = {0, 1, 1, 0}, by[4] = {0, 0, 1, 1};
    const double r = std::sqrt(0.5), dx[4] = {0, r, 2 * r, r}, dy[4] = {0, -r, 0, r};
    for (int i = 0; i < 4; ++i) {
        arb_set_d(J[1].x[i].v.v, bx[i]);
        arb_set_d(J[1].y[i].v.v, by[i]);
        arb_zero(J[1].x[i].d.v);
        arb_zero(J[1].y[i].d.v);
        arb_zero(J[1].x[i].dd.v);
        arb_zero(J[1].y[i].dd.v);
        for (int xy = 0; xy < 2; ++xy) {
            Jet &j = xy ? J[0].y[i] : J[0].x[i];
            const double rel = diamond ? (xy ? dy[i] : dx[i]) : (xy ? by[i] : bx[i]);
            const double base = (xy ? o[1] : o[0]) + rel, a = xy ? q[1] : q[0];
            Ball S, t;
            if (box) {
                Ball l, h;
                arb_set_d(l.v, lo);
                arb_set_d(h.v, hi);
                arb_union(S.v, l.v, h.v, 128);
            } else arb_set_d(S.v, s);
            // base + a S^2, derivative 2 a S, second 2 a
            Ball A, B0;
            arb_set_d(A.v, a);
            arb_set_d(B0.v, base);
            arb_sqr(t.v, S.v, 128);
            arb_mul(t.v, t.v, A.v, 128);
            arb_add(j.v.v, t.v, B0.v, 128);
            arb_mul(j.d.v, S.v, A.v, 128);
            arb_mul_2exp_si(j.d.v, j.d.v, 1);
            arb_mul_2exp_si(j.dd.v, A.v, 1);
        }
    }
}
EdgeLemma lemma_on_squares(const double *o, const double *q, bool diamond, EdgeChoice &ch)
{
    BenchJets P[2], B[2];
    squares(0, o, q, diamond, P);
    squares(0, o, q, diamond, B, true, -1e-3, 1e-3);
    ch = choose_edge(P);
    Ball hl, hh;
    arb_set_d(hl.v, -1e-3);
    arb_set_d(hh.v, 1e-3);
    return separate_by_edge(B, P, hl.v, hh.v, ch.owner, ch.edge, 128);
}
}  // namespace

// A corner of A meets a corner of B (touching at s = 0, apart elsewhere): the
// lemma does not certify it, and names the configuration. With a gap of 1e-12 it
// does (the corner against B's edge line).
BOOST_AUTO_TEST_CASE(a_corner_against_a_corner_is_not_decided)
{
    const double q[2] = {1, 1};
    EdgeChoice ch;
    const double touch[2] = {1, 1};
    EdgeLemma L = lemma_on_squares(touch, q, false, ch);
    BOOST_CHECK(!L.separated);
    BOOST_CHECK(ch.corner_corner);
    const double gap[2] = {1 + 1e-12, 1 + 1e-12};
    L = lemma_on_squares(gap, q, false, ch);
    BOOST_CHECK(L.separated);
    // the diamond's left corner on the middle of B's right edge, touching at s = 0:
    // not decided, and not a corner against a corner; 1e-12 away it is decided
    const double mid[2] = {1, 0.5}, qm[2] = {1, 0};
    L = lemma_on_squares(mid, qm, true, ch);
    BOOST_CHECK(!L.separated);
    BOOST_CHECK(!ch.corner_corner);
    const double mid_gap[2] = {1 + 1e-12, 0.5};
    L = lemma_on_squares(mid_gap, qm, true, ch);
    BOOST_CHECK(L.separated);
    BOOST_CHECK(!ch.corner_corner);
}

// The pitch-box corner certificate never proves an overlap at pitches where the
// benches are apart: boxes just above the critical pitch, at head angles around the
// pass, and it does prove the boxes just below.
BOOST_AUTO_TEST_CASE(the_pitch_box_corner_certificate_is_sound_on_both_sides)
{
    const Critical &cr = critical();
    BOOST_REQUIRE(cr.ok);
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    BallModel bm = model_at(c, 64);
    std::string why;
    dragon_state_t *ds = dragon_state_alloc(c.model.benches);
    int below = 0;
    for (int side = -1; side <= 1; side += 2)
        for (double d0 : {1e-12, 1e-10, 1e-8})
            for (double dth : {0.0, 1e-7, -3e-6, 1e-5}) {
                // the pitch box [p* + side d0, p* + side 2 d0]
                Ball p1, p2, box, d, th;
                arb_set_d(d.v, side * d0);
                arb_add(p1.v, cr.p.v, d.v, 128);
                arb_add(p2.v, p1.v, d.v, 128);
                arb_union(box.v, p1.v, p2.v, 128);
                arb_set_d(th.v, ball_mid(cr.th.v) + dth);
                dragon_model_t md = c.model;
                md.pitch = ball_mid(box.v);
                BOOST_REQUIRE_EQUAL(dragon_chain_solve(&md, ball_mid(th.v), -1, ds), DRAGON_OK);
                GeoResult g = overlap_over_pitch_box(bm, box.v, th.v, ds->theta, 0, 19, why);
                BOOST_TEST_INFO("side " << side << " d0 " << d0 << " dth " << dth << ": " << g.how);
                if (side > 0) BOOST_CHECK(g.verdict != Geo::OVERLAP);
                else if (g.verdict == Geo::OVERLAP) ++below;
            }
    BOOST_CHECK_GE(below, 5);
    dragon_state_free(ds);
    dragon_case_free(&c);
}

BOOST_AUTO_TEST_CASE(decimals_round_outward_exactly)
{
    struct { const char *x; int j, dir; const char *want; } T[] = {
        {"0.4503373930271955", 13, -1, "0.4503373930271"}, {"0.4503373930271955", 13, +1, "0.4503373930272"},
        {"412.4738376821146716", 13, +1, "412.4738376821147"}, {"-1.25", 1, -1, "-1.3"}, {"-1.25", 1, +1, "-1.2"},
        {"0.000001", 3, +1, "0.001"}, {"0.000001", 3, -1, "0.000"}, {"7", 0, +1, "7"}, {"2.5", 0, -1, "2"},
    };
    for (auto &t : T) {
        Ball x;
        BOOST_REQUIRE(ball_from_decimal(x.v, t.x, 256));
        // an exact decimal lies in a ball of radius ~2^-256: the rounding may see either
        // side only when x is itself a j-digit decimal, which none of these is
        BOOST_TEST_INFO(t.x << " at " << t.j << " dir " << t.dir);
        BOOST_CHECK_EQUAL(decimal_round(x.v, t.j, t.dir), t.want);
    }
    Ball inf;
    arb_indeterminate(inf.v);
    BOOST_CHECK_EQUAL(decimal_round(inf.v, 3, 1), "");
}
