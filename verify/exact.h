// exact.h - exact geometric decisions on rational stand-ins of two rectangles,
// with each corner's enclosure radius as the error budget (CGAL, exact rationals).
// The only header of the verifier that stands in front of CGAL: exact.cpp is the
// one translation unit that includes CGAL.
#ifndef DRAGON_VERIFY_EXACT_H
#define DRAGON_VERIFY_EXACT_H
#include <arb.h>
#include <memory>
#include <string>

namespace dv {

enum class Geo { DISJOINT, OVERLAP, UNKNOWN };

struct GeoResult {
    Geo verdict = Geo::UNKNOWN;
    double clearance = 0;   ///< proven margin beyond the radii (m, rounded down), for messages
    std::string how;        ///< one sentence: which line separates, or which point is inside both
    std::string cert_json;  ///< the witness: rational corners, radii, line or point
    bool long_point = false; ///< OVERLAP by an interior point that is not a pair of doubles (a long rational)
};

/// Decide two closed rectangles whose true corners (counter-clockwise) lie in the
/// balls (ax[i], ay[i]) and (bx[i], by[i]).
///  DISJOINT: a rational line has every stand-in corner of A strictly on one side
///   and of B on the other, each at exact distance > its corner radius; the true
///   corners are within the radius, so the true (convex) rectangles are apart.
///  OVERLAP: a rational point q lies inside both stand-ins, its foot on every edge
///   within the edge, at exact distance > 2 r from every edge line, with r <= L/4
///   for every edge length L. Then q is inside each true rectangle: moving the
///   corners by <= r turns an edge line by an angle delta with sin(delta) <= 2r/L
///   <= 1/2 and shifts it by <= r at q's foot, so q's distance to the true line is
///   >= h cos(delta) - r >= (sqrt(3)/2) h - r > 0. With r = 0 (exact corners), q on
///   the boundary suffices: the rectangles are closed.
///  UNKNOWN otherwise (too close to decide at this precision).
GeoResult exact_decide(arb_srcptr const ax[4], arb_srcptr const ay[4], arb_srcptr const bx[4],
                       arb_srcptr const by[4]);

/// The same decision with each rectangle's rational stand-in prepared once (for
/// deciding one rectangle against many); want_cert = false skips the witness text.
struct PreparedRect {
    struct Impl;
    std::shared_ptr<Impl> impl;
};
PreparedRect exact_prepare(arb_srcptr const x[4], arb_srcptr const y[4]);
GeoResult exact_decide_prepared(const PreparedRect &a, const PreparedRect &b, bool want_cert);

/// The versions of the exact and ball arithmetic this verifier was built with
/// (CGAL, GMP, MPFR, FLINT, Arb), one per line: a verdict is reproducible with the same stack.
std::string exact_library_versions();

}  // namespace dv
#endif
