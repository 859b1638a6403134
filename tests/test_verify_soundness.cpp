// The soundness review's findings (issue #10), each as a test that failed before
// its fix: escaped keys, numbers the verifier cannot read, the min_pitch range,
// witnesses in the rounding margin of a range.
#define BOOST_TEST_MODULE verify_soundness
#include <boost/test/unit_test.hpp>
#include <jansson.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <cstring>
#include <string>
#include <vector>
#include "claims.h"
#include "claims_common.h"
#include "ball.h"
#include "case_util.h"

using namespace dv;

namespace {
// every key's first letter as \u00XX
std::string escape_keys(const std::string &t)
{
    std::string o;
    for (size_t i = 0; i < t.size(); ++i) {
        o += t[i];
        if (t[i] != '"') continue;
        size_t j = t.find('"', i + 1);
        size_t k = t.find_first_not_of(" ", j + 1);
        if (j == std::string::npos || k == std::string::npos || t[k] != ':' || j == i + 1) continue;
        char b[8];
        snprintf(b, sizeof b, "\\u%04x", (unsigned char)t[i + 1]);
        o += b;
        o += t.substr(i + 2, j - i - 2) + '"';
        i = j;
    }
    return o;
}
}  // namespace

BOOST_AUTO_TEST_CASE(escaped_keys_decide_exactly_as_plain_keys)
{
    Options opt;
    opt.budget_seconds = 60;
    const char *cases[] = {
        R"({"id":"a","claim":{"kind":"state","time":60,"tolerance":1e-6,"handles":[{"index":0,"x":5.799209,"y":-5.771092,"speed":1}]}})",
        R"({"id":"b","claim":{"kind":"state","time":60,"tolerance":1e-9,"handles":[{"index":0,"x":5.799209}]}})",
        R"({"id":"c","claim":{"kind":"collision_at","time":413,"pair":[0,8],"collides":true}})",
        R"({"id":"d","claim":{"kind":"uturn","pitch":1.7,"radius":4.5,"ratio":3,"length":13.6212449068,"tolerance":1e-10}})",
        R"({"id":"e","claim":{"kind":"state","path":"uturn","radius":4.5,"ratio":2,"time":10,"tolerance":1e-3,"handles":[{"index":0,"x":1}]}})",
        R"({"id":"f","model":{"pitch":0.55,"head_speed":1},"claim":{"kind":"max_head_speed","speed":1.3,"tolerance":0.01,"window":[-1,1]}})",
        R"({"id":"g","claim":{"kind":"safe_until","path":"uturn","from":-1,"time":1}})",
        R"({"id":"h","model":{"benches":12},"claim":{"kind":"first_collision","time":413,"tolerance":1}})",
    };
    for (const char *text : cases) {
        std::string esc = escape_keys(text);
        BOOST_REQUIRE(esc != text);
        dragon_case_t a = load(text), b = load(esc);
        Outcome oa = decide_case(a, opt), ob = decide_case(b, opt);
        BOOST_TEST_INFO(text << "\n  escaped: " << esc << "\n  plain: " << oa.sentence << "\n  escaped: " << ob.sentence);
        BOOST_CHECK(oa.verdict == ob.verdict);
        // same numbers decide them: the sentences differ at most in the timings
        BOOST_CHECK_EQUAL(oa.sentence.substr(0, 60), ob.sentence.substr(0, 60));
        dragon_case_free(&a);
        dragon_case_free(&b);
    }
}

