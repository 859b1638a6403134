// Minimum margin, first collision bracket, minimum pitch bracket.
#define BOOST_TEST_MODULE collide
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include <array>
#include <set>
#include <vector>
#include <cstring>
#include <string>
#include <dragon.h>
#include "state_guard.h"

namespace {
// every non-adjacent pair, no broad phase
double brute_min_margin(const dragon_model_t &m, const dragon_state_t *st, int *bk, int *bm)
{
    std::vector<dragon_rect_t> r(m.benches);
    for (int k = 0; k < m.benches; ++k) dragon_bench_rect(&m, st, k, &r[k]);
    double best = INFINITY;
    for (int i = 0; i < m.benches; ++i)
        for (int j = i + 2; j < m.benches; ++j) {
            double g = dragon_rect_margin(&r[i], &r[j], nullptr);
            if (g < best) { best = g; *bk = i; *bm = j; }
        }
    return best;
}
double margin_at(const dragon_model_t &m, double t)
{
    State st(m.benches);
    BOOST_REQUIRE_EQUAL(dragon_state_at_time(&m, t, st.s), DRAGON_OK);
    dragon_pair_margin_t pm;
    BOOST_REQUIRE_EQUAL(dragon_state_min_margin(&m, st.s, INFINITY, &pm), DRAGON_OK);
    return pm.margin;
}
}

// dragon_state_contacts (the viewer's broad phase): the same overlapping pairs and
// the same smallest margin as every pair tested, on states with and without
// overlaps (pitches 0.32..0.9, times up to and past the first collision, a
// troupe of mixed sizes), with the sweep's order kept from state to state.
BOOST_AUTO_TEST_CASE(contacts_sweep_finds_every_overlap_and_the_minimum)
{
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> pp(0.32, 0.9), uu(0, 1);
    int with_overlaps = 0;
    for (int i = 0; i < 24; ++i) {
        dragon_model_t m = dragon_model_default();
        m.pitch = pp(rng);
        if (i % 3 == 0) { m.benches = 40 + (int)(uu(rng) * 300); m.start_turn = 10 + (int)(uu(rng) * 20); }
        State st(m.benches);
        std::vector<int> order(m.benches);
        for (int k = 0; k < m.benches; ++k) order[k] = k;
        double tmax = 0.99 * dragon_spiral_arclength(dragon_model_b(&m), dragon_model_theta_start(&m)) / m.head_speed;
        for (int q = 0; q < 12; ++q) {
            double t = tmax * (0.4 + 0.6 * q / 11.0);
            if (dragon_state_at_time(&m, t, st.s) != DRAGON_OK) continue;
            std::vector<dragon_rect_t> r(m.benches);
            for (int k = 0; k < m.benches; ++k) dragon_bench_rect(&m, st.s, k, &r[k]);
            // the reference: every pair's exact margin, except pairs whose centres lie
            // farther apart than their half-diagonals plus the cutoff (the distance of
            // two rectangles is at least that of their circumscribed circles, so their
            // margin exceeds the cutoff and counts neither as an overlap nor as the minimum)
            std::vector<std::array<double, 3>> disc(m.benches);
            for (int k = 0; k < m.benches; ++k) {
                double cx = 0.25 * (r[k].c[0][0] + r[k].c[1][0] + r[k].c[2][0] + r[k].c[3][0]);
                double cy = 0.25 * (r[k].c[0][1] + r[k].c[1][1] + r[k].c[2][1] + r[k].c[3][1]);
                double R = 0;
                for (int c = 0; c < 4; ++c) R = std::max(R, std::hypot(r[k].c[c][0] - cx, r[k].c[c][1] - cy));
                disc[k] = {cx, cy, R * (1 + 1e-12)};
            }
            const double cutoff = 1.0;
            std::set<std::pair<int, int>> want;
            double best = INFINITY;
            for (int a = 0; a < m.benches; ++a)
                for (int b = a + 2; b < m.benches; ++b) {
                    if (std::hypot(disc[a][0] - disc[b][0], disc[a][1] - disc[b][1]) - disc[a][2] - disc[b][2] > 2 * cutoff) continue;
                    double g = dragon_rect_margin(&r[a], &r[b], nullptr);
                    best = std::min(best, g);
                    if (g <= 0) want.insert({a, b});
                }
            std::vector<int> buf(2 * want.size() + 2);
            double got_min;
            int n;
            BOOST_REQUIRE_EQUAL(dragon_state_contacts(&m, st.s, cutoff, &got_min, (int (*)[2])buf.data(), (int)want.size() + 1, &n,
                                                      order.data()), DRAGON_OK);
            std::set<std::pair<int, int>> got;
            for (int k = 0; k < n; ++k) got.insert({buf[2 * k], buf[2 * k + 1]});
            BOOST_TEST_INFO("pitch " << m.pitch << ", benches " << m.benches << ", t = " << t);
            BOOST_CHECK(got == want);
            BOOST_CHECK_EQUAL(got_min, best <= cutoff ? best : INFINITY);
            with_overlaps += !want.empty();
        }
    }
    BOOST_CHECK_GT(with_overlaps, 20);  // the table tests overlaps, not only clear states
}

