// bench_verify.cpp - verifier benchmarks (not tests): median time to decide a
// state claim (all 224 handles, x, y, speed) and a collision_at claim; goal 50 ms each.
// --claims: the continuum claims against their goals, and the first collision's
// proof-to-answer ratio; --long: the raw sweeps.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>
#include "boxes.h"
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

// Safety over [0, T] by head-angle boxes (both cores): boxes, pairs, seconds.
static void sweep_bench(const char *label, const char *model_json, double T_or_R, bool to_radius, double goal)
{
    std::string t = std::string(R"({"id":"b","model":)") + model_json + R"(,"claim":{"kind":"safe_until","time":1}})";
    dragon_case_t c;
    dragon_error_t e;
    if (dragon_case_load_string(t.data(), t.size(), "bench", &c, &e) != DRAGON_OK) std::exit(2);
    dv::BallModel bm;
    std::string why;
    dv::ball_model_init(bm, c, 64, why);
    double tt = T_or_R, th, thd;
    if (to_radius) dragon_head_time_at_radius(&c.model, T_or_R, &tt);
    dragon_head_theta(&c.model, tt, &th, &thd);
    dv::SweepOut o = dv::sweep_head_angles(bm, th * (1 - 1e-12), dragon_model_theta_start(&c.model), 3600, 2);
    std::printf("%s: %s, %ld boxes, %ld pair certificates, %.2f s (%.2f ms per box, 2 threads; goal %.0f s)\n", label,
                o.result == dv::Sweep::SAFE ? "SAFE" : o.result == dv::Sweep::COLLISION ? "COLLISION" : "UNDECIDED", o.boxes,
                o.pairs, o.seconds, 1e3 * o.seconds / (double)(o.boxes + o.splits), goal);
    dragon_case_free(&c);
}

