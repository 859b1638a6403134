// path.h - any path as balls: lines, circular arcs and Archimedean spirals (the
// solver's include/dragon/path.h), each piece by its closed form, every quantity
// an enclosure of the true value for the exact decimals the path was built from.
// Two builders: the model's own path from a case file's texts, and the U-turn from
// its pitch, radius and ratio (four pieces: spiral in, two arcs, spiral out; the
// spirals open-ended). Nothing here trusts a double: doubles are hints and the
// outward-rounded lookup of which pieces a ball of arc lengths can meet.
#ifndef DRAGON_VERIFY_PATH_H
#define DRAGON_VERIFY_PATH_H
#include <arb.h>
#include <string>
#include <vector>
#include "ball.h"

namespace dv {

/// One piece, by kind (the solver's dragon_piece_kind):
///  - line: X(s) = P0 + (s - s0) T0, T = T0, curvature 0;
///  - arc: phi = sg (s - s0) / r, X(s) = C + Rot(phi) e, T = Rot(phi) T0, curvature sg / r
///    (e = P0 - C, the start's radial vector; no angle is taken, so no branch cut);
///  - spiral: theta(s) with S(theta) = S_min + dir (s - s_min) (S the arc length of
///    rho = b theta from theta = 0), raw(theta) = mirror b theta (cos, sin),
///    X = Rot(rot) raw + off, T = dir mirror Rot(rot) P'(theta) / |P'|, curvature
///    dir kappa(theta) (a point reflection and a rotation keep the turning sense).
/// Its arc lengths [s0, s1]; open0 / open1: unbounded there (the U-turn's spirals).
struct BallPiece {
    dragon_piece_kind kind = DRAGON_LINE;
    bool open0 = false, open1 = false;
    Ball s0, s1;
    double lo = 0, hi = 0;  ///< s0 rounded down, s1 rounded up (-inf / +inf when open): lookup only
    Ball P0[2], T0[2];      ///< line, arc: the start point and unit tangent
    Ball C[2], e[2], r;     ///< arc: centre, start radial vector, radius
    int sg = 1;             ///< arc: +1 left (counter-clockwise), -1 right
    Ball b, S_min, s_min;   ///< spiral: pitch / 2 pi; S and s at the smaller theta end
    Ball th_lo, th_hi;      ///< spiral: its theta range (th_hi unused when the piece is open there)
    bool th_hi_open = false;
    int dir = -1;           ///< spiral: +1 theta grows with s (outward), -1 inward
    int mirror = 1;         ///< spiral: -1 for the point reflection through the origin
    Ball rot[2], off[2];    ///< spiral: the rigid move (cos, sin; translation), (1, 0), (0, 0) unless snapped
    double bd = 0;          ///< spiral: b as a double, for hints
};

/// The path as balls.
struct BallPath {
    slong prec = 128;
    Ball pi;
    std::vector<BallPiece> pc;
    bool open_lo = false, open_hi = false;  ///< without them the path is [0, s_end]
    Ball s_end;
    dragon_path_t dpath{};                  ///< the same path in doubles, for hints (a view of dbl's or own pieces)
    std::vector<dragon_piece_t> dpieces;    ///< dpath's pieces when the path is its own
    // the U-turn's own quantities (set by ball_path_init only)
    bool uturn = false;
    Ball b, R, ratio, theta_a, s_a;
    Ball A[2], T[2], N[2], C1[2], C2[2];
    Ball r1, r2, alpha, len1, len2, length, phi1, phi2;
    dragon_uturn_t dbl;  ///< the same U-turn in doubles, for hints
    BallPath() = default;
    BallPath(const BallPath &) = delete;  // dpath points into this object
    BallPath &operator=(const BallPath &) = delete;
};

/// The U-turn of the given pitch, radius and ratio (exact decimal texts).
bool ball_path_init(BallPath &p, const char *pitch, const char *radius, const char *ratio, slong prec, std::string &why);

/// The model's path of a case (its pieces' exact texts, start, heading): each piece
/// continues the end point and tangent before it exactly, a later spiral moved
/// rigidly onto them (the rotation taking its own start tangent to the end tangent,
/// then the translation) -- the solver's definition, in balls.
bool ball_path_from_case(BallPath &p, const dragon_case_t &c, slong prec, std::string &why);

/// A point set of the path: position, unit tangent and signed curvature, each a
/// ball containing the values at every arc length of the ball it came from; theta
/// is the spiral angle when the whole ball lies on one spiral piece (else indeterminate).
struct PathPt {
    Ball x, y, tx, ty, kap, theta;
    int piece = -1;  ///< the piece when there is just one, else -1
};

/// The point set over a ball of arc lengths: false (with why) when the ball is not
/// proven inside the path, or a piece cannot be evaluated.
bool path_eval(const BallPath &p, const arb_t s, PathPt &out, std::string &why);

namespace detail {
/// A spiral piece's point set at angle ball th (piece index j, for PathPt::piece).
void spiral_pt(const BallPiece &q, int j, const arb_t th, PathPt &o, slong prec);
/// s on a spiral piece from theta: s = s_min + dir (S(theta) - S_min).
void spiral_s_of_theta(const BallPiece &q, const arb_t th, arb_t s, slong prec);
/// dtheta/ds = dir / (b sqrt(1 + theta^2)) at the angle ball th.
void spiral_dtheta_ds(const BallPiece &q, const arb_t th, arb_t out, slong prec);
/// hull into acc (first: set)
void hull(arb_t acc, const arb_t x, bool first, slong prec);
}  // namespace detail

}  // namespace dv
#endif
