// The double level of the two-level arithmetic (verify/fast.*) against Arb at 128
// bits: on 100k random arguments of sin and cos, 100k random link boxes and 200
// random chains, every Arb enclosure of a point of the box lies inside the double
// level's enclosure of the box (and, for a point box, Arb's enclosure of the box
// itself). The same checks with the double level rounded to nearest instead of
// upward (fast::mutate_rounding) find violations: a wrongly rounded level is caught.
// And a sweep decides exactly as Arb alone does (same boxes, splits and verdicts):
// the double level only takes work off Arb, it never changes what is proven.
#define BOOST_TEST_MODULE fast
#include <boost/test/unit_test.hpp>
#include <cfenv>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>
#include "ball.h"
#include "boxes.h"
#include "fast.h"
#include "cover.h"
#include "case_util.h"
#include "claims_common.h"
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

using namespace dv;

namespace {

bool inside(const arb_t a, const fast::Iv &I) { return I.lo <= ball_lo(a) && ball_hi(a) <= I.hi; }

// the contest's troupe on its spiral, as balls and at the double level
struct Contest {
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    BallModel bm;
    fast::Model fm;
    Contest()
    {
        std::string why;
        BOOST_REQUIRE(ball_model_init(bm, c, 128, why));
        fm = fast::model_from(bm);
        BOOST_REQUIRE(fm.ok);
    }
    ~Contest() { dragon_case_free(&c); }
};

struct Mutation {  // the mutated level for one scope
    explicit Mutation(bool on) { fast::mutate_rounding = on; }
    // and round-to-nearest again: CGAL's sqrt sets the mode itself and leaves it upward
    ~Mutation() { fast::mutate_rounding = false; std::fesetround(FE_TONEAREST); }
};

// sin/cos on n random intervals: the number of Arb point enclosures outside
long sin_cos_violations(int n, unsigned seed, long *loose = nullptr)
{
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> X(-130.0, 130.0), U(0, 1), E(-16, -1);
    long bad = 0;
    Ball x, s, c;
    for (int i = 0; i < n; ++i) {
        double lo = X(g), w = i % 4 == 0 ? 0.0 : std::pow(10.0, E(g));
        if (i % 8 == 1) lo = std::ldexp(U(g) - 0.5, -(int)(U(g) * 40));  // near 0
        double hi = lo + w;
        fast::Iv fs, fc;
        fast::sin_cos(lo, hi, fs, fc);
        for (double p : {lo, hi, lo + U(g) * (hi - lo)}) {
            if (!(p >= lo && p <= hi)) continue;
            arb_set_d(x.v, p);
            arb_sin_cos(s.v, c.v, x.v, 128);
            if (!inside(s.v, fs) || !inside(c.v, fc)) bad++;
        }
        if (loose && w == 0 && std::fabs(lo) < 200 && (fs.hi - fs.lo > 1e-14 || fc.hi - fc.lo > 1e-14)) (*loose)++;
    }
    return bad;
}

// the link root on n random boxes (Th, D2): Arb's root at corners and an inner point
// of the box must lie in the double level's root of the box. fails: boxes the
// double level could not decide although Arb did at every point.
long link_violations(int n, unsigned seed, long *fails = nullptr, long *tried = nullptr)
{
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> T(1.0, 120.0), U(0, 1), E(-15, -4), P(0.3, 1.8), Dd(0.5, 3.5);
    Contest ct;
    const BallModel &bm = ct.bm;
    const fast::Model &fm = ct.fm;
    std::string why;
    long bad = 0;
    Ball th, d2, X;
    for (int i = 0; i < n; ++i) {
        double t = T(g), w = i % 4 == 0 ? 0.0 : std::pow(10.0, E(g)) * t;
        double d = i % 3 == 0 ? 2.86 : i % 3 == 1 ? 1.65 : Dd(g), b = P(g) / (2 * M_PI);
        double D2 = (d / b) * (d / b), dw = i % 5 == 0 ? D2 * 1e-9 * U(g) : 0.0;
        // a double estimate of the root by bisection (g increases on (0, pi]): the hint
        auto gd = [&](double x, double th0) { double s = std::sin(x / 2); return x * x + 4 * th0 * (th0 + x) * s * s - D2; };
        if (!(gd(M_PI, t) > 0)) continue;
        double a = 0, c = M_PI;
        for (int it = 0; it < 80; ++it) { double m = 0.5 * (a + c); (gd(m, t) < 0 ? a : c) = m; }
        double hint = 0.5 * (a + c);
        if (!(hint > 1e-3 && hint < 3.0)) continue;
        fast::Iv Fx;
        bool ok = fast::link_delta(fm, {t, t + w}, {D2, D2 + dw}, hint, Fx, why);
        if (tried) (*tried)++;
        bool arb_all = true;
        for (int q = 0; q < 3; ++q) {
            double tp = q == 0 ? t : q == 1 ? t + w : t + U(g) * w;
            double Dp = q == 1 ? D2 + dw : D2;
            if (tp > t + w) tp = t + w;
            arb_set_d(th.v, tp);
            arb_set_d(d2.v, Dp);
            if (!detail::spiral_link_delta(th.v, d2.v, bm.pi.v, hint, X.v, 128, why)) { arb_all = false; continue; }
            if (ok && !inside(X.v, Fx)) bad++;
        }
        if (!ok && arb_all && fails) (*fails)++;
    }
    return bad;
}

// whole chains on n random boxes: Arb's handles and corners at points of the box
// inside the double level's enclosures of the box
long chain_violations(int n, unsigned seed, long *fails = nullptr, long *checked = nullptr)
{
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> U(0, 1), E(-12, -2), P(0.45, 1.0);
    long bad = 0;
    for (int i = 0; i < n; ++i) {
        double p = i % 4 == 0 ? 0.55 : P(g);
        char text[256];
        snprintf(text, sizeof text, R"({"id":"x","model":{"pitch":%.17g},"claim":{"kind":"safe_until","time":1}})", p);
        dragon_case_t cs = load(text);
        // every fourth model a box of pitches, as the min_pitch covers have: the Arb
        // chains at its two ends must lie inside the double level's enclosure of it
        const bool pbox = i % 4 == 1;
        char plo[40], phi[40];
        snprintf(plo, sizeof plo, "%.17g", p);
        snprintf(phi, sizeof phi, "%.17g", p * (1 + 1e-7 * U(g)));
        BallModel bm;
        std::string why;
        BOOST_REQUIRE(ball_model_init(bm, cs, 128, why, pbox ? plo : nullptr, pbox ? phi : nullptr));
        std::vector<BallModel> refs(pbox ? 2 : 1);
        if (pbox) {
            BOOST_REQUIRE(ball_model_init(refs[0], cs, 128, why, plo, plo));
            BOOST_REQUIRE(ball_model_init(refs[1], cs, 128, why, phi, phi));
        } else {
            refs[0] = bm;
        }
        fast::Model fm = fast::model_from(bm);
        BOOST_REQUIRE(fm.ok);
        const double thmax = 32 * M_PI, thmin = 2 * M_PI * 4.5 / p;
        double lo = thmin + U(g) * (thmax - thmin), w = i % 5 == 0 ? 0.0 : std::pow(10.0, E(g)), hi = lo + w;
        int upto = i % 3 == 0 ? -1 : 1 + (int)(U(g) * 60);
        dragon_state_t *ds = dragon_state_alloc(cs.model.benches);
        BOOST_REQUIRE_EQUAL(dragon_chain_solve(&cs.model, 0.5 * (lo + hi), -1, ds), DRAGON_OK);
        std::vector<fast::Iv> ft, fx, fy;
        std::vector<CornerIv> civ;
        std::vector<CornerMV> mv;
        bool ok = fast::chain_handles(fm, lo, hi, ds->theta, upto, ft, fx, fy, why) &&
                  fast::chain_corners(fm, lo, hi, ds->theta, upto, civ, mv, why);
        if (!ok) {
            if (fails) (*fails)++;
            BOOST_TEST_MESSAGE("chain " << i << " not enclosed at the double level: " << why);
        } else {
            for (int q = 0; q < 3 * (int)refs.size(); ++q) {
                const BallModel &rm = refs[(size_t)q % refs.size()];
                double h = q / (int)refs.size() == 0 ? lo : q / (int)refs.size() == 1 ? hi : lo + U(g) * w;
                if (h > hi) h = hi;
                Ball H;
                arb_set_d(H.v, h);
                BallState st;
                BOOST_REQUIRE_MESSAGE(ball_chain(rm, H.v, ds->theta, st, why, nullptr, upto), why);
                for (size_t k = 0; k < ft.size(); ++k) {
                    if (checked) (*checked)++;
                    if (!inside(st.theta[k].v, ft[k]) || !inside(st.x[k].v, fx[k]) || !inside(st.y[k].v, fy[k])) bad++;
                }
                for (size_t k = 0; k + 1 < ft.size(); ++k) {
                    Ball cx[4], cy[4];
                    arb_ptr px[4], py[4];
                    for (int j = 0; j < 4; ++j) { px[j] = cx[j].v; py[j] = cy[j].v; }
                    ball_corners(rm, st, (int)k, px, py);
                    for (int j = 0; j < 4; ++j)
                        if (!inside(cx[j].v, {civ[k].x0[j], civ[k].x1[j]}) || !inside(cy[j].v, {civ[k].y0[j], civ[k].y1[j]})) bad++;
                    // the mean-value form holds at this point too: corner in C + D t, |t| <= r
                    if (mv[k].ok)
                        for (int j = 0; j < 4; ++j) {
                            const CornerMV &f = mv[k];
                            auto up = [](double v) { return std::nextafter(v, INFINITY); };
                            double sx = up(up(std::max(std::fabs(f.dx0[j]), std::fabs(f.dx1[j]))) * f.r);
                            double sy = up(up(std::max(std::fabs(f.dy0[j]), std::fabs(f.dy1[j]))) * f.r);
                            fast::Iv X{-up(sx - f.x0[j]), up(f.x1[j] + sx)}, Y{-up(sy - f.y0[j]), up(f.y1[j] + sy)};
                            if (!inside(cx[j].v, X) || !inside(cy[j].v, Y)) bad++;
                        }
                }
            }
        }
        dragon_state_free(ds);
        dragon_case_free(&cs);
    }
    return bad;
}

}  // namespace

