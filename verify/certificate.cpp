// certificate.cpp - the certificates of --certificates DIR (certificate.h).
#include "certificate.h"
#include <jansson.h>
#include <cstdio>
#include <memory>

namespace dv {

namespace {
std::string num17(double x)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
}
}  // namespace

std::string certificate_name(const std::string &id)
{
    std::string n = id;
    for (char &ch : n)
        if (ch == '/' || ch == '\\') ch = '_';
    if (!n.empty() && n[0] == '.') n[0] = '_';
    return n + ".json";
}

std::string certificate_json(const dragon_case_t &c, const std::string &file, const std::string &case_text,
                             const Outcome &o)
{
    const char *verdict = verdict_name(o.verdict);
    std::string extra;
    bool checkable = false;
    const bool spiral = !c.path && !c.uturn_path;
    if ((c.kind == DRAGON_CLAIM_STATE || c.kind == DRAGON_CLAIM_COLLISION_AT) &&
        (o.verdict == Verdict::CERTIFIED || o.verdict == Verdict::REFUTED)) {
        // the solver's angles (on a path its arc lengths): hints for the checker's interval Newton
        std::unique_ptr<dragon_state_t, void (*)(dragon_state_t *)> st(dragon_state_alloc(c.model.benches), dragon_state_free);
        dragon_uturn_t u;
        const bool solved =
            st && (c.path ? dragon_path_chain(&c.model, c.path, c.path_text.head.value + c.model.head_speed * c.time.value,
                                              st.get()) == DRAGON_OK
                   : c.uturn_path ? dragon_uturn_init(c.model.pitch, c.radius.value, c.ratio.value, &u) == DRAGON_OK &&
                                        dragon_uturn_state_at_time(&c.model, &u, c.time.value, st.get()) == DRAGON_OK
                                  : dragon_state_at_time(&c.model, c.time.value, st.get()) == DRAGON_OK);
        if (solved) {
            extra += spiral ? ",\"hints\":{\"theta\":[" : ",\"hints\":{\"s\":[";
            for (int k = 0; k < st->n_handles; ++k) extra += (k ? ",\"" : "\"") + num17(st->theta[k]) + "\"";
            extra += "]}";
            checkable = true;
        }
        if (checkable && o.verdict == Verdict::REFUTED && c.kind == DRAGON_CLAIM_STATE) {
            // the first value the witness proves outside
            checkable = false;
            json_error_t e;
            std::unique_ptr<json_t, void (*)(json_t *)> w(json_loads(o.witness_json.c_str(), 0, &e), json_decref);
            const json_t *vals = w ? json_object_get(w.get(), "values") : nullptr;
            for (size_t i = 0; vals && i < json_array_size(vals); ++i) {
                const json_t *v = json_array_get(vals, i);
                const char *res = json_string_value(json_object_get(v, "result"));
                const char *q = json_string_value(json_object_get(v, "quantity"));
                if (res && q && std::string(res) == "outside") {
                    extra += ",\"refuted\":{\"handle\":" + std::to_string(json_integer_value(json_object_get(v, "handle"))) +
                             ",\"quantity\":\"" + q + "\"}";
                    checkable = true;
                    break;
                }
            }
        }
    }
    if (!o.cert_json.empty() && (c.kind == DRAGON_CLAIM_SAFE_UNTIL || c.kind == DRAGON_CLAIM_FIRST_COLLISION ||
                                 c.kind == DRAGON_CLAIM_MAX_HEAD_SPEED)) {
        extra += "," + o.cert_json;  // the spiral's sweeps, or a path's covers
        checkable = true;
    }
    if (c.kind == DRAGON_CLAIM_MAX_HEAD_SPEED && (o.verdict == Verdict::CERTIFIED || o.verdict == Verdict::REFUTED))
        checkable = true;  // a point of excess, or covers of speed ratios
    if (spiral && c.kind == DRAGON_CLAIM_MIN_PITCH && (o.verdict == Verdict::CERTIFIED || o.verdict == Verdict::REFUTED)) {
        // the pitch boxes proven infeasible and the pitch sweeps proven feasible
        if (!o.cert_json.empty()) extra += "," + o.cert_json;
        checkable = o.cert_json.find("\"pitch_boxes\"") != std::string::npos || o.cert_json.find("\"pitch_sweeps\"") != std::string::npos;
    }
    if (c.kind == DRAGON_CLAIM_UTURN && (o.verdict == Verdict::CERTIFIED || o.verdict == Verdict::REFUTED))
        checkable = true;  // the S-curve is derived from its definition: no data needed
    if (o.cert_json.empty() && o.verdict == Verdict::REFUTED &&
        (c.kind == DRAGON_CLAIM_SAFE_UNTIL || c.kind == DRAGON_CLAIM_FIRST_COLLISION))
        checkable = o.witness_json.find("\"geometry\"") != std::string::npos;  // an overlap at an instant
    return std::string("{\"format\":\"dragon-certificate\",\"version\":1,\"id\":\"") + json_escape(c.id) + "\",\"file\":\"" +
           json_escape(file) + "\",\"kind\":\"" + dragon_claim_kind_name(c.kind) + "\",\"verdict\":\"" + verdict +
           "\",\"checkable\":" + (checkable ? "true" : "false") + ",\"reason\":\"" + json_escape(o.sentence) +
           "\",\"witness\":" + (o.witness_json.empty() ? "null" : o.witness_json) + extra + ",\"case\":\"" +
           json_escape(case_text) + "\"}\n";
}

}  // namespace dv
