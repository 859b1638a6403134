// progress.h - one live progress line per running claim, on stderr: the share
// of the current phase's range covered, boxes certified, pairs tested, elapsed
// time and an estimate of the time left.
//
// Contract: reporting never changes what is proven. The provers only add to
// counters (atomics, from any thread); the line is drawn by its own thread and
// erased when the claim is decided. A null Progress* means no reporting.
#ifndef DRAGON_VERIFY_PROGRESS_H
#define DRAGON_VERIFY_PROGRESS_H
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace dv {

struct Progress {
    std::string label;  ///< the case's id
    /// Start a phase ("safety up to 412.47 s", "pitch boxes below 0.45033"): its range restarts at 0 %.
    void begin_phase(const std::string &name);
    /// Add a share of the current phase's range (0..1) proven, and what proving it took.
    void add(double fraction, long boxes, long pairs);
    std::string line() const;  ///< the text of the line now
private:
    mutable std::mutex mu_;
    std::string phase_;
    std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now(), phase_t0_ = t0_;
    std::atomic<unsigned long long> done_{0};  ///< share of the phase, in units of 1e-12
    std::atomic<long> boxes_{0}, pairs_{0};
};

/// Draws p's line on f every half second while it lives (RAII); erases it at the end.
class ProgressLine {
public:
    ProgressLine(Progress *p, FILE *f);
    ~ProgressLine();
    ProgressLine(const ProgressLine &) = delete;
    ProgressLine &operator=(const ProgressLine &) = delete;
private:
    Progress *p_;
    FILE *f_;
    bool stop_ = false;
    std::mutex mu_;
    std::condition_variable cv_;
    std::thread th_;
};

}  // namespace dv
#endif
