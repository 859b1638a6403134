// exact.cpp - the verifier's one CGAL translation unit (see exact.h).
#include "exact.h"
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <gmpxx.h>
#include <flint/fmpz.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

namespace dv {
namespace {

// Exact rationals (GMP mpq) behind CGAL's lazy filtered kernel: comparisons and
// orientations are first tried with interval arithmetic and fall back to the
// exact rationals whenever the intervals cannot decide, so every answer is exact.
typedef CGAL::Exact_predicates_exact_constructions_kernel K;
typedef K::FT Q;
typedef K::Point_2 P2;
typedef K::Line_2 L2;

// An arf (binary floating point) is a rational: m 2^e, converted exactly.
Q arf_to_q(const arf_t a)
{
    fmpz_t man, ex;
    fmpz_init(man);
    fmpz_init(ex);
    arf_get_fmpz_2exp(man, ex, a);
    mpz_t zm;
    mpz_init(zm);
    fmpz_get_mpz(zm, man);
    slong e = fmpz_get_si(ex);
    mpq_t q;
    mpq_init(q);
    mpq_set_z(q, zm);
    if (e > 0) mpq_mul_2exp(q, q, (mp_bitcnt_t)e);
    else if (e < 0) mpq_div_2exp(q, q, (mp_bitcnt_t)(-e));
    Q r{mpq_class(q)};
    mpq_clear(q);
    mpz_clear(zm);
    fmpz_clear(man);
    fmpz_clear(ex);
    return r;
}

Q mag_to_q(const mag_t m)
{
    arf_t a;
    arf_init(a);
    arf_set_mag(a, m);  // exact: a mag is a (short) binary float
    Q r = arf_to_q(a);
    arf_clear(a);
    return r;
}

std::string qstr(const Q &q)
{
    mpq_class e(CGAL::exact(q));
    std::ostringstream o;
    o << e.get_num() << "/" << e.get_den();
    return o.str();
}

struct Rect {
    P2 c[4];
    Q r;  // every true corner is within r of its stand-in (r = rad x + rad y >= euclidean)
    double d[4][2];
    bool finite = true;  // false: some ball is not finite (its rational stand-in would be 0): decide nothing
};

Rect make_rect(arb_srcptr const x[4], arb_srcptr const y[4])
{
    Rect R;
    R.r = Q(0);
    for (int i = 0; i < 4; ++i) {
        if (!arb_is_finite(x[i]) || !arb_is_finite(y[i])) R.finite = false;
        R.c[i] = P2(arf_to_q(arb_midref(x[i])), arf_to_q(arb_midref(y[i])));
        Q ri = mag_to_q(arb_radref(x[i])) + mag_to_q(arb_radref(y[i]));
        if (ri > R.r) R.r = ri;
        R.d[i][0] = arf_get_d(arb_midref(x[i]), ARF_RND_NEAR);
        R.d[i][1] = arf_get_d(arb_midref(y[i]), ARF_RND_NEAR);
    }
    return R;
}

std::string rect_json(const Rect &R)
{
    std::ostringstream o;
    o << "{\"corners\":[";
    for (int i = 0; i < 4; ++i)
        o << (i ? "," : "") << "[\"" << qstr(R.c[i].x()) << "\",\"" << qstr(R.c[i].y()) << "\"]";
    o << "],\"radius\":\"" << qstr(R.r) << "\"}";
    return o.str();
}

double q_to_d(const Q &q) { return CGAL::to_double(q); }

// Separating line along an edge normal of P: P on the negative side, S on the positive.
bool try_separate(const Rect &P, const Rect &S, int e, L2 &line, double &clear)
{
    const P2 &a = P.c[e], &b = P.c[(e + 1) & 3];
    Q nx = b.y() - a.y(), ny = a.x() - b.x();  // outward normal of a CCW polygon
    if (nx == 0 && ny == 0) return false;
    Q maxP, minS;
    for (int i = 0; i < 4; ++i) {
        Q s = nx * P.c[i].x() + ny * P.c[i].y();
        if (i == 0 || s > maxP) maxP = s;
        Q t = nx * S.c[i].x() + ny * S.c[i].y();
        if (i == 0 || t < minS) minS = t;
    }
    if (!(minS > maxP)) return false;
    Q c = (maxP + minS) / 2;
    line = L2(nx, ny, -c);
    double best = INFINITY;
    for (int i = 0; i < 4; ++i) {
        if (line.oriented_side(P.c[i]) != CGAL::ON_NEGATIVE_SIDE) return false;
        if (line.oriented_side(S.c[i]) != CGAL::ON_POSITIVE_SIDE) return false;
        Q dp = CGAL::squared_distance(P.c[i], line), ds = CGAL::squared_distance(S.c[i], line);
        if (!(dp > P.r * P.r) || !(ds > S.r * S.r)) return false;
        best = std::min(best, std::min(std::sqrt(q_to_d(dp)) - q_to_d(P.r), std::sqrt(q_to_d(ds)) - q_to_d(S.r)));
    }
    clear = best;
    return true;
}

// q inside stand-in R with the budget of exact.h
bool inside_with_budget(const Rect &R, const P2 &q, double &clear)
{
    double best = INFINITY;
    Q r4 = R.r * R.r * 4;
    for (int e = 0; e < 4; ++e) {
        const P2 &a = R.c[e], &b = R.c[(e + 1) & 3];
        if (a == b) return false;
        L2 l(a, b);  // CCW: interior on the left = positive side
        CGAL::Oriented_side side = l.oriented_side(q);
        Q d2 = CGAL::squared_distance(q, l);
        Q ex = b.x() - a.x(), ey = b.y() - a.y();
        Q len2 = ex * ex + ey * ey;
        Q lam = ((q.x() - a.x()) * ex + (q.y() - a.y()) * ey) / len2;
        if (lam < 0 || lam > 1) return false;
        if (R.r == 0) {
            if (side == CGAL::ON_NEGATIVE_SIDE) return false;
        } else {
            if (side != CGAL::ON_POSITIVE_SIDE || !(d2 > r4)) return false;
            if (!(len2 >= R.r * R.r * 16)) return false;  // r <= L/4
        }
        best = std::min(best, std::sqrt(q_to_d(d2)) - 2 * q_to_d(R.r));
    }
    clear = best;
    return true;
}

// Candidate interior point: centroid of the intersection of the double stand-ins
// (Sutherland-Hodgman); only a guess, checked exactly afterwards.
bool candidate_point(const Rect &A, const Rect &B, double out[2])
{
    std::vector<std::array<double, 2>> poly;
    for (int i = 0; i < 4; ++i) poly.push_back({A.d[i][0], A.d[i][1]});
    for (int e = 0; e < 4 && !poly.empty(); ++e) {
        const double *a = B.d[e], *b = B.d[(e + 1) & 3];
        auto side = [&](const std::array<double, 2> &p) {
            return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
        };
        std::vector<std::array<double, 2>> out2;
        for (size_t i = 0; i < poly.size(); ++i) {
            auto &p = poly[i], &q = poly[(i + 1) % poly.size()];
            double sp = side(p), sq = side(q);
            if (sp >= 0) out2.push_back(p);
            if ((sp >= 0) != (sq >= 0)) {
                double t = sp / (sp - sq);
                out2.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
            }
        }
        poly.swap(out2);
    }
    if (poly.empty()) return false;
    out[0] = out[1] = 0;
    for (auto &p : poly) { out[0] += p[0]; out[1] += p[1]; }
    out[0] /= (double)poly.size();
    out[1] /= (double)poly.size();
    return true;
}

// The same candidate from the exact stand-ins (rational Sutherland-Hodgman): where
// the overlap is a sliver a few ulp wide -- just after a contact -- the doubles'
// centroid can fall outside it, while the exact intersection's vertex centroid
// lies inside it whenever it has an interior. Still only a guess, checked exactly.
bool candidate_point_exact(const Rect &A, const Rect &B, P2 &out)
{
    std::vector<P2> poly(A.c, A.c + 4);
    for (int e = 0; e < 4 && !poly.empty(); ++e) {
        const P2 &a = B.c[e], &b = B.c[(e + 1) & 3];
        auto side = [&](const P2 &p) { return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x()); };
        std::vector<P2> out2;
        for (size_t i = 0; i < poly.size(); ++i) {
            const P2 &p = poly[i], &q = poly[(i + 1) % poly.size()];
            Q sp = side(p), sq = side(q);
            if (!(sp < 0)) out2.push_back(p);
            if ((sp < 0) != (sq < 0) && sp != sq) {
                Q t = sp / (sp - sq);
                out2.push_back(P2(p.x() + t * (q.x() - p.x()), p.y() + t * (q.y() - p.y())));
            }
        }
        poly.swap(out2);
    }
    if (poly.size() < 3) return false;
    Q sx = 0, sy = 0;
    for (const P2 &p : poly) { sx += p.x(); sy += p.y(); }
    out = P2(sx / (int)poly.size(), sy / (int)poly.size());
    return true;
}

GeoResult decide_rects(const Rect &A, const Rect &B, bool want_cert)
{
    GeoResult g;
    if (!A.finite || !B.finite) {
        // arf_get_fmpz_2exp gives 0 for NaN and infinity: such a stand-in would be a
        // point at the origin with no error budget
        g.how = "a corner enclosure is not finite";
        return g;
    }
    L2 line;
    double clear;
    // try the edge normals in the order of their separation in doubles (a guess:
    // the exact test below decides)
    std::array<std::pair<double, int>, 8> order;
    for (int who = 0; who < 2; ++who)
        for (int e = 0; e < 4; ++e) {
            const Rect &P = who == 0 ? A : B, &S = who == 0 ? B : A;
            const double *a = P.d[e], *b = P.d[(e + 1) & 3];
            double nx = b[1] - a[1], ny = a[0] - b[0];
            double mp = -INFINITY, ms = INFINITY;
            for (int i = 0; i < 4; ++i) {
                mp = std::max(mp, nx * P.d[i][0] + ny * P.d[i][1]);
                ms = std::min(ms, nx * S.d[i][0] + ny * S.d[i][1]);
            }
            double L = std::hypot(nx, ny);
            order[4 * who + e] = {L > 0 ? (ms - mp) / L : -INFINITY, 4 * who + e};
        }
    std::sort(order.begin(), order.end(), [](const std::pair<double, int> &x, const std::pair<double, int> &y) { return x.first > y.first; });
    for (auto &oe : order) {
        int who = oe.second / 4, e = oe.second % 4;
        // The estimate is within ~1e-15 m of the stand-ins' exact separation along
        // that normal; below -1e-9 m the exact test cannot succeed on it (nor on
        // any later one: sorted), so the rational arithmetic is skipped. Skipping
        // can only lose a DISJOINT, never make one.
        if (!(oe.first >= -1e-9)) break;
        {
            bool ok = who == 0 ? try_separate(A, B, e, line, clear) : try_separate(B, A, e, line, clear);
            if (!ok) continue;
            g.verdict = Geo::DISJOINT;
            g.clearance = clear;
            std::ostringstream h, j;
            h << "a line along the " << (e == 0 ? "front" : e == 1 ? "left" : e == 2 ? "rear" : "right")
              << " edge normal of bench " << (who == 0 ? "A" : "B") << " separates them with clearance >= "
              << clear << " m beyond the enclosure radii";
            g.how = h.str();
            if (!want_cert) return g;
            j << "{\"kind\":\"separating_line\",\"line\":{\"a\":\"" << qstr(line.a()) << "\",\"b\":\"" << qstr(line.b())
              << "\",\"c\":\"" << qstr(line.c()) << "\"},\"a_side\":\"" << (who == 0 ? "negative" : "positive")
              << "\",\"A\":" << rect_json(A) << ",\"B\":" << rect_json(B) << "}";
            g.cert_json = j.str();
            return g;
        }
    }
    double qd[2];
    // the doubles' centroid; else the exact centroid rounded to doubles (short
    // rationals for the certificate); else the exact centroid itself. The exact ones
    // only when the doubles see an overlap deeper than the budget needs (an interior
    // point must clear twice the radii from every edge): the rational clipping costs,
    // and where it cannot succeed it is skipped (only an OVERLAP could be lost, never made)
    const double depth = -order[0].first, need = 2.0 * std::max(q_to_d(A.r), q_to_d(B.r));
    const bool try_exact = depth > need - 1e-14 * (1.0 + std::fabs(A.d[0][0]) + std::fabs(A.d[0][1]));
    P2 qx;
    for (int attempt = 0; attempt < 3; ++attempt) {
        P2 q;
        if (attempt == 0) {
            if (!candidate_point(A, B, qd)) continue;
            q = P2(Q(qd[0]), Q(qd[1]));  // a double is an exact rational
        } else {
            if (!try_exact || (attempt == 1 && !candidate_point_exact(A, B, qx))) break;
            qd[0] = q_to_d(qx.x());
            qd[1] = q_to_d(qx.y());
            q = attempt == 1 ? P2(Q(qd[0]), Q(qd[1])) : qx;
        }
        double ca, cb;
        if (inside_with_budget(A, q, ca) && inside_with_budget(B, q, cb)) {
            g.verdict = Geo::OVERLAP;
            g.long_point = attempt == 2;
            g.clearance = std::min(ca, cb);
            std::ostringstream h, j;
            h.precision(17);
            h << "the point (" << (attempt == 2 ? "~" : "") << qd[0] << ", " << qd[1] << ") lies inside both, at least " << std::min(ca, cb)
              << " m inside every edge beyond twice the enclosure radii";
            g.how = h.str();
            if (!want_cert) return g;
            j << "{\"kind\":\"interior_point\",\"point\":[\"" << qstr(q.x()) << "\",\"" << qstr(q.y())
              << "\"],\"A\":" << rect_json(A) << ",\"B\":" << rect_json(B) << "}";
            g.cert_json = j.str();
            return g;
        }
    }
    g.verdict = Geo::UNKNOWN;
    g.how = "neither a separating line nor a common interior point clears the enclosure radii";
    return g;
}

}  // namespace