BOOST_AUTO_TEST_CASE(sin_and_cos_contain_arbs_on_100k_arguments)
{
    long loose = 0;
    BOOST_CHECK_EQUAL(sin_cos_violations(100000, 1, &loose), 0);
    BOOST_CHECK_EQUAL(loose, 0);  // and they are tight: a point's enclosure within 1e-14
}

BOOST_AUTO_TEST_CASE(link_roots_contain_arbs_on_100k_boxes)
{
    long fails = 0, tried = 0;
    BOOST_CHECK_EQUAL(link_violations(100000, 2, &fails, &tried), 0);
    BOOST_TEST_MESSAGE(tried << " link boxes, " << fails << " not decided at the double level");
    BOOST_CHECK_GT(tried, 90000);
    BOOST_CHECK_LE(fails, tried / 1000);  // it decides what Arb decides, but for a few
}

BOOST_AUTO_TEST_CASE(whole_chains_and_corners_contain_arbs_on_200_boxes)
{
    long fails = 0, checked = 0;
    BOOST_CHECK_EQUAL(chain_violations(200, 3, &fails, &checked), 0);
    BOOST_TEST_MESSAGE(checked << " handles checked, " << fails << " chains not enclosed");
    BOOST_CHECK_LE(fails, 2);
    BOOST_CHECK_GT(checked, 20000);
}

