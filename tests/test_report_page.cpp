// The workbook report page (dragon-verify --workbook --report, issue #24 item 5),
// driven in headless chromium over the DevTools protocol: it is small, opens with
// the summary, a legend and a link to each wrong cell; a click on a link shows the
// grid at that cell; hovering a cell names it; the wheel and a drag scroll the
// grid while its header row and row labels stay where they are.
#define BOOST_TEST_MODULE report_page
#include <boost/test/unit_test.hpp>
#include <sys/stat.h>
#include <unistd.h>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include "cdp.h"
#include "run_cmd.h"

namespace {
const std::string D = DRAGON_BIN, V = DRAGON_VERIFY_BIN, SRC = DRAGON_SOURCE_DIR;
std::string chromium()
{
    for (const char *c : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"})
        if (access(c, X_OK) == 0) return c;
    return "";
}
const std::string &dir()
{
    static std::string d;
    if (d.empty()) {
        char t[] = "/tmp/dragon_rep_XXXXXX";
        BOOST_REQUIRE(mkdtemp(t));
        d = t;
    }
    return d;
}
// result1 of dragon solve with three cells moved by 2e-6 and two removed: its report page
std::string report_page()
{
    static std::string page;
    if (!page.empty()) return page;
    std::string d = dir();
    BOOST_REQUIRE_EQUAL(run_shell(D + " solve -o " + d + " > /dev/null").status, 0);
    BOOST_REQUIRE_EQUAL(run_shell("python3 " + SRC + "/tests/fixtures/alter.py " + d + "/result1.xlsx " + d +
                                  "/moved.xlsx xl/worksheets/sheet1.xml 2e-6 B2 C5 KP449").status, 0);
    Run a = run_shell("python3 - " + d + "/moved.xlsx " + d + "/altered.xlsx <<'EOF'\nimport re, sys, zipfile\n"
                      "zin = zipfile.ZipFile(sys.argv[1]); z = zipfile.ZipFile(sys.argv[2], 'w', zipfile.ZIP_DEFLATED)\n"
                      "for it in zin.infolist():\n    d = zin.read(it.filename)\n"
                      "    if it.filename == 'xl/worksheets/sheet2.xml': d = re.sub(rb'<c r=\"(D7|E9)\"[^>]*><v>[^<]*</v></c>', b'', d)\n"
                      "    z.writestr(it, d)\nz.close()\nEOF\n");
    BOOST_REQUIRE_EQUAL(a.status, 0);
    Run r = run_shell(V + " --workbook --report " + d + "/rep " + d + "/altered.xlsx");
    BOOST_TEST_INFO(r.out << r.err);
    BOOST_REQUIRE_EQUAL(r.status, 1);
    page = d + "/rep/altered.html";
    return page;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_page_is_small_and_self_contained)
{
    std::ifstream f(report_page(), std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    std::string html = ss.str();
    BOOST_TEST_MESSAGE("report page of a whole result1 (202,272 cells): " << html.size() << " bytes");
    BOOST_CHECK_LT(html.size(), 3u * 1000 * 1000);
    for (const char *ext : {"http://", "https://", "<script src", "<link", "@import", "url(", "<img"})
        BOOST_CHECK_MESSAGE(html.find(ext) == std::string::npos, "the page refers outside itself: " << ext);
    BOOST_CHECK(html.find("Noto Sans CJK SC") != std::string::npos);  // a CJK font fallback list
    std::ifstream csv(dir() + "/rep/altered-wrong.csv");
    std::string line;
    int n = 0;
    while (std::getline(csv, line)) ++n;
    BOOST_CHECK_EQUAL(n, 1 + 3 + 2);
}

BOOST_AUTO_TEST_CASE(in_a_browser_links_hover_wheel_and_drag_work)
{
    BOOST_REQUIRE_MESSAGE(!chromium().empty(), "chromium is not installed (scripts/install-deps.sh installs it)");
    std::string page = report_page();
    Cdp b;
    BOOST_REQUIRE(b.start(chromium(), dir() + "/profile", 1100, 800));
    BOOST_REQUIRE(b.navigate("file://" + page));
    // the summary comes first: the verdict, the counts, a legend, five links to wrong cells
    BOOST_CHECK_EQUAL(b.str("document.querySelector('.verdict').textContent"), "REFUTED");
    BOOST_CHECK_EQUAL(b.num("document.querySelectorAll('a.celllink').length"), 5);
    BOOST_CHECK_EQUAL(b.num("document.querySelectorAll('.legend span').length"), 5);
    BOOST_CHECK(b.str("document.getElementById('ranges').textContent").find("2 other cells: D7, E9") != std::string::npos);
    BOOST_CHECK_EQUAL(b.str("getComputedStyle(document.getElementById('gridbox')).display"), "none");  // on demand only
    // click the link to 位置!C5 (第1节龙身y (m), 1 s)
    b.eval("document.querySelector('a[href*=\"!C5@\"]').scrollIntoView({block:'center'})");
    double lx = b.num("(function(){var r=document.querySelector('a[href*=\"!C5@\"]').getBoundingClientRect();return r.left+r.width/2;})()");
    double ly = b.num("(function(){var r=document.querySelector('a[href*=\"!C5@\"]').getBoundingClientRect();return r.top+r.height/2;})()");
    BOOST_REQUIRE(std::isfinite(lx) && std::isfinite(ly));
    b.click(lx, ly);
    usleep(300000);
    BOOST_CHECK_EQUAL(b.str("getComputedStyle(document.getElementById('gridbox')).display"), "block");
    BOOST_CHECK_EQUAL(b.str("JSON.stringify(dragonReport.selected())"), "{\"s\":0,\"r\":3,\"c\":1}");
    // hover the selected cell where it is drawn: the tooltip names it
    auto cell_xy = [&](int r, int c, double &x, double &y) {
        x = b.num("(function(){var b=document.getElementById('canvas').getBoundingClientRect(),s=document.getElementById('scroller');"
                  "return b.left+dragonReport.grid.labelWidth()+" + std::to_string(c) + "*dragonReport.grid.CW-s.scrollLeft+5;})()");
        y = b.num("(function(){var b=document.getElementById('canvas').getBoundingClientRect(),s=document.getElementById('scroller');"
                  "return b.top+dragonReport.grid.HH+" + std::to_string(r) + "*dragonReport.grid.CH-s.scrollTop+5;})()");
    };
    double x, y;
    cell_xy(3, 1, x, y);
    b.mouse("mouseMoved", x, y);
    usleep(100000);
    std::string tip = b.str("document.getElementById('tip').textContent");
    BOOST_TEST_INFO(tip);
    BOOST_CHECK(tip.find("位置!C5") != std::string::npos && tip.find("refuted") != std::string::npos);
    BOOST_CHECK(tip.find("第1节龙身y (m), 1 s") != std::string::npos);
    // the wheel scrolls the grid down; the header row and the row labels stay
    double top0 = b.num("document.getElementById('scroller').scrollTop");
    b.wheel(x, y, 0, 400);
    usleep(400000);
    double top1 = b.num("document.getElementById('scroller').scrollTop");
    BOOST_CHECK_GT(top1, top0 + 100);
    auto pixel = [&](double px, double py) {  // the canvas's colour at CSS pixels (px, py) of the canvas
        return b.str("(function(){var c=document.getElementById('canvas'),d=window.devicePixelRatio||1;"
                     "var p=c.getContext('2d').getImageData(Math.round(" + std::to_string(px) + "*d),Math.round(" + std::to_string(py) +
                     "*d),1,1).data;return p[0]+','+p[1]+','+p[2];})()");
    };
    BOOST_CHECK_EQUAL(pixel(b.num("dragonReport.grid.labelWidth()") + 30, 3), "232,232,232");  // the header row, frozen
    BOOST_CHECK_EQUAL(pixel(3, 200), "243,243,243");                                         // the row labels, frozen
    b.mouse("mouseMoved", x, y);
    usleep(100000);
    std::string tip2 = b.str("document.getElementById('tip').textContent");
    BOOST_CHECK(tip2.find("位置!C5") == std::string::npos);  // another row under the mouse now
    // a drag to the left pans the grid right
    double left0 = b.num("document.getElementById('scroller').scrollLeft");
    b.drag(x + 300, y, x, y);
    usleep(200000);
    BOOST_CHECK_CLOSE(b.num("document.getElementById('scroller').scrollLeft"), left0 + 300, 2);
    // the other sheet from the selector: 速度, with its missing cells
    b.eval("(function(){var s=document.getElementById('sheetsel');s.value='1';s.dispatchEvent(new Event('change'));})()");
    BOOST_CHECK_EQUAL(b.num("dragonReport.current()"), 1);
    BOOST_CHECK_EQUAL(b.str("dragonReport.describe(5, 2)").find("速度!D7"), 0u);
    BOOST_CHECK(b.str("dragonReport.describe(5, 2)").find("missing") != std::string::npos);
    for (const std::string &e : b.errors()) BOOST_ERROR("console: " << e);
}
