// dragon view (issue #16): the page is self-contained and small enough, and in a
// real browser (Debian's chromium, headless) it shows what it should: the overlap
// of head and body 8 in red at 412.5 s and not at 412.4 s, a certificate's witness,
// and no console errors.
#define BOOST_TEST_MODULE view
#include <boost/test/unit_test.hpp>
#include <cairo.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include "cdp.h"
#include "run_cmd.h"

namespace {
const std::string D = DRAGON_BIN;
std::string tmpdir()
{
    static std::string d;
    if (d.empty()) {
        char t[] = "/tmp/dragon_view_XXXXXX";
        BOOST_REQUIRE(mkdtemp(t));
        d = t;
    }
    return d;
}
std::string slurp(const std::string &p)
{
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}
std::string chromium()
{
    for (const char *c : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"})
        if (access(c, X_OK) == 0) return c;
    return "";
}
// a headless screenshot of url; the browser's log (console messages included) in *log
bool shoot(const std::string &url, const std::string &png, std::string *log)
{
    std::string c = chromium();
    if (c.empty()) return false;
    std::string prof = tmpdir() + "/profile";
    Run r = run_shell("timeout 90 " + c + " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                      " --disable-background-networking --disable-component-update --disable-sync --hide-scrollbars"
                      " --user-data-dir=" + prof + " --window-size=900,700 --virtual-time-budget=10000"
                      " --enable-logging=stderr --v=0 --screenshot=" + png + " '" + url + "'");
    if (log) *log = r.err;
    struct stat sb;
    return stat(png.c_str(), &sb) == 0 && sb.st_size > 0;
}
// pixels of exactly (r, g, b) in a PNG
long count_rgb(const std::string &png, int r, int g, int b)
{
    cairo_surface_t *s = cairo_image_surface_create_from_png(png.c_str());
    BOOST_REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
    int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s), st = cairo_image_surface_get_stride(s);
    const unsigned char *d = cairo_image_surface_get_data(s);
    long n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            uint32_t p = *(const uint32_t *)(d + y * st + 4 * x);
            if ((int)((p >> 16) & 255) == r && (int)((p >> 8) & 255) == g && (int)(p & 255) == b) ++n;
        }
    cairo_surface_destroy(s);
    return n;
}
bool console_clean(const std::string &log)
{
    return log.find("Uncaught") == std::string::npos && log.find(":ERROR:CONSOLE") == std::string::npos &&
           log.find("SyntaxError") == std::string::npos && log.find("TypeError") == std::string::npos &&
           log.find("ReferenceError") == std::string::npos;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_page_is_self_contained_and_small)
{
    std::string page = tmpdir() + "/full.html";
    Run r = run_shell(D + " view -o " + page);  // 0..420 s at 10 frames per second
    BOOST_REQUIRE_EQUAL(r.status, 0);
    std::string html = slurp(page);
    BOOST_TEST_MESSAGE("0..420 s at 10 fps: " << html.size() << " bytes");
    BOOST_CHECK_LT(html.size(), 10u * 1000 * 1000);
    for (const char *ext : {"http://", "https://", "<script src", "<link", "@import", "url(", "<img"})
        BOOST_CHECK_MESSAGE(html.find(ext) == std::string::npos, "the page refers outside itself: " << ext);
    BOOST_CHECK(html.find("first collision head / body 8 (solver") != std::string::npos);
    // bad input
    r = run_shell(D + " view -o " + tmpdir() + "/x.png");
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("must end in one of .html") != std::string::npos);
    r = run_shell(D + " view --fps 0 -o " + tmpdir() + "/x.html");
    BOOST_CHECK_EQUAL(r.status, 2);
}

