// Bench rectangles and the signed margin, against brute force.
#define BOOST_TEST_MODULE geom
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <algorithm>
#include <random>
#include <vector>
#include <dragon.h>

namespace {
double seg_seg(const double *a, const double *b, const double *c, const double *d)
{
    // distance between segments by minimising over a fine parameter grid, then refining
    auto pd = [](const double *p, const double *q, const double *r) {
        double ex = r[0] - q[0], ey = r[1] - q[1];
        double s = ((p[0] - q[0]) * ex + (p[1] - q[1]) * ey) / (ex * ex + ey * ey);
        s = std::fmin(1, std::fmax(0, s));
        return std::hypot(p[0] - q[0] - s * ex, p[1] - q[1] - s * ey);
    };
    // two segments that do not cross: distance attained at an endpoint
    return std::fmin(std::fmin(pd(a, c, d), pd(b, c, d)), std::fmin(pd(c, a, b), pd(d, a, b)));
}
bool segs_cross(const double *a, const double *b, const double *c, const double *d)
{
    auto o = [](const double *p, const double *q, const double *r) {
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    };
    return o(a, b, c) * o(a, b, d) < 0 && o(c, d, a) * o(c, d, b) < 0;
}
bool inside(const dragon_rect_t &r, const double *p)
{
    for (int e = 0; e < 4; ++e) {
        const double *a = r.c[e], *b = r.c[(e + 1) & 3];
        if ((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) < 0) return false;
    }
    return true;
}
// Brute force: overlap by containment/crossing; separation by segment distances;
// penetration by the support-function overlap minimised over 20000 directions.
double brute_margin(const dragon_rect_t &A, const dragon_rect_t &B)
{
    bool overlap = false;
    for (int i = 0; i < 4; ++i) overlap = overlap || inside(A, B.c[i]) || inside(B, A.c[i]);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) overlap = overlap || segs_cross(A.c[i], A.c[(i + 1) & 3], B.c[j], B.c[(j + 1) & 3]);
    if (!overlap) {
        double best = INFINITY;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) best = std::fmin(best, seg_seg(A.c[i], A.c[(i + 1) & 3], B.c[j], B.c[(j + 1) & 3]));
        return best;
    }
    auto overlap_along = [&](double a) {
        double ux = std::cos(a), uy = std::sin(a);
        double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
        for (int i = 0; i < 4; ++i) {
            double pa = A.c[i][0] * ux + A.c[i][1] * uy, pb = B.c[i][0] * ux + B.c[i][1] * uy;
            amin = std::fmin(amin, pa); amax = std::fmax(amax, pa);
            bmin = std::fmin(bmin, pb); bmax = std::fmax(bmax, pb);
        }
        return std::fmin(amax - bmin, bmax - amin);
    };
    // coarse scan of directions, then a ternary search around the best few samples
    // (the overlap has a V-shaped minimum, so sampling alone errs by ~ L * step)
    const int K = 4000;
    std::vector<std::pair<double, double>> samples;
    for (int k = 0; k < K; ++k) samples.push_back({overlap_along(M_PI * k / K), M_PI * k / K});
    std::sort(samples.begin(), samples.end());
    double best = INFINITY;
    for (int s = 0; s < 6; ++s) {
        double lo = samples[s].second - M_PI / K, hi = samples[s].second + M_PI / K;
        for (int it = 0; it < 200; ++it) {
            double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
            if (overlap_along(m1) < overlap_along(m2)) hi = m2; else lo = m1;
        }
        best = std::fmin(best, std::fmin(samples[s].first, overlap_along(0.5 * (lo + hi))));
    }
    return -best;
}
dragon_rect_t rect(double cx, double cy, double ang, double len, double wid)
{
    double ux = std::cos(ang), uy = std::sin(ang);
    dragon_rect_t r;
    dragon_rect_from_handles(cx - 0.5 * len * ux, cy - 0.5 * len * uy, cx + 0.5 * len * ux, cy + 0.5 * len * uy, 0.0,
                             0.5 * wid, &r);
    return r;
}
}