BOOST_AUTO_TEST_CASE(a_level_rounded_to_nearest_is_caught)
{
    Mutation on(true);
    BOOST_CHECK_GT(sin_cos_violations(2000, 4), 0);
    BOOST_CHECK_GT(link_violations(2000, 5), 0);
    BOOST_CHECK_GT(chain_violations(10, 6), 0);
}

BOOST_AUTO_TEST_CASE(a_sweep_decides_as_arb_alone_does)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    BallModel bm;
    std::string why;
    BOOST_REQUIRE(ball_model_init(bm, c, 128, why));
    // the same boxes at both levels: the time shift, which only the double level has,
    // would take other boxes (tests/test_sweep.cpp compares its verdicts)
    struct R { double t0, t1; Sweep expect; };
    for (R r : {R{300.0, 310.0, Sweep::SAFE}, R{412.4738, 412.474, Sweep::COLLISION}}) {
        double lo = head_theta_at(c.model, r.t1), hi = head_theta_at(c.model, r.t0);
        fast::enabled = false;
        SweepOut a = sweep_head_angles(bm, lo, hi, 120, 1, -1, -1, -1, -1, nullptr, false);
        fast::enabled = true;
        SweepOut b = sweep_head_angles(bm, lo, hi, 120, 1, -1, -1, -1, -1, nullptr, false);
        BOOST_TEST_INFO("t in [" << r.t0 << ", " << r.t1 << "]: " << a.why << " / " << b.why);
        BOOST_CHECK(a.result == r.expect);
        BOOST_CHECK(b.result == r.expect);
        BOOST_CHECK_EQUAL(a.boxes, b.boxes);
        BOOST_CHECK_EQUAL(a.splits, b.splits);
        BOOST_CHECK_EQUAL(a.k, b.k);
        BOOST_CHECK_EQUAL(a.m, b.m);
        BOOST_CHECK_EQUAL(a.box_lo, b.box_lo);
    }
    dragon_case_free(&c);
}

namespace {
// the least distance from the origin to a rectangle (0 when it holds the origin)
double origin_distance(const dragon_rect_t &r)
{
    double best = INFINITY;
    bool inside = true;
    for (int e = 0; e < 4; ++e) {
        const double *a = r.c[e], *b = r.c[(e + 1) % 4];
        const double ex = b[0] - a[0], ey = b[1] - a[1];
        if (ex * (-a[1]) - ey * (-a[0]) < 0) inside = false;  // the corners run counter-clockwise
        double s = -(a[0] * ex + a[1] * ey) / (ex * ex + ey * ey);
        s = std::min(1.0, std::max(0.0, s));
        best = std::min(best, std::hypot(a[0] + s * ex, a[1] + s * ey));
    }
    return inside ? 0.0 : best;
}
}  // namespace

