// workbook_check.cpp - contest workbooks checked cell by cell (workbook_check.h).
#include "workbook_check.h"
#include "claims_common.h"
#include "workbook.h"
#include "decimal.h"
#include <flint/flint.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include "parallel.h"

extern "C" const char dragon_report_html[];  // verify/report.html, embedded at build time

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
    int row_index, time_index;  // time_index: the layout's instant, rep.instants[time_index]
    int grid_row, grid_col;
};

std::string handle_row_label(int k, int N, char what)
{
    char b[64];
    if (what == 0) return dragon_xlsx_row_label(k, N, 'x', b, sizeof b);
    return dragon_xlsx_row_label(k, N, what == 's' ? 0 : what, b, sizeof b);
}

// the handle's name as the contest writes it, without a quantity ("龙头", "第1节龙身")
std::string bare_label(int k, int N)
{
    std::string l = handle_row_label(k, N, 's');
    return l.substr(0, l.find(' '));
}

// why a cell that is there is not a number to check (empty: it is one)
std::string not_a_number(const xlsx::Cell &x, std::string &decimal)
{
    decimal.clear();
    switch (x.kind) {
    case xlsx::Cell::BOOLEAN: return std::string("a boolean (") + (x.text == "1" ? "TRUE" : x.text == "0" ? "FALSE" : x.text) + "), not a number";
    case xlsx::Cell::ERROR: return "an error value (" + x.text + "), not a number";
    case xlsx::Cell::DATE: return "a date or time (serial " + x.text + "), not a number";
    case xlsx::Cell::FORMULA:
        return "a formula (=" + x.formula + ") with no cached value: open and save the workbook in a spreadsheet program to compute it";
    default: break;
    }
    decimal = xlsx::as_decimal(x.text);
    if (decimal.empty() || decimal.size() > 60) {
        decimal.clear();
        return "not a number";
    }
    return "";
}

// The missing cells of one sheet in words: the instants missing for every row, the
// rows missing at every other instant, and the rest cell by cell (the first few).
std::vector<std::string> missing_ranges(const std::vector<const CellResult *> &cells, const std::vector<std::string> &instants)
{
    std::vector<std::string> out;
    int nr = 0, nt = (int)instants.size();
    long nmiss = 0;
    for (const CellResult *c : cells) {
        nr = std::max(nr, c->row_index + 1);
        nmiss += c->result == CellResult::MISSING;
    }
    if (!nmiss || !nt) return out;
    if (nmiss == (long)cells.size()) return {"every cell is missing"};
    std::vector<std::string> label((size_t)nr);
    std::vector<char> miss((size_t)nr * (size_t)nt, 0), present((size_t)nr * (size_t)nt, 0);
    for (const CellResult *c : cells) {
        size_t q = (size_t)c->row_index * (size_t)nt + (size_t)c->time_index;
        present[q] = 1;
        miss[q] = c->result == CellResult::MISSING;
        label[(size_t)c->row_index] = c->row_label;
    }
    std::vector<char> fullcol((size_t)nt, 1), fullrow((size_t)nr, 1);
    for (int t = 0; t < nt; ++t)
        for (int r = 0; r < nr; ++r)
            if (present[(size_t)r * nt + t] && !miss[(size_t)r * nt + t]) fullcol[(size_t)t] = 0;
    for (int r = 0; r < nr; ++r)
        for (int t = 0; t < nt; ++t)
            if (!fullcol[(size_t)t] && present[(size_t)r * nt + t] && !miss[(size_t)r * nt + t]) fullrow[(size_t)r] = 0;
    auto ranges = [](const std::vector<char> &f, const std::function<std::string(int)> &name, const char *unit) {
        std::string o;
        for (int a = 0; a < (int)f.size();) {
            if (!f[(size_t)a]) { ++a; continue; }
            int b = a;
            while (b + 1 < (int)f.size() && f[(size_t)b + 1]) ++b;
            o += (o.empty() ? "" : ", ") + name(a) + (b > a ? ".." + name(b) : "") + unit;
            a = b + 1;
        }
        return o;
    };
    std::string cols = ranges(fullcol, [&](int t) { return instants[(size_t)t]; }, " s");
    if (!cols.empty()) out.push_back(cols + " missing for every row");
    std::string rows = ranges(fullrow, [&](int r) { return label[(size_t)r]; }, "");
    if (!rows.empty()) out.push_back("rows " + rows + " missing at every " + (cols.empty() ? "" : "other ") + "instant");
    long other = 0;
    std::string refs;
    for (const CellResult *c : cells)
        if (c->result == CellResult::MISSING && !fullcol[(size_t)c->time_index] && !fullrow[(size_t)c->row_index]) {
            if (++other <= 8) refs += (refs.empty() ? "" : ", ") + c->ref;
        }
    if (other) out.push_back(std::to_string(other) + " other cell" + (other > 1 ? "s" : "") + ": " + refs + (other > 8 ? ", ..." : ""));
    return out;
}

}  // namespace

