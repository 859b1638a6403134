// claims.cpp - the dispatch to one decision procedure per claim kind (claims_*.cpp),
// and --tighten.
#include "claims_common.h"
#include "decimal.h"
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace dv {

const char *verdict_name(Verdict v)
{
    switch (v) {
    case Verdict::CERTIFIED: return "CERTIFIED";
    case Verdict::REFUTED: return "REFUTED";
    default: return "UNDECIDED";
    }
}

std::string json_escape(const std::string &s)
{
    std::string o;
    for (char ch : s) {
        if (ch == '"' || ch == '\\') { o += '\\'; o += ch; }
        else if ((unsigned char)ch < 0x20) { char b[8]; snprintf(b, sizeof b, "\\u%04x", ch); o += b; }
        else o += ch;
    }
    return o;
}

using namespace cl;

Outcome decide_case(const dragon_case_t &c, const Options &opt)
{
    Ctx X{c, opt, Clock::now()};
    Outcome o;
    try {
        // every number the case gives (or defaults) must have its exact text: the
        // deciders read texts, and one without would be no number at all
        const struct { const dragon_number_t *n; const char *field; } nums[] = {
            {&c.model_text.pitch, "model.pitch"}, {&c.model_text.head_speed, "model.head_speed"},
            {&c.model_text.head_length, "model.head_length"}, {&c.model_text.body_length, "model.body_length"},
            {&c.model_text.width, "model.width"}, {&c.model_text.handle_inset, "model.handle_inset"},
            {&c.time, "claim.time"}, {&c.tolerance, "claim.tolerance"}, {&c.pitch, "claim.pitch"},
            {&c.radius, "claim.radius"}, {&c.ratio, "claim.ratio"}, {&c.length, "claim.length"}, {&c.speed, "claim.speed"},
            {&c.limit, "claim.limit"}, {&c.r1, "claim.r1"}, {&c.r2, "claim.r2"}, {&c.range[0], "claim.range[0]"},
            {&c.range[1], "claim.range[1]"}, {&c.window[0], "claim.window[0]"}, {&c.window[1], "claim.window[1]"},
            {&c.from, "claim.from"}};
        Ball probe;
        for (const auto &q : nums)
            if (q.n->present) need_decimal(probe.v, *q.n, q.field, 64);
        if (c.model_text.tail_length.present) need_decimal(probe.v, c.model_text.tail_length, "model.tail_length", 64);
        for (int k = 0; k < c.model.benches; ++k) {
            if (c.model_text.lengths) need_decimal(probe.v, c.model_text.lengths[k], ("model.lengths[" + std::to_string(k) + "]").c_str(), 64);
            if (c.model_text.widths) need_decimal(probe.v, c.model_text.widths[k], ("model.widths[" + std::to_string(k) + "]").c_str(), 64);
        }
        for (int i = 0; i < c.n_handles; ++i) {
            const dragon_handle_claim_t &h = c.handles[i];
            const std::string at = "claim.handles[" + std::to_string(i) + "].";
            if (h.x.present) need_decimal(probe.v, h.x, (at + "x").c_str(), 64);
            if (h.y.present) need_decimal(probe.v, h.y, (at + "y").c_str(), 64);
            if (h.speed.present) need_decimal(probe.v, h.speed, (at + "speed").c_str(), 64);
        }
        switch (c.kind) {
        case DRAGON_CLAIM_STATE: o = decide_state(X); break;
        case DRAGON_CLAIM_COLLISION_AT: o = decide_collision_at(X); break;
        case DRAGON_CLAIM_SAFE_UNTIL: o = decide_safe_until(X); break;
        case DRAGON_CLAIM_FIRST_COLLISION: o = decide_first_collision(X); break;
        case DRAGON_CLAIM_MIN_PITCH: o = decide_min_pitch(X); break;
        case DRAGON_CLAIM_UTURN: o = decide_uturn(X); break;
        case DRAGON_CLAIM_MAX_HEAD_SPEED: o = decide_max_head_speed(X); break;
        default:
            o.sentence = std::string("claims of kind \"") + dragon_claim_kind_name(c.kind) +
                         "\" are not implemented in this version of dragon-verify";
            break;
        }
    } catch (const DecimalError &e) {
        // a number the proof needs could not be read exactly: no verdict from it
        o = Outcome();
        o.sentence = std::string("cannot read a number exactly: ") + e.what() +
                     "; write it as a plain decimal (digits, '.', exponent) to decide the claim";
    }
    if (o.witness_json.empty()) o.witness_json = "null";
    // the certificate's members: the decision's own (o.cert_json, e.g. pitch boxes), then the sweeps
    auto members = [&o](const char *name, const std::vector<std::string> &items) {
        if (items.empty()) return;
        o.cert_json += std::string(o.cert_json.empty() ? "" : ",") + "\"" + name + "\":[";
        for (size_t i = 0; i < items.size(); ++i) o.cert_json += (i ? "," : "") + items[i];
        o.cert_json += "]";
    };
    members("sweeps", X.cert_sweeps);
    members("pitch_sweeps", X.cert_pitch_sweeps);
    members("covers", X.cert_covers);
    o.seconds = X.elapsed();
    for (const std::string &id : X.reused)
        if (("," + o.reused_from + ",").find("," + id + ",") == std::string::npos) o.reused_from += (o.reused_from.empty() ? "" : ",") + id;
    return o;
}

namespace {
// a decimal text of v rounded down (dir < 0) or up (dir > 0) at j decimals
std::string round_decimal(double v, int j, int dir)
{
    double sc = std::pow(10.0, j);
    double n = dir < 0 ? std::floor(v * sc) : std::ceil(v * sc);
    char b[64];
    snprintf(b, sizeof b, "%.*f", j, n / sc);
    return b;
}
// false when the text does not fit (it would be cut: a different number)
bool set_number(dragon_number_t &n, const std::string &text)
{
    if (text.size() >= sizeof n.text) return false;
    n.present = 1;
    snprintf(n.text, sizeof n.text, "%s", text.c_str());
    n.value = std::strtod(n.text, nullptr);
    return true;
}
}  // namespace

namespace {
// The tightened claim's width: half = 0.3 tol, its ends rounded outward at j
// decimals with 10^-j <= tol / 10, so that hi - lo <= 0.6 tol + 0.2 tol < tol
// (checked exactly after rounding). tol 1e-12 gives the 13 decimals of --tighten.
int bracket_decimals(double tol)
{
    int j = (int)std::ceil(-std::log10(tol) - 1e-9) + 1;
    return std::max(1, std::min(40, j));
}
}  // namespace

namespace {
Outcome tighten_inner(const dragon_case_t &c0, const Options &opt, std::string *interval, TightenInfo &I);
}

Outcome tighten_case(const dragon_case_t &c0, const Options &opt, std::string *interval, TightenInfo *info)
{
    TightenInfo local;
    try {
        return tighten_inner(c0, opt, interval, info ? *info : local);
    } catch (const DecimalError &e) {  // a number the candidate search needs could not be read exactly
        Outcome o;
        o.witness_json = "null";
        o.sentence = std::string("cannot read a number exactly: ") + e.what();
        return o;
    }
}

namespace {
Outcome tighten_inner(const dragon_case_t &c0, const Options &opt, std::string *interval, TightenInfo &I)
{
    Outcome o;
    o.witness_json = "null";
    dragon_case_t c = c0;  // shallow copy: handles are not used by these kinds
    std::string lo, hi;
    const std::string tol_text = I.tolerance.empty() ? "1e-12" : I.tolerance;
    const double tol = std::strtod(tol_text.c_str(), nullptr);
    bool tol_ok = false;
    // in (0, 1], exactly: 0 < tol and tol - 1 <= 0 on the decimal text
    const bool in_range = decimal_cmp_scaled(tol_text.c_str(), 1, "0", &tol_ok) > 0 && tol_ok &&
                          decimal_cmp_scaled(tol_text.c_str(), 1, "1", &tol_ok) <= 0 && tol_ok;
    if (!in_range || !(tol > 0)) {
        o.sentence = "the bracket's tolerance '" + tol_text + "' is not a decimal in (0, 1]";
        return o;
    }
    const int digits = bracket_decimals(tol);
    // the bracket: the high-precision candidate (tangency.h) +- 0.3 tol, rounded
    // outward at `digits` decimals; the solver's own bracket at 9 or 10 decimals when
    // there is no candidate (then it may be wider than tol: said below)
    auto around = [&](const arb_t x) {
        Ball a, h;
        arb_set_d(h.v, 0.3 * tol);
        arb_sub(a.v, x, h.v, 192);
        lo = decimal_round(a.v, digits, -1);
        arb_add(a.v, x, h.v, 192);
        hi = decimal_round(a.v, digits, +1);
    };
    if (c.kind == DRAGON_CLAIM_FIRST_COLLISION) {
        dragon_collision_t hit;
        double to = 0;
        if (c.model.path) dragon_model_time_range(&c.model, nullptr, &to);
        else to = 0.999 * dragon_spiral_arclength(dragon_model_b(&c.model), dragon_model_theta_start(&c.model)) / c.model.head_speed;
        dragon_status st = dragon_collide_first(&c.model, 0, to, 1e-10, &hit);
        if (st != DRAGON_OK) {
            char b[160];
            std::snprintf(b, sizeof b, "%.6g s", to);
            I.no_answer = st == DRAGON_E_NOTFOUND || st == DRAGON_E_DOMAIN;
            o.sentence = st == DRAGON_E_NOTFOUND ? std::string("no collision: the solver finds none before the head leaves the model at t = ") + b +
                                                       " (a solver's finding, not proven; a safe_until claim to that instant would prove it)"
                         : st == DRAGON_E_DOMAIN ? std::string("no collision in the model: the chain leaves the spiral model before any "
                                                               "collision (a bench would span more than half a turn near the centre; a solver's finding, not proven)")
                                                 : std::string("the solver fails: ") + dragon_strerror(st);
            return o;
        }
        I.solver = 0.5 * (hit.t_lo + hit.t_hi);
        I.pair[0] = hit.k;
        I.pair[1] = hit.m;
        Ball tc;
        if (contact_instant_candidate(c, hit.t_lo, hit.k, hit.m, tc.v) && ball_mid(tc.v) > hit.t_lo - 1e-9 &&
            ball_mid(tc.v) < hit.t_hi + 1e-9)
            around(tc.v);
        else {
            lo = round_decimal(hit.t_lo, 9, -1);  // 9 decimals: the sweep resolves margins ~1e-11 m
            hi = round_decimal(hit.t_hi, 9, +1);
        }
        c.has_pair = 1;
        c.pair[0] = hit.k;
        c.pair[1] = hit.m;
    } else if (c.kind == DRAGON_CLAIM_MIN_PITCH) {
        // the solver's range: the claim's, else [0.35, 0.55] from where the head starts on
        // the circle and above the bench width, widened once to [lo, max(1, 2 lo)] when no
        // pitch there is feasible. The question always has an answer (the least feasible
        // pitch of [max(width, R / start_turn), 100]): a range that misses it is UNDECIDED.
        const bool given = c.range[0].present || c.range[1].present;
        double plo = c.range[0].present ? c.range[0].value : std::max(0.35, dragon_pitch_domain_lo(&c.model, c.radius.value));
        double phi = c.range[1].present ? c.range[1].value : 0.55;
        plo = std::max(plo, c.model.width * (1 + 1e-12));
        if (!given && !(plo < phi)) phi = std::max(1.0, 2 * plo);
        dragon_pitch_result_t r;
        char rb[96];
        dragon_status st = DRAGON_E_INVAL;
        for (int round = 0; round < 2; ++round) {
            std::snprintf(rb, sizeof rb, "[%.10g, %.10g]", plo, phi);
            st = plo < phi ? dragon_pitch_min(&c.model, c.radius.value, plo, phi, 21, 1e-10, &r) : DRAGON_E_INVAL;
            if (st != DRAGON_E_NOTFOUND || given || phi >= std::max(1.0, 2 * plo)) break;
            phi = std::max(1.0, 2 * plo);
        }
        if (st != DRAGON_OK || r.lo_feasible) {
            o.sentence = st == DRAGON_E_NOTFOUND ? std::string("the solver finds no feasible pitch in ") + rb + " (give the claim a \"range\" that reaches higher)"
                         : st == DRAGON_OK ? std::string("the low end of the solver's range ") + rb + " is already feasible: the least feasible pitch "
                                             "is that end or below it (give the claim a \"range\" that starts lower)"
                                           : std::string("the solver fails on ") + rb + ": " + dragon_strerror(st);
            return o;
        }
        I.solver = 0.5 * (r.pitch_lo + r.pitch_hi);
        I.pair[0] = r.k;
        I.pair[1] = r.m;
        Ctx X{c, opt, Clock::now()};
        Ball ps;
        std::string why;
        if (critical_pitch_candidate(X, r.pitch_lo, r.pitch_hi, ps.v, why) && ball_mid(ps.v) > r.pitch_lo - 1e-8 &&
            ball_mid(ps.v) < r.pitch_hi + 1e-8)
            around(ps.v);
        else {
            lo = round_decimal(r.pitch_lo, 10, -1);
            hi = round_decimal(r.pitch_hi, 10, +1);
        }
        // the claim's own range stays (it holds the bracket: the solver searched inside it)
    } else if (c.kind == DRAGON_CLAIM_MAX_HEAD_SPEED) {
        // the solver's limit: the speed whose window the candidate searches (the claim's
        // own speed when it gives one)
        PathCtx x;
        std::string why;
        if (!path_ctx(c, c.pitch.text, 64, x, why)) { o.sentence = why; return o; }
        dragon_model_t dm = c.model;
        if (!x.own) dm.pitch = c.pitch.value;
        dm.head_speed = 1;
        dragon_maxspeed_t pk;
        const double sh = x.own ? c.path_text.head.value : 0;
        const dragon_status st = dragon_path_speed_limit(&dm, &x.p.dpath, sh, c.window[0].value, c.window[1].value, 0.05,
                                                         c.limit.value, &pk);
        if (st == DRAGON_OK) {
            I.solver = 0.5 * (pk.speed_lo + pk.speed_hi);
            I.pair[0] = pk.handle;
        }
        if (!c.speed.present) {
            if (st != DRAGON_OK || !(I.solver > 0)) {
                I.no_answer = st == DRAGON_E_NOTFOUND;
                o.sentence = I.no_answer ? "no speed limit: the solver finds no speed peak over the window (a solver's finding, not proven)"
                                         : std::string("the solver fails: ") + dragon_strerror(st);
                return o;
            }
            char b[40];
            std::snprintf(b, sizeof b, "%.17g", I.solver);
            set_number(c.speed, b);
            if (!set_number(c.tolerance, tol_text)) { o.sentence = "the tolerance's text is too long"; return o; }
        }
        Ball vs;
        if (!speed_limit_candidate(c, vs.v, why)) {
            o.sentence = "no speed limit to tighten around: " + why;
            return o;
        }
        around(vs.v);
    } else if (c.kind == DRAGON_CLAIM_UTURN) {
        // a closed form: its enclosure at 192 bits is the candidate; r1 and r2 are not claimed
        BallPath p;
        std::string why;
        if (!ball_path_init(p, c.pitch.text, c.radius.text, c.ratio.text, 192, why)) { o.sentence = why; return o; }
        dragon_uturn_t u;
        if (dragon_uturn_init(c.pitch.value, c.radius.value, c.ratio.value, &u) == DRAGON_OK) I.solver = u.length;
        around(p.length.v);
        c.r1.present = c.r2.present = 0;
    } else {
        o.sentence = "--tighten applies to first_collision, min_pitch, max_head_speed and uturn cases";
        return o;
    }
    // claim: the midpoint +- half the width, both exact decimals
    std::string mid = decimal_midpoint(lo.c_str(), hi.c_str()), half = decimal_halfwidth(lo.c_str(), hi.c_str());
    if (mid.empty() || half.empty()) {
        o.sentence = "the solver's bracket [" + lo + ", " + hi + "] is not a pair of decimals";
        return o;
    }
    dragon_number_t &value = c.kind == DRAGON_CLAIM_FIRST_COLLISION ? c.time : c.kind == DRAGON_CLAIM_MAX_HEAD_SPEED ? c.speed
                           : c.kind == DRAGON_CLAIM_UTURN ? c.length : c.pitch;
    if (!set_number(value, mid) || !set_number(c.tolerance, half)) {
        o.sentence = "the bracket [" + lo + ", " + hi + "] has more digits than a claim's number holds (63): ask for a larger tolerance";
        return o;
    }
    o = decide_case(c, opt);
    if (o.verdict == Verdict::CERTIFIED) {
        if (interval) *interval = "[" + lo + ", " + hi + "]";
        o.bracket_lo = lo;  // the same values as decide_case's, in the decimals of the sentence
        o.bracket_hi = hi;
        bool ok = false;
        const std::string width = decimal_add(hi.c_str(), lo.c_str(), -1);
        I.within = decimal_cmp_scaled(width.c_str(), 1, tol_text.c_str(), &ok) <= 0 && ok;
    }
    return o;
}
}  // namespace

}  // namespace dv