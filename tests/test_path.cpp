// Any path as data (dragon/path.h) and any troupe on it: pieces join C^1, bad
// pieces are refused with their field, the chain's closed forms on a line, an arc
// and a spiral, the first point behind on random paths (every handle at its
// spacing, no nearer point between), exact speeds against central differences,
// the spiral and the U-turn written as paths, per-bench lengths and widths, the
// model's time range, and the jump warning of a path that comes back on itself.
#define BOOST_TEST_MODULE path
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>
#include <dragon.h>
#include "case_util.h"
#include "state_guard.h"

namespace {
const double PI = 3.14159265358979323846;

dragon_piece_spec_t line(double L)
{
    dragon_piece_spec_t s{};
    s.kind = DRAGON_LINE;
    s.length = L;
    return s;
}
dragon_piece_spec_t arc(double r, double sweep)
{
    dragon_piece_spec_t s{};
    s.kind = DRAGON_ARC;
    s.radius = r;
    s.sweep = sweep;
    return s;
}
dragon_piece_spec_t spiral(double pitch, double from, double to, bool mirror = false)
{
    dragon_piece_spec_t s{};
    s.kind = DRAGON_SPIRAL;
    s.pitch = pitch;
    s.from = from;
    s.to = to;
    s.mirror = mirror;
    return s;
}

struct Path {
    dragon_path_t p{};
    Path(const std::vector<dragon_piece_spec_t> &v, double x = 0, double y = 0, double heading = 0)
    {
        double st[2] = {x, y};
        char why[320];
        int bad = -1;
        BOOST_REQUIRE_MESSAGE(dragon_path_build(v.data(), (int)v.size(), st, heading, &p, &bad, why, sizeof why) == DRAGON_OK, why);
    }
    ~Path() { dragon_path_free(&p); }
    Path(const Path &) = delete;
};

void eval(const dragon_path_t &p, double s, double xy[2], double t[2] = nullptr, double *k = nullptr)
{
    double tt[2];
    BOOST_REQUIRE_EQUAL(dragon_path_eval(&p, s, xy, t ? t : tt, k, nullptr, nullptr), DRAGON_OK);
}

// a random path of lines and arcs (radii from rmin) and the troupe's model on it
std::vector<dragon_piece_spec_t> random_pieces(std::mt19937 &g, int n, double rmin)
{
    std::uniform_real_distribution<double> L(1.0, 12.0), R(rmin, 4 * rmin + 6), W(0.2, 2.5), side(0, 1);
    std::vector<dragon_piece_spec_t> v;
    for (int i = 0; i < n; ++i)
        if (i % 2 == 0) v.push_back(line(L(g)));
        else v.push_back(arc(R(g), (side(g) < 0.5 ? -1 : 1) * W(g)));
    return v;
}
}  // namespace

BOOST_AUTO_TEST_CASE(pieces_join_with_their_point_and_tangent)
{
    std::mt19937 g(7);
    for (int trial = 0; trial < 40; ++trial) {
        auto v = random_pieces(g, 2 + trial % 7, 0.5);
        Path P(v, 1.5, -2.0, 0.3 * trial);
        BOOST_CHECK_EQUAL(P.p.s_begin, 0.0);
        double total = 0;
        for (auto &s : v) total += s.kind == DRAGON_LINE ? s.length : s.radius * std::fabs(s.sweep);
        BOOST_CHECK_CLOSE(P.p.s_end, total, 1e-12);
        for (int i = 1; i < P.p.n; ++i) {
            double s = P.p.pieces[i].s0, a[2], ta[2], b[2], tb[2];
            eval(P.p, s - 1e-9, a, ta);
            eval(P.p, s + 1e-9, b, tb);
            BOOST_TEST_INFO("trial " << trial << " joint " << i);
            BOOST_CHECK_LT(std::hypot(a[0] - b[0], a[1] - b[1]), 2.1e-9);
            BOOST_CHECK_LT(std::hypot(ta[0] - tb[0], ta[1] - tb[1]), 1e-8);
        }
        // unit speed: |X(s + h) - X(s)| ~ h on every piece
        for (int i = 0; i < 50; ++i) {
            double s = P.p.s_end * (i + 0.5) / 50, a[2], b[2];
            eval(P.p, s, a);
            eval(P.p, s + 1e-6, b);
            BOOST_CHECK_CLOSE(std::hypot(a[0] - b[0], a[1] - b[1]), 1e-6, 1e-4);
        }
    }
}