// The time shift's reach (fast::front_radius, fast::beyond_front): at head angles
// sampled in random boxes of random troupes (some with benches of several widths and
// a tail of its own length), the solver's corners of benches 0 and 1 lie within
// front_radius, and wherever beyond_front says benches J .. N-1 are outside that disc,
// each of their rectangles keeps more than that radius from the centre.
BOOST_AUTO_TEST_CASE(benches_beyond_the_fronts_reach_lie_outside_its_disc)
{
    std::mt19937_64 g(21);
    std::uniform_real_distribution<double> U(0, 1);
    long claimed = 0, refused = 0, bad = 0, front_bad = 0;
    for (int i = 0; i < 40; ++i) {
        const int N = 20 + (int)(U(g) * 100);
        std::string t = R"("pitch":)" + std::to_string(0.42 + 0.5 * U(g)) + R"(,"benches":)" + std::to_string(N) +
                        R"(,"start_turn":12,"head_length":)" + std::to_string(1.5 + 2 * U(g)) + R"(,"body_length":)" +
                        std::to_string(1.4 + 1.4 * U(g)) + R"(,"tail_length":)" + std::to_string(1.4 + 1.4 * U(g));
        if (i % 3 == 0) {
            t += R"(,"widths":[)";
            for (int k = 0; k < N; ++k) t += (k ? "," : "") + std::to_string(0.15 + 0.25 * U(g));
            t += "]";
        } else {
            t += R"(,"width":)" + std::to_string(0.15 + 0.25 * U(g));
        }
        dragon_case_t c;
        if (!load_drawn(t, c)) continue;
        BallModel bm;
        std::string why;
        BOOST_REQUIRE(ball_model_init(bm, c, 128, why));
        fast::Model fm = fast::model_from(bm);
        BOOST_REQUIRE(fm.ok);
        const double thmax = 24 * M_PI, thmin = 2 * M_PI * 3.0 / c.model.pitch;
        const double lo = thmin + U(g) * (thmax - thmin), w = i % 4 == 0 ? 0.0 : std::pow(10.0, -6 + 5 * U(g)), hi = lo + w;
        dragon_state_t *ds = dragon_state_alloc(N);
        if (dragon_chain_solve(&c.model, 0.5 * (lo + hi), -1, ds) != DRAGON_OK) { dragon_state_free(ds); dragon_case_free(&c); continue; }
        std::vector<CornerIv> civ;
        std::vector<CornerMV> mv;
        std::vector<fast::Iv> th;
        if (!fast::chain_corners(fm, lo, hi, ds->theta, -1, civ, mv, why, 0, &th)) {
            BOOST_TEST_MESSAGE("model " << i << ": no double-level chain: " << why);
            dragon_state_free(ds);
            dragon_case_free(&c);
            continue;
        }
        BOOST_REQUIRE_EQUAL((int)th.size(), N + 1);
        const double rho = fast::front_radius(civ[0], civ[1]);
        BOOST_REQUIRE(std::isfinite(rho));
        std::vector<char> says(N + 1, 0);
        for (int J = 3; J <= N; ++J) {
            says[J] = fast::beyond_front(fm, rho, th[J], J);
            (says[J] ? claimed : refused)++;
        }
        BOOST_CHECK(says[N]);  // no bench from N on
        for (int q = 0; q < 5; ++q) {
            const double h = q == 0 ? lo : q == 1 ? hi : lo + U(g) * w;
            ds->valid = 0;
            BOOST_REQUIRE_EQUAL(dragon_chain_solve(&c.model, std::min(h, hi), -1, ds), DRAGON_OK);
            std::vector<dragon_rect_t> r(N);
            for (int k = 0; k < N; ++k) dragon_bench_rect(&c.model, ds, k, &r[k]);
            for (int k = 0; k < 2; ++k)
                for (int e = 0; e < 4; ++e)
                    if (std::hypot(r[k].c[e][0], r[k].c[e][1]) > rho + 1e-9) front_bad++;
            double dmin = INFINITY;  // over benches J .. N-1, J falling
            for (int J = N - 1; J >= 3; --J) {
                dmin = std::min(dmin, origin_distance(r[J]));
                if (says[J] && !(dmin > rho - 1e-9)) {
                    bad++;
                    BOOST_TEST_MESSAGE("model " << i << " J " << J << ": a bench at " << dmin << " m, the front's disc " << rho << " m");
                }
            }
        }
        dragon_state_free(ds);
        dragon_case_free(&c);
    }
    BOOST_TEST_MESSAGE("beyond_front: " << claimed << " reaches claimed, " << refused << " refused");
    BOOST_CHECK_EQUAL(front_bad, 0);
    BOOST_CHECK_EQUAL(bad, 0);
    BOOST_CHECK_GT(claimed, 200);
    BOOST_CHECK_GT(refused, 200);
}

