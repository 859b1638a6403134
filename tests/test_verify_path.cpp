// dragon-verify on any path: the path balls (built from a case's exact texts)
// contain the solver's doubles on every piece; every closed-form link (line, arc,
// spiral in, spiral out) meets the generic proof of the same link, so a wrong
// shortcut fails here; balls outside the path are refused; and claims on paths --
// state, collision_at, safe_until, first_collision, max_head_speed -- decide both
// ways, with a chain that jumps never certified across.
#define BOOST_TEST_MODULE verify_path
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include "ball.h"
#include "claims.h"
#include "uturn.h"
#include "state_guard.h"
#include "case_util.h"

using namespace dv;

namespace {
// |double - ball| within the double's own rounding
bool near(const arb_t b, double d, double tol = 1e-9) { return std::fabs(ball_mid(b) - d) <= tol + mag_get_d(arb_radref(b)); }

// a random path of lines and arcs (radii from 1.6 m, wider than half a bench), as case text
std::string random_path_case(std::mt19937 &g, int benches, const std::string &claim)
{
    std::uniform_real_distribution<double> L(2.0, 14.0), R(1.6, 9.0), W(0.3, 2.0), U(0, 1);
    std::ostringstream o;
    o.precision(17);
    o << R"({"id": "p", "model": {"benches": )" << benches << R"(, "path": {"start": [)" << (U(g) * 4 - 2) << ", "
      << (U(g) * 4 - 2) << R"(], "heading": )" << U(g) * 6 << R"(, "pieces": [)";
    double len = 0;
    for (int i = 0; i < 7; ++i) {
        if (i) o << ", ";
        if (i % 2 == 0) {
            double l = L(g);
            len += l;
            o << R"({"line": {"length": )" << l << "}}";
        } else {
            double r = R(g), w = (U(g) < 0.5 ? -1 : 1) * W(g);
            len += r * std::fabs(w);
            o << R"({"arc": {"radius": )" << r << R"(, "sweep": )" << w << "}}";
        }
    }
    o << R"(], "head": )" << len * 0.999 << R"(}}, "claim": )" << claim << "}";
    return o.str();
}

// a spiral in (pitch 0.9, from 60 to 20 rad), then a line on from its end and an arc
std::string spiral_path_case(const std::string &claim)
{
    return R"({"id": "s", "model": {"benches": 14, "path": {"pieces": [{"spiral": {"pitch": 0.9, "from": 60, "to": 20}},
        {"line": {"length": 6}}, {"arc": {"radius": 2.5, "sweep": -1.2}}], "head": 150}}, "claim": )" + claim + "}";
}

// a line that runs into a spiral in (pitch 0.9, from 30 to 8 rad) along its tangent:
// the spiral a later piece, moved rigidly onto the line's end (here by less than 1e-15)
std::string line_then_spiral_case(const std::string &claim)
{
    const double b = 0.9 / (2 * 3.14159265358979323846), th = 30;
    double P[2] = {b * th * std::cos(th), b * th * std::sin(th)};
    double D[2] = {b * (std::cos(th) - th * std::sin(th)), b * (std::sin(th) + th * std::cos(th))}, n = std::hypot(D[0], D[1]);
    double T[2] = {-D[0] / n, -D[1] / n};  // inward
    std::ostringstream o;
    o.precision(17);
    o << R"({"id": "ls", "model": {"benches": 12, "path": {"start": [)" << P[0] - 25 * T[0] << ", " << P[1] - 25 * T[1]
      << R"(], "heading": )" << std::atan2(T[1], T[0]) << R"(, "pieces": [{"line": {"length": 25}}, {"spiral": {"pitch": 0.9, "from": 30, "to": 8}}], "head": 40}}, "claim": )"
      << claim << "}";
    return o.str();
}

