// The U-turn path: continuity at the joints, unit speed, the ratio sweep, the
// chain on every piece and across joints, exact speeds, and the speed peak.
#define BOOST_TEST_MODULE uturn
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include <dragon.h>
#include "state_guard.h"

namespace {
dragon_uturn_t path(double pitch = 1.7, double radius = 4.5, double ratio = 2)
{
    dragon_uturn_t u;
    BOOST_REQUIRE_EQUAL(dragon_uturn_init(pitch, radius, ratio, &u), DRAGON_OK);
    return u;
}
dragon_model_t model17()
{
    dragon_model_t m = dragon_model_default();
    m.pitch = 1.7;
    return m;
}
void at(const dragon_uturn_t &u, double s, double xy[2], double t[2] = nullptr, double *k = nullptr)
{
    double tt[2];
    BOOST_REQUIRE_EQUAL(dragon_uturn_eval(&u, s, xy, t ? t : tt, k), DRAGON_OK);
}
}  // namespace

BOOST_AUTO_TEST_CASE(position_and_tangent_are_continuous_at_every_joint)
{
    for (double pitch : {1.7, 1.0, 2.5})
        for (double ratio : {0.5, 1.0, 2.0, 3.0}) {
            dragon_uturn_t u = path(pitch, 4.5, ratio);
            for (double s : {0.0, u.len1, u.length}) {
                double a[2], ta[2], b[2], tb[2];
                at(u, s - 1e-9, a, ta);
                at(u, s + 1e-9, b, tb);
                BOOST_TEST_INFO("pitch " << pitch << " ratio " << ratio << " joint s = " << s);
                BOOST_CHECK_LT(std::hypot(a[0] - b[0], a[1] - b[1]), 3e-9);
                BOOST_CHECK_LT(std::hypot(ta[0] - tb[0], ta[1] - tb[1]), 1e-8);
            }
            // the named points are where the pieces meet
            double p[2];
            at(u, 0, p);
            BOOST_CHECK_LT(std::hypot(p[0] - u.entry[0], p[1] - u.entry[1]), 1e-12);
            at(u, u.len1, p);
            BOOST_CHECK_LT(std::hypot(p[0] - u.joint[0], p[1] - u.joint[1]), 1e-12);
            at(u, u.length, p);
            BOOST_CHECK_LT(std::hypot(p[0] - u.exit[0], p[1] - u.exit[1]), 1e-12);
            BOOST_CHECK_CLOSE(std::hypot(u.entry[0], u.entry[1]), 4.5, 1e-12);
            // the arcs touch: |C1 - C2| = r1 + r2, and the exit is the entry reflected
            BOOST_CHECK_CLOSE(std::hypot(u.c1[0] - u.c2[0], u.c1[1] - u.c2[1]), u.r1 + u.r2, 1e-11);
            BOOST_CHECK_CLOSE(u.r1, ratio * u.r2, 1e-12);
            BOOST_CHECK_EQUAL(u.exit[0], -u.entry[0]);
        }
}

BOOST_AUTO_TEST_CASE(arc_length_parametrisation_has_unit_speed)
{
    dragon_uturn_t u = path();
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> S(-120, 120);
    for (int i = 0; i < 400; ++i) {
        double s = S(rng), h = 1e-5, a[2], b[2], t[2], c[2];
        at(u, s - h, a);
        at(u, s + h, b);
        at(u, s, c, t);
        double vx = (b[0] - a[0]) / (2 * h), vy = (b[1] - a[1]) / (2 * h);
        BOOST_TEST_INFO("s = " << s);
        BOOST_CHECK_CLOSE(std::hypot(vx, vy), 1.0, 1e-4);           // |dX/ds| = 1
        BOOST_CHECK_LT(std::hypot(vx - t[0], vy - t[1]), 1e-5);      // the tangent is dX/ds
        BOOST_CHECK_CLOSE(std::hypot(t[0], t[1]), 1.0, 1e-12);
    }
    // curvature: 1/r on the arcs (clockwise, then counter-clockwise)
    double p[2], t[2], k;
    at(u, 0.5 * u.len1, p, t, &k);
    BOOST_CHECK_CLOSE(k, -1 / u.r1, 1e-12);
    at(u, u.len1 + 0.5 * u.len2, p, t, &k);
    BOOST_CHECK_CLOSE(k, 1 / u.r2, 1e-12);
    // the length by chords agrees with the closed form
    double L = 0, q0[2], q1[2];
    at(u, 0, q0);
    for (int j = 1; j <= 200000; ++j) {
        at(u, u.length * j / 200000.0, q1);
        L += std::hypot(q1[0] - q0[0], q1[1] - q0[1]);
        q0[0] = q1[0];
        q0[1] = q1[1];
    }
    BOOST_CHECK_CLOSE(L, u.length, 1e-7);
}

