// audit.cpp - dragon-verify --audit (see audit.h for the contract and ranges).
#include "audit.h"
#include "certificate.h"
#include "progress.h"
#include "claims.h"
#include <dragon.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <memory>
#include <random>
#include <sstream>
#include <sys/stat.h>
#include <mutex>
#include <thread>
#include <flint/flint.h>

namespace dv {

const std::vector<std::string> &audit_kinds()
{
    static const std::vector<std::string> k = {"state", "collision_at", "first_collision", "min_pitch", "uturn_state",
                                               "max_head_speed"};
    return k;
}

const std::vector<std::string> &audit_path_kinds()
{
    static const std::vector<std::string> k = {"state", "collision_at", "first_collision", "max_head_speed"};
    return k;
}

namespace {

typedef std::chrono::steady_clock Clock;
/// Claims decided at once while the next are drawn (audit.cpp, run_audit).
constexpr int AUDIT_WORKERS = 2;

std::string num(double x)
{
    char b[40];
    snprintf(b, sizeof b, "%.17g", x);
    return b;
}
std::string fixed(double x, int digits)
{
    char b[40];
    snprintf(b, sizeof b, "%.*f", digits, x);
    return b;
}

struct StateBox {
    dragon_state_t *s = nullptr;
    StateBox() = default;
    explicit StateBox(int n) : s(dragon_state_alloc(n)) {}
    StateBox(const StateBox &) = delete;
    StateBox &operator=(const StateBox &) = delete;
    ~StateBox() { dragon_state_free(s); }
    bool reset(int n)
    {
        dragon_state_free(s);
        s = dragon_state_alloc(n);
        return s != nullptr;
    }
};

// One draw: a model and its JSON (exact short decimals, so the model the solver
// answered for is the one the verifier reads).
struct Draw {
    dragon_model_t m = dragon_model_default();
    std::string model_json;
    /// a random path model: the case it was loaded from (the model points into it)
    std::shared_ptr<dragon_case_t> pc;
    double radius = 4.5, ratio = 2;  // U-turn
    std::string claim_json, source;
};

struct Gen {
    std::mt19937_64 rng;
    explicit Gen(std::uint64_t seed) : rng(seed) {}
    double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
    int ui(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }
    bool chance(double p) { return u(0, 1) < p; }

    // benches log-uniform in [lo, 400]
    int benches(int lo = 1) { return std::min(400, (int)std::floor(std::exp(u(std::log((double)lo), std::log(401.0))))); }

    bool model(Draw &d, int min_benches, double pitch_lo = 0.31, double pitch_hi = 1.5)
    {
        double p = std::round(u(pitch_lo, pitch_hi) * 1e4) / 1e4, v = std::round(u(0.1, 3.0) * 1e3) / 1e3;
        int n = benches(min_benches), st = ui(4, 40);
        d.m = dragon_model_default();
        d.m.pitch = p;
        d.m.head_speed = v;
        d.m.benches = n;
        d.m.start_turn = st;
        d.model_json = "{\"pitch\":" + fixed(p, 4) + ",\"head_speed\":" + fixed(v, 3) + ",\"benches\":" + std::to_string(n) +
                       ",\"start_turn\":" + std::to_string(st) + "}";
        return dragon_model_check(&d.m, nullptr, 0, nullptr, 0) == DRAGON_OK;
    }

    // the last instant the solver still solves the spiral chain (the head near the
    // centre, link angles near pi): bisection on success, from the centre time
    double domain_end(const dragon_model_t &m)
    {
        StateBox st(m.benches);
        double th0 = dragon_model_theta_start(&m), S0;
        double b = m.pitch / (2 * M_PI);
        S0 = dragon_spiral_arclength(b, th0);
        double lo = 0, hi = S0 / m.head_speed;
        if (dragon_state_at_time(&m, hi, st.s) == DRAGON_OK) return hi;
        for (int i = 0; i < 60 && hi - lo > 1e-9 * hi; ++i) {
            double mid = 0.5 * (lo + hi);
            st.s->valid = 0;
            if (dragon_state_at_time(&m, mid, st.s) == DRAGON_OK) lo = mid;
            else hi = mid;
        }
        return lo;
    }

