// dragon-verify on the U-turn: the path balls contain the solver's doubles on
// every piece and across joints, a box's enclosures contain every chain in it,
// and the uturn / max_head_speed claims decide both ways.
#define BOOST_TEST_MODULE verify_uturn
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include "ball.h"
#include "claims.h"
#include "uturn.h"
#include "state_guard.h"
#include "case_util.h"

using namespace dv;

namespace {
struct Fixture {
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"max_head_speed","speed":1.2,"tolerance":0.1}})");
    BallPath p;
    BallModel m;
    dragon_model_t dm = dragon_model_default();
    Fixture()
    {
        std::string why;
        BOOST_REQUIRE(ball_path_init(p, "1.7", "4.5", "2", 128, why));
        BOOST_REQUIRE(ball_model_init(m, c, 128, why, "1.7", "1.7"));
        dm.pitch = 1.7;
    }
    ~Fixture() { dragon_case_free(&c); }
};
// one claim of a table: its verdict, and a phrase of the sentence that decided it
struct Row { const char *json; Verdict v; const char *says; };
void decide_row(const Row &row, const Options &opt)
{
    dragon_case_t c = load(row.json);
    Outcome o = decide_case(c, opt);
    BOOST_TEST_INFO(row.json << " -> " << o.sentence);
    BOOST_CHECK(o.verdict == row.v);
    BOOST_CHECK(o.sentence.find(row.says) != std::string::npos);
    dragon_case_free(&c);
}
// |double - ball| within the double's own rounding
bool near(const arb_t b, double d, double tol = 1e-9)
{
    return std::fabs(ball_mid(b) - d) <= tol + mag_get_d(arb_radref(b));
}
}  // namespace

BOOST_FIXTURE_TEST_CASE(path_balls_contain_the_solver_doubles, Fixture)
{
    dragon_uturn_t u;
    BOOST_REQUIRE_EQUAL(dragon_uturn_init(1.7, 4.5, 2, &u), DRAGON_OK);
    BOOST_CHECK(near(p.length.v, u.length, 1e-12));
    BOOST_CHECK(near(p.r1.v, u.r1, 1e-12));
    BOOST_CHECK(near(p.C2[1].v, u.c2[1], 1e-12));
    State st(dm.benches);
    // on every piece, and with handles across every joint
    for (double s0 : {-73.2, -0.4, 0.0, 3.1, 9.0811, 13.6, 14.48, 25.0, 88.8}) {
        BOOST_REQUIRE_EQUAL(dragon_uturn_chain(&dm, &u, s0, st.s), DRAGON_OK);
        PathChain pc;
        std::string why;
        BOOST_REQUIRE_MESSAGE(path_chain_at(m, p, s0, pc, why), why);
        for (int k = 0; k < st->n_handles; ++k) {
            BOOST_TEST_INFO("s0 " << s0 << " handle " << k);
            BOOST_CHECK(near(pc.s[k].v, st->theta[k]));
            BOOST_CHECK(near(pc.pt[k].x.v, st->x[k]));
            BOOST_CHECK(near(pc.pt[k].y.v, st->y[k]));
            BOOST_CHECK(near(pc.ratio[k].v, st->speed[k] / st->speed[0]));
            BOOST_CHECK_LT(mag_get_d(arb_radref(pc.ratio[k].v)), 1e-20);
        }
    }
}

