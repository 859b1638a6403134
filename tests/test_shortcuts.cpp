// The sweeps' shortcuts (verify/boxes.*, ball.*, uturn.*), each against what it
// would get wrong if it were wrong: the mean-value separation test must never
// separate benches that touch, a chain solved part way must be the full chain's
// prefix, a box's undecided pairs refined alone must still find every contact,
// and pairs too wide for the exact test stay undecided rather than safe.
#define BOOST_TEST_MODULE shortcuts
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include <string>
#include "ball.h"
#include "boxes.h"
#include "exact.h"
#include "pitch_jet.h"
#include "case_util.h"
#include "claims.h"
#include "reuse.h"

using namespace dv;

namespace {
// a form with thin centre corners (x[i], y[i]), one derivative D for every
// corner, and parameter radius r
CornerMV form(const double x[4], const double y[4], double dx, double dy, double r)
{
    CornerMV f;
    f.ok = true;
    f.r = r;
    for (int i = 0; i < 4; ++i) {
        f.x0[i] = f.x1[i] = x[i];
        f.y0[i] = f.y1[i] = y[i];
        f.dx0[i] = f.dx1[i] = dx;
        f.dy0[i] = f.dy1[i] = dy;
    }
    return f;
}
}  // namespace

// Two unit squares 0.1 apart along x. B moving toward A at speed 1 closes the gap
// once its parameter may reach 0.1; moving along the gap (y) it never does.
BOOST_AUTO_TEST_CASE(mean_value_separation_counts_the_motion_along_the_normal)
{
    const double ax[4] = {1, 1, 0, 0}, ay[4] = {0, 1, 1, 0};
    const double bx[4] = {2.1, 2.1, 1.1, 1.1}, by[4] = {0, 1, 1, 0};
    CornerMV A = form(ax, ay, 0, 0, 0.2);
    BOOST_CHECK(mv_separated(A, form(bx, by, -1, 0, 0.05)));
    BOOST_CHECK(!mv_separated(A, form(bx, by, -1, 0, 0.1)));   // touches at t = 0.1
    BOOST_CHECK(!mv_separated(A, form(bx, by, -1, 0, 0.2)));   // overlaps
    BOOST_CHECK(!mv_separated(A, form(bx, by, +1, 0, 0.2)));   // t runs both ways
    BOOST_CHECK(mv_separated(A, form(bx, by, 0, 25, 0.2)));    // along the gap: no closing
    BOOST_CHECK(!mv_separated(A, form(bx, by, -0.6, 0.8, 0.2)));
    CornerMV bad = form(bx, by, 0, 0, 0.01);
    bad.ok = false;
    BOOST_CHECK(!mv_separated(A, bad));
    bad = form(bx, by, NAN, 0, 0.01);
    BOOST_CHECK(!mv_separated(A, bad));
}

namespace {
// Separating-axis gap of two convex quadrilaterals (long double; a test oracle,
// not a proof): > 0 apart by that much along some edge normal, < 0 overlapping.
long double sat_gap(const long double A[4][2], const long double B[4][2])
{
    long double best = -INFINITY;
    for (int who = 0; who < 2; ++who)
        for (int e = 0; e < 4; ++e) {
            const long double(*P)[2] = who ? B : A, (*Q)[2] = who ? A : B;
            long double nx = P[(e + 1) & 3][1] - P[e][1], ny = P[e][0] - P[(e + 1) & 3][0];
            long double L = std::sqrt(nx * nx + ny * ny);
            nx /= L;
            ny /= L;
            long double pmin = INFINITY, pmax = -INFINITY, qmin = INFINITY, qmax = -INFINITY;
            for (int i = 0; i < 4; ++i) {
                long double p = nx * P[i][0] + ny * P[i][1], q = nx * Q[i][0] + ny * Q[i][1];
                pmin = std::min(pmin, p); pmax = std::max(pmax, p);
                qmin = std::min(qmin, q); qmax = std::max(qmax, q);
            }
            best = std::max(best, std::max(qmin - pmax, pmin - qmax));
        }
    return best;
}
}  // namespace

// Rectangles translating at constant velocities, each with its own parameter
// |t| <= r: the mean-value forms are then exact, so every pair they separate must
// be apart for every (t_A, t_B) of the square; near-touching placements are drawn
// on purpose. (A form that understated the motion, e.g. half the spread, fails here.)
BOOST_AUTO_TEST_CASE(mean_value_separation_holds_for_every_parameter_of_the_box)
{
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> U(-1, 1);
    long separated = 0, violations = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        double x[2][4], y[2][4], v[2][2], r[2];
        for (int q = 0; q < 2; ++q) {
            double cx = q ? 1.5 * U(rng) : 0, cy = q ? 0.8 * U(rng) : 0, phi = 3.2 * U(rng);
            double L = 1.1 + 0.2 * U(rng), W = 0.15 + 0.05 * U(rng);
            const double lx[4] = {L, L, -L, -L}, ly[4] = {-W, W, W, -W};
            for (int i = 0; i < 4; ++i) {
                x[q][i] = cx + std::cos(phi) * lx[i] - std::sin(phi) * ly[i];
                y[q][i] = cy + std::sin(phi) * lx[i] + std::cos(phi) * ly[i];
            }
            v[q][0] = 2 * U(rng);
            v[q][1] = 2 * U(rng);
            r[q] = 0.1 * std::fabs(U(rng));
        }
        CornerMV F[2];
        for (int q = 0; q < 2; ++q) F[q] = form(x[q], y[q], v[q][0], v[q][1], r[q]);
        if (!mv_separated(F[0], F[1])) continue;
        ++separated;
        for (int a = -4; a <= 4; ++a)
            for (int b = -4; b <= 4; ++b) {
                long double P[2][4][2];
                const int tt[2] = {a, b};
                for (int q = 0; q < 2; ++q)
                    for (int i = 0; i < 4; ++i) {
                        long double t = (long double)r[q] * tt[q] / 4;
                        P[q][i][0] = x[q][i] + v[q][0] * t;
                        P[q][i][1] = y[q][i] + v[q][1] * t;
                    }
                if (sat_gap(P[0], P[1]) < 1e-12L) ++violations;
            }
    }
    BOOST_TEST_MESSAGE(separated << " of 20000 placements separated by the forms");
    BOOST_CHECK_GT(separated, 2000);
    BOOST_CHECK_EQUAL(violations, 0);
}