int main(int argc, char **argv)
{
    if (argc > 1 && std::string(argv[1]) == "--claims") {
        // the per-claim goals of issue #12, each claim decided once (both cores)
        struct Goal { const char *file, *what; double goal; };
        const Goal goals[] = {
            {"cases/dragon-safe-until-tstar.json", "safe_until [0, T*]", 3},
            {"cases/dragon-first-collision.json", "first_collision T* +- 1e-10 s", 5},
            {"cases/dragon-min-pitch.json", "min_pitch 0.45034 +- 1e-5 m (both ends, range from 0.30 m)", 10},
            {"cases/near-miss-min-pitch-high.json", "min_pitch near miss above (0.45036 +- 1e-5 m)", 10},
            {"cases/dragon-max-head-speed.json", "max_head_speed over -100..100 s", 5},
            {"cases/dragon-uturn-safe.json", "safe_until on the U-turn, -100..100 s", 3},
            // issue #11: twelve digits, each claim and its near misses both ways
            {"cases/dragon-min-pitch-1e-12.json", "min_pitch +- 1e-12 m", 60},
            {"cases/near-miss-min-pitch-1e-12-low.json", "min_pitch near miss: lower end feasible (+1.5e-12 m)", 60},
            {"cases/near-miss-min-pitch-1e-12-high.json", "min_pitch near miss: upper end infeasible (-1.5e-12 m)", 60},
            {"cases/dragon-first-collision-1e-12.json", "first_collision T* +- 1e-12 s", 60},
            {"cases/near-miss-first-collision-1e-12-early.json", "first_collision near miss: upper end still safe", 60},
            {"cases/near-miss-first-collision-1e-12-late.json", "first_collision near miss: lower end after contact", 60},
            {"cases/dragon-max-head-speed-1e-12.json", "max_head_speed +- 1e-12 m/s", 60},
            {"cases/near-miss-max-head-speed-1e-12-low.json", "max_head_speed near miss: 2e-12 below the limit", 60},
            {"cases/near-miss-max-head-speed-1e-12-high.json", "max_head_speed near miss: 2e-12 above the limit", 60},
            {"cases/near-tangent-pass-1e-11.json", "synthetic pass at +1e-11 m (safe_until)", 60},
            {"cases/near-tangent-penetration-1e-12.json", "synthetic penetration of 1e-12 m (safe_until)", 60},
            // issue #25: 400 benches on a 3-piece path that crosses itself
            {"bench/cases/path-400-safe-until.json", "safe_until on a 3-piece path, 400 benches, [0, 43.8] s", 5},
            {"bench/cases/path-400-first-collision.json", "first_collision there, T* +- 1e-8 s", 5},
        };
        for (const Goal &g : goals) {
            const char *v;
            double t = time_case(g.file, 1, &v);
            std::printf("%-62s %-10s %6.2f s  (goal %g s)%s\n", g.what, v, t, g.goal, t <= g.goal ? "" : "  MISSED");
        }
        // --tighten: a certified bracket no wider than 1e-12 around each number
        for (const char *f : {"cases/dragon-min-pitch.json", "cases/dragon-first-collision.json", "cases/dragon-max-head-speed.json"}) {
            dragon_case_t c;
            dragon_error_t e;
            if (dragon_case_load_file(f, &c, &e) != DRAGON_OK) std::exit(2);
            std::string interval;
            auto t0 = std::chrono::steady_clock::now();
            dv::Outcome o = dv::tighten_case(c, dv::Options(), &interval);
            double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::printf("--tighten %-52s %-10s %6.2f s  (goal 60 s)%s  %s\n", f, dv::verdict_name(o.verdict), t,
                        t <= 60 ? "" : "  MISSED", interval.c_str());
            dragon_case_free(&c);
        }
        // proof against answer for the first collision, side by side in this run
        dragon_model_t md = dragon_model_default();
        std::vector<double> ans;
        for (int r = 0; r < 5; ++r) {
            dragon_collision_t hit;
            auto t0 = std::chrono::steady_clock::now();
            dragon_collide_first(&md, 0.0, 413.0 + 1.0, 1.25e-11, &hit);
            ans.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        const char *v;
        double proof = time_case("cases/dragon-first-collision.json", 3, &v);
        double a = median(ans);
        std::printf("first collision: answer (dragon_collide_first) %.1f ms, proof %.2f s: ratio %.0f (goal 100)\n", 1e3 * a,
                    proof, proof / a);
        {
            // the same on the 400-bench path
            dragon_case_t pc;
            dragon_error_t e;
            if (dragon_case_load_file("bench/cases/path-400-first-collision.json", &pc, &e) != DRAGON_OK) std::exit(2);
            std::vector<double> pa;
            for (int r = 0; r < 5; ++r) {
                dragon_collision_t hit;
                auto t0 = std::chrono::steady_clock::now();
                dragon_collide_first(&pc.model, 0.0, 60.0, 1.25e-9, &hit);
                pa.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            }
            dragon_case_free(&pc);
            double pp = time_case("bench/cases/path-400-first-collision.json", 3, &v), aa = median(pa);
            std::printf("first collision on the 400-bench path: answer %.1f ms, proof %.2f s: ratio %.0f\n", 1e3 * aa, pp, pp / aa);
        }
        return 0;
    }
    if (argc > 1 && std::string(argv[1]) == "--long") {
        sweep_bench("safe over [0, 412.47383768] s (first_collision's lower end)", "{}", 412.47383768, false, 3);
        sweep_bench("pitch 0.4504 feasible over the approach to 4.5 m", R"({"pitch":0.4504})", 4.5, true, 10);
        return 0;
    }
    int reps = argc > 1 ? std::atoi(argv[1]) : 9;
    if (reps < 1) reps = 9;
    const char *v;
    double a = time_case("cases/dragon-state-t300.json", reps, &v);
    std::printf("state claim, 224 handles x (x, y, speed) at 300 s: %s, median %.1f ms over %d runs (goal 50 ms)\n", v,
                1e3 * a, reps);
    double b = time_case("cases/collide-head-body8-at-412.47383768.json", reps, &v);
    std::printf("collision_at claim, head/body 8, 1.6 ns before contact: %s, median %.1f ms over %d runs (goal 50 ms)\n",
                v, 1e3 * b, reps);
    double c = time_case("cases/dragon-uturn.json", reps, &v);
    std::printf("uturn claim (length, r1, r2 to 1e-10 m): %s, median %.2f ms over %d runs\n", v, 1e3 * c, reps);
    return 0;
}
