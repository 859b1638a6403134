// bench_verify.cpp - verifier benchmarks (not tests): median time to decide a
// state claim (all 224 handles, x, y, speed) and a collision_at claim; goal 50 ms each.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>
#include "claims.h"

static double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

static double time_case(const char *path, int reps, const char **verdict)
{
    dragon_case_t c;
    dragon_error_t e;
    if (dragon_case_load_file(path, &c, &e) != DRAGON_OK) {
        std::fprintf(stderr, "cannot load %s (run from the source folder)\n", path);
        std::exit(2);
    }
    std::vector<double> v;
    for (int r = 0; r < reps; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        dv::Outcome o = dv::decide_case(c, dv::Options());
        v.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        *verdict = dv::verdict_name(o.verdict);
    }
    dragon_case_free(&c);
    return median(v);
}

int main(int argc, char **argv)
{
    int reps = argc > 1 ? std::atoi(argv[1]) : 9;
    if (reps < 1) reps = 9;
    const char *v;
    double a = time_case("cases/dragon-state-t300.json", reps, &v);
    std::printf("state claim, 224 handles x (x, y, speed) at 300 s: %s, median %.1f ms over %d runs (goal 50 ms)\n", v,
                1e3 * a, reps);
    double b = time_case("cases/collide-head-body8-at-412.47383768.json", reps, &v);
    std::printf("collision_at claim, head/body 8, 1.6 ns before contact: %s, median %.1f ms over %d runs (goal 50 ms)\n",
                v, 1e3 * b, reps);
    return 0;
}