BOOST_AUTO_TEST_CASE(closed_forms_of_the_pieces)
{
    // a quarter circle to the left from the origin heading east: centre (0, r)
    Path P({arc(2.0, PI / 2), line(3.0)});
    double xy[2], t[2], k;
    eval(P.p, PI, xy, t, &k);  // the arc's end: (2, 2), heading north
    BOOST_CHECK_SMALL(xy[0] - 2.0, 1e-14);
    BOOST_CHECK_SMALL(xy[1] - 2.0, 1e-14);
    BOOST_CHECK_SMALL(t[0], 1e-15);
    BOOST_CHECK_CLOSE(t[1], 1.0, 1e-13);
    eval(P.p, PI + 3.0, xy, t, &k);  // then 3 m north on the line
    BOOST_CHECK_SMALL(xy[0] - 2.0, 1e-13);
    BOOST_CHECK_SMALL(xy[1] - 5.0, 1e-13);
    BOOST_CHECK_EQUAL(k, 0.0);
    eval(P.p, 1.0, xy, t, &k);
    BOOST_CHECK_CLOSE(k, 0.5, 1e-12);  // a left turn of radius 2
    Path R({arc(2.0, -PI / 2)});
    eval(R.p, 1.0, xy, t, &k);
    BOOST_CHECK_CLOSE(k, -0.5, 1e-12);
    BOOST_CHECK_LT(xy[1], 0.0);  // a right turn goes below the start
    BOOST_CHECK_EQUAL(dragon_path_eval(&P.p, -1e-9, xy, t, &k, nullptr, nullptr), DRAGON_E_DOMAIN);
    BOOST_CHECK_EQUAL(dragon_path_eval(&P.p, P.p.s_end + 1e-9, xy, t, &k, nullptr, nullptr), DRAGON_E_DOMAIN);
}

BOOST_AUTO_TEST_CASE(bad_pieces_name_their_field)
{
    struct Row { dragon_piece_spec_t s; const char *field; };
    const Row rows[] = {
        {line(0), "length"}, {line(-1), "length"}, {line(NAN), "length"}, {line(2e6), "length"},
        {arc(0, 1), "radius"}, {arc(1, 0), "sweep"}, {arc(1, 2000), "sweep"}, {arc(INFINITY, 1), "radius"},
        {spiral(0, 1, 2), "pitch"}, {spiral(1, -1, 2), "from"}, {spiral(1, 2, 2), "to"}, {spiral(1, 2, NAN), "to"},
    };
    const double origin[2] = {0, 0};
    for (auto &r : rows) {
        char why[200] = "";
        const char *f = dragon_piece_spec_check(&r.s, why, sizeof why);
        BOOST_TEST_INFO("expected field " << r.field << ", got " << (f ? f : "none") << ": " << why);
        BOOST_REQUIRE(f);
        BOOST_CHECK_EQUAL(std::string(f), r.field);
        BOOST_CHECK(std::string(why).size() > 10);
        // and the builder refuses it, naming the piece
        dragon_piece_spec_t v[2] = {line(1), r.s};
        dragon_path_t p;
        int bad = -1;
        BOOST_CHECK_EQUAL(dragon_path_build(v, 2, origin, 0, &p, &bad, why, sizeof why), DRAGON_E_INVAL);
        BOOST_CHECK_EQUAL(bad, 1);
    }
    dragon_piece_spec_t ok = line(1);
    char w2[200];
    BOOST_CHECK(!dragon_piece_spec_check(&ok, w2, sizeof w2));
    // a later spiral must start where the path is, in its direction
    dragon_piece_spec_t v[2] = {line(5), spiral(0.55, 20, 10)};
    dragon_path_t p;
    int bad = -1;
    char why[320];
    BOOST_CHECK_EQUAL(dragon_path_build(v, 2, origin, 0, &p, &bad, why, sizeof why), DRAGON_E_INVAL);
    BOOST_CHECK_EQUAL(bad, 1);
    BOOST_CHECK_NE(std::string(why).find("must join"), std::string::npos);
}

