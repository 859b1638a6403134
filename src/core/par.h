/* par.h - the core's one work pool (private to the library): body(ctx, i) for every
 * i in [0, n), on the machine's cores (C11 threads, each taking the next index in
 * turn; one after the other where the C library has no <threads.h>).
 *
 * Guarantee: every index runs once, and dragon_par_for returns when all have run.
 * The callers keep each index's work independent of the others and of which thread
 * runs it, and read the results in index order afterwards: what they compute is then
 * the same on any number of cores. */
#ifndef DRAGON_CORE_PAR_H
#define DRAGON_CORE_PAR_H

typedef void (*dragon_par_body)(void *ctx, int i);
void dragon_par_for(int n, dragon_par_body body, void *ctx);

#endif