    // an instant to ask about: uniform, before the start, at the domain limit, or
    // at the solver's collision bracket (its ends and one ulp around them)
    double instant(const dragon_model_t &m, double t_end, std::string &why)
    {
        double r = u(0, 1);
        if (r < 0.45) { why = "uniform"; return u(0, t_end); }
        if (r < 0.6) { why = "before the start (t < 0)"; return -u(0, 50); }
        if (r < 0.75) { why = "next to the domain limit"; return t_end * (1 - std::pow(10.0, -u(2, 9))); }
        return bracket_instant(m, t_end, why);
    }
    // an end of the solver's collision bracket, or one ulp around it (a bracket that is
    // the chain jumping is no contact: uniform then), else uniform in [0, t_end]
    double bracket_instant(const dragon_model_t &m, double t_end, std::string &why)
    {
        dragon_collision_t hit;
        if (m.benches >= 3 && dragon_collide_first(&m, 0, t_end, 1e-9, &hit) == DRAGON_OK && hit.jump < 0) {
            double t = chance(0.5) ? hit.t_lo : hit.t_hi;
            int k = ui(-1, 1);
            why = std::string("at the solver's collision bracket") + (k ? " +- 1 ulp" : "");
            return k < 0 ? std::nextafter(t, -INFINITY) : k > 0 ? std::nextafter(t, INFINITY) : t;
        }
        why = "uniform";
        return u(0, t_end);
    }

    std::vector<int> handles(int n_handles)
    {
        std::vector<int> h;
        if (n_handles <= 40) {
            for (int i = 0; i < n_handles; ++i) h.push_back(i);
            return h;
        }
        h = {0, n_handles - 1};
        while ((int)h.size() < 40) h.push_back(ui(1, n_handles - 2));
        std::sort(h.begin(), h.end());
        h.erase(std::unique(h.begin(), h.end()), h.end());
        return h;
    }
    static std::string state_handles(const dragon_state_t *s, const std::vector<int> &h)
    {
        std::string o = "[";
        for (size_t i = 0; i < h.size(); ++i)
            o += (i ? "," : "") + std::string("{\"index\":") + std::to_string(h[i]) + ",\"x\":" + num(s->x[h[i]]) +
                 ",\"y\":" + num(s->y[h[i]]) + ",\"speed\":" + num(s->speed[h[i]]) + "}";
        return o + "]";
    }

    bool uturn_model(Draw &d)
    {
        if (!model(d, 1, 1.0, 2.0)) return false;
        d.radius = std::round(u(2, 8) * 100) / 100;
        d.ratio = std::round(u(0.5, 4) * 100) / 100;
        dragon_uturn_t ut;
        // the circle must lie inside the start of the spiral (the loader's rule)
        if (!(d.radius < 0.999 * d.m.pitch * d.m.start_turn)) return false;
        return dragon_uturn_init(d.m.pitch, d.radius, d.ratio, &ut) == DRAGON_OK;
    }

