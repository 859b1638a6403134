// Replays the .xlsx reader's fuzzing seeds and any crashers (tests/fuzz/run.sh):
// each must read or fail with a message, never crash (this suite also runs under
// ASan+UBSan).
#define BOOST_TEST_MODULE workbook_replay
#include <boost/test/unit_test.hpp>
#include <dirent.h>
#include <fstream>
#include <sstream>
#include <string>
#include "workbook.h"

BOOST_AUTO_TEST_CASE(fuzz_corpus_and_crashers_replay)
{
    int n = 0, read = 0;
    for (const char *sub : {"/tests/fuzz/workbook_corpus", "/tests/fuzz/workbook_crashers"}) {
        std::string dir = std::string(DRAGON_SOURCE_DIR) + sub;
        DIR *d = opendir(dir.c_str());
        if (!d) continue;
        while (dirent *e = readdir(d)) {
            if (e->d_name[0] == '.') continue;
            std::ifstream f(dir + "/" + e->d_name, std::ios::binary);
            std::stringstream ss;
            ss << f.rdbuf();
            std::string bytes = ss.str();
            dv::xlsx::Book b;
            std::string err;
            bool ok = dv::xlsx::read_book_memory(bytes.data(), bytes.size(), e->d_name, b, err);
            BOOST_TEST_INFO(e->d_name << ": " << err);
            BOOST_CHECK(ok || !err.empty());
            read += ok;
            ++n;
        }
        closedir(d);
    }
    BOOST_CHECK_GE(n, 7);
    BOOST_CHECK_GE(read, 3);  // the good seeds read
}

// ---- the streaming sheet reader, case by case (issue #28: SAX instead of a DOM) -------
#include <zip.h>
#include <unistd.h>

namespace {
const char *WB = "<workbook xmlns=\"http://schemas.openxmlformats.org/spreadsheetml/2006/main\" "
                 "xmlns:r=\"http://schemas.openxmlformats.org/officeDocument/2006/relationships\"><sheets>"
                 "<sheet name=\"S\" sheetId=\"1\" r:id=\"rId1\"/></sheets></workbook>";
const char *RELS = "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
                   "<Relationship Id=\"rId1\" Type=\"http://schemas.openxmlformats.org/officeDocument/2006/relationships/worksheet\" "
                   "Target=\"worksheets/sheet1.xml\"/>"
                   "<Relationship Id=\"rId2\" Type=\"http://schemas.openxmlformats.org/officeDocument/2006/relationships/styles\" "
                   "Target=\"styles.xml\"/></Relationships>";
const char *STYLES = "<styleSheet xmlns=\"http://schemas.openxmlformats.org/spreadsheetml/2006/main\"><numFmts count=\"1\">"
                     "<numFmt numFmtId=\"164\" formatCode=\"yyyy-mm-dd\"/></numFmts><cellXfs count=\"2\"><xf numFmtId=\"0\"/>"
                     "<xf numFmtId=\"164\"/></cellXfs></styleSheet>";
const char *SST = "<sst xmlns=\"http://schemas.openxmlformats.org/spreadsheetml/2006/main\"><si><t>\xE9\xBE\x99\xE5\xA4\xB4x (m)</t></si>"
                  "<si><r><t>a</t></r><r><t xml:space=\"preserve\"> b</t></r><rPh><t>PH</t></rPh></si><si><t>x&amp;y</t></si></sst>";

// a one-sheet workbook with this sheet XML, read back (err: read_book's message)
bool read_sheet(const std::string &sheet, dv::xlsx::Book &b, std::string &err)
{
    char path[] = "/tmp/dragon_sax_XXXXXX";
    int fd = mkstemp(path);
    BOOST_REQUIRE(fd >= 0);
    close(fd);
    int ze = 0;
    zip_t *z = zip_open(path, ZIP_TRUNCATE, &ze);
    BOOST_REQUIRE(z);
    const std::string parts[][2] = {{"xl/workbook.xml", WB}, {"xl/_rels/workbook.xml.rels", RELS}, {"xl/styles.xml", STYLES},
                                    {"xl/sharedStrings.xml", SST}, {"xl/worksheets/sheet1.xml", sheet}};
    for (const auto &p : parts) {
        zip_source_t *s = zip_source_buffer(z, p[1].data(), p[1].size(), 0);
        BOOST_REQUIRE(s);
        BOOST_REQUIRE(zip_file_add(z, p[0].c_str(), s, ZIP_FL_OVERWRITE) >= 0);
    }
    BOOST_REQUIRE_EQUAL(zip_close(z), 0);  // copies the buffers: they may go now
    bool ok = dv::xlsx::read_book(path, b, err);
    unlink(path);
    return ok;
}
const std::string NS = "xmlns:x=\"http://schemas.openxmlformats.org/spreadsheetml/2006/main\"";
}  // namespace