BOOST_AUTO_TEST_CASE(a_number_without_its_exact_text_is_undecided_never_zero)
{
    Options opt;
    // each row blanks one exact text the proof needs; the double stays right
    struct { const char *json; const char *field; } rows[] = {
        {R"({"id":"a","claim":{"kind":"state","time":60,"tolerance":1e-6,"handles":[{"index":0,"x":5.799209}]}})", "tolerance"},
        {R"({"id":"b","claim":{"kind":"state","time":60,"tolerance":1e-6,"handles":[{"index":0,"x":5.799209}]}})", "handles[0].x"},
        {R"({"id":"c","claim":{"kind":"state","time":60,"tolerance":1e-6,"handles":[{"index":0,"x":5.799209}]}})", "time"},
        {R"({"id":"d","claim":{"kind":"uturn","length":13.6212449068,"tolerance":1e-10}})", "length"},
        {R"({"id":"e","claim":{"kind":"max_head_speed","speed":1.3,"tolerance":0.01,"window":[-1,1]}})", "limit"},
        {R"({"id":"f","claim":{"kind":"max_head_speed","speed":1.3,"tolerance":0.01,"window":[-1,1]}})", "window[0]"},
        {R"({"id":"g","claim":{"kind":"first_collision","time":413,"tolerance":1}})", "tolerance"},
        {R"({"id":"h","claim":{"kind":"safe_until","path":"uturn","from":-1,"time":1}})", "from"},
    };
    for (auto &r : rows) {
        dragon_case_t c = load(r.json);
        std::string f = r.field;
        dragon_number_t *n = f == "tolerance" ? &c.tolerance : f == "time" ? &c.time : f == "length" ? &c.length
                           : f == "limit" ? &c.limit : f == "window[0]" ? &c.window[0] : f == "from" ? &c.from
                           : &c.handles[0].x;
        n->text[0] = 0;
        Outcome o = decide_case(c, opt);
        BOOST_TEST_INFO(r.json << " without the text of " << r.field << ": " << o.sentence);
        BOOST_CHECK(o.verdict == Verdict::UNDECIDED);
        BOOST_CHECK(o.sentence.find("claim." + f) != std::string::npos);
        dragon_case_free(&c);
    }
}

// Feasibility need not be monotone: CERTIFIED must mean every pitch from the
// bench width up to pitch - tolerance is infeasible, and the witness must show it.
// (40 benches keep it fast: the critical contact is head against body 19.)
BOOST_AUTO_TEST_CASE(min_pitch_certifies_the_whole_range_below)
{
    Options opt;
    opt.budget_seconds = 300;
    dragon_case_t c = load(R"({"id":"a","model":{"benches":40},"claim":{"kind":"min_pitch","pitch":0.46,"tolerance":0.011}})");
    Outcome o = decide_case(c, opt);
    BOOST_TEST_INFO(o.sentence);
    BOOST_REQUIRE(o.verdict == Verdict::CERTIFIED);
    BOOST_CHECK(o.sentence.rfind("the minimum pitch (the least feasible pitch from the bench width 0.30 m up) is in (0.46 - 0.011, 0.46 + 0.011] m", 0) == 0);
    BOOST_CHECK(o.sentence.find("every pitch in [0.30, pitch - tolerance] is proven infeasible") != std::string::npos);
    // the boxes tile [0.30, 0.449] (their printed ends: 15 digits)
    json_error_t je;
    json_t *w = json_loads(o.witness_json.c_str(), 0, &je);
    BOOST_REQUIRE(w);
    json_t *boxes = json_object_get(w, "infeasible_boxes");
    BOOST_REQUIRE(json_is_array(boxes));
    std::vector<std::pair<double, double>> iv;
    for (size_t i = 0; i < json_array_size(boxes); ++i) {
        json_t *b = json_array_get(boxes, i);
        iv.push_back({std::stod(json_string_value(json_object_get(b, "pitch_lo"))),
                      std::stod(json_string_value(json_object_get(b, "pitch_hi")))});
    }
    json_decref(w);
    std::sort(iv.begin(), iv.end());
    BOOST_REQUIRE(!iv.empty());
    BOOST_CHECK_LE(iv.front().first, 0.30);
    double reach = iv.front().second;
    for (auto &b : iv) {
        BOOST_CHECK_LE(b.first, reach * (1 + 1e-14));
        reach = std::max(reach, b.second);
    }
    BOOST_CHECK_GE(reach, 0.449 * (1 - 1e-14));
    dragon_case_free(&c);
    // with a range, the sentence says what it proves: the least feasible pitch of that range
    dragon_case_t r = load(R"({"id":"b","model":{"benches":40},"claim":{"kind":"min_pitch","pitch":0.46,"tolerance":0.011,"range":[0.44,0.5]}})");
    o = decide_case(r, opt);
    BOOST_CHECK(o.verdict == Verdict::CERTIFIED);
    BOOST_CHECK(o.sentence.rfind("the least feasible pitch from 0.44 m up is in", 0) == 0);
    dragon_case_free(&r);
}