const char *WorkbookReport::verdict() const
{
    if (total(CellResult::REFUTED)) return "REFUTED";
    if (total(CellResult::MISSING)) return "INCOMPLETE";
    if (total(CellResult::UNDECIDED)) return "UNDECIDED";
    return "CERTIFIED";
}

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
    auto bad = [&](const std::string &why) {
        rep.bad_input = true;
        rep.error = path + ": " + why;
        return rep;
    };
    const std::string first_hint = " (--first takes the first and notes the other)";
    // sheets whose names fold alike ("位置" and "位置 ") are one name: which is meant?
    std::map<std::string, int> by_name;
    for (size_t i = 0; i < book.sheets.size(); ++i) {
        std::string n = fold(book.sheets[i].name);
        auto it = by_name.find(n);
        if (it == by_name.end()) { by_name[n] = (int)i; continue; }
        std::string both = "the sheets '" + book.sheets[(size_t)it->second].name + "' (sheet " + std::to_string(it->second + 1) +
                           ") and '" + book.sheets[i].name + "' (sheet " + std::to_string(i + 1) + ") have the same name once spaces and full-width forms are folded";
        if (!opt.first) return bad(both + ": which one holds the results?" + first_hint);
        rep.notes.push_back(both + ": --first checks sheet " + std::to_string(it->second + 1));
    }
    auto sheet_of = [&](const char *name) { auto it = by_name.find(name); return it == by_name.end() ? -1 : it->second; };
    int pos = sheet_of("位置"), spd = sheet_of("速度"), snap = -1;
    std::vector<Want> want;
    bool uturn = false;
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
                            double v = std::strtod(t.c_str(), nullptr);  // which layout it looks like, not which instant
                            neg += v < 0;
                            above += v > 100;
                        }
            }
            uturn = neg > 0 && above == 0;
        }
        for (int t = uturn ? -100 : 0; t <= (uturn ? 100 : 300); ++t) rep.instants.push_back(std::to_string(t));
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
            // each labelled column by the exact value of its instant (decimal_canonical: 300 s and 300.0 s are one)
            std::map<std::string, int> by_time;
            std::set<std::string> layout(rep.instants.begin(), rep.instants.end());
            for (int c = 2; c <= sh.cols; ++c) {
                const xlsx::Cell *x = sh.at(hdr, c);
                std::string t = x ? parse_time_label(x->text) : "";
                if (t.empty()) continue;  // an extra column
                std::string key = decimal_canonical(t.c_str());
                auto it = by_time.find(key);
                if (it != by_time.end()) {
                    std::string both = "sheet " + sh.name + ", cells " + xlsx::cell_ref(hdr, it->second) + " ('" +
                                       sh.at(hdr, it->second)->text + "') and " + xlsx::cell_ref(hdr, c) + " ('" + x->text +
                                       "') both label the instant " + key + " s";
                    if (!opt.first) return bad(both + first_hint);
                    rep.notes.push_back(both + ": --first checks column " + xlsx::cell_ref(hdr, it->second).substr(0, xlsx::cell_ref(hdr, it->second).size() - std::to_string(hdr).size()));
                    continue;
                }
                by_time[key] = c;
                if (!layout.count(key)) {
                    std::string colname = xlsx::cell_ref(hdr, c);
                    colname.resize(colname.size() - std::to_string(hdr).size());
                    rep.notes.push_back("sheet " + sh.name + ", column " + colname + " (" + xlsx::cell_ref(hdr, c) + " '" + x->text +
                                        "'): its instant " + key + " s is none of the layout's (" + rep.instants.front() + ", " +
                                        rep.instants[1] + ", ..., " + rep.instants.back() + " s) exactly; its cells are not checked");
                }
            }
            // the handles' rows
            std::map<std::pair<int, char>, int> rows;
            for (int r = hdr + 1; r <= sh.rows; ++r) {
                const xlsx::Cell *x = sh.at(r, 1);
                int k;
                char what;
                if (!x || !parse_row_label(x->text, N, k, what)) continue;  // an extra row
                if ((s == pos) != (what == 'x' || what == 'y')) continue;
                auto it = rows.find({k, what});
                if (it != rows.end()) {
                    std::string both = "sheet " + sh.name + ", cell " + xlsx::cell_ref(r, 1) + ": the row label " + x->text +
                                       " labels row " + std::to_string(it->second) + " too";
                    if (!opt.first) return bad(both + first_hint);
                    rep.notes.push_back(both + ": --first checks row " + std::to_string(it->second));
                    continue;
                }
                rows[{k, what}] = r;
            }
            if (rows.empty()) return bad("sheet " + sh.name + ": no row labelled with a handle (like \"" +
                                         handle_row_label(0, N, s == pos ? 'x' : 's') + "\") in column A");
            int ri = 0;
            for (int k = 0; k <= N; ++k)
                for (char what : s == pos ? std::string("xy") : std::string("s")) {
                    auto it = rows.find({k, what});
                    for (size_t ti = 0; ti < rep.instants.size(); ++ti) {
                        auto ct = by_time.find(rep.instants[ti]);
                        int col = ct == by_time.end() ? -1 : ct->second;
                        want.push_back({s, it == rows.end() || col < 0 ? 0 : it->second, col, k, what, ri, (int)ti, ri, (int)ti});
                    }
                    ++ri;
                }
        }
        rep.layout = uturn ? "result4" : "result1";
    } else {
        // result2: one sheet, rows by handle, columns x, y, speed (labelled in row 1)
        for (size_t i = 0; i < book.sheets.size(); ++i) {
            const xlsx::Sheet &sh = book.sheets[i];
            int cq[3] = {0, 0, 0};
            const char *heads[3] = {"横坐标", "纵坐标", "速度"};
            bool skip = false;
            for (int c = 1; c <= sh.cols && !skip; ++c)
                if (const xlsx::Cell *x = sh.at(1, c)) {
                    std::string f = fold(x->text);
                    for (int q = 0; q < 3; ++q) {
                        if (f.find(heads[q]) == std::string::npos) continue;
                        if (cq[q]) {
                            std::string both = "sheet " + sh.name + ", cells " + xlsx::cell_ref(1, cq[q]) + " ('" + sh.at(1, cq[q])->text +
                                               "') and " + xlsx::cell_ref(1, c) + " ('" + x->text + "') both head the column of " + heads[q];
                            if (!opt.first) { rep.error = path + ": " + both + first_hint; skip = true; break; }
                            rep.notes.push_back(both + ": --first checks column " + xlsx::cell_ref(1, cq[q]));
                        } else cq[q] = c;
                        break;
                    }
                }
            if (skip) { rep.bad_input = true; return rep; }
            if (!(cq[0] && cq[1] && cq[2])) continue;
            if (snap >= 0) {
                std::string both = "the sheets '" + book.sheets[(size_t)snap].name + "' and '" + sh.name + "' both have the result2 columns";
                if (!opt.first) return bad(both + ": which one holds the results?" + first_hint);
                rep.notes.push_back(both + ": --first checks '" + book.sheets[(size_t)snap].name + "'");
                continue;
            }
            snap = (int)i;
            if (opt.time.empty())
                return bad("sheet " + sh.name + " holds one instant (the result2 layout): give it with --time T");
            std::string tk = decimal_canonical(opt.time.c_str());
            if (tk.empty()) return bad("--time " + opt.time + " is not a plain decimal number");
            rep.instants = {tk};
            std::map<int, int> rows;
            for (int r = 2; r <= sh.rows; ++r) {
                const xlsx::Cell *x = sh.at(r, 1);
                int k;
                char what;
                if (!(x && parse_row_label(x->text, N, k, what) && what == 0)) continue;
                if (rows.count(k)) {
                    std::string both = "sheet " + sh.name + ", cell " + xlsx::cell_ref(r, 1) + ": the row label " + x->text +
                                       " labels row " + std::to_string(rows[k]) + " too";
                    if (!opt.first) return bad(both + first_hint);
                    rep.notes.push_back(both + ": --first checks row " + std::to_string(rows[k]));
                    continue;
                }
                rows[k] = r;
            }
            if (rows.empty()) return bad("sheet " + sh.name + ": no row labelled with a handle (like \"龙头\") in column A");
            for (int k = 0; k <= N; ++k) {
                int r = rows.count(k) ? rows[k] : 0;
                want.push_back({snap, r, cq[0], k, 'x', 3 * k, 0, k, 0});
                want.push_back({snap, r, cq[1], k, 'y', 3 * k + 1, 0, k, 1});
                want.push_back({snap, r, cq[2], k, 's', 3 * k + 2, 0, k, 2});
            }
        }
        if (snap < 0)
            return bad("not a contest result workbook: no sheets 位置 and 速度 (result1, result4), and no sheet with the "
                       "columns 横坐标x (m), 纵坐标y (m), 速度 (m/s) (result2)");
        rep.layout = "result2";
    }
    // every wanted cell's result, the labels made once per handle and per instant (200k
    // cells formatted one by one were a fifth of a workbook check), in two halves on
    // two threads; then the cells to decide, grouped by instant: each instant is one
    // state claim
    std::map<std::pair<int, char>, std::string> row_labels;
    for (const Want &w : want)
        if (!row_labels.count({w.handle, w.what})) row_labels[{w.handle, w.what}] = handle_row_label(w.handle, N, w.what);
    std::vector<std::string> col_labels;
    for (const std::string &t : rep.instants) col_labels.push_back(t + " s");
    rep.cells.resize(want.size());
    std::vector<char> to_decide(want.size(), 0);
    parallel_for(2, 2, [&](int half) {
        const size_t from = half ? want.size() / 2 : 0, to = half ? want.size() : want.size() / 2;
        for (size_t i = from; i < to; ++i) {
            const Want &w = want[i];
            const xlsx::Sheet &sh = book.sheets[(size_t)w.sheet];
            CellResult &c = rep.cells[i];
            c.sheet = sh.name;
            c.row = w.row;
            c.col = w.col;
            c.row_label = row_labels.at({w.handle, w.what});
            c.col_label = col_labels[(size_t)w.time_index];
            c.row_index = w.row_index;
            c.time_index = w.time_index;
            c.grid_row = w.grid_row;
            c.grid_col = w.grid_col;
            if (w.col < 0) { c.ref = "(no column)"; c.why = "no column is labelled " + c.col_label; continue; }
            c.ref = w.row ? xlsx::cell_ref(w.row, w.col) : "(no row)";
            const xlsx::Cell *x = w.row ? sh.at(w.row, w.col) : nullptr;
            if (!w.row) { c.why = "the row " + c.row_label + " is missing"; continue; }
            if (!x) { c.why = "empty"; continue; }
            c.claimed = x->kind == xlsx::Cell::FORMULA ? "=" + x->formula : x->text;
            std::string d;
            std::string why = not_a_number(*x, d);
            if (!why.empty()) { c.why = why; continue; }
            c.claimed = d;
            to_decide[i] = 1;
        }
    });
    std::vector<std::vector<size_t>> by_time(rep.instants.size());
    for (size_t i = 0; i < want.size(); ++i)
        if (to_decide[i]) by_time[(size_t)want[i].time_index].push_back(i);
    std::vector<std::pair<std::string, std::vector<size_t>>> jobs;
    for (size_t ti = 0; ti < by_time.size(); ++ti)
        if (!by_time[ti].empty()) jobs.emplace_back(rep.instants[ti], std::move(by_time[ti]));
    // one job per instant, on two threads (parallel.h)
    parallel_for((int)jobs.size(), 2, [&](int jj) {
        const size_t j = (size_t)jj;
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
                    rep.cells[i].why = std::string("not a possible value: ") + e.text;
                    continue;  // MISSING: never a verdict from it
                }
                dragon_case_free(&oc);
                good.push_back(i);
            }
            if (good.size() == idx.size()) {  // the claim as a whole fails for another reason
                char b[1024];
                why = std::string("cannot form the claim: ") + dragon_error_format(&e, b, sizeof b);
                for (size_t i : idx) { rep.cells[i].result = CellResult::UNDECIDED; rep.cells[i].why = why; }
                return;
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
    });
    for (size_t s = 0; s < book.sheets.size(); ++s) {
        SheetSummary sm;
        sm.name = book.sheets[s].name;
        bool used = false;
        std::vector<const CellResult *> mine;
        for (size_t i = 0; i < want.size(); ++i)
            if (want[i].sheet == (int)s) {
                used = true;
                const CellResult &c = rep.cells[i];
                mine.push_back(&c);
                sm.cells++;
                sm.read += c.result != CellResult::MISSING;
                sm.certified += c.result == CellResult::CERTIFIED;
                sm.refuted += c.result == CellResult::REFUTED;
                sm.missing += c.result == CellResult::MISSING;
                sm.undecided += c.result == CellResult::UNDECIDED;
            }
        if (!used) continue;
        sm.missing_ranges = missing_ranges(mine, rep.instants);
        // the grid's labels: result2's columns are x, y and speed, every other layout's the instants
        for (size_t i = 0; i < want.size(); ++i) {
            if (want[i].sheet != (int)s) continue;
            const Want &w = want[i];
            if ((int)sm.grid_rows.size() <= w.grid_row) {
                sm.grid_rows.resize((size_t)w.grid_row + 1);
                sm.grid_rownum.resize((size_t)w.grid_row + 1, 0);
            }
            if ((int)sm.grid_cols.size() <= w.grid_col) {
                sm.grid_cols.resize((size_t)w.grid_col + 1);
                sm.grid_colnum.resize((size_t)w.grid_col + 1, 0);
            }
            sm.grid_rows[(size_t)w.grid_row] = rep.layout == "result2" ? bare_label(w.handle, N) : rep.cells[i].row_label;
            sm.grid_cols[(size_t)w.grid_col] = rep.layout == "result2" ? std::string(w.what == 'x' ? "x (m)" : w.what == 'y' ? "y (m)" : "speed (m/s)")
                                                                      : rep.cells[i].col_label;
            if (w.row) sm.grid_rownum[(size_t)w.grid_row] = w.row;
            if (w.col > 0) sm.grid_colnum[(size_t)w.grid_col] = w.col;
        }
        rep.sheets.push_back(sm);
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
// every cell that is not certified, the most telling first (the farthest off first among the refuted)
std::vector<const CellResult *> not_certified(const WorkbookReport &r)
{
    std::vector<const CellResult *> v;
    for (const CellResult &c : r.cells)
        if (c.result != CellResult::CERTIFIED) v.push_back(&c);
    // refuted, undecided, then missing cells that hold something (a text, a boolean, ...), then absent ones
    auto rank = [](const CellResult *c) {
        return c->result == CellResult::REFUTED ? 0 : c->result == CellResult::UNDECIDED ? 1 : !c->claimed.empty() ? 2 : 3;
    };
    std::stable_sort(v.begin(), v.end(), [&](const CellResult *a, const CellResult *b) {
        if (rank(a) != rank(b)) return rank(a) < rank(b);
        return a->distance > b->distance;
    });
    return v;
}
const char *rname(CellResult::R r)
{
    return r == CellResult::CERTIFIED ? "certified" : r == CellResult::REFUTED ? "refuted" : r == CellResult::MISSING ? "missing" : "undecided";
}
std::string counts(long cells, long read, long cert, long ref, long mis, long und)
{
    std::string o = std::to_string(cells) + " cells, " + std::to_string(read) + " read, " + std::to_string(cert) + " certified, " +
                    std::to_string(ref) + " refuted, " + std::to_string(mis) + " missing";
    if (und) o += ", " + std::to_string(und) + " undecided";
    return o;
}
std::string cell_line(const CellResult &c)
{
    std::string o = std::string(rname(c.result)) + " " + c.sheet + "!" + c.ref + " (" + c.row_label + ", " + c.col_label + "): ";
    if (c.result == CellResult::REFUTED)
        return o + "claimed " + c.claimed + ", proven " + c.proven + ", off by at least " + fmt_g(c.distance, 3);
    if (c.result == CellResult::MISSING) return o + c.why + (c.claimed.empty() ? "" : " ('" + c.claimed + "')");
    return o + c.why;
}
}  // namespace