// The chain's closed-form links -- theta_{k+1} = theta_k - delta on the out-spiral
// (out_link), s_{k+1} = s_k - 2 r asin(d / 2r) on one arc (same_arc) -- against the
// generic link (interval Newton on the distance, proven first behind by its walk)
// from the same leader: the two enclosures of one follower must meet, and the closed
// form's must be at least as tight. Leaders on the out-spiral far and near the joint,
// on arc 2 and on arc 1, each with a follower on the same piece.
BOOST_FIXTURE_TEST_CASE(closed_form_links_agree_with_the_generic_link, Fixture)
{
    dragon_uturn_t u;
    BOOST_REQUIRE_EQUAL(dragon_uturn_init(1.7, 4.5, 2, &u), DRAGON_OK);
    State st(dm.benches);
    struct { double s0; int piece0, piece1; } table[] = {
        {88.8, DRAGON_PIECE_OUT, DRAGON_PIECE_OUT}, {40.0, DRAGON_PIECE_OUT, DRAGON_PIECE_OUT},
        {17.2, DRAGON_PIECE_OUT, DRAGON_PIECE_OUT}, {13.4, DRAGON_PIECE_ARC2, DRAGON_PIECE_ARC2},
        {13.1, DRAGON_PIECE_ARC2, DRAGON_PIECE_ARC2}, {8.0, DRAGON_PIECE_ARC1, DRAGON_PIECE_ARC1},
        {3.5, DRAGON_PIECE_ARC1, DRAGON_PIECE_ARC1},
    };
    for (auto &row : table) {
        BOOST_TEST_INFO("head at " << row.s0);
        BOOST_REQUIRE_EQUAL(dragon_uturn_chain(&dm, &u, row.s0, st.s), DRAGON_OK);
        BOOST_REQUIRE_EQUAL(st->piece[0], row.piece0);
        BOOST_REQUIRE_EQUAL(st->piece[1], row.piece1);
        PathChain pc;
        std::string why;
        BOOST_REQUIRE_MESSAGE(path_chain_at(m, p, row.s0, pc, why), why);
        Ball g;
        BOOST_REQUIRE_MESSAGE(link_first_behind(p, row.s0, m.d(0), st->theta[1], g.v, why), why);
        BOOST_TEST_INFO("closed form " << ball_str(pc.s[1].v, 20) << ", generic " << ball_str(g.v, 20));
        BOOST_CHECK(arb_overlaps(pc.s[1].v, g.v));
        BOOST_CHECK_LE(mag_get_d(arb_radref(pc.s[1].v)), 2 * mag_get_d(arb_radref(g.v)) + 1e-30);
        BOOST_CHECK_LT(mag_get_d(arb_radref(pc.s[1].v)), 1e-25);
        BOOST_CHECK_EQUAL(pc.pt[1].piece, row.piece1);
    }
}

BOOST_FIXTURE_TEST_CASE(a_box_encloses_every_chain_in_it, Fixture)
{
    dragon_uturn_t u;
    BOOST_REQUIRE_EQUAL(dragon_uturn_init(1.7, 4.5, 2, &u), DRAGON_OK);
    State st(dm.benches);
    for (double c : {-90.0, -20.0, 9.08, 13.62, 14.48, 40.0, 95.0}) {
        // the widest box (from 0.8 m down) the enclosures prove; the cover splits the same way
        double w = 1.6;
        Ball S, mid;
        PathChain pc, box;
        std::string why;
        bool ok = false;
        for (int tries = 0; tries < 11 && !ok; ++tries) {
            w /= 2;
            arb_set_d(S.v, c);
            mag_set_d(arb_radref(S.v), w / 2);
            arb_get_mid_arb(mid.v, S.v);
            BOOST_REQUIRE_MESSAGE(path_chain(m, p, mid.v, nullptr, pc, why), why);
            ok = path_chain(m, p, S.v, &pc, box, why);
        }
        BOOST_REQUIRE_MESSAGE(ok, why);
        BOOST_TEST_MESSAGE("box at " << c << ": width " << w);
        // the lockstep version (the cover's) computes exactly the same two chains
        PathChain pc2, box2;
        BOOST_REQUIRE_MESSAGE(path_chain_centred(m, p, S.v, pc2, box2, why), why);
        for (int k = 0; k <= dm.benches; ++k) {
            BOOST_TEST_INFO("box at " << c << ", handle " << k);
            BOOST_CHECK(arb_equal(pc2.s[k].v, pc.s[k].v) && arb_equal(box2.s[k].v, box.s[k].v));
            BOOST_CHECK(arb_equal(box2.ratio[k].v, box.ratio[k].v) && arb_equal(box2.dR[k].v, box.dR[k].v));
        }
        for (int j = 0; j <= 10; ++j) {
            double s0 = c - 0.999 * w / 2 + 0.999 * w * j / 10;
            BOOST_REQUIRE_EQUAL(dragon_uturn_chain(&dm, &u, s0, st.s), DRAGON_OK);
            // the chain at s0 in balls (its dR from the bench relation at a point): the
            // box's R and dR (on the spirals also from the implicit function theorem,
            // spiral_link_dR) must hold it
            PathChain at;
            BOOST_REQUIRE_MESSAGE(path_chain_at(m, p, s0, at, why), why);
            for (int k = 0; k < st->n_handles; k += 3) {
                BOOST_TEST_INFO("box at " << c << ", s0 " << s0 << ", handle " << k);
                BOOST_CHECK(near(box.s[k].v, st->theta[k]));
                BOOST_CHECK(near(box.ratio[k].v, st->speed[k] / st->speed[0]));
                BOOST_CHECK(arb_overlaps(box.ratio[k].v, at.ratio[k].v));
                BOOST_CHECK(arb_overlaps(box.dR[k].v, at.dR[k].v));
            }
        }
    }
}

