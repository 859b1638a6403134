// progress.cpp - the live progress line (progress.h).
#include "progress.h"
#include <signal.h>
#include <sys/ioctl.h>
#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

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

void Progress::set_detail(const std::string &d)
{
    std::lock_guard<std::mutex> g(mu_);
    detail_ = d;
}

int display_width(const std::string &s)
{
    int w = 0;
    for (size_t i = 0; i < s.size();) {
        unsigned char c = (unsigned char)s[i];
        unsigned cp = c;
        size_t n = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
        if (n > 1) {
            cp = c & (0xFF >> (n + 1));
            for (size_t k = 1; k < n && i + k < s.size(); ++k) cp = (cp << 6) | ((unsigned char)s[i + k] & 0x3F);
        }
        i += n;
        if (cp < 0x20) continue;
        // East Asian wide and full-width forms (the ranges that matter here)
        bool wide = (cp >= 0x1100 && cp <= 0x115F) || (cp >= 0x2E80 && cp <= 0xA4CF) || (cp >= 0xAC00 && cp <= 0xD7A3) ||
                    (cp >= 0xF900 && cp <= 0xFAFF) || (cp >= 0xFE30 && cp <= 0xFE4F) || (cp >= 0xFF00 && cp <= 0xFF60) ||
                    (cp >= 0xFFE0 && cp <= 0xFFE6) || (cp >= 0x20000 && cp <= 0x3FFFD);
        w += wide ? 2 : 1;
    }
    return w;
}