    // a random troupe on a random path (audit.h, --paths random), loaded from its JSON
    // so that the solver's doubles are the decimals the verifier reads
    bool path_model(Draw &d, double max_sweep = 3.0)
    {
        int n = benches(1);
        bool mixed = chance(0.6);
        std::string lens, wids;
        double need = 0, wmax = 0.3;
        double L0 = std::round(u(1.2, 3.5) * 100) / 100, W0 = std::round(u(0.2, 0.5) * 100) / 100;
        for (int k = 0; k < n; ++k) {
            double L = mixed ? std::round(u(1.2, 3.5) * 100) / 100 : L0, W = mixed ? std::round(u(0.2, 0.5) * 100) / 100 : W0;
            lens += (k ? "," : "") + fixed(L, 2);
            wids += (k ? "," : "") + fixed(W, 2);
            need += L - 0.55;
            wmax = std::max(wmax, W);
        }
        double v = std::round(u(0.1, 3.0) * 1e3) / 1e3;
        std::string pieces;
        double len = 0;
        int np = ui(1, 12);
        bool sp = chance(0.25);
        if (sp) {
            // a first spiral, inward: pitch above the widest bench
            double pitch = std::round(u(wmax + 0.2, 2.0) * 1e3) / 1e3, from = std::round(u(20, 80) * 1e3) / 1e3;
            double to = std::round((from - u(5, 15)) * 1e3) / 1e3, b = pitch / (2 * M_PI);
            auto S = [&](double th) { return dragon_spiral_arclength(b, th); };
            pieces = "{\"spiral\":{\"pitch\":" + fixed(pitch, 3) + ",\"from\":" + fixed(from, 3) + ",\"to\":" + fixed(to, 3) + "}}";
            len += S(from) - S(to);
        }
        // lines and arcs until the troupe fits with room to move
        for (int i = 0; i < np || len < need + 5; ++i) {
            if (i > 200) return false;
            std::string pc;
            if (chance(0.5)) {
                double l = std::round(u(0.5, 30) * 100) / 100;
                len += l;
                pc = "{\"line\":{\"length\":" + fixed(l, 2) + "}}";
            } else {
                double r = std::round((chance(0.15) ? u(0.3, 1.5) : u(1.5, 12)) * 100) / 100, w = std::round(u(0.2, max_sweep) * 1e3) / 1e3;
                if (chance(0.5)) w = -w;
                len += r * std::fabs(w);
                pc = "{\"arc\":{\"radius\":" + fixed(r, 2) + ",\"sweep\":" + fixed(w, 3) + "}}";
            }
            pieces += (pieces.empty() ? "" : ",") + pc;
        }
        double head = std::round((need + u(0.5, std::max(1.0, len - need - 0.5))) * 100) / 100;
        if (!(head <= len - 0.01)) head = std::floor(len * 100 - 1) / 100;
        d.model_json = "{\"head_speed\":" + fixed(v, 3) + ",\"lengths\":[" + lens + "],\"widths\":[" + wids + "],\"path\":{\"start\":[" +
                       fixed(u(-20, 20), 2) + "," + fixed(u(-20, 20), 2) + "],\"heading\":" + fixed(u(-3, 3), 3) + ",\"pieces\":[" + pieces +
                       "],\"head\":" + fixed(head, 2) + "}}";
        std::string text = "{\"id\":\"audit\",\"model\":" + d.model_json + ",\"claim\":{\"kind\":\"safe_until\",\"time\":0}}";
        auto c = std::shared_ptr<dragon_case_t>(new dragon_case_t(), [](dragon_case_t *p) { dragon_case_free(p); delete p; });
        dragon_error_t e;
        if (dragon_case_load_string(text.data(), text.size(), "audit", c.get(), &e) != DRAGON_OK) return false;
        d.pc = c;
        d.m = c->model;
        return true;
    }
    // an instant on a path model: uniform over the time range, near its end, or at
    // the solver's collision bracket
    double path_instant(const dragon_model_t &m, std::string &why)
    {
        double t0, t1;
        dragon_model_time_range(&m, &t0, &t1);
        double r = u(0, 1);
        if (r < 0.55) { why = "uniform"; return u(0, t1); }
        if (r < 0.7) { why = "next to the path's end"; return t1 * (1 - std::pow(10.0, -u(2, 9))); }
        return bracket_instant(m, t1, why);
    }
    bool path_state(Draw &d, int min_benches, double &t, std::string &why, StateBox &st)
    {
        if (!path_model(d) || d.m.benches < min_benches) return false;
        t = path_instant(d.m, why);
        return st.reset(d.m.benches) && dragon_state_at_time(&d.m, t, st.s) == DRAGON_OK;
    }
    bool draw_path(const std::string &kind, Draw &d)
    {
        double t;
        std::string why;
        StateBox st;
        if (kind == "state") {
            if (!path_state(d, 1, t, why, st)) return false;
            d.claim_json = "{\"kind\":\"state\",\"time\":" + num(t) + ",\"tolerance\":1e-9,\"handles\":" +
                           state_handles(st.s, handles(st.s->n_handles)) + "}";
            d.source = "a random path: state at an instant " + why;
            return true;
        }
        if (kind == "collision_at") return path_state(d, 3, t, why, st) && closest_pair_claim(d, st, t, why, "a random path: ");
        if (kind == "first_collision") {
            // sweeps up to 6 rad: loops, so that paths cross themselves and troupes collide
            if (!path_model(d, 6.0) || d.m.benches < 3) return false;
            double t0, t1;
            dragon_model_time_range(&d.m, &t0, &t1);
            dragon_collision_t hit;
            // a jump of the chain is no contact: the solver says so, and such draws are declined
            if (dragon_collide_first(&d.m, 0, t1, 1e-9, &hit) != DRAGON_OK || !(hit.t_hi > 0) || hit.jump >= 0) return false;
            double lo = hit.t_lo - 1e-9, hi = hit.t_hi + 1e-9;
            d.claim_json = "{\"kind\":\"first_collision\",\"time\":" + num(0.5 * (lo + hi)) + ",\"tolerance\":" +
                           num(0.5 * (hi - lo)) + ",\"pair\":[" + std::to_string(hit.k) + "," + std::to_string(hit.m) + "]}";
            d.source = "a random path: the solver's first collision bracket [" + num(hit.t_lo) + ", " + num(hit.t_hi) + "] s";
            return true;
        }
        // max_head_speed over [0, w]: w keeps the head on the path up to 2.5 m/s
        if (!path_model(d)) return false;
        double t0, t1;
        dragon_model_time_range(&d.m, &t0, &t1);
        double room = (d.m.path->s_end - d.m.path_head) / 2.5, w = std::floor(u(0.3, 1.0) * room * 100) / 100;
        if (!(w > 0.5)) return false;
        dragon_maxspeed_t ms;
        if (dragon_path_speed_limit(&d.m, d.m.path, d.m.path_head, 0, w, 0.05, 2.0, &ms) != DRAGON_OK || !(ms.speed_hi > ms.speed_lo) ||
            !(ms.speed_hi < 2.5))
            return false;
        double a = ms.speed_lo * (1 - 1e-9), b = ms.speed_hi * (1 + 1e-9);
        d.claim_json = "{\"kind\":\"max_head_speed\",\"speed\":" + num(0.5 * (a + b)) + ",\"tolerance\":" + num(0.5 * (b - a)) +
                       ",\"limit\":2,\"window\":[0," + fixed(w, 2) + "]}";
        d.source = "a random path: the solver's head-speed limit bracket [" + num(ms.speed_lo) + ", " + num(ms.speed_hi) + "] m/s";
        return true;
    }

