// dragon-verify's core: balls contain the solver's doubles; exact geometry on
// hand-built rational rectangles; precision escalation near contact.
#define BOOST_TEST_MODULE verify
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include <string>
#include "ball.h"
#include "claims.h"
#include "exact.h"

using namespace dv;

namespace {
dragon_case_t default_case()
{
    std::string t = R"({"id":"x","claim":{"kind":"safe_until","time":1}})";
    dragon_case_t c;
    dragon_error_t e;
    BOOST_REQUIRE_EQUAL(dragon_case_load_string(t.data(), t.size(), "x", &c, &e), DRAGON_OK);
    return c;
}
struct Rect4 {
    Ball x[4], y[4];
    arb_srcptr px[4], py[4];
    // corners given as exact decimals (CCW), radius r on every coordinate
    Rect4(std::initializer_list<std::pair<const char *, const char *>> cs, double r = 0)
    {
        int i = 0;
        for (auto &p : cs) {
            arb_set_str(x[i].v, p.first, 256);
            arb_set_str(y[i].v, p.second, 256);
            // make the corner exact (drop the decimal-rounding radius), then add r
            mag_zero(arb_radref(x[i].v));
            mag_zero(arb_radref(y[i].v));
            if (r > 0) { mag_set_d(arb_radref(x[i].v), r); mag_set_d(arb_radref(y[i].v), r); }
            px[i] = x[i].v;
            py[i] = y[i].v;
            ++i;
        }
    }
};
Geo decide(const Rect4 &a, const Rect4 &b) { return exact_decide(a.px, a.py, b.px, b.py).verdict; }
bool contains(const arb_t b, double d)
{
    Ball t;
    arb_set_d(t.v, d);
    return arb_overlaps(b, t.v);  // the ball meets the double (as an exact number)
}
}

BOOST_AUTO_TEST_CASE(balls_contain_the_solver_doubles)
{
    dragon_case_t c = default_case();
    dragon_state_t *ds = dragon_state_alloc(c.model.benches);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> tt(0, 410);
    for (int i = 0; i < 12; ++i) {
        char ts[32];
        snprintf(ts, sizeof ts, "%.6f", tt(rng));
        BallModel bm;
        std::string why;
        BOOST_REQUIRE(ball_model_init(bm, c, 128, why));
        BallState st;
        BOOST_REQUIRE_MESSAGE(ball_state_at_time(bm, ts, st, why), why);
        BOOST_REQUIRE_EQUAL(dragon_state_at_time(&c.model, std::strtod(ts, nullptr), ds), DRAGON_OK);
        for (int k = 0; k <= c.model.benches; ++k) {
            // the solver's double is within 1e-11 of the true value: the ball
            // widened by 1e-11 must contain it, and the ball itself must be tight
            for (auto q : {std::make_pair(st.x[k].v, ds->x[k]), std::make_pair(st.y[k].v, ds->y[k]),
                           std::make_pair(st.speed[k].v, ds->speed[k])}) {
                Ball w;
                arb_set(w.v, q.first);
                arb_add_error_2exp_si(w.v, -36);
                BOOST_TEST_INFO("t " << ts << " handle " << k << " ball " << ball_str(q.first, 20) << " double " << q.second);
                BOOST_CHECK(contains(w.v, q.second));
                BOOST_CHECK_LT(mag_get_d(arb_radref(q.first)), 1e-25);
            }
        }
        // corners of a few benches against the solver's rectangles
        for (int k : {0, 1, 8, 100, 222}) {
            Ball cx[4], cy[4];
            arb_ptr px[4], py[4];
            for (int j = 0; j < 4; ++j) { px[j] = cx[j].v; py[j] = cy[j].v; }
            ball_corners(bm, st, k, px, py);
            dragon_rect_t r;
            dragon_bench_rect(&c.model, ds, k, &r);
            for (int j = 0; j < 4; ++j) {
                BOOST_CHECK_SMALL(ball_mid(cx[j].v) - r.c[j][0], 1e-11);
                BOOST_CHECK_SMALL(ball_mid(cy[j].v) - r.c[j][1], 1e-11);
            }
        }
    }
    dragon_state_free(ds);
    dragon_case_free(&c);
}

BOOST_AUTO_TEST_CASE(time_ball_encloses_every_instant_in_it)
{
    // head angle over t in [100, 100.5]: the ball contains the solver's angle at
    // sampled instants of the interval
    dragon_case_t c = default_case();
    BallModel bm;
    std::string why;
    BOOST_REQUIRE(ball_model_init(bm, c, 128, why));
    Ball a, b, t, th;
    arb_set_str(a.v, "100", 128);
    arb_set_str(b.v, "100.5", 128);
    arb_union(t.v, a.v, b.v, 128);
    double h, hd;
    dragon_head_theta(&c.model, 100.25, &h, &hd);
    BOOST_REQUIRE_MESSAGE(ball_head_theta(bm, t.v, h, th.v, why), why);
    for (double s = 100; s <= 100.5; s += 0.05) {
        dragon_head_theta(&c.model, s, &h, &hd);
        BOOST_CHECK(contains(th.v, h));
    }
    // tight: within 5% of the true range theta(100) - theta(100.5)
    double h0, h1;
    dragon_head_theta(&c.model, 100.0, &h0, &hd);
    dragon_head_theta(&c.model, 100.5, &h1, &hd);
    BOOST_CHECK_LT(ball_hi(th.v) - ball_lo(th.v), 1.05 * (h0 - h1));
    dragon_case_free(&c);
}

