/* casefile.c - strict claim-file loading: jansson parses (syntax, duplicate
 * keys); a second pass over the same text records where each value stands and
 * its exact decimal text, so every later error names line, column and field. */
#include "dragon/casefile.h"
#include <jansson.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- locator ---------------------------------------------------------------- */

typedef struct loc_entry {
    char path[128];
    int line, col;
    char raw[64];
} loc_entry;

typedef struct locator {
    const char *s;
    size_t n, i;
    int line, col;
    loc_entry *e;
    size_t ne, cap;
    int depth;
    size_t *hash; /* open addressing over e by path (loc_index), hcap slots; NULL: linear search */
    size_t hcap;
} locator;

static void adv(locator *L)
{
    if (L->i < L->n) {
        if (L->s[L->i] == '\n') { L->line++; L->col = 1; }
        else if (((unsigned char)L->s[L->i] & 0xC0) != 0x80) L->col++;
        L->i++;
    }
}

static void skip_ws(locator *L)
{
    while (L->i < L->n && (L->s[L->i] == ' ' || L->s[L->i] == '\t' || L->s[L->i] == '\n' || L->s[L->i] == '\r'))
        adv(L);
}

static void record(locator *L, const char *path, int line, int col, const char *raw, size_t rawlen)
{
    if (L->ne == L->cap) {
        size_t nc = L->cap ? 2 * L->cap : 64;
        loc_entry *ne = realloc(L->e, nc * sizeof *ne);
        if (!ne) return;
        L->e = ne;
        L->cap = nc;
    }
    loc_entry *e = &L->e[L->ne++];
    size_t pl = strlen(path);
    if (pl >= sizeof e->path) pl = sizeof e->path - 1;
    memcpy(e->path, path, pl);
    e->path[pl] = 0;
    e->line = line;
    e->col = col;
    if (rawlen >= sizeof e->raw) rawlen = sizeof e->raw - 1;
    memcpy(e->raw, raw, rawlen);
    e->raw[rawlen] = 0;
}