std::string workbook_text(const WorkbookReport &r, long max_wrong)
{
    std::ostringstream o;
    if (r.bad_input) return "BAD INPUT  " + r.error + "\n";
    char v[16];
    snprintf(v, sizeof v, "%-10s", r.verdict());
    o << v << " " << r.file << " (" << r.layout << "): "
      << counts((long)r.cells.size(), r.read(), r.total(CellResult::CERTIFIED), r.total(CellResult::REFUTED),
                r.total(CellResult::MISSING), r.total(CellResult::UNDECIDED))
      << " (" << fmt_g(r.seconds, 3) << " s)\n";
    for (const SheetSummary &s : r.sheets) {
        o << "  sheet " << s.name << ": " << counts(s.cells, s.read, s.certified, s.refuted, s.missing, s.undecided) << "\n";
        for (const std::string &m : s.missing_ranges) o << "    missing: " << m << "\n";
    }
    for (const std::string &n : r.notes) o << "  note: " << n << "\n";
    // cell by cell: the refuted and undecided ones, and the missing ones that hold
    // something that is not a number (absent and empty cells are in the ranges above)
    std::vector<const CellResult *> w;
    for (const CellResult *c : not_certified(r))
        if (c->result != CellResult::MISSING || !c->claimed.empty()) w.push_back(c);
    size_t shown = max_wrong < 0 ? w.size() : std::min(w.size(), (size_t)max_wrong);
    for (size_t i = 0; i < shown; ++i) o << "  " << cell_line(*w[i]) << "\n";
    if (shown < w.size())
        o << "  ... and " << w.size() - shown << " more cells not certified (--max-wrong N lists more; --report DIR writes every one)\n";
    return o.str();
}