// the U-turn of the contest, written as a path (entry and exit from the solver, to 17 digits)
std::string uturn_path_case(const std::string &claim, int benches = 223)
{
    dragon_uturn_t u;
    BOOST_REQUIRE_EQUAL(dragon_uturn_init(1.7, 4.5, 2, &u), DRAGON_OK);
    const double PI = 3.14159265358979323846;
    double far = 2 * PI * 16 + 2 * PI * 8;
    double sw1 = (u.c1[0] - u.entry[0]) * u.tangent[1] - (u.c1[1] - u.entry[1]) * u.tangent[0] > 0 ? -u.alpha : u.alpha;
    std::ostringstream o;
    o.precision(17);
    o << R"({"id": "u", "model": {"benches": )" << benches << R"(, "path": {"pieces": [{"spiral": {"pitch": 1.7, "from": )" << far
      << R"(, "to": )" << u.theta_a << R"(}}, {"arc": {"radius": )" << u.r1 << R"(, "sweep": )" << sw1 << R"(}}, {"arc": {"radius": )"
      << u.r2 << R"(, "sweep": )" << -sw1 << R"(}}, {"spiral": {"pitch": 1.7, "from": )" << u.theta_a << R"(, "to": )" << far
      << R"(, "mirror": true}}], "head": )";
    // the head at the entry at t = 0: the spiral in's length
    double b = 1.7 / (2 * PI);
    o << dragon_spiral_arclength(b, far) - dragon_spiral_arclength(b, u.theta_a) << R"(}}, "claim": )" << claim << "}";
    return o.str();
}

Outcome decide_text(const std::string &t, Options opt = Options())
{
    dragon_case_t c = load(t);
    Outcome o = decide_case(c, opt);
    dragon_case_free(&c);
    return o;
}
}  // namespace

BOOST_AUTO_TEST_CASE(path_balls_contain_the_solver_doubles)
{
    std::mt19937 g(3);
    for (int trial = 0; trial < 12; ++trial) {
        dragon_case_t c = load(random_path_case(g, 8, R"({"kind": "safe_until", "time": 1})"));
        BallPath p;
        std::string why;
        BOOST_REQUIRE_MESSAGE(ball_path_from_case(p, c, 128, why), why);
        BOOST_CHECK(near(p.s_end.v, c.path->s_end, 1e-11));
        for (int i = 0; i <= 60; ++i) {
            // (the double nearest the end may lie past the true end: a little inside it)
            double s = c.path->s_end * (1 - 1e-12) * i / 60.0, xy[2], tg[2], k;
            BOOST_REQUIRE_EQUAL(dragon_path_eval(c.path, s, xy, tg, &k, nullptr, nullptr), DRAGON_OK);
            Ball S;
            arb_set_d(S.v, s);
            PathPt q;
            BOOST_REQUIRE_MESSAGE(path_eval(p, S.v, q, why), why);
            BOOST_TEST_INFO("trial " << trial << " s " << s);
            BOOST_CHECK(near(q.x.v, xy[0], 1e-11));
            BOOST_CHECK(near(q.y.v, xy[1], 1e-11));
            BOOST_CHECK(near(q.tx.v, tg[0], 1e-11));
            BOOST_CHECK(near(q.ty.v, tg[1], 1e-11));
            BOOST_CHECK(near(q.kap.v, k, 1e-11));
            BOOST_CHECK_LT(mag_get_d(arb_radref(q.x.v)), 1e-25);
        }
        dragon_case_free(&c);
    }
    // a spiral piece first, then a line and an arc
    dragon_case_t c = load(spiral_path_case(R"({"kind": "safe_until", "time": 1})"));
    BallPath p;
    std::string why;
    BOOST_REQUIRE_MESSAGE(ball_path_from_case(p, c, 128, why), why);
    for (double s : {0.0, 10.0, 100.0, c.path->pieces[1].s0, c.path->pieces[2].s0 + 1.0, c.path->s_end - 1e-9}) {
        double xy[2], tg[2];
        BOOST_REQUIRE_EQUAL(dragon_path_eval(c.path, s, xy, tg, nullptr, nullptr, nullptr), DRAGON_OK);
        Ball S;
        arb_set_d(S.v, s);
        PathPt q;
        BOOST_REQUIRE_MESSAGE(path_eval(p, S.v, q, why), why);
        BOOST_CHECK(near(q.x.v, xy[0], 1e-10));
        BOOST_CHECK(near(q.ty.v, tg[1], 1e-10));
    }
    dragon_case_free(&c);
}