int terminal_width(FILE *f)
{
    struct winsize ws;
    if (f && ioctl(fileno(f), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
    if (const char *c = std::getenv("COLUMNS")) {
        int n = std::atoi(c);
        if (n > 0 && n < 10000) return n;
    }
    return 80;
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
std::string secs(double s)
{
    char b[32];
    if (s < 100) snprintf(b, sizeof b, "%.0f s", s);
    else if (s < 6000) snprintf(b, sizeof b, "%.0f min", s / 60);
    else snprintf(b, sizeof b, "%.1f h", s / 3600);
    return b;
}
// s cut to at most w columns, ending in an ellipsis when cut
std::string cut(const std::string &s, int w)
{
    if (display_width(s) <= w) return s;
    if (w <= 0) return "";
    std::string o;
    for (size_t i = 0; i < s.size();) {
        unsigned char c = (unsigned char)s[i];
        size_t n = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
        std::string ch = s.substr(i, n);
        if (display_width(o + ch) > w - 1) break;
        o += ch;
        i += n;
    }
    return o + "\xE2\x80\xA6";  // U+2026
}
}  // namespace

void Progress::start_clock()
{
    std::lock_guard<std::mutex> g(mu_);
    t0_ = phase_t0_ = std::chrono::steady_clock::now();
}

std::string Progress::line(int width) const
{
    std::lock_guard<std::mutex> g(mu_);
    auto now = std::chrono::steady_clock::now();
    double el = std::chrono::duration<double>(now - t0_).count();
    double pel = std::chrono::duration<double>(now - phase_t0_).count();
    double f = std::fmin(1.0, done_.load() * 1e-12);
    long bx = boxes_.load(), pr = pairs_.load();
    // the parts, most telling first; the ones that do not fit are dropped from the end
    std::string head = label + ": " + (phase_.empty() ? std::string("starting") : phase_);
    std::vector<std::string> parts;
    bool started = !phase_.empty() && (f > 0 || bx > 0);
    if (started) {
        char b[32];
        if (f < 0.0005) snprintf(b, sizeof b, "<0.1%%");  // boxes proven, but not yet a tenth of a percent
        else snprintf(b, sizeof b, "%.1f%%", 100 * f);
        parts.push_back(b);
        if (!detail_.empty()) parts.push_back(detail_);
        if (f > 1e-3 && pel > 0.5 && f < 1) parts.push_back("~" + secs(pel * (1 - f) / f) + " left");
        if (bx) parts.push_back(human((double)bx) + " boxes");
        if (pr) parts.push_back(human((double)pr) + " pairs");
        parts.push_back(secs(el));
    } else {
        if (!detail_.empty()) parts.push_back(detail_);
        parts.push_back(secs(el));
    }
    // the first part (the share done, or the time taken) always shows: the head is cut to make room
    std::string first = (started ? ": " : ", ") + parts[0];
    std::string out = cut(head, width - display_width(first)) + first;
    for (size_t used = 1; used < parts.size(); ++used) {
        std::string t = out + ", " + parts[used];
        if (display_width(t) > width) break;
        out = t;
    }
    return cut(out, width);
}

// ---- the line on the terminal ------------------------------------------------------------

namespace {
// what the signal handler needs: async-signal-safe state only
std::atomic<int> g_fd{-1};          // where a line is visible (or -1)
struct sigaction g_old[3];
const int g_sigs[3] = {SIGINT, SIGTERM, SIGHUP};
std::once_flag g_installed;

void on_signal(int sig)
{
    int fd = g_fd.load();
    if (fd >= 0) {
        ssize_t r = write(fd, "\r\033[K", 4);
        (void)r;
    }
    for (int i = 0; i < 3; ++i)
        if (g_sigs[i] == sig) {
            if (g_old[i].sa_handler != SIG_DFL && g_old[i].sa_handler != SIG_IGN && !(g_old[i].sa_flags & SA_SIGINFO)) {
                g_old[i].sa_handler(sig);  // e.g. dragon/output.h's: removes the temporaries, then dies of sig
                return;
            }
            if (g_old[i].sa_handler == SIG_IGN) return;
        }
    signal(sig, SIG_DFL);
    raise(sig);
}

void install()
{
    std::call_once(g_installed, [] {
        for (int i = 0; i < 3; ++i) {
            struct sigaction sa;
            memset(&sa, 0, sizeof sa);
            sa.sa_handler = on_signal;
            sigemptyset(&sa.sa_mask);
            sigaction(g_sigs[i], &sa, &g_old[i]);
        }
    });
}
}  // namespace

void ProgressLine::draw_locked()
{
    std::string l = line_(terminal_width(f_) - 1);  // the last column would wrap on some terminals
    std::fprintf(f_, "\r\033[K%s", l.c_str());
    std::fflush(f_);
    g_fd.store(fileno(f_));
}

ProgressLine::ProgressLine(Progress *p, FILE *f) : f_(f)
{
    if (p) line_ = [p](int width) { return p->line(width); };
    start();
}

ProgressLine::ProgressLine(std::function<std::string(int)> line, FILE *f) : line_(std::move(line)), f_(f) { start(); }

void ProgressLine::start()
{
    if (!line_) return;
    install();
    {
        std::lock_guard<std::mutex> g(mu_);
        draw_locked();  // at once: the claim and its phase are named from the start
    }
    th_ = std::thread([this] {
        std::unique_lock<std::mutex> lk(mu_);
        while (!cv_.wait_for(lk, std::chrono::milliseconds(500), [this] { return stop_; })) draw_locked();
        g_fd.store(-1);
        std::fprintf(f_, "\r\033[K");
        std::fflush(f_);
    });
}

void ProgressLine::print(FILE *out, const std::string &text)
{
    if (!line_) {
        std::fputs(text.c_str(), out);
        std::fflush(out);
        return;
    }
    std::lock_guard<std::mutex> g(mu_);
    std::fprintf(f_, "\r\033[K");
    std::fflush(f_);
    std::fputs(text.c_str(), out);
    std::fflush(out);
    draw_locked();
}

ProgressLine::~ProgressLine()
{
    if (!line_) return;
    {
        std::lock_guard<std::mutex> g(mu_);
        stop_ = true;
    }
    cv_.notify_all();
    th_.join();
}

}  // namespace dv