// A witness found in the outward rounding of a range must not refute.
BOOST_AUTO_TEST_CASE(witnesses_must_meet_the_exact_range)
{
    Ball lo, hi;
    arb_set_str(lo.v, "1", 128);
    arb_set_str(hi.v, "2", 128);
    double one_below = std::nextafter(1.0, 0.0), one_above = std::nextafter(2.0, 3.0);
    BOOST_CHECK(cl::box_meets(0.5, 1.0, lo.v, hi.v));       // touches the lower end
    BOOST_CHECK(cl::box_meets(2.0, 2.5, lo.v, hi.v));       // touches the upper end
    BOOST_CHECK(cl::box_meets(1.5, 1.5, lo.v, hi.v));       // a point inside
    BOOST_CHECK(!cl::box_meets(0.5, one_below, lo.v, hi.v));  // one ulp short
    BOOST_CHECK(!cl::box_meets(one_above, 2.5, lo.v, hi.v));  // one ulp past
    BOOST_CHECK(!cl::box_meets(1.5, 1.4, lo.v, hi.v));      // not a box
    // an end known only as a ball: the box must meet every value it may have
    Ball fuzzy;
    arb_set_str(fuzzy.v, "1 +/- 1e-10", 128);
    BOOST_CHECK(!cl::box_meets(0.5, 1.0, fuzzy.v, hi.v));
    BOOST_CHECK(cl::box_meets(0.5, 1.0 + 1e-9, fuzzy.v, hi.v));
    // a COLLISION sweep whose box lies in the margin becomes UNDECIDED
    SweepOut s;
    s.result = Sweep::COLLISION;
    s.box_lo = 0.5;
    s.box_hi = one_below;
    cl::witness_in_range(s, lo.v, hi.v);
    BOOST_CHECK(s.result == Sweep::UNDECIDED);
    BOOST_CHECK(s.why.find("rounding margin") != std::string::npos);
    s.result = Sweep::COLLISION;
    s.box_hi = 1.0;
    cl::witness_in_range(s, lo.v, hi.v);
    BOOST_CHECK(s.result == Sweep::COLLISION);
}

// Reviewer's findings on the first fix: cut texts in pairs, hypotheses in doubles only.
BOOST_AUTO_TEST_CASE(range_and_window_hypotheses_hold_exactly)
{
    Options opt;
    // range[0] above pitch - tol by 1e-20: equal in doubles, not exactly
    dragon_case_t a = load(R"({"id":"a","claim":{"kind":"min_pitch","pitch":0.5,"tolerance":0.04,"range":[0.46000000000000000001,1]}})");
    Outcome o = decide_case(a, opt);
    BOOST_TEST_INFO(o.sentence);
    BOOST_CHECK(o.verdict == Verdict::UNDECIDED);
    BOOST_CHECK(o.sentence.find("does not fit its range") != std::string::npos);
    dragon_case_free(&a);
    // pitch + tol past range[1] by 1e-20
    dragon_case_t b = load(R"({"id":"b","claim":{"kind":"min_pitch","pitch":0.5,"tolerance":0.04,"range":[0.4,0.53999999999999999999]}})");
    o = decide_case(b, opt);
    BOOST_CHECK(o.verdict == Verdict::UNDECIDED);
    BOOST_CHECK(o.sentence.find("range[1]") != std::string::npos);
    dragon_case_free(&b);
    // a window starting at 1e-400 s: 0 in doubles, after t = 0 exactly
    dragon_case_t w = load(R"({"id":"w","claim":{"kind":"max_head_speed","speed":1.3,"tolerance":0.01,"window":[1e-400,10]}})");
    o = decide_case(w, opt);
    BOOST_CHECK(o.verdict == Verdict::UNDECIDED);
    BOOST_CHECK(o.sentence.find("not proven to contain 0 s") != std::string::npos);
    dragon_case_free(&w);
}