// The shortening question: with the entry and exit fixed, tangent everywhere,
// changing the ratio moves the joint but not r1 + r2, the swept angle or the length.
BOOST_AUTO_TEST_CASE(ratio_sweep_leaves_the_length_unchanged)
{
    dragon_uturn_t ref = path();
    double lengths_min = 1e9, lengths_max = 0;
    for (double ratio = 0.25; ratio <= 8.0; ratio *= 1.25) {
        dragon_uturn_t u = path(1.7, 4.5, ratio);
        BOOST_TEST_INFO("ratio " << ratio);
        BOOST_CHECK_CLOSE(u.r1 + u.r2, ref.r1 + ref.r2, 1e-12);
        BOOST_CHECK_CLOSE(u.alpha, ref.alpha, 1e-12);
        lengths_min = std::fmin(lengths_min, u.length);
        lengths_max = std::fmax(lengths_max, u.length);
        // the joint moves
        if (std::fabs(ratio - 2) > 0.1)
            BOOST_CHECK_GT(std::hypot(u.joint[0] - ref.joint[0], u.joint[1] - ref.joint[1]), 1e-3);
        // both arcs are still tangent (the curve is C^1 at the joint)
        double a[2], b[2], ta[2], tb[2];
        at(u, u.len1 - 1e-9, a, ta);
        at(u, u.len1 + 1e-9, b, tb);
        BOOST_CHECK_LT(std::hypot(ta[0] - tb[0], ta[1] - tb[1]), 1e-8);
    }
    BOOST_CHECK_LE((lengths_max - lengths_min) / lengths_min, 1e-14);
    // and the length is what the closed form says: (R sqrt(1+th^2)/th) * 2 atan(th)
    double th = ref.theta_a;
    BOOST_CHECK_CLOSE(ref.length, 4.5 * std::sqrt(1 + th * th) / th * 2 * std::atan(th), 1e-12);
    // a larger circle gives a longer turn: the radius is what would have to give
    BOOST_CHECK_GT(path(1.7, 4.0).length, 0.0);
    BOOST_CHECK_LT(path(1.7, 4.0).length, ref.length);
}

BOOST_AUTO_TEST_CASE(chain_on_the_path_first_root_behind_on_every_piece)
{
    dragon_model_t m = model17();
    int seen[4][4] = {};  // (piece of handle k, piece of handle k+1)
    for (double ratio : {2.0, 1.0, 3.0}) {
        dragon_uturn_t u = path(1.7, 4.5, ratio);
        State st(m.benches);
        for (double t = -100; t <= 100; t += 0.37) {
            BOOST_REQUIRE_EQUAL(dragon_uturn_state_at_time(&m, &u, t, st.s), DRAGON_OK);
            for (int k = 0; k + 1 < st->n_handles; ++k) {
                double d = dragon_model_spacing(&m, k);
                double dist = std::hypot(st->x[k + 1] - st->x[k], st->y[k + 1] - st->y[k]);
                BOOST_TEST_INFO("ratio " << ratio << " t " << t << " handle " << k);
                BOOST_CHECK_LE(std::fabs(dist - d), 1e-10);
                BOOST_CHECK_LT(st->theta[k + 1], st->theta[k]);
                ++seen[st->piece[k]][st->piece[k + 1]];
                // the position matches the arc length it claims
                double p[2];
                at(u, st->theta[k + 1], p);
                BOOST_CHECK_LT(std::hypot(p[0] - st->x[k + 1], p[1] - st->y[k + 1]), 1e-9);
                // no earlier root: every point of the path between them is nearer than d
                if (k < 30 || k % 23 == 0)
                    for (int j = 1; j < 60; ++j) {
                        double s = st->theta[k] + (st->theta[k + 1] - st->theta[k]) * j / 60.0;
                        at(u, s, p);
                        BOOST_CHECK_LT(std::hypot(p[0] - st->x[k], p[1] - st->y[k]), d);
                    }
            }
        }
    }
    // every piece and every crossing of a joint was exercised
    for (int p = 0; p < 4; ++p) BOOST_CHECK_GT(seen[p][p], 0);
    BOOST_CHECK_GT(seen[1][0], 0);
    BOOST_CHECK_GT(seen[2][1], 0);
    BOOST_CHECK_GT(seen[3][2], 0);
}

