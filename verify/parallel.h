// parallel.h - the verifier's one work pool: indices taken in turn by threads.
#ifndef DRAGON_VERIFY_PARALLEL_H
#define DRAGON_VERIFY_PARALLEL_H
#include <flint/flint.h>
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace dv {

/// body(i) for every i in [0, n), on `threads` new threads (at least one), each taking
/// the next index in turn; returns when all are done. body must be safe to run
/// concurrently for different i. Each thread frees its FLINT/Arb caches (pi, ...)
/// before it ends.
template <class F> void parallel_for(int n, int threads, F &&body)
{
    std::atomic<int> next{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, threads); ++t)
        pool.emplace_back([&] {
            for (int i; (i = next.fetch_add(1)) < n;) body(i);
            flint_cleanup();
        });
    for (auto &t : pool) t.join();
}

}  // namespace dv
#endif