// Over real boxes of the approach (wide ones included), every pair the mean-value
// forms separate is disjoint at every sampled angle of the box, by the exact test
// on 128-bit point enclosures; and the forms do separate pairs the plain
// enclosures cannot (else the shortcut would be untested).
BOOST_AUTO_TEST_CASE(mean_value_separation_never_separates_touching_benches)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    BallModel bm, pm;
    std::string why;
    BOOST_REQUIRE(ball_model_init(bm, c, 64, why));
    BOOST_REQUIRE(ball_model_init(pm, c, 128, why));
    const int N = bm.N;
    dragon_state_t *ds = dragon_state_alloc(N);
    std::mt19937_64 rng(5);
    long by_mv = 0, checked = 0;
    // boxes along the approach, and boxes around the first contact (head and body 8
    // at 412.47383768 s) whose centre is still before it but whose end is past it:
    // there a form that understated the motion would separate an overlapping pair
    struct Bx { double t_hi, t_lo; };
    std::vector<Bx> boxes;
    for (double t0 : {0.0, 200.0, 380.0, 412.3})
        for (double width : {0.02, 0.1, 0.3}) {
            double hi = head_theta_at(c.model, t0);
            boxes.push_back({t0, -(hi - width)});  // t_lo < 0: an angle, not a time
        }
    const double T = 412.47383768;
    for (double before : {0.02, 0.05, 0.2, 0.5})
        for (double after : {0.2, 0.4, 0.8}) boxes.push_back({T - before, T + after * before});
    for (const Bx &bx : boxes) {
        {
            double hi = head_theta_at(c.model, bx.t_hi), lo = bx.t_lo < 0 ? -bx.t_lo : head_theta_at(c.model, bx.t_lo);
            double t0 = bx.t_hi, width = hi - lo;
            Ball a, b, th;
            arb_set_d(a.v, lo);
            arb_set_d(b.v, hi);
            arb_union(th.v, a.v, b.v, 64);
            BOOST_REQUIRE_EQUAL(dragon_chain_solve(&c.model, 0.5 * (lo + hi), -1, ds), DRAGON_OK);
            BallState st;
            if (!ball_chain(bm, th.v, ds->theta, st, why)) continue;
            std::vector<Ball> cx(4 * N), cy(4 * N);
            std::vector<CornerMV> mv(N);
            for (int k = 0; k < N; ++k) {
                arb_ptr px[4], py[4];
                for (int i = 0; i < 4; ++i) { px[i] = cx[4 * k + i].v; py[i] = cy[4 * k + i].v; }
                ball_corners(bm, st, k, px, py, &mv[k]);
            }
            // the pairs the forms separate
            std::vector<std::pair<int, int>> sep;
            for (int k = 0; k < N; ++k)
                for (int m = k + 2; m < N; ++m)
                    if (mv_separated(mv[k], mv[m])) sep.push_back({k, m});
            by_mv += (long)sep.size();
            // sample angles; check a random subset of those pairs exactly at each
            std::uniform_real_distribution<double> u(lo, hi);
            for (int s = 0; s < 6; ++s) {
                double h = s == 0 ? lo : s == 1 ? hi : u(rng);
                BOOST_REQUIRE_EQUAL(dragon_chain_solve(&c.model, h, -1, ds), DRAGON_OK);
                Ball hb;
                arb_set_d(hb.v, h);
                BallState ps;
                BOOST_REQUIRE_MESSAGE(ball_chain(pm, hb.v, ds->theta, ps, why), why);
                std::vector<Ball> qx(4 * N), qy(4 * N);
                for (int k = 0; k < N; ++k) {
                    arb_ptr px[4], py[4];
                    for (int i = 0; i < 4; ++i) { px[i] = qx[4 * k + i].v; py[i] = qy[4 * k + i].v; }
                    ball_corners(pm, ps, k, px, py);
                }
                // the point corners lie in the box's forms, and the pairs are apart
                for (size_t q = 0; q < sep.size(); q += 1 + sep.size() / 400) {
                    int k = sep[q].first, m = sep[q].second;
                    std::vector<PairKM> one{{k, m}};
                    PairsResult pr = decide_pairs(N, qx, qy, -1, -1, -1, -1, nullptr, &one);
                    BOOST_TEST_INFO("t0 " << t0 << " width " << width << " angle " << h << " pair " << k << "," << m);
                    BOOST_CHECK(pr.r == PairsResult::SAFE);
                    ++checked;
                }
            }
        }
    }
    dragon_state_free(ds);
    dragon_case_free(&c);
    BOOST_TEST_MESSAGE(by_mv << " pairs separated by the forms, " << checked << " checked at points");
    BOOST_CHECK_GT(by_mv, 1000);
    BOOST_CHECK_GT(checked, 1000);
}