BOOST_AUTO_TEST_CASE(speeds_agree_with_differences)
{
    dragon_model_t m = model17();
    dragon_uturn_t u = path();
    State a(m.benches), b(m.benches), c(m.benches);
    for (double t : {-80.0, -0.3, 1.1, 5.0, 9.7, 14.48, 30.0, 77.0}) {
        double h = 1e-5;
        BOOST_REQUIRE_EQUAL(dragon_uturn_state_at_time(&m, &u, t - h, a.s), DRAGON_OK);
        BOOST_REQUIRE_EQUAL(dragon_uturn_state_at_time(&m, &u, t + h, b.s), DRAGON_OK);
        BOOST_REQUIRE_EQUAL(dragon_uturn_state_at_time(&m, &u, t, c.s), DRAGON_OK);
        for (int k = 0; k < c->n_handles; ++k) {
            double vx = (b->x[k] - a->x[k]) / (2 * h), vy = (b->y[k] - a->y[k]) / (2 * h);
            BOOST_TEST_INFO("t " << t << " handle " << k);
            BOOST_CHECK_LT(std::fabs(std::hypot(vx, vy) - c->speed[k]), 1e-5);
            BOOST_CHECK_LT(std::hypot(vx - c->vx[k], vy - c->vy[k]), 1e-5);
        }
    }
    // speeds scale with the head speed
    dragon_model_t m2 = m;
    m2.head_speed = 1.5;
    BOOST_REQUIRE_EQUAL(dragon_uturn_chain(&m2, &u, 9.0, a.s), DRAGON_OK);
    BOOST_REQUIRE_EQUAL(dragon_uturn_chain(&m, &u, 9.0, b.s), DRAGON_OK);
    for (int k = 0; k < a->n_handles; ++k) BOOST_CHECK_CLOSE(a->speed[k], 1.5 * b->speed[k], 1e-12);
}

BOOST_AUTO_TEST_CASE(the_speed_peak_is_a_bracketed_local_maximum)
{
    dragon_model_t m = model17();
    dragon_uturn_t u = path();
    dragon_maxspeed_t r;
    BOOST_REQUIRE_EQUAL(dragon_uturn_max_ratio(&m, &u, -100, 100, 0.1, 2, &r), DRAGON_OK);
    BOOST_CHECK_LE(r.ratio_lo, r.ratio_hi);
    BOOST_CHECK_LE(r.t_hi - r.t_lo, 1e-9);
    BOOST_CHECK_CLOSE(r.speed_lo, 2 / r.ratio_hi, 1e-13);
    BOOST_CHECK_CLOSE(r.speed_hi, 2 / r.ratio_lo, 1e-13);
    State st(m.benches);
    double tm = 0.5 * (r.t_lo + r.t_hi), g;
    int k;
    BOOST_REQUIRE_EQUAL(dragon_uturn_ratio_at(&m, &u, tm, st.s, &g, &k), DRAGON_OK);
    BOOST_CHECK_EQUAL(k, r.handle);
    // a local maximum: nothing nearby is higher
    for (double dt : {1e-6, 1e-4, 1e-2, 0.1}) {
        double gl, gr;
        BOOST_REQUIRE_EQUAL(dragon_uturn_ratio_at(&m, &u, tm - dt, st.s, &gl, nullptr), DRAGON_OK);
        BOOST_REQUIRE_EQUAL(dragon_uturn_ratio_at(&m, &u, tm + dt, st.s, &gr, nullptr), DRAGON_OK);
        BOOST_TEST_INFO("dt " << dt);
        BOOST_CHECK_LE(gl, r.ratio_hi);
        BOOST_CHECK_LE(gr, r.ratio_hi);
    }
    // and the global one on a scan ten times finer than the search's
    double best = 0, int_best = 0;
    for (int i = 0; i <= 20000; ++i) {
        double t = -100 + 0.01 * i;
        BOOST_REQUIRE_EQUAL(dragon_uturn_ratio_at(&m, &u, t, st.s, &g, nullptr), DRAGON_OK);
        best = std::fmax(best, g);
        if (i % 100 == 0) int_best = std::fmax(int_best, g);
    }
    BOOST_CHECK_LE(best, r.ratio_hi);
    // integer-second sampling misses the peak (the pitfall DESIGN names)
    BOOST_CHECK_LT(int_best, r.ratio_lo - 1e-4);
}