namespace {
// front_radius and beyond_front a hair past their exact boundary, on n random inputs:
// the number of claims the exact value contradicts. rho is the least double above
// the reach's exact boundary sqrt((b th)^2 - d^2 / 4) - sqrt(inset^2 + halfw^2) (Arb
// at 256 bits from the same doubles), so the true gap is negative and no reach may be
// claimed; and a corner's exact radius may not exceed front_radius.
long reach_violations(int n, unsigned seed)
{
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> U(0, 1);
    long bad = 0;
    Ball B, T, D, H, S, E, G, X, Y;
    for (int i = 0; i < n; ++i) {
        const double b = 0.05 + 0.2 * U(g), th = 10 + 100 * U(g), d = 1 + 2 * U(g), hw = 0.1 + 0.1 * U(g), inset = 0.1 + 0.2 * U(g);
        fast::Model m;
        m.ok = true;
        m.N = 5;
        m.b = {b, b};
        m.pi = {3.141592653589793, 3.1415926535897936};
        m.inset = {inset, inset};
        m.cls.assign(5, 0);
        m.d = {{d, d}};
        m.D2 = {{1, 1}};
        m.halfw = {{hw, hw}};
        arb_set_d(B.v, b); arb_set_d(T.v, th); arb_set_d(D.v, d); arb_set_d(H.v, hw); arb_set_d(E.v, inset);
        arb_mul(S.v, B.v, T.v, 256);
        arb_sqr(S.v, S.v, 256);
        arb_sqr(X.v, D.v, 256);
        arb_mul_2exp_si(X.v, X.v, -2);
        arb_sub(S.v, S.v, X.v, 256);
        arb_sqrt(S.v, S.v, 256);
        arb_sqr(X.v, E.v, 256);
        arb_sqr(Y.v, H.v, 256);
        arb_add(X.v, X.v, Y.v, 256);
        arb_sqrt(X.v, X.v, 256);
        arb_sub(G.v, S.v, X.v, 256);
        const double rho = ball_hi(G.v);
        // round-to-nearest before each call: the guard sets the mode and restores it, but
        // in the mutated level CGAL's sqrt leaves it upward (it sets both ends' modes itself)
        std::fesetround(FE_TONEAREST);
        if (fast::beyond_front(m, rho, {th, th}, 3)) bad++;
        // a corner at (x, y): front_radius at least its exact radius
        CornerIv f{};
        const double x = -10 + 20 * U(g), y = -10 + 20 * U(g);
        for (int c = 0; c < 4; ++c) { f.x0[c] = f.x1[c] = x; f.y0[c] = f.y1[c] = y; }
        std::fesetround(FE_TONEAREST);
        const double fr = fast::front_radius(f, f);
        arb_set_d(X.v, x); arb_set_d(Y.v, y);
        arb_sqr(X.v, X.v, 256);
        arb_sqr(Y.v, Y.v, 256);
        arb_add(X.v, X.v, Y.v, 256);
        arb_sqrt(X.v, X.v, 256);
        arb_set_d(Y.v, fr);
        if (!arb_le(X.v, Y.v)) bad++;
    }
    return bad;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_fronts_reach_rounds_outward)
{
    BOOST_CHECK_EQUAL(reach_violations(20000, 31), 0);
    Mutation on(true);
    const long caught = reach_violations(20000, 32);
    BOOST_TEST_MESSAGE("the front's reach rounded to nearest: " << caught << " of 40000 claims contradicted");
    BOOST_CHECK_GT(caught, 0);
    std::fesetround(FE_TONEAREST);
}

BOOST_AUTO_TEST_CASE(ulp_up_and_down_move_at_least_one_ulp_outward)
{
    // the projections' error bounds (boxes.cpp) in place of nextafter: at least as far
    std::mt19937_64 g(7);
    std::uniform_int_distribution<uint64_t> bits;
    long n = 0;
    auto check = [&](double v) {
        if (!std::isfinite(v)) return;
        ++n;
        BOOST_CHECK_GE(ulp_up(v), std::nextafter(v, INFINITY));
        BOOST_CHECK_LE(ulp_dn(v), std::nextafter(v, -INFINITY));
    };
    for (double v : {0.0, -0.0, 1.0, -1.0, 0x1p-1074, -0x1p-1074, 0x1p-1022, 0x1.fffffffffffffp-1023, DBL_MAX, -DBL_MAX, 0.5, 2.0})
        check(v);
    for (int i = 0; i < 200000; ++i) {
        uint64_t b = bits(g);
        double v;
        std::memcpy(&v, &b, sizeof v);  // every exponent, subnormals included
        check(v);
        check(std::ldexp(1.0, (int)(b % 2098) - 1074));  // powers of two: the ulp below is half
    }
    BOOST_CHECK_GT(n, 300000);
    BOOST_CHECK(std::isnan(ulp_dn(INFINITY)) || ulp_dn(INFINITY) == INFINITY);  // never a finite wrong bound
    BOOST_CHECK(std::isnan(ulp_up(-INFINITY)) || ulp_up(-INFINITY) == -INFINITY);
}

BOOST_AUTO_TEST_CASE(the_double_level_declines_what_it_cannot_prove)
{
    Contest ct;
    const dragon_case_t &c = ct.c;
    const BallModel &bm = ct.bm;
    const fast::Model &fm = ct.fm;
    std::string why;
    fast::Iv X;
    // a negative angle: the first-root argument does not hold, at either level
    BOOST_CHECK(!fast::link_delta(fm, {-0.5, 0.5}, fm.D2[0], 0.3, X, why));
    BOOST_CHECK_MESSAGE(why.find("non-negative") != std::string::npos, why);
    Ball th, d2, B;
    arb_set_d(th.v, -0.25);
    arb_set_d(d2.v, fm.D2[0].lo);
    BOOST_CHECK(!detail::spiral_link_delta(th.v, d2.v, bm.pi.v, 0.3, B.v, 128, why));
#if defined(__SSE__) || defined(__x86_64__)
    // flush-to-zero set by someone else: the level declines (the box goes to Arb)
    dragon_state_t *ds = dragon_state_alloc(c.model.benches);
    BOOST_REQUIRE_EQUAL(dragon_chain_solve(&c.model, 80.0, -1, ds), DRAGON_OK);
    std::vector<CornerIv> civ;
    std::vector<CornerMV> mv;
    BOOST_CHECK(fast::chain_corners(fm, 80.0, 80.0 + 1e-6, ds->theta, -1, civ, mv, why));
    unsigned csr = _mm_getcsr();
    _mm_setcsr(csr | 0x8000);
    bool ok = fast::chain_corners(fm, 80.0, 80.0 + 1e-6, ds->theta, -1, civ, mv, why);
    _mm_setcsr(csr);
    BOOST_CHECK(!ok);
    BOOST_CHECK_MESSAGE(why.find("FTZ") != std::string::npos, why);
    dragon_state_free(ds);
#endif
    // a path model has no double level (its covers are Arb's)
    dragon_case_t pc = load(R"({"id":"p","model":{"path":{"pieces":[{"line":{"length":600}}],"head":430}},"claim":{"kind":"safe_until","time":1}})");
    BallModel pm;
    BOOST_REQUIRE(ball_model_init(pm, pc, 128, why));
    BOOST_CHECK(!fast::model_from(pm).ok);
    dragon_case_free(&pc);
}

// The U-turn's shortcut (cover.h, path_fast_corners and path_fast_ratios): the chain
// in Arb up to the first handle on the in-spiral, the double level's spiral troupe
// behind it. At points of random boxes of head positions over the contest's window,
// Arb's path chain (every link proven on the path, no shortcut) puts every corner
// inside the shortcut's corner intervals and mean-value forms, and every speed ratio
// inside its enclosure. (Starting the shortcut on the out-spiral, piece 3, fails here.)
static long uturn_violations(const char *pitch, const char *radius, const char *ratio, int n, unsigned seed, long &applied,
                      long &checked)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"max_head_speed","speed":1.2,"tolerance":0.1}})");
    BallPath p;
    BallModel m;
    std::string why;
    BOOST_REQUIRE(ball_path_init(p, pitch, radius, ratio, 64, why));
    BOOST_REQUIRE(ball_model_init(m, c, 64, why, pitch, pitch));
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> S(-100.0, 100.0), U(0, 1), E(-8, -1);
    long bad = 0;
    for (int i = 0; i < n; ++i) {
        double lo = S(g), w = i % 5 == 0 ? 0.0 : std::pow(10.0, E(g)), hi = lo + w;
        Ball S0, a, b;
        arb_set_d(a.v, lo);
        arb_set_d(b.v, hi);
        arb_union(S0.v, a.v, b.v, 64);
        std::vector<CornerIv> civ;
        std::vector<CornerMV> mv;
        std::vector<fast::Iv> R;
        int ks = -1, ks2 = -1;
        if (!path_fast_corners(m, p, S0.v, civ, mv, ks, why)) continue;
        BOOST_REQUIRE_MESSAGE(path_fast_ratios(m, p, S0.v, R, ks2, why), why);
        BOOST_CHECK_EQUAL(ks, ks2);
        applied++;
        for (double s : {lo, hi, lo + U(g) * w}) {
            if (s > hi) s = hi;
            PathChain q;
            BOOST_REQUIRE_MESSAGE(path_chain_at(m, p, s, q, why), why);
            for (int k = 0; k <= m.N; ++k)  // the speed ratios R_k = ds_k / ds0
                if (!inside(q.ratio[(size_t)k].v, R[(size_t)k])) bad++;
            for (int k = 0; k < m.N; ++k) {
                Ball cx[4], cy[4];
                arb_ptr px[4], py[4];
                for (int j = 0; j < 4; ++j) { px[j] = cx[j].v; py[j] = cy[j].v; }
                path_corners(m, q, nullptr, nullptr, k, px, py);
                checked++;
                for (int j = 0; j < 4; ++j) {
                    if (!inside(cx[j].v, {civ[k].x0[j], civ[k].x1[j]}) || !inside(cy[j].v, {civ[k].y0[j], civ[k].y1[j]})) bad++;
                    if (!mv[k].ok) continue;
                    const CornerMV &f = mv[k];
                    auto up = [](double v) { return std::nextafter(v, INFINITY); };
                    double sx = up(up(std::max(std::fabs(f.dx0[j]), std::fabs(f.dx1[j]))) * f.r);
                    double sy = up(up(std::max(std::fabs(f.dy0[j]), std::fabs(f.dy1[j]))) * f.r);
                    if (!inside(cx[j].v, {-up(sx - f.x0[j]), up(f.x1[j] + sx)}) || !inside(cy[j].v, {-up(sy - f.y0[j]), up(f.y1[j] + sy)}))
                        bad++;
                }
            }
        }
    }
    dragon_case_free(&c);
    return bad;
}