// A chain solved for its first benches only is exactly the full chain's prefix
// (the chain runs from the head backwards); the refinement relies on it.
BOOST_AUTO_TEST_CASE(a_chain_solved_part_way_is_the_full_chains_prefix)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    BallModel bm;
    std::string why;
    BOOST_REQUIRE(ball_model_init(bm, c, 64, why));
    dragon_state_t *ds = dragon_state_alloc(bm.N);
    double hi = head_theta_at(c.model, 400), lo = hi - 0.05;
    Ball a, b, th;
    arb_set_d(a.v, lo);
    arb_set_d(b.v, hi);
    arb_union(th.v, a.v, b.v, 64);
    BOOST_REQUIRE_EQUAL(dragon_chain_solve(&c.model, 0.5 * (lo + hi), -1, ds), DRAGON_OK);
    BallState full, part;
    BOOST_REQUIRE(ball_chain(bm, th.v, ds->theta, full, why));
    for (int upto : {1, 9, 20, 222}) {
        BOOST_REQUIRE(ball_chain(bm, th.v, ds->theta, part, why, nullptr, upto));
        BOOST_REQUIRE_EQUAL((int)part.theta.size(), upto + 1);
        for (int k = 0; k <= upto; ++k) {
            BOOST_CHECK(arb_equal(part.theta[k].v, full.theta[k].v));
            BOOST_CHECK(arb_equal(part.x[k].v, full.x[k].v));
            BOOST_CHECK(arb_equal(part.y[k].v, full.y[k].v));
        }
    }
    dragon_state_free(ds);
    dragon_case_free(&c);
}

// A range holding the first contact (head and body 8 at about 412.4738376821 s),
// wide enough that the sweep's boxes there are refined for their few undecided
// pairs: never safe, and the pair it stops at is the contact's.
BOOST_AUTO_TEST_CASE(refining_a_boxs_undecided_pairs_keeps_every_contact)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    BallModel bm;
    std::string why;
    BOOST_REQUIRE(ball_model_init(bm, c, 64, why));
    for (double past : {1e-6, 1e-3, 0.5}) {
        double lo = head_theta_at(c.model, 412.4738376821 + past), hi = head_theta_at(c.model, 405);
        SweepOut o = sweep_head_angles(bm, lo, hi, 600, 1);  // one thread: the earliest contact is found
        BOOST_TEST_INFO("past the contact by " << past << " s: " << o.why);
        // a sweep proves safety only (contacts are witnessed at instants): at the
        // contact it must stop undecided on that pair, never go past it
        BOOST_CHECK(o.result != Sweep::SAFE);
        BOOST_CHECK(o.k == 0);
        BOOST_CHECK(o.m == 8);
        BOOST_CHECK_GT(o.refined, 0);  // the shortcut took part
    }
    // and a range ending before it is safe
    SweepOut s = sweep_head_angles(bm, head_theta_at(c.model, 412.47), head_theta_at(c.model, 405), 600, 2);
    BOOST_CHECK(s.result == Sweep::SAFE);
    dragon_case_free(&c);
}

// decide_pairs on a subset reads only the listed pairs; with exact_width, pairs
// whose enclosures are wider stay undecided, never safe.
BOOST_AUTO_TEST_CASE(subsets_and_the_exact_width_never_make_a_pair_safe)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    BallModel bm;
    std::string why;
    BOOST_REQUIRE(ball_model_init(bm, c, 128, why));
    const int N = bm.N;
    dragon_state_t *ds = dragon_state_alloc(N);
    // the troupe just after the first contact: head and body 8 overlap
    double h = head_theta_at(c.model, 412.475);
    BOOST_REQUIRE_EQUAL(dragon_chain_solve(&c.model, h, -1, ds), DRAGON_OK);
    for (double width : {0.0, 1e-3}) {
        Ball th;
        arb_set_d(th.v, h);
        mag_set_d(arb_radref(th.v), width);
        BallState st;
        BOOST_REQUIRE(ball_chain(bm, th.v, ds->theta, st, why));
        std::vector<Ball> cx(4 * N), cy(4 * N);
        for (int k = 0; k < N; ++k) {
            arb_ptr px[4], py[4];
            for (int i = 0; i < 4; ++i) { px[i] = cx[4 * k + i].v; py[i] = cy[4 * k + i].v; }
            ball_corners(bm, st, k, px, py);
        }
        std::vector<PairKM> contact{{0, 8}}, other{{0, 30}}, failed;
        PairsResult all = decide_pairs(N, cx, cy, -1, -1, -1, -1, nullptr, nullptr, &failed, SWEEP_EXACT_WIDTH);
        BOOST_CHECK(all.r != PairsResult::SAFE);
        PairsResult one = decide_pairs(N, cx, cy, -1, -1, -1, -1, nullptr, &contact, nullptr, SWEEP_EXACT_WIDTH);
        BOOST_CHECK(one.r != PairsResult::SAFE);
        if (width == 0) BOOST_CHECK(one.r == PairsResult::COLLISION);
        else BOOST_CHECK(one.r == PairsResult::UNKNOWN);  // too wide for the exact test
        PairsResult far = decide_pairs(N, cx, cy, -1, -1, -1, -1, nullptr, &other, nullptr, SWEEP_EXACT_WIDTH);
        BOOST_CHECK(far.r == PairsResult::SAFE);
    }
    dragon_state_free(ds);
    dragon_case_free(&c);
}

