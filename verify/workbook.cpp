// workbook.cpp - .xlsx reading with libzip and libxml2 (workbook.h).
#include "workbook.h"
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <zip.h>
#include <algorithm>
#include <deque>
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
    auto it = cells.find({r, c});
    return it == cells.end() ? nullptr : &it->second;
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

struct Doc {
    xmlDocPtr d = nullptr;
    ~Doc() { if (d) xmlFreeDoc(d); }
};

bool parse_xml(const std::string &text, const std::string &what, Doc &doc, std::string &err)
{
    doc.d = xmlReadMemory(text.data(), (int)text.size(), what.c_str(), nullptr,
                          XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    if (!doc.d || !xmlDocGetRootElement(doc.d)) {
        const xmlError *e = xmlGetLastError();
        err = what + ": malformed XML" + (e && e->message ? std::string(" (") + trim(e->message) + ", line " + std::to_string(e->line) + ")" : "");
        return false;
    }
    return true;
}

bool is(xmlNodePtr n, const char *local) { return n && n->type == XML_ELEMENT_NODE && !strcmp((const char *)n->name, local); }

std::string attr(xmlNodePtr n, const char *name)
{
    xmlChar *v = xmlGetProp(n, (const xmlChar *)name);
    if (!v) {
        // r:id and other prefixed attributes: match the local name in any namespace
        for (xmlAttrPtr a = n->properties; a; a = a->next)
            if (!strcmp((const char *)a->name, name)) { v = xmlNodeGetContent((xmlNodePtr)a); break; }
    }
    std::string s = v ? (const char *)v : "";
    xmlFree(v);
    return s;
}

// the text of every <t> below n, in order, except phonetic runs (<rPh>)
void texts(xmlNodePtr n, std::string &out)
{
    for (xmlNodePtr c = n->children; c; c = c->next) {
        if (is(c, "rPh")) continue;
        if (is(c, "t")) {
            xmlChar *v = xmlNodeGetContent(c);
            if (v) out += (const char *)v;
            xmlFree(v);
        } else if (c->type == XML_ELEMENT_NODE) texts(c, out);
    }
}

std::string content(xmlNodePtr n)
{
    xmlChar *v = xmlNodeGetContent(n);
    std::string s = v ? (const char *)v : "";
    xmlFree(v);
    return s;
}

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
        Doc d;
        if (!parse_xml(rels, path + ": xl/_rels/workbook.xml.rels", d, err)) return false;
        for (xmlNodePtr n = xmlDocGetRootElement(d.d)->children; n; n = n->next)
            if (is(n, "Relationship")) {
                target[attr(n, "Id")] = resolve("xl/", attr(n, "Target"));
                std::string ty = attr(n, "Type");
                if (ty.size() >= 7 && ty.compare(ty.size() - 7, 7, "/styles") == 0) styles_part = resolve("xl/", attr(n, "Target"));
            }
    }
    // the cell styles whose number format shows a date or a time: such a number is a
    // date (a serial day count), not a value in metres or m/s
    std::vector<bool> date_style;
    {
        std::string sx;
        if (part(z.z, styles_part, sx)) {
            Doc d;
            if (!parse_xml(sx, path + ": " + styles_part, d, err)) return false;
            std::map<int, std::string> custom;
            for (xmlNodePtr n = xmlDocGetRootElement(d.d)->children; n; n = n->next) {
                if (is(n, "numFmts"))
                    for (xmlNodePtr f = n->children; f; f = f->next)
                        if (is(f, "numFmt")) custom[std::atoi(attr(f, "numFmtId").c_str())] = attr(f, "formatCode");
                if (is(n, "cellXfs"))
                    for (xmlNodePtr x = n->children; x; x = x->next)
                        if (is(x, "xf")) {
                            int id = std::atoi(attr(x, "numFmtId").c_str());
                            auto c = custom.find(id);
                            date_style.push_back(c != custom.end() ? is_date_format(c->second) : is_date_format_id(id));
                        }
            }
        }
    }
    std::vector<std::string> strings;
    if (part(z.z, "xl/sharedStrings.xml", sst)) {
        Doc d;
        if (!parse_xml(sst, path + ": xl/sharedStrings.xml", d, err)) return false;
        for (xmlNodePtr n = xmlDocGetRootElement(d.d)->children; n; n = n->next)
            if (is(n, "si")) {
                std::string t;
                texts(n, t);
                strings.push_back(t);
            }
    }
    Doc wd;
    if (!parse_xml(wbx, path + ": xl/workbook.xml", wd, err)) return false;
    xmlNodePtr sheets = nullptr;
    for (xmlNodePtr n = xmlDocGetRootElement(wd.d)->children; n; n = n->next)
        if (is(n, "sheets")) sheets = n;
    if (!sheets) { err = path + ": xl/workbook.xml lists no sheets"; return false; }
    // the sheets' parts are read from the zip one after the other (a zip_t is not
    // shared between threads), then parsed in parallel (libxml2 parses separate
    // documents in separate threads once xmlInitParser has run in this one)
    xmlInitParser();
    std::deque<std::string> xmls;
    std::vector<std::string> parts;
    for (xmlNodePtr s = sheets->children; s; s = s->next) {
        if (!is(s, "sheet")) continue;
        Sheet sh;
        sh.name = attr(s, "name");
        std::string rid = attr(s, "id"), &xml = xmls.emplace_back();
        auto it = target.find(rid);
        if (it == target.end()) { err = path + ": sheet " + sh.name + ": its relationship " + rid + " is missing"; return false; }
        if (!part(z.z, it->second, xml)) { err = path + ": sheet " + sh.name + ": its part " + it->second + " is missing"; return false; }
        parts.push_back(it->second);
        out.sheets.push_back(std::move(sh));
    }
    auto fill = [&](size_t si, std::string &err) -> bool {
        Sheet &sh = out.sheets[si];
        const std::string &xml = xmls[si];
        Doc d;
        if (!parse_xml(xml, path + ": sheet " + sh.name + " (" + parts[si] + ")", d, err)) return false;
        xmlNodePtr data = nullptr;
        for (xmlNodePtr n = xmlDocGetRootElement(d.d)->children; n; n = n->next)
            if (is(n, "sheetData")) data = n;
        if (!data) { err = path + ": sheet " + sh.name + ": no sheetData"; return false; }
        int row = 0;
        for (xmlNodePtr r = data->children; r; r = r->next) {
            if (!is(r, "row")) continue;
            std::string rr = attr(r, "r");
            row = rr.empty() ? row + 1 : std::atoi(rr.c_str());
            if (row < 1 || row > 1048576) { err = path + ": sheet " + sh.name + ": bad row number '" + rr + "'"; return false; }
            int col = 0;
            for (xmlNodePtr c = r->children; c; c = c->next) {
                if (!is(c, "c")) continue;
                std::string ref = attr(c, "r"), t = attr(c, "t");
                int rw = row, cl = col + 1;
                if (!ref.empty() && !parse_ref(ref, rw, cl)) {
                    err = path + ": sheet " + sh.name + ": bad cell reference '" + ref + "'";
                    return false;
                }
                col = cl;
                Cell cell;
                xmlNodePtr v = nullptr, isn = nullptr, fn = nullptr;
                for (xmlNodePtr q = c->children; q; q = q->next) {
                    if (is(q, "v")) v = q;
                    if (is(q, "is")) isn = q;
                    if (is(q, "f")) fn = q;
                }
                if (fn && !v && t != "inlineStr") {  // a formula the saving program did not compute
                    cell.kind = Cell::FORMULA;
                    cell.formula = content(fn);
                } else if (t == "s") {
                    if (!v) continue;
                    const std::string vs = content(v);  // kept alive: end points into it
                    char *end;
                    long i = std::strtol(vs.c_str(), &end, 10);
                    if (vs.empty() || *end || i < 0 || (size_t)i >= strings.size()) {
                        err = path + ": sheet " + sh.name + ", cell " + cell_ref(rw, cl) + ": shared string " + vs + " does not exist";
                        return false;
                    }
                    cell.text = strings[(size_t)i];
                } else if (t == "inlineStr") {
                    if (isn) texts(isn, cell.text);
                } else if (t == "str" || t == "b" || t == "e" || t == "d") {
                    if (v) cell.text = content(v);
                    cell.kind = t == "str" ? Cell::TEXT : t == "b" ? Cell::BOOLEAN : t == "e" ? Cell::ERROR : Cell::DATE;
                } else {  // a number (t="n" or none)
                    if (!v) continue;
                    cell.text = content(v);
                    std::string si = attr(c, "s");
                    size_t st = si.empty() ? 0 : (size_t)std::atol(si.c_str());
                    cell.kind = st < date_style.size() && date_style[st] ? Cell::DATE : Cell::NUMBER;
                }
                cell.text = trim(cell.text);
                if (cell.text.empty() && cell.kind != Cell::FORMULA) continue;  // an empty cell is an absent one
                if (sh.cells.count({rw, cl})) {
                    err = path + ": sheet " + sh.name + ": the cell " + cell_ref(rw, cl) + " appears twice";
                    return false;
                }
                sh.cells[{rw, cl}] = cell;
                sh.rows = std::max(sh.rows, rw);
                sh.cols = std::max(sh.cols, cl);
            }
        }

        return true;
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