BOOST_AUTO_TEST_CASE(invalid_geometry_is_rejected)
{
    dragon_uturn_t u;
    BOOST_CHECK_EQUAL(dragon_uturn_init(NAN, 4.5, 2, &u), DRAGON_E_INVAL);
    BOOST_CHECK_EQUAL(dragon_uturn_init(1.7, -1, 2, &u), DRAGON_E_INVAL);
    BOOST_CHECK_EQUAL(dragon_uturn_init(1.7, 4.5, 0, &u), DRAGON_E_INVAL);
    BOOST_CHECK_EQUAL(dragon_uturn_init(1.7, 4.5, INFINITY, &u), DRAGON_E_INVAL);
    BOOST_CHECK_EQUAL(dragon_uturn_init(1.7, 4.5, 2, nullptr), DRAGON_E_INVAL);
    u = path();
    BOOST_CHECK_EQUAL(dragon_uturn_eval(&u, NAN, nullptr, nullptr, nullptr), DRAGON_E_INVAL);
    dragon_model_t m = model17();
    dragon_maxspeed_t r;
    BOOST_CHECK_EQUAL(dragon_uturn_max_ratio(&m, &u, 10, -10, 0.1, 2, &r), DRAGON_E_INVAL);
    BOOST_CHECK_EQUAL(dragon_uturn_max_ratio(&m, &u, -10, 10, 0.1, -2, &r), DRAGON_E_INVAL);
}

namespace {
struct TightTurn {
    double pitch, speed;
    int benches;
    double radius, ratio, t0, t1;
};
// the U-turns on which the audit found the peak search wrong (cases/regress/)
const TightTurn tight_turns[] = {
    {1.9614, 2.017, 25, 5.43, 2.91, -73, 49},  // seed 1 claim 2: a jump where handle 1's root changes arc
    {1.4105, 1.58, 2, 3.51, 3.76, -8, 62},     // seed 31 claim 17: a spike to 11.3 on the small arc
    {1.9239, 0.171, 97, 6.58, 3.95, -59, 51},  // seed 1 claim 5: a spike to 7.0 outside the window at the answer
};
double dense_max_ratio(const dragon_model_t &m, const dragon_uturn_t &u, double t0, double t1, double dt)
{
    State st(m.benches);
    double best = 0, g;
    int n = (int)std::ceil((t1 - t0) / dt);
    for (int i = 0; i <= n; ++i) {
        double t = i == n ? t1 : t0 + i * dt;
        if (dragon_uturn_ratio_at(&m, &u, m.head_speed * t, st.s, &g, nullptr) == DRAGON_OK) best = std::fmax(best, g);
    }
    return best;
}
}  // namespace

// The peak search's answer is at least every sample of a grid 20 times finer
// than its scan (both window ends included): the zoom's best sample stands where
// the golden section walks off a jump of the ratio (seed 1 claim 2 reported 1.06
// against 8.58 before).
BOOST_AUTO_TEST_CASE(the_peak_search_is_not_below_a_finer_grid_on_tight_turns)
{
    for (const TightTurn &c : tight_turns) {
        dragon_model_t m = dragon_model_default();
        m.pitch = c.pitch;
        m.benches = c.benches;
        for (double v : {c.speed, 0.34727281547898725, 0.41}) {
            m.head_speed = v;
            dragon_uturn_t u = path(c.pitch, c.radius, c.ratio);
            dragon_maxspeed_t r;
            BOOST_REQUIRE_EQUAL(dragon_uturn_max_ratio(&m, &u, c.t0, c.t1, 0.05, 2, &r), DRAGON_OK);
            double fine = dense_max_ratio(m, u, c.t0, c.t1, 0.0025);
            BOOST_TEST_INFO("pitch " << c.pitch << " radius " << c.radius << " ratio " << c.ratio << " speed " << v);
            BOOST_CHECK_GE(r.ratio_lo, fine * (1 - 1e-9));
        }
    }
}