static int hexval(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* Four hex digits after "\u" at L->i (the 'u'); -1 if malformed. Advances past them. */
static long scan_u4(locator *L)
{
    long v = 0;
    adv(L); /* 'u' */
    for (int j = 0; j < 4; ++j) {
        int h = L->i < L->n ? hexval(L->s[L->i]) : -1;
        if (h < 0) return -1;
        v = v * 16 + h;
        adv(L);
    }
    return v;
}

static void put_utf8(char *buf, size_t len, size_t *k, unsigned long cp)
{
    unsigned char o[4];
    size_t n;
    if (cp < 0x80) { o[0] = (unsigned char)cp; n = 1; }
    else if (cp < 0x800) { o[0] = (unsigned char)(0xC0 | (cp >> 6)); o[1] = (unsigned char)(0x80 | (cp & 0x3F)); n = 2; }
    else if (cp < 0x10000) {
        o[0] = (unsigned char)(0xE0 | (cp >> 12)); o[1] = (unsigned char)(0x80 | ((cp >> 6) & 0x3F));
        o[2] = (unsigned char)(0x80 | (cp & 0x3F)); n = 3;
    } else {
        o[0] = (unsigned char)(0xF0 | (cp >> 18)); o[1] = (unsigned char)(0x80 | ((cp >> 12) & 0x3F));
        o[2] = (unsigned char)(0x80 | ((cp >> 6) & 0x3F)); o[3] = (unsigned char)(0x80 | (cp & 0x3F)); n = 4;
    }
    for (size_t j = 0; j < n; ++j)
        if (*k + 1 < len) buf[(*k)++] = (char)o[j];
}

/* Reads a string token and leaves its decoded body in buf (UTF-8, escapes
 * resolved as jansson resolves them), so that the paths recorded here are the
 * keys jansson reports: "\u0074olerance" is the key "tolerance" in both. jansson
 * has already accepted the text, so every escape is well formed; a body too
 * long for buf is cut (such a key is unknown anyway, and named from jansson's side). */
static void scan_string(locator *L, char *buf, size_t len)
{
    size_t k = 0;
    adv(L); /* opening quote */
    while (L->i < L->n && L->s[L->i] != '"') {
        if (L->s[L->i] != '\\') {
            if (k + 1 < len) buf[k++] = L->s[L->i];
            adv(L);
            continue;
        }
        adv(L); /* backslash */
        if (L->i >= L->n) break;
        char e = L->s[L->i];
        if (e == 'u') {
            long cp = scan_u4(L);
            if (cp >= 0xD800 && cp < 0xDC00 && L->i + 1 < L->n && L->s[L->i] == '\\' && L->s[L->i + 1] == 'u') {
                adv(L);
                long lo = scan_u4(L);
                if (lo >= 0xDC00 && lo < 0xE000) cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
            }
            if (cp >= 0) put_utf8(buf, len, &k, (unsigned long)cp);
            continue;
        }
        char d = e == 'b' ? '\b' : e == 'f' ? '\f' : e == 'n' ? '\n' : e == 'r' ? '\r' : e == 't' ? '\t' : e;
        if (k + 1 < len) buf[k++] = d;
        adv(L);
    }
    adv(L);
    if (len) buf[k < len ? k : len - 1] = 0;
}

/* out = a + b + c, cut to len - 1 bytes (what snprintf("%s%s%s") gives: the
   locator's paths are joined once per value, and snprintf was a tenth of a
   workbook check's case loads) */
static void join3(char *out, size_t len, const char *a, const char *b, const char *c)
{
    size_t k = 0;
    for (const char *p[3] = {a, b, c}, **q = p; q < p + 3; ++q)
        for (const char *s = *q; *s && k + 1 < len; ++s) out[k++] = *s;
    out[k] = 0;
}

static void scan_value(locator *L, const char *path)
{
    if (++L->depth > 4096) return;
    skip_ws(L);
    int line = L->line, col = L->col;
    size_t start = L->i;
    if (L->i >= L->n) return;
    char c = L->s[L->i];
    char sub[128];
    if (c == '{') {
        record(L, path, line, col, "{", 1);
        adv(L);
        skip_ws(L);
        while (L->i < L->n && L->s[L->i] != '}') {
            char key[96], at[130];
            int kl = L->line, kc = L->col;
            scan_string(L, key, sizeof key);
            skip_ws(L);
            adv(L); /* ':' */
            join3(sub, sizeof sub, path, path[0] ? "." : "", key);
            join3(at, sizeof at, "@", sub, ""); /* where the key itself stands */
            record(L, at, kl, kc, "", 0);
            scan_value(L, sub);
            skip_ws(L);
            if (L->i < L->n && L->s[L->i] == ',') { adv(L); skip_ws(L); }
            else break;
        }
        adv(L);
    } else if (c == '[') {
        record(L, path, line, col, "[", 1);
        adv(L);
        skip_ws(L);
        int idx = 0;
        while (L->i < L->n && L->s[L->i] != ']') {
            char ix[24];
            snprintf(ix, sizeof ix, "[%d]", idx++);
            join3(sub, sizeof sub, path, ix, "");
            scan_value(L, sub);
            skip_ws(L);
            if (L->i < L->n && L->s[L->i] == ',') adv(L);
            else break;
        }
        adv(L);
    } else if (c == '"') {
        char tmp[2];
        scan_string(L, tmp, sizeof tmp);
        record(L, path, line, col, "\"", 1);
    } else {
        while (L->i < L->n && strchr(",]} \t\r\n", L->s[L->i]) == NULL) adv(L);
        record(L, path, line, col, L->s + start, L->i - start);
    }
    L->depth--;
}

static size_t fnv(const char *s)
{
    size_t h = 1469598103934665603ULL;
    for (; *s; ++s) h = (h ^ (unsigned char)*s) * 1099511628211ULL;
    return h;
}

/* an index of the entries by path: a troupe of 100000 benches or a path of 100000
   pieces looks up each of its numbers in constant time (the first entry of a path wins) */
static void loc_index(locator *L)
{
    L->hcap = 16;
    while (L->hcap < 2 * L->ne) L->hcap *= 2;
    L->hash = malloc(sizeof(size_t) * L->hcap);
    if (!L->hash) return;
    for (size_t i = 0; i < L->hcap; ++i) L->hash[i] = (size_t)-1;
    for (size_t i = 0; i < L->ne; ++i) {
        size_t h = fnv(L->e[i].path) & (L->hcap - 1);
        int dup = 0;
        while (L->hash[h] != (size_t)-1) {
            if (strcmp(L->e[L->hash[h]].path, L->e[i].path) == 0) { dup = 1; break; }
            h = (h + 1) & (L->hcap - 1);
        }
        if (!dup) L->hash[h] = i;
    }
}

static const loc_entry *loc_find(const locator *L, const char *path)
{
    if (L->hash) {
        for (size_t h = fnv(path) & (L->hcap - 1); L->hash[h] != (size_t)-1; h = (h + 1) & (L->hcap - 1))
            if (strcmp(L->e[L->hash[h]].path, path) == 0) return &L->e[L->hash[h]];
        return NULL;
    }
    for (size_t i = 0; i < L->ne; ++i)
        if (strcmp(L->e[i].path, path) == 0) return &L->e[i];
    return NULL;
}

/* ---- errors -------------------------------------------------------------------- */

typedef struct ctx {
    locator L;
    dragon_error_t *err;
    const char *source;
} ctx;

static dragon_status verrf(ctx *X, int at_key, const char *path, const char *fmt, va_list ap)
{
    dragon_error_t *e = X->err;
    if (!e) return DRAGON_E_PARSE;
    memset(e, 0, sizeof *e);
    join3(e->source, sizeof e->source, X->source, "", "");
    join3(e->field, sizeof e->field, path, "", "");
    /* the key (for unknown fields) or the value itself, else its nearest enclosing container */
    char p[130];
    join3(p, sizeof p, "@", path, "");
    const loc_entry *ke = at_key ? loc_find(&X->L, p) : NULL;
    join3(p, sizeof p, path, "", "");
    for (;;) {
        if (ke) { e->line = ke->line; e->column = ke->col; break; }
        const loc_entry *le = loc_find(&X->L, p);
        if (le) { e->line = le->line; e->column = le->col; break; }
        char *cut = strrchr(p, '.');
        char *br = strrchr(p, '[');
        if (br && (!cut || br > cut)) cut = br;
        if (!cut) { le = loc_find(&X->L, ""); if (le) { e->line = le->line; e->column = le->col; } break; }
        *cut = 0;
    }
    vsnprintf(e->text, sizeof e->text, fmt, ap);
    return DRAGON_E_PARSE;
}

static dragon_status errf(ctx *X, const char *path, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    dragon_status s = verrf(X, 0, path, fmt, ap);
    va_end(ap);
    return s;
}

static dragon_status errf_key(ctx *X, const char *path, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    dragon_status s = verrf(X, 1, path, fmt, ap);
    va_end(ap);
    return s;
}

const char *dragon_error_format(const dragon_error_t *e, char *buf, size_t len)
{
    if (e->field[0])
        snprintf(buf, len, "%s:%d:%d: error: %s: %s", e->source, e->line, e->column, e->field, e->text);
    else
        snprintf(buf, len, "%s:%d:%d: error: %s", e->source, e->line, e->column, e->text);
    return buf;
}

/* ---- names ----------------------------------------------------------------------- */

static const char *KIND_NAMES[DRAGON_CLAIM_KIND_COUNT] = {
    "state", "collision_at", "safe_until", "first_collision", "min_pitch", "uturn", "max_head_speed"};

const char *dragon_claim_kind_name(dragon_claim_kind k)
{
    return (k >= 0 && k < DRAGON_CLAIM_KIND_COUNT) ? KIND_NAMES[k] : "?";
}

const char *dragon_expect_name(dragon_expect e)
{
    switch (e) {
    case DRAGON_EXPECT_CERTIFIED: return "certified";
    case DRAGON_EXPECT_REFUTED: return "refuted";
    case DRAGON_EXPECT_UNDECIDED: return "undecided";
    default: return "none";
    }
}

/* ---- field readers ----------------------------------------------------------------- */

static const char *type_name(const json_t *v)
{
    switch (json_typeof(v)) {
    case JSON_OBJECT: return "an object";
    case JSON_ARRAY: return "an array";
    case JSON_STRING: return "a string";
    case JSON_INTEGER: case JSON_REAL: return "a number";
    case JSON_TRUE: case JSON_FALSE: return "a boolean";
    default: return "null";
    }
}

static dragon_status check_keys(ctx *X, json_t *obj, const char *path, const char *const *allowed, const char *what)
{
    const char *key;
    json_t *v;
    json_object_foreach(obj, key, v) {
        int ok = 0;
        for (const char *const *a = allowed; *a; ++a)
            if (strcmp(*a, key) == 0) ok = 1;
        if (!ok) {
            char p[128], list[256] = "";
            join3(p, sizeof p, path, path[0] ? "." : "", key);
            for (const char *const *a = allowed; *a; ++a) {
                strncat(list, *a, sizeof list - strlen(list) - 1);
                if (a[1]) strncat(list, ", ", sizeof list - strlen(list) - 1);
            }
            return errf_key(X, p, "unknown field in %s (allowed: %s)", what, list);
        }
    }
    return DRAGON_OK;
}

static void set_default(dragon_number_t *n, const char *text)
{
    n->present = 0;
    n->value = strtod(text, NULL);
    join3(n->text, sizeof n->text, text, "", "");
    n->line = n->column = 0;
}

/* A number value at path p: its double from jansson and its exact text from the
 * locator. The exact text is what the verifier proves with, the double only a
 * hint: a number whose text cannot be found, is too long to keep whole, or does
 * not read back as jansson's value is refused here rather than passed on. */
static dragon_status take_num(ctx *X, json_t *v, const char *p, dragon_number_t *out)
{
    if (!json_is_number(v)) return errf(X, p, "must be a number, not %s", type_name(v));
    const loc_entry *le = loc_find(&X->L, p);
    out->present = 1;
    out->value = json_number_value(v);
    if (!le || !le->raw[0])
        return errf(X, p, "the exact text of this number could not be located in the file (please report this)");
    /* the locator keeps 63 characters: a longer text was cut, and must not be read as its prefix */
    if (strlen(le->raw) > 60) return errf(X, p, "has too many digits (at most 60)");
    join3(out->text, sizeof out->text, le->raw, "", "");
    out->line = le->line;
    out->column = le->col;
    if (!isfinite(out->value)) return errf(X, p, "must be a finite number (got %s)", out->text);
    const char *ex = strpbrk(out->text, "eE");
    if (ex) {
        const char *d = ex + 1 + (ex[1] == '+' || ex[1] == '-');
        while (*d == '0') ++d;
        if (strlen(d) > 5) return errf(X, p, "exponent out of range (got %s; at most 5 digits)", out->text);
    }
    char *end;
    double back = strtod(out->text, &end);
    if (*end || !(back == out->value))
        return errf(X, p, "the text %s does not read back as the parsed value (please report this)", out->text);
    return DRAGON_OK;
}

/* Reads a number field; absent -> default text (or "required" error if def == NULL and req). */
static dragon_status read_num(ctx *X, json_t *obj, const char *objpath, const char *key, int required,
                              const char *def, dragon_number_t *out, const char *kindname)
{
    char p[128];
    join3(p, sizeof p, objpath, objpath[0] ? "." : "", key);
    json_t *v = json_object_get(obj, key);
    if (!v) {
        if (required) {
            if (kindname) return errf(X, p, "required for kind \"%s\" but missing", kindname);
            return errf(X, p, "required but missing");
        }
        if (def) set_default(out, def);
        else memset(out, 0, sizeof *out);
        return DRAGON_OK;
    }
    return take_num(X, v, p, out);
}

static dragon_status range_err(ctx *X, const char *path, const dragon_number_t *n, const char *what)
{
    return errf(X, path, "%s (got %s)", what, n->text);
}

#define NEED(cond, path, num, what)                                    \
    do {                                                               \
        if ((num)->present && !(cond)) return range_err(X, path, num, what); \
    } while (0)

static dragon_status read_int(ctx *X, json_t *obj, const char *objpath, const char *key, int lo, int hi, int *out)
{
    char p[128];
    join3(p, sizeof p, objpath, objpath[0] ? "." : "", key);
    json_t *v = json_object_get(obj, key);
    if (!v) return DRAGON_OK;
    if (!json_is_integer(v)) {
        if (json_is_real(v)) return errf(X, p, "must be a whole number (no fraction or exponent)");
        return errf(X, p, "must be a whole number, not %s", type_name(v));
    }
    json_int_t x = json_integer_value(v);
    if (x < lo || x > hi) return errf(X, p, "must be from %d to %d (got %lld)", lo, hi, (long long)x);
    *out = (int)x;
    return DRAGON_OK;
}

/* two numbers: a point [x, y] (ordered = 0) or an interval [low, high] with low < high
   (ordered = 1); absent -> the defaults (d0 NULL: left absent) */
static dragon_status read_pair(ctx *X, json_t *obj, const char *objpath, const char *key, dragon_number_t out[2],
                               const char *d0, const char *d1, int ordered)
{
    char p[128], q[160];
    join3(p, sizeof p, objpath, ".", key);
    json_t *v = json_object_get(obj, key);
    if (!v) {
        if (d0) { set_default(&out[0], d0); set_default(&out[1], d1); }
        else memset(out, 0, 2 * sizeof *out);
        return DRAGON_OK;
    }
    if (!json_is_array(v) || json_array_size(v) != 2)
        return errf(X, p, "must be an array of two numbers %s", ordered ? "[low, high]" : "[x, y]");
    for (int i = 0; i < 2; ++i) {
        snprintf(q, sizeof q, "%s[%d]", p, i);
        dragon_status st = take_num(X, json_array_get(v, (size_t)i), q, &out[i]);
        if (st) return st;
    }
    if (ordered && !(out[0].value < out[1].value))
        return errf(X, p, "low end must be below high end (got [%s, %s])", out[0].text, out[1].text);
    return DRAGON_OK;
}

/* a list of one number per bench ("lengths", "widths"): n entries, exact texts kept */
static dragon_status read_bench_list(ctx *X, json_t *v, const char *key, int n, double **vals, dragon_number_t **texts)
{
    char p[64];
    join3(p, sizeof p, "model.", key, "");
    if (!json_is_array(v) || json_array_size(v) == 0) return errf(X, p, "must be an array of numbers, one per bench");
    if (json_array_size(v) != (size_t)n)
        return errf(X, p, "has %zu entries but the troupe has %d benches: give one per bench", json_array_size(v), n);
    *vals = calloc((size_t)n, sizeof **vals);
    *texts = calloc((size_t)n, sizeof **texts);
    if (!*vals || !*texts) return errf(X, p, "out of memory");
    for (int k = 0; k < n; ++k) {
        char q[80];
        snprintf(q, sizeof q, "%s[%d]", p, k);
        dragon_status s = take_num(X, json_array_get(v, (size_t)k), q, &(*texts)[k]);
        if (s) return s;
        (*vals)[k] = (*texts)[k].value;
    }
    return DRAGON_OK;
}

/* "path": { "start": [x, y], "heading": a, "pieces": [ {"line": {...}} | {"arc": {...}} | {"spiral": {...}} ], "head": s } */
static dragon_status read_model_path(ctx *X, json_t *pa, dragon_case_t *c)
{
    dragon_status s;
    if (!json_is_object(pa)) return errf(X, "model.path", "must be an object {start, heading, pieces, head}, not %s", type_name(pa));
    static const char *const allowed[] = {"start", "heading", "pieces", "head", NULL};
    if ((s = check_keys(X, pa, "model.path", allowed, "a path"))) return s;
    dragon_path_text_t *pt = &c->path_text;
    if ((s = read_pair(X, pa, "model.path", "start", pt->start, "0", "0", 0))) return s;
    if ((s = read_num(X, pa, "model.path", "heading", 0, "0", &pt->heading, NULL))) return s;
    if ((s = read_num(X, pa, "model.path", "head", 1, NULL, &pt->head, NULL))) return s;
    json_t *pcs = json_object_get(pa, "pieces");
    if (!pcs) return errf(X, "model.path.pieces", "required but missing (a list of {\"line\": ...}, {\"arc\": ...}, {\"spiral\": ...})");
    if (!json_is_array(pcs) || json_array_size(pcs) == 0)
        return errf(X, "model.path.pieces", "must be a non-empty array of pieces");
    size_t n = json_array_size(pcs);
    if (n > DRAGON_PATH_MAX_PIECES) return errf(X, "model.path.pieces", "has %zu pieces: at most %d", n, DRAGON_PATH_MAX_PIECES);
    pt->specs = calloc(n, sizeof *pt->specs);
    pt->text = calloc(n, sizeof *pt->text);
    if (!pt->specs || !pt->text) return errf(X, "model.path.pieces", "out of memory");
    pt->n = (int)n;
    for (size_t i = 0; i < n; ++i) {
        char p[96], q[128];
        snprintf(p, sizeof p, "model.path.pieces[%zu]", i);
        json_t *pc = json_array_get(pcs, i);
        const loc_entry *le = loc_find(&X->L, p);
        pt->text[i].line = le ? le->line : 0;
        pt->text[i].column = le ? le->col : 0;
        if (!json_is_object(pc) || json_object_size(pc) != 1)
            return errf(X, p, "must be an object with one key: line, arc or spiral");
        const char *kind = json_object_iter_key(json_object_iter(pc));
        json_t *body = json_object_iter_value(json_object_iter(pc));
        join3(q, sizeof q, p, ".", kind);
        dragon_piece_spec_t *sp = &pt->specs[i];
        dragon_piece_text_t *tx = &pt->text[i];
        if (!json_is_object(body)) return errf(X, q, "must be an object, not %s", type_name(body));
        if (!strcmp(kind, "line")) {
            static const char *const a_line[] = {"length", NULL};
            if ((s = check_keys(X, body, q, a_line, "a line"))) return s;
            if ((s = read_num(X, body, q, "length", 1, NULL, &tx->length, "line"))) return s;
            sp->kind = DRAGON_LINE;
            sp->length = tx->length.value;
        } else if (!strcmp(kind, "arc")) {
            static const char *const a_arc[] = {"radius", "sweep", NULL};
            if ((s = check_keys(X, body, q, a_arc, "an arc"))) return s;
            if ((s = read_num(X, body, q, "radius", 1, NULL, &tx->radius, "arc"))) return s;
            if ((s = read_num(X, body, q, "sweep", 1, NULL, &tx->sweep, "arc"))) return s;
            sp->kind = DRAGON_ARC;
            sp->radius = tx->radius.value;
            sp->sweep = tx->sweep.value;
        } else if (!strcmp(kind, "spiral")) {
            static const char *const a_sp[] = {"pitch", "from", "to", "mirror", NULL};
            if ((s = check_keys(X, body, q, a_sp, "a spiral"))) return s;
            if ((s = read_num(X, body, q, "pitch", 1, NULL, &tx->pitch, "spiral"))) return s;
            if ((s = read_num(X, body, q, "from", 1, NULL, &tx->from, "spiral"))) return s;
            if ((s = read_num(X, body, q, "to", 1, NULL, &tx->to, "spiral"))) return s;
            json_t *mi = json_object_get(body, "mirror");
            if (mi && !json_is_boolean(mi)) {
                char r[150];
                join3(r, sizeof r, q, ".mirror", "");
                return errf(X, r, "must be true or false, not %s", type_name(mi));
            }
            sp->kind = DRAGON_SPIRAL;
            sp->pitch = tx->pitch.value;
            sp->from = tx->from.value;
            sp->to = tx->to.value;
            sp->mirror = mi && json_is_true(mi);
        } else {
            return errf_key(X, q, "unknown piece (allowed: line, arc, spiral)");
        }
        char why[200], r[160];
        const char *bad = dragon_piece_spec_check(sp, why, sizeof why);
        if (bad) {
            join3(r, sizeof r, q, ".", bad);
            return errf(X, r, "%s", why);
        }
    }
    c->path = calloc(1, sizeof *c->path);
    if (!c->path) return errf(X, "model.path", "out of memory");
    double st[2] = {pt->start[0].value, pt->start[1].value};
    char why[320];
    int bad = -1;
    dragon_status b = dragon_path_build(pt->specs, pt->n, st, pt->heading.value, c->path, &bad, why, sizeof why);
    if (b == DRAGON_E_NOMEM) return errf(X, "model.path", "out of memory");
    if (b != DRAGON_OK) {
        char p[96];
        if (bad >= 0) snprintf(p, sizeof p, "model.path.pieces[%d]", bad);
        else snprintf(p, sizeof p, "model.path");
        return errf(X, p, "%s", why);
    }
    c->model.path = c->path;
    c->model.path_head = pt->head.value;
    return DRAGON_OK;
}

static dragon_status read_model(ctx *X, json_t *mo, dragon_case_t *c)
{
    dragon_model_t *m = &c->model;
    dragon_model_text_t *t = &c->model_text;
    *m = dragon_model_default();
    set_default(&t->pitch, "0.55");
    set_default(&t->head_speed, "1");
    set_default(&t->head_length, "3.41");
    set_default(&t->body_length, "2.20");
    set_default(&t->width, "0.30");
    set_default(&t->handle_inset, "0.275");
    set_default(&t->tail_length, "2.20");
    if (!mo) return DRAGON_OK;
    if (!json_is_object(mo)) return errf(X, "model", "must be an object, not %s", type_name(mo));
    static const char *const allowed[] = {"pitch", "head_speed", "start_turn", "benches", "head_length", "body_length",
                                          "tail_length", "width", "handle_inset", "lengths", "widths", "path", NULL};
    dragon_status s = check_keys(X, mo, "model", allowed, "model");
    if (s) return s;
    struct { const char *k; dragon_number_t *n; double *d; } f[] = {
        {"pitch", &t->pitch, &m->pitch}, {"head_speed", &t->head_speed, &m->head_speed},
        {"head_length", &t->head_length, &m->head_length}, {"body_length", &t->body_length, &m->body_length},
        {"tail_length", &t->tail_length, &m->tail_length},
        {"width", &t->width, &m->width}, {"handle_inset", &t->handle_inset, &m->handle_inset}};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; ++i) {
        if (!json_object_get(mo, f[i].k)) continue;
        if ((s = read_num(X, mo, "model", f[i].k, 0, NULL, f[i].n, NULL))) return s;
        *f[i].d = f[i].n->value;
    }
    if (!t->tail_length.present) {  /* the tail is a body section unless said otherwise */
        t->tail_length = t->body_length;
        t->tail_length.present = 0;
        m->tail_length = m->body_length;
    }
    if ((s = read_int(X, mo, "model", "start_turn", -2147483647, 2147483647, &m->start_turn))) return s;
    json_t *ls = json_object_get(mo, "lengths"), *ws = json_object_get(mo, "widths"), *pa = json_object_get(mo, "path");
    if (json_object_get(mo, "benches")) {
        if ((s = read_int(X, mo, "model", "benches", -2147483647, 2147483647, &m->benches))) return s;
    } else if (ls && json_is_array(ls)) {
        m->benches = (int)json_array_size(ls);  /* one length per bench gives the count */
    } else if (ws && json_is_array(ws)) {
        m->benches = (int)json_array_size(ws);
    }
    if (m->benches < 1 || m->benches > 100000) return errf(X, "model.benches", "must be an integer from 1 to 100000");
    if (ls) {
        static const char *const scalar[] = {"head_length", "body_length", "tail_length"};
        for (int i = 0; i < 3; ++i)
            if (json_object_get(mo, scalar[i])) {
                char p[64];
                join3(p, sizeof p, "model.", scalar[i], "");
                return errf_key(X, p, "not with \"lengths\": the list gives every bench's length");
            }
        if ((s = read_bench_list(X, ls, "lengths", m->benches, &c->lengths, &t->lengths))) return s;
        m->lengths = c->lengths;
    }
    if (ws) {
        if (json_object_get(mo, "width")) return errf_key(X, "model.width", "not with \"widths\": the list gives every bench's width");
        if ((s = read_bench_list(X, ws, "widths", m->benches, &c->widths, &t->widths))) return s;
        m->widths = c->widths;
    }
    if (pa) {
        static const char *const spiral_only[] = {"pitch", "start_turn"};
        for (int i = 0; i < 2; ++i)
            if (json_object_get(mo, spiral_only[i])) {
                char p[64];
                join3(p, sizeof p, "model.", spiral_only[i], "");
                return errf_key(X, p, "does not apply with a \"path\" (the path's pieces say where the troupe goes)");
            }
        if ((s = read_model_path(X, pa, c))) return s;
    }
    char field[64], why[256], p[96];
    if (dragon_model_check(m, field, sizeof field, why, sizeof why) != DRAGON_OK) {
        join3(p, sizeof p, "model.", field, "");
        return errf(X, p, "%s", why);
    }
    return DRAGON_OK;
}

