// The chain: residuals, first root behind, exact speeds against differences.
#define BOOST_TEST_MODULE chain
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <memory>
#include <random>
#include <dragon.h>
#include "state_guard.h"


BOOST_AUTO_TEST_CASE(chain_residual_and_first_root)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> tt(-100, 410), pp(0.32, 1.2);
    for (int trial = 0; trial < 60; ++trial) {
        dragon_model_t m = dragon_model_default();
        if (trial % 3) m.pitch = pp(rng);
        double t = trial % 3 ? tt(rng) * m.pitch / 0.55 * 0.9 : tt(rng);
        State st(m.benches);
        dragon_status s = dragon_state_at_time(&m, t, st.s);
        if (s == DRAGON_E_DOMAIN) continue;
        BOOST_REQUIRE_EQUAL(s, DRAGON_OK);
        double b = dragon_model_b(&m);
        for (int k = 0; k + 1 < st->n_handles; ++k) {
            double d = dragon_model_spacing(&m, k);
            double dist = std::hypot(st->x[k + 1] - st->x[k], st->y[k + 1] - st->y[k]);
            BOOST_TEST_INFO("pitch " << m.pitch << " t " << t << " handle " << k);
            BOOST_CHECK_LE(std::fabs(dist - d), 1e-12);
            BOOST_CHECK_GT(st->theta[k + 1], st->theta[k]);
            // no earlier root: the distance stays below d before theta_{k+1}
            if (k % 37 == 0) {
                double p0[2], p[2];
                dragon_spiral_point(b, st->theta[k], p0);
                for (int j = 1; j < 200; ++j) {
                    double ph = st->theta[k] + (st->theta[k + 1] - st->theta[k]) * j / 200.0;
                    dragon_spiral_point(b, ph, p);
                    BOOST_CHECK_LT(std::hypot(p[0] - p0[0], p[1] - p0[1]), d);
                }
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(speeds_match_central_differences)
{
    dragon_model_t m = dragon_model_default();
    State a(m.benches), b(m.benches), c(m.benches);
    for (double t : {0.0, 33.3, 120.0, 300.0, 400.0, 412.0}) {
        // h balances truncation (~h^2) against position round-off (~1e-12 / h)
        double h = 1e-4;
        BOOST_REQUIRE_EQUAL(dragon_state_at_time(&m, t, a.s), DRAGON_OK);
        BOOST_REQUIRE_EQUAL(dragon_state_at_time(&m, t - h, b.s), DRAGON_OK);
        BOOST_REQUIRE_EQUAL(dragon_state_at_time(&m, t + h, c.s), DRAGON_OK);
        for (int k = 0; k < a->n_handles; ++k) {
            double vx = (c->x[k] - b->x[k]) / (2 * h), vy = (c->y[k] - b->y[k]) / (2 * h);
            BOOST_TEST_INFO("t " << t << " handle " << k);
            BOOST_CHECK_SMALL(vx - a->vx[k], 1e-7);
            BOOST_CHECK_SMALL(vy - a->vy[k], 1e-7);
            BOOST_CHECK_SMALL(std::hypot(vx, vy) - a->speed[k], 1e-7);
        }
        BOOST_CHECK_CLOSE(a->speed[0], 1.0, 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(rigid_bench_relation_holds)
{
    dragon_model_t m = dragon_model_default();
    State st(m.benches);
    BOOST_REQUIRE_EQUAL(dragon_state_at_time(&m, 250.0, st.s), DRAGON_OK);
    for (int k = 0; k + 1 < st->n_handles; ++k) {
        double ux = st->x[k + 1] - st->x[k], uy = st->y[k + 1] - st->y[k];
        double L = std::hypot(ux, uy);
        double a = (st->vx[k] * ux + st->vy[k] * uy) / L, b = (st->vx[k + 1] * ux + st->vy[k + 1] * uy) / L;
        BOOST_CHECK_SMALL(a - b, 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(warm_start_equals_cold_start)
{
    dragon_model_t m = dragon_model_default();
    State warm(m.benches), cold(m.benches);
    for (double t = 0; t < 300; t += 17.5) {
        BOOST_REQUIRE_EQUAL(dragon_state_at_time(&m, t, warm.s), DRAGON_OK);
        cold->valid = 0;
        BOOST_REQUIRE_EQUAL(dragon_state_at_time(&m, t, cold.s), DRAGON_OK);
        for (int k = 0; k < m.benches + 1; ++k) BOOST_CHECK_SMALL(warm->theta[k] - cold->theta[k], 1e-11);
    }
}

// Values agreed by independent published solutions (6 decimals); dragon-verify
// certifies them separately in cases/.
BOOST_AUTO_TEST_CASE(table_of_known_states)
{
    struct Row { double t; int k; double x, y; } rows[] = {
        {0, 0, 8.800000, 0.000000},   {60, 0, 5.799209, -5.771092}, {300, 0, 4.420274, 2.320429},
        {300, 1, 2.459489, 4.402476}, {300, 223, 1.785033, 9.301164}, {120, 101, 5.361939, -7.557638}};
    dragon_model_t m = dragon_model_default();
    State st(m.benches);
    for (auto &r : rows) {
        BOOST_REQUIRE_EQUAL(dragon_state_at_time(&m, r.t, st.s), DRAGON_OK);
        BOOST_TEST_INFO("t " << r.t << " handle " << r.k);
        BOOST_CHECK_SMALL(st->x[r.k] - r.x, 5.1e-7);
        BOOST_CHECK_SMALL(st->y[r.k] - r.y, 5.1e-7);
    }
}

BOOST_AUTO_TEST_CASE(domain_and_invalid)
{
    double d;
    BOOST_CHECK_EQUAL(dragon_chain_link(0.0875, 1.0, 2.86, -1, &d), DRAGON_E_DOMAIN);  // too near the centre
    BOOST_CHECK_EQUAL(dragon_chain_link(0.0875, NAN, 2.86, -1, &d), DRAGON_E_INVAL);
    BOOST_CHECK_EQUAL(dragon_chain_link(0.0875, 50, -1, -1, &d), DRAGON_E_INVAL);
    dragon_model_t m = dragon_model_default();
    State st(m.benches);
    BOOST_CHECK_EQUAL(dragon_state_at_time(&m, 2000.0, st.s), DRAGON_E_DOMAIN);
    BOOST_CHECK(dragon_state_alloc(0) == nullptr);
}

// dragon_chain_link tests g(pi) > 0 without computing sin(pi / 2): it takes the
// sine as 1.0, which it is in double (1 - 2e-33 rounded to nearest) if this C
// library's sin rounds within an ulp; were it not, the two forms could differ.
BOOST_AUTO_TEST_CASE(sine_of_half_pi_is_one_in_double)
{
    volatile double h = 0.5 * 3.14159265358979323846;
    BOOST_CHECK_EQUAL(std::sin(h), 1.0);
}