BOOST_AUTO_TEST_CASE(chain_on_a_line_and_on_an_arc_in_closed_form)
{
    dragon_model_t m = dragon_model_default();
    m.benches = 6;
    Path P({line(60.0)});
    State st(m.benches);
    BOOST_REQUIRE_EQUAL(dragon_path_chain(&m, &P.p, 40.0, st.s), DRAGON_OK);
    double s = 40.0;
    for (int k = 0; k <= m.benches; ++k) {
        BOOST_CHECK_CLOSE(st->theta[k], s, 1e-13);
        BOOST_CHECK_CLOSE(st->speed[k], 1.0, 1e-12);  // rigid on a line: every handle at the head's speed
        if (k < m.benches) s -= dragon_model_spacing(&m, k);
    }
    // on one arc of radius 5 every link is 2 r asin(d / 2r) of arc, and every speed is v
    Path A({arc(5.0, 6.0)});
    BOOST_REQUIRE_EQUAL(dragon_path_chain(&m, &A.p, 29.0, st.s), DRAGON_OK);
    s = 29.0;
    for (int k = 0; k <= m.benches; ++k) {
        BOOST_CHECK_CLOSE(st->theta[k], s, 1e-12);
        BOOST_CHECK_CLOSE(st->speed[k], 1.0, 1e-10);
        if (k < m.benches) s -= 10.0 * std::asin(dragon_model_spacing(&m, k) / 10.0);
    }
    // the troupe needs path behind its head
    BOOST_CHECK_EQUAL(dragon_path_chain(&m, &P.p, 5.0, st.s), DRAGON_E_DOMAIN);
    BOOST_CHECK_EQUAL(dragon_path_chain(&m, &P.p, 61.0, st.s), DRAGON_E_DOMAIN);
}