static dragon_status read_handles(ctx *X, json_t *cl, dragon_case_t *c)
{
    json_t *hs = json_object_get(cl, "handles");
    if (!hs) return errf(X, "claim.handles", "required for kind \"state\" but missing");
    if (!json_is_array(hs) || json_array_size(hs) == 0)
        return errf(X, "claim.handles", "must be a non-empty array of {index, x?, y?, speed?}");
    size_t n = json_array_size(hs);
    if (n > 100000) return errf(X, "claim.handles", "has too many entries");
    c->handles = calloc(n, sizeof *c->handles);
    if (!c->handles) return errf(X, "claim.handles", "out of memory");
    c->n_handles = (int)n;
    static const char *const allowed[] = {"index", "x", "y", "speed", NULL};
    for (size_t i = 0; i < n; ++i) {
        char p[96];
        snprintf(p, sizeof p, "claim.handles[%zu]", i);
        json_t *h = json_array_get(hs, i);
        if (!json_is_object(h)) return errf(X, p, "must be an object {index, x, y, speed?}, not %s", type_name(h));
        dragon_status s = check_keys(X, h, p, allowed, "a handle");
        if (s) return s;
        dragon_handle_claim_t *hc = &c->handles[i];
        const loc_entry *le = loc_find(&X->L, p);
        hc->line = le ? le->line : 0;
        hc->column = le ? le->col : 0;
        char q[128];
        join3(q, sizeof q, p, ".index", "");
        if (!json_object_get(h, "index")) return errf(X, q, "required but missing");
        hc->index = -1;
        if ((s = read_int(X, h, p, "index", 0, c->model.benches, &hc->index))) return s;
        if ((s = read_num(X, h, p, "x", 0, NULL, &hc->x, NULL))) return s;
        if ((s = read_num(X, h, p, "y", 0, NULL, &hc->y, NULL))) return s;
        if ((s = read_num(X, h, p, "speed", 0, NULL, &hc->speed, NULL))) return s;
        if (!hc->x.present && !hc->y.present && !hc->speed.present)
            return errf(X, p, "claims nothing: give at least one of x, y, speed");
        join3(q, sizeof q, p, ".x", "");
        NEED(fabs(hc->x.value) <= 1e4, q, &hc->x, "must be within 10 km of the centre");
        join3(q, sizeof q, p, ".y", "");
        NEED(fabs(hc->y.value) <= 1e4, q, &hc->y, "must be within 10 km of the centre");
        join3(q, sizeof q, p, ".speed", "");
        NEED(hc->speed.value >= 0 && hc->speed.value <= 1e3, q, &hc->speed, "must be >= 0 and <= 1000 m/s");
    }
    return DRAGON_OK;
}