BOOST_AUTO_TEST_CASE(exact_rectangles)
{
    Rect4 A({{"0", "0"}, {"2", "0"}, {"2", "1"}, {"0", "1"}});
    // touching at a corner: closed rectangles share the point (2, 1)
    Rect4 corner({{"2", "1"}, {"3", "1"}, {"3", "2"}, {"2", "2"}});
    BOOST_CHECK(decide(A, corner) == Geo::OVERLAP);
    // sharing an edge
    Rect4 edge({{"2", "0"}, {"4", "0"}, {"4", "1"}, {"2", "1"}});
    BOOST_CHECK(decide(A, edge) == Geo::OVERLAP);
    // separated by one ulp of 2.0 (2^-51)
    Rect4 ulp({{"2.000000000000000444089209850062616169452667236328125", "0"}, {"4", "0"}, {"4", "1"},
               {"2.000000000000000444089209850062616169452667236328125", "1"}});
    BOOST_CHECK(decide(A, ulp) == Geo::DISJOINT);
    // nested
    Rect4 inner({{"0.5", "0.25"}, {"1.5", "0.25"}, {"1.5", "0.75"}, {"0.5", "0.75"}});
    BOOST_CHECK(decide(A, inner) == Geo::OVERLAP);
    BOOST_CHECK(decide(inner, A) == Geo::OVERLAP);
    // rotated square whose corner pokes 1e-20 into A's top edge
    Rect4 poke({{"1", "0.99999999999999999999"}, {"1.5", "1.49999999999999999999"},
                {"1", "1.99999999999999999999"}, {"0.5", "1.49999999999999999999"}});
    BOOST_CHECK(decide(A, poke) == Geo::OVERLAP);
    // the same with corner radius 1e-15: no longer decidable
    Rect4 A_r({{"0", "0"}, {"2", "0"}, {"2", "1"}, {"0", "1"}}, 1e-15);
    BOOST_CHECK(decide(A_r, poke) == Geo::UNKNOWN);
    // and separated by 1e-20: disjoint exactly, unknown with radii
    Rect4 gap({{"1", "1.00000000000000000001"}, {"1.5", "1.50000000000000000001"},
               {"1", "2.00000000000000000001"}, {"0.5", "1.50000000000000000001"}});
    BOOST_CHECK(decide(A, gap) == Geo::DISJOINT);
    BOOST_CHECK(decide(A_r, gap) == Geo::UNKNOWN);
    // far apart with a large radius: still disjoint
    Rect4 far({{"10", "0"}, {"12", "0"}, {"12", "1"}, {"10", "1"}}, 0.5);
    BOOST_CHECK(decide(A, far) == Geo::DISJOINT);
}

BOOST_AUTO_TEST_CASE(near_contact_is_decided_where_doubles_cannot_be_trusted)
{
    // 1.6 ns before the solver's bracket the margin is ~3e-11 m: a double margin
    // computed from coordinates near 2 m carries errors of ~1e-15 per operation
    // and a chain of 8 benches; the verifier proves the sign exactly.
    struct Row { const char *t; bool collides; } rows[] = {
        {"412.47383768", false}, {"412.4738376825", true}, {"412.4738376", false}, {"412.4738377", true}};
    for (auto &r : rows) {
        std::string text = std::string(R"({"id":"n","claim":{"kind":"collision_at","time":)") + r.t +
                           R"(,"pair":[0,8],"collides":)" + (r.collides ? "true" : "false") + "}}";
        dragon_case_t c;
        dragon_error_t e;
        BOOST_REQUIRE_EQUAL(dragon_case_load_string(text.data(), text.size(), "n", &c, &e), DRAGON_OK);
        Outcome o = decide_case(c, Options());
        BOOST_TEST_INFO(r.t << ": " << o.sentence);
        BOOST_CHECK(o.verdict == Verdict::CERTIFIED);
        // claiming the opposite is refuted
        c.collides = !r.collides;
        BOOST_CHECK(decide_case(c, Options()).verdict == Verdict::REFUTED);
        dragon_case_free(&c);
    }
}

BOOST_AUTO_TEST_CASE(escalation_reaches_the_boundary_and_says_undecided)
{
    // a state claim whose tolerance boundary sits exactly on the true value cannot
    // be decided at any precision: the true x of the head at t = 0 is 8.8 exactly
    // (16 p cos(32 pi)), and the claim 8.7 +- 0.1 puts it on the boundary.
    std::string text = R"({"id":"b","claim":{"kind":"state","time":0,"tolerance":0.1,"handles":[{"index":0,"x":8.7}]}})";
    dragon_case_t c;
    dragon_error_t e;
    BOOST_REQUIRE_EQUAL(dragon_case_load_string(text.data(), text.size(), "b", &c, &e), DRAGON_OK);
    Options opt;
    opt.max_prec = 512;
    Outcome o = decide_case(c, opt);
    BOOST_TEST_INFO(o.sentence);
    BOOST_CHECK(o.verdict == Verdict::UNDECIDED);
    BOOST_CHECK_EQUAL(o.prec_used, 512);
    BOOST_CHECK_NE(o.sentence.find("tolerance boundary"), std::string::npos);
    dragon_case_free(&c);
}