BOOST_AUTO_TEST_CASE(balls_outside_the_path_are_refused)
{
    dragon_case_t c = load(spiral_path_case(R"({"kind": "safe_until", "time": 1})"));
    BallPath p;
    std::string why;
    BOOST_REQUIRE(ball_path_from_case(p, c, 128, why));
    PathPt q;
    Ball S;
    arb_set_d(S.v, -1e-30);
    BOOST_CHECK(!path_eval(p, S.v, q, why));
    BOOST_CHECK_NE(why.find("before the start"), std::string::npos);
    arb_set_d(S.v, c.path->s_end);
    arb_add_error_2exp_si(S.v, -20);  // a ball reaching past the end
    BOOST_CHECK(!path_eval(p, S.v, q, why));
    BOOST_CHECK_NE(why.find("past the end"), std::string::npos);
    dragon_case_free(&c);
}

// Each closed form against the generic proof: the enclosures of one true value meet,
// and the closed form is the one taken where both handles lie on one piece.
BOOST_AUTO_TEST_CASE(every_shortcut_link_meets_the_generic_proof)
{
    struct Src { std::string text; double s_lo, s_hi; };
    std::mt19937 g(19);
    std::vector<Src> srcs;
    for (int i = 0; i < 4; ++i) srcs.push_back({random_path_case(g, 10, R"({"kind": "safe_until", "time": 1})"), 0.6, 0.99});
    srcs.push_back({spiral_path_case(R"({"kind": "safe_until", "time": 1})"), 0.55, 0.99});
    srcs.push_back({line_then_spiral_case(R"({"kind": "safe_until", "time": 1})"), 0.3, 0.6});
    srcs.push_back({uturn_path_case(R"({"kind": "safe_until", "time": 1})", 40), 0.2, 0.8});
    int used[5] = {0, 0, 0, 0, 0};
    for (const Src &src : srcs) {
        dragon_case_t c = load(src.text);
        BallPath p;
        BallModel m;
        std::string why;
        BOOST_REQUIRE_MESSAGE(ball_path_from_case(p, c, 128, why) && ball_model_init(m, c, 128, why), why);
        // head positions spread over the range, and just past every joint (where one link
        // of the chain straddles it: the closed forms must refuse that link)
        std::vector<double> heads;
        for (int i = 0; i < 9; ++i) heads.push_back(c.path->s_end * (src.s_lo + (src.s_hi - src.s_lo) * i / 8.0));
        const double need = dragon_model_chain_length(&c.model) + 1;
        for (int j = 1; j < c.path->n; ++j)
            for (double e : {0.2, 0.9, 2.0, 5.0}) {
                double s0 = c.path->pieces[j].s0 + e;
                if (s0 > need && s0 < c.path->s_end - 0.01) heads.push_back(s0);
            }
        for (double s0 : heads) {
            Ball S0;
            // a box of head positions 1e-3 m wide, and its centre
            arb_set_d(S0.v, s0);
            arb_add_error_2exp_si(S0.v, -10);
            PathChain fc, fb, gc, gb;
            links_force_generic(false);
            bool fast = path_chain_centred(m, p, S0.v, fc, fb, why);
            links_force_generic(true);
            bool gen = path_chain_centred(m, p, S0.v, gc, gb, why);
            links_force_generic(false);
            BOOST_TEST_INFO("case " << c.id << " s0 " << s0 << ": " << why);
            BOOST_REQUIRE(fast);
            if (!gen) continue;  // the generic proof may give up where a closed form proves
            for (size_t k = 0; k < fb.s.size(); ++k) {
                BOOST_CHECK(arb_overlaps(fb.s[k].v, gb.s[k].v));
                BOOST_CHECK(arb_overlaps(fc.s[k].v, gc.s[k].v));
                BOOST_CHECK(arb_overlaps(fb.ratio[k].v, gb.ratio[k].v));
                BOOST_CHECK(arb_overlaps(fb.pt[k].x.v, gb.pt[k].x.v));
            }
            for (size_t k = 0; k < fb.way.size(); ++k) {
                ++used[fb.way[k]];
                BOOST_CHECK_EQUAL((int)gb.way[k], (int)PathChain::GENERIC);
                // a closed form is used only with both handles on the leader's piece
                if (fb.way[k] != PathChain::GENERIC) BOOST_CHECK(fb.pt[k].piece >= 0 && fb.pt[k + 1].piece == fb.pt[k].piece);
            }
        }
        dragon_case_free(&c);
    }
    // every closed form was exercised
    BOOST_CHECK_GT(used[PathChain::LINE], 0);
    BOOST_CHECK_GT(used[PathChain::ARC], 0);
    BOOST_CHECK_GT(used[PathChain::SPIRAL_IN], 0);
    BOOST_CHECK_GT(used[PathChain::SPIRAL_OUT], 0);
    BOOST_CHECK_GT(used[PathChain::GENERIC], 0);
}