/* "path" ("spiral" | "uturn") with the U-turn's radius and ratio (state, safe_until) */
static dragon_status read_path(ctx *X, json_t *cl, dragon_case_t *c, const char *kn)
{
    dragon_status s;
    json_t *pa = json_object_get(cl, "path");
    if (c->model.path) {  /* the model's own path: the claim names no other */
        const char *extra = pa ? "claim.path" : json_object_get(cl, "radius") ? "claim.radius" : json_object_get(cl, "ratio") ? "claim.ratio" : NULL;
        if (extra) return errf_key(X, extra, "does not apply: the model has its own \"path\"");
        return DRAGON_OK;
    }
    if (pa) {
        const char *v = json_is_string(pa) ? json_string_value(pa) : NULL;
        if (!v || (strcmp(v, "spiral") && strcmp(v, "uturn")))
            return errf(X, "claim.path", "must be \"spiral\" or \"uturn\"");
        c->uturn_path = !strcmp(v, "uturn");
    }
    if (c->uturn_path) {
        /* the U-turn's pitch is the model's, 1.7 m unless the model gives one */
        if (!c->model_text.pitch.present) {
            set_default(&c->model_text.pitch, "1.7");
            c->model.pitch = 1.7;
        }
        if ((s = read_num(X, cl, "claim", "radius", 0, "4.5", &c->radius, kn))) return s;
        if ((s = read_num(X, cl, "claim", "ratio", 0, "2", &c->ratio, kn))) return s;
        NEED(c->radius.value > 0 && c->radius.value < c->model.pitch * c->model.start_turn, "claim.radius", &c->radius,
             "must be > 0 and below the start radius");
        NEED(c->ratio.value >= 1e-3 && c->ratio.value <= 1e3, "claim.ratio", &c->ratio, "must be from 0.001 to 1000");
    } else {
        const char *extra = json_object_get(cl, "radius") ? "claim.radius" : json_object_get(cl, "ratio") ? "claim.ratio" :
                            json_object_get(cl, "from") ? "claim.from" : NULL;
        if (extra) return errf(X, extra, "only with \"path\": \"uturn\"");
    }
    return DRAGON_OK;
}

