// Contest workbooks checked cell by cell (issue #14): dragon solve's workbooks
// certify in every cell and match the official templates label by label; an
// altered copy refutes exactly the altered cells; a workbook written by another
// tool reads the same; malformed input is bad input (exit 2) with a clear message.
#define BOOST_TEST_MODULE workbook
#include <boost/test/unit_test.hpp>
#include <sys/stat.h>
#include <unistd.h>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include "run_cmd.h"
#include "workbook.h"

using namespace dv;

namespace {
const std::string D = DRAGON_BIN, V = DRAGON_VERIFY_BIN, SRC = DRAGON_SOURCE_DIR;
const std::string &dir()
{
    static std::string d;
    if (d.empty()) {
        char t[] = "/tmp/dragon_wb_XXXXXX";
        BOOST_REQUIRE(mkdtemp(t));
        d = t;
        BOOST_REQUIRE_EQUAL(run_shell(D + " solve -o " + d + " > " + d + "/solve.txt").status, 0);
    }
    return d;
}
std::string q1 = "/result1.xlsx", q2 = "/result2.xlsx", q4 = "/result4.xlsx";
std::string t_star()
{
    Run r = run_shell(D + " collide --json | python3 -c 'import json,sys; print(repr(json.load(sys.stdin)[\"t_hi\"]))'");
    BOOST_REQUIRE_EQUAL(r.status, 0);
    return r.out.substr(0, r.out.find('\n'));
}
}  // namespace