// a path model's timeline: the solver's first collision on that path, and not the
// spiral's pitch question (the head reaching 4.5 m means nothing on a path)
BOOST_AUTO_TEST_CASE(a_path_page_marks_its_collision_and_not_the_pitch_question)
{
    std::string page = tmpdir() + "/keyhole.html";
    Run r = run_shell(D + " view --case " + DRAGON_SOURCE_DIR + "/cases/path-keyhole-legs-collide.json -o " + page);
    BOOST_REQUIRE_EQUAL(r.status, 0);
    std::string html = slurp(page);
    BOOST_CHECK(html.find("first collision head / body 6 (solver") != std::string::npos);
    BOOST_CHECK(html.find("4.5 m") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(in_a_browser_the_first_contact_shows_red)
{
    BOOST_REQUIRE_MESSAGE(!chromium().empty(), "chromium is not installed (scripts/install-deps.sh installs it)");
    {   // the console check sees a page's errors (else it would pass any page)
        std::string bad = tmpdir() + "/bad.html", log;
        std::ofstream(bad) << "<html><body><script>undefinedFunction();</script></body></html>";
        BOOST_REQUIRE(shoot("file://" + bad, tmpdir() + "/bad.png", &log));
        BOOST_CHECK(!console_clean(log));
    }
    std::string page = tmpdir() + "/late.html";
    BOOST_REQUIRE_EQUAL(run_shell(D + " view --from 400 --to 420 -o " + page).status, 0);
    std::string log;
    // zoomed on the head: 4 m across, centred near the contact
    BOOST_REQUIRE(shoot("file://" + page + "#t=412.5&x=1.6&y=2&w=4", tmpdir() + "/after.png", &log));
    BOOST_CHECK_MESSAGE(console_clean(log), "console errors: " << log);
    BOOST_REQUIRE(shoot("file://" + page + "#t=412.4&x=1.6&y=2&w=4", tmpdir() + "/before.png", &log));
    BOOST_CHECK_MESSAGE(console_clean(log), "console errors: " << log);
    long after = count_rgb(tmpdir() + "/after.png", 255, 0, 0), before = count_rgb(tmpdir() + "/before.png", 255, 0, 0);
    BOOST_TEST_MESSAGE("warning-red pixels: " << before << " at 412.4 s, " << after << " at 412.5 s");
    BOOST_CHECK_GT(after, 2000);
    BOOST_CHECK_EQUAL(before, 0);
    // the head's colour is there before the contact (the view did draw the troupe)
    BOOST_CHECK_GT(count_rgb(tmpdir() + "/before.png", 250, 158, 51), 1000);
}

BOOST_AUTO_TEST_CASE(a_certificate_is_on_the_timeline_and_draws_its_witness)
{
    BOOST_REQUIRE(!chromium().empty());
    std::string certs = tmpdir() + "/certs";
    mkdir(certs.c_str(), 0777);
    Run v = run_shell(std::string(DRAGON_VERIFY_BIN) + " --certificates " + certs + " " + DRAGON_SOURCE_DIR +
                      "/cases/collide-head-body8-at-412.4738376825.json");
    BOOST_REQUIRE_EQUAL(v.status, 0);
    std::string page = tmpdir() + "/cert.html";
    BOOST_REQUIRE_EQUAL(run_shell(D + " view --from 410 --to 415 --certificates " + certs + " -o " + page).status, 0);
    BOOST_CHECK(slurp(page).find("collide-head-body8-at-412.4738376825") != std::string::npos);
    std::string log;
    BOOST_REQUIRE(shoot("file://" + page + "#cert=collide-head-body8-at-412.4738376825", tmpdir() + "/cert.png", &log));
    BOOST_CHECK(console_clean(log));
    BOOST_CHECK_GT(count_rgb(tmpdir() + "/cert.png", 51, 102, 204), 50);  // the witness, in #36c
}

// The controls, driven as a person would over the DevTools protocol (issue #24 item
// 13): timeline labels that do not overlap and stay inside the timeline, a click on
// one jumps there; the slider keeps its width whatever the status says, and a drag
// along it lands where it is let go; the first view holds the whole troupe; Home,
// End and one arrow press (one frame, also with the slider focused); the fragment
// follows the view; #t=abc is ignored with a message.
BOOST_AUTO_TEST_CASE(in_a_browser_the_controls_work)
{
    BOOST_REQUIRE(!chromium().empty());
    std::string certs = tmpdir() + "/certs6";
    mkdir(certs.c_str(), 0777);
    Run v = run_shell(std::string(DRAGON_VERIFY_BIN) + " --no-reuse --certificates " + certs + " " + DRAGON_SOURCE_DIR +
                      "/cases/collide-head-body8-at-412*.json " + DRAGON_SOURCE_DIR + "/cases/collide-head-body8-at-413.json");
    BOOST_REQUIRE_EQUAL(v.status, 0);
    std::string page = tmpdir() + "/controls.html";
    BOOST_REQUIRE_EQUAL(run_shell(D + " view --from 400 --to 420 --certificates " + certs + " -o " + page).status, 0);
    Cdp b;
    BOOST_REQUIRE(b.start(chromium(), tmpdir() + "/cdp-profile", 1000, 700));
    BOOST_REQUIRE(b.navigate("file://" + page));
    // the timeline: no two labels overlap, every one inside the timeline
    std::string lay = b.str(
        "(function(){var t=document.getElementById('timeline').getBoundingClientRect(),ms=[].slice.call(document.querySelectorAll('.mark'));"
        "var out=[];for(var i=0;i<ms.length;++i){var a=ms[i].getBoundingClientRect();if(a.left<t.left-0.5||a.right>t.right+0.5)out.push('outside '+i);"
        "for(var j=0;j<i;++j){var c=ms[j].getBoundingClientRect();if(a.left<c.right-0.5&&c.left<a.right-0.5&&a.top<c.bottom-0.5&&c.top<a.bottom-0.5)"
        "out.push('overlap '+i+' '+j);}}return ms.length+' labels; '+out.join(', ');})()");
    BOOST_TEST_INFO(lay);
    BOOST_CHECK(lay.find("outside") == std::string::npos && lay.find("overlap") == std::string::npos);
    BOOST_CHECK_GE(std::atoi(lay.c_str()) + (int)b.num("document.querySelectorAll('#more option').length"), 8);
    // a click on the last label of the lowest row (the one drawn on top) takes the view to its instant
    std::string lab = "(function(){var ms=[].slice.call(document.querySelectorAll('.mark'));ms.sort(function(a,b){return (+b.dataset.row)-(+a.dataset.row);});return ms[0];})()";
    double mx = b.num("(function(){var r=" + lab + ".getBoundingClientRect();return r.left+r.width/2;})()");
    double my = b.num("(function(){var r=" + lab + ".getBoundingClientRect();return r.top+r.height/2;})()");
    double mt = b.num("(function(){var t=" + lab + ".title;return +t.slice(t.lastIndexOf('t = ')+4,-2);})()");
    BOOST_REQUIRE(std::isfinite(mx) && std::isfinite(mt));
    b.eval("dragonView.setTime(400)");
    b.click(mx, my);
    BOOST_CHECK_LE(std::fabs(b.num("dragonView.time") - mt), 0.051);  // to its frame (10 per second)
    // the slider's width does not follow the status text (no overlap at 400 s, an overlap at 412.5 s)
    b.eval("dragonView.setTime(400)");
    double w0 = b.num("document.getElementById('slider').getBoundingClientRect().width");
    b.eval("dragonView.setTime(412.5)");
    BOOST_CHECK(b.str("document.getElementById('stat').textContent").find("OVERLAP") != std::string::npos);
    BOOST_CHECK_EQUAL(b.num("document.getElementById('slider').getBoundingClientRect().width"), w0);
    // a drag along the slider to its middle, across the first collision, lands in the middle
    double sl = b.num("document.getElementById('slider').getBoundingClientRect().left");
    double sw = b.num("document.getElementById('slider').getBoundingClientRect().width");
    double sy = b.num("(function(){var r=document.getElementById('slider').getBoundingClientRect();return r.top+r.height/2;})()");
    b.drag(sl + 8, sy, sl + sw * 0.65, sy, 12);
    double nf = b.num("dragonView.frames"), fr = b.num("dragonView.frame");
    BOOST_TEST_INFO("frame " << fr << " of " << nf);
    BOOST_CHECK(fr > 0.5 * nf && fr < 0.8 * nf);
    // End, Home, and one arrow press with the slider focused: one frame
    b.key("End");
    BOOST_CHECK_EQUAL(b.num("dragonView.frame"), nf - 1);
    b.key("Home");
    BOOST_CHECK_EQUAL(b.num("dragonView.frame"), 0);
    b.eval("document.getElementById('slider').focus()");
    b.key("ArrowRight");
    BOOST_CHECK_EQUAL(b.num("dragonView.frame"), 1);
    b.key("ArrowRight");
    BOOST_CHECK_EQUAL(b.num("dragonView.frame"), 2);
    // the fragment follows the view
    b.key("End");
    usleep(400000);
    std::string hash = b.str("location.hash");
    BOOST_TEST_INFO(hash);
    BOOST_CHECK(hash.find("#t=420&x=") == 0 && hash.find("&w=") != std::string::npos);
    // the first view (no fragment) holds every handle of the first frame
    BOOST_REQUIRE(b.navigate("file://" + page + "?fresh"));
    std::string fit = b.str("(function(){var r=document.getElementById('c').getBoundingClientRect(),n=0;"
                            "for(var k=0;k<dragonView.handles;++k){var h=dragonView.handle(k),p=dragonView.toScreen(h[0],h[1]);"
                            "if(p[0]<r.left||p[0]>r.right||p[1]<r.top||p[1]>r.bottom)++n;}return n+' outside';})()");
    BOOST_CHECK_EQUAL(fit, "0 outside");
    // #t=abc: ignored, and said
    BOOST_REQUIRE(b.navigate("file://" + page + "?abc#t=abc&w=3"));
    BOOST_CHECK(b.str("document.getElementById('note').textContent").find("ignored in the link: t=abc") != std::string::npos);
    BOOST_CHECK_EQUAL(b.num("dragonView.frame"), 0);
    BOOST_CHECK_EQUAL(b.num("dragonView.view.w"), 3);
    for (const std::string &e : b.errors()) BOOST_ERROR("console: " << e);
}