BOOST_AUTO_TEST_CASE(uturn_corners_by_the_shortcut_contain_the_path_chains)
{
    long applied = 0, checked = 0;
    BOOST_CHECK_EQUAL(uturn_violations("1.7", "4.5", "2", 60, 8, applied, checked), 0);
    BOOST_CHECK_EQUAL(uturn_violations("1.9614", "5.43", "2.91", 30, 9, applied, checked), 0);
    BOOST_TEST_MESSAGE(applied << " U-turn boxes by the shortcut, " << checked << " benches checked");
    BOOST_CHECK_GT(applied, 80);  // it applies on both sides of the turn
    BOOST_CHECK_GT(checked, 50000);
}

// The pitch boxes' forms at the double level (fast::pitch_forms, used by
// overlap_over_pitch_box): at pitches of random boxes, the corners that Arb's chain
// gives at that very pitch lie in c0 + c1 (p - pc), the double level's form.
BOOST_AUTO_TEST_CASE(pitch_forms_contain_arbs_corners_at_pitches_of_the_box)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"min_pitch","pitch":0.45,"tolerance":0.01,"radius":4.5}})");
    std::mt19937_64 g(10);
    std::uniform_real_distribution<double> U(0, 1), E(-12, -3), Pd(0.32, 0.6);
    long checked = 0, bad = 0, applied = 0;
    auto ball = [](arb_t b, const fast::Iv &v) {
        Ball a, e;
        arb_set_d(a.v, v.lo);
        arb_set_d(e.v, v.hi);
        arb_union(b, a.v, e.v, 128);
    };
    for (int i = 0; i < 80; ++i) {
        double plo = Pd(g), phi = plo * (1 + std::pow(10.0, E(g)));
        BallModel base;
        std::string why;
        BOOST_REQUIRE(ball_model_init(base, c, 128, why));
        Ball P, a, b, pc;
        arb_set_d(a.v, plo);
        arb_set_d(b.v, phi);
        arb_union(P.v, a.v, b.v, 128);
        arb_get_mid_arb(pc.v, P.v);
        BallModel mc = base, mb = base;
        ball_model_set_pitch(mc, pc.v);
        ball_model_set_pitch(mb, P.v);
        const int K = 2 + (int)(U(g) * 30), bench[2] = {0, K - 1};
        mc.N = mb.N = K;
        dragon_model_t md = c.model;
        md.pitch = 0.5 * (plo + phi);
        const double th0 = 2 * M_PI * 4.6 / plo + U(g) * (32 * M_PI - 2 * M_PI * 4.6 / plo);
        dragon_state_t *hs = dragon_state_alloc(md.benches);
        BOOST_REQUIRE_EQUAL(dragon_chain_solve(&md, th0, -1.0, hs), DRAGON_OK);
        fast::PitchFormIv G[2];
        if (!fast::pitch_forms(fast::model_from(mc), fast::model_from(mb), {plo, phi}, {th0, th0}, hs->theta, 2, bench, G, why)) {
            dragon_state_free(hs);
            continue;
        }
        applied++;
        for (double p : {plo, phi, plo + U(g) * (phi - plo)}) {
            if (p > phi) p = phi;
            BallModel ref = base;
            Ball pp, T, dp;
            arb_set_d(pp.v, p);
            ball_model_set_pitch(ref, pp.v);
            ref.N = K;
            arb_set_d(T.v, th0);
            BallState st;
            BOOST_REQUIRE_MESSAGE(ball_chain(ref, T.v, hs->theta, st, why), why);
            arb_sub(dp.v, pp.v, pc.v, 128);
            for (int q = 0; q < 2; ++q) {
                const int k = bench[q];
                Ball cx[4], cy[4];
                arb_ptr px[4], py[4];
                for (int j = 0; j < 4; ++j) { px[j] = cx[j].v; py[j] = cy[j].v; }
                ball_corners(ref, st, k, px, py);
                for (int j = 0; j < 4; ++j) {
                    Ball fx, fy, t;
                    ball(fx.v, G[q].c1x[j]);
                    arb_mul(fx.v, fx.v, dp.v, 128);
                    ball(t.v, G[q].c0x[j]);
                    arb_add(fx.v, fx.v, t.v, 128);
                    ball(fy.v, G[q].c1y[j]);
                    arb_mul(fy.v, fy.v, dp.v, 128);
                    ball(t.v, G[q].c0y[j]);
                    arb_add(fy.v, fy.v, t.v, 128);
                    checked++;
                    if (!arb_contains(fx.v, cx[j].v) || !arb_contains(fy.v, cy[j].v)) bad++;
                }
            }
        }
        dragon_state_free(hs);
    }
    BOOST_TEST_MESSAGE(applied << " pitch boxes, " << checked << " corners checked");
    BOOST_CHECK_EQUAL(bad, 0);
    BOOST_CHECK_GT(applied, 70);
    dragon_case_free(&c);
}