std::string workbook_json(const WorkbookReport &r, long max_wrong)
{
    std::ostringstream o;
    o << "{\"file\":\"" << json_escape(r.file) << "\"";
    if (r.bad_input) {
        o << ",\"verdict\":\"BAD_INPUT\",\"error\":\"" << json_escape(r.error) << "\"}";
        return o.str();
    }
    auto ranges = [&](const std::vector<std::string> &v) {
        std::string a = "[";
        for (size_t i = 0; i < v.size(); ++i) a += (i ? ",\"" : "\"") + json_escape(v[i]) + "\"";
        return a + "]";
    };
    o << ",\"layout\":\"" << r.layout << "\",\"verdict\":\"" << r.verdict() << "\",\"cells\":" << r.cells.size()
      << ",\"read\":" << r.read() << ",\"certified\":" << r.total(CellResult::CERTIFIED) << ",\"refuted\":"
      << r.total(CellResult::REFUTED) << ",\"missing\":" << r.total(CellResult::MISSING) << ",\"undecided\":"
      << r.total(CellResult::UNDECIDED) << ",\"seconds\":" << fmt_g(r.seconds, 4) << ",\"sheets\":[";
    for (size_t i = 0; i < r.sheets.size(); ++i) {
        const SheetSummary &s = r.sheets[i];
        o << (i ? "," : "") << "{\"name\":\"" << json_escape(s.name) << "\",\"cells\":" << s.cells << ",\"read\":" << s.read
          << ",\"certified\":" << s.certified << ",\"refuted\":" << s.refuted << ",\"missing\":" << s.missing
          << ",\"undecided\":" << s.undecided << ",\"missing_ranges\":" << ranges(s.missing_ranges) << "}";
    }
    std::vector<const CellResult *> w = not_certified(r);
    size_t shown = max_wrong < 0 ? w.size() : std::min(w.size(), (size_t)max_wrong);
    o << "],\"notes\":" << ranges(r.notes) << ",\"not_certified\":" << w.size() << ",\"listed\":" << shown << ",\"wrong\":[";
    for (size_t i = 0; i < shown; ++i) {
        const CellResult &c = *w[i];
        o << (i ? "," : "") << "{\"sheet\":\"" << json_escape(c.sheet) << "\",\"cell\":\"" << c.ref << "\",\"row\":\""
          << json_escape(c.row_label) << "\",\"column\":\"" << json_escape(c.col_label) << "\",\"result\":\"" << rname(c.result)
          << "\",\"claimed\":\"" << json_escape(c.claimed) << "\",\"proven\":\"" << json_escape(c.proven) << "\",\"distance\":"
          << fmt_g(c.distance, 6) << ",\"why\":\"" << json_escape(c.why) << "\"}";
    }
    o << "]}";
    return o.str();
}