BOOST_AUTO_TEST_CASE(broad_phase_never_loses_the_minimum)
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> tt(0, 412.47), pp(0.32, 0.9);
    for (int i = 0; i < 40; ++i) {
        dragon_model_t m = dragon_model_default();
        if (i % 2) m.pitch = pp(rng);
        State st(m.benches);
        double t = tt(rng) * (i % 2 ? 0.5 : 1.0);
        if (dragon_state_at_time(&m, t, st.s) != DRAGON_OK) continue;
        dragon_pair_margin_t pm;
        BOOST_REQUIRE_EQUAL(dragon_state_min_margin(&m, st.s, INFINITY, &pm), DRAGON_OK);
        int bk, bm;
        double bf = brute_min_margin(m, st.s, &bk, &bm);
        BOOST_TEST_INFO("pitch " << m.pitch << " t " << t);
        BOOST_CHECK_EQUAL(pm.margin, bf);
        BOOST_CHECK_GE(std::abs(pm.k - pm.m), 2);
        BOOST_CHECK_LT(pm.pairs_tested, m.benches * (m.benches - 1) / 2);
    }
}

BOOST_AUTO_TEST_CASE(first_collision_brackets_a_sign_change)
{
    dragon_model_t m = dragon_model_default();
    dragon_collision_t c;
    BOOST_REQUIRE_EQUAL(dragon_collide_first(&m, 0, 430, 1e-9, &c), DRAGON_OK);
    BOOST_CHECK_LE(c.t_hi - c.t_lo, 1e-9);
    BOOST_CHECK_GT(margin_at(m, c.t_lo), 0.0);
    BOOST_CHECK_LE(margin_at(m, c.t_hi), 0.0);
    BOOST_CHECK_GE(std::abs(c.k - c.m), 2);
    // nothing collides at sampled earlier instants
    State st(m.benches);
    for (double t = 0; t < c.t_lo; t += 0.25) BOOST_CHECK_GT(margin_at(m, t), 0.0);
    BOOST_CHECK_GT(margin_at(m, c.t_lo - 1e-3), 0.0);
}

BOOST_AUTO_TEST_CASE(collision_at_start_and_none_in_range)
{
    dragon_model_t m = dragon_model_default();
    dragon_collision_t c;
    BOOST_CHECK_EQUAL(dragon_collide_first(&m, 0, 100, 1e-9, &c), DRAGON_E_NOTFOUND);
    BOOST_CHECK_GT(c.margin_lo, 0.0);
    m.pitch = 0.4;  // the head already overlaps a body bench at t = 0
    BOOST_REQUIRE_EQUAL(dragon_collide_first(&m, 0, 100, 1e-9, &c), DRAGON_OK);
    BOOST_CHECK_EQUAL(c.t_lo, 0.0);
    BOOST_CHECK_EQUAL(c.t_hi, 0.0);
    BOOST_CHECK_LE(c.margin_hi, 0.0);
    BOOST_CHECK_EQUAL(dragon_collide_first(&m, 10, 0, 1e-9, &c), DRAGON_E_INVAL);
}

