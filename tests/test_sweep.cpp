// Certification over a continuum of head angles (verify/boxes.*): soundness
// properties. No box that contains a contact may ever be certified safe.
#define BOOST_TEST_MODULE sweep
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>
#include "ball.h"
#include "boxes.h"
#include "claims.h"
#include "fast.h"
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

// ---- The time shift of alike benches (boxes.cpp's Front) ----
namespace {
std::string num(double v)
{
    char b[40];
    snprintf(b, sizeof b, "%.6g", v);
    return b;
}
}  // namespace

// Property: sweeping with the shift (only the head's and bench 1's pairs where handle 2
// is inside handle 1's start) gives every verdict that sweeping every pair gives, on
// random alike troupes (pitch, speed, benches, start turn, head, body, width), over the
// approach up to just before the solver's first contact and over a range through it.
BOOST_AUTO_TEST_CASE(the_time_shift_keeps_every_verdict)
{
    std::mt19937_64 rng(11);
    auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    int compared = 0, safe = 0, collided = 0, shifted = 0, bench1 = 0;
    for (int i = 0; i < 40 && compared < 30; ++i) {
        const double body = U(1.6, 2.6), width = U(0.2, 0.34);
        const int N = std::uniform_int_distribution<int>(10, 60)(rng);
        std::string t = R"("pitch":)" + num(U(0.4, 0.75)) + R"(,"head_speed":)" + num(U(0.5, 2.0)) +
                        R"(,"benches":)" + std::to_string(N) + R"(,"start_turn":)" +
                        std::to_string(std::uniform_int_distribution<int>(5, 10)(rng)) + R"(,"head_length":)" + num(U(1.5, 3.5)) +
                        R"(,"body_length":)" + num(body) + R"(,"tail_length":)" + num(body);
        if (i % 2 == 0) {
            // a narrow head: bench 1's pairs touch first, and then the pairs behind it
            t += R"(,"widths":[)" + num(0.3 * width);
            for (int k = 1; k < N; ++k) t += "," + num(width);
            t += "]";
        } else {
            t += R"(,"width":)" + num(width);
        }
        dragon_case_t c;
        if (!load_drawn(t, c)) continue;
        BallModel bm;
        std::string why;
        BOOST_REQUIRE(ball_model_init(bm, c, 128, why));
        double t_end;
        BOOST_REQUIRE_EQUAL(dragon_head_time_at_radius(&c.model, 1.5, &t_end), DRAGON_OK);
        dragon_collision_t hit;
        dragon_status s = dragon_collide_first(&c.model, 0, t_end, 1e-9, &hit);
        BOOST_REQUIRE(s == DRAGON_OK || s == DRAGON_E_NOTFOUND);
        std::vector<std::pair<double, double>> ranges;  // times [a, b]
        if (s == DRAGON_E_NOTFOUND) ranges.push_back({0, 0.98 * t_end});
        else if (hit.t_lo > 5) {
            ranges.push_back({0, hit.t_lo - 0.05});
            ranges.push_back({std::max(0.0, hit.t_lo - 30), hit.t_hi + 0.5});
        }
        for (auto r : ranges) {
            const double lo = head_theta_at(c.model, r.second), hi = head_theta_at(c.model, r.first);
            SweepOut on = sweep_head_angles(bm, lo, hi, 120, 2, -1, -1, -1, -1, nullptr, true);
            SweepOut off = sweep_head_angles(bm, lo, hi, 120, 2, -1, -1, -1, -1, nullptr, false);
            BOOST_TEST_INFO(t << " times [" << r.first << ", " << r.second << "]: " << on.why << " / " << off.why);
            BOOST_CHECK(on.result == off.result);
            BOOST_CHECK(on.result != Sweep::UNDECIDED);
            BOOST_CHECK_EQUAL(off.shifted, 0);
            compared++;
            safe += on.result == Sweep::SAFE;
            collided += on.result == Sweep::COLLISION;
            bench1 += on.result == Sweep::COLLISION && std::min(on.k, on.m) == 1;
            shifted += on.shifted > 0;
        }
        dragon_case_free(&c);
    }
    BOOST_TEST_MESSAGE("time shift: " << compared << " ranges, " << safe << " safe, " << collided << " collided, " << shifted
                                      << " with shifted boxes, " << bench1 << " bench 1's pair first");
    BOOST_CHECK_GE(compared, 24);
    BOOST_CHECK_GE(bench1, 1);
    BOOST_CHECK_GE(safe, 3);
    BOOST_CHECK_GE(collided, 5);
    BOOST_CHECK_GE(shifted, compared / 2);
}

