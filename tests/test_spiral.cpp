// Spiral geometry, closed-form arc length and its inverse, head motion.
#define BOOST_TEST_MODULE spiral
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include <dragon.h>

BOOST_AUTO_TEST_CASE(arclength_inverse_round_trips)
{
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> th(0.0, 400.0), pb(0.31, 2.0);
    for (int i = 0; i < 20000; ++i) {
        double b = pb(rng) / (2 * M_PI), t = th(rng);
        double s = dragon_spiral_arclength(b, t), back, res;
        BOOST_REQUIRE_EQUAL(dragon_spiral_theta_of_arclength(b, s, &back, &res), DRAGON_OK);
        BOOST_TEST_INFO("b=" << b << " theta=" << t);
        BOOST_CHECK_LE(std::fabs(back - t), 1e-12 * std::max(1.0, t));
        BOOST_CHECK_LE(res, 64 * 2.3e-16 * s + 1e-300);
    }
}

BOOST_AUTO_TEST_CASE(arclength_derivative_is_speed_of_parametrisation)
{
    double b = 0.55 / (2 * M_PI);
    for (double t = 0.5; t < 200; t += 7.3) {
        double h = 1e-5;
        double num = (dragon_spiral_arclength(b, t + h) - dragon_spiral_arclength(b, t - h)) / (2 * h);
        double dp[2];
        dragon_spiral_dpoint(b, t, dp);
        BOOST_CHECK_CLOSE(num, std::hypot(dp[0], dp[1]), 1e-6);
        BOOST_CHECK_CLOSE(num, b * std::sqrt(1 + t * t), 1e-6);
    }
}

BOOST_AUTO_TEST_CASE(head_motion)
{
    dragon_model_t m = dragon_model_default();
    double th, thd;
    BOOST_REQUIRE_EQUAL(dragon_head_theta(&m, 0.0, &th, &thd), DRAGON_OK);
    BOOST_CHECK_CLOSE(th, 32 * M_PI, 1e-13);
    double p[2];
    dragon_spiral_point(dragon_model_b(&m), th, p);
    BOOST_CHECK_CLOSE(p[0], 8.8, 1e-12);
    BOOST_CHECK_SMALL(p[1], 1e-12);
    // the head covers exactly v t of path
    double b = dragon_model_b(&m);
    for (double t : {-100.0, -1.0, 1.0, 60.0, 300.0, 412.0}) {
        BOOST_REQUIRE_EQUAL(dragon_head_theta(&m, t, &th, &thd), DRAGON_OK);
        BOOST_CHECK_CLOSE(dragon_spiral_arclength(b, 32 * M_PI) - dragon_spiral_arclength(b, th), t, 1e-9);
        BOOST_CHECK_CLOSE(-thd * b * std::sqrt(1 + th * th), 1.0, 1e-12);
        if (t < 0) BOOST_CHECK_GT(th, 32 * M_PI);
    }
    BOOST_CHECK_EQUAL(dragon_head_theta(&m, 1e6, &th, &thd), DRAGON_E_DOMAIN);
    BOOST_CHECK_EQUAL(dragon_head_theta(&m, NAN, &th, &thd), DRAGON_E_INVAL);
    double tR;
    BOOST_REQUIRE_EQUAL(dragon_head_time_at_radius(&m, 4.5, &tR), DRAGON_OK);
    BOOST_REQUIRE_EQUAL(dragon_head_theta(&m, tR, &th, &thd), DRAGON_OK);
    BOOST_CHECK_CLOSE(b * th, 4.5, 1e-10);
}

BOOST_AUTO_TEST_CASE(invalid_arguments)
{
    double th;
    BOOST_CHECK_EQUAL(dragon_spiral_theta_of_arclength(0.1, -1.0, &th, nullptr), DRAGON_E_INVAL);
    BOOST_CHECK_EQUAL(dragon_spiral_theta_of_arclength(0.0, 1.0, &th, nullptr), DRAGON_E_INVAL);
    BOOST_CHECK_EQUAL(dragon_spiral_theta_of_arclength(0.1, NAN, &th, nullptr), DRAGON_E_INVAL);
    BOOST_CHECK_EQUAL(dragon_spiral_theta_of_arclength(0.1, 0.0, &th, nullptr), DRAGON_OK);
    BOOST_CHECK_EQUAL(th, 0.0);
    BOOST_CHECK(std::string(dragon_strerror(DRAGON_E_DOMAIN)).size() > 0);
}