BOOST_AUTO_TEST_CASE(pitch_bracket_ends_are_infeasible_and_feasible)
{
    dragon_model_t m = dragon_model_default();
    dragon_pitch_result_t r;
    BOOST_REQUIRE_EQUAL(dragon_pitch_min(&m, 4.5, 0.40, 0.50, 6, 1e-8, &r), DRAGON_OK);
    BOOST_CHECK_LE(r.pitch_hi - r.pitch_lo, 1e-8);
    BOOST_CHECK_EQUAL(r.lo_feasible, 0);
    dragon_feasibility_t f;
    m.pitch = r.pitch_hi;
    BOOST_REQUIRE_EQUAL(dragon_pitch_feasible(&m, 4.5, 1e-6, &f), DRAGON_OK);
    BOOST_CHECK_EQUAL(f.feasible, 1);
    m.pitch = r.pitch_lo;
    BOOST_REQUIRE_EQUAL(dragon_pitch_feasible(&m, 4.5, 1e-6, &f), DRAGON_OK);
    BOOST_CHECK_EQUAL(f.feasible, 0);
    // the critical contact happens on the way in, before the head reaches 4.5 m
    BOOST_CHECK_LE(f.hit.t_hi, f.t_reach);
    BOOST_CHECK_GE(f.head_radius, 4.5);
    BOOST_CHECK_CLOSE(r.head_radius, f.head_radius, 1e-3);
}

// The bracket is narrowed by Brent's method on the margin of the pair that
// collides at the infeasible end, handed on to the next pair when another one
// collides first at the feasible end. The contract holds whatever steered it: width <= tol, the lower
// end infeasible and the upper feasible by a run of the whole troupe, both
// inside the scan's bracket; and the scan's flips, run on several threads, are
// those of the samples decided one after the other.
BOOST_AUTO_TEST_CASE(pitch_bracket_steered_by_pair_margins_keeps_its_contract)
{
    // R = 3.05: a contact at the arrival; R = 6: four pairs in turn (0.41: head and body
    // 24, then 26, 23 and 25)
    struct row { double R, lo, hi; int k, m; } rows[] = {{3.05, 0.50, 0.52, 0, 11}, {6.0, 0.40, 0.42, 0, 25}};
    for (const row &w : rows) {
        dragon_model_t m = dragon_model_default();
        dragon_pitch_result_t r;
        const int n = 3;
        const double tol = 1e-10;
        BOOST_TEST_INFO("R = " << w.R);
        BOOST_REQUIRE_EQUAL(dragon_pitch_min(&m, w.R, w.lo, w.hi, n, tol, &r), DRAGON_OK);
        BOOST_CHECK_LE(r.pitch_hi - r.pitch_lo, tol);
        BOOST_CHECK_LT(r.pitch_lo, r.pitch_hi);
        BOOST_CHECK_EQUAL(r.k, w.k);
        BOOST_CHECK_EQUAL(r.m, w.m);
        std::vector<int> feas;
        for (int i = 0; i < n; ++i) {
            dragon_model_t q = m;
            q.pitch = w.lo + (w.hi - w.lo) * i / (n - 1);
            dragon_feasibility_t f;
            BOOST_REQUIRE_EQUAL(dragon_pitch_feasible(&q, w.R, 1e-6, &f), DRAGON_OK);
            feas.push_back(f.feasible);
        }
        std::vector<double> flips;
        int first = -1;
        for (int i = 0; i < n; ++i) {
            if (i > 0 && feas[i] != feas[i - 1]) flips.push_back(0.5 * ((w.lo + (w.hi - w.lo) * i / (n - 1)) + (w.lo + (w.hi - w.lo) * (i - 1) / (n - 1))));
            if (feas[i] && first < 0) first = i;
        }
        BOOST_REQUIRE_EQUAL(r.n_flips, (int)flips.size());
        for (size_t i = 0; i < flips.size(); ++i) BOOST_CHECK_EQUAL(r.flips[i], flips[i]);
        BOOST_REQUIRE_GT(first, 0);
        BOOST_CHECK_GE(r.pitch_lo, w.lo + (w.hi - w.lo) * (first - 1) / (n - 1));
        BOOST_CHECK_LE(r.pitch_hi, w.lo + (w.hi - w.lo) * first / (n - 1));
        dragon_feasibility_t f;
        m.pitch = r.pitch_hi;
        BOOST_REQUIRE_EQUAL(dragon_pitch_feasible(&m, w.R, 1e-6, &f), DRAGON_OK);
        BOOST_CHECK_EQUAL(f.feasible, 1);
        m.pitch = r.pitch_lo;
        BOOST_REQUIRE_EQUAL(dragon_pitch_feasible(&m, w.R, 1e-6, &f), DRAGON_OK);
        BOOST_CHECK_EQUAL(f.feasible, 0);
    }
}

