/* dragon/draw.h - pictures with cairo: the troupe at an instant, and line plots.
 * The format is the one asked for (the format fields), else the file's extension:
 * .png, .svg or .pdf. Every file goes through dragon/output.h: a regular file is
 * written to a temporary and renamed, so no partial file is left behind; "-",
 * /dev/stdout, a device or a FIFO is written into directly (with no extension to
 * go by, the format must be given). */
#ifndef DRAGON_DRAW_H
#define DRAGON_DRAW_H
#include "status.h"
#include "model.h"
#include "uturn.h"
#ifdef __cplusplus
extern "C" {
#endif

/** The warning colour of colliding benches (pure red, drawn opaque, used for nothing else). */
#define DRAGON_DRAW_WARN_R 1.0
#define DRAGON_DRAW_WARN_G 0.0
#define DRAGON_DRAW_WARN_B 0.0

/** A picture's format; AUTO: by the file's extension. */
typedef enum dragon_format {
    DRAGON_FORMAT_AUTO = 0, DRAGON_FORMAT_PNG, DRAGON_FORMAT_SVG, DRAGON_FORMAT_PDF, DRAGON_FORMAT_HTML
} dragon_format;

/** The format a path's extension names (.png, .svg, .pdf, .html/.htm); AUTO for any other. */
dragon_format dragon_draw_format(const char *path);
/** "png", "svg", "pdf", "html" -> the format; AUTO for anything else (NULL included). */
dragon_format dragon_format_parse(const char *name);

typedef struct dragon_draw_opts_t {
    int width, height;     /**< pixels (PNG) or points (SVG, PDF); default 1000 x 1000 */
    int zoom;              /**< non-zero: frame the square centred at (zx, zy) of side zw metres */
    double zx, zy, zw;
    double circle;         /**< radius of the turning circle drawn (m); 0: none */
    int inset;             /**< non-zero: an inset zoomed on the first colliding pair */
    const char *caption;   /**< extra caption text, or NULL */
    dragon_format format;  /**< AUTO (default): by the extension of the path */
} dragon_draw_opts_t;

/** Defaults: 1000 x 1000, whole troupe, circle 4.5 m, inset on. */
dragon_draw_opts_t dragon_draw_opts_default(void);

/**
 * Draw the troupe at time @p t on the spiral (u == NULL) or the U-turn path @p u:
 * the path as a thin line, every bench as its true rectangle with its two
 * handles, the head in orange, the circle, axes in metres with ticks, a scale bar
 * and a caption (time, pitch, smallest margin). Every pair of non-adjacent
 * benches that overlaps (signed margin <= 0, all pairs tested) is filled in the
 * warning colour; *n_colliding (if non-NULL) receives how many pairs do.
 * DRAGON_E_INVAL when no format is given and the extension names none (or names
 * HTML), DRAGON_E_DOMAIN when the troupe does
 * not exist at t, DRAGON_E_IO when the file cannot be written.
 */
dragon_status dragon_draw_state(const char *path, const dragon_model_t *m, const dragon_uturn_t *u, double t,
                                const dragon_draw_opts_t *o, int *n_colliding);

/** A line plot: n points (x[i], y[i]); optional vertical markers at mark[0..n_mark-1]. */
typedef struct dragon_plot_t {
    const char *title, *xlabel, *ylabel;
    const double *x, *y;
    int n;
    const double *mark;
    int n_mark;
    int zero_line;   /**< draw y = 0 */
    int points;      /**< draw markers at the points as well */
    dragon_format format; /**< AUTO: by the extension of the path */
} dragon_plot_t;

/** Draw @p p into @p path (1000 x 600; the format as in dragon_draw_state). */
dragon_status dragon_draw_plot(const char *path, const dragon_plot_t *p);

/** A dragon-verify geometry certificate, with its rationals rounded to doubles for drawing. */
typedef struct dragon_cert_t {
    char id[128], verdict[32], kind[32]; /* kind: "interior_point" or "separating_line" */
    double t;                            /* the instant it proves */
    int k, m;                            /* the pair (bench indices) */
    double A[4][2], B[4][2];             /* the two rectangles' rational stand-ins */
    double ra, rb;                       /* their enclosure radii (m) */
    double px, py;                       /* interior point */
    double la, lb, lc;                   /* separating line la x + lb y + lc = 0 */
} dragon_cert_t;

/**
 * Draw the witness of @p c: the two rectangles, the interior point or the
 * separating line, the radii (in the caption: far below a pixel), and, when @p m
 * is non-NULL, the solver's troupe at c->t around them (spiral in), zoomed on the pair.
 */
dragon_status dragon_draw_certificate(const char *path, const dragon_cert_t *c, const dragon_model_t *m, dragon_format format);

#ifdef __cplusplus
}
#endif
#endif