// The shortcuts of the pitch-box proofs: the truncated chain decides exactly as
// the whole chain, and a candidate from refine_candidate (or anywhere) is only a
// hint: a wrong one is not proven.
BOOST_AUTO_TEST_CASE(pitch_box_shortcuts_never_change_a_proof)
{
    Options opt;
    dragon_case_t c = load(R"({"id":"p","claim":{"kind":"min_pitch","pitch":0.45034,"tolerance":1e-5}})");
    cl::Ctx X{c, opt, cl::Clock::now()};
    struct Row { const char *lo, *hi; double theta; int k, m; };
    Row rows[] = {
        {"0.3436", "0.3437", 84.77, 0, 19},     // boxes like the cover's (its witnesses)
        {"0.4084", "0.40845", 70.7, 0, 19},
        {"0.447", "0.447003", 64.29, 0, 19},
        {"0.4472", "0.447203", 64.5, 0, 19},    // a rough angle, refined first
        {"0.44", "0.45", 63.8, 0, 19},          // a box too wide to prove
        {"0.42", "0.4201", 70.0, 0, 20},        // refined to wherever that pair is deepest
        {"0.45032", "0.45033", 63.8, 0, 1},     // adjacent: never a collision
        {"0.45032", "0.45033", 80.0, 0, 100},   // far apart
    };
    int proven = 0;
    for (const Row &r : rows) {
        Ball a, b, box;
        arb_set_str(a.v, r.lo, 256);
        arb_set_str(b.v, r.hi, 256);
        arb_union(box.v, a.v, b.v, 256);
        dragon_model_t md = c.model;
        md.pitch = 0.5 * (std::stod(r.lo) + std::stod(r.hi));
        cl::Cand cd{0, r.theta, r.k, r.m}, ref;
        if (cl::refine_candidate(md, 4.5, cd, ref)) cd = ref;
        cl::PitchBoxProof p1, p2;
        bool t1 = cl::try_candidate(X, box.v, cd, p1, false), t2 = cl::try_candidate(X, box.v, cd, p2, true);
        BOOST_TEST_INFO("pitch box [" << r.lo << ", " << r.hi << "], benches " << r.k << ", " << r.m << ", theta " << cd.theta);
        BOOST_CHECK_EQUAL(t1, t2);
        if (t1 && t2) BOOST_CHECK_EQUAL(p1.p.g.how, p2.p.g.how);
        proven += t1;
        if (std::abs(r.k - r.m) < 2) BOOST_CHECK(!t1);
    }
    BOOST_CHECK_GE(proven, 4);  // the table exercises proofs, not only refusals
    // a bogus candidate (a deep "margin" at an angle where the pair is apart) is refused
    Ball box;
    arb_set_str(box.v, "0.45 +/- 1e-9", 256);
    cl::PitchBoxProof p;
    BOOST_CHECK(!cl::try_candidate(X, box.v, cl::Cand{-1.0, 90.0, 0, 19}, p));
    dragon_case_free(&c);
}