// The pitch forms (pitch_jet.h): at sampled pitches of a box, every corner of
// the chain solved at that pitch lies in the box's mean-value form; and a pitch
// box is proven overlapping only where the pair overlaps at every pitch of it.
BOOST_AUTO_TEST_CASE(pitch_forms_contain_the_corners_at_every_pitch_of_the_box)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"min_pitch","pitch":0.45,"tolerance":0.01,"radius":4.5}})");
    std::string why;
    const int benches[4] = {0, 5, 19, 40};
    long checked = 0;
    for (double p0 : {0.35, 0.44, 0.4503})
        for (double w : {1e-5, 1e-4, 1e-3, 1e-2}) {
            char lo[40], hi[40];
            snprintf(lo, sizeof lo, "%.10f", p0 - w / 2);
            snprintf(hi, sizeof hi, "%.10f", p0 + w / 2);
            BallModel bm;
            BOOST_REQUIRE(ball_model_init(bm, c, 64, why, lo, hi));
            const double th0 = 2 * M_PI * 4.5 / p0 * 1.02;
            Ball T;
            arb_set_d(T.v, th0);
            dragon_model_t md = c.model;
            md.pitch = p0;
            dragon_state_t *ds = dragon_state_alloc(md.benches);
            BOOST_REQUIRE_EQUAL(dragon_chain_solve(&md, th0, -1, ds), DRAGON_OK);
            PitchForm F[4];
            BOOST_REQUIRE_MESSAGE(pitch_forms(bm, bm.pitch.v, T.v, ds->theta, 4, benches, F, why), why);
            for (int s = 0; s <= 8; ++s) {
                char pt[40];
                snprintf(pt, sizeof pt, "%.12f", p0 - w / 2 + w * s / 8);
                BallModel pm;
                BOOST_REQUIRE(ball_model_init(pm, c, 128, why, pt, pt));
                md.pitch = std::strtod(pt, nullptr);
                BOOST_REQUIRE_EQUAL(dragon_chain_solve(&md, th0, -1, ds), DRAGON_OK);
                BallState st;
                BOOST_REQUIRE_MESSAGE(ball_chain(pm, T.v, ds->theta, st, why), why);
                Ball P, d, mv;
                BOOST_REQUIRE(ball_from_decimal(P.v, pt, 128));
                arb_sub(d.v, P.v, F[0].pc.v, 128);
                for (int q = 0; q < 4; ++q) {
                    Ball cx[4], cy[4];
                    arb_ptr px[4], py[4];
                    for (int i = 0; i < 4; ++i) { px[i] = cx[i].v; py[i] = cy[i].v; }
                    ball_corners(pm, st, benches[q], px, py);
                    for (int i = 0; i < 4; ++i) {
                        BOOST_TEST_INFO("pitch " << pt << " in a box of " << w << " at " << p0 << ", bench " << benches[q]);
                        arb_mul(mv.v, F[q].c1x[i].v, d.v, 128);
                        arb_add(mv.v, mv.v, F[q].c0x[i].v, 128);
                        BOOST_CHECK(arb_overlaps(mv.v, cx[i].v));
                        arb_mul(mv.v, F[q].c1y[i].v, d.v, 128);
                        arb_add(mv.v, mv.v, F[q].c0y[i].v, 128);
                        BOOST_CHECK(arb_overlaps(mv.v, cy[i].v));
                        ++checked;
                    }
                }
            }
            dragon_state_free(ds);
        }
    BOOST_CHECK_GT(checked, 1000);
    dragon_case_free(&c);
}

BOOST_AUTO_TEST_CASE(a_pitch_box_overlaps_only_if_the_pair_overlaps_throughout)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"min_pitch","pitch":0.45,"tolerance":0.01,"radius":4.5}})");
    std::string why;
    // head at 63.7984545973 rad: head and body 19 overlap for pitches below about
    // 0.4503374 m and are apart above it
    const double th0 = 63.7984545973;
    Ball T;
    BOOST_REQUIRE(ball_from_decimal(T.v, "63.7984545973", 128));
    dragon_model_t md = c.model;
    dragon_state_t *ds = dragon_state_alloc(md.benches);
    auto decide = [&](const char *lo, const char *hi) {
        BallModel bm;
        BOOST_REQUIRE(ball_model_init(bm, c, 64, why, lo, hi));
        md.pitch = 0.5 * (std::strtod(lo, nullptr) + std::strtod(hi, nullptr));
        BOOST_REQUIRE_EQUAL(dragon_chain_solve(&md, th0, -1, ds), DRAGON_OK);
        return overlap_over_pitch_box(bm, bm.pitch.v, T.v, ds->theta, 0, 19, why);
    };
    // straddling the pitch where the overlap ends, or beyond it: never proven
    const char *apart[][2] = {{"0.45030", "0.45036"}, {"0.450336", "0.450340"}, {"0.4503373", "0.4503376"},
                              {"0.4503", "0.4504"}, {"0.4504", "0.4505"}};
    for (auto &r : apart) {
        GeoResult g = decide(r[0], r[1]);
        BOOST_TEST_INFO("[" << r[0] << ", " << r[1] << "]: " << g.how);
        BOOST_CHECK(g.verdict != Geo::OVERLAP);
    }
    // below it, some box is proven (the shortcut works), and at every sampled
    // pitch of that box the pair does overlap (exact test at a point)
    int proven = 0;
    for (double w = 1e-4; w > 1e-10 && !proven; w /= 2) {
        for (double p0 : {0.4502, 0.45032, 0.450335}) {
            char lo[40], hi[40];
            snprintf(lo, sizeof lo, "%.15f", p0 - w / 2);
            snprintf(hi, sizeof hi, "%.15f", p0 + w / 2);
            if (decide(lo, hi).verdict != Geo::OVERLAP) continue;
            ++proven;
            for (int s = 0; s <= 4; ++s) {
                char pt[40];
                snprintf(pt, sizeof pt, "%.15f", p0 - w / 2 + w * s / 4);
                BallModel pm;
                BOOST_REQUIRE(ball_model_init(pm, c, 128, why, pt, pt));
                md.pitch = std::strtod(pt, nullptr);
                BOOST_REQUIRE_EQUAL(dragon_chain_solve(&md, th0, -1, ds), DRAGON_OK);
                BallState st;
                BOOST_REQUIRE(ball_chain(pm, T.v, ds->theta, st, why));
                std::vector<Ball> qx(4 * pm.N), qy(4 * pm.N);
                for (int k : {0, 19}) {
                    arb_ptr px[4], py[4];
                    for (int i = 0; i < 4; ++i) { px[i] = qx[4 * k + i].v; py[i] = qy[4 * k + i].v; }
                    ball_corners(pm, st, k, px, py);
                }
                std::vector<PairKM> one{{0, 19}};
                BOOST_TEST_INFO("pitch " << pt << " of a box proven overlapping");
                BOOST_CHECK(decide_pairs(pm.N, qx, qy, -1, -1, -1, -1, nullptr, &one).r == PairsResult::COLLISION);
            }
        }
    }
    BOOST_CHECK_GT(proven, 0);
    dragon_state_free(ds);
    dragon_case_free(&c);
}

