// The dragon command: outputs, result workbooks, bad input and exit statuses.
#define BOOST_TEST_MODULE cli
#include <boost/test/unit_test.hpp>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include "run_cmd.h"

namespace {
Run run(const std::string &args) { return run_shell(std::string(DRAGON_BIN) + " " + args); }
std::string slurp(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}
std::string slurp_cmd(const std::string &cmd)
{
    FILE *p = popen(cmd.c_str(), "r");
    std::string s;
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) s.append(buf.data(), n);
    pclose(p);
    return s;
}
// The number in cell REF of a worksheet's XML (NAN if absent).
double cell(const std::string &xml, const std::string &ref)
{
    std::string key = "<c r=\"" + ref + "\"";
    size_t p = xml.find(key);
    if (p == std::string::npos) return NAN;
    size_t v = xml.find("<v>", p);
    if (v == std::string::npos) return NAN;
    return std::strtod(xml.c_str() + v + 3, nullptr);
}
std::string tmpdir()
{
    char t[] = "/tmp/dragon_solve_XXXXXX";
    return mkdtemp(t);
}
}

BOOST_AUTO_TEST_CASE(trace_csv_layout)
{
    Run r = run("trace --from 0 --to 2 --step 1");
    BOOST_REQUIRE_EQUAL(r.status, 0);
    std::istringstream in(r.out);
    std::string line;
    std::getline(in, line);
    BOOST_CHECK_EQUAL(line, "t,handle,label,x,y,speed");
    int rows = 0;
    std::string last;
    while (std::getline(in, line)) { ++rows; last = line; }
    BOOST_CHECK_EQUAL(rows, 3 * 224);
    BOOST_CHECK_EQUAL(last.substr(0, 18), "2,223,tail (rear),");
    // at least 9 decimals
    BOOST_CHECK_NE(r.out.find("0,0,head,8.800000000000,"), std::string::npos);
}

BOOST_AUTO_TEST_CASE(trace_json_and_file_output)
{
    std::string d = tmpdir();
    Run r = run("trace --to 1 --format json -o " + d + "/t.json");
    BOOST_REQUIRE_EQUAL(r.status, 0);
    std::string s = slurp_cmd("cat " + d + "/t.json");
    BOOST_CHECK_EQUAL(s.substr(0, 26), "{\"path\":\"spiral\",\"model\":{");
    BOOST_CHECK_NE(s.find("\"label\":\"tail (rear)\""), std::string::npos);
    BOOST_CHECK_EQUAL(slurp_cmd("ls " + d), "t.json\n");  // no temporary left
    std::system(("rm -rf " + d).c_str());
}

BOOST_AUTO_TEST_CASE(collide_json_keys)
{
    Run r = run("collide --json");
    BOOST_REQUIRE_EQUAL(r.status, 0);
    for (const char *k : {"\"t_lo\":", "\"t_hi\":", "\"pair\":[", "\"head\":{\"x\":", "\"theta\":", "\"contact\":{"})
        BOOST_CHECK_NE(r.out.find(k), std::string::npos);
}

// The default range starts where the question has an answer: at radius / start turn
// when that is above 0.35 m (the head starts on the circle there, inside below).
BOOST_AUTO_TEST_CASE(pitch_range_starts_at_radius_over_start_turn)
{
    Run r = run("pitch --radius 8");
    BOOST_TEST_INFO(r.out << r.err);
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK_NE(r.out.find("the minimum pitch is radius / start turn = 0.5 m"), std::string::npos);
    r = run("pitch --radius 6.4 --scan 6");  // R / K = 0.4: the scan starts there
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK_NE(r.out.find("scan: 6 samples in [0.4, 0.55] (from radius / start turn"), std::string::npos);
}