// A contact at the head's arrival at the circle (R = 3.05 m, head and body 11, found by
// the p*(R) atlas): just below the minimum pitch the pair overlaps only within ~1e-12 rad
// after the arrival. A witness angle a few ulps past the arrival is proven; the same
// overlap a few ulps before it (the head already inside the circle) proves nothing.
BOOST_AUTO_TEST_CASE(a_contact_at_the_arrival_is_proven_only_on_the_approach)
{
    Options opt;
    dragon_case_t c = load(R"({"id":"p","claim":{"kind":"min_pitch","pitch":0.5112,"tolerance":1e-3,"radius":3.05}})");
    cl::Ctx X{c, opt, cl::Clock::now()};
    const double q = 0.5112405282753;  // the low end of the certified bracket, 3.5e-13 m below the minimum pitch
    Ball box;
    arb_set_str(box.v, "0.5112405282753", 256);
    dragon_model_t md = c.model;
    md.pitch = q;
    const double thR = 2 * M_PI * 3.05 / q;
    cl::Cand ref;
    BOOST_REQUIRE(cl::refine_candidate(md, 3.05, cl::Cand{0, thR + 0.01, 0, 11}, ref, q));
    BOOST_TEST(ref.theta > thR);
    BOOST_TEST(ref.theta < thR * (1 + 1e-12));  // at the arrival, not at the pair's closest approach inside the circle
    cl::PitchBoxProof p;
    BOOST_CHECK(cl::try_candidate(X, box.v, ref, p));
    BOOST_TEST(std::stod(p.theta) == ref.theta);  // the angle proven is the candidate's, to the last digit
    // mirrored before the arrival: the pair overlaps there too, but the head is inside the circle
    cl::Cand inside = ref;
    inside.theta = thR - (ref.theta - thR) - 8 * std::numeric_limits<double>::epsilon() * thR;
    BOOST_CHECK(!cl::try_candidate(X, box.v, inside, p));
    // the window of provable angles is ~2.7e-11 rad wide, narrower than the 1e-10 rad
    // between 12-digit texts (as candidates were written before): 5e-11 rad past the
    // arrival the pair is already proven apart or undecided, so 12 digits hit it by chance
    cl::Cand past = ref;
    past.theta = thR + 5e-11;
    BOOST_CHECK(!cl::try_candidate(X, box.v, past, p));
    dragon_case_free(&c);
}

// The start configuration (t = 0, head at 2 pi start_turn for every pitch) proves a
// pitch box only from a floor proven at or above R / start_turn: below it the head
// starts inside the circle and the start is not on the approach (issue #24 item 7).
BOOST_AUTO_TEST_CASE(a_start_configuration_proves_pitches_only_above_radius_over_start_turn)
{
    Options opt;
    dragon_case_t c = load(R"({"id":"p","claim":{"kind":"min_pitch","pitch":0.43653,"tolerance":1e-5,"radius":5}})");
    cl::Ctx X{c, opt, cl::Clock::now()};
    dragon_model_t md = c.model;
    md.pitch = 0.31251;
    dragon_collision_t hit;
    BOOST_REQUIRE_EQUAL(dragon_collide_first(&md, 0, 1, 1e-9, &hit), DRAGON_OK);
    BOOST_REQUIRE_EQUAL(hit.t_hi, 0.0);  // colliding at the start
    cl::Cand cd{hit.margin_hi, dragon_model_theta_start(&md), hit.k, hit.m, true};
    Ball box;
    arb_set_str(box.v, "0.31251 +/- 1e-5", 256);  // [0.3125, 0.31252]: from R / K = 5 / 16 up
    cl::PitchFloor rk, at, below;
    rk.rk = true;            // R / K itself
    at.text = "0.3125";      // = 5 / 16, exactly
    below.text = "0.3124999999";
    cl::PitchBoxProof p;
    BOOST_CHECK(cl::try_candidate(X, box.v, cd, p, false, &rk));
    BOOST_CHECK(p.theta.find("the start") != std::string::npos);
    BOOST_CHECK_EQUAL(p.lo, "R / start_turn");  // the box's claim starts at the floor, not at its ball's lower end
    BOOST_CHECK(cl::try_candidate(X, box.v, cd, p, false, &at));
    BOOST_CHECK(!cl::try_candidate(X, box.v, cd, p, false, &below));  // a floor below R / K proves nothing
    BOOST_CHECK(!cl::try_candidate(X, box.v, cd, p, false, nullptr));  // nor does none
    dragon_case_free(&c);
}