/* "atlas": the point of an atlas this case is (dragon-verify --atlas --emit): the
 * manifest's id, the point's index and its varied fields as decimal texts. Kept as
 * compact JSON text; such a case asks for its claim's value (time, pitch, speed,
 * length), so that value may be absent. */
static dragon_status read_atlas(ctx *X, json_t *at, dragon_case_t *c)
{
    if (!at) return DRAGON_OK;
    if (!json_is_object(at)) return errf(X, "atlas", "must be an object, not %s", type_name(at));
    static const char *const allowed[] = {"manifest", "point", "values", NULL};
    dragon_status s = check_keys(X, at, "atlas", allowed, "an atlas point");
    if (s) return s;
    json_t *m = json_object_get(at, "manifest"), *pt = json_object_get(at, "point"), *vs = json_object_get(at, "values");
    if (!m) return errf(X, "atlas.manifest", "required but missing (the id of the atlas's manifest.json)");
    if (!json_is_string(m) || json_string_length(m) == 0 || json_string_length(m) > 64)
        return errf(X, "atlas.manifest", "must be a non-empty string of at most 64 bytes");
    if (!pt) return errf(X, "atlas.point", "required but missing (the point's index in the manifest)");
    if (!json_is_integer(pt) || json_integer_value(pt) < 0 || json_integer_value(pt) > 9999)
        return errf(X, "atlas.point", "must be an integer from 0 to 9999");
    if (!vs) return errf(X, "atlas.values", "required but missing (the varied fields, as decimal texts)");
    if (!json_is_object(vs)) return errf(X, "atlas.values", "must be an object of field: \"decimal\"");
    const char *k;
    json_t *v;
    json_object_foreach(vs, k, v) {
        char p[128];
        snprintf(p, sizeof p, "atlas.values.%.100s", k);
        if (!json_is_string(v) || json_string_length(v) == 0 || json_string_length(v) > 60)
            return errf(X, p, "must be a decimal text such as \"0.45\"");
    }
    c->atlas = json_dumps(at, JSON_COMPACT | JSON_PRESERVE_ORDER);
    if (!c->atlas) return errf(X, "atlas", "out of memory");
    return DRAGON_OK;
}