// Non-finite enclosures decide nothing: a NaN corner bound must not vanish in a
// min/max (the bounding box, the projections), and the exact test must not read
// an indeterminate ball as the rational 0.
BOOST_AUTO_TEST_CASE(non_finite_enclosures_never_separate_or_overlap)
{
    const int N = 4;
    std::vector<Ball> cx(4 * N), cy(4 * N);
    for (int k = 0; k < N; ++k)
        for (int i = 0; i < 4; ++i) {
            arb_set_d(cx[4 * k + i].v, 3.0 * k + (i == 0 || i == 1 ? 1 : 0));
            arb_set_d(cy[4 * k + i].v, i == 1 || i == 2 ? 1 : 0);
        }
    BOOST_CHECK(decide_pairs(N, cx, cy).r == PairsResult::SAFE);  // unit squares 2 apart
    // bench 3 sits on bench 0, but one of its corners is indeterminate
    for (int i = 0; i < 4; ++i) {
        arb_set(cx[12 + i].v, cx[i].v);
        arb_set(cy[12 + i].v, cy[i].v);
    }
    arb_indeterminate(cx[13].v);
    PairsResult r = decide_pairs(N, cx, cy);
    BOOST_CHECK(r.r != PairsResult::SAFE);
    std::vector<PairKM> one{{0, 3}};
    BOOST_CHECK(decide_pairs(N, cx, cy, -1, -1, -1, -1, nullptr, &one).r == PairsResult::UNKNOWN);
    arb_srcptr ax[4], ay[4], bx[4], by[4];
    for (int i = 0; i < 4; ++i) { ax[i] = cx[i].v; ay[i] = cy[i].v; bx[i] = cx[12 + i].v; by[i] = cy[12 + i].v; }
    BOOST_CHECK(exact_decide(ax, ay, bx, by).verdict == Geo::UNKNOWN);
    // moved far away, still indeterminate: not proven apart either
    for (int i = 0; i < 4; ++i) arb_add_ui(cy[12 + i].v, cy[12 + i].v, 50, 64);
    arb_indeterminate(cx[13].v);
    BOOST_CHECK(exact_decide(ax, ay, bx, by).verdict == Geo::UNKNOWN);
    BOOST_CHECK(decide_pairs(N, cx, cy, -1, -1, -1, -1, nullptr, &one).r == PairsResult::UNKNOWN);
}

// Reuse between claims (verify/reuse.*): a stored statement answers only what it
// implies -- the same model and pair filter, a range inside the stored one, a bound
// at or above the stored one; every other query is left to be proven.
BOOST_AUTO_TEST_CASE(reuse_answers_only_what_a_stored_proof_implies)
{
    reuse_clear();
    reuse_enable(true);
    dragon_case_t a = load(R"({"id":"a","claim":{"kind":"safe_until","time":100}})");
    dragon_case_t b = load(R"({"id":"b","model":{"pitch":0.5500000001},"claim":{"kind":"safe_until","time":100}})");
    const std::string ka = reuse_sweep_key(a, -1, -1, -1, -1), kb = reuse_sweep_key(b, -1, -1, -1, -1);
    BOOST_CHECK(ka != kb);
    BOOST_CHECK(ka != reuse_sweep_key(a, 0, 8, -1, -1));   // leaving a pair out proves less
    BOOST_CHECK(ka != reuse_sweep_key(a, -1, -1, 0, 8));   // one pair alone proves less
    reuse_spiral_store(ka, 20.0, 30.0, "claim-a");
    double todo = 0;
    std::string note, owner;
    BOOST_CHECK(reuse_spiral(ka, 20.0, 30.0, todo, &note, &owner));
    BOOST_CHECK_EQUAL(owner, "claim-a");  // the claim whose proof answers is named
    BOOST_CHECK(note.find("the earlier claim claim-a") != std::string::npos);
    BOOST_CHECK(reuse_spiral(ka, 21.0, 29.0, todo, nullptr));
    BOOST_CHECK(!reuse_spiral(kb, 21.0, 29.0, todo, nullptr));                 // another model
    BOOST_CHECK(!reuse_spiral(ka, 19.0, 31.0, todo, nullptr) && todo == 31.0);  // the top is not covered: all of it
    BOOST_CHECK(!reuse_spiral(ka, 19.0, 30.0, todo, nullptr) && todo == 20.0);  // only [19, 20] is left
    BOOST_CHECK(!reuse_spiral(ka, std::nextafter(20.0, 0), 30.0, todo, nullptr) && todo == 20.0);
    // U-turn covers with a bound: only a bound at or above the stored one is implied
    const std::string ku = reuse_key(a, "1.7");
    BOOST_CHECK(ku != reuse_key(a, "1.70000001"));
    Ball t1, t2, t0;
    arb_set_str(t1.v, "1.6", 64);
    arb_set_str(t2.v, "1.7", 64);
    arb_set_str(t0.v, "1.5", 64);
    // its boxes: the largest bound 1.55 lies on [8, 10], outside [-5, 5]
    std::vector<CoverBound> boxes{{-10.0, -4.0, 1.2}, {-4.0, 2.0, 1.3}, {2.0, 8.0, 1.25}, {8.0, 10.0, 1.55}};
    reuse_uturn_store(ku, t1.v, -10.0, 10.0, boxes, "claim-u");
    double lo = 0, hi = 0, mu = 0;
    BOOST_CHECK(reuse_uturn(ku, t2.v, -5.0, 5.0, lo, hi, mu, &owner) && lo == -5.0 && hi == 5.0);
    BOOST_CHECK_EQUAL(mu, 1.3);  // over the asked range, not the stored one (1.55)
    BOOST_CHECK_EQUAL(owner, "claim-u");
    BOOST_CHECK(reuse_uturn(ku, t2.v, -5.0, 9.0, lo, hi, mu) && mu == 1.55);
    BOOST_CHECK(reuse_uturn(ku, t1.v, -20.0, 5.0, lo, hi, mu) && lo == -10.0 && hi == 5.0);  // a part of it
    BOOST_CHECK(!reuse_uturn(ku, t0.v, -5.0, 5.0, lo, hi, mu));     // a smaller bound is not implied
    BOOST_CHECK(!reuse_uturn(ku, nullptr, -5.0, 5.0, lo, hi, mu));  // a ratio cover says nothing of collisions
    BOOST_CHECK(!reuse_uturn(ku, t2.v, 11.0, 12.0, lo, hi, mu));    // outside the stored range
    // the cover proved |R| < lower(stored tau): an asked tau whose lower end is below
    // that is not implied, however close its midpoint
    Ball fuzzy;
    arb_set_str(fuzzy.v, "1.6 +/- 1e-10", 64);
    BOOST_CHECK(!reuse_uturn(ku, fuzzy.v, -5.0, 5.0, lo, hi, mu));
    // off: nothing is answered
    reuse_enable(false);
    BOOST_CHECK(!reuse_spiral(ka, 21.0, 29.0, todo, nullptr));
    reuse_clear();
    dragon_case_free(&a);
    dragon_case_free(&b);
}