// State claims at the double level (claims_state.cpp fast_state): at random instants
// of three spirals (the contest's, pitch 0.6, and a troupe of 40 benches of their own
// lengths with another inset, head speed, start turn and pitch), every handle's
// position and speed ball of the double level contains Arb's 128-bit enclosure; the
// values of a claim (the solver's, a fifth of them moved out of the tolerance) are
// decided alike by both levels, the double level deciding them; two values within
// 1e-29 of the tolerance's ends are left by the double level and decided by Arb.
struct Level {  // the double level on or off for one scope
    explicit Level(bool on) { fast::enabled = on; }
    ~Level() { fast::enabled = true; }
};

std::string moved(const arb_t x, const char *by)  // x + by, as a 45-digit decimal
{
    Ball d, y;
    arb_set_str(d.v, by, 512);
    arb_add(y.v, x, d.v, 512);
    char *t = arb_get_str(y.v, 45, ARB_STR_NO_RADIUS);
    std::string r = t;
    flint_free(t);
    return r;
}

BOOST_AUTO_TEST_CASE(state_claims_at_the_double_level_contain_arbs_and_decide_alike)
{
    std::mt19937_64 g(11);
    std::uniform_real_distribution<double> T(0.0, 300.0);
    long checked = 0, outside_cells = 0, values = 0, near = 0;
    const char *models[] = {"", R"("model":{"pitch":0.6},)",
                            R"("model":{"benches":40,"pitch":0.5,"handle_inset":0.2,"head_speed":1.3,"start_turn":12,)"
                            R"("lengths":[3.1,2.0,2.5,1.8,2.2,2.0,2.4,1.9,2.1,2.6,2.0,2.2,1.7,2.3,2.0,2.8,1.9,2.0,2.2,2.4,)"
                            R"(2.0,2.1,1.9,2.5,2.0,2.2,2.3,1.8,2.0,2.6,2.1,2.0,1.9,2.2,2.4,2.0,2.1,2.3,1.9,2.0]},)"};
    for (const char *model : models) {
        const double tmax = model == models[2] ? 0.5 : 1.0;  // the 40-bench troupe reaches the centre at ~174 s
        for (int n = 0; n < 20; ++n) {
            char tt[32];
            snprintf(tt, sizeof tt, "%.6f", tmax * T(g));
            std::string head = std::string(R"({"id":"x",)") + model + R"("claim":{"kind":"state","time":)" + tt +
                               R"(,"tolerance":1e-6,"handles":[)";
            dragon_case_t c0 = load(head + R"({"index":0,"x":0}]}})");
            dragon_state_t *ds = dragon_state_alloc(c0.model.benches);
            BOOST_REQUIRE(ds);
            BOOST_REQUIRE_EQUAL(dragon_state_at_time(&c0.model, std::strtod(tt, nullptr), ds), DRAGON_OK);
            BallState a512;
            std::string why;
            BOOST_REQUIRE(cl::enclose_state(c0, 512, a512, why));
            std::string hs;
            int step = c0.model.benches > 100 ? 7 : 3;
            for (int k = 0; k <= c0.model.benches; k += step) {
                bool off = (k / step) % 5 == 3;  // moved out of the tolerance
                char b[160];
                snprintf(b, sizeof b, R"(%s{"index":%d,"x":%.9f,"y":%.9f,"speed":%.9f})", hs.empty() ? "" : ",", k,
                         ds->x[k] + (off ? 3e-6 : 0.0), ds->y[k], ds->speed[k]);
                hs += b;
                outside_cells += off;
            }
            // handle 1's x 1e-29 inside the tolerance, handle 2's 1e-29 outside it
            hs += R"(,{"index":1,"x":)" + moved(a512.x[1].v, "0.00000099999999999999999999999") + "}";
            hs += R"(,{"index":2,"x":)" + moved(a512.x[2].v, "-0.00000100000000000000000000001") + "}";
            dragon_state_free(ds);
            dragon_case_free(&c0);
            dragon_case_t c = load(head + hs + "]}}");
            BallState fs, as;
            BOOST_REQUIRE_MESSAGE(cl::fast_state(c, fs, why), "t = " << tt << ": " << why);
            BOOST_REQUIRE(cl::enclose_state(c, 128, as, why));
            for (int k = 0; k <= c.model.benches; ++k) {
                BOOST_TEST_INFO("t = " << tt << " handle " << k);
                BOOST_CHECK(arb_contains(fs.x[k].v, as.x[k].v));
                BOOST_CHECK(arb_contains(fs.y[k].v, as.y[k].v));
                if (k == 0)  // the head's speed is the model's ball at the double level (R_0 = 1): both hold it
                    BOOST_CHECK(arb_overlaps(as.speed[0].v, fs.speed[0].v));
                else
                    BOOST_CHECK(arb_contains(fs.speed[k].v, as.speed[k].v));
                BOOST_CHECK_LT(mag_get_d(arb_radref(fs.x[k].v)), 1e-9);
                ++checked;
            }
            std::vector<cl::ValueCheck> a = cl::check_state_values(c, 512, why), b;
            {
                Level off(false);
                b = cl::check_state_values(c, 512, why);
            }
            BOOST_REQUIRE_EQUAL(a.size(), b.size());
            for (size_t i = 0; i < a.size(); ++i) {
                BOOST_TEST_INFO("t = " << tt << " value " << i << " (entry " << a[i].entry << ")");
                BOOST_CHECK(a[i].result == b[i].result);
                BOOST_CHECK(a[i].result != cl::ValueCheck::UNDECIDED);
                bool at_edge = a[i].entry >= c.n_handles - 2;  // the two values by the tolerance's ends
                BOOST_CHECK_EQUAL(a[i].prec, at_edge ? 128 : 53);
                BOOST_CHECK_EQUAL(b[i].prec, 128);
                if (at_edge) {
                    BOOST_CHECK(a[i].result == (a[i].entry == c.n_handles - 2 ? cl::ValueCheck::WITHIN : cl::ValueCheck::OUTSIDE));
                    ++near;
                }
                ++values;
            }
            dragon_case_free(&c);
        }
    }
    BOOST_CHECK_EQUAL(checked, 2 * 20 * 224 + 20 * 41);
    BOOST_CHECK_GT(outside_cells, 0);
    BOOST_CHECK_EQUAL(near, 3 * 20 * 2);
    BOOST_TEST_MESSAGE(values << " values decided alike by both levels");
}