static dragon_status read_claim(ctx *X, json_t *cl, dragon_case_t *c)
{
    if (!cl) return errf(X, "claim", "required but missing");
    if (!json_is_object(cl)) return errf(X, "claim", "must be an object, not %s", type_name(cl));
    const loc_entry *le = loc_find(&X->L, "claim");
    c->claim_line = le ? le->line : 0;
    c->claim_column = le ? le->col : 0;
    json_t *k = json_object_get(cl, "kind");
    if (!k) return errf(X, "claim.kind", "required but missing (one of state, collision_at, safe_until, first_collision, min_pitch, uturn, max_head_speed)");
    if (!json_is_string(k)) return errf(X, "claim.kind", "must be a string, not %s", type_name(k));
    int kind = -1;
    for (int i = 0; i < DRAGON_CLAIM_KIND_COUNT; ++i)
        if (strcmp(json_string_value(k), KIND_NAMES[i]) == 0) kind = i;
    if (kind < 0)
        return errf(X, "claim.kind", "unknown kind \"%.40s\" (one of state, collision_at, safe_until, first_collision, min_pitch, uturn, max_head_speed)",
                    json_string_value(k));
    c->kind = (dragon_claim_kind)kind;
    const char *kn = KIND_NAMES[kind];
    if (c->atlas && kind != DRAGON_CLAIM_FIRST_COLLISION && kind != DRAGON_CLAIM_MIN_PITCH && kind != DRAGON_CLAIM_UTURN &&
        kind != DRAGON_CLAIM_MAX_HEAD_SPEED)
        return errf(X, "claim.kind", "an atlas point asks for first_collision, min_pitch, uturn or max_head_speed, not \"%s\"", kn);
    static const char *const a_state[] = {"kind", "time", "handles", "tolerance", "path", "radius", "ratio", NULL};
    static const char *const a_coll[] = {"kind", "time", "pair", "collides", NULL};
    static const char *const a_safe[] = {"kind", "time", "path", "radius", "ratio", "from", NULL};
    static const char *const a_first[] = {"kind", "time", "tolerance", "pair", NULL};
    static const char *const a_pitch[] = {"kind", "pitch", "tolerance", "radius", "range", NULL};
    static const char *const a_uturn[] = {"kind", "pitch", "radius", "ratio", "length", "tolerance", "r1", "r2", NULL};
    static const char *const a_speed[] = {"kind", "speed", "tolerance", "limit", "window", "pitch", "radius", "ratio", NULL};
    static const char *const *allowed[] = {a_state, a_coll, a_safe, a_first, a_pitch, a_uturn, a_speed};
    char what[64];
    snprintf(what, sizeof what, "a \"%s\" claim", kn);
    dragon_status s = check_keys(X, cl, "claim", allowed[kind], what);
    if (s) return s;
    int needs_time = kind < DRAGON_CLAIM_FIRST_COLLISION || (kind == DRAGON_CLAIM_FIRST_COLLISION && !c->atlas);
    int needs_tol = kind == DRAGON_CLAIM_STATE || kind == DRAGON_CLAIM_FIRST_COLLISION || kind >= DRAGON_CLAIM_MIN_PITCH;
    if ((s = read_num(X, cl, "claim", "time", needs_time, NULL, &c->time, kn))) return s;
    if ((s = read_num(X, cl, "claim", "tolerance", needs_tol, NULL, &c->tolerance, kn))) return s;
    int uturn_safe = kind == DRAGON_CLAIM_SAFE_UNTIL && ((json_is_string(json_object_get(cl, "path")) &&
                     !strcmp(json_string_value(json_object_get(cl, "path")), "uturn")) || c->model.path);
    if ((kind == DRAGON_CLAIM_SAFE_UNTIL && !uturn_safe) || kind == DRAGON_CLAIM_FIRST_COLLISION)
        NEED(c->time.value >= 0 && c->time.value <= 1e5, "claim.time", &c->time, "must be >= 0 s and <= 100000 s");
    else
        NEED(fabs(c->time.value) <= 1e5, "claim.time", &c->time, "must be within +-100000 s");
    NEED(c->tolerance.value > 0 && c->tolerance.value <= 1e3, "claim.tolerance", &c->tolerance, "must be > 0 and <= 1000");
    switch (kind) {
    case DRAGON_CLAIM_SAFE_UNTIL:
        if ((s = read_path(X, cl, c, kn))) return s;
        if (c->model.path) {  /* on the model's path: no collision for t in [from, time], from 0 by default */
            if ((s = read_num(X, cl, "claim", "from", 0, "0", &c->from, kn))) return s;
            NEED(fabs(c->from.value) <= 1e5, "claim.from", &c->from, "must be within +-100000 s");
            NEED(c->from.value < c->time.value, "claim.from", &c->from, "must be below claim.time");
        } else if (c->uturn_path) {
            if ((s = read_num(X, cl, "claim", "from", 0, "-100", &c->from, kn))) return s;
            NEED(fabs(c->from.value) <= 1e5, "claim.from", &c->from, "must be within +-100000 s");
            NEED(c->from.value < c->time.value, "claim.from", &c->from, "must be below claim.time");
        }
        return DRAGON_OK;
    case DRAGON_CLAIM_STATE: {
        if ((s = read_path(X, cl, c, kn))) return s;
        return read_handles(X, cl, c);
    }
    case DRAGON_CLAIM_COLLISION_AT:
    case DRAGON_CLAIM_FIRST_COLLISION: {
        json_t *pr = json_object_get(cl, "pair");
        if (pr) {
            if (!json_is_array(pr) || json_array_size(pr) != 2 || !json_is_integer(json_array_get(pr, 0)) ||
                !json_is_integer(json_array_get(pr, 1)))
                return errf(X, "claim.pair", "must be an array of two bench indices [k, m] (0 = head)");
            for (int i = 0; i < 2; ++i) {
                json_int_t v = json_integer_value(json_array_get(pr, (size_t)i));
                char q[32];
                snprintf(q, sizeof q, "claim.pair[%d]", i);
                if (v < 0 || v >= c->model.benches)
                    return errf(X, q, "bench index must be from 0 to %d (got %lld)", c->model.benches - 1, (long long)v);
                c->pair[i] = (int)v;
            }
            if (abs(c->pair[0] - c->pair[1]) < 2)
                return errf(X, "claim.pair", "benches %d and %d are %s: only benches at least two apart can collide (adjacent benches overlap at their hinge and are exempt)",
                            c->pair[0], c->pair[1], c->pair[0] == c->pair[1] ? "the same bench" : "adjacent");
            c->has_pair = 1;
        } else if (kind == DRAGON_CLAIM_COLLISION_AT) {
            return errf(X, "claim.pair", "required for kind \"collision_at\" but missing");
        }
        if (kind == DRAGON_CLAIM_COLLISION_AT) {
            json_t *co = json_object_get(cl, "collides");
            if (!co) return errf(X, "claim.collides", "required for kind \"collision_at\" but missing");
            if (!json_is_boolean(co)) return errf(X, "claim.collides", "must be true or false, not %s", type_name(co));
            c->has_collides = 1;
            c->collides = json_is_true(co);
        }
        return DRAGON_OK;
    }
    case DRAGON_CLAIM_MIN_PITCH: {
        if (c->model.path)
            return errf(X, "claim.kind", "\"min_pitch\" is a question about the spiral's pitch: it does not apply to a model "
                        "with a \"path\" (give the model without one)");
        if ((s = read_num(X, cl, "claim", "pitch", !c->atlas, NULL, &c->pitch, kn))) return s;
        if ((s = read_num(X, cl, "claim", "radius", 0, "4.5", &c->radius, kn))) return s;
        if ((s = read_pair(X, cl, "claim", "range", c->range, NULL, NULL, 1))) return s;
        const int has_p = c->pitch.present;  /* an atlas point asks for the pitch */
        char why[400];
        snprintf(why, sizeof why, "must exceed the bench width %.17g m (the benches cannot fit otherwise) and be <= 100 m", c->model.width);
        NEED(c->pitch.value > c->model.width && c->pitch.value <= 100, "claim.pitch", &c->pitch, why);
        NEED(!has_p || c->pitch.value - c->tolerance.value > c->model.width, "claim.tolerance", &c->tolerance,
             "pitch - tolerance must stay above the bench width (the benches cannot fit otherwise)");
        NEED(c->radius.value > 0 && c->radius.value <= 1e3, "claim.radius", &c->radius, "must be > 0 and <= 1000 m");
        NEED(c->range[0].value > c->model.width, "claim.range[0]", &c->range[0], why);
        NEED(c->range[1].value <= 100, "claim.range[1]", &c->range[1], "must be <= 100 m");
        /* below radius / start_turn the head starts inside the circle: the question has
         * no answer there (in doubles with a little slack; dragon-verify re-checks exactly) */
        double rk = c->radius.value / c->model.start_turn, rslack = 1e-12 * (1 + rk);
        snprintf(why, sizeof why,
                 "is below radius / start_turn = %.17g m: for smaller pitches the head starts inside the %s m circle "
                 "(it starts at radius pitch x start_turn), so the question has no answer there",
                 rk, c->radius.text);
        NEED(c->range[0].value >= rk - rslack, "claim.range[0]", &c->range[0], why);
        NEED(!has_p || c->pitch.value - c->tolerance.value >= rk - rslack || c->range[0].present, "claim.tolerance", &c->tolerance,
             "pitch - tolerance is below radius / start_turn: for smaller pitches the head starts inside the circle");
        /* in doubles, with a little slack so that exactly valid claims (0.66 = 0.7 - 0.04)
         * are not refused by rounding: dragon-verify checks both on the exact decimals */
        double slack = 1e-12 * (1 + fabs(c->pitch.value));
        if (has_p && c->range[0].present && !(c->range[0].value <= c->pitch.value - c->tolerance.value + slack))
            return errf(X, "claim.range", "range must start at or below pitch - tolerance");
        if (has_p && c->range[1].present && !(c->range[1].value >= c->pitch.value + c->tolerance.value - slack))
            return errf(X, "claim.range", "range must end at or above pitch + tolerance");
        return DRAGON_OK;
    }
    case DRAGON_CLAIM_UTURN:
        if (c->model.path)
            return errf(X, "claim.kind", "\"uturn\" is a question about the contest's S-curve: it does not apply to a model "
                        "with a \"path\"");
        if ((s = read_num(X, cl, "claim", "pitch", 0, "1.7", &c->pitch, kn))) return s;
        if ((s = read_num(X, cl, "claim", "radius", 0, "4.5", &c->radius, kn))) return s;
        if ((s = read_num(X, cl, "claim", "ratio", 0, "2", &c->ratio, kn))) return s;
        if ((s = read_num(X, cl, "claim", "length", !c->atlas, NULL, &c->length, kn))) return s;
        if ((s = read_num(X, cl, "claim", "r1", 0, NULL, &c->r1, kn))) return s;
        if ((s = read_num(X, cl, "claim", "r2", 0, NULL, &c->r2, kn))) return s;
        NEED(c->pitch.value > c->model.width && c->pitch.value <= 100, "claim.pitch", &c->pitch, "must exceed the bench width and be <= 100 m");
        NEED(c->radius.value > 0 && c->radius.value <= 1e3, "claim.radius", &c->radius, "must be > 0 and <= 1000 m");
        NEED(c->ratio.value >= 1e-3 && c->ratio.value <= 1e3, "claim.ratio", &c->ratio, "must be from 0.001 to 1000");
        NEED(c->length.value > 0 && c->length.value <= 1e4, "claim.length", &c->length, "must be > 0 and <= 10000 m");
        NEED(c->r1.value > 0 && c->r1.value <= 1e3, "claim.r1", &c->r1, "must be > 0 and <= 1000 m");
        NEED(c->r2.value > 0 && c->r2.value <= 1e3, "claim.r2", &c->r2, "must be > 0 and <= 1000 m");
        return DRAGON_OK;
    case DRAGON_CLAIM_MAX_HEAD_SPEED:
        if ((s = read_num(X, cl, "claim", "speed", !c->atlas, NULL, &c->speed, kn))) return s;
        if (c->model.path) {  /* on the model's path: its pieces, and a window the claim must give */
            const char *extra = json_object_get(cl, "pitch") ? "claim.pitch" : json_object_get(cl, "radius") ? "claim.radius" :
                                json_object_get(cl, "ratio") ? "claim.ratio" : NULL;
            if (extra) return errf_key(X, extra, "does not apply: the model has its own \"path\"");
            if (!json_object_get(cl, "window"))
                return errf(X, "claim.window", "required with a model \"path\" (the instants [t0, t1], t0 <= 0 <= t1, the head at path.head + speed t)");
        } else {
            if ((s = read_num(X, cl, "claim", "pitch", 0, "1.7", &c->pitch, kn))) return s;
            if ((s = read_num(X, cl, "claim", "radius", 0, "4.5", &c->radius, kn))) return s;
            if ((s = read_num(X, cl, "claim", "ratio", 0, "2", &c->ratio, kn))) return s;
            NEED(c->pitch.value > c->model.width && c->pitch.value <= 100, "claim.pitch", &c->pitch, "must exceed the bench width and be <= 100 m");
            NEED(c->radius.value > 0 && c->radius.value < c->pitch.value * c->model.start_turn, "claim.radius", &c->radius, "must be > 0 and below the start radius");
            NEED(c->ratio.value >= 1e-3 && c->ratio.value <= 1e3, "claim.ratio", &c->ratio, "must be from 0.001 to 1000");
        }
        if ((s = read_num(X, cl, "claim", "limit", 0, "2", &c->limit, kn))) return s;
        if ((s = read_pair(X, cl, "claim", "window", c->window, "-100", "100", 1))) return s;
        NEED(c->speed.value > 0 && c->speed.value <= 1e3, "claim.speed", &c->speed, "must be > 0 and <= 1000 m/s");
        NEED(!c->speed.present || c->speed.value - c->tolerance.value > 0, "claim.tolerance", &c->tolerance, "speed - tolerance must stay > 0");
        NEED(c->limit.value > 0 && c->limit.value <= 1e3, "claim.limit", &c->limit, "must be > 0 and <= 1000 m/s");
        NEED(fabs(c->window[0].value) <= 1e5, "claim.window[0]", &c->window[0], "must be within +-100000 s");
        NEED(fabs(c->window[1].value) <= 1e5, "claim.window[1]", &c->window[1], "must be within +-100000 s");
        NEED(c->window[1].value > c->window[0].value, "claim.window", &c->window[1], "must end after it starts");
        /* "the largest head speed is v" is a statement about nested windows of head
         * positions [v w0, v w1]: they grow with v only when the window holds t = 0 */
        if (!(c->window[0].value <= 0 && c->window[1].value >= 0))
            return errf(X, "claim.window", "must contain 0 s, the instant the head enters the turn (got [%s, %s]): "
                        "over a window without it a higher head speed can be safe again, so no largest speed is defined",
                        c->window[0].text, c->window[1].text);
        return DRAGON_OK;
    default:
        return DRAGON_OK;
    }
}