// The shift's condition: a box is decided for the front's pairs alone only when its
// handle 2 is proven inside handle 1's angle at the range's top. Within the first
// second of the contest's approach handle 2 is still outside it (it trails handle 1 by
// 1.65 m, the head moves 1 m), so no box of that range shifts; over 40 s most do, and
// the highest that does satisfies the condition in the solver's doubles too.
BOOST_AUTO_TEST_CASE(the_time_shift_waits_for_handle_2_to_pass_handle_1s_start)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    BallModel bm;
    std::string why;
    BOOST_REQUIRE(ball_model_init(bm, c, 128, why));
    const double top = head_theta_at(c.model, 0);
    SweepOut early = sweep_head_angles(bm, head_theta_at(c.model, 1.0), top, 60, 2);
    BOOST_CHECK(early.result == Sweep::SAFE);
    BOOST_CHECK_EQUAL(early.shifted, 0);
    dragon_state_t *ds = dragon_state_alloc(c.model.benches);
    // the sweep of [t0, t0 + span] s: the highest shifted box's top meets the condition
    auto highest_meets = [&](double t0, double span, int threads) {
        const double top_i = head_theta_at(c.model, t0);
        SweepOut s = sweep_head_angles(bm, head_theta_at(c.model, t0 + span), top_i, 60, threads);
        BOOST_REQUIRE(s.result == Sweep::SAFE);
        BOOST_REQUIRE_GT(s.shifted, 0);
        BOOST_CHECK_LT(s.shift_top, top_i);
        ds->valid = 0;
        BOOST_REQUIRE_EQUAL(dragon_chain_solve(&c.model, top_i, -1, ds), DRAGON_OK);
        const double t1 = ds->theta[1];
        ds->valid = 0;
        BOOST_REQUIRE_EQUAL(dragon_chain_solve(&c.model, s.shift_top, -1, ds), DRAGON_OK);
        BOOST_TEST_INFO("top at " << t0 << " s: the highest shifted box ends at " << s.shift_top);
        BOOST_CHECK_LE(ds->theta[2], t1 + 1e-9);
        return s;
    };
    SweepOut longer = highest_meets(0, 40, 2);
    BOOST_CHECK_GT(longer.shifted, longer.boxes / 2);
    // and from other tops, so that boxes fall across the condition's boundary in other
    // places (a gate on the box's middle alone would let a box straddle the boundary)
    for (int i = 0; i < 24; ++i) highest_meets(3.0 + 7.3 * i, 3.0, 1);
    dragon_state_free(ds);
    dragon_case_free(&c);
}

// Where the induction does not hold, the shift is off: a pair left out behind the
// head (pairs (k, k + m) step down to (1, m + 1), never to the head), one pair alone,
// benches 1 .. N-1 not alike (one wider, or a tail of its own length), the Arb level
// alone. The head's own pair left out, or a head unlike the body, keeps it on.
BOOST_AUTO_TEST_CASE(the_time_shift_keeps_out_of_what_it_does_not_cover)
{
    auto shifted = [](const std::string &model, int ex_k, int ex_m, int only_k, int only_m, bool fast_level = true,
                      double until = 20) {
        dragon_case_t c = load(R"({"id":"x",)" + model + R"("claim":{"kind":"safe_until","time":1}})");
        BallModel bm;
        std::string why;
        BOOST_REQUIRE(ball_model_init(bm, c, 128, why));
        const bool was = fast::enabled;
        fast::enabled = fast_level;
        SweepOut s = sweep_head_angles(bm, head_theta_at(c.model, until), head_theta_at(c.model, 0), 120, 2, ex_k, ex_m, only_k,
                                       only_m);
        fast::enabled = was;
        BOOST_TEST_INFO(model << " ex " << ex_k << "," << ex_m << " only " << only_k << "," << only_m << ": " << s.why);
        BOOST_CHECK(s.result == Sweep::SAFE);
        dragon_case_free(&c);
        return s.shifted;
    };
    BOOST_CHECK_GT(shifted("", -1, -1, -1, -1), 0);
    BOOST_CHECK_GT(shifted("", 0, 8, -1, -1), 0);
    BOOST_CHECK_GT(shifted("", 8, 0, -1, -1), 0);
    BOOST_CHECK_EQUAL(shifted("", 1, 9, -1, -1), 0);
    BOOST_CHECK_EQUAL(shifted("", 9, 1, -1, -1), 0);
    BOOST_CHECK_EQUAL(shifted("", 5, 12, -1, -1), 0);
    BOOST_CHECK_EQUAL(shifted("", -1, -1, 0, 8), 0);
    BOOST_CHECK_EQUAL(shifted(R"("model":{"tail_length":2.3},)", -1, -1, -1, -1), 0);
    std::string widths;
    for (int k = 0; k < 223; ++k) widths += std::string(k ? "," : "") + (k == 5 ? "0.31" : "0.30");
    BOOST_CHECK_EQUAL(shifted(R"("model":{"widths":[)" + widths + "]},", -1, -1, -1, -1), 0);
    BOOST_CHECK_GT(shifted(R"("model":{"head_length":2.2},)", -1, -1, -1, -1), 0);
    BOOST_CHECK_GT(shifted("", -1, -1, -1, -1, true, 4), 0);
    BOOST_CHECK_EQUAL(shifted("", -1, -1, -1, -1, false, 4), 0);
}