BOOST_AUTO_TEST_CASE(state_claims_on_paths_decide_both_ways)
{
    std::mt19937 g(23);
    for (int trial = 0; trial < 6; ++trial) {
        std::string base = trial < 4 ? random_path_case(g, 9, R"({"kind": "safe_until", "time": 1})")
                                     : trial == 4 ? spiral_path_case(R"({"kind": "safe_until", "time": 1})")
                                                  : uturn_path_case(R"({"kind": "safe_until", "time": 1})", 30);
        dragon_case_t c = load(base);
        double t = trial == 5 ? 7.5 : -5.0;  // the head a little behind its start point
        State st(c.model.benches);
        BOOST_REQUIRE_EQUAL(dragon_state_at_time(&c.model, t, st.s), DRAGON_OK);
        std::ostringstream ok, off;
        ok.precision(17);
        off.precision(17);
        ok << R"({"kind": "state", "time": )" << t << R"(, "tolerance": 1e-9, "handles": [)";
        off << R"({"kind": "state", "time": )" << t << R"(, "tolerance": 1e-9, "handles": [)";
        for (int k = 0; k <= c.model.benches; ++k) {
            ok << (k ? ", " : "") << R"({"index": )" << k << R"(, "x": )" << st->x[k] << R"(, "y": )" << st->y[k]
               << R"(, "speed": )" << st->speed[k] << "}";
            off << (k ? ", " : "") << R"({"index": )" << k << R"(, "x": )" << st->x[k] + (k == 3 ? 1e-6 : 0) << "}";
        }
        ok << "]}";
        off << "]}";
        dragon_case_free(&c);
        std::string a = base.substr(0, base.rfind("\"claim\"")) + "\"claim\": " + ok.str() + "}";
        std::string b = base.substr(0, base.rfind("\"claim\"")) + "\"claim\": " + off.str() + "}";
        Outcome oa = decide_text(a), ob = decide_text(b);
        BOOST_TEST_INFO("trial " << trial << ": " << oa.sentence << " / " << ob.sentence);
        BOOST_CHECK(oa.verdict == Verdict::CERTIFIED);
        BOOST_CHECK(ob.verdict == Verdict::REFUTED);
    }
}

