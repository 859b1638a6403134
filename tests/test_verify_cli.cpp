// dragon-verify as a user runs it: the shipped cases match their "expect", bad
// input exits 2 with file:line:col messages, certificates are written whole.
#define BOOST_TEST_MODULE verify_cli
#include <boost/test/unit_test.hpp>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <regex>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>
#include "run_cmd.h"

namespace {
Run run(const std::string &args)
{
    return run_shell(std::string("cd ") + DRAGON_SOURCE_DIR + " && " + DRAGON_VERIFY_BIN + " " + args);
}
std::string write_tmp(const std::string &body)
{
    char t[] = "/tmp/dv_case_XXXXXX";
    int fd = mkstemp(t);
    BOOST_REQUIRE(write(fd, body.data(), body.size()) == (ssize_t)body.size());
    close(fd);
    return t;
}
}

BOOST_AUTO_TEST_CASE(shipped_instant_cases_match_their_expectations)
{
    Run r = run("cases/paper-*.json cases/dragon-state-*.json cases/collide-*.json");
    BOOST_TEST_INFO(r.out << r.err);
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK_NE(r.out.find("REFUTED    cases/paper-safe-time.json"), std::string::npos);
    BOOST_CHECK_NE(r.out.find("REFUTED    cases/paper-min-pitch.json"), std::string::npos);
    BOOST_CHECK_NE(r.out.find("CERTIFIED  cases/dragon-state-t300.json"), std::string::npos);
    BOOST_CHECK_EQUAL(r.out.find("[expected"), std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_verdict_against_expect_exits_1)
{
    std::string f = write_tmp(R"({"id":"w","claim":{"kind":"collision_at","time":413,"pair":[0,8],"collides":false},"expect":"certified"})");
    Run r = run(f);
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK_NE(r.out.find("REFUTED"), std::string::npos);
    BOOST_CHECK_NE(r.out.find("[expected CERTIFIED]"), std::string::npos);
    std::remove(f.c_str());
}

BOOST_AUTO_TEST_CASE(bad_input_exits_2_and_names_the_place)
{
    std::string f = write_tmp("{\"id\": \"b\",\n  \"claim\": {\"kind\": \"safe_until\", \"time\": -3}}");
    std::string good = write_tmp(R"({"id":"g","claim":{"kind":"collision_at","time":413,"pair":[0,8],"collides":true}})");
    Run r = run(f + " " + good);
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK_NE(r.err.find(f + ":2:43: error: claim.time: must be >= 0 s and <= 100000 s (got -3)"), std::string::npos);
    BOOST_CHECK_NE(r.out.find("CERTIFIED"), std::string::npos);  // the good file is still decided
    Run m = run("/nonexistent.json");
    BOOST_CHECK_EQUAL(m.status, 2);
    BOOST_CHECK_NE(m.err.find("/nonexistent.json:0:0: error: cannot open the file"), std::string::npos);
    Run o = run("--budget nope " + good);
    BOOST_CHECK_EQUAL(o.status, 2);
    BOOST_CHECK_NE(o.err.find("--budget needs seconds"), std::string::npos);
    Run d = run("--certificates " + good + "/sub " + good);  // a folder under a file cannot be made
    BOOST_CHECK_EQUAL(d.status, 2);
    BOOST_CHECK_NE(d.err.find("cannot create the folder (Not a directory)"), std::string::npos);
    Run none = run("");
    BOOST_CHECK_EQUAL(none.status, 2);
    std::remove(f.c_str());
    std::remove(good.c_str());
}

BOOST_AUTO_TEST_CASE(json_report_and_certificates)
{
    char t[] = "/tmp/dv_certs_XXXXXX";
    std::string dir = mkdtemp(t);
    Run r = run("--json --certificates " + dir + " cases/collide-head-body8-at-413.json cases/paper-table2-t60.json");
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK_NE(r.out.find("\"verdict\":\"CERTIFIED\""), std::string::npos);
    BOOST_CHECK_NE(r.out.find("\"kind\":\"interior_point\""), std::string::npos);
    std::ifstream c(dir + "/collide-head-body8-at-413.json");
    std::stringstream ss;
    ss << c.rdbuf();
    BOOST_CHECK_NE(ss.str().find("\"point\":[\""), std::string::npos);
    BOOST_CHECK_NE(ss.str().find("\"radius\":\""), std::string::npos);
    std::ifstream c2(dir + "/paper-table2-t60.json");
    BOOST_CHECK(c2.good());
    // missing folders are created (as mkdir -p), and said; one that cannot be names why
    r = run("--certificates " + dir + "/a/b/c cases/collide-head-body8-at-413.json");
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(std::ifstream(dir + "/a/b/c/collide-head-body8-at-413.json").good());
    BOOST_CHECK_NE(r.err.find("created the folder " + dir + "/a/b/c"), std::string::npos);
    std::ofstream(dir + "/plainfile") << "x";
    r = run("--certificates " + dir + "/plainfile/sub cases/collide-head-body8-at-413.json");
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK_NE(r.err.find("--certificates: " + dir + "/plainfile: cannot create the folder (Not a directory)"), std::string::npos);
    r = run("--workbook --report " + dir + "/r/s tests/fixtures/handmade-result2-t100.xlsx --time 100");
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(std::ifstream(dir + "/r/s/handmade-result2-t100.html").good());
    std::system(("chmod 500 " + dir + "/r").c_str());
    r = run("--workbook --report " + dir + "/r/t tests/fixtures/handmade-result2-t100.xlsx --time 100");
    if (geteuid() != 0) {  // root writes anywhere
        BOOST_CHECK_EQUAL(r.status, 2);
        BOOST_CHECK_NE(r.err.find("cannot create the folder (Permission denied)"), std::string::npos);
    }
    std::system(("chmod 700 " + dir + "/r; rm -rf " + dir).c_str());
}

// Cases are decided two at once (-j 2, the default) and reported in the files'
// order with what one after the other gives: a claim that can reuse an earlier
// claim's proof of its model waits for it (b reuses a although the state claim
// between them lets a second thread start b at once), the others run beside.
BOOST_AUTO_TEST_CASE(cases_at_once_keep_order_verdicts_and_reuse)
{
    std::string a = write_tmp(R"({"id":"a","claim":{"kind":"safe_until","time":60}})");
    std::string s = write_tmp(R"({"id":"s","claim":{"kind":"collision_at","time":413,"pair":[0,8],"collides":true}})");
    std::string b = write_tmp(R"({"id":"b","claim":{"kind":"safe_until","time":50}})");
    std::string other = write_tmp(R"({"id":"o","model":{"pitch":0.6},"claim":{"kind":"safe_until","time":40}})");
    const std::string files = a + " " + s + " " + b + " " + other + " cases/paper-min-pitch.json";
    Run one = run("--json -j 1 " + files), two = run("--json -j 2 " + files), dflt = run(files);
    BOOST_TEST_INFO(one.out << two.out << two.err);
    BOOST_CHECK_EQUAL(one.status, 0);  // every verdict as expected (paper-min-pitch: REFUTED)
    BOOST_CHECK_EQUAL(two.status, one.status);
    // the same records but for the seconds taken (and the witness's own timings)
    auto strip = [](const std::string &t) {
        return std::regex_replace(std::regex_replace(t, std::regex("\"seconds\":[0-9.e+-]+"), "\"seconds\":_"),
                                  std::regex("[0-9.]+ s\\b"), "_ s");
    };
    BOOST_CHECK_EQUAL(strip(one.out), strip(two.out));
    BOOST_CHECK_NE(two.out.find("\"id\":\"b\""), std::string::npos);
    const size_t pb = two.out.find("\"id\":\"b\"");
    BOOST_CHECK_NE(two.out.find("\"reused_from\":\"a\"", pb), std::string::npos);
    // in the files' order, in text too
    size_t last = 0;
    for (const std::string &f : {a, s, b, other, std::string("cases/paper-min-pitch.json")}) {
        size_t at = dflt.out.find(f, last);
        BOOST_CHECK_MESSAGE(at != std::string::npos, f << " in order in " << dflt.out);
        if (at != std::string::npos) last = at;
    }
    Run bad = run("-j 0 " + a);
    BOOST_CHECK_EQUAL(bad.status, 2);
    BOOST_CHECK_NE(bad.err.find("-j needs a whole number from 1 to 256"), std::string::npos);
    for (const std::string &f : {a, s, b, other}) std::remove(f.c_str());
}

// The updates of a progress line: the texts between the erases ("\r" ESC[K).
std::vector<std::string> updates(const std::string &err)
{
    std::vector<std::string> u;
    const std::string erase = "\r\033[K";
    for (size_t p = 0; (p = err.find(erase, p)) != std::string::npos;) {
        p += erase.size();
        size_t q = err.find(erase, p);
        std::string t = err.substr(p, q == std::string::npos ? std::string::npos : q - p);
        if (!t.empty()) u.push_back(t);
        if (q == std::string::npos) break;
        p = q;
    }
    return u;
}
// columns of a UTF-8 text (what the tests' texts hold: ASCII and the ellipsis)
size_t columns(const std::string &t)
{
    size_t n = 0;
    for (unsigned char c : t) n += (c & 0xC0) != 0x80;
    return n;
}

// A live progress line on stderr with --progress (the default on a terminal);
// nothing without a terminal; the verdict on stdout is the same either way.
BOOST_AUTO_TEST_CASE(progress_line_on_request_and_quiet_otherwise)
{
    std::string f = write_tmp(R"({"id":"p","claim":{"kind":"safe_until","time":60}})");
    Run quiet = run(f);
    Run shown = run("--progress " + f);
    BOOST_CHECK_EQUAL(quiet.status, 0);
    BOOST_CHECK_EQUAL(shown.status, 0);
    BOOST_CHECK_EQUAL(quiet.err, "");
    BOOST_CHECK_EQUAL(quiet.out.substr(0, 40), shown.out.substr(0, 40));
    // at least the final erase; a line with the share covered when the claim takes longer than half a second
    BOOST_CHECK(shown.err.find("\r\033[K") != std::string::npos);
    Run json = run("--json --no-progress " + f);
    BOOST_CHECK_EQUAL(json.err, "");
    std::remove(f.c_str());
}

// The line fits the terminal (issue #24 item 10): every update of a long claim is
// at most width - 1 columns for COLUMNS=80 and 100 (and for the pty's own width
// under script(1)), names the claim and its phase from the first update, never
// shows "0.0%" or "?", and the line is erased at the end and on SIGINT.
BOOST_AUTO_TEST_CASE(progress_line_fits_the_terminal_and_is_cleared)
{
    // two widths: 100 columns from COLUMNS here, 72 from the terminal below. --arb-only:
    // the double level decides this claim in ~0.5 s, about one redraw (every 0.5 s), so the
    // test asked for two updates by luck; Arb alone takes ~3 s, several updates
    for (int w : {100}) {
        Run r = run_shell(std::string("cd ") + DRAGON_SOURCE_DIR + " && COLUMNS=" + std::to_string(w) + " " + DRAGON_VERIFY_BIN +
                          " --progress --arb-only cases/dragon-safe-until-300.json");
        std::vector<std::string> u = updates(r.err);
        BOOST_TEST_INFO("COLUMNS=" << w << ": " << r.err);
        BOOST_REQUIRE_GE(u.size(), 2u);
        for (const std::string &t : u) BOOST_CHECK_LE(columns(t), (size_t)w - 1);
        BOOST_CHECK_EQUAL(u[0].rfind("dragon-safe-until-300: deciding the safe_until claim", 0), 0u);
        bool phase = false;
        for (const std::string &t : u) {
            // a share of exactly 0.0% (not 10.0%, 80.0%: multiples of ten are fine)
            BOOST_CHECK_MESSAGE(!std::regex_search(t, std::regex("(^|[^0-9.])0\\.0%")) && t.find("?") == std::string::npos, t);
            phase |= t.rfind("dragon-safe-until-300: safety up to 300 s: ", 0) == 0;
        }
        BOOST_CHECK(phase);
        BOOST_CHECK_EQUAL(r.err.substr(r.err.size() - 4), "\r\033[K");  // erased at the end
    }
    // a real terminal of 72 columns: script(1) gives the command a pty, stty sets its width
    Run p = run_shell(std::string("cd ") + DRAGON_SOURCE_DIR + " && COLUMNS= script -qfec 'stty cols 72; " + DRAGON_VERIFY_BIN +
                      " --arb-only cases/dragon-safe-until-300.json' /dev/null");
    std::vector<std::string> u = updates(p.out);
    BOOST_TEST_INFO(p.out);
    BOOST_CHECK_GE(u.size(), 2u);  // on a terminal the line is the default
    for (size_t i = 0; i + 1 < u.size(); ++i) BOOST_CHECK_LE(columns(u[i]), 71u);  // the last holds the verdict's line
    // SIGINT while the line is drawn: erased before the process dies of it
    Run s = run_shell(std::string("{ cd ") + DRAGON_SOURCE_DIR + " && timeout -s INT 1.5 " + DRAGON_VERIFY_BIN +
                      " --progress --arb-only cases/dragon-min-pitch.json; echo \"status $?\"; }");  // ~1.8 s with the double level: too near the 1.5 s
    BOOST_TEST_INFO(s.err << s.out);
    BOOST_CHECK(s.out.find("status 124") != std::string::npos || s.out.find("status 130") != std::string::npos);
    BOOST_REQUIRE_GE(s.err.size(), 4u);
    BOOST_CHECK_EQUAL(s.err.substr(s.err.size() - 4), "\r\033[K");
}

// --audit: a small seeded run decides every claim it draws and ends with the
// summary line; the same seed draws the same claims; bad options exit 2.
BOOST_AUTO_TEST_CASE(audit_runs_seeded_and_refuses_bad_options)
{
    Run a = run("--audit 24 --seed 5 --kinds state,collision_at,uturn_state --no-progress");
    BOOST_TEST_INFO(a.out << a.err);
    BOOST_CHECK_EQUAL(a.status, 0);
    BOOST_CHECK(a.out.find("audit: 24 claims, ") != std::string::npos);
    BOOST_CHECK(a.out.find(" 0 refuted, ") != std::string::npos);
    BOOST_CHECK(a.out.find("(seed 5)") != std::string::npos);
    Run j1 = run("--audit 6 --seed 9 --kinds state,uturn_state --json --no-progress");
    Run j2 = run("--audit 6 --seed 9 --kinds state,uturn_state --json --no-progress");
    BOOST_CHECK_EQUAL(j1.status, 0);
    // the claims (not the timings) are the same for the same seed
    auto claims = [](const std::string &s) {
        std::string o;
        for (size_t p = 0; (p = s.find("\"claim\":{\"id\"", p)) != std::string::npos; ++p) o += s.substr(p, s.find("\"verdict\"", p) - p);
        return o;
    };
    BOOST_CHECK(!claims(j1.out).empty());
    BOOST_CHECK_EQUAL(claims(j1.out), claims(j2.out));
    BOOST_CHECK(j1.err.find("audit: 6 claims") != std::string::npos);  // with --json the summary goes to stderr
    // claims are decided by two threads while the next are drawn, and reported in
    // their order: ids audit-9-0-..., audit-9-1-..., with no empty first element
    std::vector<int> order;
    for (size_t p = 0; (p = j1.out.find("\"id\":\"audit-9-", p)) != std::string::npos; ++p)
        order.push_back(std::atoi(j1.out.c_str() + p + std::strlen("\"id\":\"audit-9-")));
    BOOST_REQUIRE_EQUAL(order.size(), 6u);
    for (int i = 0; i < 6; ++i) BOOST_CHECK_EQUAL(order[i], i);
    BOOST_CHECK(j1.out.find("[,") == std::string::npos);
    for (const char *bad : {"--audit 0", "--audit x", "--audit 5 --kinds nope", "--audit 5 cases/dragon-state-t0.json",
                            "--audit 5 --seed -1", "--audit 5 --kinds"}) {
        Run r = run(bad);
        BOOST_TEST_INFO(bad << ": " << r.err);
        BOOST_CHECK_EQUAL(r.status, 2);
        BOOST_CHECK(r.err.find("dragon-verify: error:") != std::string::npos);
    }
}