struct PreparedRect::Impl {
    Rect r;
};

PreparedRect exact_prepare(arb_srcptr const x[4], arb_srcptr const y[4])
{
    PreparedRect p;
    p.impl = std::make_shared<PreparedRect::Impl>();
    p.impl->r = make_rect(x, y);
    return p;
}

GeoResult exact_decide_prepared(const PreparedRect &a, const PreparedRect &b, bool want_cert)
{
    return decide_rects(a.impl->r, b.impl->r, want_cert);
}

GeoResult exact_decide(arb_srcptr const ax[4], arb_srcptr const ay[4], arb_srcptr const bx[4], arb_srcptr const by[4])
{
    return decide_rects(make_rect(ax, ay), make_rect(bx, by), true);
}

}  // namespace dv

#include <CGAL/version.h>
#include <arb.h>
#include <mpfr.h>
namespace dv {
std::string exact_library_versions()
{
    std::ostringstream o;
    // compile-time versions, and at run time the libraries actually loaded
    o << "CGAL " << CGAL_VERSION_STR << "\nGMP " << gmp_version << " (built with " << __GNU_MP_VERSION << "."
      << __GNU_MP_VERSION_MINOR << "." << __GNU_MP_VERSION_PATCHLEVEL << ")\nMPFR " << mpfr_get_version() << " (built with "
      << MPFR_VERSION_STRING << ")\nFLINT " << flint_version << " (built with " << FLINT_VERSION << ")\nArb " << arb_version
      << " (built with " << __ARB_VERSION << "." << __ARB_VERSION_MINOR << "." << __ARB_VERSION_PATCHLEVEL << ")";
    return o.str();
}
}  // namespace dv