BOOST_AUTO_TEST_CASE(collision_claims_on_a_loop_and_a_hairpin)
{
    // a loop that crosses itself: the head runs into body 10 on the first line
    const std::string loop = R"({"id": "loop", "model": {"benches": 16, "path": {"pieces": [{"line": {"length": 40}},
        {"arc": {"radius": 2.8, "sweep": 4.71238898038469}}, {"line": {"length": 30}}], "head": 38}}, "claim": )";
    struct Row { std::string claim; Verdict v; const char *says; };
    const Row rows[] = {
        {R"({"kind": "first_collision", "time": 17.56748247, "tolerance": 1e-8})", Verdict::CERTIFIED, "the first collision is in"},
        {R"({"kind": "first_collision", "time": 17.56748247, "tolerance": 1e-8, "pair": [0, 10]})", Verdict::CERTIFIED, "no other pair"},
        {R"({"kind": "first_collision", "time": 17.56748247, "tolerance": 1e-8, "pair": [0, 11]})", Verdict::REFUTED, "not between"},
        {R"({"kind": "first_collision", "time": 17.5674824, "tolerance": 1e-8})", Verdict::REFUTED, "no collision happens by"},
        {R"({"kind": "first_collision", "time": 17.5674825, "tolerance": 1e-8})", Verdict::REFUTED, "earlier than"},
        {R"({"kind": "safe_until", "time": 17.5})", Verdict::CERTIFIED, "no two benches touch on the path"},
        {R"({"kind": "safe_until", "time": 17.6})", Verdict::REFUTED, "overlap on the path"},
        {R"({"kind": "safe_until", "time": 17.6, "from": 17.57})", Verdict::REFUTED, "overlap on the path"},
        {R"({"kind": "collision_at", "time": 17.6, "pair": [0, 10], "collides": true})", Verdict::CERTIFIED, "overlap at t"},
        {R"({"kind": "collision_at", "time": 17.5, "pair": [0, 10], "collides": true})", Verdict::REFUTED, "disjoint"},
    };
    for (const Row &r : rows) {
        Outcome o = decide_text(loop + r.claim + "}");
        BOOST_TEST_INFO(r.claim << " -> " << o.sentence);
        BOOST_CHECK(o.verdict == r.v);
        BOOST_CHECK(o.sentence.find(r.says) != std::string::npos);
    }
    // a hairpin tighter than half a bench: the "collision" is the chain jumping, never certified
    const std::string hairpin = R"({"id": "hp", "model": {"benches": 12, "path": {"pieces": [{"line": {"length": 30}},
        {"arc": {"radius": 0.14, "sweep": 3.141592653589793}}, {"line": {"length": 30}}], "head": 29}}, "claim": )";
    Outcome o = decide_text(hairpin + R"({"kind": "first_collision", "time": 4.156217641, "tolerance": 1e-8}})");
    BOOST_TEST_INFO(o.sentence);
    BOOST_CHECK(o.verdict == Verdict::UNDECIDED);
    BOOST_CHECK(o.sentence.find("not proven continuous") != std::string::npos);
    // and safe before the jump is certified
    o = decide_text(hairpin + R"({"kind": "safe_until", "time": 4.15}})");
    BOOST_TEST_INFO(o.sentence);
    BOOST_CHECK(o.verdict == Verdict::CERTIFIED);
}

BOOST_AUTO_TEST_CASE(largest_head_speed_on_a_path)
{
    // an S-bend: the rear handles speed up where a bench leaves the arc for the line
    const std::string base = R"({"id": "s", "model": {"benches": 20, "path": {"pieces": [{"line": {"length": 50}},
        {"arc": {"radius": 1.8, "sweep": 2.4}}, {"arc": {"radius": 2.2, "sweep": -2.4}}, {"line": {"length": 40}}], "head": 48}}, "claim": )";
    dragon_case_t c = load(base + R"({"kind": "safe_until", "time": 1}})");
    dragon_maxspeed_t r;
    double t1;
    dragon_model_time_range(&c.model, nullptr, &t1);
    BOOST_REQUIRE_EQUAL(dragon_path_speed_limit(&c.model, c.path, c.model.path_head, 0, 30, 0.05, 2, &r), DRAGON_OK);
    dragon_case_free(&c);
    double v = 0.5 * (r.speed_lo + r.speed_hi);
    auto claim = [&](double speed, double tol) {
        std::ostringstream o;
        o.precision(12);
        o << R"({"kind": "max_head_speed", "speed": )" << speed << R"(, "tolerance": )" << tol << R"(, "window": [0, 30]})";
        return base + o.str() + "}";
    };
    Outcome ok = decide_text(claim(v, 1e-6)), lo = decide_text(claim(v - 1e-3, 1e-6)), hi = decide_text(claim(v + 1e-3, 1e-6));
    BOOST_TEST_INFO(ok.sentence << " / " << lo.sentence << " / " << hi.sentence);
    BOOST_CHECK(ok.verdict == Verdict::CERTIFIED);
    BOOST_CHECK(lo.verdict == Verdict::REFUTED);
    BOOST_CHECK(hi.verdict == Verdict::REFUTED);
    BOOST_CHECK(v > 1.0 && v < 2.0);
}

BOOST_AUTO_TEST_CASE(the_uturn_as_a_path_gives_the_uturn_s_answers)
{
    // the state of the contest's U-turn at t = 7.5 s, as the U-turn claim and as a path claim
    dragon_uturn_t u;
    BOOST_REQUIRE_EQUAL(dragon_uturn_init(1.7, 4.5, 2, &u), DRAGON_OK);
    dragon_model_t um = dragon_model_default();
    um.pitch = 1.7;
    State st(um.benches);
    BOOST_REQUIRE_EQUAL(dragon_uturn_state_at_time(&um, &u, 7.5, st.s), DRAGON_OK);
    std::ostringstream h;
    h.precision(17);
    h << R"({"kind": "state", "time": 7.5, "tolerance": 1e-7, "handles": [)";
    for (int k : {0, 1, 50, 100, 223}) h << (k ? ", " : "") << R"({"index": )" << k << R"(, "x": )" << st->x[k] << R"(, "y": )" << st->y[k] << R"(, "speed": )" << st->speed[k] << "}";
    h << "]}";
    Outcome o = decide_text(uturn_path_case(h.str()));
    BOOST_TEST_INFO(o.sentence);
    BOOST_CHECK(o.verdict == Verdict::CERTIFIED);
}

