/* dragon/output.h - the one way the project writes a file: CSV, JSON, xlsx,
 * PNG/SVG/PDF, animation frames, certificates and reports, from `dragon` and
 * `dragon-verify` alike.
 *
 * Contract, by what the path names:
 *  - a regular file, or a path that does not exist yet: the content goes to a
 *    temporary in the same folder, which is flushed, fsync'ed and renamed over
 *    the target; the folder is then fsync'ed. An existing file keeps its mode
 *    (and, where permitted, its owner); a new one gets 0666 less the umask.
 *  - a symbolic link: the link is followed (to its final target, which need not
 *    exist yet) and the rule above applied there; the link itself stays a link.
 *  - anything else -- a character or block device (/dev/null), a FIFO,
 *    /dev/stdout and /proc/self/fd/N, or "-" for standard output: the content is
 *    written into it directly, at commit; it is never renamed over or unlinked.
 *  - a folder, a missing parent folder, a socket or no permission: open fails
 *    with DRAGON_E_IO and a sentence naming the path; nothing is created.
 * On any failure (a full disk, a write error, abort) the target is left as it
 * was and the temporary is removed. dragon_output_cleanup_on_signals() makes
 * SIGINT, SIGTERM and SIGHUP remove the temporaries still open before the
 * process dies: the temporaries' names are this module's only process state.
 * Not thread-safe: open, commit and abort outputs from one thread.
 */
#ifndef DRAGON_OUTPUT_H
#define DRAGON_OUTPUT_H
#include <stdio.h>
#include <stddef.h>
#include "status.h"
#ifdef __cplusplus
extern "C" {
#endif

enum { DRAGON_OUTPUT_PATH_MAX = 4096 };

/** An output being written. Fill the temporary (by name or stream), then commit or abort. */
typedef struct dragon_output_t {
    char tmp[DRAGON_OUTPUT_PATH_MAX];    /**< the temporary the content goes to */
    char target[DRAGON_OUTPUT_PATH_MAX]; /**< resolved target (replace), or the special file (direct) */
    int direct;                          /**< 1: copy into target at commit (device, FIFO, stdout) */
    int to_stdout;                       /**< "-" (or /dev/stdout when it is not a file) */
    int had_target;                      /**< the target existed (mode and owner kept) */
    unsigned mode;                       /**< its mode bits */
    long uid, gid;
    FILE *f;                             /**< the stream of dragon_output_stream, if asked */
    int slot;                            /**< registry slot for signal cleanup, -1 if none */
} dragon_output_t;

/**
 * Classify @p path by the rules above and create the temporary. On failure
 * returns DRAGON_E_IO (or DRAGON_E_INVAL for an empty path) with a sentence in
 * @p why ("/x/y: no such folder: /x", "out: is a folder", ...) and creates nothing.
 */
dragon_status dragon_output_open(dragon_output_t *o, const char *path, char *why, size_t len);

/** A stdio stream on the temporary (opened on first call; NULL on failure). */
FILE *dragon_output_stream(dragon_output_t *o);

/**
 * Finish: close the stream, fsync, then rename over the target (or copy into
 * the special file) and fsync the folder. On failure the target is untouched,
 * the temporary removed, and @p why says what failed (e.g. "No space left on device").
 */
dragon_status dragon_output_commit(dragon_output_t *o, char *why, size_t len);

/** Give up: remove the temporary; the target is untouched. Safe after commit. */
void dragon_output_abort(dragon_output_t *o);

/** Write @p n bytes of @p data to @p path by the rules above (open + write + commit). */
dragon_status dragon_output_write_all(const char *path, const void *data, size_t n, char *why, size_t len);

/**
 * An output folder: @p dir and every missing folder on the way are created (as
 * `mkdir -p`, mode 0777 less the umask); *created (may be NULL) says whether any
 * was. DRAGON_E_IO with @p why ("out/a: cannot create the folder (Permission
 * denied)", "out: exists and is not a folder") when it cannot be; nothing else
 * is touched.
 */
dragon_status dragon_output_mkdirs(const char *dir, int *created, char *why, size_t len);

/** Install handlers so SIGINT, SIGTERM and SIGHUP remove the open temporaries, then
 *  die of the same signal; SIGXFSZ is ignored, so a file-size limit is a write error. */
void dragon_output_cleanup_on_signals(void);

#ifdef __cplusplus
}
#endif
#endif