BOOST_AUTO_TEST_CASE(every_handle_is_the_first_point_behind_on_random_paths)
{
    std::mt19937 g(11);
    std::uniform_real_distribution<double> U(0, 1);
    for (int trial = 0; trial < 30; ++trial) {
        // radii from 1.5 m: wider than half the widest spacing, so no link jumps
        auto v = random_pieces(g, 9, 1.5);
        Path P(v, 0, 0, U(g) * 6);
        dragon_model_t m = dragon_model_default();
        m.benches = 12;
        std::vector<double> L(m.benches), W(m.benches);
        for (int k = 0; k < m.benches; ++k) { L[k] = 1.2 + 2.5 * U(g); W[k] = 0.2 + 0.3 * U(g); }
        m.lengths = L.data();
        m.widths = W.data();
        m.path = &P.p;
        double need = dragon_model_chain_length(&m);
        if (need + 5 > P.p.s_end) continue;
        State st(m.benches);
        for (int rep = 0; rep < 10; ++rep) {
            double s0 = P.p.s_end - (P.p.s_end - need - 4.0) * U(g);
            dragon_status s = dragon_path_chain(&m, &P.p, s0, st.s);
            if (s == DRAGON_E_DOMAIN) continue;  // a curled path may need more behind than the sum of spacings
            BOOST_REQUIRE_EQUAL(s, DRAGON_OK);
            for (int k = 0; k < m.benches; ++k) {
                double d = dragon_model_spacing(&m, k), a[2], b[2];
                eval(P.p, st->theta[k], a);
                eval(P.p, st->theta[k + 1], b);
                BOOST_TEST_INFO("trial " << trial << " s0 " << s0 << " link " << k);
                BOOST_CHECK_LT(st->theta[k + 1], st->theta[k]);
                BOOST_CHECK_SMALL(std::hypot(a[0] - b[0], a[1] - b[1]) - d, 1e-10);
                BOOST_CHECK_SMALL(std::hypot(st->x[k] - a[0], st->y[k] - a[1]), 1e-10);
                // no point strictly between the two handles is at distance d or more
                for (int j = 1; j < 200; ++j) {
                    double x = st->theta[k + 1] + (st->theta[k] - st->theta[k + 1]) * j / 200.0, q[2];
                    eval(P.p, x, q);
                    BOOST_CHECK_LT(std::hypot(q[0] - a[0], q[1] - a[1]), d);
                }
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(speeds_are_the_derivatives_of_the_positions)
{
    std::mt19937 g(5);
    std::uniform_real_distribution<double> U(0, 1);
    for (int trial = 0; trial < 12; ++trial) {
        auto v = random_pieces(g, 7, 1.6);
        Path P(v);
        dragon_model_t m = dragon_model_default();
        m.benches = 10;
        m.head_speed = 0.5 + U(g);
        m.path = &P.p;
        double need = dragon_model_chain_length(&m);
        if (need + 6 > P.p.s_end) continue;
        m.path_head = need + 2;
        State a(m.benches), b(m.benches), c(m.benches);
        for (int rep = 0; rep < 8; ++rep) {
            double t = (P.p.s_end - m.path_head - 1) / m.head_speed * U(g), h = 1e-6;
            if (dragon_state_at_time(&m, t, c.s) != DRAGON_OK || dragon_state_at_time(&m, t - h, a.s) != DRAGON_OK ||
                dragon_state_at_time(&m, t + h, b.s) != DRAGON_OK)
                continue;
            for (int k = 0; k <= m.benches; ++k) {
                double vx = (b->x[k] - a->x[k]) / (2 * h), vy = (b->y[k] - a->y[k]) / (2 * h);
                BOOST_TEST_INFO("trial " << trial << " t " << t << " handle " << k);
                BOOST_CHECK_SMALL(c->vx[k] - vx, 2e-6);
                BOOST_CHECK_SMALL(c->vy[k] - vy, 2e-6);
                BOOST_CHECK_SMALL(c->speed[k] - std::hypot(vx, vy), 2e-6);
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(the_spiral_written_as_a_path_is_the_spiral)
{
    // the contest's spiral (pitch 0.55) from 16 turns + 30 more outside, inward to 1 turn;
    // the head starts at 16 turns: the same troupe as the spiral model's at every instant
    dragon_model_t sm = dragon_model_default();
    double b = sm.pitch / (2 * PI), th0 = 2 * PI * 16, thout = th0 + 2 * PI * 30;
    Path P({spiral(sm.pitch, thout, 2 * PI)});
    dragon_model_t pm = sm;
    pm.path = &P.p;
    pm.path_head = dragon_spiral_arclength(b, thout) - dragon_spiral_arclength(b, th0);
    State a(sm.benches), c(sm.benches);
    for (double t : {0.0, 60.0, 200.0, 300.0, 400.0}) {
        BOOST_REQUIRE_EQUAL(dragon_state_at_time(&sm, t, a.s), DRAGON_OK);
        BOOST_REQUIRE_EQUAL(dragon_state_at_time(&pm, t, c.s), DRAGON_OK);
        for (int k = 0; k <= sm.benches; ++k) {
            BOOST_TEST_INFO("t " << t << " handle " << k);
            BOOST_CHECK_SMALL(a->x[k] - c->x[k], 1e-12);
            BOOST_CHECK_SMALL(a->y[k] - c->y[k], 1e-12);
            BOOST_CHECK_SMALL(a->speed[k] - c->speed[k], 1e-12);
        }
    }
}

BOOST_AUTO_TEST_CASE(the_uturn_written_as_a_path_is_the_uturn)
{
    dragon_uturn_t u;
    BOOST_REQUIRE_EQUAL(dragon_uturn_init(1.7, 4.5, 2, &u), DRAGON_OK);
    double th_start = 2 * PI * 16, th_far = th_start + 2 * PI * 8;
    // spiral in from far out to the entry, the two arcs, the spiral out (the reflection)
    double sw1 = (u.c1[0] - u.entry[0]) * u.tangent[1] - (u.c1[1] - u.entry[1]) * u.tangent[0] > 0 ? -u.alpha : u.alpha;
    Path P({spiral(1.7, th_far, u.theta_a), arc(u.r1, sw1), arc(u.r2, -sw1), spiral(1.7, u.theta_a, th_far, true)});
    dragon_model_t m = dragon_model_default();
    m.pitch = 1.7;
    m.path = &P.p;
    m.path_head = P.p.pieces[1].s0;  // t = 0: the head at the entry
    BOOST_CHECK_SMALL(P.p.pieces[3].s0 - P.p.pieces[1].s0 - u.length, 1e-9);
    dragon_model_t um = dragon_model_default();
    um.pitch = 1.7;
    State a(m.benches), c(m.benches);
    for (double t : {-100.0, -30.0, 0.0, 7.5, 13.0, 50.0, 100.0}) {
        BOOST_REQUIRE_EQUAL(dragon_uturn_state_at_time(&um, &u, t, a.s), DRAGON_OK);
        BOOST_REQUIRE_EQUAL(dragon_state_at_time(&m, t, c.s), DRAGON_OK);
        for (int k = 0; k <= m.benches; ++k) {
            BOOST_TEST_INFO("t " << t << " handle " << k);
            BOOST_CHECK_SMALL(a->x[k] - c->x[k], 1e-12);
            BOOST_CHECK_SMALL(a->y[k] - c->y[k], 1e-12);
            BOOST_CHECK_SMALL(a->speed[k] - c->speed[k], 1e-12);
        }
    }
}

BOOST_AUTO_TEST_CASE(per_bench_lengths_and_widths)
{
    dragon_model_t m = dragon_model_default();
    m.benches = 4;
    double L[4] = {3.0, 2.0, 1.5, 2.5}, W[4] = {0.3, 0.5, 0.3, 0.25};
    m.lengths = L;
    m.widths = W;
    for (int k = 0; k < 4; ++k) {
        BOOST_CHECK_EQUAL(dragon_model_bench_length(&m, k), L[k]);
        BOOST_CHECK_EQUAL(dragon_model_bench_width(&m, k), W[k]);
        BOOST_CHECK_CLOSE(dragon_model_spacing(&m, k), L[k] - 2 * m.handle_inset, 1e-14);
    }
    BOOST_CHECK_EQUAL(dragon_model_max_width(&m), 0.5);
    BOOST_CHECK_EQUAL(dragon_model_max_length(&m), 3.0);
    BOOST_CHECK_CLOSE(dragon_model_chain_length(&m), 9.0 - 8 * m.handle_inset, 1e-13);
    // the rectangles have them
    Path P({line(30)});
    m.path = &P.p;
    m.path_head = 20;
    State st(4);
    BOOST_REQUIRE_EQUAL(dragon_state_at_time(&m, 1.0, st.s), DRAGON_OK);
    for (int k = 0; k < 4; ++k) {
        dragon_rect_t r;
        dragon_bench_rect(&m, st.s, k, &r);
        BOOST_CHECK_CLOSE(std::hypot(r.c[0][0] - r.c[1][0], r.c[0][1] - r.c[1][1]), W[k], 1e-10);
        BOOST_CHECK_CLOSE(std::hypot(r.c[1][0] - r.c[2][0], r.c[1][1] - r.c[2][1]), L[k], 1e-10);
    }
    // the default tail is a body section; a tail length of its own is the last bench's
    dragon_model_t d = dragon_model_default();
    BOOST_CHECK_EQUAL(dragon_model_bench_length(&d, d.benches - 1), d.body_length);
    d.tail_length = 1.9;
    BOOST_CHECK_EQUAL(dragon_model_bench_length(&d, d.benches - 1), 1.9);
    BOOST_CHECK_EQUAL(dragon_model_bench_length(&d, d.benches - 2), d.body_length);
    // a width list makes the widest bench decide the pitch
    char field[64], why[256];
    dragon_model_t w = dragon_model_default();
    std::vector<double> ww(w.benches, 0.3);
    ww[17] = 0.6;
    w.widths = ww.data();
    BOOST_CHECK_EQUAL(dragon_model_check(&w, field, sizeof field, why, sizeof why), DRAGON_E_INVAL);
    BOOST_CHECK_EQUAL(std::string(field), "pitch");
}

BOOST_AUTO_TEST_CASE(time_range_of_a_model)
{
    dragon_model_t m = dragon_model_default();
    double t0, t1;
    dragon_model_time_range(&m, &t0, &t1);
    BOOST_CHECK_EQUAL(t0, 0.0);
    BOOST_CHECK_GT(t1, 412.0);
    Path P({line(40), arc(3, 2), line(10)});
    m.benches = 5;
    m.path = &P.p;
    m.path_head = 20;
    m.head_speed = 2;
    dragon_model_time_range(&m, &t0, &t1);
    BOOST_CHECK_CLOSE(t1, (P.p.s_end - 20) / 2, 1e-12);
    BOOST_CHECK_LE(t0, 0.0);
    State st(5);
    BOOST_CHECK_EQUAL(dragon_state_at_time(&m, t1, st.s), DRAGON_OK);
    BOOST_CHECK_EQUAL(dragon_state_at_time(&m, t1 + 1e-6, st.s), DRAGON_E_DOMAIN);
}

BOOST_AUTO_TEST_CASE(a_jump_is_not_called_a_contact)
{
    // a loop that crosses itself: a real contact, the chain continuous
    dragon_case_t c = load(R"({"id": "loop", "model": {"benches": 16, "path": {"pieces": [{"line": {"length": 40}},
        {"arc": {"radius": 3, "sweep": 4.71238898038469}}, {"line": {"length": 30}}], "head": 38}},
        "claim": {"kind": "safe_until", "time": 1}})");
    dragon_collision_t hit;
    BOOST_REQUIRE_EQUAL(dragon_collide_first(&c.model, 0, 40, 1e-9, &hit), DRAGON_OK);
    BOOST_CHECK_EQUAL(hit.jump, -1);
    BOOST_CHECK(hit.k == 0);
    BOOST_CHECK_CLOSE(hit.t_lo, 18.7114550, 1e-6);
    dragon_case_free(&c);
    // a hairpin tighter than half a bench: the first point behind switches legs
    dragon_case_t h = load(R"({"id": "hairpin", "model": {"benches": 12, "path": {"pieces": [{"line": {"length": 30}},
        {"arc": {"radius": 0.14, "sweep": 3.141592653589793}}, {"line": {"length": 30}}], "head": 29}},
        "claim": {"kind": "safe_until", "time": 1}})");
    BOOST_REQUIRE_EQUAL(dragon_collide_first(&h.model, 0, 30, 1e-9, &hit), DRAGON_OK);
    BOOST_CHECK_GE(hit.jump, 1);
    BOOST_CHECK_GT(std::fabs(hit.jump_to - hit.jump_from), 1.0);
    dragon_case_free(&h);
}
