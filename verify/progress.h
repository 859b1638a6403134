// progress.h - the one live progress line of dragon-verify, on stderr: the claim,
// the current phase, the share of the phase's range covered, boxes certified,
// pairs tested, elapsed time and an estimate of the time left (claims, the audit,
// anything long).
//
// Contract: reporting never changes what is proven. The provers only add to
// counters (atomics, from any thread); the line is drawn by its own thread, fitted
// to the terminal's width (TIOCGWINSZ, else $COLUMNS, else 80; the parts that do
// not fit are dropped, least telling first, then the text is cut with an
// ellipsis), each redraw erasing the last with "\r" + ESC[K so no stale line is
// left in any width. It is erased when it ends, and on SIGINT, SIGTERM and SIGHUP
// before the signal's earlier handler (or its default action) runs. The first
// line drawn names the phase (or says the claim is starting), never "0.0%, ? left".
// A null Progress* means no reporting.
#ifndef DRAGON_VERIFY_PROGRESS_H
#define DRAGON_VERIFY_PROGRESS_H
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace dv {

struct Progress {
    std::string label;  ///< the case's id (or "audit")
    /// The claim starts now: the time shown counts from here.
    void start_clock();
    /// Start a phase ("safety up to 412.47 s", "pitch boxes below 0.45033"): its range restarts at 0 %.
    void begin_phase(const std::string &name);
    /// Add a share of the current phase's range (0..1) proven, and what proving it took.
    void add(double fraction, long boxes, long pairs);
    /// A few words shown after the share ("3 refuted, 0 undecided"); "" for none.
    void set_detail(const std::string &d);
    /// The line now, at most @p width columns (a CJK character counts two).
    std::string line(int width = 1 << 20) const;
private:
    mutable std::mutex mu_;
    std::string phase_, detail_;
    std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now(), phase_t0_ = t0_;
    std::atomic<unsigned long long> done_{0};  ///< share of the phase, in units of 1e-12
    std::atomic<long> boxes_{0}, pairs_{0};
};

/// The columns of the terminal behind @p f: TIOCGWINSZ, else $COLUMNS, else 80.
int terminal_width(FILE *f);
/// The columns @p s takes on a terminal (UTF-8; East Asian wide characters count two).
int display_width(const std::string &s);

/// Draws p's line on f at once and then every half second while it lives (RAII);
/// erases it at the end.
class ProgressLine {
public:
    ProgressLine(Progress *p, FILE *f);
    /// The same for a line made by @p line(width) (several claims at once); none if empty.
    ProgressLine(std::function<std::string(int)> line, FILE *f);
    ~ProgressLine();
    ProgressLine(const ProgressLine &) = delete;
    ProgressLine &operator=(const ProgressLine &) = delete;
    /// Print @p text (whole lines) on @p out above the live line: erased, printed, drawn again.
    void print(FILE *out, const std::string &text);
private:
    void start();
    void draw_locked();
    std::function<std::string(int)> line_;  ///< empty: no line
    FILE *f_;
    bool stop_ = false;
    std::mutex mu_;
    std::condition_variable cv_;
    std::thread th_;
};

}  // namespace dv
#endif
