// workbook_check.cpp - contest workbooks checked cell by cell (workbook_check.h).
#include "workbook_check.h"
#include "claims_common.h"
#include "workbook.h"
#include <flint/flint.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <thread>

namespace dv {

long WorkbookReport::total(CellResult::R r) const
{
    long n = 0;
    for (const CellResult &c : cells) n += c.result == r;
    return n;
}

namespace {

using xlsx::fold;

// a folded row label -> handle (0..N) and what the row holds ('x', 'y', 's' speed, 0 a bare name)
bool parse_row_label(const std::string &label, int N, int &handle, char &what)
{
    std::string f = fold(label), name;
    what = 0;
    auto ends = [&](const char *suf) {
        size_t n = strlen(suf);
        if (f.size() >= n && f.compare(f.size() - n, n, suf) == 0) { name = f.substr(0, f.size() - n); return true; }
        return false;
    };
    if (ends("x(m)")) what = 'x';
    else if (ends("y(m)")) what = 'y';
    else if (ends("(m/s)")) what = 's';
    else name = f;
    if (name == "龙头") handle = 0;
    else if (name == "龙尾(后)") handle = N;
    else if (name == "龙尾") handle = N - 1;
    else if (name.rfind("第", 0) == 0 && name.size() > strlen("第节龙身") &&
             name.compare(name.size() - strlen("节龙身"), strlen("节龙身"), "节龙身") == 0) {
        std::string num = name.substr(strlen("第"), name.size() - strlen("第") - strlen("节龙身"));
        if (num.empty() || num.size() > 6 || num.find_first_not_of("0123456789") != std::string::npos) return false;
        handle = std::atoi(num.c_str());
        if (handle < 1 || handle > N - 2) return false;
    } else return false;
    return true;
}

// a folded column label "12 s" / "-100 s" (also "12S", "12秒", U+2212 for the minus)
// -> the instant's exact decimal text; "" unless it carries the unit
std::string parse_time_label(const std::string &label)
{
    std::string f = fold(label);
    const std::string minus = "\xE2\x88\x92", sec = "秒";
    if (f.compare(0, minus.size(), minus) == 0) f = "-" + f.substr(minus.size());
    if (f.size() > sec.size() && f.compare(f.size() - sec.size(), sec.size(), sec) == 0) f.resize(f.size() - sec.size());
    else if (!f.empty() && (f.back() == 's' || f.back() == 'S')) f.pop_back();
    else return "";
    return xlsx::as_decimal(f);
}

struct Want {  // one cell the layout calls for
    int sheet, row, col, handle;
    char what;
    std::string time;  // the column's instant
};

std::string handle_row_label(int k, int N, char what)
{
    char b[64];
    if (what == 0) return dragon_xlsx_row_label(k, N, 'x', b, sizeof b);
    return dragon_xlsx_row_label(k, N, what == 's' ? 0 : what, b, sizeof b);
}

}  // namespace

WorkbookReport check_workbook(const std::string &path, const WorkbookOptions &opt)
{
    auto t0 = std::chrono::steady_clock::now();
    WorkbookReport rep;
    rep.file = path;
    xlsx::Book book;
    std::string err;
    if (!xlsx::read_book(path, book, err)) {
        rep.bad_input = true;
        rep.error = err;
        return rep;
    }
    const int N = opt.model.benches;
    int pos = -1, spd = -1, snap = -1;
    for (size_t i = 0; i < book.sheets.size(); ++i) {
        std::string n = fold(book.sheets[i].name);
        if (n == "位置") pos = (int)i;
        if (n == "速度") spd = (int)i;
    }
    std::vector<Want> want;
    bool uturn = false;
    // the instants each layout calls for: result1 0, 1, ..., 300 s; result4 -100, ..., 100 s
    auto bad = [&](const std::string &why) {
        rep.bad_input = true;
        rep.error = path + ": " + why;
        return rep;
    };
    if (pos >= 0 && spd >= 0) {
        // result1 / result4: rows labelled by handle, columns by instant (row 1, or the
        // first of the first five rows that holds instants). Which layout: result4 when
        // the instants go below 0 s and none above 100 s, else result1.
        {
            int neg = 0, above = 0;
            for (int s : {pos, spd}) {
                const xlsx::Sheet &sh = book.sheets[(size_t)s];
                for (int r = 1; r <= std::min(5, sh.rows); ++r)
                    for (int c = 2; c <= sh.cols; ++c)
                        if (const xlsx::Cell *x = sh.at(r, c)) {
                            std::string t = parse_time_label(x->text);
                            if (t.empty()) continue;
                            double v = std::strtod(t.c_str(), nullptr);
                            neg += v < 0;
                            above += v > 100;
                        }
            }
            uturn = neg > 0 && above == 0;
        }
        std::vector<std::string> instants;
        for (int t = uturn ? -100 : 0; t <= (uturn ? 100 : 300); ++t) instants.push_back(std::to_string(t));
        for (int s : {pos, spd}) {
            const xlsx::Sheet &sh = book.sheets[(size_t)s];
            int hdr = 0;
            size_t best = 0;
            for (int r = 1; r <= std::min(5, sh.rows); ++r) {
                size_t n = 0;
                for (int c = 2; c <= sh.cols; ++c)
                    if (const xlsx::Cell *x = sh.at(r, c)) n += !parse_time_label(x->text).empty();
                if (n > best) { best = n; hdr = r; }
            }
            if (!hdr) return bad("sheet " + sh.name + ": no column labelled with an instant (like \"0 s\") in its first five rows");
            std::map<std::string, int> seen;
            std::vector<std::pair<int, std::string>> cols;
            for (int c = 2; c <= sh.cols; ++c) {
                const xlsx::Cell *x = sh.at(hdr, c);
                std::string t = x ? parse_time_label(x->text) : "";
                if (t.empty()) continue;  // an extra column
                if (seen.count(t))
                    return bad("sheet " + sh.name + ", cell " + xlsx::cell_ref(hdr, c) + ": the instant " + t + " s labels column " +
                               xlsx::cell_ref(hdr, seen[t]) + " too");
                seen[t] = c;
            }
            // every instant of the layout: a column that is absent or mislabelled leaves its cells missing
            for (const std::string &t : instants) {
                auto it = std::find_if(seen.begin(), seen.end(), [&](const std::pair<const std::string, int> &p) {
                    return std::strtod(p.first.c_str(), nullptr) == std::strtod(t.c_str(), nullptr);
                });
                cols.push_back({it == seen.end() ? 0 : it->second, it == seen.end() ? t : it->first});
            }
            // the handles' rows
            std::map<std::pair<int, char>, int> rows;
            for (int r = hdr + 1; r <= sh.rows; ++r) {
                const xlsx::Cell *x = sh.at(r, 1);
                int k;
                char what;
                if (!x || !parse_row_label(x->text, N, k, what)) continue;  // an extra row
                if ((s == pos) != (what == 'x' || what == 'y')) continue;
                if (rows.count({k, what}))
                    return bad("sheet " + sh.name + ", cell " + xlsx::cell_ref(r, 1) + ": the row label " + x->text +
                               " labels row " + std::to_string(rows[{k, what}]) + " too");
                rows[{k, what}] = r;
            }
            if (rows.empty()) return bad("sheet " + sh.name + ": no row labelled with a handle (like \"" +
                                         handle_row_label(0, N, s == pos ? 'x' : 's') + "\") in column A");
            for (int k = 0; k <= N; ++k)
                for (char what : s == pos ? std::string("xy") : std::string("s")) {
                    auto it = rows.find({k, what});
                    for (auto &ct : cols)
                        want.push_back({s, it == rows.end() || !ct.first ? 0 : it->second, ct.first ? ct.first : -1, k, what, ct.second});
                }
        }
        rep.layout = uturn ? "result4" : "result1";
    } else {
        // result2: one sheet, rows by handle, columns x, y, speed
        for (size_t i = 0; i < book.sheets.size() && snap < 0; ++i) {
            const xlsx::Sheet &sh = book.sheets[i];
            int cx = 0, cy = 0, cs = 0;
            for (int c = 1; c <= sh.cols; ++c)
                if (const xlsx::Cell *x = sh.at(1, c)) {
                    std::string f = fold(x->text);
                    if (f.find("横坐标") != std::string::npos) cx = c;
                    else if (f.find("纵坐标") != std::string::npos) cy = c;
                    else if (f.find("速度") != std::string::npos) cs = c;
                }
            if (!(cx && cy && cs)) continue;
            snap = (int)i;
            if (opt.time.empty())
                return bad("sheet " + sh.name + " holds one instant (the result2 layout): give it with --time T");
            std::map<int, int> rows;
            for (int r = 2; r <= sh.rows; ++r) {
                const xlsx::Cell *x = sh.at(r, 1);
                int k;
                char what;
                if (!(x && parse_row_label(x->text, N, k, what) && what == 0)) continue;
                if (rows.count(k))
                    return bad("sheet " + sh.name + ", cell " + xlsx::cell_ref(r, 1) + ": the row label " + x->text + " labels row " +
                               std::to_string(rows[k]) + " too");
                rows[k] = r;
            }
            if (rows.empty()) return bad("sheet " + sh.name + ": no row labelled with a handle (like \"龙头\") in column A");
            for (int k = 0; k <= N; ++k) {
                int r = rows.count(k) ? rows[k] : 0;
                want.push_back({snap, r, cx, k, 'x', opt.time});
                want.push_back({snap, r, cy, k, 'y', opt.time});
                want.push_back({snap, r, cs, k, 's', opt.time});
            }
        }
        if (snap < 0)
            return bad("not a contest result workbook: no sheets 位置 and 速度 (result1, result4), and no sheet with the "
                       "columns 横坐标x (m), 纵坐标y (m), 速度 (m/s) (result2)");
        rep.layout = "result2";
    }
    // group the wanted cells by instant: each instant is one state claim
    std::map<std::string, std::vector<size_t>> by_time;
    rep.cells.resize(want.size());
    for (size_t i = 0; i < want.size(); ++i) {
        const Want &w = want[i];
        const xlsx::Sheet &sh = book.sheets[(size_t)w.sheet];
        CellResult &c = rep.cells[i];
        c.sheet = sh.name;
        c.row = w.row;
        c.col = w.col;
        c.row_label = handle_row_label(w.handle, N, w.what);
        c.col_label = w.time + " s";
        if (w.col < 0) { c.ref = "(no column)"; c.why = "no column is labelled " + c.col_label; continue; }
        c.ref = w.row ? xlsx::cell_ref(w.row, w.col) : "(no row)";
        const xlsx::Cell *x = w.row ? sh.at(w.row, w.col) : nullptr;
        if (!w.row) { c.why = "the row " + c.row_label + " is missing"; continue; }
        if (!x) { c.why = "empty"; continue; }
        c.claimed = x->text;
        std::string d = xlsx::as_decimal(x->text);
        if (d.empty() || d.size() > 60) { c.why = "not a number"; continue; }
        c.claimed = d;
        by_time[w.time].push_back(i);
    }
    std::vector<std::pair<std::string, std::vector<size_t>>> jobs(by_time.begin(), by_time.end());
    std::atomic<size_t> next{0};
    auto work = [&] {
        for (size_t j; (j = next.fetch_add(1)) < jobs.size();) {
            const std::string t = jobs[j].first;
            std::vector<size_t> idx = jobs[j].second;
          retry:  // at most once: without the cells that no claim can hold
            // one state claim: the cells of this instant, exact texts as written
            std::map<int, std::map<char, size_t>> per;
            for (size_t i : idx) per[want[i].handle][want[i].what] = i;
            std::ostringstream js;
            js << "{\"id\":\"wb\"," << (opt.model_json.empty() ? "" : "\"model\":{" + opt.model_json + "},")
               << "\"claim\":{\"kind\":\"state\",\"time\":" << t << ",\"tolerance\":" << opt.tolerance
               << (uturn ? ",\"path\":\"uturn\"" + (opt.path_json.empty() ? "" : "," + opt.path_json) : std::string()) << ",\"handles\":[";
            bool first = true;
            for (auto &h : per) {
                js << (first ? "" : ",") << "{\"index\":" << h.first;
                for (auto &q : h.second) js << ",\"" << (q.first == 's' ? "speed" : std::string(1, q.first)) << "\":" << rep.cells[q.second].claimed;
                js << "}";
                first = false;
            }
            js << "]}}";
            std::string text = js.str();
            dragon_case_t c;
            dragon_error_t e;
            std::string why;
            if (dragon_case_load_string(text.data(), text.size(), "workbook", &c, &e) != DRAGON_OK) {
                // some cell's value is out of any claim's range (a negative speed, 1e400):
                // find which, by one claim per cell, so that it alone is marked and the
                // rest of the instant is still decided
                std::vector<size_t> good;
                for (size_t i : idx) {
                    const Want &w = want[i];
                    std::ostringstream one;
                    one << "{\"id\":\"wb\"," << (opt.model_json.empty() ? "" : "\"model\":{" + opt.model_json + "},")
                        << "\"claim\":{\"kind\":\"state\",\"time\":" << t << ",\"tolerance\":" << opt.tolerance
                        << (uturn ? ",\"path\":\"uturn\"" + (opt.path_json.empty() ? "" : "," + opt.path_json) : std::string())
                        << ",\"handles\":[{\"index\":" << w.handle << ",\""
                        << (w.what == 's' ? "speed" : std::string(1, w.what)) << "\":" << rep.cells[i].claimed << "}]}}";
                    std::string ot = one.str();
                    dragon_case_t oc;
                    if (dragon_case_load_string(ot.data(), ot.size(), "cell", &oc, &e) != DRAGON_OK) {
                        char b[1024];
                        rep.cells[i].why = std::string("not a possible value: ") + e.text;
                        (void)b;
                        continue;  // MISSING: never a verdict from it
                    }
                    dragon_case_free(&oc);
                    good.push_back(i);
                }
                if (good.size() == idx.size()) {  // the claim as a whole fails for another reason
                    char b[1024];
                    why = std::string("cannot form the claim: ") + dragon_error_format(&e, b, sizeof b);
                    for (size_t i : idx) { rep.cells[i].result = CellResult::UNDECIDED; rep.cells[i].why = why; }
                    continue;
                }
                idx = good;  // decided again without the impossible cells
                goto retry;
            }
            std::vector<cl::ValueCheck> vs;
            try {
                vs = cl::check_state_values(c, opt.max_prec, why);
            } catch (const DecimalError &ex) {
                why = ex.what();
            }
            for (const cl::ValueCheck &v : vs) {
                size_t i = per.at(v.handle).at(v.quantity);
                CellResult &r = rep.cells[i];
                r.proven = v.enclosure;
                r.result = v.result == cl::ValueCheck::WITHIN ? CellResult::CERTIFIED
                           : v.result == cl::ValueCheck::OUTSIDE ? CellResult::REFUTED : CellResult::UNDECIDED;
                r.distance = v.distance;
                if (r.result == CellResult::UNDECIDED) r.why = why.empty() ? "on the tolerance's boundary" : why;
            }
            if (vs.empty())
                for (size_t i : idx) { rep.cells[i].result = CellResult::UNDECIDED; rep.cells[i].why = why; }
            dragon_case_free(&c);
        }
        flint_cleanup();
    };
    std::thread th(work);
    work();
    th.join();
    for (size_t s = 0; s < book.sheets.size(); ++s) {
        SheetSummary sm;
        sm.name = book.sheets[s].name;
        bool used = false;
        for (size_t i = 0; i < want.size(); ++i)
            if (want[i].sheet == (int)s) {
                used = true;
                const CellResult &c = rep.cells[i];
                sm.read += c.result != CellResult::MISSING;
                sm.certified += c.result == CellResult::CERTIFIED;
                sm.refuted += c.result == CellResult::REFUTED;
                sm.missing += c.result == CellResult::MISSING;
                sm.undecided += c.result == CellResult::UNDECIDED;
            }
        if (used) rep.sheets.push_back(sm);
    }
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
}

namespace {
std::string fmt_g(double x, int p = 3)
{
    char b[32];
    snprintf(b, sizeof b, "%.*g", p, x);
    return b;
}
std::vector<const CellResult *> worst(const WorkbookReport &r, size_t n)
{
    std::vector<const CellResult *> v;
    for (const CellResult &c : r.cells)
        if (c.result != CellResult::CERTIFIED) v.push_back(&c);
    std::stable_sort(v.begin(), v.end(), [](const CellResult *a, const CellResult *b) {
        if ((a->result == CellResult::REFUTED) != (b->result == CellResult::REFUTED)) return a->result == CellResult::REFUTED;
        return a->distance > b->distance;
    });
    if (v.size() > n) v.resize(n);
    return v;
}
const char *rname(CellResult::R r)
{
    return r == CellResult::CERTIFIED ? "certified" : r == CellResult::REFUTED ? "refuted" : r == CellResult::MISSING ? "missing" : "undecided";
}
}  // namespace

std::string workbook_text(const WorkbookReport &r, int nworst)
{
    std::ostringstream o;
    if (r.bad_input) return "BAD INPUT  " + r.error + "\n";
    long cert = r.total(CellResult::CERTIFIED), ref = r.total(CellResult::REFUTED), mis = r.total(CellResult::MISSING),
         und = r.total(CellResult::UNDECIDED);
    o << (ref || mis ? "REFUTED   " : und ? "UNDECIDED " : "CERTIFIED ") << " " << r.file << " (" << r.layout << "): "
      << r.cells.size() - mis << " cells read, " << cert << " certified, " << ref << " refuted, " << mis << " missing";
    if (und) o << ", " << und << " undecided";
    o << " (" << fmt_g(r.seconds, 3) << " s)\n";
    for (const SheetSummary &s : r.sheets)
        o << "  sheet " << s.name << ": " << s.read << " read, " << s.certified << " certified, " << s.refuted << " refuted, " << s.missing
          << " missing" << (s.undecided ? ", " + std::to_string(s.undecided) + " undecided" : "") << "\n";
    for (const CellResult *c : worst(r, (size_t)nworst)) {
        o << "  " << rname(c->result) << " " << c->sheet << "!" << c->ref << " (" << c->row_label << ", " << c->col_label << "): ";
        if (c->result == CellResult::REFUTED)
            o << "claimed " << c->claimed << ", proven " << c->proven << ", off by at least " << fmt_g(c->distance, 3) << "\n";
        else if (c->result == CellResult::MISSING) o << c->why << (c->claimed.empty() ? "" : " ('" + c->claimed + "')") << "\n";
        else o << c->why << "\n";
    }
    return o.str();
}

std::string workbook_json(const WorkbookReport &r)
{
    std::ostringstream o;
    o << "{\"file\":\"" << json_escape(r.file) << "\"";
    if (r.bad_input) {
        o << ",\"verdict\":\"BAD_INPUT\",\"error\":\"" << json_escape(r.error) << "\"}";
        return o.str();
    }
    long ref = r.total(CellResult::REFUTED), mis = r.total(CellResult::MISSING), und = r.total(CellResult::UNDECIDED);
    o << ",\"layout\":\"" << r.layout << "\",\"verdict\":\"" << (ref || mis ? "REFUTED" : und ? "UNDECIDED" : "CERTIFIED")
      << "\",\"cells\":" << r.cells.size() << ",\"certified\":" << r.total(CellResult::CERTIFIED) << ",\"refuted\":" << ref
      << ",\"missing\":" << mis << ",\"undecided\":" << und << ",\"seconds\":" << fmt_g(r.seconds, 4) << ",\"sheets\":[";
    for (size_t i = 0; i < r.sheets.size(); ++i) {
        const SheetSummary &s = r.sheets[i];
        o << (i ? "," : "") << "{\"name\":\"" << json_escape(s.name) << "\",\"read\":" << s.read << ",\"certified\":" << s.certified
          << ",\"refuted\":" << s.refuted << ",\"missing\":" << s.missing << ",\"undecided\":" << s.undecided << "}";
    }
    o << "],\"wrong\":[";
    bool first = true;
    for (const CellResult &c : r.cells) {
        if (c.result == CellResult::CERTIFIED) continue;
        o << (first ? "" : ",") << "{\"sheet\":\"" << json_escape(c.sheet) << "\",\"cell\":\"" << c.ref << "\",\"row\":\""
          << json_escape(c.row_label) << "\",\"column\":\"" << json_escape(c.col_label) << "\",\"result\":\"" << rname(c.result)
          << "\",\"claimed\":\"" << json_escape(c.claimed) << "\",\"proven\":\"" << json_escape(c.proven) << "\",\"distance\":"
          << fmt_g(c.distance, 6) << ",\"why\":\"" << json_escape(c.why) << "\"}";
        first = false;
    }
    o << "]}";
    return o.str();
}

namespace {
std::string html_escape(const std::string &s)
{
    std::string o;
    for (char ch : s) {
        if (ch == '<') o += "&lt;";
        else if (ch == '>') o += "&gt;";
        else if (ch == '&') o += "&amp;";
        else if (ch == '"') o += "&quot;";
        else o += ch;
    }
    return o;
}
std::string csv_field(const std::string &s)
{
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string o = "\"";
    for (char ch : s) o += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return o + "\"";
}
}  // namespace

bool workbook_report_files(const WorkbookReport &r, const std::string &dir, std::string &why)
{
    std::string base = r.file.substr(r.file.find_last_of('/') + 1);
    if (base.size() > 5 && base.compare(base.size() - 5, 5, ".xlsx") == 0) base.resize(base.size() - 5);
    std::ostringstream h, c;
    h << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>" << html_escape(base) << ": dragon-verify</title><style>"
         "body{font:13px sans-serif}table{border-collapse:collapse;margin-bottom:2em}td,th{border:1px solid #ccc;padding:1px 4px;"
         "font-variant-numeric:tabular-nums;white-space:nowrap}th{background:#f0f0f0}.refuted{background:#f88}.missing{background:#fc6}"
         ".undecided{background:#ccf}.certified{}</style></head><body>\n";
    h << "<h1>" << html_escape(r.file) << "</h1><pre>" << html_escape(workbook_text(r, 20)) << "</pre>\n";
    c << "sheet,cell,row,column,result,claimed,proven,distance,why\n";
    std::map<std::string, std::vector<const CellResult *>> by_sheet;
    for (const CellResult &x : r.cells) by_sheet[x.sheet].push_back(&x);
    for (auto &s : by_sheet) {
        std::map<int, std::map<int, const CellResult *>> grid;
        std::map<int, std::string> cols, rows;
        for (const CellResult *x : s.second) {
            if (!x->row) continue;
            grid[x->row][x->col] = x;
            cols[x->col] = x->col_label;
            rows[x->row] = x->row_label;
        }
        h << "<h2>" << html_escape(s.first) << "</h2><table><tr><th></th>";
        for (auto &col : cols) h << "<th>" << html_escape(col.second) << "</th>";
        h << "</tr>\n";
        for (auto &row : grid) {
            h << "<tr><th>" << html_escape(rows[row.first]) << "</th>";
            for (auto &col : cols) {
                auto it = row.second.find(col.first);
                if (it == row.second.end()) { h << "<td></td>"; continue; }
                const CellResult *x = it->second;
                std::string tip = x->ref + ": " + rname(x->result) + (x->proven.empty() ? "" : ", proven " + x->proven) +
                                  (x->why.empty() ? "" : ", " + x->why);
                h << "<td class=\"" << rname(x->result) << "\" title=\"" << html_escape(tip) << "\">" << html_escape(x->claimed) << "</td>";
            }
            h << "</tr>\n";
        }
        h << "</table>\n";
    }
    for (const CellResult &x : r.cells)
        if (x.result != CellResult::CERTIFIED)
            c << csv_field(x.sheet) << "," << x.ref << "," << csv_field(x.row_label) << "," << csv_field(x.col_label) << ","
              << rname(x.result) << "," << csv_field(x.claimed) << "," << csv_field(x.proven) << "," << fmt_g(x.distance, 6) << ","
              << csv_field(x.why) << "\n";
    h << "</body></html>\n";
    char w[512];
    std::string hs = h.str(), cs = c.str();
    if (dragon_output_write_all((dir + "/" + base + ".html").c_str(), hs.data(), hs.size(), w, sizeof w) != DRAGON_OK ||
        dragon_output_write_all((dir + "/" + base + "-wrong.csv").c_str(), cs.data(), cs.size(), w, sizeof w) != DRAGON_OK) {
        why = w;
        return false;
    }
    return true;
}

}  // namespace dv
