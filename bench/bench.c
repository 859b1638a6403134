/* bench.c - solver benchmarks (not tests): median wall time of repeated runs.
 * Goals on the 2-core reference machine: trace 0..300 s (all 224 handles) <= 10 ms,
 * collide <= 200 ms, pitch (default scan 0.35..0.55, 21 samples, bisection to 1e-8) <= 5 s,
 * trace on the U-turn -100..100 s (201 instants) <= 10 ms, maxspeed <= 200 ms.
 * (collide and pitch were 50 ms and 1 s until the audit proved the step control that
 * met them wrong: it stepped over short contacts; the step control that replaced it
 * looks at every close pair of benches at every step, README "The audit".) */
#define _POSIX_C_SOURCE 200809L
#include <dragon.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int main(int argc, char **argv)
{
    int reps = argc > 1 ? atoi(argv[1]) : 9;
    if (reps < 1 || reps > 1000) reps = 9;
    dragon_model_t m = dragon_model_default();
    dragon_state_t *st = dragon_state_alloc(m.benches);
    double v[1000], sink = 0;
    for (int r = 0; r < reps; ++r) {
        double t0 = now();
        for (int t = 0; t <= 300; ++t) {
            if (dragon_state_at_time(&m, t, st) != DRAGON_OK) return 1;
            sink += st->x[m.benches];
        }
        v[r] = now() - t0;
    }
    printf("trace 0..300 s, 301 instants x 224 handles: median %.3f ms over %d runs (goal 10 ms)\n", 1e3 * median(v, reps), reps);
    dragon_collision_t c;
    for (int r = 0; r < reps; ++r) {
        double t0 = now();
        if (dragon_collide_first(&m, 0, 440, 1e-9, &c) != DRAGON_OK) return 1;
        v[r] = now() - t0;
    }
    printf("collide (bracket %.10f..%.10f s, %d evaluations): median %.3f ms over %d runs (goal 200 ms)\n", c.t_lo, c.t_hi,
           c.evaluations, 1e3 * median(v, reps), reps);
    int preps = reps < 5 ? reps : 5;
    dragon_pitch_result_t p;
    for (int r = 0; r < preps; ++r) {
        double t0 = now();
        if (dragon_pitch_min(&m, 4.5, 0.35, 0.55, 21, 1e-8, &p) != DRAGON_OK) return 1;
        v[r] = now() - t0;
    }
    printf("pitch (bracket %.10f..%.10f m): median %.3f s over %d runs (goal 5 s)\n", p.pitch_lo, p.pitch_hi,
           median(v, preps), preps);
    {
        dragon_model_t mu = dragon_model_default();
        mu.pitch = 1.7;
        dragon_uturn_t u;
        if (dragon_uturn_init(1.7, 4.5, 2, &u) != DRAGON_OK) return 1;
        for (int r = 0; r < reps; ++r) {
            double t0 = now();
            for (int t = -100; t <= 100; ++t) {
                if (dragon_uturn_state_at_time(&mu, &u, t, st) != DRAGON_OK) return 1;
                sink += st->x[mu.benches];
            }
            v[r] = now() - t0;
        }
        printf("trace --path uturn -100..100 s, 201 instants x 224 handles: median %.3f ms over %d runs (goal 10 ms)\n",
               1e3 * median(v, reps), reps);
        dragon_maxspeed_t ms;
        for (int r = 0; r < reps; ++r) {
            double t0 = now();
            if (dragon_uturn_max_ratio(&mu, &u, -100, 100, 0.1, 2, &ms) != DRAGON_OK) return 1;
            v[r] = now() - t0;
        }
        printf("maxspeed (limit in [%.10f, %.10f] m/s, %d chain solves): median %.1f ms over %d runs (goal 200 ms)\n",
               ms.speed_lo, ms.speed_hi, ms.samples, 1e3 * median(v, reps), reps);
    }
    {
        /* any path (issue 25): 400 benches of mixed lengths on a 3-piece path that
           crosses itself -- a line, 3/4 of a circle of radius 6 m, a line back across */
        dragon_model_t mp = dragon_model_default();
        mp.benches = 400;
        double L[400];
        for (int k = 0; k < 400; ++k) L[k] = k == 0 ? 3.41 : 1.8 + 0.4 * ((k * 7) % 5) / 4.0;
        mp.lengths = L;
        dragon_piece_spec_t sp[3] = {{DRAGON_LINE, 800, 0, 0, 0, 0, 0, 0},
                                     {DRAGON_ARC, 0, 6, 4.71238898038469, 0, 0, 0, 0},
                                     {DRAGON_LINE, 60, 0, 0, 0, 0, 0, 0}};
        dragon_path_t path;
        double start[2] = {0, 0};
        char why[320];
        int bad;
        if (dragon_path_build(sp, 3, start, 0, &path, &bad, why, sizeof why) != DRAGON_OK) return 1;
        mp.path = &path;
        mp.path_head = 790;
        dragon_state_t *sq = dragon_state_alloc(mp.benches);
        for (int r = 0; r < reps; ++r) {
            double t0 = now();
            for (int t = 0; t <= 60; ++t) {
                if (dragon_state_at_time(&mp, t, sq) != DRAGON_OK) return 1;
                sink += sq->x[mp.benches];
            }
            v[r] = now() - t0;
        }
        printf("trace on a 3-piece path, 400 benches, 61 instants x 401 handles: median %.3f ms over %d runs\n", 1e3 * median(v, reps), reps);
        for (int r = 0; r < reps; ++r) {
            double t0 = now();
            if (dragon_collide_first(&mp, 0, 60, 1e-9, &c) != DRAGON_OK) return 1;
            v[r] = now() - t0;
        }
        printf("collide on that path (bracket %.10f..%.10f s, %s, benches %d and %d, %d evaluations): median %.3f ms over %d runs\n",
               c.t_lo, c.t_hi, c.jump < 0 ? "a contact" : "a JUMP", c.k, c.m, c.evaluations, 1e3 * median(v, reps), reps);
        dragon_state_free(sq);
        dragon_path_free(&path);
    }
    dragon_state_free(st);
    return sink == 12345.678 ? 2 : 0;
}