// Through whole claims: a safe range proven for an earlier, shorter claim must not
// certify a later claim that runs into the first collision (412.47 s).
BOOST_AUTO_TEST_CASE(a_reused_sweep_never_certifies_past_a_collision)
{
    reuse_clear();
    reuse_enable(true);
    dragon_case_t s1 = load(R"({"id":"a","claim":{"kind":"safe_until","time":412.4738}})");
    dragon_case_t s2 = load(R"({"id":"b","claim":{"kind":"safe_until","time":412.474}})");
    Outcome o1 = decide_case(s1, Options()), o2 = decide_case(s2, Options()), o3 = decide_case(s1, Options());
    BOOST_CHECK(o1.verdict == Verdict::CERTIFIED);
    BOOST_CHECK(o2.verdict == Verdict::REFUTED);
    BOOST_CHECK(o3.verdict == Verdict::CERTIFIED);
    BOOST_CHECK(o3.sentence.find("proven by the earlier claim a of this run") != std::string::npos);  // it was reused, and says whose
    BOOST_CHECK_EQUAL(o3.reused_from, "a");
    reuse_enable(false);
    reuse_clear();
    dragon_case_free(&s1);
    dragon_case_free(&s2);
}

// The tangency lemma on the whole-chain sweep (a grazing contact too far back in
// the chain to be refined alone: head and body 32 of 62 benches, audit seed 3 claim
// 52, UNDECIDED before the lemma ran there): it certifies safety up to just before
// the contact, and never across it (the benches overlap from about 214.1854641840681 s
// to 214.18546418407 s: a graze).
BOOST_AUTO_TEST_CASE(the_lemma_on_whole_chain_boxes_never_certifies_across_a_graze)
{
    const std::string model = R"("model":{"pitch":0.3848,"head_speed":2.605,"benches":62,"start_turn":31})";
    dragon_case_t before = load(R"({"id":"a",)" + model + R"(,"claim":{"kind":"safe_until","time":214.18546418}})");
    dragon_case_t across = load(R"({"id":"b",)" + model + R"(,"claim":{"kind":"safe_until","time":214.185464184069}})");
    dragon_case_t first = load(R"({"id":"c",)" + model +
                               R"(,"claim":{"kind":"first_collision","time":214.18546418442776,"tolerance":1.3814656085742172e-09,"pair":[0,32]}})");
    Outcome ob = decide_case(before, Options()), oa = decide_case(across, Options()), of = decide_case(first, Options());
    // the sweep itself over head angles around the graze (the claims above let the
    // solver's witness refute first): never SAFE
    BallModel bm;
    std::string why;
    BOOST_REQUIRE(ball_model_init(bm, across, 64, why));
    const double lo = head_theta_at(across.model, 214.18546418407), hi = head_theta_at(across.model, 214.1854641830);
    SweepOut sw = sweep_head_angles(bm, lo, hi, 60, 2);
    BOOST_TEST_INFO(sw.why);
    BOOST_CHECK(sw.result != Sweep::SAFE);  // UNDECIDED: an overlap of ~1e-17 m is below 64-bit balls
    BOOST_TEST_INFO(ob.sentence);
    BOOST_CHECK(ob.verdict == Verdict::CERTIFIED);
    BOOST_CHECK(ob.sentence.find("tangency lemma") != std::string::npos);  // the path under test ran
    BOOST_TEST_INFO(oa.sentence);
    BOOST_CHECK(oa.verdict == Verdict::REFUTED);
    BOOST_TEST_INFO(of.sentence);
    BOOST_CHECK(of.verdict == Verdict::CERTIFIED);
    dragon_case_free(&before);
    dragon_case_free(&across);
    dragon_case_free(&first);
}