    // ---- the kinds: false = the solver declined (draw again) ----
    // a model of at least min_benches benches, an instant as `instant` draws it, and
    // the solver's state there
    bool model_state(Draw &d, int min_benches, double &t, std::string &why, StateBox &st)
    {
        if (!model(d, min_benches)) return false;
        t = instant(d.m, domain_end(d.m), why);
        return st.reset(d.m.benches) && dragon_state_at_time(&d.m, t, st.s) == DRAGON_OK;
    }
    bool state(Draw &d)
    {
        double t;
        std::string why;
        StateBox st;
        if (!model_state(d, 1, t, why, st)) return false;
        d.claim_json = "{\"kind\":\"state\",\"time\":" + num(t) + ",\"tolerance\":1e-9,\"handles\":" +
                       state_handles(st.s, handles(st.s->n_handles)) + "}";
        d.source = "state at an instant " + why;
        return true;
    }
    // collision_at on the closest non-adjacent pair of a drawn state: its margin's sign
    bool closest_pair_claim(Draw &d, StateBox &st, double t, const std::string &why, const char *source_prefix)
    {
        dragon_pair_margin_t pm;
        if (dragon_state_min_margin(&d.m, st.s, INFINITY, &pm) != DRAGON_OK || pm.k < 0) return false;
        d.claim_json = "{\"kind\":\"collision_at\",\"time\":" + num(t) + ",\"pair\":[" + std::to_string(pm.k) + "," +
                       std::to_string(pm.m) + "],\"collides\":" + (pm.margin < 0 ? "true" : "false") + "}";
        d.source = source_prefix + std::string("the closest pair's margin sign (") + num(pm.margin) + " m) at an instant " + why;
        return true;
    }
    bool collision_at(Draw &d)
    {
        double t;
        std::string why;
        StateBox st;
        return model_state(d, 3, t, why, st) && closest_pair_claim(d, st, t, why, "");
    }
    bool first_collision(Draw &d)
    {
        if (!model(d, 3)) return false;
        double t_end = domain_end(d.m);
        dragon_collision_t hit;
        if (dragon_collide_first(&d.m, 0, t_end, 1e-9, &hit) != DRAGON_OK || !(hit.t_hi > 0)) return false;
        // the bracket to the tolerance asked for: each end moved out by it (the lower
        // end may lie within 1e-13 m of the contact, closer than a proof of safety
        // up to it can resolve)
        double lo = hit.t_lo - 1e-9, hi = hit.t_hi + 1e-9;
        d.claim_json = "{\"kind\":\"first_collision\",\"time\":" + num(0.5 * (lo + hi)) + ",\"tolerance\":" +
                       num(0.5 * (hi - lo)) + ",\"pair\":[" + std::to_string(hit.k) + "," + std::to_string(hit.m) + "]}";
        d.source = "the solver's first collision bracket [" + num(hit.t_lo) + ", " + num(hit.t_hi) + "] s";
        return true;
    }
    bool min_pitch(Draw &d)
    {
        if (!model(d, 12)) return false;
        double R = std::round(u(2, 8) * 100) / 100;
        // declined when the range's lowest pitch is already feasible (or its run fails):
        // that run is the scan's first sample, so it decides alone what the whole scan
        // would (dragon_pitch_min returns lo_feasible, or that sample's error)
        dragon_model_t m0 = d.m;
        m0.pitch = 0.31;
        dragon_feasibility_t f0;
        if (dragon_model_check(&m0, nullptr, 0, nullptr, 0) != DRAGON_OK || dragon_pitch_feasible(&m0, R, 1e-6, &f0) != DRAGON_OK ||
            f0.feasible)
            return false;
        dragon_pitch_result_t pr;
        if (dragon_pitch_min(&d.m, R, 0.31, 1.5, 24, 1e-5, &pr) != DRAGON_OK || pr.lo_feasible) return false;
        double lo = std::max(0.31, std::floor((pr.pitch_lo - 0.02) * 1e4) / 1e4);
        double hi = std::min(1.5, std::ceil((pr.pitch_hi + 0.02) * 1e4) / 1e4);
        // to the tolerance asked for (1e-5 m), each end moved out by it: pitch_hi is
        // feasible by a clearance that vanishes at the critical pitch (a tangency)
        double a = pr.pitch_lo - 1e-5, b = pr.pitch_hi + 1e-5;
        d.claim_json = "{\"kind\":\"min_pitch\",\"pitch\":" + num(0.5 * (a + b)) + ",\"tolerance\":" + num(0.5 * (b - a)) +
                       ",\"radius\":" + fixed(R, 2) + ",\"range\":[" + fixed(lo, 4) + "," + fixed(hi, 4) + "]}";
        d.source = "the solver's minimum-pitch bracket [" + num(pr.pitch_lo) + ", " + num(pr.pitch_hi) + "] m for radius " +
                   fixed(R, 2) + " m (scan of [0.31, 1.5], " + std::to_string(pr.n_flips) + " feasibility change(s))";
        return true;
    }
    bool uturn_state(Draw &d)
    {
        if (!uturn_model(d)) return false;
        dragon_uturn_t ut;
        dragon_uturn_init(d.m.pitch, d.radius, d.ratio, &ut);
        double t = chance(0.2) ? std::round(u(-100, 100)) : u(-100, 100);  // whole seconds too, as the contest asks
        StateBox st(d.m.benches);
        if (dragon_uturn_state_at_time(&d.m, &ut, t, st.s) != DRAGON_OK) return false;
        d.claim_json = "{\"kind\":\"state\",\"path\":\"uturn\",\"radius\":" + fixed(d.radius, 2) + ",\"ratio\":" +
                       fixed(d.ratio, 2) + ",\"time\":" + num(t) + ",\"tolerance\":1e-7,\"handles\":" +
                       state_handles(st.s, handles(st.s->n_handles)) + "}";
        d.source = "U-turn state";
        return true;
    }
    bool max_head_speed(Draw &d)
    {
        if (!uturn_model(d)) return false;
        dragon_uturn_t ut;
        dragon_uturn_init(d.m.pitch, d.radius, d.ratio, &ut);
        double w0 = std::round(u(5, 100)), w1 = std::round(u(5, 100));
        dragon_maxspeed_t ms;
        dragon_model_t m = d.m;
        if (dragon_uturn_speed_limit(&m, &ut, -w0, w1, 0.05, 2.0, &ms) != DRAGON_OK || !(ms.speed_hi > ms.speed_lo)) return false;
        // the bracket widened by 1e-9 relative: its upper end is limit / (a ratio the
        // solver attained), which a proof cannot separate from the true limit when the
        // peak is exactly that sample; 1e-9 is far above the verifier's radii there
        double a = ms.speed_lo * (1 - 1e-9), b = ms.speed_hi * (1 + 1e-9);
        d.claim_json = "{\"kind\":\"max_head_speed\",\"speed\":" + num(0.5 * (a + b)) + ",\"tolerance\":" + num(0.5 * (b - a)) +
                       ",\"limit\":2,\"window\":[" + fixed(-w0, 0) + "," + fixed(w1, 0) + "],\"pitch\":" + fixed(d.m.pitch, 4) +
                       ",\"radius\":" + fixed(d.radius, 2) +
                       ",\"ratio\":" + fixed(d.ratio, 2) + "}";
        d.source = "the solver's head-speed limit bracket [" + num(ms.speed_lo) + ", " + num(ms.speed_hi) + "] m/s";
        return true;
    }
    bool draw(const std::string &kind, Draw &d)
    {
        if (kind == "state") return state(d);
        if (kind == "collision_at") return collision_at(d);
        if (kind == "first_collision") return first_collision(d);
        if (kind == "min_pitch") return min_pitch(d);
        if (kind == "uturn_state") return uturn_state(d);
        return max_head_speed(d);
    }
};

std::string jstr(const std::string &s)
{
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') { o += '\\'; o += c; }
        else if ((unsigned char)c < 0x20) { char b[8]; snprintf(b, sizeof b, "\\u%04x", c); o += b; }
        else o += c;
    }
    return o + "\"";
}

}  // namespace