namespace {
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
    // the page: the template (verify/report.html, embedded at build time) with the data as JSON
    auto str = [](const std::string &x) { return "\"" + json_escape(x) + "\""; };
    auto strs = [&](const std::vector<std::string> &v) {
        std::string a = "[";
        for (size_t i = 0; i < v.size(); ++i) a += (i ? "," : "") + str(v[i]);
        return a + "]";
    };
    auto ints = [](const std::vector<int> &v) {
        std::string a = "[";
        for (size_t i = 0; i < v.size(); ++i) a += (i ? "," : "") + std::to_string(v[i]);
        return a + "]";
    };
    std::ostringstream d;
    d << "{\"file\":" << str(r.file) << ",\"base\":" << str(base) << ",\"layout\":" << str(r.layout) << ",\"verdict\":"
      << str(r.verdict()) << ",\"counts\":"
      << str(counts((long)r.cells.size(), r.read(), r.total(CellResult::CERTIFIED), r.total(CellResult::REFUTED),
                    r.total(CellResult::MISSING), r.total(CellResult::UNDECIDED)))
      << ",\"notes\":" << strs(r.notes) << ",\"sheets\":[";
    std::map<std::string, int> sheet_index;
    for (size_t i = 0; i < r.sheets.size(); ++i) {
        const SheetSummary &s = r.sheets[i];
        sheet_index[s.name] = (int)i;
        // one letter per grid cell, row by row: c certified, r refuted, m missing, u undecided
        std::string status(s.grid_rows.size() * s.grid_cols.size(), 'm');
        for (const CellResult &c : r.cells)
            if (c.sheet == s.name)
                status[(size_t)c.grid_row * s.grid_cols.size() + (size_t)c.grid_col] = "crmu"[c.result];
        d << (i ? "," : "") << "{\"name\":" << str(s.name) << ",\"cells\":" << s.cells << ",\"read\":" << s.read
          << ",\"certified\":" << s.certified << ",\"refuted\":" << s.refuted << ",\"missing\":" << s.missing
          << ",\"undecided\":" << s.undecided << ",\"missing_ranges\":" << strs(s.missing_ranges) << ",\"rows\":"
          << strs(s.grid_rows) << ",\"cols\":" << strs(s.grid_cols) << ",\"rownum\":" << ints(s.grid_rownum)
          << ",\"colnum\":" << ints(s.grid_colnum) << ",\"status\":\"" << status << "\"}";
    }
    // the cells not certified, refuted first; at most PAGE_WRONG on the page (the CSV has every one)
    const size_t PAGE_WRONG = 5000;
    std::vector<const CellResult *> w = not_certified(r);
    d << "],\"not_certified\":" << w.size() << ",\"wrong\":[";
    for (size_t i = 0; i < w.size() && i < PAGE_WRONG; ++i) {
        const CellResult &c = *w[i];
        d << (i ? "," : "") << "{\"s\":" << sheet_index[c.sheet] << ",\"r\":" << c.grid_row << ",\"c\":" << c.grid_col
          << ",\"ref\":" << str(c.ref) << ",\"result\":\"" << rname(c.result) << "\",\"claimed\":" << str(c.claimed)
          << ",\"proven\":" << str(c.proven) << ",\"why\":"
          << str(c.result == CellResult::REFUTED ? "off by at least " + fmt_g(c.distance, 3) : c.why) << "}";
    }
    d << "]}";
    std::string data = d.str();
    // inside <script>: no "</" may end it early
    for (size_t q = 0; (q = data.find("</", q)) != std::string::npos; q += 3) data.replace(q, 2, "<\\/");
    std::string page = dragon_report_html;
    size_t at = page.find("/*DATA*/");
    if (at == std::string::npos) { why = "the report page's template has no /*DATA*/ (build error)"; return false; }
    page.replace(at, 8, data);
    std::ostringstream c;
    c << "sheet,cell,row,column,result,claimed,proven,distance,why\n";
    for (const CellResult *x : w)
        c << csv_field(x->sheet) << "," << x->ref << "," << csv_field(x->row_label) << "," << csv_field(x->col_label) << ","
          << rname(x->result) << "," << csv_field(x->claimed) << "," << csv_field(x->proven) << "," << fmt_g(x->distance, 6) << ","
          << csv_field(x->why) << "\n";
    char e[512];
    std::string cs = c.str();
    if (dragon_output_write_all((dir + "/" + base + ".html").c_str(), page.data(), page.size(), e, sizeof e) != DRAGON_OK ||
        dragon_output_write_all((dir + "/" + base + "-wrong.csv").c_str(), cs.data(), cs.size(), e, sizeof e) != DRAGON_OK) {
        why = e;
        return false;
    }
    return true;
}

}  // namespace dv
