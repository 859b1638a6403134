// Certification over a continuum of head angles (verify/boxes.*): soundness
// properties. No box that contains a contact may ever be certified safe.
#define BOOST_TEST_MODULE sweep
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include <string>
#include "ball.h"
#include "boxes.h"
#include "claims.h"
#include "case_util.h"

using namespace dv;

BOOST_AUTO_TEST_CASE(box_enclosure_contains_sampled_states)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    BallModel bm;
    std::string why;
    BOOST_REQUIRE(ball_model_init(bm, c, 128, why));
    dragon_state_t *ds = dragon_state_alloc(c.model.benches);
    std::mt19937_64 rng(9);
    for (double t0 : {0.0, 150.0, 300.0, 412.0}) {
        double hi = head_theta_at(c.model, t0), lo = head_theta_at(c.model, t0 + 0.2);
        Ball a, b, th;
        arb_set_d(a.v, lo);
        arb_set_d(b.v, hi);
        arb_union(th.v, a.v, b.v, 128);
        BOOST_REQUIRE_EQUAL(dragon_chain_solve(&c.model, 0.5 * (lo + hi), -1, ds), DRAGON_OK);
        BallState st;
        BOOST_REQUIRE_MESSAGE(ball_chain(bm, th.v, ds->theta, st, why), why);
        std::uniform_real_distribution<double> u(lo, hi);
        for (int s = 0; s < 25; ++s) {
            double h = s == 0 ? lo : s == 1 ? hi : u(rng);
            ds->valid = 0;
            BOOST_REQUIRE_EQUAL(dragon_chain_solve(&c.model, h, -1, ds), DRAGON_OK);
            for (int k = 0; k <= c.model.benches; k += 7) {
                BOOST_TEST_INFO("t0 " << t0 << " head angle " << h << " handle " << k);
                // the double is within 1e-11 of the truth; the ball must contain the truth
                BOOST_CHECK(ball_lo(st.x[k].v) <= ds->x[k] + 1e-11 && ds->x[k] - 1e-11 <= ball_hi(st.x[k].v));
                BOOST_CHECK(ball_lo(st.y[k].v) <= ds->y[k] + 1e-11 && ds->y[k] - 1e-11 <= ball_hi(st.y[k].v));
            }
        }
        // and it is tight: the head's range is 0.2 m of path; no handle's ball is wider than 1 m
        for (int k = 0; k <= c.model.benches; ++k) BOOST_CHECK_LT(ball_hi(st.x[k].v) - ball_lo(st.x[k].v), 1.0);
    }
    dragon_state_free(ds);
    dragon_case_free(&c);
}

BOOST_AUTO_TEST_CASE(a_range_containing_the_contact_is_never_certified_safe)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    BallModel bm;
    std::string why;
    BOOST_REQUIRE(ball_model_init(bm, c, 128, why));
    // head angles for t in [412.4738, 412.474]: the contact at 412.47383768.. is inside
    double lo = head_theta_at(c.model, 412.474), hi = head_theta_at(c.model, 412.4738);
    SweepOut s = sweep_head_angles(bm, lo, hi, 60, 2);
    BOOST_TEST_INFO(s.why);
    BOOST_CHECK(s.result != Sweep::SAFE);
    BOOST_CHECK(s.result == Sweep::COLLISION);
    BOOST_CHECK_EQUAL(s.k, 0);
    BOOST_CHECK_EQUAL(s.m, 8);
    // the collision box lies after the proven safe instant 412.47383768 s
    BOOST_CHECK_LT(s.box_lo, head_theta_at(c.model, 412.47383768));
    // a short safe range just before is certified
    SweepOut ok = sweep_head_angles(bm, head_theta_at(c.model, 412.4), head_theta_at(c.model, 412.0), 60, 2);
    BOOST_CHECK(ok.result == Sweep::SAFE);
    BOOST_CHECK_GT(ok.boxes, 0);
    // excluding the colliding pair makes the contact range safe again
    SweepOut ex = sweep_head_angles(bm, lo, hi, 60, 2, 0, 8);
    BOOST_CHECK(ex.result == Sweep::SAFE);
    dragon_case_free(&c);
}

BOOST_AUTO_TEST_CASE(safe_until_claims_both_ways)
{
    dragon_case_t a = load(R"({"id":"s","claim":{"kind":"safe_until","time":60}})");
    Outcome o = decide_case(a, Options());
    BOOST_TEST_INFO(o.sentence);
    BOOST_CHECK(o.verdict == Verdict::CERTIFIED);
    dragon_case_free(&a);
    // a pitch where the head overlaps a body bench from the start
    dragon_case_t b = load(R"({"id":"s","model":{"pitch":0.4},"claim":{"kind":"safe_until","time":10}})");
    o = decide_case(b, Options());
    BOOST_TEST_INFO(o.sentence);
    BOOST_CHECK(o.verdict == Verdict::REFUTED);
    dragon_case_free(&b);
}

// Near-tangent contact: just above the minimum pitch the head passes body 19
// within a few 1e-8 m and the benches separate again. The verifier may certify
// that pitch feasible only with a proof, and must never certify the pitch just
// below (which collides) feasible. Long: a sweep over the whole approach.
BOOST_AUTO_TEST_CASE(near_tangent_pitches, *boost::unit_test::label("long") * boost::unit_test::disabled())
{
    for (auto pr : {std::make_pair("0.4503374004", true), std::make_pair("0.4503373909", false)}) {
        std::string t = std::string(R"({"id":"p","model":{"pitch":)") + pr.first + R"(},"claim":{"kind":"safe_until","time":1}})";
        dragon_case_t c = load(t);
        BallModel bm;
        std::string why;
        BOOST_REQUIRE(ball_model_init(bm, c, 128, why));
        double tR;
        BOOST_REQUIRE_EQUAL(dragon_head_time_at_radius(&c.model, 4.5, &tR), DRAGON_OK);
        double lo = head_theta_at(c.model, tR) * (1 - 1e-12), hi = 32 * M_PI;
        SweepOut s = sweep_head_angles(bm, lo, hi, 300, 2);
        BOOST_TEST_INFO("pitch " << pr.first << ": " << s.why);
        if (pr.second) BOOST_CHECK(s.result != Sweep::COLLISION);
        else BOOST_CHECK(s.result != Sweep::SAFE);
        dragon_case_free(&c);
    }
}