BOOST_AUTO_TEST_CASE(pitch_range_already_feasible_or_never)
{
    dragon_model_t m = dragon_model_default();
    dragon_pitch_result_t r;
    BOOST_REQUIRE_EQUAL(dragon_pitch_min(&m, 4.5, 0.50, 0.55, 2, 1e-8, &r), DRAGON_OK);
    BOOST_CHECK_EQUAL(r.lo_feasible, 1);
    BOOST_CHECK_EQUAL(dragon_pitch_min(&m, 4.5, 0.31, 0.33, 3, 1e-8, &r), DRAGON_E_NOTFOUND);
    BOOST_CHECK_EQUAL(dragon_pitch_min(&m, 4.5, 0.5, 0.4, 3, 1e-8, &r), DRAGON_E_INVAL);
}

// The step control once extrapolated the rate at which the smallest margin fell:
// after head and body 19 pass within 4e-5 m and separate (201.6 s), it stepped a
// whole second and missed head and body 21 touching from 202.5 s (audit seed 31,
// claim 22; cases/regress/audit-31-22-min_pitch.json).
BOOST_AUTO_TEST_CASE(a_second_pair_closing_while_the_closest_opens_is_not_stepped_over)
{
    dragon_model_t m = dragon_model_default();
    m.pitch = 0.4361141;
    m.benches = 30;
    m.start_turn = 23;
    m.head_speed = 2.647;
    dragon_collision_t c;
    BOOST_REQUIRE_EQUAL(dragon_collide_first(&m, 0, 260, 1e-9, &c), DRAGON_OK);
    BOOST_CHECK_GT(margin_at(m, c.t_lo), 0.0);
    BOOST_CHECK_LE(margin_at(m, c.t_hi), 0.0);
    // contact at 202.8 s is seen by sampling (margin -4e-4 m there); the bracket is before it
    BOOST_REQUIRE_LT(margin_at(m, 202.8), 0.0);
    BOOST_CHECK_LT(c.t_hi, 202.8);
    BOOST_CHECK_EQUAL(c.k, 0);
    BOOST_CHECK_EQUAL(c.m, 21);
}

namespace {
// A spiral model drawn from the audit's ranges (pitch in [p0, p1], head speed 0.3-3
// m/s, n0..n1 benches, start turn k0..30), changed by tweak before it is checked, and
// the time its head reaches a radius of 1 m; false if the draw is not a valid model.
template <class Tweak>
bool draw_spiral(std::mt19937_64 &rng, double p0, double p1, int n0, int n1, int k0, Tweak tweak, dragon_model_t &m,
                 double &t_end)
{
    m = dragon_model_default();
    m.pitch = std::uniform_real_distribution<double>(p0, p1)(rng);
    m.head_speed = std::uniform_real_distribution<double>(0.3, 3.0)(rng);
    m.benches = std::uniform_int_distribution<int>(n0, n1)(rng);
    m.start_turn = std::uniform_int_distribution<int>(k0, 30)(rng);
    tweak(m);
    return dragon_model_check(&m, nullptr, 0, nullptr, 0) == DRAGON_OK &&
           dragon_head_time_at_radius(&m, 1.0, &t_end) == DRAGON_OK;
}
} // namespace

