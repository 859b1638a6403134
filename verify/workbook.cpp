// workbook.cpp - .xlsx reading with libzip and libxml2 (workbook.h).
#include "workbook.h"
#include <libxml/parser.h>
#include <libxml/parserInternals.h>
#include <set>
#include <zip.h>
#include <algorithm>
#include <deque>
#include <functional>
#include <thread>
#include "parallel.h"
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace dv {
namespace xlsx {

const Cell *Sheet::at(int r, int c) const
{
    const std::pair<int, int> key(r, c);
    auto it = std::lower_bound(cells.begin(), cells.end(), key,
                               [](const std::pair<std::pair<int, int>, Cell> &e, const std::pair<int, int> &k) { return e.first < k; });
    return it == cells.end() || it->first != key ? nullptr : &it->second;
}

std::string cell_ref(int row, int col)
{
    std::string letters;
    for (int c = col; c > 0; c = (c - 1) / 26) letters.insert(letters.begin(), char('A' + (c - 1) % 26));
    return letters + std::to_string(row);
}

namespace {

std::string trim(const std::string &s)
{
    size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

struct Zip {
    zip_t *z = nullptr;
    ~Zip() { if (z) zip_discard(z); }
};

// a part of the package; false if absent
bool part(zip_t *z, const std::string &name, std::string &out)
{
    zip_stat_t st;
    zip_stat_init(&st);
    std::string n = name[0] == '/' ? name.substr(1) : name;
    if (zip_stat(z, n.c_str(), 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE)) return false;
    if (st.size > (zip_uint64_t)512 << 20) return false;
    zip_file_t *f = zip_fopen(z, n.c_str(), 0);
    if (!f) return false;
    out.assign((size_t)st.size, '\0');
    zip_int64_t r = zip_fread(f, &out[0], st.size);
    zip_fclose(f);
    return r == (zip_int64_t)st.size;
}

// ---- every part by SAX2 ----------------------------------------------------------
// A sheet of the contest's size (5 MB of XML, 135k cells) costs ~0.5 s as a DOM
// (parse and free) against ~0.07 s by SAX, and a DOM of both sheets held ~300 MB. The
// small parts (relationships, styles, the workbook) are read the same way, so there
// is one XML reader.
//
// What the handlers below see is what the DOM walk saw: elements by local name (a
// namespace prefix dropped, as xmlNode's name), attributes by local name (the first
// of that name, as xmlGetProp; namespace declarations are not attributes in either),
// and the text of text and CDATA nodes, blanks included (the DOM kept blank nodes).
// Two differences, both closed: SAX hands a '&' in an attribute value on as "&#38;"
// (for the DOM builder to decode: decoded in attr_of), and it does not expand
// entities declared in a DTD, which the DOM's content did -- a part with a DTD is
// refused instead (no .xlsx part has one; OPC forbids them).
struct Sax {
    virtual ~Sax() = default;
    int depth = 0;     // the depth of the element being started or ended (the root's is 0)
    bool dtd = false;  // the part declares a DTD
    bool failed = false;              // a handler threw (out of memory): the parse was stopped
    xmlParserCtxtPtr ctxt = nullptr;  // for xmlStopParser
    virtual void start(const char *name, int nattr, const xmlChar **attrs) = 0;
    virtual void end() = 0;
    virtual void text(const char *s, int len) = 0;
};

// No exception may unwind through libxml2's C frames: a handler's (bad_alloc) stops
// the parse instead, and parse_sax reports it.
template <class F> void guarded(Sax *h, F &&f)
{
    if (h->failed) return;
    try {
        f();
    } catch (...) {
        h->failed = true;
        xmlStopParser(h->ctxt);
    }
}
void sax_start(void *u, const xmlChar *local, const xmlChar *, const xmlChar *, int, const xmlChar **, int nattr, int,
               const xmlChar **attrs)
{
    Sax *h = static_cast<Sax *>(u);
    guarded(h, [&] { h->start((const char *)local, nattr, attrs); });
    ++h->depth;
}
void sax_end(void *u, const xmlChar *, const xmlChar *, const xmlChar *)
{
    Sax *h = static_cast<Sax *>(u);
    --h->depth;
    guarded(h, [&] { h->end(); });
}
void sax_text(void *u, const xmlChar *s, int len)
{
    Sax *h = static_cast<Sax *>(u);
    guarded(h, [&] { h->text((const char *)s, len); });
}
void sax_dtd(void *u, const xmlChar *, const xmlChar *, const xmlChar *) { static_cast<Sax *>(u)->dtd = true; }

// an attribute's value by local name ("" when absent), from SAX2's (localname,
// prefix, URI, value, end) tuples
std::string attr_of(int nattr, const xmlChar **a, const char *name)
{
    for (int i = 0; i < nattr; ++i)
        if (!strcmp((const char *)a[5 * i], name)) {
            std::string v((const char *)a[5 * i + 3], (size_t)(a[5 * i + 4] - a[5 * i + 3]));
            for (size_t k = v.find("&#38;"); k != std::string::npos; k = v.find("&#38;", k + 1)) v.replace(k, 5, "&");
            return v;
        }
    return "";
}

bool parse_sax(const std::string &text, const std::string &what, Sax &h, std::string &err)
{
    xmlSAXHandler sax;
    memset(&sax, 0, sizeof sax);
    sax.initialized = XML_SAX2_MAGIC;
    sax.startElementNs = sax_start;
    sax.endElementNs = sax_end;
    sax.characters = sax_text;
    sax.cdataBlock = sax_text;
    sax.ignorableWhitespace = sax_text;
    sax.internalSubset = sax_dtd;
    if (text.size() > (size_t)INT32_MAX) { err = what + ": too large"; return false; }
    xmlParserCtxtPtr c = xmlCreateMemoryParserCtxt(text.data(), (int)text.size());
    if (!c) { err = what + ": malformed XML (cannot start the parser)"; return false; }
    // the context's own handler replaced by ours, as xmlSAXUserParseMemory does
    if (c->sax != (xmlSAXHandlerPtr)&xmlDefaultSAXHandler) xmlFree(c->sax);
    c->sax = &sax;
    c->userData = &h;
    h.ctxt = c;
    xmlCtxtUseOptions(c, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    xmlParseDocument(c);
    const bool ok = c->wellFormed;
    std::string msg = c->lastError.message ? trim(c->lastError.message) : "";
    const int line = c->lastError.line;
    c->sax = nullptr;  // ours, on the stack
    xmlFreeParserCtxt(c);
    h.ctxt = nullptr;
    if (h.failed) { err = what + ": out of memory while reading it"; return false; }
    // a DTD first: its entities are not declared (the handler takes none), so using one
    // also makes the part malformed
    if (h.dtd) { err = what + ": holds a DTD (<!DOCTYPE ...>), which no .xlsx part may"; return false; }
    if (!ok) {
        err = what + ": malformed XML" + (msg.empty() ? "" : " (" + msg + ", line " + std::to_string(line) + ")");
        return false;
    }
    return true;
}

// A small part's elements in document order, each with its local name, its parent's
// and its attributes (depth: how many are open around it).
struct ElemsSax : Sax {
    std::function<void(const char *name, const std::string &parent, int nattr, const xmlChar **a)> on;
    std::vector<std::string> open;  // the local names of the open elements
    void start(const char *name, int nattr, const xmlChar **a) override
    {
        on(name, open.empty() ? std::string() : open.back(), nattr, a);
        open.push_back(name);
    }
    void end() override { open.pop_back(); }
    void text(const char *, int) override {}
};

// The text of every <t> below an element, in order, except phonetic runs (<rPh>),
// fed the events below that element: a <t>'s whole text counts, and nothing of an
// <rPh> outside a <t> (the shared strings' <si> and the inline strings' <is>).
struct Runs {
    int t = -1, skip = -1;  // the depths of the open <t> and <rPh> (-1: none)
    std::string out;
    void start(const char *name, int d)
    {
        if (t >= 0 || skip >= 0) return;
        if (!strcmp(name, "rPh")) skip = d;
        else if (!strcmp(name, "t")) t = d;
    }
    void end(int d)
    {
        if (d == t) t = -1;
        if (d == skip) skip = -1;
    }
    void text(const char *s, int n) { if (t >= 0) out.append(s, (size_t)n); }
};

// xl/sharedStrings.xml: each <si> below the root, its runs
struct StringsSax : Sax {
    std::vector<std::string> &out;
    bool in_si = false;
    Runs runs;
    explicit StringsSax(std::vector<std::string> &o) : out(o) {}
    void start(const char *name, int, const xmlChar **) override
    {
        if (depth == 1 && !strcmp(name, "si")) { in_si = true; runs = Runs(); }
        else if (in_si) runs.start(name, depth);
    }
    void end() override
    {
        if (!in_si) return;
        if (depth == 1) { out.push_back(runs.out); in_si = false; }
        else runs.end(depth);
    }
    void text(const char *s, int n) override { if (in_si) runs.text(s, n); }
};

// "B12" -> (12, 2); false if malformed
bool parse_ref(const std::string &r, int &row, int &col)
{
    size_t i = 0;
    col = 0;
    while (i < r.size() && std::isalpha((unsigned char)r[i])) {
        col = col * 26 + (std::toupper((unsigned char)r[i]) - 'A' + 1);
        if (col > 16384) return false;
        ++i;
    }
    if (i == 0 || i == r.size()) return false;
    row = 0;
    for (; i < r.size(); ++i) {
        if (!std::isdigit((unsigned char)r[i])) return false;
        row = row * 10 + (r[i] - '0');
        if (row > 1048576) return false;
    }
    return row > 0;
}

// A worksheet: the cells of <c> elements in <row>s of the root's <sheetData> (the last
// one, as the DOM walk took it), each read as before: its <v>, <is> and <f> children
// (the last of each), its r, t and s attributes. A problem ends the reading of that
// sheetData (err); a later sheetData starts afresh.
struct SheetSax : Sax {
    Sheet &sh;
    const std::string where;  // "FILE: sheet NAME"
    const std::vector<std::string> &strings;
    const std::vector<bool> &date_style;
    bool saw_data = false, in_data = false, in_row = false, in_cell = false;
    std::string err;
    int row = 0, col = 0;
    // the cell being read
    int rw = 0, cl = 0;
    std::string t, st;
    char child = 0;  // the open child of <c>: 'v', 'i' (<is>), 'f', 'o' (another), 0 none
    bool has_v = false, has_is = false, has_f = false;
    std::string buf, v, is_text, f;
    Runs runs;
    bool ordered = true;                // the cells so far came in (row, column) order
    std::set<std::pair<int, int>> seen;  // their places, kept only once they did not
    SheetSax(Sheet &s, std::string w, const std::vector<std::string> &str, const std::vector<bool> &ds)
        : sh(s), where(std::move(w)), strings(str), date_style(ds) {}

    void start(const char *name, int nattr, const xmlChar **a) override
    {
        if (depth == 1 && !strcmp(name, "sheetData")) {
            saw_data = in_data = true;
            sh.cells.clear();
            sh.rows = sh.cols = 0;
            err.clear();
            row = 0;
            ordered = true;
            seen.clear();
        } else if (depth == 2 && in_data && !strcmp(name, "row")) {
            in_row = true;
            if (!err.empty()) return;
            std::string rr = attr_of(nattr, a, "r");
            row = rr.empty() ? row + 1 : std::atoi(rr.c_str());
            if (row < 1 || row > 1048576) err = where + ": bad row number '" + rr + "'";
            col = 0;
        } else if (depth == 3 && in_row && !strcmp(name, "c")) {
            in_cell = true;
            child = 0;
            has_v = has_is = has_f = false;
            if (!err.empty()) return;
            std::string ref = attr_of(nattr, a, "r");
            t = attr_of(nattr, a, "t");
            st = attr_of(nattr, a, "s");
            rw = row;
            cl = col + 1;
            if (!ref.empty() && !parse_ref(ref, rw, cl)) err = where + ": bad cell reference '" + ref + "'";
            col = cl;
        } else if (depth == 4 && in_cell) {
            child = !strcmp(name, "v") ? 'v' : !strcmp(name, "is") ? 'i' : !strcmp(name, "f") ? 'f' : 'o';
            buf.clear();
            runs = Runs();
        } else if (depth >= 5 && in_cell && child == 'i') {
            runs.start(name, depth);
        }
    }
    void end() override
    {
        if (depth >= 5 && in_cell && child == 'i') runs.end(depth);
        else if (depth == 4 && in_cell) {
            if (child == 'v') { v = buf; has_v = true; }
            if (child == 'i') { is_text = runs.out; has_is = true; }
            if (child == 'f') { f = buf; has_f = true; }
            child = 0;
        } else if (depth == 3 && in_cell) {
            in_cell = false;
            if (err.empty()) cell();
        } else if (depth == 2 && in_row) in_row = false;
        else if (depth == 1 && in_data) in_data = false;
    }
    void text(const char *s, int n) override
    {
        if (!in_cell) return;
        if (child == 'v' || child == 'f') buf.append(s, (size_t)n);
        else if (child == 'i') runs.text(s, n);
    }
    void cell()
    {
        Cell c;
        if (has_f && !has_v && t != "inlineStr") {  // a formula the saving program did not compute
            c.kind = Cell::FORMULA;
            c.formula = f;
        } else if (t == "s") {
            if (!has_v) return;
            char *e;
            long i = std::strtol(v.c_str(), &e, 10);
            if (v.empty() || *e || i < 0 || (size_t)i >= strings.size()) {
                err = where + ", cell " + cell_ref(rw, cl) + ": shared string " + v + " does not exist";
                return;
            }
            c.text = strings[(size_t)i];
        } else if (t == "inlineStr") {
            if (has_is) c.text = is_text;
        } else if (t == "str" || t == "b" || t == "e" || t == "d") {
            if (has_v) c.text = v;
            c.kind = t == "str" ? Cell::TEXT : t == "b" ? Cell::BOOLEAN : t == "e" ? Cell::ERROR : Cell::DATE;
        } else {  // a number (t="n" or none)
            if (!has_v) return;
            c.text = v;
            size_t si = st.empty() ? 0 : (size_t)std::atol(st.c_str());
            c.kind = si < date_style.size() && date_style[si] ? Cell::DATE : Cell::NUMBER;
        }
        c.text = trim(c.text);
        if (c.text.empty() && c.kind != Cell::FORMULA) return;  // an empty cell is an absent one
        const std::pair<int, int> key(rw, cl);
        if (ordered && !sh.cells.empty() && !(sh.cells.back().first < key)) {
            ordered = false;
            for (const auto &e : sh.cells) seen.insert(e.first);
        }
        if (!ordered && !seen.insert(key).second) {
            err = where + ": the cell " + cell_ref(rw, cl) + " appears twice";
            return;
        }
        sh.cells.emplace_back(key, std::move(c));
        sh.rows = std::max(sh.rows, rw);
        sh.cols = std::max(sh.cols, cl);
    }
    // after the parse: the sheet's cells in order, or the first problem
    bool finish(std::string &e)
    {
        if (!saw_data) { e = where + ": no sheetData"; return false; }
        if (!err.empty()) { e = err; return false; }
        if (!ordered)
            std::sort(sh.cells.begin(), sh.cells.end(),
                      [](const std::pair<std::pair<int, int>, Cell> &x, const std::pair<std::pair<int, int>, Cell> &y) { return x.first < y.first; });
        return true;
    }
};

// the target of a relationship, relative to the folder of the part that owns it
std::string resolve(const std::string &base_dir, const std::string &target)
{
    if (!target.empty() && target[0] == '/') return target.substr(1);
    std::string p = base_dir + target;
    // fold "a/../b"
    std::vector<std::string> parts;
    size_t s = 0;
    while (s <= p.size()) {
        size_t e = p.find('/', s);
        if (e == std::string::npos) e = p.size();
        std::string seg = p.substr(s, e - s);
        if (seg == "..") { if (!parts.empty()) parts.pop_back(); }
        else if (!seg.empty() && seg != ".") parts.push_back(seg);
        s = e + 1;
    }
    std::string r;
    for (auto &q : parts) r += (r.empty() ? "" : "/") + q;
    return r;
}

}  // namespace

std::string fold(const std::string &s)
{
    std::string o;
    for (size_t i = 0; i < s.size();) {
        unsigned char c = (unsigned char)s[i];
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n') { ++i; continue; }
        // full-width forms U+FF01..U+FF5E (EF BC 81 .. EF BD 9E) -> ASCII; U+3000 (E3 80 80) is a space
        if (c == 0xE3 && i + 2 < s.size() && (unsigned char)s[i + 1] == 0x80 && (unsigned char)s[i + 2] == 0x80) { i += 3; continue; }
        if (c == 0xEF && i + 2 < s.size()) {
            unsigned c1 = (unsigned char)s[i + 1], c2 = (unsigned char)s[i + 2];
            unsigned cp = 0xF000 | ((c1 & 0x3F) << 6) | (c2 & 0x3F);
            if (cp >= 0xFF01 && cp <= 0xFF5E) { o += char(cp - 0xFF01 + 0x21); i += 3; continue; }
        }
        o += s[i++];
    }
    return o;
}

bool is_date_format_id(int id)
{
    return (id >= 14 && id <= 22) || (id >= 27 && id <= 36) || (id >= 45 && id <= 47) || (id >= 50 && id <= 58);
}

bool is_date_format(const std::string &code)
{
    // only the first section (positive numbers) says how a value is shown
    bool quoted = false;
    for (size_t i = 0; i < code.size(); ++i) {
        char ch = code[i];
        if (quoted) { if (ch == '"') quoted = false; continue; }
        if (ch == '"') { quoted = true; continue; }
        if (ch == '\\' || ch == '_' || ch == '*') { ++i; continue; }  // an escaped or padding character
        if (ch == ';') break;
        if (ch == '[') {  // [Red], [$-804], [>100]: not a date -- but [h], [mm], [ss] are elapsed times
            size_t e = code.find(']', i);
            std::string in = code.substr(i + 1, e == std::string::npos ? std::string::npos : e - i - 1);
            if (!in.empty() && in.find_first_not_of("hHmMsS") == std::string::npos) return true;
            if (e == std::string::npos) break;
            i = e;
            continue;
        }
        char l = (char)std::tolower((unsigned char)ch);
        if (l == 'y' || l == 'm' || l == 'd' || l == 'h' || l == 's') return true;
        if ((l == 'a' || l == 'p') && i + 1 < code.size() && (code[i + 1] == 'm' || code[i + 1] == 'M' || code[i + 1] == '/'))
            return true;
    }
    return false;
}

std::string as_decimal(const std::string &s0)
{
    std::string s = trim(s0);
    size_t i = 0, n = s.size();
    if (i < n && s[i] == '-') ++i;
    size_t d0 = i;
    while (i < n && std::isdigit((unsigned char)s[i])) ++i;
    if (i == d0) return "";
    if (s[d0] == '0' && i - d0 > 1) return "";  // JSON: no leading zeros
    if (i < n && s[i] == '.') {
        size_t f0 = ++i;
        while (i < n && std::isdigit((unsigned char)s[i])) ++i;
        if (i == f0) return "";
    }
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
        size_t e0 = i;
        while (i < n && std::isdigit((unsigned char)s[i])) ++i;
        if (i == e0) return "";
    }
    return i == n ? s : "";
}

namespace {
bool read_zip(Zip &z, const std::string &path, Book &out, std::string &err);
}

bool read_book(const std::string &path, Book &out, std::string &err)
{
    out = Book();
    out.file = path;
    int ze = 0;
    Zip z;
    z.z = zip_open(path.c_str(), ZIP_RDONLY, &ze);
    if (!z.z) {
        zip_error_t e;
        zip_error_init_with_code(&e, ze);
        err = path + ": not a readable .xlsx (zip) file: " + zip_error_strerror(&e);
        zip_error_fini(&e);
        return false;
    }
    return read_zip(z, path, out, err);
}

bool read_book_memory(const void *data, size_t size, const std::string &name, Book &out, std::string &err)
{
    out = Book();
    out.file = name;
    zip_error_t e;
    zip_error_init(&e);
    zip_source_t *src = zip_source_buffer_create(data, size, 0, &e);
    Zip z;
    if (src) {
        z.z = zip_open_from_source(src, ZIP_RDONLY, &e);
        if (!z.z) zip_source_free(src);
    }
    if (!z.z) {
        err = name + ": not a readable .xlsx (zip) file: " + zip_error_strerror(&e);
        zip_error_fini(&e);
        return false;
    }
    zip_error_fini(&e);
    return read_zip(z, name, out, err);
}

namespace {
bool read_zip(Zip &z, const std::string &path, Book &out, std::string &err)
{
    std::string wbx, rels, sst;
    if (!part(z.z, "xl/workbook.xml", wbx)) { err = path + ": no xl/workbook.xml in the package: not an .xlsx workbook"; return false; }
    if (!part(z.z, "xl/_rels/workbook.xml.rels", rels)) { err = path + ": no xl/_rels/workbook.xml.rels in the package"; return false; }
    std::map<std::string, std::string> target;
    std::string styles_part = "xl/styles.xml";
    {
        ElemsSax h;
        h.on = [&](const char *name, const std::string &, int na, const xmlChar **a) {
            if (h.depth != 1 || strcmp(name, "Relationship")) return;
            target[attr_of(na, a, "Id")] = resolve("xl/", attr_of(na, a, "Target"));
            std::string ty = attr_of(na, a, "Type");
            if (ty.size() >= 7 && ty.compare(ty.size() - 7, 7, "/styles") == 0) styles_part = resolve("xl/", attr_of(na, a, "Target"));
        };
        if (!parse_sax(rels, path + ": xl/_rels/workbook.xml.rels", h, err)) return false;
    }
    // the cell styles whose number format shows a date or a time: such a number is a
    // date (a serial day count), not a value in metres or m/s
    std::vector<bool> date_style;
    {
        std::string sx;
        if (part(z.z, styles_part, sx)) {
            std::map<int, std::string> custom;
            ElemsSax h;
            h.on = [&](const char *name, const std::string &parent, int na, const xmlChar **a) {
                if (h.depth != 2) return;
                if (parent == "numFmts" && !strcmp(name, "numFmt"))
                    custom[std::atoi(attr_of(na, a, "numFmtId").c_str())] = attr_of(na, a, "formatCode");
                if (parent == "cellXfs" && !strcmp(name, "xf")) {
                    int id = std::atoi(attr_of(na, a, "numFmtId").c_str());
                    auto c = custom.find(id);
                    date_style.push_back(c != custom.end() ? is_date_format(c->second) : is_date_format_id(id));
                }
            };
            if (!parse_sax(sx, path + ": " + styles_part, h, err)) return false;
        }
    }
    std::vector<std::string> strings;
    if (part(z.z, "xl/sharedStrings.xml", sst)) {
        StringsSax h(strings);
        if (!parse_sax(sst, path + ": xl/sharedStrings.xml", h, err)) return false;
    }
    // the sheets in the root's <sheets> (the last one, as the DOM walk took it): name and
    // relationship id of each
    std::vector<std::pair<std::string, std::string>> listed;
    bool have_sheets = false;
    {
        ElemsSax h;
        h.on = [&](const char *name, const std::string &parent, int na, const xmlChar **a) {
            if (h.depth == 1 && !strcmp(name, "sheets")) { have_sheets = true; listed.clear(); }
            if (h.depth == 2 && parent == "sheets" && !strcmp(name, "sheet")) listed.emplace_back(attr_of(na, a, "name"), attr_of(na, a, "id"));
        };
        if (!parse_sax(wbx, path + ": xl/workbook.xml", h, err)) return false;
    }
    if (!have_sheets) { err = path + ": xl/workbook.xml lists no sheets"; return false; }
    // the sheets' parts are read from the zip one after the other (a zip_t is not
    // shared between threads), then parsed in parallel (libxml2 parses separate
    // documents in separate threads once xmlInitParser has run in this one)
    xmlInitParser();
    std::deque<std::string> xmls;
    std::vector<std::string> parts;
    for (const auto &ls : listed) {
        Sheet sh;
        sh.name = ls.first;
        const std::string &rid = ls.second;
        std::string &xml = xmls.emplace_back();
        auto it = target.find(rid);
        if (it == target.end()) { err = path + ": sheet " + sh.name + ": its relationship " + rid + " is missing"; return false; }
        if (!part(z.z, it->second, xml)) { err = path + ": sheet " + sh.name + ": its part " + it->second + " is missing"; return false; }
        parts.push_back(it->second);
        out.sheets.push_back(std::move(sh));
    }
    auto fill = [&](size_t si, std::string &err) -> bool {
        Sheet &sh = out.sheets[si];
        SheetSax h(sh, path + ": sheet " + sh.name, strings, date_style);
        return parse_sax(xmls[si], path + ": sheet " + sh.name + " (" + parts[si] + ")", h, err) && h.finish(err);
    };
    std::vector<std::string> errs(out.sheets.size());
    std::vector<char> ok(out.sheets.size(), 0);
    const int ns = (int)out.sheets.size();
    parallel_for(ns, std::min(ns, (int)std::max(1u, std::min(4u, std::thread::hardware_concurrency()))),
                 [&](int i) { ok[(size_t)i] = fill((size_t)i, errs[(size_t)i]); });
    for (size_t i = 0; i < out.sheets.size(); ++i)
        if (!ok[i]) { err = errs[i]; return false; }  // the first sheet's error, as when read in order
    if (out.sheets.empty()) { err = path + ": the workbook has no sheets"; return false; }
    return true;
}
}  // namespace

}  // namespace xlsx
}  // namespace dv
