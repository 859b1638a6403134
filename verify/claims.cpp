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
void set_number(dragon_number_t &n, const std::string &text)
{
    n.present = 1;
    snprintf(n.text, sizeof n.text, "%s", text.c_str());
    n.value = std::strtod(n.text, nullptr);
}
}  // namespace

Outcome tighten_case(const dragon_case_t &c0, const Options &opt, std::string *interval)
{
    Outcome o;
    dragon_case_t c = c0;  // shallow copy: handles are not used by these kinds
    std::string lo, hi;
    // the bracket: the high-precision candidate (tangency.h) +- 3e-13, rounded
    // outward to 13 decimals (no wider than 1e-12); the solver's own bracket at
    // 9 or 10 decimals when there is no candidate
    auto around = [&](const arb_t x) {
        Ball a, h;
        arb_set_d(h.v, 3e-13);
        arb_sub(a.v, x, h.v, 192);
        lo = decimal_round(a.v, 13, -1);
        arb_add(a.v, x, h.v, 192);
        hi = decimal_round(a.v, 13, +1);
    };
    if (c.kind == DRAGON_CLAIM_FIRST_COLLISION) {
        dragon_collision_t hit;
        double b = dragon_model_b(&c.model);
        double to = 0.999 * dragon_spiral_arclength(b, dragon_model_theta_start(&c.model)) / c.model.head_speed;
        if (dragon_collide_first(&c.model, 0, to, 1e-10, &hit) != DRAGON_OK) {
            o.sentence = "the solver finds no collision to tighten around";
            return o;
        }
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
        dragon_pitch_result_t r;
        if (dragon_pitch_min(&c.model, c.radius.value, 0.35, 0.55, 21, 1e-10, &r) != DRAGON_OK || r.lo_feasible) {
            o.sentence = "the solver finds no minimum pitch in [0.35, 0.55] to tighten around";
            return o;
        }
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
        c.range[0].present = 0;
    } else if (c.kind == DRAGON_CLAIM_MAX_HEAD_SPEED) {
        Ball vs;
        std::string why;
        if (!speed_limit_candidate(c, vs.v, why)) {
            o.sentence = "no speed limit to tighten around: " + why;
            return o;
        }
        around(vs.v);
    } else {
        o.sentence = "--tighten applies to first_collision, min_pitch and max_head_speed cases";
        return o;
    }
    // claim: the midpoint +- half the width, both exact decimals
    std::string mid = decimal_midpoint(lo.c_str(), hi.c_str()), half = decimal_halfwidth(lo.c_str(), hi.c_str());
    if (mid.empty() || half.empty()) {
        o.sentence = "the solver's bracket [" + lo + ", " + hi + "] is not a pair of decimals";
        return o;
    }
    if (c.kind == DRAGON_CLAIM_FIRST_COLLISION) set_number(c.time, mid);
    else if (c.kind == DRAGON_CLAIM_MAX_HEAD_SPEED) set_number(c.speed, mid);
    else set_number(c.pitch, mid);
    set_number(c.tolerance, half);
    o = decide_case(c, opt);
    if (o.verdict == Verdict::CERTIFIED) {
        if (interval) *interval = "[" + lo + ", " + hi + "]";
        o.bracket_lo = lo;  // the same values as decide_case's, in the 13 decimals of the sentence
        o.bracket_hi = hi;
    }
    return o;
}

}  // namespace dv