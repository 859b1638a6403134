// Pictures: size and format of the files, the warning colour exactly when a
// pair collides, and bad requests that fail cleanly without a partial file.
#define BOOST_TEST_MODULE draw
#include <boost/test/unit_test.hpp>
#include <cairo.h>
#include <cmath>
#include <fstream>
#include <string>
#include <unistd.h>
#include <dragon.h>
#include "run_cmd.h"

namespace {
std::string tmp(const std::string &name) { return "/tmp/dragon_draw_" + std::to_string(getpid()) + "_" + name; }
bool exists(const std::string &p) { return access(p.c_str(), F_OK) == 0; }
std::string head(const std::string &p, size_t n)
{
    std::ifstream f(p, std::ios::binary);
    std::string s(n, '\0');
    f.read(&s[0], (std::streamsize)n);
    s.resize((size_t)f.gcount());
    return s;
}
// pixels of exactly the warning colour
long warn_pixels(const std::string &png, int *w = nullptr, int *h = nullptr)
{
    cairo_surface_t *s = cairo_image_surface_create_from_png(png.c_str());
    BOOST_REQUIRE_EQUAL(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    int W = cairo_image_surface_get_width(s), H = cairo_image_surface_get_height(s), st = cairo_image_surface_get_stride(s);
    if (w) *w = W;
    if (h) *h = H;
    const unsigned char *d = cairo_image_surface_get_data(s);
    long n = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            uint32_t px = *(const uint32_t *)(d + y * st + 4 * x);
            if ((px & 0xffffff) == 0xff0000) ++n;
        }
    cairo_surface_destroy(s);
    return n;
}
}  // namespace

