// dragon view (issue #16): the page is self-contained and small enough, and in a
// real browser (Debian's chromium, headless) it shows what it should: the overlap
// of head and body 8 in red at 412.5 s and not at 412.4 s, a certificate's witness,
// and no console errors.
#define BOOST_TEST_MODULE view
#include <boost/test/unit_test.hpp>
#include <cairo.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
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
