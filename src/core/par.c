/* par.c - the core's work pool (par.h). */
#define _GNU_SOURCE /* sched_getaffinity */
#include "par.h"
#include <sched.h>
#include <unistd.h>
#ifndef __STDC_NO_THREADS__
#include <stdatomic.h>
#include <threads.h>
#endif

#define PAR_THREADS_MAX 16

typedef struct par_job {
    int n;
    dragon_par_body body;
    void *ctx;
#ifndef __STDC_NO_THREADS__
    atomic_int next;
#else
    int next;
#endif
} par_job;

static int par_worker(void *arg)
{
    par_job *j = arg;
    for (;;) {
#ifndef __STDC_NO_THREADS__
        int i = atomic_fetch_add(&j->next, 1);
#else
        int i = j->next++;
#endif
        if (i >= j->n) return 0;
        j->body(j->ctx, i);
    }
}

void dragon_par_for(int n, dragon_par_body body, void *ctx)
{
    if (n <= 0) return;
    par_job job;
    job.n = n;
    job.body = body;
    job.ctx = ctx;
#ifndef __STDC_NO_THREADS__
    atomic_init(&job.next, 0);
    /* the cores this process may run on (taskset, a container's cpuset), else those online */
    long cpus = -1;
#ifdef CPU_COUNT
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0) cpus = CPU_COUNT(&set);
#endif
    if (cpus < 1) cpus = sysconf(_SC_NPROCESSORS_ONLN);
    int nt = cpus > 1 ? (int)(cpus < PAR_THREADS_MAX ? cpus : PAR_THREADS_MAX) : 1;
    if (nt > n) nt = n;
    thrd_t th[PAR_THREADS_MAX];
    int started = 0;
    while (started + 1 < nt && thrd_create(&th[started], par_worker, &job) == thrd_success) ++started;
    par_worker(&job); /* this thread too; a thread that could not start leaves its share here */
    for (int i = 0; i < started; ++i) thrd_join(th[i], NULL);
#else
    job.next = 0;
    par_worker(&job); /* no C11 threads: one index after the other */
#endif
}