dragon_status dragon_case_load_string(const char *text, size_t len, const char *source, dragon_case_t *c,
                                      dragon_error_t *err)
{
    if (!c) return DRAGON_E_INVAL;
    memset(c, 0, sizeof *c);
    ctx X;
    memset(&X, 0, sizeof X);
    X.err = err;
    X.source = source ? source : "<input>";
    if (!text) return errf(&X, "", "no input");
    json_error_t je;
    json_t *root = json_loadb(text, len, JSON_REJECT_DUPLICATES, &je);
    if (!root) {
        if (err) {
            memset(err, 0, sizeof *err);
            join3(err->source, sizeof err->source, X.source, "", "");
            err->line = je.line > 0 ? je.line : 1;
            err->column = je.column > 0 ? je.column : 1;
            /* jansson points at the last character of the token it names
               ("... near 'tok'"); point at its first character instead. */
            const char *q = strstr(je.text, "near '");
            const char *qe = q ? strrchr(je.text, '\'') : NULL;
            if (q && qe && qe > q + 6) {
                int chars = 0;
                for (const char *ch = q + 6; ch < qe; ++ch)
                    if (((unsigned char)*ch & 0xC0) != 0x80) ++chars;
                if (err->column - (chars - 1) >= 1) err->column -= chars - 1;
            }
            const char *hint = "";
            if (strstr(je.text, "invalid token") && (strstr(je.text, "NaN") || strstr(je.text, "Infinity") ||
                                                      strstr(je.text, "nan") || strstr(je.text, "inf")))
                hint = " (JSON has no NaN or Infinity: give a finite number)";
            snprintf(err->text, sizeof err->text, "malformed JSON: %s%s", je.text, hint);
        }
        return DRAGON_E_PARSE;
    }
    X.L.s = text;
    X.L.n = len;
    X.L.line = 1;
    X.L.col = 1;
    scan_value(&X.L, "");
    loc_index(&X.L);
    dragon_status s = DRAGON_OK;
    static const char *const top[] = {"id", "source", "model", "claim", "expect", "note", "atlas", NULL};
    if (!json_is_object(root)) { s = errf(&X, "", "the case must be a JSON object"); goto out; }
    if ((s = check_keys(&X, root, "", top, "a case"))) goto out;
    json_t *id = json_object_get(root, "id");
    if (!id) { s = errf(&X, "id", "required but missing (a short name for the case)"); goto out; }
    if (!json_is_string(id) || json_string_length(id) == 0 || json_string_length(id) >= sizeof c->id) {
        s = errf(&X, "id", "must be a non-empty string of at most %zu bytes", sizeof c->id - 1);
        goto out;
    }
    join3(c->id, sizeof c->id, json_string_value(id), "", "");
    json_t *src = json_object_get(root, "source");
    if (src) {
        if (!json_is_string(src)) { s = errf(&X, "source", "must be a string, not %s", type_name(src)); goto out; }
        join3(c->source, sizeof c->source, json_string_value(src), "", "");
    }
    json_t *note = json_object_get(root, "note");
    if (note && !json_is_string(note)) { s = errf(&X, "note", "must be a string, not %s", type_name(note)); goto out; }
    json_t *ex = json_object_get(root, "expect");
    c->expect = DRAGON_EXPECT_NONE;
    if (ex) {
        const char *v = json_is_string(ex) ? json_string_value(ex) : NULL;
        if (v && strcmp(v, "certified") == 0) c->expect = DRAGON_EXPECT_CERTIFIED;
        else if (v && strcmp(v, "refuted") == 0) c->expect = DRAGON_EXPECT_REFUTED;
        else if (v && strcmp(v, "undecided") == 0) c->expect = DRAGON_EXPECT_UNDECIDED;
        else { s = errf(&X, "expect", "must be \"certified\", \"refuted\" or \"undecided\""); goto out; }
    }
    if ((s = read_atlas(&X, json_object_get(root, "atlas"), c))) goto out;
    if ((s = read_model(&X, json_object_get(root, "model"), c))) goto out;
    if ((s = read_claim(&X, json_object_get(root, "claim"), c))) goto out;
out:
    json_decref(root);
    free(X.L.e);
    free(X.L.hash);
    if (s != DRAGON_OK) {
        dragon_case_free(c);
        memset(c, 0, sizeof *c);
    }
    return s;
}