BOOST_AUTO_TEST_CASE(sheet_cells_read_by_the_streaming_reader)
{
    using dv::xlsx::Cell;
    const std::string sheet =
        "<?xml version=\"1.0\"?><x:worksheet " + NS + "><x:dimension ref=\"A1:N4\"/><x:sheetData>"
        "<x:row r=\"1\">"
        "<x:c r=\"A1\" t=\"s\"><x:v>0</x:v></x:c>"
        "<x:c r=\"B1\" t=\"s\"><x:v>1</x:v></x:c>"
        "<x:c r=\"C1\" t=\"inlineStr\"><x:is><x:t>in</x:t><x:rPh><x:t>no</x:t></x:rPh><x:r><x:t>line</x:t></x:r></x:is></x:c>"
        "<x:c r=\"D1\"><x:v> 1.25 </x:v></x:c>"
        "<x:c r=\"E1\" s=\"1\"><x:v>45000</x:v></x:c>"
        "<x:c r=\"F1\"><x:f>A1+1</x:f></x:c>"
        "<x:c r=\"G1\"><x:f>1+1</x:f><x:v>2</x:v></x:c>"
        "<x:c r=\"H1\" t=\"b\"><x:v>1</x:v></x:c>"
        "<x:c r=\"I1\" t=\"str\"><x:v><![CDATA[3.5]]></x:v></x:c>"
        "<x:c r=\"J1\"><x:v>1</x:v><x:v>7</x:v></x:c>"
        "<x:c r=\"K1\" t=\"s\"><x:v>2</x:v></x:c>"
        "<x:c r=\"L1\"/>"
        "<x:c r=\"M1\"><x:v>   </x:v></x:c>"
        "<x:c r=\"N1\" xmlns:r=\"urn:not-an-attribute\"><x:v>-0.5e-3</x:v></x:c>"
        "</x:row>"
        "<x:row><x:c><x:v>5</x:v></x:c><x:c><x:v>6</x:v></x:c></x:row>"
        "<x:row r=\"4\"><x:c r=\"B4\"><x:v>9</x:v></x:c><x:c r=\"A4\"><x:v>8</x:v></x:c></x:row>"
        "</x:sheetData><x:other><x:row r=\"9\"><x:c r=\"A9\"><x:v>1</x:v></x:c></x:row></x:other></x:worksheet>";
    dv::xlsx::Book b;
    std::string err;
    BOOST_REQUIRE_MESSAGE(read_sheet(sheet, b, err), err);
    BOOST_REQUIRE_EQUAL(b.sheets.size(), 1u);
    const dv::xlsx::Sheet &s = b.sheets[0];
    BOOST_CHECK_EQUAL(s.name, "S");
    BOOST_CHECK_EQUAL(s.rows, 4);
    BOOST_CHECK_EQUAL(s.cols, 14);
    struct Want { int r, c; Cell::Kind k; const char *text; };
    const Want want[] = {
        {1, 1, Cell::TEXT, "\xE9\xBE\x99\xE5\xA4\xB4x (m)"},  // a shared string
        {1, 2, Cell::TEXT, "a b"},                            // runs, the phonetic run left out
        {1, 3, Cell::TEXT, "inline"},                         // an inline string, the same
        {1, 4, Cell::NUMBER, "1.25"},                         // trimmed
        {1, 5, Cell::DATE, "45000"},                          // a date style
        {1, 6, Cell::FORMULA, ""},                            // a formula without its value
        {1, 7, Cell::NUMBER, "2"},                            // a formula with it: the value
        {1, 8, Cell::BOOLEAN, "1"},
        {1, 9, Cell::TEXT, "3.5"},                            // CDATA
        {1, 10, Cell::NUMBER, "7"},                           // the last <v>
        {1, 11, Cell::TEXT, "x&y"},                           // an entity
        {1, 14, Cell::NUMBER, "-0.5e-3"},                     // a namespace declaration is no attribute
        {2, 1, Cell::NUMBER, "5"},                            // row and columns by position
        {2, 2, Cell::NUMBER, "6"},
        {4, 1, Cell::NUMBER, "8"},                            // written after B4: still found
        {4, 2, Cell::NUMBER, "9"},
    };
    for (const Want &w : want) {
        const Cell *c = s.at(w.r, w.c);
        BOOST_TEST_INFO(dv::xlsx::cell_ref(w.r, w.c));
        BOOST_REQUIRE(c);
        BOOST_CHECK_EQUAL((int)c->kind, (int)w.k);
        BOOST_CHECK_EQUAL(c->text, w.text);
    }
    BOOST_CHECK_EQUAL(s.at(1, 6)->formula, "A1+1");
    for (auto rc : {std::make_pair(1, 12), std::make_pair(1, 13), std::make_pair(3, 1), std::make_pair(9, 1), std::make_pair(4, 3)})
        BOOST_CHECK(!s.at(rc.first, rc.second));  // empty, blank, absent, outside sheetData
    for (size_t i = 1; i < s.cells.size(); ++i) BOOST_CHECK(s.cells[i - 1].first < s.cells[i].first);  // sorted, once each

    // the last sheetData is the sheet's, as the DOM walk took it
    BOOST_REQUIRE_MESSAGE(read_sheet("<x:worksheet " + NS + "><x:sheetData><x:row r=\"1\"><x:c r=\"A1\"><x:v>1</x:v></x:c></x:row>"
                                     "</x:sheetData><x:sheetData><x:row r=\"2\"><x:c r=\"B2\"><x:v>2</x:v></x:c></x:row></x:sheetData>"
                                     "</x:worksheet>", b, err), err);
    BOOST_CHECK(!b.sheets[0].at(1, 1));
    BOOST_REQUIRE(b.sheets[0].at(2, 2));
    BOOST_CHECK_EQUAL(b.sheets[0].at(2, 2)->text, "2");
}