// Property: no sample of a fine time grid before the reported bracket collides
// (the search stepped over no contact the grid sees), over models drawn from the
// audit's ranges: small pitches, fast heads, few and many benches.
BOOST_AUTO_TEST_CASE(no_grid_sample_before_the_bracket_collides)
{
    std::mt19937_64 rng(5);
    int collided = 0;
    for (int i = 0; i < 12; ++i) {
        dragon_model_t m;
        double t_end = 0.0;
        if (!draw_spiral(rng, 0.32, 0.6, 5, 120, 8, [](dragon_model_t &) {}, m, t_end)) continue;
        dragon_collision_t c;
        dragon_status s = dragon_collide_first(&m, 0, t_end, 1e-9, &c);
        BOOST_REQUIRE(s == DRAGON_OK || s == DRAGON_E_NOTFOUND);
        if (s == DRAGON_OK && c.t_hi == 0.0) continue; // colliding from the start: nothing before
        double upto = s == DRAGON_OK ? c.t_lo : t_end;
        if (s == DRAGON_OK) ++collided;
        State st(m.benches);
        double dt = 0.02 / m.head_speed; // 2 cm of head travel
        int n = (int)std::ceil(upto / dt);
        int bad = 0;
        double first_bad = -1;
        for (int q = 0; q <= n; ++q) {
            double t = std::min(upto, q * dt);
            if (dragon_state_at_time(&m, t, st.s) != DRAGON_OK) continue;
            dragon_pair_margin_t pm;
            BOOST_REQUIRE_EQUAL(dragon_state_min_margin(&m, st.s, 0.0, &pm), DRAGON_OK);
            if (pm.margin <= 0) {
                if (!bad) first_bad = t;
                ++bad;
            }
        }
        BOOST_TEST_INFO("pitch " << m.pitch << " speed " << m.head_speed << " benches " << m.benches
                                 << " start turn " << m.start_turn << " first colliding sample " << first_bad);
        BOOST_CHECK_EQUAL(bad, 0);
    }
    BOOST_CHECK_GT(collided, 3); // the draw reaches collisions
}

// The step control's default form (each row's pairs through the tests with the
// row's first step, their separations and step bounds in a vectorised batch, then
// a replay with the running step) takes the same steps as its plain form (each
// pair through every test one after the other), bit for bit: the same hash of
// every step's length and smallest separation, the same result. Over the audit's
// spiral ranges and the shipped cases on paths, mixed troupes and the U-turn.
namespace {
// returns the steps taken
int same_search_both_forms(const dragon_model_t &m, double t0, double t1, const std::string &what)
{
    dragon_collide_opts_t fast{}, plain{};
    plain.plain = 1;
    fast.all_pairs = plain.all_pairs = 1; // the step control over every pair throughout
    dragon_collision_t a, b;
    dragon_status sa = dragon_collide_first_ex(&m, t0, t1, 1e-9, &fast, &a);
    dragon_status sb = dragon_collide_first_ex(&m, t0, t1, 1e-9, &plain, &b);
    BOOST_TEST_INFO(what);
    BOOST_CHECK_EQUAL(sa, sb);
    BOOST_CHECK_EQUAL(fast.steps, plain.steps);
    BOOST_CHECK_EQUAL(fast.steps_hash, plain.steps_hash);
    BOOST_CHECK_EQUAL(std::memcmp(&a.t_lo, &b.t_lo, sizeof a.t_lo), 0);
    BOOST_CHECK_EQUAL(std::memcmp(&a.t_hi, &b.t_hi, sizeof a.t_hi), 0);
    BOOST_CHECK_EQUAL(std::memcmp(&a.margin_lo, &b.margin_lo, sizeof a.margin_lo), 0);
    BOOST_CHECK_EQUAL(a.k, b.k);
    BOOST_CHECK_EQUAL(a.m, b.m);
    BOOST_CHECK_EQUAL(a.evaluations, b.evaluations);
    return fast.steps;
}
} // namespace