BOOST_AUTO_TEST_CASE(solve_workbooks_certify_in_every_cell)
{
    Run r = run_shell(V + " --workbook " + dir() + q1 + " " + dir() + q4);
    BOOST_TEST_INFO(r.out << r.err);
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(r.out.find("(result1): 202272 cells, 202272 read, 202272 certified, 0 refuted, 0 missing") != std::string::npos);
    BOOST_CHECK(r.out.find("(result4): 135072 cells, 135072 read, 135072 certified, 0 refuted, 0 missing") != std::string::npos);
    r = run_shell(V + " --workbook --time " + t_star() + " " + dir() + q2);
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(r.out.find("(result2): 672 cells, 672 read, 672 certified") != std::string::npos);
    // result2 without its instant is bad input
    r = run_shell(V + " --workbook " + dir() + q2);
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("give it with --time T") != std::string::npos);
    // --jsonl: one line per workbook
    r = run_shell(V + " --workbook --jsonl " + dir() + q1 + " " + dir() + q4);
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK_EQUAL(std::count(r.out.begin(), r.out.end(), '\n'), 2);
    BOOST_CHECK(r.out.find("\"layout\":\"result1\",\"verdict\":\"CERTIFIED\"") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(solve_writes_the_templates_labels_exactly)
{
    for (const char *n : {"1", "2", "4"}) {
        xlsx::Book mine, tpl;
        std::string err;
        BOOST_REQUIRE_MESSAGE(xlsx::read_book(dir() + "/result" + n + ".xlsx", mine, err), err);
        BOOST_REQUIRE_MESSAGE(xlsx::read_book(SRC + "/../shared/contest/template-result" + n + ".xlsx", tpl, err) ||
                                  xlsx::read_book("/work/shared/contest/template-result" + std::string(n) + ".xlsx", tpl, err),
                              err);
        BOOST_REQUIRE_EQUAL(mine.sheets.size(), tpl.sheets.size());
        for (size_t s = 0; s < tpl.sheets.size(); ++s) {
            const xlsx::Sheet &a = mine.sheets[s], &b = tpl.sheets[s];
            if (std::string(n) != "2") BOOST_CHECK_EQUAL(a.name, b.name);  // result2's template calls its sheet Sheet1
            int labels = 0;
            for (int r = 1; r <= b.rows; ++r)  // column A: the row labels
                if (const xlsx::Cell *c = b.at(r, 1)) {
                    const xlsx::Cell *m = a.at(r, 1);
                    BOOST_TEST_INFO("result" << n << " " << b.name << "!" << xlsx::cell_ref(r, 1));
                    BOOST_CHECK_EQUAL(m ? m->text : "(none)", c->text);
                    ++labels;
                }
            for (int c = 1; c <= b.cols; ++c)  // row 1: the column labels
                if (const xlsx::Cell *t = b.at(1, c)) {
                    const xlsx::Cell *m = a.at(1, c);
                    BOOST_TEST_INFO("result" << n << " " << b.name << "!" << xlsx::cell_ref(1, c));
                    BOOST_CHECK_EQUAL(m ? m->text : "(none)", t->text);
                    ++labels;
                }
            BOOST_CHECK_GT(labels, 200);
        }
    }
}

BOOST_AUTO_TEST_CASE(an_altered_copy_refutes_exactly_the_altered_cells)
{
    std::string alt = dir() + "/altered.xlsx";
    // three cells of 位置 (xl/worksheets/sheet1.xml) moved by 2e-6
    Run a = run_shell("python3 " + SRC + "/tests/fixtures/alter.py " + dir() + q1 + " " + alt + " xl/worksheets/sheet1.xml 2e-6 B2 C5 KP449");
    BOOST_REQUIRE_EQUAL(a.status, 0);
    Run r = run_shell(V + " --workbook --json " + alt);
    BOOST_TEST_INFO(r.out);
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK(r.out.find("\"refuted\":3,") != std::string::npos);
    std::set<std::string> named;
    for (const char *c : {"B2", "C5", "KP449"})
        if (r.out.find("\"sheet\":\"位置\",\"cell\":\"" + std::string(c) + "\"") != std::string::npos) named.insert(c);
    BOOST_CHECK_EQUAL(named.size(), 3u);
    // the text report names them with their labels; --report writes the page and the CSV
    std::string rep = dir() + "/report";
    r = run_shell(V + " --workbook --report " + rep + " " + alt);
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK(r.out.find("refuted 位置!C5 (第1节龙身y (m), 1 s): claimed ") != std::string::npos);
    std::ifstream csv(rep + "/altered-wrong.csv"), html(rep + "/altered.html");
    BOOST_REQUIRE(csv && html);
    std::string line;
    int n = 0;
    while (std::getline(csv, line)) ++n;
    BOOST_CHECK_EQUAL(n, 4);  // a header and the three cells
}

BOOST_AUTO_TEST_CASE(a_workbook_from_another_tool_reads_the_same)
{
    // tests/fixtures/make_fixture.py: inline and shared strings with rich-text runs,
    // numbers stored as text, 'Var1' in the corner, full-width brackets, extra spaces,
    // an empty row, an extra column
    Run r = run_shell(V + " --workbook --time 100 " + SRC + "/tests/fixtures/handmade-result2-t100.xlsx");
    BOOST_TEST_INFO(r.out << r.err);
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(r.out.find("(result2): 672 cells, 672 read, 672 certified, 0 refuted, 0 missing") != std::string::npos);
    // at another instant the same cells are wrong, and say so
    r = run_shell(V + " --workbook --time 101 " + SRC + "/tests/fixtures/handmade-result2-t100.xlsx");
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK(r.out.find(" refuted, 0 missing") != std::string::npos && r.out.find(" 0 refuted") == std::string::npos);
}

// A workbook saved by LibreOffice Calc (dragon solve's result2 at the solver's T*,
// opened and saved again with soffice --convert-to xlsx; committed under tests/fixtures)
BOOST_AUTO_TEST_CASE(a_workbook_saved_by_libreoffice_reads_the_same)
{
    Run r = run_shell(V + " --workbook --time 412.4738376822711 " + SRC + "/tests/fixtures/libreoffice-result2-t412.4738376822711.xlsx");
    BOOST_TEST_INFO(r.out << r.err);
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(r.out.find("(result2): 672 cells, 672 read, 672 certified, 0 refuted, 0 missing") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(missing_cells_are_missing_never_zero)
{
    // result1 with two cells and one whole row emptied
    std::string hole = dir() + "/holes.xlsx";
    Run a = run_shell("python3 - " + dir() + q1 + " " + hole + " <<'EOF'\n"
                      "import re, sys, zipfile\n"
                      "zin = zipfile.ZipFile(sys.argv[1]); z = zipfile.ZipFile(sys.argv[2], 'w', zipfile.ZIP_DEFLATED)\n"
                      "for it in zin.infolist():\n"
                      "    d = zin.read(it.filename)\n"
                      "    if it.filename == 'xl/worksheets/sheet2.xml':\n"
                      "        t = d.decode()\n"
                      "        t = re.sub(r'<c r=\"(D7|E9)\"[^>]*><v>[^<]*</v></c>', '', t)\n"
                      "        t = re.sub(r'<row r=\"20\".*?</row>', '', t)\n"
                      "        d = t.encode()\n"
                      "    z.writestr(it, d)\n"
                      "z.close()\nEOF\n");
    BOOST_REQUIRE_EQUAL(a.status, 0);
    Run r = run_shell(V + " --workbook --json " + hole);
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK(r.out.find("\"missing\":303,") != std::string::npos);  // 2 cells + a row of 301
    BOOST_CHECK(r.out.find("\"refuted\":0,") != std::string::npos);
    BOOST_CHECK(r.out.find("\"cell\":\"D7\"") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(malformed_workbooks_are_bad_input_with_the_place)
{
    std::string d = dir();
    std::ofstream(d + "/text.xlsx") << "not a zip at all\n";
    Run r = run_shell(V + " --workbook " + d + "/text.xlsx");
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find(d + "/text.xlsx: not a readable .xlsx (zip) file") != std::string::npos);
    auto rewrite = [&](const std::string &out, const std::string &py) {
        Run a = run_shell("python3 - " + d + q1 + " " + out + " <<'EOF'\nimport sys, zipfile\n"
                          "zin = zipfile.ZipFile(sys.argv[1]); z = zipfile.ZipFile(sys.argv[2], 'w')\n"
                          "for it in zin.infolist():\n    d = zin.read(it.filename)\n" + py + "\nz.close()\nEOF\n");
        BOOST_REQUIRE_EQUAL(a.status, 0);
    };
    rewrite(d + "/nosheet.xlsx", "    if it.filename != 'xl/worksheets/sheet1.xml': z.writestr(it, d)");
    r = run_shell(V + " --workbook " + d + "/nosheet.xlsx");
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("sheet 位置: its part xl/worksheets/sheet1.xml is missing") != std::string::npos);
    rewrite(d + "/truncated.xlsx", "    z.writestr(it, d[: len(d) // 2] if it.filename == 'xl/worksheets/sheet2.xml' else d)");
    r = run_shell(V + " --workbook " + d + "/truncated.xlsx");
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("sheet 速度 (xl/worksheets/sheet2.xml): malformed XML") != std::string::npos);
    // a workbook of another shape: the official template of result2 without --time
    // is result2 (needs --time); a sheet with no labels at all is not a contest workbook
    rewrite(d + "/shape.xlsx",
            "    if it.filename == 'xl/worksheets/sheet1.xml':\n        import re\n"
            "        d = re.sub(rb'<c r=\"A[0-9]+\"[^>]*?(/>|>.*?</c>)', b'', d)\n    z.writestr(it, d)");
    r = run_shell(V + " --workbook " + d + "/shape.xlsx");
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("sheet 位置: no row labelled with a handle") != std::string::npos);
}

// The review's cases: absent instants are missing cells, a duplicated row label is
// bad input, a Unicode minus still reads as result4, an impossible value (a negative
// speed) is that cell's problem alone.
BOOST_AUTO_TEST_CASE(layout_completeness_duplicates_and_impossible_values)
{
    std::string d = dir();
    auto rewrite = [&](const std::string &in, const std::string &out, const std::string &py) {
        Run a = run_shell("python3 - " + in + " " + out + " <<'EOF'\nimport re, sys, zipfile\n"
                          "zin = zipfile.ZipFile(sys.argv[1]); z = zipfile.ZipFile(sys.argv[2], 'w')\n"
                          "for it in zin.infolist():\n    d = zin.read(it.filename)\n" + py + "\n    z.writestr(it, d)\nz.close()\nEOF\n");
        BOOST_REQUIRE_EQUAL(a.status, 0);
    };
    // the column of 150 s relabelled "150 minutes" in both sheets: its 672 cells are missing
    rewrite(d + q1, d + "/nocol.xlsx", "    if it.filename == 'xl/sharedStrings.xml': d = d.replace(b'>150 s<', b'>150 minutes<')");
    Run r = run_shell(V + " --workbook --json " + d + "/nocol.xlsx");
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK(r.out.find("\"missing\":672,") != std::string::npos);
    BOOST_CHECK(r.out.find("no column is labelled 150 s") != std::string::npos);
    // a second row labelled 龙头x (m) (the label of row 2 copied onto row 4)
    rewrite(d + q1, d + "/duprow.xlsx",
            "    if it.filename == 'xl/worksheets/sheet1.xml':\n"
            "        m = re.search(rb'<c r=\"A2\"[^>]*><v>([0-9]+)</v>', d)\n"
            "        d = re.sub(rb'(<c r=\"A4\"[^>]*><v>)[0-9]+(</v>)', lambda x: x.group(1) + m.group(1) + x.group(2), d)");
    r = run_shell(V + " --workbook " + d + "/duprow.xlsx");
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("sheet 位置, cell A4: the row label 龙头x (m) labels row 2 too") != std::string::npos);
    // result4 with U+2212 minus signs in its column labels
    rewrite(d + q4, d + "/minus.xlsx", "    if it.filename == 'xl/sharedStrings.xml': d = re.sub(rb'>-([0-9]+ s)<', lambda x: b'>\\xe2\\x88\\x92' + x.group(1) + b'<', d)");
    r = run_shell(V + " --workbook " + d + "/minus.xlsx");
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(r.out.find("(result4): 135072 cells, 135072 read, 135072 certified") != std::string::npos);
    // a negative speed: that cell is missing (not a possible value), every other cell decided
    Run a = run_shell("python3 " + SRC + "/tests/fixtures/alter.py " + d + q1 + " " + d + "/negative.xlsx xl/worksheets/sheet2.xml -3 B3");
    BOOST_REQUIRE_EQUAL(a.status, 0);
    r = run_shell(V + " --workbook " + d + "/negative.xlsx");
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK(r.out.find("202272 cells, 202271 read, 202271 certified, 0 refuted, 1 missing") != std::string::npos);
    BOOST_CHECK(r.out.find("missing 速度!B3 (第1节龙身  (m/s), 0 s): not a possible value") != std::string::npos);
}

// The model options: a team that solved for another pitch is checked against that model.
BOOST_AUTO_TEST_CASE(model_options_choose_the_model_checked)
{
    std::string d = dir() + "/p06";
    BOOST_REQUIRE_EQUAL(run_shell(D + " solve --pitch 0.6 -o " + d).status, 0);
    Run r = run_shell(V + " --workbook --pitch 0.6 " + d + q1);
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(r.out.find("202272 certified, 0 refuted") != std::string::npos);
    r = run_shell(V + " --workbook " + d + q1);  // against the contest's 0.55 m: wrong
    BOOST_CHECK_EQUAL(r.status, 1);
    r = run_shell(V + " --pitch 0.6 " + SRC + "/cases/dragon-state-t0.json");  // model options are --workbook's
    BOOST_CHECK_EQUAL(r.status, 2);
}
