// reuse.cpp - the store of proven statements shared between claims (reuse.h).
#include "reuse.h"
#include "ball.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <vector>

namespace dv {
namespace {

struct Range {
    std::string key;
    double lo, hi;
    std::string owner;
};
struct Cover {
    std::string key;
    bool has_tau;
    Ball tau;
    double lo, hi;
    std::vector<CoverBound> bounds;
    std::string owner;
};
struct Store {
    std::mutex mu;
    bool on = false;  // off unless the program turns it on (dragon-verify does for case files)
    std::vector<Range> spiral;
    std::vector<Cover> uturn;
    void clear()
    {
        uturn.clear();
        spiral.clear();
    }
};
Store &store()
{
    static Store s;
    return s;
}

bool lower_le(const arb_t a, const arb_t b)
{
    if (!arb_is_finite(a) || !arb_is_finite(b)) return false;
    arf_t x, y;
    arf_init(x);
    arf_init(y);
    arb_get_lbound_arf(x, a, ARF_PREC_EXACT);
    arb_get_lbound_arf(y, b, ARF_PREC_EXACT);
    bool r = arf_cmp(x, y) <= 0;
    arf_clear(x);
    arf_clear(y);
    return r;
}

// the text always: the loader fills in a default's text (and a default depends on
// the case: 0.55 on the spiral, 1.7 on the U-turn), so "absent" is no key
std::string text(const dragon_number_t &n) { return std::string(n.text); }

}  // namespace

std::string reuse_key(const dragon_case_t &c, const char *path_pitch)
{
    const dragon_model_text_t &t = c.model_text;
    char ints[64];
    std::snprintf(ints, sizeof ints, "|N%d|turn%d", c.model.benches, c.model.start_turn);
    std::string k = text(t.pitch) + "|" + text(t.head_speed) + "|" + text(t.head_length) + "|" + text(t.body_length) + "|" +
                    text(t.width) + "|" + text(t.handle_inset) + ints;
    k += "|tail" + text(t.tail_length);
    for (int i = 0; t.lengths && i < c.model.benches; ++i) k += (i ? "," : "|lengths") + text(t.lengths[i]);
    for (int i = 0; t.widths && i < c.model.benches; ++i) k += (i ? "," : "|widths") + text(t.widths[i]);
    const dragon_path_text_t &pt = c.path_text;
    if (pt.n > 0) {
        // the path as written: every piece's kind and numbers, the start, heading and head
        k += "|path" + text(pt.start[0]) + "," + text(pt.start[1]) + "," + text(pt.heading) + "," + text(pt.head);
        for (int i = 0; i < pt.n; ++i) {
            const dragon_piece_text_t &q = pt.text[i];
            switch (pt.specs[i].kind) {
            case DRAGON_LINE: k += ";L" + text(q.length); break;
            case DRAGON_ARC: k += ";A" + text(q.radius) + "," + text(q.sweep); break;
            default: k += std::string(";S") + (pt.specs[i].mirror ? "m" : "") + text(q.pitch) + "," + text(q.from) + "," + text(q.to); break;
            }
        }
    }
    if (path_pitch) k += "|uturn|" + std::string(path_pitch) + "|" + text(c.radius) + "|" + text(c.ratio);
    return k;
}

std::string reuse_sweep_key(const dragon_case_t &c, int ex_k, int ex_m, int only_k, int only_m)
{
    char f[96];
    std::snprintf(f, sizeof f, "|ex%d,%d|only%d,%d", ex_k, ex_m, only_k, only_m);
    return reuse_key(c) + f;
}

bool reuse_spiral(const std::string &key, double lo, double hi, double &todo_hi, std::string *note, std::string *owner)
{
    Store &s = store();
    std::lock_guard<std::mutex> g(s.mu);
    todo_hi = hi;
    if (!s.on) return false;
    const Range *best = nullptr;
    for (const Range &r : s.spiral) {
        if (r.key != key) continue;
        if (r.lo <= lo && hi <= r.hi) {
            if (note) *note = "every head angle of the range was proven by the earlier claim " + r.owner + " of this run";
            if (owner) *owner = r.owner;
            return true;
        }
        // a stored range that covers the top of the query: only [lo, r.lo] is left
        if (r.lo > lo && r.lo <= hi && hi <= r.hi && (!best || r.lo < best->lo)) best = &r;
    }
    if (best) {
        todo_hi = best->lo;
        if (owner) *owner = best->owner;
        if (note) {
            char b[160];
            std::snprintf(b, sizeof b, "head angles [%.17g, %.17g] rad were proven by the earlier claim ", best->lo, hi);
            *note = b + best->owner + " of this run";
        }
    }
    return false;
}

void reuse_spiral_store(const std::string &key, double lo, double hi, const std::string &owner)
{
    Store &s = store();
    std::lock_guard<std::mutex> g(s.mu);
    if (s.on && lo <= hi) s.spiral.push_back({key, lo, hi, owner});
}

bool reuse_uturn(const std::string &key, const arb_struct *tau, double lo, double hi, double &have_lo, double &have_hi,
                 double &max_upper, std::string *owner)
{
    Store &s = store();
    std::lock_guard<std::mutex> g(s.mu);
    if (!s.on) return false;
    double best = 0;
    const Cover *used = nullptr;
    for (const Cover &c : s.uturn) {
        if (c.key != key || c.has_tau != (tau != nullptr)) continue;
        // the cover proved |R_k| < lower(stored tau) (arb_lt compares with the ball's
        // lower end); the claim asking needs |R_k| < lower(asked tau) at most, so the
        // stored lower end must be at or below the asked one (exact arf comparison)
        if (tau && !lower_le(c.tau.v, tau)) continue;
        double a = std::max(lo, c.lo), b = std::min(hi, c.hi);
        if (!(a < b) || b - a <= best) continue;
        best = b - a;
        used = &c;
        have_lo = a;
        have_hi = b;
    }
    if (!used) return false;
    // the largest bound over the boxes that meet the part reused, not the whole store
    max_upper = 0;
    for (const CoverBound &q : used->bounds)
        if (q[1] >= have_lo && q[0] <= have_hi) max_upper = std::fmax(max_upper, q[2]);
    if (owner) *owner = used->owner;
    return true;
}

void reuse_uturn_store(const std::string &key, const arb_struct *tau, double lo, double hi, const std::vector<CoverBound> &bounds,
                       const std::string &owner)
{
    Store &s = store();
    std::lock_guard<std::mutex> g(s.mu);
    if (!s.on || !(lo <= hi)) return;
    Cover c;
    c.key = key;
    c.has_tau = tau != nullptr;
    if (tau) arb_set(c.tau.v, tau);
    c.lo = lo;
    c.hi = hi;
    c.bounds = bounds;
    c.owner = owner;
    s.uturn.push_back(c);
}

void reuse_clear()
{
    Store &s = store();
    std::lock_guard<std::mutex> g(s.mu);
    s.clear();
}

void reuse_enable(bool on)
{
    Store &s = store();
    std::lock_guard<std::mutex> g(s.mu);
    s.on = on;
}

}  // namespace dv