// The review's holes (each gave a wrong verdict before its fix): a troupe that
// collides at t = 0 -- T* = 0 -- with claims whose lower end is positive but tiny,
// or whose windows shrink to one point.
BOOST_AUTO_TEST_CASE(first_collision_at_the_start_of_a_path_is_never_certified_late)
{
    const std::string at0 = R"({"id": "at0", "model": {"benches": 30, "path": {"pieces": [{"spiral": {"pitch": 0.34, "from": 120, "to": 1}}],
        "head": 116.171875}}, "claim": )";
    // the troupe overlaps at t = 0
    Outcome o = decide_text(at0 + R"({"kind": "collision_at", "time": 0, "pair": [0, 20], "collides": true}})");
    BOOST_TEST_INFO(o.sentence);
    BOOST_REQUIRE(o.verdict == Verdict::CERTIFIED);
    // lower end 1e-41 > 0 = T*: a ball of it straddles 0; the claim is false
    o = decide_text(at0 + R"({"kind": "first_collision", "time": 1, "tolerance": 0.99999999999999999999999999999999999999999}})");
    BOOST_TEST_INFO(o.sentence);
    BOOST_CHECK(o.verdict != Verdict::CERTIFIED);
    // [0, 1] holds T* = 0, and pair (0, 20) overlaps at 0 while other pairs do too:
    // "this pair first" is neither certified nor refuted from a window of one point
    for (const char *pair : {"[0, 22]", "[3, 25]", "[0, 20]"}) {
        o = decide_text(at0 + R"({"kind": "first_collision", "time": 0.5, "tolerance": 0.5, "pair": )" + pair + "}}");
        BOOST_TEST_INFO(pair << ": " << o.sentence);
        BOOST_CHECK(o.verdict != Verdict::CERTIFIED);
        if (std::string(pair) != "[3, 25]") BOOST_CHECK(o.verdict != Verdict::REFUTED);
    }
    // and the spiral's decider: lower end 1e-41, T* = 0 refuted (an overlap at t = 0 < 1e-41)
    o = decide_text(R"({"id": "s", "model": {"pitch": 0.34}, "claim": {"kind": "first_collision", "time": 1,
        "tolerance": 0.99999999999999999999999999999999999999999}})");
    BOOST_TEST_INFO(o.sentence);
    BOOST_CHECK(o.verdict != Verdict::CERTIFIED);
}

BOOST_AUTO_TEST_CASE(a_cover_of_one_point_decides_that_point)
{
    dragon_case_t c = load(R"({"id": "at0", "model": {"benches": 30, "path": {"pieces": [{"spiral": {"pitch": 0.34, "from": 120, "to": 1}}],
        "head": 116.171875}}, "claim": {"kind": "safe_until", "time": 1}})");
    BallPath p;
    BallModel m;
    std::string why;
    BOOST_REQUIRE(ball_path_from_case(p, c, 64, why) && ball_model_init(m, c, 64, why));
    arf_t a, b;
    arf_init(a);
    arf_init(b);
    arf_set_d(a, 116.171875);
    arf_set_d(b, 116.171875);
    CoverOut cv = cover_collisions(m, p, a, b, 30);
    BOOST_TEST_INFO(cv.why);
    BOOST_CHECK(cv.result == CoverOut::EXCEEDED);  // the troupe overlaps there: never "proven safe" by no box
    arf_set_d(b, 116.0);
    cv = cover_collisions(m, p, a, b, 30);
    BOOST_CHECK(cv.result == CoverOut::UNDECIDED);  // an empty window proves nothing
    arf_clear(a);
    arf_clear(b);
    dragon_case_free(&c);
}