// With the level rounded to nearest instead of upward, the state is caught: the chain's
// own checks decline it (a centre root outside its enclosure), or its balls miss Arb's.
BOOST_AUTO_TEST_CASE(state_claims_at_a_wrongly_rounded_level_are_caught)
{
    long bad = 0, declined = 0;
    for (const char *t : {"12.345678", "123.456789", "287.654321"}) {
        dragon_case_t c = load(std::string(R"({"id":"x","claim":{"kind":"state","time":)") + t +
                               R"(,"tolerance":1e-6,"handles":[{"index":0,"x":0}]}})");
        BallState fs, as;
        std::string why;
        BOOST_REQUIRE(cl::enclose_state(c, 128, as, why));
        bool ok;
        {
            Mutation on(true);
            ok = cl::fast_state(c, fs, why);
        }
        declined += !ok;
        for (int k = 0; ok && k <= c.model.benches; ++k)
            bad += !arb_contains(fs.x[k].v, as.x[k].v) + !arb_contains(fs.y[k].v, as.y[k].v);
        BOOST_CHECK_MESSAGE(!ok || bad > 0, "t = " << t << ": a wrongly rounded state passed for a right one");
        dragon_case_free(&c);
    }
    BOOST_TEST_MESSAGE(declined << " of 3 declined, " << bad << " balls missed Arb's");
}

// On a path the double level declines: Arb decides (the path chain has no double level).
BOOST_AUTO_TEST_CASE(state_claims_on_a_path_are_left_to_arb)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"state","path":"uturn","time":10,"tolerance":1e-6,"handles":[{"index":0,"x":0}]}})");
    BallState fs;
    std::string why;
    BOOST_CHECK(!cl::fast_state(c, fs, why));
    dragon_case_free(&c);
}
