// atlas.cpp - dragon-verify --atlas, --emit, --resume and --atlas-merge (atlas.h).
#include "atlas.h"
#include "decimal.h"
#include "parallel.h"
#include "progress.h"
#include <jansson.h>
#include <gmp.h>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace dv {
namespace atlas {

namespace {

const char *const KINDS[] = {"first_collision", "min_pitch", "max_head_speed", "uturn"};
const long MAX_POINTS = 10000;

// Where a field goes for a kind: 'm' the model, 'c' the claim, 0 not at all (why set).
char field_place(const std::string &kind, const std::string &f, bool &whole, std::string &why)
{
    static const char *const troupe[] = {"benches", "head_length", "body_length", "tail_length", "width", "handle_inset"};
    whole = f == "benches" || f == "start_turn";
    bool is_troupe = std::find_if(std::begin(troupe), std::end(troupe), [&](const char *t) { return f == t; }) != std::end(troupe);
    const bool known = is_troupe || f == "pitch" || f == "head_speed" || f == "start_turn" || f == "radius" || f == "ratio" || f == "limit";
    if (!known) {
        why = "unknown field '" + f + "' (one of pitch, head_speed, start_turn, benches, head_length, body_length, "
              "tail_length, width, handle_inset, radius, ratio, limit)";
        return 0;
    }
    if (kind == "first_collision") {
        if (is_troupe || f == "pitch" || f == "head_speed" || f == "start_turn") return 'm';
        why = "'" + f + "' does not apply to first_collision: the troupe coils in along the spiral, with no circle or U-turn";
        return 0;
    }
    if (kind == "min_pitch") {
        if (is_troupe || f == "start_turn") return 'm';
        if (f == "radius") return 'c';
        why = f == "pitch" ? "'pitch' is what min_pitch finds: it cannot be varied"
            : f == "head_speed" ? "'head_speed' does not apply to min_pitch: it only rescales time, the least feasible pitch stays"
                                : "'" + f + "' does not apply to min_pitch (a question about the spiral and the circle's radius)";
        return 0;
    }
    if (kind == "max_head_speed") {
        if (is_troupe) return 'm';
        if (f == "pitch" || f == "radius" || f == "ratio" || f == "limit") return 'c';
        why = f == "head_speed" ? "'head_speed' is what max_head_speed finds: it cannot be varied"
                                : "'start_turn' does not apply to max_head_speed: where the spiral starts does not move the limit";
        return 0;
    }
    if (f == "pitch" || f == "radius" || f == "ratio") return 'c';  // uturn
    why = "'" + f + "' does not apply to uturn: the S-curve's length depends on pitch, radius and ratio alone";
    return 0;
}

// ---- a little JSON reading that keeps every value's text verbatim (exact decimals)
struct Scan {
    const std::string &s;
    size_t i = 0;
    void ws() { while (i < s.size() && std::isspace((unsigned char)s[i])) ++i; }
    bool string(std::string *out)
    {
        if (i >= s.size() || s[i] != '"') return false;
        size_t a = ++i;
        while (i < s.size() && s[i] != '"') i += s[i] == '\\' ? 2 : 1;
        if (i >= s.size()) return false;
        if (out) *out = s.substr(a, i - a);
        ++i;
        return true;
    }
    bool value()
    {
        ws();
        if (i >= s.size()) return false;
        if (s[i] == '"') return string(nullptr);
        if (s[i] == '{' || s[i] == '[') {
            int depth = 0;
            while (i < s.size()) {
                char ch = s[i];
                if (ch == '"') { if (!string(nullptr)) return false; continue; }
                if (ch == '{' || ch == '[') ++depth;
                if (ch == '}' || ch == ']') { if (--depth == 0) { ++i; return true; } }
                ++i;
            }
            return false;
        }
        size_t a = i;
        while (i < s.size() && !std::strchr(",}] \t\r\n", s[i])) ++i;
        return i > a;
    }
    // the members of the object at i: key and verbatim value text
    bool members(std::vector<std::pair<std::string, std::string>> &out)
    {
        ws();
        if (i >= s.size() || s[i] != '{') return false;
        ++i;
        ws();
        if (i < s.size() && s[i] == '}') { ++i; return true; }
        for (;;) {
            ws();
            std::string k;
            if (!string(&k)) return false;
            ws();
            if (i >= s.size() || s[i] != ':') return false;
            ++i;
            ws();
            size_t a = i;
            if (!value()) return false;
            out.emplace_back(k, s.substr(a, i - a));
            ws();
            if (i < s.size() && s[i] == ',') { ++i; continue; }
            if (i < s.size() && s[i] == '}') { ++i; return true; }
            return false;
        }
    }
};

std::string jstr(const std::string &s) { return "\"" + json_escape(s) + "\""; }

unsigned long long fnv1a(const std::string &s)
{
    unsigned long long h = 1469598103934665603ull;
    for (unsigned char ch : s) { h ^= ch; h *= 1099511628211ull; }
    return h;
}

std::string read_text(const std::string &path, bool &ok)
{
    std::ifstream f(path, std::ios::binary);
    ok = (bool)f;
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

bool exists(const std::string &p)
{
    struct stat st;
    return stat(p.c_str(), &st) == 0;
}


// the first integer "boxes" anywhere in a witness (depth first): the sweep's or cover's boxes
long find_boxes(json_t *j)
{
    if (json_is_object(j)) {
        json_t *b = json_object_get(j, "boxes");
        if (json_is_integer(b)) return (long)json_integer_value(b);
        const char *k;
        json_t *v;
        json_object_foreach(j, k, v) {
            long n = find_boxes(v);
            if (n >= 0) return n;
        }
    } else if (json_is_array(j)) {
        for (size_t i = 0; i < json_array_size(j); ++i) {
            long n = find_boxes(json_array_get(j, i));
            if (n >= 0) return n;
        }
    }
    return -1;
}

bool get_pair(json_t *p, int out[2])
{
    if (!json_is_array(p) || json_array_size(p) != 2) return false;
    out[0] = (int)json_integer_value(json_array_get(p, 0));
    out[1] = (int)json_integer_value(json_array_get(p, 1));
    return true;
}

// What a point asks, as the loader read it: kind, model, path and claim numbers as their
// exact texts. Equal for the same question however the file is laid out; a point file
// edited after --emit (keeping its "atlas" object) gives another digest.
std::string case_digest(const dragon_case_t &c)
{
    std::string d = std::string("v1|") + dragon_claim_kind_name(c.kind) + "|" + std::to_string(c.model.benches) + "|" +
                    std::to_string(c.model.start_turn) + "|" + std::to_string(c.uturn_path);
    auto num = [&](const dragon_number_t &n) { d += "|" + (n.present ? decimal_canonical(n.text) : std::string("-")); };
    const dragon_model_text_t &t = c.model_text;
    for (const dragon_number_t *n : {&t.pitch, &t.head_speed, &t.head_length, &t.body_length, &t.width, &t.handle_inset, &t.tail_length}) num(*n);
    // the per-bench lists tagged, so that lengths and widths of equal texts differ
    d += t.lengths ? "|L" : "|-L";
    for (int k = 0; t.lengths && k < c.model.benches; ++k) num(t.lengths[k]);
    d += t.widths ? "|W" : "|-W";
    for (int k = 0; t.widths && k < c.model.benches; ++k) num(t.widths[k]);
    for (int k = 0; k < c.path_text.n; ++k) {
        const dragon_piece_text_t &q = c.path_text.text[k];
        d += "|piece" + std::to_string(c.path_text.specs[k].kind) + (c.path_text.specs[k].mirror ? "m" : "");
        for (const dragon_number_t *n : {&q.length, &q.radius, &q.sweep, &q.pitch, &q.from, &q.to}) num(*n);
    }
    if (c.path_text.n)
        for (const dragon_number_t *n : {&c.path_text.start[0], &c.path_text.start[1], &c.path_text.heading, &c.path_text.head}) num(*n);
    for (const dragon_number_t *n : {&c.time, &c.tolerance, &c.pitch, &c.radius, &c.ratio, &c.length, &c.speed, &c.limit, &c.r1, &c.r2,
                                     &c.range[0], &c.range[1], &c.window[0], &c.window[1], &c.from})
        num(*n);
    d += "|pair" + (c.has_pair ? std::to_string(c.pair[0]) + "," + std::to_string(c.pair[1]) : std::string("-"));
    char b[24];
    std::snprintf(b, sizeof b, "%016llx", fnv1a(d));
    return b;
}

}  // namespace

std::string pair_text(const Row &r)
{
    if (r.pair[0] < 0) return "";
    if (r.kind == "max_head_speed") return std::to_string(r.pair[0]);
    return std::to_string(r.pair[0]) + "-" + std::to_string(r.pair[1]);
}

bool parse_vary(const std::string &arg, Vary &v, std::string &why)
{
    size_t eq = arg.find('=');
    if (eq == std::string::npos || eq == 0) { why = "--vary needs FIELD=LO:HI:STEP (got '" + arg + "')"; return false; }
    v = Vary();
    v.field = arg.substr(0, eq);
    std::string rest = arg.substr(eq + 1);
    size_t c1 = rest.find(':'), c2 = c1 == std::string::npos ? c1 : rest.find(':', c1 + 1);
    if (c2 == std::string::npos || rest.find(':', c2 + 1) != std::string::npos) {
        why = "--vary " + v.field + ": needs LO:HI:STEP (got '" + rest + "')";
        return false;
    }
    v.lo = rest.substr(0, c1);
    v.hi = rest.substr(c1 + 1, c2 - c1 - 1);
    v.step = rest.substr(c2 + 1);
    mpz_t m[3], L, H, S, t;
    long e[3];
    const std::string *txt[3] = {&v.lo, &v.hi, &v.step};
    const char *names[3] = {"LO", "HI", "STEP"};
    for (int k = 0; k < 3; ++k) mpz_init(m[k]);
    mpz_inits(L, H, S, t, nullptr);
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k)
        if (txt[k]->empty() || !parse_decimal(txt[k]->c_str(), m[k], e[k]) || std::abs(e[k]) > 40 ||
            txt[k]->find_first_of("eE") != std::string::npos) {
            why = "--vary " + v.field + ": " + names[k] + " '" + *txt[k] + "' is not a plain decimal such as 0.45";
            ok = false;
        }
    if (ok) {
        long E = std::min(std::min(e[0], e[1]), std::min(e[2], 0L));
        mpz_t *dst[3] = {&L, &H, &S};
        for (int k = 0; k < 3; ++k) {
            mpz_ui_pow_ui(t, 10, (unsigned long)(e[k] - E));
            mpz_mul(*dst[k], m[k], t);
        }
        if (mpz_sgn(S) <= 0) { why = "--vary " + v.field + ": STEP " + v.step + " must be > 0"; ok = false; }
        else if (mpz_cmp(L, H) > 0) { why = "--vary " + v.field + ": LO " + v.lo + " is above HI " + v.hi; ok = false; }
        else {
            mpz_sub(t, H, L);
            mpz_fdiv_q(t, t, S);
            if (mpz_cmp_ui(t, (unsigned long)MAX_POINTS) >= 0) {
                why = "--vary " + v.field + ": " + v.lo + ":" + v.hi + ":" + v.step + " has more than 10000 points";
                ok = false;
            } else {
                long n = mpz_get_si(t) + 1;
                for (long i = 0; i < n; ++i) {
                    mpz_mul_si(t, S, i);
                    mpz_add(t, t, L);
                    v.values.push_back(decimal_text(t, E, false));  // E fraction digits: 3.00, 3.05, ...
                }
            }
        }
    }
    for (int k = 0; k < 3; ++k) mpz_clear(m[k]);
    mpz_clears(L, H, S, t, nullptr);
    return ok;
}

bool check_spec(Spec &s, std::string &why)
{
    if (std::find(std::begin(KINDS), std::end(KINDS), s.kind) == std::end(KINDS)) {
        why = "--atlas: unknown kind '" + s.kind + "' (one of first_collision, min_pitch, max_head_speed, uturn)";
        return false;
    }
    if (s.vary.empty() || s.vary.size() > 2) { why = "--atlas needs one or two --vary FIELD=LO:HI:STEP"; return false; }
    double tol = std::strtod(s.tolerance.c_str(), nullptr);
    if (decimal_canonical(s.tolerance.c_str()).empty() || !(tol > 0 && tol <= 1)) {
        why = "--tolerance '" + s.tolerance + "' must be a decimal in (0, 1] for --atlas";
        return false;
    }
    std::set<std::string> seen;
    auto check_field = [&](const std::string &f, const std::vector<std::string> &vals, const char *opt) {
        bool whole;
        std::string w;
        if (!field_place(s.kind, f, whole, w)) { why = std::string(opt) + " " + w; return false; }
        if (!seen.insert(f).second) { why = std::string(opt) + " " + f + ": the field is given twice"; return false; }
        for (const std::string &v : vals) {
            std::string cv = decimal_canonical(v.c_str());
            if (cv.empty()) { why = std::string(opt) + " " + f + ": '" + v + "' is not a decimal"; return false; }
            if (whole && (cv.find('.') != std::string::npos || cv[0] == '-')) {
                why = std::string(opt) + " " + f + ": " + v + " is not a whole number >= 0";
                return false;
            }
        }
        return true;
    };
    for (const Vary &v : s.vary)
        if (!check_field(v.field, v.values, "--vary")) return false;
    for (const auto &kv : s.set)
        if (!check_field(kv.first, {kv.second}, "--set")) return false;
    if (n_points(s) > MAX_POINTS) { why = "--vary: the grid has " + std::to_string(n_points(s)) + " points, more than 10000"; return false; }
    if (!s.base_file.empty() && s.base_model.empty() && s.base_claim.empty()) {
        bool ok;
        std::string text = read_text(s.base_file, ok);
        if (!ok) { why = s.base_file + ": cannot open the file"; return false; }
        Scan sc{text};
        std::vector<std::pair<std::string, std::string>> top;
        if (!sc.members(top)) { why = s.base_file + ": not a JSON object (check it with dragon-verify " + s.base_file + ")"; return false; }
        for (auto &kv : top) {
            Scan in{kv.second};
            std::vector<std::pair<std::string, std::string>> mem;
            if ((kv.first == "model" || kv.first == "claim") && !in.members(mem)) {
                why = s.base_file + ": \"" + kv.first + "\" is not an object";
                return false;
            }
            if (kv.first == "model") {
                for (auto &m : mem) s.base_model += (s.base_model.empty() ? "" : ", ") + jstr(m.first) + ": " + m.second;
            } else if (kv.first == "claim") {
                // the question's own fields go; its setting (range, window, path, radius, ...) stays
                static const char *const answer[] = {"kind", "time", "tolerance", "pair", "collides", "handles", "speed", "length", "r1", "r2"};
                for (auto &m : mem) {
                    bool drop = std::find_if(std::begin(answer), std::end(answer), [&](const char *a) { return m.first == a; }) != std::end(answer);
                    if (m.first == "pitch" && s.kind == "min_pitch") drop = true;
                    if (!drop) s.base_claim.push_back(m);
                }
            }
        }
        if (s.base_model.empty()) s.base_model = " ";  // read: no model members (the defaults)
    }
    return true;
}

long n_points(const Spec &s)
{
    long n = 1;
    for (const Vary &v : s.vary) n *= (long)v.values.size();
    return s.vary.empty() ? 0 : n;
}

std::vector<std::string> point_values(const Spec &s, long i)
{
    std::vector<std::string> out(s.vary.size());
    for (size_t k = s.vary.size(); k-- > 0;) {
        long n = (long)s.vary[k].values.size();
        out[k] = s.vary[k].values[(size_t)(i % n)];
        i /= n;
    }
    return out;
}

namespace {
std::string manifest_body(const Spec &s)
{
    std::string j = "{\"version\":1,\"kind\":" + jstr(s.kind) + ",\"tolerance\":" + jstr(s.tolerance) + ",\"vary\":[";
    for (size_t k = 0; k < s.vary.size(); ++k)
        j += std::string(k ? "," : "") + "{\"field\":" + jstr(s.vary[k].field) + ",\"lo\":" + jstr(s.vary[k].lo) +
             ",\"hi\":" + jstr(s.vary[k].hi) + ",\"step\":" + jstr(s.vary[k].step) + "}";
    j += "],\"set\":[";
    for (size_t k = 0; k < s.set.size(); ++k) j += std::string(k ? "," : "") + "[" + jstr(s.set[k].first) + "," + jstr(s.set[k].second) + "]";
    j += "],\"base_file\":" + jstr(s.base_file) + ",\"base_model\":" + jstr(s.base_model) + ",\"base_claim\":[";
    for (size_t k = 0; k < s.base_claim.size(); ++k)
        j += std::string(k ? "," : "") + "[" + jstr(s.base_claim[k].first) + "," + jstr(s.base_claim[k].second) + "]";
    j += "],\"points\":" + std::to_string(n_points(s));
    return j;
}
}  // namespace

std::string manifest_id(const Spec &s)
{
    // base_file is only where the base came from: the same base text from two paths is the same atlas
    Spec t = s;
    t.base_file.clear();
    char b[24];
    std::snprintf(b, sizeof b, "%016llx", fnv1a(manifest_body(t)));
    return b;
}

std::string manifest_json(const Spec &s) { return manifest_body(s) + ",\"id\":" + jstr(manifest_id(s)) + "}\n"; }

bool read_manifest(const std::string &dir, Spec &s, std::string &why)
{
    const std::string path = dir + "/manifest.json";
    json_error_t je;
    json_t *root = json_load_file(path.c_str(), 0, &je);
    if (!root) {
        why = exists(path) ? path + ":" + std::to_string(je.line) + ":" + std::to_string(je.column) + ": " + je.text
                           : dir + ": no manifest.json (not an atlas folder: make one with --atlas ... -o " + dir + ")";
        return false;
    }
    s = Spec();
    auto str = [&](const char *k, std::string &out) {
        json_t *v = json_object_get(root, k);
        if (!json_is_string(v)) return false;
        out = json_string_value(v);
        return true;
    };
    std::string id;
    bool ok = json_integer_value(json_object_get(root, "version")) == 1 && str("kind", s.kind) && str("tolerance", s.tolerance) &&
              str("base_file", s.base_file) && str("base_model", s.base_model) && str("id", id);
    json_t *va = json_object_get(root, "vary"), *se = json_object_get(root, "set"), *bc = json_object_get(root, "base_claim");
    ok = ok && json_is_array(va) && json_is_array(se) && json_is_array(bc);
    for (size_t k = 0; ok && k < json_array_size(va); ++k) {
        json_t *o = json_array_get(va, k);
        const char *f = json_string_value(json_object_get(o, "field")), *lo = json_string_value(json_object_get(o, "lo")),
                   *hi = json_string_value(json_object_get(o, "hi")), *st = json_string_value(json_object_get(o, "step"));
        Vary v;
        ok = f && lo && hi && st && parse_vary(std::string(f) + "=" + lo + ":" + hi + ":" + st, v, why);
        if (ok) s.vary.push_back(v);
    }
    auto pairs = [&](json_t *a, std::vector<std::pair<std::string, std::string>> &out) {
        for (size_t k = 0; ok && k < json_array_size(a); ++k) {
            json_t *p = json_array_get(a, k);
            const char *x = json_string_value(json_array_get(p, 0)), *y = json_string_value(json_array_get(p, 1));
            ok = x && y;
            if (ok) out.emplace_back(x, y);
        }
    };
    pairs(se, s.set);
    pairs(bc, s.base_claim);
    json_decref(root);
    std::string w;
    if (!ok || !check_spec(s, w) || manifest_id(s) != id) {
        why = path + ": not a manifest of this version of dragon-verify" + (w.empty() ? std::string(" (or edited by hand: its id does not match its content)") : ": " + w);
        return false;
    }
    return true;
}

std::string point_case(const Spec &s, long i)
{
    const std::vector<std::string> vals = point_values(s, i);
    std::vector<std::pair<std::string, std::string>> model, claim;
    // the base, then --set, then the point's values: a later one replaces an earlier
    if (!s.base_model.empty() && s.base_model != " ") {
        std::string t = "{" + s.base_model + "}";
        Scan sc{t};
        sc.members(model);
    }
    claim = s.base_claim;
    auto put = [&](const std::string &f, const std::string &v) {
        bool whole;
        std::string why;
        char where = field_place(s.kind, f, whole, why);
        auto &dst = where == 'm' ? model : claim;
        const std::string text = whole ? decimal_canonical(v.c_str()) : v;
        for (auto &kv : dst)
            if (kv.first == f) { kv.second = text; return; }
        dst.emplace_back(f, text);
    };
    for (const auto &kv : s.set) put(kv.first, kv.second);
    std::string source = "dragon-verify --atlas " + s.kind + ", point " + std::to_string(i) + ":", values;
    for (size_t k = 0; k < s.vary.size(); ++k) {
        put(s.vary[k].field, vals[k]);
        source += " " + s.vary[k].field + " = " + vals[k];
        values += std::string(k ? ", " : "") + jstr(s.vary[k].field) + ": " + jstr(vals[k]);
    }
    std::string j = "{\n  \"id\": \"atlas-" + s.kind + "-" + std::to_string(i) + "\",\n  \"source\": " + jstr(source) + ",\n";
    j += "  \"model\": {";
    for (size_t k = 0; k < model.size(); ++k) j += std::string(k ? ", " : "") + jstr(model[k].first) + ": " + model[k].second;
    j += "},\n  \"claim\": {\"kind\": " + jstr(s.kind) + ", \"tolerance\": " + s.tolerance;
    for (auto &kv : claim) j += ", " + jstr(kv.first) + ": " + kv.second;
    j += "},\n  \"atlas\": {\"manifest\": " + jstr(manifest_id(s)) + ", \"point\": " + std::to_string(i) + ", \"values\": {" + values + "}}\n}\n";
    return j;
}

std::string point_digest(const Spec &s, long i)
{
    const std::string text = point_case(s, i);
    dragon_case_t c;
    dragon_error_t e;
    if (dragon_case_load_string(text.data(), text.size(), "point", &c, &e) != DRAGON_OK) return "";
    const std::string d = case_digest(c);
    dragon_case_free(&c);
    return d;
}

Row decide_point(const dragon_case_t &c, const Options &opt)
{
    Row r;
    r.kind = dragon_claim_kind_name(c.kind);
    json_error_t je;
    json_t *at = json_loads(c.atlas ? c.atlas : "{}", 0, &je);
    r.manifest = json_string_value(json_object_get(at, "manifest")) ? json_string_value(json_object_get(at, "manifest")) : "";
    r.point = (long)json_integer_value(json_object_get(at, "point"));
    const char *k;
    json_t *v;
    json_object_foreach(json_object_get(at, "values"), k, v) {  // the manifest's order: the case writes them in it
        r.fields.push_back(k);
        r.values.push_back(json_string_value(v));
    }
    json_decref(at);
    r.digest = case_digest(c);
    TightenInfo I;
    I.tolerance = c.tolerance.present ? c.tolerance.text : "1e-12";
    const auto t0 = std::chrono::steady_clock::now();
    Outcome o = tighten_case(c, opt, nullptr, &I);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.solver = I.solver;
    r.reason = o.sentence;
    r.verdict = verdict_name(o.verdict);
    if (I.no_answer) r.verdict = "NO_ANSWER";
    if (o.verdict == Verdict::CERTIFIED) {
        r.lo = o.bracket_lo;
        r.hi = o.bracket_hi;
        if (!I.within) {
            r.verdict = "UNDECIDED";
            r.reason = "only [" + r.lo + ", " + r.hi + "] is certified, wider than the tolerance " + I.tolerance +
                       " (the candidate was the solver's bracket, or its enclosure was wider): " + o.sentence;
        }
    }
    if (o.verdict == Verdict::REFUTED)
        r.reason = "the candidate bracket is refuted (the point's answer is not known; the candidate came from the solver's "
                   "answer): " + o.sentence;
    json_t *w = json_loads(o.witness_json.c_str(), 0, &je);
    if (w) {
        long b = find_boxes(w);
        r.boxes = b < 0 ? 0 : b;
        if (o.verdict == Verdict::CERTIFIED) {  // the proven pair, from the witness
            if (r.kind == "first_collision") get_pair(json_object_get(json_object_get(w, "collision"), "pair"), r.pair);
            else if (r.kind == "min_pitch") get_pair(json_object_get(json_array_get(json_object_get(w, "infeasible_boxes"), 0), "pair"), r.pair);
            else if (r.kind == "max_head_speed") {
                // the handle proven above the limit at speed + tolerance: the cover's excess
                // when it witnessed the upper end, else the solver's peak
                json_t *h = json_object_get(json_object_get(w, "upper_witness"), "handle");
                if (!json_is_integer(h)) h = json_object_get(json_object_get(w, "peak"), "handle");
                if (json_is_integer(h)) r.pair[0] = (int)json_integer_value(h);
            }
        }
        json_decref(w);
    }
    return r;
}

std::string row_json(const Row &r)
{
    std::string j = "{\"manifest\":" + jstr(r.manifest) + ",\"point\":" + std::to_string(r.point) + ",\"kind\":" + jstr(r.kind) + ",\"values\":{";
    for (size_t k = 0; k < r.fields.size(); ++k) j += std::string(k ? "," : "") + jstr(r.fields[k]) + ":" + jstr(r.values[k]);
    j += "},\"verdict\":" + jstr(r.verdict);
    if (!r.lo.empty()) j += ",\"lo\":" + jstr(r.lo) + ",\"hi\":" + jstr(r.hi);
    if (r.pair[0] >= 0) {
        if (r.kind == "max_head_speed") j += ",\"handle\":" + std::to_string(r.pair[0]);
        else j += ",\"pair\":[" + std::to_string(r.pair[0]) + "," + std::to_string(r.pair[1]) + "]";
    }
    char b[96];
    if (std::isfinite(r.solver)) { std::snprintf(b, sizeof b, ",\"solver\":%.17g", r.solver); j += b; }
    std::snprintf(b, sizeof b, ",\"seconds\":%.3f,\"boxes\":%ld", r.seconds, r.boxes);
    j += b;
    if (!r.digest.empty()) j += ",\"digest\":" + jstr(r.digest);
    j += ",\"reason\":" + jstr(r.reason) + "}";
    return j;
}

bool parse_row(const std::string &line, Row &r, std::string &why)
{
    json_error_t je;
    json_t *j = json_loads(line.c_str(), 0, &je);
    if (!j || !json_is_object(j)) {
        why = j ? "not a JSON object" : std::string("malformed JSON: ") + je.text;
        json_decref(j);
        return false;
    }
    r = Row();
    auto str = [&](const char *k) { json_t *v = json_object_get(j, k); return json_is_string(v) ? std::string(json_string_value(v)) : std::string(); };
    r.manifest = str("manifest");
    r.kind = str("kind");
    r.verdict = str("verdict");
    json_t *pt = json_object_get(j, "point"), *vs = json_object_get(j, "values");
    bool ok = !r.manifest.empty() && json_is_integer(pt) && json_is_object(vs) && !r.verdict.empty();
    if (!ok) {
        why = "not an atlas row (it needs manifest, point, values and verdict: a line of dragon-verify --jsonl on an atlas point)";
        json_decref(j);
        return false;
    }
    r.point = (long)json_integer_value(pt);
    const char *k;
    json_t *v;
    json_object_foreach(vs, k, v) {
        r.fields.push_back(k);
        r.values.push_back(json_is_string(v) ? json_string_value(v) : "");
    }
    r.lo = str("lo");
    r.hi = str("hi");
    r.reason = str("reason");
    r.digest = str("digest");
    get_pair(json_object_get(j, "pair"), r.pair);
    if (json_is_integer(json_object_get(j, "handle"))) r.pair[0] = (int)json_integer_value(json_object_get(j, "handle"));
    json_t *sv = json_object_get(j, "solver");
    r.solver = json_is_number(sv) ? json_number_value(sv) : NAN;
    r.seconds = json_number_value(json_object_get(j, "seconds"));
    r.boxes = (long)json_integer_value(json_object_get(j, "boxes"));
    json_decref(j);
    return true;
}

bool write_outputs(const std::string &dir, const Spec &s, std::vector<Row> rows, std::string &why)
{
    std::sort(rows.begin(), rows.end(), [](const Row &a, const Row &b) { return a.point < b.point; });
    std::string csv, jl;
    for (const Vary &v : s.vary) csv += v.field + ",";
    csv += "verdict,lo,hi,pair,seconds,boxes\n";
    for (const Row &r : rows) {
        for (const std::string &v : point_values(s, r.point)) csv += v + ",";
        char b[64];
        std::snprintf(b, sizeof b, "%.3f,%ld", r.seconds, r.boxes);
        csv += r.verdict + "," + r.lo + "," + r.hi + "," + pair_text(r) + "," + b + "\n";
        jl += row_json(r) + "\n";
    }
    char w[600];
    const std::string pc = dir + "/atlas.csv", pj = dir + "/atlas.jsonl";
    if (dragon_output_write_all(pc.c_str(), csv.data(), csv.size(), w, sizeof w) != DRAGON_OK ||
        dragon_output_write_all(pj.c_str(), jl.data(), jl.size(), w, sizeof w) != DRAGON_OK) {
        why = w;
        return false;
    }
    return draw(dir, s, rows, why);
}

namespace {

// A row of another run checked against the manifest before it is kept: its point asked
// the manifest's question (d: the digest of point_case, "" when it does not load), and a CERTIFIED bracket is no wider
// than the atlas's tolerance (exactly). The field named in why.
bool check_row(const Spec &s, const Row &r, const std::string &d, std::string &why)
{
    if (d.empty()) {
        why = "point: the manifest's point " + std::to_string(r.point) + " does not load in this version (a manifest of another version?)";
        return false;
    }
    if (r.digest != d) {
        why = "digest: point " + std::to_string(r.point) + " was decided on another question than the manifest's (" +
              (r.digest.empty() ? std::string("no digest") : r.digest) + ", not " + d + "): its case file was changed after --emit";
        return false;
    }
    if (r.verdict == "CERTIFIED") {
        bool ok = false;
        const std::string w = decimal_add(r.hi.c_str(), r.lo.c_str(), -1);
        if (w.empty() || decimal_cmp_scaled(w.c_str(), 1, s.tolerance.c_str(), &ok) > 0 || !ok ||
            decimal_cmp_scaled(r.lo.c_str(), 1, r.hi.c_str(), &ok) > 0 || !ok) {
            why = "lo: point " + std::to_string(r.point) + "'s bracket [" + r.lo + ", " + r.hi + "] is not a bracket no wider than the tolerance " + s.tolerance;
            return false;
        }
    } else if (r.verdict != "REFUTED" && r.verdict != "UNDECIDED" && r.verdict != "NO_ANSWER") {
        why = "verdict: '" + r.verdict + "' is not CERTIFIED, REFUTED, UNDECIDED or NO_ANSWER";
        return false;
    } else if (!r.lo.empty() || !r.hi.empty()) {
        // a bracket only where one was proven: CERTIFIED, or UNDECIDED when wider than the tolerance
        bool ok = false;
        if (r.verdict != "UNDECIDED" || decimal_cmp_scaled(r.lo.c_str(), 1, r.hi.c_str(), &ok) > 0 || !ok) {
            why = "lo: point " + std::to_string(r.point) + " (" + r.verdict + ") has no proven bracket to give";
            return false;
        }
    }
    // the texts as this version writes them (canonical decimals: no spaces, no stray exponent forms)
    for (const std::string *t : {&r.lo, &r.hi})
        if (!t->empty() && t->find_first_not_of("0123456789.-") != std::string::npos) {
            why = "lo: '" + *t + "' is not a plain decimal";
            return false;
        }
    return true;
}

// the rows of atlas.jsonl that belong to manifest id (a torn last line is skipped, said on stderr)
bool read_rows(const std::string &path, const Spec &s, const std::vector<std::string> &digests, std::map<long, Row> &rows,
               std::string &why)
{
    const std::string id = manifest_id(s);
    const long n = n_points(s);
    std::ifstream f(path);
    std::string line;
    long no = 0;
    while (std::getline(f, line)) {
        ++no;
        if (line.empty()) continue;
        Row r;
        std::string w;
        if (!parse_row(line, r, w)) {
            if (f.peek() == EOF) {
                std::fprintf(stderr, "dragon-verify: %s:%ld: an unfinished line (the run was interrupted): that point is decided again\n", path.c_str(), no);
                continue;
            }
            why = path + ":" + std::to_string(no) + ": " + w;
            return false;
        }
        if (r.manifest != id) {
            why = path + ":" + std::to_string(no) + ": a row of the atlas " + r.manifest + ", not of this folder's manifest " + id;
            return false;
        }
        if (r.point < 0 || r.point >= n) {
            why = path + ":" + std::to_string(no) + ": point " + std::to_string(r.point) + " is not in the manifest (0 to " + std::to_string(n - 1) + ")";
            return false;
        }
        std::string w2;
        if (!check_row(s, r, digests[(size_t)r.point], w2)) {
            why = path + ":" + std::to_string(no) + ": " + w2;
            return false;
        }
        rows.emplace(r.point, r);
    }
    return true;
}

}  // namespace

std::string row_text(const Row &r)
{
    const std::string &kind = r.kind;
    std::string t;
    char b[64];
    std::snprintf(b, sizeof b, "%-10s", r.verdict.c_str());
    t = b;
    for (size_t k = 0; k < r.fields.size(); ++k) t += " " + r.fields[k] + "=" + r.values[k];
    const char *unit = kind == "first_collision" ? " s" : kind == "max_head_speed" ? " m/s" : " m";
    const char *what = kind == "first_collision" ? "T*" : kind == "min_pitch" ? "p*" : kind == "max_head_speed" ? "v*" : "length";
    if (!r.lo.empty()) t += std::string("  ") + what + " in [" + r.lo + ", " + r.hi + "]" + unit;
    if (r.pair[0] >= 0) t += (kind == "max_head_speed" ? "  handle " : "  pair ") + pair_text(r);
    if (r.lo.empty() || r.verdict != "CERTIFIED") t += "  (" + r.reason.substr(0, 200) + ")";
    std::snprintf(b, sizeof b, "  %.2f s", r.seconds);
    return t + b + "\n";
}

namespace {

bool load_point(const Spec &s, long i, const std::string &name, dragon_case_t &c, std::string &why)
{
    const std::string text = point_case(s, i);
    dragon_error_t e;
    if (dragon_case_load_string(text.data(), text.size(), name.c_str(), &c, &e) != DRAGON_OK) {
        char b[1024];
        why = std::string(dragon_error_format(&e, b, sizeof b)) +
              (s.base_file.empty() ? "" : " (the point is the base " + s.base_file + " with the varied fields)");
        return false;
    }
    return true;
}

std::string point_name(const Spec &s, long i)
{
    // p0000.json ...: 4 digits (an atlas has at most 10,000 points), so names sort as numbers
    (void)s;
    char b[32];
    std::snprintf(b, sizeof b, "p%04d.json", (int)(i % 10000));
    return b;
}

}  // namespace

int run(const Spec &s, const RunOptions &ro, const Options &opt)
{
    char w[600];
    int created = 0;
    if (dragon_output_mkdirs(ro.dir.c_str(), &created, w, sizeof w) != DRAGON_OK) {
        std::fprintf(stderr, "dragon-verify: error: -o: %s\n", w);
        return 2;
    }
    const std::string id = manifest_id(s), mpath = ro.dir + "/manifest.json", jpath = ro.dir + "/atlas.jsonl";
    const long n = n_points(s);
    if (exists(mpath)) {
        Spec old;
        std::string why;
        if (!read_manifest(ro.dir, old, why)) { std::fprintf(stderr, "dragon-verify: error: %s\n", why.c_str()); return 2; }
        if (manifest_id(old) != id) {
            std::fprintf(stderr, "dragon-verify: error: %s holds another atlas (manifest %s, not %s): choose another folder\n",
                         ro.dir.c_str(), manifest_id(old).c_str(), id.c_str());
            return 2;
        }
        if (!ro.resume && !ro.emit) {
            std::fprintf(stderr, "dragon-verify: error: %s already holds this atlas: --resume %s continues it (or remove the folder)\n",
                         ro.dir.c_str(), ro.dir.c_str());
            return 2;
        }
    } else if (ro.resume) {
        std::fprintf(stderr, "dragon-verify: error: %s: no manifest.json to resume\n", ro.dir.c_str());
        return 2;
    }
    // every point must load before any is decided: a bad field fails now, not after hours
    std::vector<dragon_case_t> cases((size_t)n);
    for (long i = 0; i < n; ++i) {
        std::string why;
        if (!load_point(s, i, ro.dir + "/points/" + point_name(s, i), cases[(size_t)i], why)) {
            for (long k = 0; k < i; ++k) dragon_case_free(&cases[(size_t)k]);
            std::fprintf(stderr, "%s\n", why.c_str());
            return 2;
        }
    }
    auto free_all = [&] { for (auto &c : cases) dragon_case_free(&c); };
    const std::string mtext = manifest_json(s);
    if (!exists(mpath) && dragon_output_write_all(mpath.c_str(), mtext.data(), mtext.size(), w, sizeof w) != DRAGON_OK) {
        std::fprintf(stderr, "dragon-verify: error: %s\n", w);
        free_all();
        return 2;
    }
    if (ro.emit) {
        const std::string pdir = ro.dir + "/points";
        if (dragon_output_mkdirs(pdir.c_str(), nullptr, w, sizeof w) != DRAGON_OK) {
            std::fprintf(stderr, "dragon-verify: error: %s\n", w);
            free_all();
            return 2;
        }
        for (long i = 0; i < n; ++i) {
            const std::string text = point_case(s, i), p = pdir + "/" + point_name(s, i);
            if (dragon_output_write_all(p.c_str(), text.data(), text.size(), w, sizeof w) != DRAGON_OK) {
                std::fprintf(stderr, "dragon-verify: error: %s\n", w);
                free_all();
                return 2;
            }
        }
        std::printf("atlas %s: %ld point files in %s/points and %s (manifest %s)\n"
                    "decide them anywhere: dragon-verify --jsonl %s/points/*.json > results.jsonl\n"
                    "then: dragon-verify --atlas-merge %s results.jsonl\n",
                    s.kind.c_str(), n, ro.dir.c_str(), mpath.c_str(), id.c_str(), ro.dir.c_str(), ro.dir.c_str());
        free_all();
        return 0;
    }
    std::map<long, Row> done;
    if (ro.resume && exists(jpath)) {
        std::string why;
        std::vector<std::string> digests;  // of the points loaded above: not loaded again per row
        for (const dragon_case_t &c : cases) digests.push_back(case_digest(c));
        if (!read_rows(jpath, s, digests, done, why)) { std::fprintf(stderr, "dragon-verify: error: %s\n", why.c_str()); free_all(); return 2; }
    }
    std::vector<long> todo;
    for (long i = 0; i < n; ++i)
        if (!done.count(i)) todo.push_back(i);
    // the append-only log: one whole line per finished point (O_APPEND, fsync'ed)
    int fd = open(jpath.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0666);
    if (fd < 0) {
        std::fprintf(stderr, "dragon-verify: error: %s: cannot open (%s)\n", jpath.c_str(), std::strerror(errno));
        free_all();
        return 2;
    }
    if (ro.resume && !done.empty()) std::fprintf(stderr, "dragon-verify: resuming %s: %zu of %ld points already decided\n", ro.dir.c_str(), done.size(), n);
    Progress pg;
    pg.label = "atlas " + s.kind;
    pg.begin_phase(std::to_string(todo.size()) + " points");
    std::mutex mu;
    long finished = 0, not_cert = 0;
    bool io_error = false;
    const auto t0 = std::chrono::steady_clock::now();
    {
        ProgressLine line(ro.progress ? &pg : nullptr, stderr);
        Options popt = opt;
        popt.progress = nullptr;  // one line for the atlas, not one per point
        parallel_for((int)todo.size(), std::max(1, ro.threads), [&](int t) {
            const long i = todo[(size_t)t];
            Row r = decide_point(cases[(size_t)i], popt);
            const std::string l = row_json(r) + "\n";
            std::lock_guard<std::mutex> g(mu);
            if (write(fd, l.data(), l.size()) != (ssize_t)l.size() || fsync(fd) != 0) io_error = true;
            ++finished;
            if (r.verdict != "CERTIFIED") ++not_cert;
            pg.add(1.0 / (double)std::max<size_t>(1, todo.size()), r.boxes, 0);
            pg.set_detail(std::to_string(finished) + "/" + std::to_string(todo.size()) + " points" +
                          (not_cert ? ", " + std::to_string(not_cert) + " not certified" : ""));
            if (ro.json) line.print(stdout, l);
            else line.print(stdout, row_text(r));
            done.emplace(i, r);
        });
    }
    close(fd);
    free_all();
    if (io_error) {
        std::fprintf(stderr, "dragon-verify: error: %s: a row could not be written (%s)\n", jpath.c_str(), std::strerror(errno));
        return 2;
    }
    std::vector<Row> rows;
    for (auto &kv : done) rows.push_back(kv.second);
    std::string why;
    if (!write_outputs(ro.dir, s, rows, why)) { std::fprintf(stderr, "dragon-verify: error: %s\n", why.c_str()); return 2; }
    long cert = 0, ref = 0, und = 0, none = 0;
    for (const Row &r : rows) (r.verdict == "CERTIFIED" ? cert : r.verdict == "REFUTED" ? ref : r.verdict == "NO_ANSWER" ? none : und)++;
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(ro.json ? stderr : stdout,
                 "atlas: %ld points, %ld certified, %ld refuted, %ld undecided, %ld no answer in %.1f s; %s/atlas.csv, atlas.jsonl, atlas.svg, atlas.png\n",
                 n, cert, ref, und, none, secs, ro.dir.c_str());
    return ref || und || none ? 1 : 0;
}

int merge(const std::string &dir, const std::vector<std::string> &results)
{
    Spec s;
    std::string why;
    if (!read_manifest(dir, s, why)) { std::fprintf(stderr, "dragon-verify: error: --atlas-merge: %s\n", why.c_str()); return 2; }
    if (results.empty()) { std::fprintf(stderr, "dragon-verify: error: --atlas-merge DIR needs result files (JSONL)\n"); return 2; }
    const std::string id = manifest_id(s);
    const long n = n_points(s);
    std::map<long, Row> rows;
    for (const std::string &f : results) {
        std::ifstream in(f);
        if (!in) { std::fprintf(stderr, "dragon-verify: error: %s: cannot open the file\n", f.c_str()); return 2; }
        std::string line;
        long no = 0;
        while (std::getline(in, line)) {
            ++no;
            if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
            Row r;
            if (!parse_row(line, r, why)) { std::fprintf(stderr, "%s:%ld: %s\n", f.c_str(), no, why.c_str()); return 2; }
            if (r.manifest != id) {
                std::fprintf(stderr, "%s:%ld: manifest: a result of the atlas %s, not of %s (%s)\n", f.c_str(), no, r.manifest.c_str(),
                             id.c_str(), dir.c_str());
                return 2;
            }
            if (r.point < 0 || r.point >= n) {
                std::fprintf(stderr, "%s:%ld: point: %ld is not in the manifest (0 to %ld)\n", f.c_str(), no, r.point, n - 1);
                return 2;
            }
            std::vector<std::string> want = point_values(s, r.point);
            std::vector<std::string> got(s.vary.size());
            for (size_t k = 0; k < s.vary.size(); ++k)
                for (size_t q = 0; q < r.fields.size(); ++q)
                    if (r.fields[q] == s.vary[k].field) got[k] = r.values[q];
            if (got != want) {
                std::fprintf(stderr, "%s:%ld: values: point %ld's values differ from the manifest's\n", f.c_str(), no, r.point);
                return 2;
            }
            if (!check_row(s, r, point_digest(s, r.point), why)) { std::fprintf(stderr, "%s:%ld: %s\n", f.c_str(), no, why.c_str()); return 2; }
            auto it = rows.find(r.point);
            if (it != rows.end() && it->second.verdict == "CERTIFIED" && r.verdict == "CERTIFIED") {
                // two proofs of one point must agree: disjoint brackets mean one row is false
                bool ok1 = false, ok2 = false;
                if (decimal_cmp_scaled(it->second.hi.c_str(), 1, r.lo.c_str(), &ok1) < 0 ||
                    decimal_cmp_scaled(r.hi.c_str(), 1, it->second.lo.c_str(), &ok2) < 0 || !ok1 || !ok2) {
                    std::fprintf(stderr, "%s:%ld: lo: point %ld was certified twice in disjoint brackets ([%s, %s] and [%s, %s]): one row is false\n",
                                 f.c_str(), no, r.point, it->second.lo.c_str(), it->second.hi.c_str(), r.lo.c_str(), r.hi.c_str());
                    return 2;
                }
            }
            if (it != rows.end() && (it->second.verdict != r.verdict || it->second.lo != r.lo || it->second.hi != r.hi))
                std::fprintf(stderr, "dragon-verify: %s:%ld: point %ld was decided twice with different results; the first is kept\n",
                             f.c_str(), no, r.point);
            rows.emplace(r.point, r);
        }
    }
    std::vector<Row> all;
    for (auto &kv : rows) all.push_back(kv.second);
    if (!write_outputs(dir, s, all, why)) { std::fprintf(stderr, "dragon-verify: error: %s\n", why.c_str()); return 2; }
    std::string missing;
    long n_missing = 0;
    for (long i = 0; i < n; ++i)
        if (!rows.count(i) && n_missing++ < 20) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    long bad = 0;
    for (auto &r : all) bad += r.verdict != "CERTIFIED";
    std::printf("atlas-merge: %zu of %ld points merged into %s (manifest %s)%s%s\n", all.size(), n, dir.c_str(), id.c_str(),
                n_missing ? "; missing points: " : "", (missing + (n_missing > 20 ? ", ..." : "")).c_str());
    return n_missing || bad ? 1 : 0;
}

}  // namespace atlas
}  // namespace dv