// Pictures to standard output and devices (issue #24 item 11): with "-" or
// /dev/stdout the format comes from --format (PNG by default); the "wrote" line
// goes to stderr so the picture on stdout stays whole.
BOOST_AUTO_TEST_CASE(pictures_to_standard_output_and_devices)
{
    char d[] = "/tmp/dragon_cli_pic_XXXXXX";
    BOOST_REQUIRE(mkdtemp(d));
    std::string dir = d;
    BOOST_CHECK_EQUAL(run("draw --time 10 -o - > " + dir + "/a.out").status, 0);
    BOOST_CHECK_EQUAL(slurp(dir + "/a.out").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    BOOST_CHECK_EQUAL(run("draw --time 10 -o - --format svg > " + dir + "/b.out").status, 0);
    BOOST_CHECK(slurp(dir + "/b.out").find("<svg") != std::string::npos);
    BOOST_CHECK_EQUAL(run("plot margin --to 20 --samples 50 -o /dev/stdout --format pdf > " + dir + "/c.out").status, 0);
    BOOST_CHECK_EQUAL(slurp(dir + "/c.out").substr(0, 5), "%PDF-");
    BOOST_CHECK_EQUAL(run("view --from 0 --to 1 -o - > " + dir + "/d.out").status, 0);
    BOOST_CHECK_EQUAL(slurp(dir + "/d.out").substr(0, 15), "<!DOCTYPE html>");
    Run r = run("draw --time 10 -o /dev/null --format pdf");
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(r.out.empty());  // nothing but the picture on stdout
    struct { const char *args, *msg; } bad[] = {
        {"draw --time 10 -o x.svg --format png", "dragon draw: error: -o x.svg: the name ends in .svg but --format is png"},
        {"draw --time 10 -o noext", "dragon draw: error: -o noext: the name must end in one of .png, .svg, .pdf (or give --format)"},
        {"draw --time 10 -o - --format gif", "dragon draw: error: --format must be png, svg, pdf or html (got 'gif')"},
        {"view -o - --format png", "dragon view: error: --format png: this command writes .html"},
    };
    for (auto &b : bad) {
        Run x = run(b.args);
        BOOST_TEST_INFO(b.args << " -> " << x.err);
        BOOST_CHECK_EQUAL(x.status, 2);
        BOOST_CHECK_NE(x.err.find(b.msg), std::string::npos);
    }
    std::system(("rm -rf " + dir).c_str());
}

// trace prints each instant as asked (the decimal from + j step, not a rounding of its
// double) and never a negative zero; animate's help says it writes a folder.
BOOST_AUTO_TEST_CASE(trace_instants_as_asked_and_no_negative_zero)
{
    Run r = run("trace --from 412.4738376823 --to 412.4738376823");
    BOOST_CHECK_NE(r.out.find("\n412.4738376823,0,head,"), std::string::npos);
    r = run("trace --from 0 --to 0.3 --step 0.1");
    for (const char *t : {"\n0,0,head,", "\n0.1,0,head,", "\n0.2,0,head,", "\n0.3,0,head,"}) BOOST_CHECK_NE(r.out.find(t), std::string::npos);
    BOOST_CHECK_EQUAL(r.out.find("0.30000000000000004"), std::string::npos);
    BOOST_CHECK_NE(r.out.find("\n0,0,head,8.800000000000,0.000000000000,"), std::string::npos);  // y at 0 s is -3e-14
    BOOST_CHECK_EQUAL(r.out.find("-0.000000"), std::string::npos);
    r = run("trace --from 412.4738376823 --to 412.4738376823 --format json");
    BOOST_CHECK_NE(r.out.find("\"t\":412.4738376823,"), std::string::npos);
    r = run("animate --help");
    BOOST_CHECK_NE(r.out.find("Writes a folder"), std::string::npos);
    BOOST_CHECK_NE(r.out.find("dragon.mp4"), std::string::npos);
}

BOOST_AUTO_TEST_CASE(pitch_json_keys)
{
    Run r = run("pitch --range 0.40 0.50 --scan 6 --json");
    BOOST_REQUIRE_EQUAL(r.status, 0);
    for (const char *k : {"\"pitch_lo\":", "\"pitch_hi\":", "\"pair\":[", "\"head_radius\":", "\"nonmonotone\":false"})
        BOOST_CHECK_NE(r.out.find(k), std::string::npos);
}

BOOST_AUTO_TEST_CASE(solve_writes_contest_workbooks)
{
    std::string d = tmpdir();
    Run r = run("solve -o " + d);
    BOOST_REQUIRE_EQUAL(r.status, 0);
    BOOST_CHECK_NE(r.out.find("Q2: first collision"), std::string::npos);
    BOOST_CHECK_NE(r.out.find("Q3: minimum pitch"), std::string::npos);
    // question 2's table, like those of questions 1 and 4: the instant, then x, y and speed of
    // head, bodies 1, 51, 101, 151, 201, tail and tail (rear); and no "-0.000000" anywhere
    size_t q2 = r.out.find("    at t = 412.47383768");
    BOOST_CHECK_NE(q2, std::string::npos);
    BOOST_CHECK_LT(q2, r.out.find("Q3: "));
    for (const char *row : {"\n    head ", "\n    body 51 ", "\n    body 201 ", "\n    tail (rear) "})
        BOOST_CHECK_NE(r.out.find(row, q2), std::string::npos);
    BOOST_CHECK_EQUAL(r.out.find("-0.000000"), std::string::npos);
    std::string wb = slurp_cmd("unzip -p " + d + "/result1.xlsx xl/workbook.xml");
    BOOST_CHECK_NE(wb.find("name=\"位置\""), std::string::npos);
    BOOST_CHECK_NE(wb.find("name=\"速度\""), std::string::npos);
    std::string ss = slurp_cmd("unzip -p " + d + "/result1.xlsx xl/sharedStrings.xml");
    for (const char *lab : {"龙头x (m)", "龙头y (m)", "第1节龙身x (m)", "第221节龙身y (m)", "龙尾x (m)", "龙尾（后）y (m)",
                            "龙头 (m/s)", "龙尾（后） (m/s)", "0 s", "300 s"})
        BOOST_CHECK_MESSAGE(ss.find(lab) != std::string::npos, "missing label " << lab);
    std::string pos = slurp_cmd("unzip -p " + d + "/result1.xlsx xl/worksheets/sheet1.xml");
    // B2 is the head's x at 0 s: 8.8; the last row is 龙尾（后）y: row 449; columns B..KP (301 instants)
    BOOST_CHECK_EQUAL(cell(pos, "B2"), 8.8);
    BOOST_CHECK_NE(pos.find("r=\"KP449\""), std::string::npos);
    BOOST_CHECK_EQUAL(pos.find("r=\"KQ"), std::string::npos);
    // 300 s head x (column KP, row 2) to 6 decimals
    BOOST_CHECK_EQUAL(cell(pos, "KP2"), 4.420274);
    BOOST_CHECK_EQUAL(cell(pos, "KP3"), 2.320429);
    std::string spd = slurp_cmd("unzip -p " + d + "/result1.xlsx xl/worksheets/sheet2.xml");
    BOOST_CHECK_EQUAL(cell(spd, "B2"), 1.0);
    BOOST_CHECK(std::isnan(cell(spd, "B226")));  // 224 handles: rows 2..225
    std::string r2 = slurp_cmd("unzip -p " + d + "/result2.xlsx xl/sharedStrings.xml");
    BOOST_CHECK_NE(r2.find("横坐标x (m)"), std::string::npos);
    BOOST_CHECK_NE(r2.find("龙尾（后）"), std::string::npos);
    std::string r2s = slurp_cmd("unzip -p " + d + "/result2.xlsx xl/worksheets/sheet1.xml");
    BOOST_CHECK_NE(r2s.find("r=\"D225\""), std::string::npos);
    // question 4: the U-turn table, -100..100 s (columns B..GT); question 5 printed
    BOOST_CHECK_NE(r.out.find("Q4: U-turn S-curve length 13.62124"), std::string::npos);
    BOOST_CHECK_NE(r.out.find("Q5: largest head speed with every handle <= 2 m/s: in [1.2462663"), std::string::npos);
    std::string s4 = slurp_cmd("unzip -p " + d + "/result4.xlsx xl/sharedStrings.xml");
    for (const char *lab : {"-100 s", "0 s", "100 s", "龙头x (m)", "龙尾（后） (m/s)"})
        BOOST_CHECK_MESSAGE(s4.find(lab) != std::string::npos, "result4: missing label " << lab);
    std::string p4 = slurp_cmd("unzip -p " + d + "/result4.xlsx xl/worksheets/sheet1.xml");
    BOOST_CHECK_EQUAL(cell(p4, "CX2"), -2.711856);  // the head at the entry point at t = 0
    BOOST_CHECK_EQUAL(cell(p4, "CX3"), -3.591078);
    BOOST_CHECK_NE(p4.find("r=\"GT449\""), std::string::npos);
    BOOST_CHECK_EQUAL(p4.find("r=\"GU"), std::string::npos);
    BOOST_CHECK_EQUAL(slurp_cmd("ls " + d), "result1.xlsx\nresult2.xlsx\nresult4.xlsx\n");
    std::system(("rm -rf " + d).c_str());
}

BOOST_AUTO_TEST_CASE(uturn_commands)
{
    Run r = run("uturn --json");
    BOOST_REQUIRE_EQUAL(r.status, 0);
    for (const char *k : {"\"length\":", "\"r1\":", "\"r2\":", "\"entry\":[", "\"exit\":[", "\"centers\":[[", "\"joint\":[",
                          "\"alpha\":", "\"inside\":true"})
        BOOST_CHECK_MESSAGE(r.out.find(k) != std::string::npos, "uturn --json lacks " << k);
    BOOST_CHECK_NE(r.out.find("\"length\":13.62124490682"), std::string::npos);
    r = run("maxspeed --json");
    BOOST_REQUIRE_EQUAL(r.status, 0);
    for (const char *k : {"\"speed_lo\":1.24626635", "\"speed_hi\":1.24626635", "\"handle\":3", "\"piece\":\"arc 1\"", "\"t_lo\":14.47"})
        BOOST_CHECK_MESSAGE(r.out.find(k) != std::string::npos, "maxspeed --json lacks " << k);
    // the scans spread over the cores (src/core/par.h) give the same answer, to the
    // last digit, on one core
    if (run_shell("taskset -c 0 true").status == 0) {
        for (const char *a : {"maxspeed --json", "pitch --json"}) {
            Run one = run_shell("taskset -c 0 " + std::string(DRAGON_BIN) + " " + a), all = run(a);
            BOOST_REQUIRE_EQUAL(one.status, 0);
            BOOST_CHECK_EQUAL(one.out, all.out);
        }
    }
    r = run("trace --path uturn --step 50");
    BOOST_REQUIRE_EQUAL(r.status, 0);
    std::istringstream in(r.out);
    std::string line;
    std::getline(in, line);
    BOOST_CHECK_EQUAL(line, "t,handle,label,x,y,speed");
    int rows = 0;
    while (std::getline(in, line)) ++rows;
    BOOST_CHECK_EQUAL(rows, 5 * 224);  // -100, -50, 0, 50, 100
    BOOST_CHECK_NE(r.out.find("\n0,0,head,-2.711855863707,-3.591077522761,1.000000000000\n"), std::string::npos);
    // the ratio changes the radii, not the length
    Run a = run("uturn --ratio 3 --json");
    BOOST_CHECK_NE(a.out.find("\"length\":13.62124490682"), std::string::npos);
    BOOST_CHECK_NE(a.out.find("\"r2\":1.12703162"), std::string::npos);
    struct Row { const char *args; const char *msg; } bad[] = {
        {"uturn --ratio -1", "--ratio must be from 0.001 to 1000"},
        {"uturn --radius 40", "--radius must be > 0 and below the start radius"},
        {"uturn --radius nan", "'nan' is not a finite number"},
        {"maxspeed --limit 0", "--limit must be > 0"},
        {"maxspeed --from 5 --to 1", "--to must be above --from"},
        {"trace --path loop", "--path must be spiral or uturn"},
    };
    for (auto &b : bad) {
        Run e = run(b.args);
        BOOST_TEST_INFO(b.args << " -> " << e.err);
        BOOST_CHECK_EQUAL(e.status, 2);
        BOOST_CHECK_NE(e.err.find(b.msg), std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(bad_input_exits_2_with_a_message)
{
    struct Row { const char *args; const char *msg; } rows[] = {
        {"", "usage: dragon <command>"},
        {"fly", "dragon: error: unknown command 'fly'"},
        {"trace --pitch abc", "dragon trace: error: --pitch: 'abc' is not a finite number"},
        {"trace --pitch nan", "dragon trace: error: --pitch: 'nan' is not a finite number"},
        {"trace --pitch 0.2", "dragon trace: error: pitch: 0.2 m is too small for the benches to fit"},
        {"trace --speed -1", "dragon trace: error: head_speed: must be > 0 and <= 100 m/s"},
        {"trace --step 0", "dragon trace: error: --step must be > 0"},
        {"trace --format xml", "dragon trace: error: --format must be csv or json (got 'xml')"},
        {"trace --to", "dragon trace: error: --to needs a value"},
        {"trace --benches 0", "dragon trace: error: --benches: '0' is not a whole number from 1 to 100000"},
        {"trace --wat", "dragon trace: error: unknown option '--wat'"},
        {"trace -o /nonexistent/dir/x.csv", "dragon trace: error: /nonexistent/dir/x.csv: no such folder: /nonexistent/dir"},
        {"collide --tol 0", "dragon collide: error: --tol must be from 1e-12 to 10 s"},
        {"pitch --range 0.2 0.5", "dragon pitch: error: --range: LO must exceed the bench width 0.3 m"},
        {"pitch --range 0.5 0.4", "dragon pitch: error: --range: LO must be below HI"},
        {"pitch --radius -3", "dragon pitch: error: --radius must be > 0 and <= 1000 m"},
        {"pitch --radius 8 --range 0.4 0.6", "dragon pitch: error: --range: LO = 0.4 m is below radius / start turn = 0.5 m: for smaller pitches the head starts inside the 8 m circle"},
        {"pitch --radius 8 --range 0.31 0.45", "dragon pitch: error: --range: every pitch of the range is below radius / start turn = 0.5 m"},
        {"solve -o /etc/hostname/x", "dragon solve: error: /etc/hostname: cannot create the folder (Not a directory)"},
        {"trace --case /nonexistent.json", "/nonexistent.json:0:0: error: cannot open the file"},
    };
    for (auto &r : rows) {
        Run x = run(r.args);
        BOOST_TEST_INFO("dragon " << r.args << " -> " << x.err);
        BOOST_CHECK_EQUAL(x.status, 2);
        BOOST_CHECK_NE(x.err.find(r.msg), std::string::npos);
        BOOST_CHECK(x.out.empty() || std::string(r.args).empty());
    }
}

BOOST_AUTO_TEST_CASE(case_file_model_is_used)
{
    char t[] = "/tmp/dragon_case_XXXXXX";
    int fd = mkstemp(t);
    std::string body = R"({"id":"m","model":{"pitch":0.6},"claim":{"kind":"safe_until","time":1}})";
    BOOST_REQUIRE_EQUAL(write(fd, body.data(), body.size()), (ssize_t)body.size());
    close(fd);
    Run a = run(std::string("trace --to 0 --case ") + t);
    Run b = run("trace --to 0 --pitch 0.6");
    BOOST_CHECK_EQUAL(a.status, 0);
    BOOST_CHECK_EQUAL(a.out, b.out);
    std::ofstream(t) << "{\"id\":\"m\",\n\"model\":{\"pitch\":0.1},\"claim\":{\"kind\":\"safe_until\",\"time\":1}}";
    Run c = run(std::string("trace --case ") + t);
    BOOST_CHECK_EQUAL(c.status, 2);
    BOOST_CHECK_NE(c.err.find(std::string(t) + ":2:18: error: model.pitch: 0.1 m is too small"), std::string::npos);
    std::remove(t);
}