BOOST_AUTO_TEST_CASE(sheet_problems_are_named)
{
    struct Bad { std::string sheet, says; };
    const std::string row = "<x:row r=\"1\"><x:c r=\"B1\"><x:v>1</x:v></x:c><x:c r=\"A1\"><x:v>2</x:v></x:c>";
    const Bad bad[] = {
        {"<x:worksheet " + NS + "><x:sheetData>" + row + "<x:c r=\"B1\"><x:v>3</x:v></x:c></x:row></x:sheetData></x:worksheet>",
         "sheet S: the cell B1 appears twice"},
        {"<x:worksheet " + NS + "><x:sheetData><x:row r=\"1\"><x:c r=\"A0\"><x:v>1</x:v></x:c></x:row></x:sheetData></x:worksheet>",
         "sheet S: bad cell reference 'A0'"},
        {"<x:worksheet " + NS + "><x:sheetData><x:row r=\"0\"/></x:sheetData></x:worksheet>", "sheet S: bad row number '0'"},
        {"<x:worksheet " + NS + "><x:sheetData><x:row r=\"1\"><x:c r=\"A1\" t=\"s\"><x:v>7</x:v></x:c></x:row></x:sheetData></x:worksheet>",
         "sheet S, cell A1: shared string 7 does not exist"},
        {"<x:worksheet " + NS + "/>", "sheet S: no sheetData"},
        {"<!DOCTYPE w [<!ENTITY e \"1\">]><x:worksheet " + NS + "><x:sheetData><x:row r=\"1\"><x:c r=\"A1\"><x:v>&e;</x:v></x:c>"
         "</x:row></x:sheetData></x:worksheet>", "holds a DTD"},
        {"<!DOCTYPE w><x:worksheet " + NS + "><x:sheetData/></x:worksheet>", "holds a DTD"},
        {"<x:worksheet " + NS + "><x:sheetData><x:row r=\"1\"><x:c r=\"A1\"><x:v>1</x:v></x:c>", "(xl/worksheets/sheet1.xml): malformed XML"},
        {"", "(xl/worksheets/sheet1.xml): malformed XML"},
    };
    for (const Bad &x : bad) {
        dv::xlsx::Book b;
        std::string err;
        BOOST_TEST_INFO(x.says);
        BOOST_CHECK(!read_sheet(x.sheet, b, err));
        BOOST_CHECK_MESSAGE(err.find(x.says) != std::string::npos, err);
    }
}