// meet's fast path (the smaller ball when it provably lies inside the other) must
// never lose the intersection or hide a disjoint pair: over nested, overlapping,
// touching and disjoint balls at scales from 1e-18 to 1e6, with edges a few ulps
// of the midpoint apart, the result contains arb_intersection's, is no wider than
// the tighter input (up to its rounding), and is false exactly when they are
// disjoint (x then unchanged).
BOOST_AUTO_TEST_CASE(meet_keeps_the_intersection_and_reports_disjoint_balls)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    int nested = 0, partial = 0, apart = 0;
    for (int i = 0; i < 20000; ++i) {
        const double scale = std::pow(10.0, (int)(rng() % 25) - 18), centre = u(rng) * std::pow(10.0, (int)(rng() % 7));
        Ball x, y, x0, in;
        arb_set_d(x.v, centre);
        mag_set_d(arb_radref(x.v), scale * (0.5 + 0.5 * u(rng)) + 1e-300);
        // y: around x's edge or inside it, its own radius of any size
        double off = scale * (i % 4 == 0 ? u(rng) : 1 + std::ldexp(u(rng), -(int)(rng() % 60)));
        arb_set_d(y.v, centre);
        Ball o;
        arb_set_d(o.v, off);
        arb_add(y.v, y.v, o.v, 200);
        mag_set_d(arb_radref(y.v), std::fabs(off) * std::ldexp(1.0, -(int)(rng() % 8)) * (i % 3 == 0 ? 1 : 0.5) + 1e-300);
        if (i % 2) arb_swap(x.v, y.v);
        arb_set(x0.v, x.v);
        bool overl = arb_overlaps(x.v, y.v);
        bool had = arb_intersection(in.v, x.v, y.v, 200) != 0;
        bool ok = meet(x.v, y.v, 64);
        BOOST_TEST_INFO("case " << i << ": x " << ball_str(x0.v, 25) << ", y " << ball_str(y.v, 25));
        BOOST_REQUIRE_EQUAL(ok, overl);
        if (!ok) {
            BOOST_CHECK(arb_equal(x.v, x0.v));
            ++apart;
            continue;
        }
        BOOST_REQUIRE(had);
        // both ends of the exact intersection lie in the result
        arf_t l1, l2, h1, h2, r;
        arf_init(l1); arf_init(l2); arf_init(h1); arf_init(h2); arf_init(r);
        arf_set_mag(r, arb_radref(x0.v));
        arf_sub(l1, arb_midref(x0.v), r, ARF_PREC_EXACT, ARF_RND_DOWN);
        arf_add(h1, arb_midref(x0.v), r, ARF_PREC_EXACT, ARF_RND_DOWN);
        arf_set_mag(r, arb_radref(y.v));
        arf_sub(l2, arb_midref(y.v), r, ARF_PREC_EXACT, ARF_RND_DOWN);
        arf_add(h2, arb_midref(y.v), r, ARF_PREC_EXACT, ARF_RND_DOWN);
        arf_max(l1, l1, l2);
        arf_min(h1, h1, h2);
        BOOST_CHECK(arb_contains_arf(x.v, l1) && arb_contains_arf(x.v, h1));
        arf_clear(l1); arf_clear(l2); arf_clear(h1); arf_clear(h2); arf_clear(r);
        mag_t mn;
        mag_init(mn);
        mag_min(mn, arb_radref(x0.v), arb_radref(y.v));
        BOOST_CHECK_LE(mag_get_d(arb_radref(x.v)), mag_get_d(mn) * (1 + 1e-12) + 1e-300 + std::ldexp(std::fabs(centre), -60));
        mag_clear(mn);
        (arb_contains(x0.v, y.v) || arb_contains(y.v, x0.v) ? nested : partial)++;
    }
    // edges 2^-k apart, exactly (dyadic midpoints, radius 1/2): y = [1/2 + e +- 1/2]
    // against x = [0 +- 1] sticks out by e > 0 (its intersection is [e, 1]) or lies
    // inside (e <= 0); y = [3/2 + e +- 1/2] is disjoint for e > 0 and touches at 1 for e = 0
    for (int k = 30; k <= 80; ++k)
        for (int sg : {-1, 0, 1}) {
            Ball x, y, e;
            arb_zero(x.v);
            mag_one(arb_radref(x.v));
            arb_one(e.v);
            arb_mul_2exp_si(e.v, e.v, -k);
            arb_mul_si(e.v, e.v, sg, 64);
            for (int far = 0; far < 2; ++far) {
                Ball xx;
                arb_set(xx.v, x.v);
                arb_set_d(y.v, far ? 1.5 : 0.5);
                arb_add(y.v, y.v, e.v, ARF_PREC_EXACT);
                mag_set_ui_2exp_si(arb_radref(y.v), 1, -1);  // exactly 1/2 (mag_set_d rounds up)
                BOOST_TEST_INFO("k " << k << ", sign " << sg << (far ? ", far" : ", near"));
                bool ok = meet(xx.v, y.v, 64);
                BOOST_CHECK_EQUAL(ok, !(far && sg > 0));
                if (!far) BOOST_CHECK(arb_contains(xx.v, y.v) == (sg <= 0) || arb_contains_arf(xx.v, arb_midref(y.v)));
                if (ok) {
                    arf_t one;
                    arf_init(one);
                    arf_one(one);
                    if (sg == 0 || (!far && sg > 0)) BOOST_CHECK(arb_contains_arf(xx.v, one));  // 1 is in both
                    arf_clear(one);
                }
            }
        }
    BOOST_TEST_MESSAGE("meet: " << nested << " nested, " << partial << " partial, " << apart << " disjoint");
    BOOST_CHECK_GT(nested, 1000);
    BOOST_CHECK_GT(partial, 1000);
    BOOST_CHECK_GT(apart, 1000);
}