BOOST_AUTO_TEST_CASE(step_control_batch_and_plain_forms_take_the_same_steps)
{
    std::mt19937_64 rng(11);
    int searched = 0, steps = 0;
    for (int i = 0; i < 30; ++i) {
        dragon_model_t m;
        double t_end = 0.0;
        auto tweak = [i](dragon_model_t &x) {
            if (i % 4 == 1) x.body_length = x.tail_length = 1.8;
        };
        if (!draw_spiral(rng, 0.32, 0.7, 5, 223, 8, tweak, m, t_end)) continue;
        const double t0 = i % 3 == 1 ? -20.0 : i % 3 == 2 ? 0.5 * t_end : 0.0;
        steps += same_search_both_forms(m, t0, t_end, "pitch " + std::to_string(m.pitch) + " speed " +
                                                          std::to_string(m.head_speed) + " benches " +
                                                          std::to_string(m.benches) + " from " + std::to_string(t0));
        ++searched;
    }
    BOOST_CHECK_GT(searched, 20);
    BOOST_CHECK_GT(steps, 2000);
    dragon_model_t contest = dragon_model_default();
    same_search_both_forms(contest, 0, 450, "the contest's model");
    for (const char *name : {"path-loop-first-collision", "path-keyhole-legs-collide", "mixed-troupe-first-collision",
                             "path-hairpin-jump", "dragon-uturn", "path-loop-collides-by", "path-straight-line"}) {
        std::string file = std::string(DRAGON_SOURCE_DIR) + "/cases/" + name + ".json";
        dragon_case_t cs;
        dragon_error_t err;
        BOOST_REQUIRE_MESSAGE(dragon_case_load_file(file.c_str(), &cs, &err) == DRAGON_OK, file);
        double t0, t1;
        dragon_model_time_range(&cs.model, &t0, &t1);
        same_search_both_forms(cs.model, t0, t1, name);
        dragon_case_free(&cs);
    }
}

// The time shift of alike benches: once every bench has passed where the one
// before it was at t_from, the search looks only at the head's and bench 1's
// pairs (the others replay them). Against the search over every pair, on models
// drawn from the audit's spiral ranges: the same verdict, the same first
// collision instant within the tolerance, and a pair of the head or of bench 1.
BOOST_AUTO_TEST_CASE(alike_benches_front_pairs_find_the_first_collision_of_all_pairs)
{
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> ll(1.2, 3.5);
    int collided = 0, searched = 0, front_pairs = 0, turned = 0;
    for (int i = 0; i < 40; ++i) {
        dragon_model_t m;
        double t_end = 0.0;
        auto tweak = [&](dragon_model_t &x) {
            if (i % 3 == 1) x.head_length = ll(rng);
            if (i % 3 == 2) x.body_length = x.tail_length = ll(rng);
            if (i % 4 == 3) x.width = std::uniform_real_distribution<double>(0.15, 0.9 * x.pitch)(rng);
        };
        if (!draw_spiral(rng, 0.31, 0.7, 4, 223, 3, tweak, m, t_end)) continue;
        // the search from 0, from before the troupe's start, or from well into the approach
        const double t0 = i % 5 == 1 ? -30.0 : i % 5 == 2 ? 0.6 * t_end : 0.0;
        dragon_collide_opts_t all{}, def{};
        all.all_pairs = 1;
        dragon_collision_t a, b;
        dragon_status sa = dragon_collide_first_ex(&m, t0, t_end, 1e-9, &all, &a);
        dragon_status sb = dragon_collide_first_ex(&m, t0, t_end, 1e-9, &def, &b);
        BOOST_TEST_INFO("pitch " << m.pitch << " speed " << m.head_speed << " benches " << m.benches << " turn "
                                 << m.start_turn << " head " << m.head_length << " body " << m.body_length
                                 << " width " << m.width << " from " << t0);
        BOOST_CHECK_EQUAL(sa, sb);
        ++searched;
        turned += std::isfinite(def.front_from);
        if (sa != DRAGON_OK || sb != DRAGON_OK) continue;
        ++collided;
        BOOST_CHECK_SMALL(a.t_hi - b.t_hi, 2e-9);
        // a pair behind the front collides first only before the search turned to the front
        if (std::min(b.k, b.m) > 1) BOOST_CHECK(!(b.t_hi > def.front_from));
        else ++front_pairs;
        BOOST_CHECK_EQUAL(a.k, b.k);
        BOOST_CHECK_EQUAL(a.m, b.m);
    }
    BOOST_CHECK_GT(searched, 30);
    BOOST_CHECK_GT(collided, 15);
    BOOST_TEST_MESSAGE("searched " << searched << ", collided " << collided << ", first at the front " << front_pairs
                                   << ", turned to the front " << turned);
    BOOST_CHECK_GT(front_pairs, 10);
    BOOST_CHECK_GT(turned, 20);
}