// The chain over a box of head angles (the centre root by Newton steps from the
// box's enclosure, then the mean-value forms) must contain the solver's chain at
// every angle of the box: sampled at 21 angles of boxes of several widths, at both
// the sweeps' 64 bits and 128 bits, every handle's angle and every corner.
BOOST_AUTO_TEST_CASE(chain_boxes_contain_every_sampled_chain)
{
    dragon_case_t c = load(R"({"id":"c","claim":{"kind":"safe_until","time":1}})");
    dragon_state_t *ds = dragon_state_alloc(c.model.benches);
    int checked = 0;
    for (slong prec : {64, 128})
        for (double lo : {100.0, 70.5, 63.8, 40.2})
            for (double w : {1e-6, 1e-4, 1e-3, 1e-2}) {
                BallModel bm;
                std::string why;
                BOOST_REQUIRE(ball_model_init(bm, c, prec, why));
                Ball a, b, th;
                arb_set_d(a.v, lo);
                arb_set_d(b.v, lo + w);
                arb_union(th.v, a.v, b.v, prec);
                BOOST_REQUIRE_EQUAL(dragon_chain_solve(&c.model, lo + w / 2, -1.0, ds), DRAGON_OK);
                BallState st;
                BOOST_REQUIRE_MESSAGE(ball_chain(bm, th.v, ds->theta, st, why), why);
                std::vector<Ball> cx(4), cy(4);
                for (int j = 0; j <= 20; ++j) {
                    double t0 = lo + w * j / 20;
                    BOOST_REQUIRE_EQUAL(dragon_chain_solve(&c.model, t0, -1.0, ds), DRAGON_OK);
                    for (int k = 0; k <= c.model.benches; k += 7) {
                        Ball d;
                        arb_set_d(d.v, ds->theta[k]);
                        // the solver's angle is within ~1e-12 of the true one (its chain residual)
                        mag_set_d(arb_radref(d.v), 1e-11);
                        BOOST_TEST_INFO("prec " << prec << ", box [" << lo << ", +" << w << "], angle " << t0 << ", handle " << k);
                        BOOST_CHECK(arb_overlaps(st.theta[k].v, d.v));
                        ++checked;
                    }
                    for (int k = 0; k < c.model.benches; k += 11) {
                        arb_ptr px[4], py[4];
                        for (int i = 0; i < 4; ++i) { px[i] = cx[i].v; py[i] = cy[i].v; }
                        ball_corners(bm, st, k, px, py);
                        dragon_rect_t r;
                        dragon_bench_rect(&c.model, ds, k, &r);
                        for (int i = 0; i < 4; ++i) {
                            Ball qx, qy;
                            arb_set_d(qx.v, r.c[i][0]);
                            arb_set_d(qy.v, r.c[i][1]);
                            // the solver's corner is within 1e-12 of the true one: widen by that
                            mag_set_d(arb_radref(qx.v), 1e-12);
                            mag_set_d(arb_radref(qy.v), 1e-12);
                            BOOST_TEST_INFO("corner " << i << " of bench " << k << " at angle " << t0);
                            BOOST_CHECK(arb_overlaps(px[i], qx.v) && arb_overlaps(py[i], qy.v));
                        }
                    }
                }
            }
    BOOST_CHECK_GT(checked, 10000);
    dragon_state_free(ds);
    dragon_case_free(&c);
}
