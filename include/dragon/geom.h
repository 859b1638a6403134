/* dragon/geom.h - bench rectangles and the signed margin between two of them. */
#ifndef DRAGON_GEOM_H
#define DRAGON_GEOM_H
#include "status.h"
#include "model.h"
#include "chain.h"
#ifdef __cplusplus
extern "C" {
#endif

/** Corner order (counter-clockwise): front-right, front-left, rear-left, rear-right.
 *  Edge i joins corner i to corner i+1: front, left, rear, right. "Front" is the
 *  end at the bench's front handle (toward the head); left/right as seen facing
 *  the direction of travel. */
enum { DRAGON_FR = 0, DRAGON_FL = 1, DRAGON_RL = 2, DRAGON_RR = 3 };
enum { DRAGON_EDGE_FRONT = 0, DRAGON_EDGE_LEFT = 1, DRAGON_EDGE_REAR = 2, DRAGON_EDGE_RIGHT = 3 };

typedef struct dragon_rect_t { double c[4][2]; } dragon_rect_t;

/** Which corner of which rectangle is nearest which edge of the other. */
typedef struct dragon_contact_t {
    int corner_of;   /**< 0: the corner is on the first rectangle, 1: on the second */
    int corner;      /**< DRAGON_FR .. DRAGON_RR */
    int edge;        /**< DRAGON_EDGE_* of the other rectangle */
} dragon_contact_t;

const char *dragon_corner_name(int corner);
const char *dragon_edge_name(int edge);

/**
 * Closed rectangle of bench @p k with front handle F = P_k, rear B = P_{k+1},
 * u = (B-F)/|B-F|: from F - inset u to B + inset u along u, +-width/2 along n.
 */
void dragon_bench_rect(const dragon_model_t *m, const dragon_state_t *st, int k, dragon_rect_t *r);

/** Rectangle from its two handles directly (same construction). */
void dragon_rect_from_handles(double fx, double fy, double bx, double by,
                              double inset, double halfwidth, dragon_rect_t *r);

/**
 * Signed margin between two convex quadrilaterals (CCW corners): when they are
 * disjoint, the Euclidean distance between them (min over corner-to-edge
 * distances, exact for convex polygons); otherwise minus the penetration depth
 * (the least overlap over the four edge normals, which for two convex polygons
 * is the smallest translation that separates them). Zero when they touch.
 * Computed in doubles: absolute error a few ulp of the coordinates (~1e-14 m
 * for |xy| ~ 10). @p contact (may be NULL) receives the feature pair.
 */
double dragon_rect_margin(const dragon_rect_t *a, const dragon_rect_t *b, dragon_contact_t *contact);

#ifdef __cplusplus
}
#endif
#endif
