// The workbook checker on small hand-made workbooks (issue #24, items 1-4): a
// column belongs to an instant only when its label equals it exactly; a cell that
// is not a number (a boolean, an error, a date, a formula with no cached value, a
// text without digits) is missing, never a value; an ambiguous workbook is bad
// input unless --first; a workbook with nothing wrong but something missing is
// INCOMPLETE, its missing cells summarised as ranges, its counts the same in the
// text and the JSON, its listing capped by --max-wrong. Each workbook here holds a
// few cells, so each check takes a fraction of a second.
#define BOOST_TEST_MODULE workbook_layout
#include <boost/test/unit_test.hpp>
#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include "run_cmd.h"

namespace {
const std::string D = DRAGON_BIN, V = DRAGON_VERIFY_BIN, SRC = DRAGON_SOURCE_DIR;
const std::string &dir()
{
    static std::string d;
    if (d.empty()) {
        char t[] = "/tmp/dragon_wbl_XXXXXX";
        BOOST_REQUIRE(mkdtemp(t));
        d = t;
    }
    return d;
}
// a workbook from a mkbook.py spec (JSON text); its path
std::string book(const std::string &name, const std::string &spec)
{
    std::string js = dir() + "/" + name + ".json", xl = dir() + "/" + name + ".xlsx";
    std::ofstream(js) << spec;
    Run r = run_shell("python3 " + SRC + "/tests/fixtures/mkbook.py " + xl + " " + js);
    BOOST_REQUIRE_MESSAGE(r.status == 0, r.err);
    return xl;
}
// the solver's value at t (head: handle 0) rounded to 6 decimals, as the contest writes it
std::string value(double t, int handle, const char *what)
{
    Run r = run_shell(D + " trace --from " + std::to_string(t) + " --to " + std::to_string(t) + " --format json");
    BOOST_REQUIRE_EQUAL(r.status, 0);
    std::regex re("\"index\": *" + std::to_string(handle) + ",[^}]*\"" + what + "\": *(-?[0-9.e+-]+)");
    std::smatch m;
    BOOST_REQUIRE_MESSAGE(std::regex_search(r.out, m, re), r.out.substr(0, 300));
    char b[64];
    std::snprintf(b, sizeof b, "%.6f", std::stod(m[1]));
    return std::string(b) == "-0.000000" ? "0" : b;
}
long json_count(const std::string &out, const std::string &key)
{
    std::smatch m;
    if (!std::regex_search(out, m, std::regex("\"" + key + "\":([0-9]+)"))) return -1;
    return std::stol(m[1]);
}
// 位置 and 速度 with the head's rows and the given instant labels and values
std::string two_sheets(const std::vector<std::pair<std::string, std::string>> &xcols, const std::string &extra_pos = "",
                       const std::string &extra_spd = "")
{
    std::string p = "{\"name\":\"位置\",\"cells\":{\"A2\":\"龙头x (m)\"" + extra_pos, s = "{\"name\":\"速度\",\"cells\":{\"A2\":\"龙头 (m/s)\"" + extra_spd;
    char col = 'B';
    for (auto &c : xcols) {
        p += std::string(",\"") + col + "1\":\"" + c.first + "\",\"" + col + "2\":{\"n\":\"" + c.second + "\"}";
        s += std::string(",\"") + col + "1\":\"" + c.first + "\",\"" + col + "2\":{\"n\":\"1\"}";
        ++col;
    }
    return "{\"sheets\":[" + p + "}}," + s + "}}]}";
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_column_belongs_to_an_instant_only_when_its_label_equals_it_exactly)
{
    const std::string x300 = value(300, 0, "x");
    // 300.000000000000028 s is 300 s as a double, but not as a decimal: no instant of the layout
    Run r = run_shell(V + " --workbook --json " + book("near300", two_sheets({{"300.000000000000028 s", x300}})));
    BOOST_TEST_INFO(r.out << r.err);
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK(r.out.find("\"verdict\":\"INCOMPLETE\"") != std::string::npos);
    BOOST_CHECK_EQUAL(json_count(r.out, "certified"), 0);
    BOOST_CHECK(r.out.find("column B (B1 '300.000000000000028 s')") != std::string::npos);
    BOOST_CHECK(r.out.find("is none of the layout's") != std::string::npos);
    // 300.0 s and 3e2 s are 300 s exactly, and decided at 300 s
    for (const char *lab : {"300.0 s", "3e2 s", "300 s"}) {
        r = run_shell(V + " --workbook --json " + book("eq300", two_sheets({{lab, x300}})));
        BOOST_TEST_INFO(lab << ": " << r.out);
        BOOST_CHECK_EQUAL(json_count(r.out, "certified"), 2);
        BOOST_CHECK_EQUAL(json_count(r.out, "refuted"), 0);
        BOOST_CHECK(r.out.find("\"result\":\"refuted\"") == std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(cells_that_are_not_numbers_are_missing)
{
    // head speed at 0 s is exactly 1: TRUE (1), an error, a date serial 1, a formula,
    // rich text without digits: none of them is a speed of 1
    struct { const char *cell, *why; } cases[] = {
        {"{\"b\":1}", "a boolean (TRUE), not a number"},
        {"{\"e\":\"#N/A\"}", "an error value (#N/A), not a number"},
        {"{\"n\":\"1\",\"s\":1}", "a date or time (serial 1), not a number"},
        {"{\"n\":\"1\",\"s\":2}", "a date or time (serial 1), not a number"},
        {"{\"f\":\"B3*2\"}", "a formula (=B3*2) with no cached value"},
        {"{\"rich\":[\"one \",\"m/s\"]}", "not a number"},
    };
    int i = 0;
    for (auto &c : cases) {
        std::string spec = "{\"sheets\":[{\"name\":\"位置\",\"cells\":{\"A2\":\"龙头x (m)\",\"B1\":\"0 s\",\"B2\":{\"n\":\"8.8\"}}},"
                           "{\"name\":\"速度\",\"cells\":{\"A2\":\"龙头 (m/s)\",\"B1\":\"0 s\",\"B2\":" + std::string(c.cell) +
                           "}}],\"numFmts\":{\"164\":\"[$-804]yyyy\\\"年\\\"m\\\"月\\\"d\\\"日\\\"\"},\"cellXfs\":[0,14,164]}";
        Run r = run_shell(V + " --workbook --json " + book("nan" + std::to_string(i++), spec));
        BOOST_TEST_INFO(c.cell << ": " << r.out);
        BOOST_CHECK_EQUAL(json_count(r.out, "certified"), 1);  // 位置!B2, the head's x at 0 s
        BOOST_CHECK(r.out.find("\"cell\":\"B2\",\"row\":\"龙头 (m/s)\",\"column\":\"0 s\",\"result\":\"missing\"") != std::string::npos);
        BOOST_CHECK(r.out.find(c.why) != std::string::npos);
    }
    // a number stored as text is a number; a number with a number format that is not a date is one too
    std::string spec = "{\"sheets\":[{\"name\":\"位置\",\"cells\":{\"A2\":\"龙头x (m)\",\"B1\":\"0 s\",\"B2\":{\"n\":\"8.8\",\"s\":1}}},"
                       "{\"name\":\"速度\",\"cells\":{\"A2\":\"龙头 (m/s)\",\"B1\":\"0 s\",\"B2\":{\"str\":\"1.000000\"}}}],"
                       "\"numFmts\":{\"165\":\"0.000000_ \"},\"cellXfs\":[0,165]}";
    Run r = run_shell(V + " --workbook --json " + book("numbers", spec));
    BOOST_TEST_INFO(r.out);
    BOOST_CHECK_EQUAL(json_count(r.out, "certified"), 2);
}

BOOST_AUTO_TEST_CASE(an_ambiguous_workbook_is_bad_input_unless_first)
{
    const std::string x300 = value(300, 0, "x");
    // two columns for 300 s: the right value in B, 99 in C
    std::string two = book("twocols", two_sheets({{"300 s", x300}, {"300.0 s", "99"}}));
    Run r = run_shell(V + " --workbook " + two);
    BOOST_TEST_INFO(r.out << r.err);
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("sheet 位置, cells B1 ('300 s') and C1 ('300.0 s') both label the instant 300 s") != std::string::npos);
    r = run_shell(V + " --workbook --first --json " + two);
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK_EQUAL(json_count(r.out, "certified"), 2);
    BOOST_CHECK_EQUAL(json_count(r.out, "refuted"), 0);
    BOOST_CHECK(r.out.find("--first checks column B") != std::string::npos);
    // two sheets whose names fold alike
    std::string spec = "{\"sheets\":[{\"name\":\"位置\",\"cells\":{\"A2\":\"龙头x (m)\",\"B1\":\"0 s\",\"B2\":{\"n\":\"8.8\"}}},"
                       "{\"name\":\"位置 \",\"cells\":{\"A2\":\"龙头x (m)\",\"B1\":\"0 s\",\"B2\":{\"n\":\"7\"}}},"
                       "{\"name\":\"速度\",\"cells\":{\"A2\":\"龙头 (m/s)\",\"B1\":\"0 s\",\"B2\":{\"n\":\"1\"}}}]}";
    r = run_shell(V + " --workbook " + book("twosheets", spec));
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("the sheets '位置' (sheet 1) and '位置 ' (sheet 2) have the same name") != std::string::npos);
    // result2 with two columns headed 横坐标
    spec = "{\"sheets\":[{\"name\":\"Sheet1\",\"cells\":{\"B1\":\"横坐标x (m)\",\"C1\":\"纵坐标y (m)\",\"D1\":\"速度 (m/s)\","
           "\"E1\":\"横坐标x (m) 修正\",\"A2\":\"龙头\",\"B2\":{\"n\":\"8.8\"}}}]}";
    r = run_shell(V + " --workbook --time 0 " + book("tworesult2", spec));
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("cells B1 ('横坐标x (m)') and E1 ('横坐标x (m) 修正') both head the column of 横坐标") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(nothing_wrong_but_something_missing_is_incomplete)
{
    // the head at 0, 1, 2 s, right in every cell: the rest of the layout is missing
    std::string p = "{\"name\":\"位置\",\"cells\":{\"A2\":\"龙头x (m)\",\"A3\":\"龙头y (m)\"", s = "{\"name\":\"速度\",\"cells\":{\"A2\":\"龙头 (m/s)\"";
    for (int t = 0; t <= 2; ++t) {
        std::string c(1, char('B' + t));
        p += ",\"" + c + "1\":\"" + std::to_string(t) + " s\",\"" + c + "2\":{\"n\":\"" + value(t, 0, "x") + "\"},\"" + c +
             "3\":{\"n\":\"" + value(t, 0, "y") + "\"}";
        s += ",\"" + c + "1\":\"" + std::to_string(t) + " s\",\"" + c + "2\":{\"n\":\"1\"}";
    }
    std::string wb = book("head3", "{\"sheets\":[" + p + "}}," + s + "}}]}");
    Run t = run_shell(V + " --workbook " + wb), j = run_shell(V + " --workbook --json " + wb);
    BOOST_TEST_INFO(t.out << j.out);
    BOOST_CHECK_EQUAL(t.status, 1);
    BOOST_CHECK(t.out.rfind("INCOMPLETE ", 0) == 0);
    BOOST_CHECK(j.out.find("\"verdict\":\"INCOMPLETE\"") != std::string::npos);
    BOOST_CHECK(t.out.find("(result1): 202272 cells, 9 read, 9 certified, 0 refuted, 202263 missing") != std::string::npos);
    BOOST_CHECK_EQUAL(json_count(j.out, "cells"), 202272);
    BOOST_CHECK_EQUAL(json_count(j.out, "read"), 9);
    BOOST_CHECK(t.out.find("missing: 3..300 s missing for every row") != std::string::npos);
    BOOST_CHECK(t.out.find("missing: rows 第1节龙身x (m)..龙尾（后）y (m) missing at every other instant") != std::string::npos);
    BOOST_CHECK(t.out.find("missing: rows 第1节龙身  (m/s)..龙尾（后） (m/s) missing at every other instant") != std::string::npos);
    // one wrong cell makes it REFUTED
    std::string wrong = book("head3wrong", "{\"sheets\":[" + p + ",\"E1\":\"3 s\",\"E2\":{\"n\":\"1\"}}}," + s + "}}]}");
    t = run_shell(V + " --workbook " + wrong);
    BOOST_CHECK(t.out.rfind("REFUTED ", 0) == 0);
    // the untouched official template: nothing refuted, everything missing
    t = run_shell(V + " --workbook /work/shared/contest/template-result1.xlsx");
    if (t.status != 2) {  // the templates are beside the project on this machine and in CI
        BOOST_CHECK(t.out.rfind("INCOMPLETE ", 0) == 0);
        BOOST_CHECK(t.out.find("0 refuted, 202272 missing") != std::string::npos);
        BOOST_CHECK(t.out.find("missing: every cell is missing") != std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(max_wrong_caps_the_listing)
{
    // ten wrong cells
    std::vector<std::pair<std::string, std::string>> cols;
    for (int t = 0; t < 10; ++t) cols.push_back({std::to_string(t) + " s", "5"});
    std::string wb = book("ten", two_sheets(cols));
    Run t = run_shell(V + " --workbook --max-wrong 3 " + wb), j = run_shell(V + " --workbook --jsonl --max-wrong 3 " + wb);
    BOOST_TEST_INFO(t.out << j.out);
    size_t listed = 0;
    for (size_t q = 0; (q = t.out.find("\n  refuted ", q)) != std::string::npos; ++q) ++listed;
    BOOST_CHECK_EQUAL(listed, 3u);
    BOOST_CHECK(t.out.find("... and 7 more cells not certified") != std::string::npos);
    BOOST_CHECK_EQUAL(json_count(j.out, "listed"), 3);
    BOOST_CHECK_EQUAL(json_count(j.out, "refuted"), 10);
    Run all = run_shell(V + " --workbook --jsonl --max-wrong all " + wb);
    BOOST_CHECK_EQUAL(json_count(all.out, "listed"), json_count(all.out, "not_certified"));
    BOOST_CHECK_EQUAL(run_shell(V + " --workbook --max-wrong many " + wb).status, 2);
}