int run_audit(const AuditOptions &o, FILE *out)
{
    const bool on_paths = o.paths == "random";
    if (!o.paths.empty() && !on_paths) {
        std::fprintf(stderr, "dragon-verify: error: --paths: must be 'random' (got '%s')\n", o.paths.c_str());
        return 2;
    }
    const std::vector<std::string> &known = on_paths ? audit_path_kinds() : audit_kinds();
    std::vector<std::string> kinds = o.kinds.empty() ? known : o.kinds;
    for (const std::string &k : kinds)
        if (std::find(known.begin(), known.end(), k) == known.end()) {
            std::fprintf(stderr, "dragon-verify: error: --kinds: unknown kind '%s'%s\n", k.c_str(),
                         on_paths && std::find(audit_kinds().begin(), audit_kinds().end(), k) != audit_kinds().end()
                             ? " with --paths random (min_pitch and uturn_state are questions about the spiral)"
                             : "");
            return 2;
        }
    Gen g(o.seed);
    Options opt;
    opt.budget_seconds = o.budget_seconds;
    opt.reuse = o.cert_dir.empty();  // a certificate holds its whole proof
    opt.time_shift = o.cert_dir.empty();  // and boxes the checker can re-prove pair by pair (main.cpp)
    long cert = 0, ref = 0, und = 0, declined = 0;
    auto t0 = Clock::now();
    std::string js = "[";
    bool made_dir = false;
    Progress pg;
    pg.label = "audit";
    pg.begin_phase(std::to_string(o.n) + " claims (seed " + std::to_string((unsigned long long)o.seed) + ")");
    ProgressLine line(o.progress ? &pg : nullptr, stderr);
    auto say = [&](const std::string &t) { line.print(out, t); };
    // Drawing is sequential (one generator; whether a draw is declined depends on the
    // solver, and the next draw on how many were), deciding is not: the claims drawn
    // are decided by AUDIT_WORKERS threads while the next are drawn, and reported in
    // their order. The claims and the order of the output are those of one claim after
    // the other; so are the verdicts unless --budget binds (a claim's budget is wall
    // time, and it now shares the cores with another claim and the drawing).
    struct Job {
        long i = 0;
        std::string kind, id, text, early;  // early: the draw's own UNDECIDED line, when it failed
        Outcome oc;
        bool loaded = false, done = false;
    };
    std::vector<std::unique_ptr<Job>> jobs((size_t)std::max(0L, o.n));
    std::mutex mu;
    std::condition_variable cv;
    std::deque<long> queue;
    bool drawing_done = false;
    long next_report = 0, n_js = 0;
    // under mu: report every finished claim that is next in order
    auto report_ready = [&] {
        while (next_report < o.n && jobs[(size_t)next_report] && jobs[(size_t)next_report]->done) {
            Job &j = *jobs[(size_t)next_report];
            const long i = j.i;
            if (!j.early.empty()) {
                ++und;
                say(j.early);
                pg.add(1.0 / (double)o.n, 0, 0);
            } else {
                const Outcome &oc = j.oc;
                if (oc.verdict == Verdict::CERTIFIED) ++cert;
                else if (oc.verdict == Verdict::UNDECIDED) {
                    ++und;
                    say("UNDECIDED  " + j.id + ": " + oc.sentence + "\n");
                } else {
                    ++ref;
                    if (!made_dir) {
                        mkdir(o.out_dir.c_str(), 0777);  // an existing folder is fine; a failure shows at the write
                        made_dir = true;
                    }
                    std::string path = o.out_dir + "/" + j.id + ".json";
                    std::string body = j.text.substr(0, j.text.size() - 1) + ",\"expect\":\"certified\"}\n";
                    char why[256] = "";
                    bool wrote = dragon_output_write_all(path.c_str(), body.data(), body.size(), why, sizeof why) == DRAGON_OK;
                    say("REFUTED    " + j.id + ": " + oc.sentence + " [" + (wrote ? path : std::string("not written: ") + why) + "]\n");
                }
                pg.add(1.0 / (double)o.n, 0, 0);
                pg.set_detail(std::to_string(i + 1) + "/" + std::to_string(o.n) + " claims, " + std::to_string(ref) + " refuted, " +
                              std::to_string(und) + " undecided");
                if (o.json) {
                    js += std::string(n_js++ ? "," : "") + "\n{\"claim\":" + j.text + ",\"verdict\":\"" + verdict_name(oc.verdict) +
                          "\",\"reason\":" + jstr(oc.sentence) + ",\"seconds\":" + fixed(oc.seconds, 3) + "}";
                }
            }
            jobs[(size_t)next_report].reset();
            ++next_report;
        }
    };
    auto worker = [&] {
        for (;;) {
            long i;
            {
                std::unique_lock<std::mutex> g(mu);
                cv.wait(g, [&] { return !queue.empty() || drawing_done; });
                if (queue.empty()) break;
                i = queue.front();
                queue.pop_front();
            }
            cv.notify_all();  // the drawing thread may be waiting for room
            Job &j = *jobs[(size_t)i];
            dragon_case_t c;
            dragon_error_t e;
            if (dragon_case_load_string(j.text.data(), j.text.size(), j.id.c_str(), &c, &e) != DRAGON_OK) {
                // the generator wrote something the loader refuses: a bug of the audit itself
                char buf[800];
                j.early = "UNDECIDED  " + j.id + ": the loader refused the drawn claim: " + dragon_error_format(&e, buf, sizeof buf) + "\n";
            } else {
                j.oc = decide_case(c, opt);
                if (!o.cert_dir.empty() && (j.oc.verdict == Verdict::CERTIFIED || j.oc.verdict == Verdict::REFUTED)) {
                    const std::string body = certificate_json(c, j.id, j.text, j.oc), path = o.cert_dir + "/" + certificate_name(j.id);
                    char why[512] = "";
                    if (dragon_output_write_all(path.c_str(), body.data(), body.size(), why, sizeof why) != DRAGON_OK)
                        j.oc.sentence += std::string(" [certificate not written: ") + why + "]";
                }
                dragon_case_free(&c);
            }
            std::lock_guard<std::mutex> g(mu);
            j.done = true;
            report_ready();
        }
        flint_cleanup();
    };
    const int n_workers = std::max(1, std::min(AUDIT_WORKERS, (int)std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    struct JoinGuard {  // an exception while drawing still ends and joins the workers
        std::vector<std::thread> &pool;
        std::mutex &mu;
        std::condition_variable &cv;
        bool &drawing_done;
        ~JoinGuard()
        {
            {
                std::lock_guard<std::mutex> gl(mu);
                drawing_done = true;
            }
            cv.notify_all();
            for (std::thread &t : pool)
                if (t.joinable()) t.join();
        }
    } join_guard{pool, mu, cv, drawing_done};
    for (int w = 0; w < n_workers; ++w) pool.emplace_back(worker);
    for (long i = 0; i < o.n; ++i) {
        auto job = std::make_unique<Job>();
        job->i = i;
        job->kind = kinds[(size_t)i % kinds.size()];
        Draw d;
        bool ok = false;
        const int max_tries = on_paths ? 400 : 50;  // random paths collide less often than spirals
        for (int tries = 0; tries < max_tries && !(ok = on_paths ? g.draw_path(job->kind, d) : g.draw(job->kind, d)); ++tries) ++declined;
        if (!ok) {
            job->early = "UNDECIDED  audit " + std::to_string(i) + " (" + job->kind + "): the solver declined " +
                         std::to_string(max_tries) + " draws in a row\n";
        } else {
            job->id = "audit-" + std::to_string(o.seed) + "-" + std::to_string(i) + "-" + job->kind;
            job->text = "{\"id\":" + jstr(job->id) + ",\"source\":" +
                        jstr("dragon-verify --audit, seed " + std::to_string(o.seed) + ", claim " + std::to_string(i) + ": " + d.source) +
                        ",\"model\":" + d.model_json + ",\"claim\":" + d.claim_json + "}";
        }
        std::unique_lock<std::mutex> gl(mu);
        cv.wait(gl, [&] { return queue.size() < (size_t)(2 * n_workers); });  // a few drawn ahead, not all of them
        const bool decide = job->early.empty();
        job->done = !decide;
        jobs[(size_t)i] = std::move(job);
        if (decide) queue.push_back(i);
        else report_ready();
        gl.unlock();
        cv.notify_all();
    }
    {
        std::lock_guard<std::mutex> gl(mu);
        drawing_done = true;
    }
    cv.notify_all();
    for (std::thread &t : pool) t.join();  // (the guard then has nothing left to join)
    double T = std::chrono::duration<double>(Clock::now() - t0).count();
    if (o.json) line.print(out, js + "\n]\n");
    char sum[256];
    std::snprintf(sum, sizeof sum, "audit: %ld claims, %ld certified, %ld refuted, %ld undecided in %.1f s (seed %llu)\n", o.n, cert, ref,
                  und, T, (unsigned long long)o.seed);
    line.print(o.json ? stderr : out, sum);
    if (declined) line.print(stderr, "audit: " + std::to_string(declined) + " draws the solver declined were drawn again\n");
    return ref ? 1 : 0;
}

}  // namespace dv
