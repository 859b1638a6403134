/* dragon/view.h - one self-contained HTML page to explore the troupe's motion in a
 * browser (no network, no external script or font): a time slider, play and frame
 * steps, pan and zoom, every bench hoverable (its handles' speeds, its smallest
 * margin and nearest bench), overlapping pairs in dragon draw's warning red, the
 * solver's first collision and the pitch question's event on the timeline
 * (labelled as the solver's), and dragon-verify certificates at their instants.
 *
 * The motion is embedded: handles quantised to q = 1e-4 m (or coarser when a
 * frame moves a handle by more than 3 m), the first frame absolute (int32), every
 * later one as int16 differences, speeds as uint16 (all base64); the page for
 * 0..420 s at 10 frames per second is about 8 MB. Overlapping pairs and the
 * smallest margin of each frame come from the double solver (dragon_rect_margin
 * over every non-adjacent pair that a bounding-circle test cannot rule out): they
 * are pictures, not proofs. */
#ifndef DRAGON_VIEW_H
#define DRAGON_VIEW_H
#include <stddef.h>
#include "status.h"
#include "model.h"
#include "uturn.h"
#include "draw.h"
#ifdef __cplusplus
extern "C" {
#endif

typedef struct dragon_view_opts_t {
    double t0, t1, fps;          /**< frames at t0, t0 + 1/fps, ... <= t1 (at most 20000) */
    const dragon_cert_t *certs;  /**< certificates to put on the timeline (may be NULL) */
    int n_certs;
    const char *title;           /**< shown in the page's title (may be NULL) */
} dragon_view_opts_t;

/**
 * Write the page to @p path (dragon/output.h's rules). @p u: the U-turn path, or
 * NULL for the spiral in. Frames stop early, with the last reachable instant,
 * when the troupe leaves the model (the head past the centre). Returns
 * DRAGON_E_INVAL for bad options (with @p why), DRAGON_E_IO when the file cannot
 * be written, DRAGON_E_NOMEM.
 */
dragon_status dragon_view_write(const char *path, const dragon_model_t *m, const dragon_uturn_t *u,
                                const dragon_view_opts_t *o, char *why, size_t len);

#ifdef __cplusplus
}
#endif
#endif