// The head-speed limit v: at v (1 - 1e-7) a grid 20 times finer than the scan
// finds every handle under the limit over the window's positions, and at
// v (1 + 1e-7) some handle above it. Seed 1 claim 5 answered 0.2843 m/s where the
// limit is 0.4106 m/s: after widening its bracket upwards it widened it down again.
BOOST_AUTO_TEST_CASE(the_head_speed_limit_is_feasible_below_and_not_above_on_tight_turns)
{
    for (const TightTurn &c : tight_turns) {
        dragon_model_t m = dragon_model_default();
        m.pitch = c.pitch;
        m.benches = c.benches;
        m.head_speed = c.speed;
        dragon_uturn_t u = path(c.pitch, c.radius, c.ratio);
        dragon_maxspeed_t r;
        BOOST_REQUIRE_EQUAL(dragon_uturn_speed_limit(&m, &u, c.t0, c.t1, 0.05, 2, &r), DRAGON_OK);
        BOOST_TEST_INFO("pitch " << c.pitch << " radius " << c.radius << " ratio " << c.ratio << ": limit ["
                                 << r.speed_lo << ", " << r.speed_hi << "]");
        BOOST_CHECK_LE(r.speed_hi - r.speed_lo, 1e-9 * r.speed_hi);
        dragon_model_t lo = m, hi = m;
        lo.head_speed = r.speed_lo * (1 - 1e-7);
        hi.head_speed = r.speed_hi * (1 + 1e-7);
        BOOST_CHECK_LE(lo.head_speed * dense_max_ratio(lo, u, c.t0, c.t1, 0.0025), 2.0);
        BOOST_CHECK_GT(hi.head_speed * dense_max_ratio(hi, u, c.t0, c.t1, 0.0025), 2.0);
    }
}

// On a tight turn the path can curl back so that the distance to the leader comes
// back to d between it and the root the old backward scan (steps of d/8) found:
// for head positions in [17.0099, 17.0164] m (pitch 1.9614 m, radius 5.43 m, ratio
// 2.91) handle 1 must already be on arc 2. Sampled at 1 mm of path: every point
// between each handle and its leader is nearer than d.
BOOST_AUTO_TEST_CASE(the_first_root_behind_on_a_curling_arc)
{
    dragon_model_t m = dragon_model_default();
    m.pitch = 1.9614;
    m.benches = 25;
    dragon_uturn_t u = path(1.9614, 5.43, 2.91);
    State st(m.benches);
    int on_arc2 = 0;
    for (double s0 = 16.99; s0 <= 17.03; s0 += 0.0007) {
        BOOST_REQUIRE_EQUAL(dragon_uturn_chain(&m, &u, s0, st.s), DRAGON_OK);
        if (s0 > 17.0105 && s0 < 17.0160) on_arc2 += st->piece[1] == DRAGON_PIECE_ARC2;
        for (int k = 0; k + 1 < 4; ++k) {
            double d = dragon_model_spacing(&m, k), p[2];
            int n = (int)((st->theta[k] - st->theta[k + 1]) / 1e-3);
            int bad = 0;
            for (int j = 1; j < n; ++j) {
                at(u, st->theta[k + 1] + (st->theta[k] - st->theta[k + 1]) * j / n, p);
                bad += std::hypot(p[0] - st->x[k], p[1] - st->y[k]) >= d;
            }
            BOOST_TEST_INFO("s0 " << s0 << " handle " << k + 1);
            BOOST_CHECK_EQUAL(bad, 0);
        }
    }
    BOOST_CHECK_GT(on_arc2, 5);
}
