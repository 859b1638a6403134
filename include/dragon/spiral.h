/* dragon/spiral.h - the Archimedean spiral rho = b theta, its closed-form arc
 * length and the head's motion along it. */
#ifndef DRAGON_SPIRAL_H
#define DRAGON_SPIRAL_H
#include "status.h"
#include "model.h"
#ifdef __cplusplus
extern "C" {
#endif

/** P(theta) = b theta (cos theta, sin theta). */
void dragon_spiral_point(double b, double theta, double xy[2]);
/** dP/dtheta = b (cos - theta sin, sin + theta cos); |dP/dtheta| = b sqrt(1 + theta^2). */
void dragon_spiral_dpoint(double b, double theta, double dxy[2]);

/**
 * Arc length from the centre, S(theta) = b/2 (theta sqrt(1+theta^2) + asinh theta),
 * theta >= 0. Relative error a few ulp (every term is positive: no cancellation).
 */
double dragon_spiral_arclength(double b, double theta);

/**
 * Inverse of S: theta >= 0 with S(theta) = s, by Newton's method on the convex
 * increasing S started above the root (so iterates decrease monotonically),
 * safeguarded by the bracket [0, sqrt(2 s / b) + 1], until a step is below 4 ulp. On success
 * |S(theta) - s| <= 64 eps s (the evaluation noise of S) (returned in @p residual if non-NULL).
 * Returns DRAGON_E_INVAL for s < 0, NaN or b <= 0; DRAGON_E_NOCONV if 100
 * iterations do not settle (then *theta holds the last iterate).
 */
dragon_status dragon_spiral_theta_of_arclength(double b, double s, double *theta, double *residual);

/**
 * Head (handle 0) at time @p t (any sign): theta with S(theta0) - S(theta) = v t,
 * theta0 = 2 pi start_turn, and dtheta/dt = -v / (b sqrt(1+theta^2)).
 * DRAGON_E_DOMAIN if the head would be past the centre (v t > S(theta0)).
 */
dragon_status dragon_head_theta(const dragon_model_t *m, double t, double *theta, double *thetadot);

/** The instant the head reaches radius @p R on the way in (DRAGON_E_DOMAIN if R >= start radius... or R < 0). */
dragon_status dragon_head_time_at_radius(const dragon_model_t *m, double R, double *t);

#ifdef __cplusplus
}
#endif
#endif