// A narrow box's dR on the spirals is as tight as the implicit-function jet makes it
// (spiral_link_dR): far below the size of dR itself (1e-6 .. 1e-5 here), so a wrong
// sign or factor in it would put the box's enclosure apart from the chain at a point
// of the box (its dR from the bench relation, independent of the jet).
BOOST_FIXTURE_TEST_CASE(a_narrow_box_has_the_spiral_jets_dR, Fixture)
{
    for (double c : {-90.0, 95.0}) {
        Ball S, mid;
        arb_set_d(S.v, c);
        mag_set_d(arb_radref(S.v), 5e-5);
        PathChain pc, box;
        std::string why;
        BOOST_REQUIRE_MESSAGE(path_chain_centred(m, p, S.v, pc, box, why), why);
        int tight = 0;
        for (double f : {-0.9, 0.0, 0.7}) {
            PathChain at;
            BOOST_REQUIRE_MESSAGE(path_chain_at(m, p, c + f * 5e-5, at, why), why);
            for (int k = 1; k <= dm.benches; ++k) {
                if (at.pt[k].piece != DRAGON_PIECE_IN && at.pt[k].piece != DRAGON_PIECE_OUT) continue;
                if (at.pt[k - 1].piece != at.pt[k].piece) continue;
                BOOST_TEST_INFO("box at " << c << ", handle " << k << ": box dR " << ball_str(box.dR[k].v, 10) << ", at "
                                          << ball_str(at.dR[k].v, 10));
                BOOST_CHECK(arb_overlaps(box.dR[k].v, at.dR[k].v));
                if (mag_cmp_2exp_si(arb_radref(box.dR[k].v), -20) < 0) ++tight;
            }
        }
        BOOST_TEST_MESSAGE("box at " << c << ": " << tight << " spiral dR enclosures below 2^-20; handle 1 " << ball_str(box.dR[1].v, 8) << ", 100 " << ball_str(box.dR[100].v, 8) << ", 200 " << ball_str(box.dR[200].v, 8));
        BOOST_CHECK_GT(tight, c < 0 ? 600 : 100);  // every in-spiral link; the out-spiral ones before the arcs
    }
}

BOOST_AUTO_TEST_CASE(uturn_claims_decide_both_ways)
{
    Options opt;
    struct { const char *json; Verdict v; } table[] = {
        {R"({"id":"a","claim":{"kind":"uturn","length":13.6212449068,"tolerance":1e-10}})", Verdict::CERTIFIED},
        {R"({"id":"b","claim":{"kind":"uturn","length":13.6212449068,"r1":3.0054176678,"r2":1.5027088339,"tolerance":1e-10}})", Verdict::CERTIFIED},
        {R"({"id":"c","claim":{"kind":"uturn","ratio":5,"length":13.6212449068,"tolerance":1e-10}})", Verdict::CERTIFIED},
        {R"({"id":"d","claim":{"kind":"uturn","length":13.6212449,"tolerance":1e-9}})", Verdict::REFUTED},
        {R"({"id":"e","claim":{"kind":"uturn","length":14.1371669,"r1":3,"r2":1.5,"tolerance":1e-6}})", Verdict::REFUTED},
        {R"({"id":"f","claim":{"kind":"uturn","length":13.6212449068,"r1":3.0054,"tolerance":1e-10}})", Verdict::REFUTED},
    };
    for (auto &row : table) {
        dragon_case_t c = load(row.json);
        Outcome o = decide_case(c, opt);
        BOOST_TEST_INFO(row.json << " -> " << o.sentence);
        BOOST_CHECK(o.verdict == row.v);
        dragon_case_free(&c);
    }
}