BOOST_AUTO_TEST_CASE(files_have_the_requested_size_and_format)
{
    dragon_model_t m = dragon_model_default();
    dragon_draw_opts_t o = dragon_draw_opts_default();
    o.width = 640;
    o.height = 480;
    std::string png = tmp("a.png"), svg = tmp("a.svg"), pdf = tmp("a.pdf");
    BOOST_REQUIRE_EQUAL(dragon_draw_state(png.c_str(), &m, nullptr, 100, &o, nullptr), DRAGON_OK);
    BOOST_REQUIRE_EQUAL(dragon_draw_state(svg.c_str(), &m, nullptr, 100, &o, nullptr), DRAGON_OK);
    BOOST_REQUIRE_EQUAL(dragon_draw_state(pdf.c_str(), &m, nullptr, 100, &o, nullptr), DRAGON_OK);
    int w, h;
    warn_pixels(png, &w, &h);
    BOOST_CHECK_EQUAL(w, 640);
    BOOST_CHECK_EQUAL(h, 480);
    BOOST_CHECK_EQUAL(head(png, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    BOOST_CHECK(head(svg, 200).find("<svg") != std::string::npos);
    BOOST_CHECK_EQUAL(head(pdf, 5), "%PDF-");
    BOOST_CHECK(!exists(png + ".tmp"));
    for (auto &p : {png, svg, pdf}) std::remove(p.c_str());
}

BOOST_AUTO_TEST_CASE(warning_colour_appears_exactly_when_a_pair_collides)
{
    dragon_model_t m = dragon_model_default();
    dragon_collision_t c;
    BOOST_REQUIRE_EQUAL(dragon_collide_first(&m, 0, 440, 1e-9, &c), DRAGON_OK);
    struct { double t; bool collides; } table[] = {{0, false}, {300, false}, {c.t_lo - 1e-3, false}, {c.t_hi + 0.5, true}, {414, true}};
    for (auto &row : table) {
        std::string png = tmp("w.png");
        int n = -1;
        BOOST_REQUIRE_EQUAL(dragon_draw_state(png.c_str(), &m, nullptr, row.t, nullptr, &n), DRAGON_OK);
        BOOST_TEST_INFO("t = " << row.t);
        BOOST_CHECK_EQUAL(n > 0, row.collides);
        long red = warn_pixels(png);
        if (row.collides) BOOST_CHECK_GT(red, 50);
        else BOOST_CHECK_EQUAL(red, 0);
        std::remove(png.c_str());
    }
    // the U-turn at pitch 1.7 has no collisions over its table
    dragon_uturn_t u;
    BOOST_REQUIRE_EQUAL(dragon_uturn_init(1.7, 4.5, 2, &u), DRAGON_OK);
    m.pitch = 1.7;
    std::string png = tmp("u.png");
    int n = -1;
    BOOST_REQUIRE_EQUAL(dragon_draw_state(png.c_str(), &m, &u, 10, nullptr, &n), DRAGON_OK);
    BOOST_CHECK_EQUAL(n, 0);
    BOOST_CHECK_EQUAL(warn_pixels(png), 0);
    std::remove(png.c_str());
}

BOOST_AUTO_TEST_CASE(plots_are_written)
{
    double x[] = {0, 1, 2, 3}, y[] = {1, -1, 2, NAN}, mk[] = {1.5};
    dragon_plot_t p = {"t", "x", "y", x, y, 4, mk, 1, 1, 1};
    std::string png = tmp("p.png");
    BOOST_REQUIRE_EQUAL(dragon_draw_plot(png.c_str(), &p), DRAGON_OK);
    int w, h;
    warn_pixels(png, &w, &h);
    BOOST_CHECK_EQUAL(w, 1000);
    BOOST_CHECK_EQUAL(h, 600);
    std::remove(png.c_str());
    p.n = 1;
    BOOST_CHECK_EQUAL(dragon_draw_plot(png.c_str(), &p), DRAGON_E_INVAL);
    BOOST_CHECK(!exists(png));
}

BOOST_AUTO_TEST_CASE(bad_requests_fail_with_a_message_and_leave_no_file)
{
    std::string bin = DRAGON_BIN;
    std::string out = tmp("bad.png");
    // no such time: the head would be past the centre
    Run r = run_shell(bin + " draw --time 100000 -o " + out);
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("no troupe at t = 100000") != std::string::npos);
    BOOST_CHECK(!exists(out) && !exists(out + ".tmp"));
    // unwritable path: bad input, said before any drawing (dragon/output.h)
    r = run_shell(bin + " draw --time 10 -o /nonexistent/dir/x.png");
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("/nonexistent/dir/x.png: no such folder: /nonexistent/dir") != std::string::npos);
    // unknown extension, missing time, bad zoom
    r = run_shell(bin + " draw --time 10 -o " + tmp("x.bmp"));
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("must end in one of .png, .svg, .pdf") != std::string::npos);
    r = run_shell(bin + " draw -o " + out);
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("--time T (or --certificate FILE) is required") != std::string::npos);
    r = run_shell(bin + " draw --time 1 --zoom 0 0 -1 -o " + out);
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(!exists(out));
    r = run_shell(bin + " plot nothing -o " + out);
    BOOST_CHECK_EQUAL(r.status, 2);
    // the good path, through the command
    r = run_shell(bin + " draw --time 0 --path uturn -o " + out);
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(exists(out));
    std::remove(out.c_str());
    std::string dir = tmp("anim");
    r = run_shell(bin + " animate --from 0 --to 2 --fps 2 --speedup 1 -o " + dir);
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(exists(dir + "/frame_00004.png"));
    BOOST_CHECK(exists(dir + "/index.html"));
    BOOST_CHECK(head(dir + "/index.html", 400).find("frame_") != std::string::npos);
    run_shell("rm -rf " + dir);
}

BOOST_AUTO_TEST_CASE(a_certificate_is_drawn_and_a_bad_one_refused)
{
    std::string bin = DRAGON_BIN, cert = tmp("cert.json"), out = tmp("cert.png");
    {
        std::ofstream f(cert);
        f << R"({"id":"t","verdict":"CERTIFIED","witness":{"time":"412","pair":[0,8],"geometry":{"kind":"separating_line",)"
             R"("line":{"a":"1","b":"0","c":"-1/2"},"A":{"corners":[["0","0"],["1/4","0"],["1/4","1"],["0","1"]],"radius":"1/1000000"},)"
             R"("B":{"corners":[["1","0"],["2","0"],["2","1"],["1","1"]],"radius":"0"}}}})";
    }
    Run r = run_shell(bin + " draw --certificate " + cert + " -o " + out);
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(r.out.find("separating_line at t = 412 s, benches 0 and 8") != std::string::npos);
    BOOST_CHECK_EQUAL(head(out, 4), std::string("\x89PNG", 4));
    std::remove(out.c_str());
    {
        std::ofstream f(cert);
        f << R"({"id":"t","verdict":"CERTIFIED","witness":{"boxes":3}})";
    }
    r = run_shell(bin + " draw --certificate " + cert + " -o " + out);
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find("no geometry witness") != std::string::npos);
    BOOST_CHECK(!exists(out));
    {
        std::ofstream f(cert);
        f << "{\"id\": ";
    }
    r = run_shell(bin + " draw --certificate " + cert + " -o " + out);
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK(r.err.find(cert + ":1:") != std::string::npos);
    std::remove(cert.c_str());
}
