// The atlas (verify/atlas.h): exact grids, fields checked against the kind, point case
// files that load and carry their values verbatim, manifests that name an atlas, rows
// that round-trip, merging that refuses another atlas's rows, and two small atlases
// run for real (the U-turn's length and the first collision over three pitches).
#define BOOST_TEST_MODULE atlas
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include "atlas.h"
#include "decimal.h"

using namespace dv;
using namespace dv::atlas;

namespace {

std::string tmpdir()
{
    char t[] = "/tmp/test-atlas-XXXXXX";
    BOOST_REQUIRE(mkdtemp(t));
    return t;
}

std::string slurp(const std::string &p)
{
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

bool file_exists(const std::string &p)
{
    struct stat st;
    return stat(p.c_str(), &st) == 0 && st.st_size > 0;
}

Spec spec(const std::string &kind, std::vector<std::string> varies, std::string tol = "1e-12")
{
    Spec s;
    s.kind = kind;
    s.tolerance = tol;
    for (auto &v : varies) {
        Vary va;
        std::string why;
        BOOST_REQUIRE_MESSAGE(parse_vary(v, va, why), why);
        s.vary.push_back(va);
    }
    std::string why;
    BOOST_REQUIRE_MESSAGE(check_spec(s, why), why);
    return s;
}

// a decimal text's exact comparison: sign of a - b
int cmp(const std::string &a, const std::string &b)
{
    bool ok = false;
    int c = decimal_cmp_scaled(a.c_str(), 1, b.c_str(), &ok);
    BOOST_REQUIRE(ok);
    return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(grids_are_exact_decimals)
{
    struct { const char *arg; size_t n; const char *first, *second, *last; } table[] = {
        {"radius=3.0:6.0:0.05", 61, "3.00", "3.05", "6.00"},
        {"pitch=0.45:0.65:0.005", 41, "0.450", "0.455", "0.650"},
        {"ratio=1:4:0.1", 31, "1.0", "1.1", "4.0"},
        {"x=1:2:0.3", 4, "1.0", "1.3", "1.9"},  // HI is not on the grid: the last point below it
        {"benches=10:40:10", 4, "10", "20", "40"},
        {"limit=2:2:1", 1, "2", "2", "2"},
        {"pitch=-0.5:0.5:0.25", 5, "-0.50", "-0.25", "0.50"},
    };
    for (auto &t : table) {
        Vary v;
        std::string why;
        BOOST_REQUIRE_MESSAGE(parse_vary(t.arg, v, why), t.arg << ": " << why);
        BOOST_TEST(v.values.size() == t.n, t.arg);
        BOOST_TEST(v.values.front() == t.first, t.arg);
        BOOST_TEST(v.values[std::min<size_t>(1, t.n - 1)] == t.second, t.arg);
        BOOST_TEST(v.values.back() == t.last, t.arg);
        // property: consecutive values differ by exactly STEP (no drift, as doubles would)
        for (size_t i = 1; i < v.values.size(); ++i)
            BOOST_TEST(decimal_canonical(decimal_add(v.values[i].c_str(), v.values[i - 1].c_str(), -1).c_str()) ==
                       decimal_canonical(v.step.c_str()), t.arg << " at " << i);
    }
}

BOOST_AUTO_TEST_CASE(bad_vary_is_named)
{
    struct { const char *arg, *msg; } table[] = {
        {"pitch", "needs FIELD=LO:HI:STEP"},
        {"=1:2:0.1", "needs FIELD=LO:HI:STEP"},
        {"pitch=1:2", "needs LO:HI:STEP"},
        {"pitch=1:2:0.1:3", "needs LO:HI:STEP"},
        {"pitch=2:1:0.1", "LO 2 is above HI 1"},
        {"pitch=1:2:0", "STEP 0 must be > 0"},
        {"pitch=1:2:-0.1", "STEP -0.1 must be > 0"},
        {"pitch=0:1:0.00001", "more than 10000 points"},
        {"pitch=a:1:0.1", "LO 'a' is not a plain decimal"},
        {"pitch=0.1:1e0:0.1", "HI '1e0' is not a plain decimal"},
        {"pitch=0.1:1:", "STEP '' is not a plain decimal"},
    };
    for (auto &t : table) {
        Vary v;
        std::string why;
        BOOST_TEST(!parse_vary(t.arg, v, why), t.arg);
        BOOST_TEST(why.find(t.msg) != std::string::npos, t.arg << ": " << why);
    }
}

BOOST_AUTO_TEST_CASE(fields_must_apply_to_the_kind)
{
    struct { const char *kind; std::vector<std::string> vary; std::vector<std::pair<std::string, std::string>> set; const char *tol, *msg; } table[] = {
        {"first_collision", {"radius=4:5:0.5"}, {}, "1e-12", "'radius' does not apply to first_collision"},
        {"first_collision", {"colour=1:2:1"}, {}, "1e-12", "unknown field 'colour'"},
        {"min_pitch", {"pitch=0.4:0.5:0.05"}, {}, "1e-12", "'pitch' is what min_pitch finds"},
        {"min_pitch", {"head_speed=1:2:0.5"}, {}, "1e-12", "'head_speed' does not apply to min_pitch"},
        {"max_head_speed", {"head_speed=1:2:0.5"}, {}, "1e-12", "'head_speed' is what max_head_speed finds"},
        {"uturn", {"benches=10:20:10"}, {}, "1e-12", "'benches' does not apply to uturn"},
        {"first_collision", {"benches=10.5:20:10"}, {}, "1e-12", "benches: 10.5 is not a whole number"},
        {"first_collision", {"pitch=0.5:0.6:0.1", "pitch=0.5:0.6:0.1"}, {}, "1e-12", "pitch: the field is given twice"},
        {"first_collision", {"pitch=0.5:0.6:0.1"}, {{"pitch", "0.55"}}, "1e-12", "pitch: the field is given twice"},
        {"max_head_speed", {"ratio=1:100:0.01", "radius=4:5:0.01"}, {}, "1e-12", "more than 10000"},
        {"min_pitch", {"radius=4:5:0.5"}, {}, "0", "--tolerance '0' must be a decimal in (0, 1]"},
        {"min_pitch", {"radius=4:5:0.5"}, {}, "2", "--tolerance '2' must be a decimal in (0, 1]"},
        {"pitch_atlas", {"radius=4:5:0.5"}, {}, "1e-12", "unknown kind 'pitch_atlas'"},
        {"min_pitch", {}, {}, "1e-12", "needs one or two --vary"},
    };
    for (auto &t : table) {
        Spec s;
        s.kind = t.kind;
        s.tolerance = t.tol;
        s.set = t.set;
        for (auto &v : t.vary) {
            Vary va;
            std::string why;
            BOOST_REQUIRE(parse_vary(v, va, why));
            s.vary.push_back(va);
        }
        std::string why;
        BOOST_TEST(!check_spec(s, why), t.msg);
        BOOST_TEST(why.find(t.msg) != std::string::npos, t.msg << " -- got: " << why);
    }
}

BOOST_AUTO_TEST_CASE(point_cases_load_with_their_values_verbatim)
{
    Spec s = spec("max_head_speed", {"ratio=1:2:0.5", "radius=4.0:4.5:0.5"});
    s.set.emplace_back("limit", "2.5");
    std::string why;
    BOOST_REQUIRE(check_spec(s, why));
    BOOST_TEST(n_points(s) == 6);
    // the first field varies slowest
    BOOST_TEST((point_values(s, 0) == std::vector<std::string>{"1.0", "4.0"}));
    BOOST_TEST((point_values(s, 1) == std::vector<std::string>{"1.0", "4.5"}));
    BOOST_TEST((point_values(s, 5) == std::vector<std::string>{"2.0", "4.5"}));
    for (long i = 0; i < n_points(s); ++i) {
        const std::string text = point_case(s, i);
        dragon_case_t c;
        dragon_error_t e;
        BOOST_REQUIRE_MESSAGE(dragon_case_load_string(text.data(), text.size(), "point", &c, &e) == DRAGON_OK, text);
        BOOST_TEST(std::string(c.ratio.text) == point_values(s, i)[0]);
        BOOST_TEST(std::string(c.radius.text) == point_values(s, i)[1]);
        BOOST_TEST(std::string(c.limit.text) == "2.5");
        BOOST_TEST(std::string(c.tolerance.text) == "1e-12");
        BOOST_TEST(!c.speed.present);  // the point asks for it
        BOOST_REQUIRE(c.atlas);
        const std::string at = c.atlas;
        BOOST_TEST(at.find("\"manifest\":\"" + manifest_id(s) + "\"") != std::string::npos, at);
        BOOST_TEST(at.find("\"point\":" + std::to_string(i)) != std::string::npos, at);
        // the values in the manifest's order, not sorted by name
        BOOST_TEST(at.find("\"values\":{\"ratio\":") != std::string::npos, at);
        dragon_case_free(&c);
    }
    // a model field goes to the model, exactly
    Spec f = spec("first_collision", {"pitch=0.45:0.46:0.005", "benches=100:100:1"});
    const std::string text = point_case(f, 1);
    dragon_case_t c;
    dragon_error_t e;
    BOOST_REQUIRE(dragon_case_load_string(text.data(), text.size(), "point", &c, &e) == DRAGON_OK);
    BOOST_TEST(std::string(c.model_text.pitch.text) == "0.455");
    BOOST_TEST(c.model.benches == 100);
    BOOST_TEST(!c.time.present);
    dragon_case_free(&c);
}

BOOST_AUTO_TEST_CASE(atlas_objects_are_checked_by_the_loader)
{
    struct { const char *json, *msg; } table[] = {
        {R"({"id":"a","claim":{"kind":"first_collision","tolerance":1e-9},"atlas":[]})", "atlas: must be an object"},
        {R"({"id":"a","claim":{"kind":"first_collision","tolerance":1e-9},"atlas":{"point":0,"values":{}}})", "atlas.manifest: required"},
        {R"({"id":"a","claim":{"kind":"first_collision","tolerance":1e-9},"atlas":{"manifest":"x","values":{}}})", "atlas.point: required"},
        {R"({"id":"a","claim":{"kind":"first_collision","tolerance":1e-9},"atlas":{"manifest":"x","point":-1,"values":{}}})", "atlas.point: must be an integer"},
        {R"({"id":"a","claim":{"kind":"first_collision","tolerance":1e-9},"atlas":{"manifest":"x","point":0,"values":{"pitch":0.5}}})", "atlas.values.pitch: must be a decimal text"},
        {R"({"id":"a","claim":{"kind":"first_collision","tolerance":1e-9},"atlas":{"manifest":"x","point":0,"values":{},"extra":1}})", "unknown field in an atlas point"},
        {R"({"id":"a","claim":{"kind":"safe_until","time":10},"atlas":{"manifest":"x","point":0,"values":{}}})", "an atlas point asks for first_collision, min_pitch, uturn or max_head_speed"},
        // without "atlas" the claim's value is still required
        {R"({"id":"a","claim":{"kind":"first_collision","tolerance":1e-9}})", "claim.time: required"},
        {R"({"id":"a","claim":{"kind":"min_pitch","tolerance":1e-9}})", "claim.pitch: required"},
    };
    for (auto &t : table) {
        dragon_case_t c;
        dragon_error_t e;
        BOOST_TEST(dragon_case_load_string(t.json, std::strlen(t.json), "x.json", &c, &e) != DRAGON_OK, t.json);
        char buf[1024];
        const std::string m = dragon_error_format(&e, buf, sizeof buf);
        BOOST_TEST(m.find(t.msg) != std::string::npos, t.msg << " -- got: " << m);
        BOOST_TEST(m.find("x.json:1:") != std::string::npos, m);  // file and line named
        dragon_case_free(&c);
    }
}

BOOST_AUTO_TEST_CASE(manifests_name_an_atlas)
{
    Spec a = spec("uturn", {"radius=4:5:0.5"}), b = spec("uturn", {"radius=4:5:0.5"}), c = spec("uturn", {"radius=4:5:0.5"}, "1e-9"),
         d = spec("uturn", {"radius=4:5.5:0.5"});
    BOOST_TEST(manifest_id(a) == manifest_id(b));
    BOOST_TEST(manifest_id(a) != manifest_id(c));
    BOOST_TEST(manifest_id(a) != manifest_id(d));
    b.base_file = "elsewhere.json";  // where a base came from is not what defines it
    BOOST_TEST(manifest_id(a) == manifest_id(b));
    const std::string dir = tmpdir();
    const std::string m = manifest_json(a);
    std::ofstream(dir + "/manifest.json") << m;
    Spec r;
    std::string why;
    BOOST_REQUIRE_MESSAGE(read_manifest(dir, r, why), why);
    BOOST_TEST(manifest_id(r) == manifest_id(a));
    BOOST_TEST(r.vary[0].values == a.vary[0].values);
    // an edited manifest is refused
    std::string edited = m;
    edited.replace(edited.find("\"hi\":\"5\""), 8, "\"hi\":\"6\"");
    std::ofstream(dir + "/manifest.json") << edited;
    BOOST_TEST(!read_manifest(dir, r, why));
    BOOST_TEST(why.find("its id does not match its content") != std::string::npos, why);
    BOOST_TEST(!read_manifest(dir + "/nowhere", r, why));
    BOOST_TEST(why.find("no manifest.json") != std::string::npos, why);
    std::system(("rm -rf " + dir).c_str());
    // the digest tells what a point asks: equal texts as lengths or as widths differ
    Spec L = spec("first_collision", {"pitch=0.55:0.56:0.01"}), Wd = L;
    L.base_model = "\"lengths\": [0.4, 0.4, 0.4], \"handle_inset\": 0.1";
    Wd.base_model = "\"widths\": [0.4, 0.4, 0.4], \"handle_inset\": 0.1";
    BOOST_TEST(!point_digest(L, 0).empty());
    BOOST_TEST(!point_digest(Wd, 0).empty());
    BOOST_TEST(point_digest(L, 0) != point_digest(Wd, 0));
}

// a row for a point that does not load (a pitch below the bench width) is refused,
// whatever it claims: there is no question it could answer
BOOST_AUTO_TEST_CASE(merge_refuses_rows_of_points_that_do_not_load)
{
    Spec s = spec("first_collision", {"pitch=0.1:0.2:0.1"});
    BOOST_TEST(point_digest(s, 0).empty());
    const std::string dir = tmpdir();
    std::ofstream(dir + "/manifest.json") << manifest_json(s);
    Row r;
    r.manifest = manifest_id(s);
    r.kind = "first_collision";
    r.point = 0;
    r.fields = {"pitch"};
    r.values = point_values(s, 0);
    r.verdict = "CERTIFIED";
    r.lo = "1";
    r.hi = "1";
    std::ofstream(dir + "/r.jsonl") << row_json(r) << "\n";
    BOOST_TEST(merge(dir, {dir + "/r.jsonl"}) == 2);
    std::system(("rm -rf " + dir).c_str());
}

BOOST_AUTO_TEST_CASE(rows_round_trip_and_merge_refuses_other_atlases)
{
    Spec s = spec("uturn", {"radius=4:5:0.5"});
    const std::string dir = tmpdir(), id = manifest_id(s);
    std::ofstream(dir + "/manifest.json") << manifest_json(s);
    std::vector<Row> rows;
    for (long i = 0; i < 3; ++i) {
        Row r;
        r.manifest = id;
        r.kind = "uturn";
        r.point = i;
        r.fields = {"radius"};
        r.values = point_values(s, i);
        r.verdict = "CERTIFIED";
        r.lo = "13.6212449068208";
        r.hi = "13.6212449068215";
        r.solver = 13.62124490682;
        r.seconds = 0.25;
        r.boxes = 7;
        r.reason = "a \"quoted\" reason";
        r.digest = point_digest(s, i);
        rows.push_back(r);
    }
    Row back;
    std::string why;
    BOOST_REQUIRE(parse_row(row_json(rows[1]), back, why));
    BOOST_TEST(row_json(back) == row_json(rows[1]));
    // two result files in any order merge into the whole atlas
    std::ofstream(dir + "/r1.jsonl") << row_json(rows[2]) << "\n" << row_json(rows[0]) << "\n";
    std::ofstream(dir + "/r2.jsonl") << "\n" << row_json(rows[1]) << "\n";
    BOOST_TEST(merge(dir, {dir + "/r1.jsonl", dir + "/r2.jsonl"}) == 0);
    const std::string csv = slurp(dir + "/atlas.csv");
    BOOST_TEST(csv == "radius,verdict,lo,hi,pair,seconds,boxes\n"
                      "4.0,CERTIFIED,13.6212449068208,13.6212449068215,,0.250,7\n"
                      "4.5,CERTIFIED,13.6212449068208,13.6212449068215,,0.250,7\n"
                      "5.0,CERTIFIED,13.6212449068208,13.6212449068215,,0.250,7\n");
    BOOST_TEST(file_exists(dir + "/atlas.svg"));
    BOOST_TEST(file_exists(dir + "/atlas.png"));
    // a point missing: written, exit 1
    BOOST_TEST(merge(dir, {dir + "/r2.jsonl"}) == 1);
    // a row of another manifest, a row not of an atlas, a point out of range, values changed: exit 2
    Row other = rows[0];
    other.manifest = "0123456789abcdef";
    Row far = rows[0];
    far.point = 3;
    Row moved = rows[0];
    moved.values = {"4.25"};
    Row edited = rows[0];  // decided on a point file changed after --emit
    edited.digest = point_digest(s, 1);
    Row wide = rows[0];    // a "certified" bracket wider than the atlas's tolerance
    wide.hi = "13.6212449068228";
    Row inverted = rows[0];
    std::swap(inverted.lo, inverted.hi);
    BOOST_TEST(point_digest(s, 0) != point_digest(s, 1));
    for (const std::string &bad : {row_json(other), std::string("{\"id\":\"x\",\"verdict\":\"CERTIFIED\"}"), std::string("{oops"),
                                   row_json(far), row_json(moved), row_json(edited), row_json(wide), row_json(inverted)}) {
        std::ofstream(dir + "/bad.jsonl") << row_json(rows[1]) << "\n" << bad << "\n";
        BOOST_TEST(merge(dir, {dir + "/bad.jsonl"}) == 2, bad);
    }
    BOOST_TEST(merge(dir, {dir + "/none.jsonl"}) == 2);
    BOOST_TEST(merge(dir + "/nowhere", {dir + "/r1.jsonl"}) == 2);
    std::system(("rm -rf " + dir).c_str());
}

// the U-turn's length over a grid of radius and ratio: a closed form, so each point is
// quick; every bracket is certified, no wider than the tolerance, holds libdragon's value
BOOST_AUTO_TEST_CASE(a_uturn_atlas_runs_and_resumes)
{
    Spec s = spec("uturn", {"radius=4:5:0.5", "ratio=2:3:1"}, "1e-10");
    const std::string dir = tmpdir() + "/out";
    RunOptions ro;
    ro.dir = dir;
    ro.threads = 2;
    Options opt;
    BOOST_REQUIRE(run(s, ro, opt) == 0);
    const std::string csv = slurp(dir + "/atlas.csv");
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    BOOST_TEST(line == "radius,ratio,verdict,lo,hi,pair,seconds,boxes");
    int n = 0;
    std::string jl = slurp(dir + "/atlas.jsonl");
    std::istringstream jin(jl);
    while (std::getline(jin, line)) {
        Row r;
        std::string why;
        BOOST_REQUIRE_MESSAGE(parse_row(line, r, why), why);
        BOOST_TEST(r.point == n);  // written in point order at the end
        BOOST_TEST(r.verdict == "CERTIFIED", r.reason);
        BOOST_TEST(cmp(decimal_add(r.hi.c_str(), r.lo.c_str(), -1), "1e-10") <= 0);
        BOOST_TEST(std::strtod(r.lo.c_str(), nullptr) <= r.solver + 1e-12);
        BOOST_TEST(r.solver - 1e-12 <= std::strtod(r.hi.c_str(), nullptr));
        ++n;
    }
    BOOST_TEST(n == 6);
    // the same folder again: refused without --resume; another atlas there: refused
    BOOST_TEST(run(s, ro, opt) == 2);
    Spec t = spec("uturn", {"radius=4:5:0.5"}, "1e-10");
    ro.resume = true;
    BOOST_TEST(run(t, ro, opt) == 2);
    // interrupted: two rows and a torn line kept; --resume decides the other four
    std::istringstream again(jl);
    std::string l1, l2;
    std::getline(again, l1);
    std::getline(again, l2);
    std::ofstream(dir + "/atlas.jsonl") << l2 << "\n" << l1 << "\n" << l2.substr(0, 30);
    BOOST_TEST(run(s, ro, opt) == 0);
    std::string csv2 = slurp(dir + "/atlas.csv");
    // the same rows (seconds apart)
    auto strip = [](std::string c) {
        std::istringstream is(c);
        std::string l, o;
        while (std::getline(is, l)) {
            size_t a = l.rfind(','), b = l.rfind(',', a - 1);
            o += l.substr(0, b) + "\n";
        }
        return o;
    };
    BOOST_TEST(strip(csv2) == strip(csv));
    std::system(("rm -rf " + dir.substr(0, dir.size() - 4)).c_str());
}

// the bounded atlas of the default tests: the first collision at three pitches, each
// T* certified to 1e-9 with its pair; points the solver finds no answer at; and a
// minimum pitch above the solver's first range (width 0.45 m: p* ~ 0.595 m)
BOOST_AUTO_TEST_CASE(a_first_collision_atlas_of_three_points)
{
    Spec s = spec("first_collision", {"pitch=0.55:0.57:0.01"}, "1e-9");
    const std::string dir = tmpdir();
    RunOptions ro;
    ro.dir = dir + "/fc";
    ro.threads = 2;
    Options opt;
    BOOST_REQUIRE(run(s, ro, opt) == 0);
    std::istringstream jin(slurp(ro.dir + "/atlas.jsonl"));
    std::string line;
    int n = 0;
    while (std::getline(jin, line)) {
        Row r;
        std::string why;
        BOOST_REQUIRE(parse_row(line, r, why));
        BOOST_TEST(r.verdict == "CERTIFIED", r.reason);
        BOOST_TEST(cmp(decimal_add(r.hi.c_str(), r.lo.c_str(), -1), "1e-9") <= 0);
        BOOST_TEST(r.pair[0] == 0);           // the head hits a body
        BOOST_TEST(r.pair[1] >= 2);
        BOOST_TEST(std::fabs(r.solver - std::strtod(r.lo.c_str(), nullptr)) < 1e-6);
        BOOST_TEST(r.boxes > 0);
        ++n;
    }
    BOOST_TEST(n == 3);
    BOOST_TEST(file_exists(ro.dir + "/atlas.png"));
    // past pitch 0.63 the head reaches the centre before any collision: the solver's
    // finding, said so, and not a pass (exit 1)
    Spec none = spec("first_collision", {"pitch=0.64:0.65:0.01"});
    ro.dir = dir + "/none";
    BOOST_TEST(run(none, ro, opt) == 1);
    const std::string jl = slurp(ro.dir + "/atlas.jsonl");
    BOOST_TEST(jl.find("\"verdict\":\"NO_ANSWER\"") != std::string::npos, jl);
    BOOST_TEST(jl.find("the chain leaves the spiral model before any collision") != std::string::npos, jl);
    BOOST_TEST(jl.find("not proven") != std::string::npos, jl);
    // the minimum pitch always has an answer: with 0.45 m wide benches it lies above the
    // solver's first range [0.45, 0.55], which is widened to find it (never NO_ANSWER)
    Spec wide = spec("min_pitch", {"width=0.45:0.45:1"}, "1e-9");
    wide.set.emplace_back("benches", "40");
    std::string why;
    BOOST_REQUIRE(check_spec(wide, why));
    ro.dir = dir + "/wide";
    BOOST_TEST(run(wide, ro, opt) == 0);
    Row w;
    BOOST_REQUIRE(parse_row(slurp(ro.dir + "/atlas.jsonl"), w, why));
    BOOST_TEST(w.verdict == "CERTIFIED", w.reason);
    BOOST_TEST(cmp(w.lo, "0.55") > 0);
    std::system(("rm -rf " + dir).c_str());
}