// a short window up to the peak (t in [0, 13] s at about 1.246 m/s: head positions
// 0 .. 16.2 m, the peak at 14.48 m) keeps this fast; the whole window is a shipped case.
// A window must hold t = 0 (the loader refuses others: issue #10).
BOOST_AUTO_TEST_CASE(max_head_speed_decides_both_ways_on_a_window)
{
    Options opt;
    opt.budget_seconds = 120;
    Row table[] = {
        {R"({"id":"a","claim":{"kind":"max_head_speed","speed":1.246266358,"tolerance":1e-7,"window":[0,13]}})",
         Verdict::CERTIFIED, "largest head speed"},
        {R"({"id":"b","claim":{"kind":"max_head_speed","speed":1.2462665,"tolerance":1e-7,"window":[0,13]}})",
         Verdict::REFUTED, "already exceeds"},
        {R"({"id":"c","claim":{"kind":"max_head_speed","speed":1.24626,"tolerance":1e-6,"window":[0,13]}})",
         Verdict::REFUTED, "no handle exceeds"},
        // a window that misses the peak: the limit there is higher
        {R"({"id":"d","claim":{"kind":"max_head_speed","speed":1.246266358,"tolerance":1e-7,"window":[-5,5]}})",
         Verdict::REFUTED, "no handle exceeds"},
    };
    for (auto &row : table) decide_row(row, opt);
}

BOOST_AUTO_TEST_CASE(collisions_on_the_uturn_decide_both_ways)
{
    Options opt;
    opt.budget_seconds = 120;
    Row table[] = {
        // around the closest approach (head vs body 16 at about 30.15 s, 0.279 m)
        {R"({"id":"a","claim":{"kind":"safe_until","path":"uturn","from":28,"time":32}})", Verdict::CERTIFIED, "no two benches touch"},
        // pitch 1.0: head and body 15 meet soon after the head leaves the S-curve
        {R"({"id":"b","model":{"pitch":1.0},"claim":{"kind":"safe_until","path":"uturn","from":12,"time":16}})", Verdict::REFUTED,
         "overlap on the U-turn"},
    };
    for (auto &row : table) decide_row(row, opt);
}

// The walk that proves a link root the first behind (path_link) must refuse a root
// that is not: on a tight turn (pitch 1.9614 m, radius 5.43 m, ratio 2.91) the
// head's follower jumps from arc 1 to arc 2 near head position 17.0164 m, where a
// nearer root appears; just after it, the old root (still a zero of the distance)
// lies behind the new one, and the path between them comes back to distance d.
BOOST_AUTO_TEST_CASE(the_link_walk_refuses_a_root_that_is_not_the_first_behind)
{
    dragon_case_t c = load(R"({"id":"x","claim":{"kind":"max_head_speed","speed":1.2,"tolerance":0.1}})");
    BallPath p;
    BallModel m;
    std::string why;
    BOOST_REQUIRE(ball_path_init(p, "1.9614", "5.43", "2.91", 128, why));
    BOOST_REQUIRE(ball_model_init(m, c, 128, why, "1.9614", "1.9614"));
    dragon_model_t dm = dragon_model_default();
    dm.pitch = 1.9614;
    dm.benches = 25;
    dragon_uturn_t u;
    BOOST_REQUIRE_EQUAL(dragon_uturn_init(1.9614, 5.43, 2.91, &u), DRAGON_OK);
    State before(dm.benches), after(dm.benches);
    BOOST_REQUIRE_EQUAL(dragon_uturn_chain(&dm, &u, 17.006, before.s), DRAGON_OK);
    BOOST_REQUIRE_EQUAL(dragon_uturn_chain(&dm, &u, 17.026, after.s), DRAGON_OK);
    BOOST_REQUIRE_EQUAL(before->piece[1], DRAGON_PIECE_ARC1);
    BOOST_REQUIRE_EQUAL(after->piece[1], DRAGON_PIECE_ARC2);  // the jump is between them
    Ball out;
    // the new root is proven the first behind, and holds the solver's
    BOOST_REQUIRE_MESSAGE(link_first_behind(p, 17.026, m.d(0), after->theta[1], out.v, why), why);
    BOOST_CHECK(near(out.v, after->theta[1]));
    // the old one, followed from before the jump (it moves at ratio 0.27), is refused
    double old_hint = before->theta[1] + 0.27 * 0.02;
    why.clear();
    BOOST_CHECK(!link_first_behind(p, 17.026, m.d(0), old_hint, out.v, why));
    BOOST_TEST_MESSAGE("old root: " << why);
    BOOST_CHECK(why.find("first behind") != std::string::npos);
    // before the jump the old root is the first behind, though the distance is not monotone
    why.clear();
    BOOST_CHECK_MESSAGE(link_first_behind(p, 17.006, m.d(0), before->theta[1], out.v, why), why);
    BOOST_CHECK(near(out.v, before->theta[1]));
    dragon_case_free(&c);
}