// ball_from_decimal builds m 10^e from the digits itself (no arb_set_str): on random
// decimals the ball holds the exact rational, is at most about 2^-prec wide relative to it,
// and meets arb_set_str's ball; texts that are not decimals are refused.
#include <flint/fmpq.h>
#include "decimal.h"
BOOST_AUTO_TEST_CASE(decimals_become_balls_holding_the_exact_rational)
{
    std::mt19937_64 rng(28);
    for (int i = 0; i < 20000; ++i) {
        std::string t = (rng() & 1) ? "-" : "";
        const int ni = (int)(rng() % 6), nf = (int)(rng() % 20);
        t += ni ? std::to_string(1 + rng() % 9) : "0";
        for (int k = 1; k < ni; ++k) t += char('0' + rng() % 10);
        if (nf) t += ".";
        for (int k = 0; k < nf; ++k) t += char('0' + rng() % 10);
        if (rng() % 4 == 0) t += "e" + std::to_string((long)(rng() % 81) - 40);
        const slong prec = (rng() & 1) ? 64 : 128 + (slong)(rng() % 200);
        Ball b, s;
        BOOST_TEST_INFO(t << " at " << prec << " bits");
        BOOST_REQUIRE(ball_from_decimal(b.v, t.c_str(), prec));
        // the exact rational m 10^e
        mpz_t m;
        mpz_init(m);
        long e;
        BOOST_REQUIRE(parse_decimal(t.c_str(), m, e));
        fmpq_t q;
        fmpq_init(q);
        fmpz_t p10;
        fmpz_init(p10);
        fmpz_ui_pow_ui(p10, 10, (ulong)std::labs(e));
        fmpz_set_mpz(fmpq_numref(q), m);
        if (e >= 0) fmpz_mul(fmpq_numref(q), fmpq_numref(q), p10);
        else fmpz_set(fmpq_denref(q), p10);
        fmpq_canonicalise(q);
        BOOST_CHECK(arb_contains_fmpq(b.v, q));
        if (!fmpq_is_zero(q)) BOOST_CHECK_GE(arb_rel_accuracy_bits(b.v), prec - 2);  // or exact
        else BOOST_CHECK(arb_is_zero(b.v));
        BOOST_REQUIRE_EQUAL(arb_set_str(s.v, t.c_str(), prec), 0);
        BOOST_CHECK(arb_overlaps(b.v, s.v));
        fmpz_clear(p10);
        fmpq_clear(q);
        mpz_clear(m);
    }
    Ball b;
    for (const char *bad : {"", "-", ".", "1.2.3", "1e", "1e+", "0x10", "1,5", "nan", "inf", "1e100001", " 1", "1e 5", "1e+ 5", "1e-"})
        BOOST_CHECK_MESSAGE(!ball_from_decimal(b.v, bad, 128), bad);
}

// BOX_NEWTON_TRIES: an interval Newton allowed fewer steps before its proof only fails
// sooner -- it returns false and claims nothing -- and with every try it proves the
// same root. Here F(x) = x - 1 and F' is enclosed by [-1, 1] (true, and useless) until
// the box is narrower than 2^-20: the proof needs ~20 halvings first.
BOOST_AUTO_TEST_CASE(newton_with_fewer_tries_fails_rather_than_proves_less)
{
    static_assert(detail::BOX_NEWTON_TRIES < 20, "the case below needs ~20 halvings before its proof");
    auto F = [](arb_t o, const arb_t x) { arb_sub_ui(o, x, 1, 128); };
    auto dF = [](arb_t o, const arb_t X) {
        if (mag_cmp_2exp_si(arb_radref(X), -20) > 0) { arb_zero(o); mag_one(arb_radref(o)); }  // [-1, 1]: holds F' = 1
        else arb_one(o);
    };
    Ball X, Y, r;
    arb_one(r.v);
    std::string why;
    BOOST_CHECK(!detail::interval_newton(F, dF, 1.0 + 1e-9, 1.0, X.v, 128, why, detail::BOX_NEWTON_TRIES));
    BOOST_CHECK(why.find("did not contract") != std::string::npos);
    BOOST_REQUIRE(detail::interval_newton(F, dF, 1.0 + 1e-9, 1.0, X.v, 128, why));
    BOOST_CHECK(arb_contains(X.v, r.v));
    // where the proof comes early, both prove the same ball
    BOOST_REQUIRE(detail::interval_newton(F, dF, 1.0 + 1e-9, 1e-7, X.v, 128, why, detail::BOX_NEWTON_TRIES));
    BOOST_REQUIRE(detail::interval_newton(F, dF, 1.0 + 1e-9, 1e-7, Y.v, 128, why));
    BOOST_CHECK(arb_equal(X.v, Y.v));
    BOOST_CHECK(arb_contains(X.v, r.v));
    // the rule: a box gets the cap; a point and a ball narrower than 2^-30 of itself do not
    Ball box, narrow;
    arb_set_d(box.v, 14.0);
    mag_set_d(arb_radref(box.v), 0.1);
    arb_set_d(narrow.v, 14.0);
    mag_set_d(arb_radref(narrow.v), 1e-15);
    BOOST_CHECK_EQUAL(detail::newton_tries(box.v), detail::BOX_NEWTON_TRIES);
    BOOST_CHECK_EQUAL(detail::newton_tries(narrow.v), 60);
    BOOST_CHECK_EQUAL(detail::newton_tries(r.v), 60);
}