// With a box of pitches (min_pitch's feasibility sweeps) the shift argues for each pitch
// of the box: handle 1's angle at the top is bounded below over the whole box, and so
// is every enclosure. Verdicts with and without it agree on pitch boxes that collide
// before the head reaches 4.5 m and on ones that do not. (A colliding box stays
// undecided: at its first contact some of its pitches touch and others not yet, and
// an overlap is proven only for every pitch of a box at once.)
BOOST_AUTO_TEST_CASE(the_time_shift_keeps_the_verdicts_of_pitch_boxes)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"safe_until","time":1}})");
    struct P { const char *lo, *hi; Sweep expect; };
    for (P p : {P{"0.44", "0.44001", Sweep::UNDECIDED}, P{"0.43", "0.43002", Sweep::UNDECIDED},
                P{"0.46", "0.46001", Sweep::SAFE}, P{"0.5", "0.50002", Sweep::SAFE}}) {
        BallModel bm;
        std::string why;
        BOOST_REQUIRE(ball_model_init(bm, c, 128, why, p.lo, p.hi));
        const double lo = 2 * M_PI * 4.5 / std::strtod(p.lo, nullptr), hi = ball_hi(bm.theta0.v);
        SweepOut on = sweep_head_angles(bm, lo, hi, 120, 2, -1, -1, -1, -1, nullptr, true);
        SweepOut off = sweep_head_angles(bm, lo, hi, 120, 2, -1, -1, -1, -1, nullptr, false);
        BOOST_TEST_INFO("pitches [" << p.lo << ", " << p.hi << "]: " << on.why << " / " << off.why);
        BOOST_CHECK(on.result == p.expect);
        BOOST_CHECK(off.result == p.expect);
        if (p.expect == Sweep::SAFE) BOOST_CHECK_GT(on.shifted, on.boxes / 2);
        BOOST_CHECK_EQUAL(off.shifted, 0);
    }
    dragon_case_free(&c);
}

// Certificates take every pair: a claim decided with Options::time_shift off (what
// --certificates sets, in main and in the audit) shifts no box, and says so by not
// counting any; with it on the same claim does.
BOOST_AUTO_TEST_CASE(claims_for_certificates_prove_every_pair)
{
    dragon_case_t a = load(R"({"id":"s","claim":{"kind":"safe_until","time":60}})");
    Options on, off;
    on.reuse = off.reuse = false;
    off.time_shift = false;
    Outcome o1 = decide_case(a, on), o2 = decide_case(a, off);
    BOOST_TEST_INFO(o1.sentence << " / " << o2.sentence);
    BOOST_CHECK(o1.verdict == Verdict::CERTIFIED);
    BOOST_CHECK(o2.verdict == Verdict::CERTIFIED);
    BOOST_CHECK(o1.sentence.find("by the time shift") != std::string::npos);
    BOOST_CHECK(o2.sentence.find("time shift") == std::string::npos);
    dragon_case_free(&a);
}
