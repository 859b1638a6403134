// progress.cpp - the live progress line (progress.h).
#include "progress.h"
#include <cmath>

namespace dv {

void Progress::begin_phase(const std::string &name)
{
    std::lock_guard<std::mutex> g(mu_);
    phase_ = name;
    phase_t0_ = std::chrono::steady_clock::now();
    done_.store(0);
}

void Progress::add(double fraction, long boxes, long pairs)
{
    if (fraction > 0 && std::isfinite(fraction)) done_.fetch_add((unsigned long long)(std::fmin(fraction, 1.0) * 1e12));
    boxes_.fetch_add(boxes);
    pairs_.fetch_add(pairs);
}

namespace {
std::string human(double x)
{
    char b[32];
    if (x >= 1e9) snprintf(b, sizeof b, "%.1fG", x / 1e9);
    else if (x >= 1e6) snprintf(b, sizeof b, "%.1fM", x / 1e6);
    else if (x >= 1e4) snprintf(b, sizeof b, "%.0fk", x / 1e3);
    else snprintf(b, sizeof b, "%.0f", x);
    return b;
}
}  // namespace

std::string Progress::line() const
{
    std::lock_guard<std::mutex> g(mu_);
    auto now = std::chrono::steady_clock::now();
    double el = std::chrono::duration<double>(now - t0_).count();
    double pel = std::chrono::duration<double>(now - phase_t0_).count();
    double f = std::fmin(1.0, done_.load() * 1e-12);
    char b[400];
    std::string left = "?";
    if (f > 1e-3 && pel > 0.5) {
        char l[32];
        snprintf(l, sizeof l, "~%.0f s", pel * (1 - f) / f);
        left = l;
    }
    snprintf(b, sizeof b, "%s: %s %5.1f%%, %s boxes, %s pairs, %.0f s elapsed, %s left in this phase", label.c_str(),
             phase_.c_str(), 100 * f, human((double)boxes_.load()).c_str(), human((double)pairs_.load()).c_str(), el,
             left.c_str());
    return b;
}

ProgressLine::ProgressLine(Progress *p, FILE *f) : p_(p), f_(f)
{
    if (!p_) return;
    th_ = std::thread([this] {
        std::unique_lock<std::mutex> lk(mu_);
        while (!cv_.wait_for(lk, std::chrono::milliseconds(500), [this] { return stop_; })) {
            std::fprintf(f_, "\r\033[K%s", p_->line().c_str());
            std::fflush(f_);
        }
        std::fprintf(f_, "\r\033[K");
        std::fflush(f_);
    });
}

ProgressLine::~ProgressLine()
{
    if (!p_) return;
    {
        std::lock_guard<std::mutex> g(mu_);
        stop_ = true;
    }
    cv_.notify_all();
    th_.join();
}

}  // namespace dv