// Where benches 1..N-1 are not alike, every pair is searched throughout (the
// same steps as all_pairs): one long bench, one wide bench (its pair with a bench
// on the next turn collides first, away from the front), a tail of its own length.
BOOST_AUTO_TEST_CASE(benches_not_alike_search_every_pair)
{
    for (int variant = 0; variant < 3; ++variant) {
        dragon_model_t m = dragon_model_default();
        std::vector<double> len(m.benches, m.body_length), wid(m.benches, m.width);
        len[0] = m.head_length;
        len[m.benches - 1] = m.tail_length;
        if (variant == 0) len[60] = 3.5;
        if (variant == 1) wid[3] = 0.54;
        if (variant < 2) {
            m.lengths = len.data();
            m.widths = wid.data();
        } else {
            m.tail_length = 2.5;
        }
        BOOST_TEST_INFO("variant " << variant);
        BOOST_REQUIRE_EQUAL(dragon_model_check(&m, nullptr, 0, nullptr, 0), DRAGON_OK);
        dragon_collide_opts_t all{}, def{};
        all.all_pairs = 1;
        dragon_collision_t a, b;
        dragon_status sa = dragon_collide_first_ex(&m, 0, 450, 1e-9, &all, &a);
        BOOST_REQUIRE_EQUAL(dragon_collide_first_ex(&m, 0, 450, 1e-9, &def, &b), sa);
        BOOST_CHECK(std::isnan(def.front_from));
        BOOST_CHECK_EQUAL(def.steps, all.steps);
        BOOST_CHECK_EQUAL(def.steps_hash, all.steps_hash);
        BOOST_CHECK_EQUAL(a.t_hi, b.t_hi);
        BOOST_CHECK_EQUAL(a.k, b.k);
        BOOST_CHECK_EQUAL(a.m, b.m);
        if (variant == 1) BOOST_CHECK_GT(std::min(b.k, b.m), 1); // the wide bench's pair, behind the front
    }
}

// The premise of the time shift: with benches 1..N-1 alike, pair (k, k + m) at time
// t is where pair (k - 1, k - 1 + m) was at the time tau when handle k - 1 had
// handle k's angle now (their margins agree to rounding); with one bench wider, the
// same replay does not hold.
namespace {
double pair_margin(const dragon_model_t &m, double t, int i, int j)
{
    State st(m.benches);
    BOOST_REQUIRE_EQUAL(dragon_state_at_time(&m, t, st.s), DRAGON_OK);
    dragon_rect_t a, b;
    dragon_bench_rect(&m, st.s, i, &a);
    dragon_bench_rect(&m, st.s, j, &b);
    return dragon_rect_margin(&a, &b, nullptr);
}
double handle_angle(const dragon_model_t &m, double t, int k)
{
    State st(m.benches);
    BOOST_REQUIRE_EQUAL(dragon_state_at_time(&m, t, st.s), DRAGON_OK);
    return st.s->theta[k];
}
// the time at which handle k had angle th (angles fall with time here), by bisection
double time_of_angle(const dragon_model_t &m, int k, double th, double lo, double hi)
{
    for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
        double mid = 0.5 * (lo + hi);
        (handle_angle(m, mid, k) > th ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
} // namespace

BOOST_AUTO_TEST_CASE(alike_benches_replay_the_pairs_ahead_of_them)
{
    dragon_model_t m = dragon_model_default();
    int checked = 0;
    for (double t : {50.0, 200.0, 380.0})
        for (int k : {2, 9, 40}) {
            for (int mm : {2, 13, 17}) {
                double th = handle_angle(m, t, k);
                double tau = time_of_angle(m, k - 1, th, t - 20, t);
                BOOST_TEST_INFO("t " << t << " pair " << k << ", " << k + mm << " tau " << tau);
                BOOST_CHECK_LT(tau, t);
                BOOST_CHECK_SMALL(pair_margin(m, t, k, k + mm) - pair_margin(m, tau, k - 1, k - 1 + mm), 1e-9);
                ++checked;
            }
        }
    BOOST_CHECK_EQUAL(checked, 27);
    // one wider bench (bench 20) breaks it for the pairs it is in
    std::vector<double> wid(m.benches, m.width);
    wid[20] = 0.4;
    m.widths = wid.data();
    double th = handle_angle(m, 200.0, 8);
    double tau = time_of_angle(m, 7, th, 180.0, 200.0);
    BOOST_CHECK_GT(std::fabs(pair_margin(m, 200.0, 8, 21) - pair_margin(m, tau, 7, 20)), 1e-3);
}