BOOST_AUTO_TEST_CASE(rect_construction)
{
    dragon_model_t m = dragon_model_default();
    dragon_rect_t r;
    dragon_rect_from_handles(0, 0, 2.86, 0, m.handle_inset, 0.15, &r);
    // front handle at x = 0, rear at x = 2.86: the bench spans [-0.275, 3.135] x [-0.15, 0.15]
    double xs[4], ys[4];
    for (int i = 0; i < 4; ++i) { xs[i] = r.c[i][0]; ys[i] = r.c[i][1]; }
    BOOST_CHECK_CLOSE(xs[DRAGON_FR], -0.275, 1e-12);
    BOOST_CHECK_CLOSE(xs[DRAGON_RL], 3.135, 1e-12);
    // travel is toward -x: the left side is -y
    BOOST_CHECK_CLOSE(ys[DRAGON_FL], -0.15, 1e-12);
    BOOST_CHECK_CLOSE(ys[DRAGON_FR], 0.15, 1e-12);
    // counter-clockwise
    double area = 0;
    for (int i = 0; i < 4; ++i) area += xs[i] * ys[(i + 1) & 3] - xs[(i + 1) & 3] * ys[i];
    BOOST_CHECK_CLOSE(area / 2, 3.41 * 0.3, 1e-10);
}

BOOST_AUTO_TEST_CASE(margin_matches_brute_force_on_random_pairs)
{
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> pos(-2.5, 2.5), ang(0, 2 * M_PI), len(0.5, 3.5), wid(0.1, 0.6);
    int sep = 0, ovl = 0;
    for (int i = 0; i < 3000; ++i) {
        dragon_rect_t a = rect(0, 0, ang(rng), len(rng), wid(rng)), b = rect(pos(rng), pos(rng), ang(rng), len(rng), wid(rng));
        double m = dragon_rect_margin(&a, &b, nullptr), bf = brute_margin(a, b);
        BOOST_TEST_INFO("pair " << i << " margin " << m << " brute " << bf);
        if (bf > 0) { ++sep; BOOST_CHECK_SMALL(m - bf, 1e-12); }
        else { ++ovl; BOOST_CHECK_LE(m, 0.0); BOOST_CHECK_SMALL(m - bf, 1e-10); BOOST_CHECK_GE(m, bf - 1e-12); }
        // symmetric
        BOOST_CHECK_SMALL(m - dragon_rect_margin(&b, &a, nullptr), 1e-12);
    }
    BOOST_CHECK_GT(sep, 300);
    BOOST_CHECK_GT(ovl, 300);
}

BOOST_AUTO_TEST_CASE(margin_table_of_special_cases)
{
    dragon_rect_t a = rect(0, 0, 0, 2, 1);
    struct Case { const char *what; dragon_rect_t b; double margin; } cases[] = {
        {"shared edge", rect(2, 0, 0, 2, 1), 0.0},
        {"corner on corner", rect(2, 1, 0, 2, 1), 0.0},
        {"separated by 0.5 along x", rect(2.5, 0, 0, 2, 1), 0.5},
        {"separated diagonally", rect(2 + 3e-1, 1 + 4e-1, 0, 2, 1), 0.5},
        {"overlap 0.25 along y", rect(0, 0.75, 0, 2, 1), -0.25},
        {"contained", rect(0, 0, 0, 1, 0.2), -0.6},
        {"identical", rect(0, 0, 0, 2, 1), -1.0},
        {"rotated corner touches edge", rect(1 + std::sqrt(0.5) * 0.5, 0, M_PI / 4, 0.5, 0.5), 0.0},
    };
    for (auto &c : cases) {
        BOOST_TEST_INFO(c.what);
        BOOST_CHECK_SMALL(dragon_rect_margin(&a, &c.b, nullptr) - c.margin, 1e-12);
    }
}

BOOST_AUTO_TEST_CASE(contact_names_the_corner_and_edge)
{
    // b's rear-left... a is the bench of handles (0,0)->(2,0) travelling toward -x;
    // a corner of b enters a's right side (+y side) from above.
    dragon_rect_t a, b;
    dragon_rect_from_handles(0, 0, 2, 0, 0, 0.5, &a);
    dragon_rect_from_handles(1, 0.5 + 0.01, 1, 2.5, 0, 0.5, &b);  // b vertical above a, gap 0.01
    dragon_contact_t c;
    double m = dragon_rect_margin(&a, &b, &c);
    BOOST_CHECK_CLOSE(m, 0.01, 1e-9);
    // a travels toward -x, so its right side is +y; b travels toward -y, its front
    // edge (y = 0.51) faces a, and its front-right corner is at x = 0.5.
    BOOST_CHECK_EQUAL(c.corner_of, 1);
    BOOST_CHECK_EQUAL(c.corner, DRAGON_FR);
    BOOST_CHECK_EQUAL(c.edge, DRAGON_EDGE_RIGHT);
    BOOST_CHECK_EQUAL(std::string(dragon_corner_name(DRAGON_FR)), "front-right");
    BOOST_CHECK_EQUAL(std::string(dragon_edge_name(DRAGON_EDGE_RIGHT)), "right");
    BOOST_CHECK_EQUAL(std::string(dragon_corner_name(9)), "?");
}