dragon_status dragon_case_load_file(const char *path, dragon_case_t *c, dragon_error_t *err)
{
    if (!c || !path) return DRAGON_E_INVAL;
    memset(c, 0, sizeof *c);
    FILE *f = fopen(path, "rb");
    if (!f) {
        if (err) {
            memset(err, 0, sizeof *err);
            join3(err->source, sizeof err->source, path, "", "");
            snprintf(err->text, sizeof err->text, "cannot open the file");
        }
        return DRAGON_E_IO;
    }
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    for (;;) {
        if (!buf) { fclose(f); return DRAGON_E_NOMEM; }
        size_t r = fread(buf + n, 1, cap - n, f);
        n += r;
        if (n < cap) break;
        if (cap > (16u << 20)) {
            free(buf);
            fclose(f);
            if (err) {
                memset(err, 0, sizeof *err);
                join3(err->source, sizeof err->source, path, "", "");
                snprintf(err->text, sizeof err->text, "file larger than 16 MiB: not a case file");
            }
            return DRAGON_E_PARSE;
        }
        char *nb = realloc(buf, cap * 2);
        if (!nb) { free(buf); fclose(f); return DRAGON_E_NOMEM; }
        buf = nb;
        cap *= 2;
    }
    int rd_err = ferror(f);
    fclose(f);
    if (rd_err) {
        free(buf);
        if (err) {
            memset(err, 0, sizeof *err);
            join3(err->source, sizeof err->source, path, "", "");
            snprintf(err->text, sizeof err->text, "read error (is it a directory?)");
        }
        return DRAGON_E_IO;
    }
    dragon_status s = dragon_case_load_string(buf, n, path, c, err);
    free(buf);
    return s;
}

void dragon_case_free(dragon_case_t *c)
{
    if (!c) return;
    free(c->handles);
    c->handles = NULL;
    free(c->atlas);
    c->atlas = NULL;
    c->n_handles = 0;
    free(c->lengths);
    free(c->widths);
    free(c->model_text.lengths);
    free(c->model_text.widths);
    free(c->path_text.specs);
    free(c->path_text.text);
    if (c->path) dragon_path_free(c->path);
    free(c->path);
    c->lengths = c->widths = NULL;
    c->model_text.lengths = c->model_text.widths = NULL;
    memset(&c->path_text, 0, sizeof c->path_text);
    c->path = NULL;
    c->model.lengths = c->model.widths = NULL;
    c->model.path = NULL;
}
